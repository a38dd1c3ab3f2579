"""Payload events on another airframe: an aircraft file's ``payload`` section (issue 26).

Pure: PyYAML and the plant's parameter loader; no rclpy.

Scenarios and campaigns give payload events as absolute masses and inertias (``payload_step``:
``mass_kg``, ``inertia_kg_m2``; ``payload_ramp``: ``flow_rate_kg_s``, ``initial_mass_kg``,
``floor_mass_kg``, ``full_inertia_kg_m2``, ``empty_inertia_kg_m2``), written for the 30 kg ALIGN
E1 PLUS (paper Table 4: 30 -> 15 kg). An aircraft file may declare::

    payload:
      reference_aircraft: align_e1_plus

meaning: the payload events a scenario gives are written for that airframe; on this one each
mass (and the flow rate) is the **same fraction of this aircraft's nominal (maximum take-off)
mass** as it is of the reference's, and each principal inertia the same fraction of this
aircraft's nominal inertia about that axis as of the reference's::

    m' = m * (mass_kg / mass_kg_ref)          I'_i = I_i * (I_i,nominal / I_i,nominal_ref)

So the ALIGN's 30 -> 15 kg with the Table 4 "modify" inertias is, on the 4.54 kg ArduPilot
airframe, 4.54 -> 2.27 kg with 0.82 / 0.83 / 0.72 of its inertias: the same relative change
of every plant gain (the structural disturbance the paper's observer must absorb), which is
what a payload scenario tests (docs/plant.md, "The second airframe": the rule and its limits).
An aircraft file without the section flies the events as written (the ALIGN).

Disturbance loads, the same way (issue 26): scenarios give force/moment pulses (``pulse``:
``force_n``, ``moment_nm``) in N and N m, written for the ALIGN too. An aircraft file may
declare::

    disturbance_loads:
      reference_aircraft: align_e1_plus

meaning: each pulse force is scaled by the mass ratio and each moment, axis by axis, by the
inertia ratio to that airframe, so the pulse gives this aircraft the same linear and angular
accelerations as the reference (``load_scale``; the spec is scaled by
:func:`heli_sim_pkg.world.disturbances.scale_load_events`). Winds (steady, 1-cosine gusts,
Dryden turbulence) are air velocities and are never scaled: the same air acts on either
airframe through its own aerodynamics (docs/plant.md, "The second airframe").
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from typing import Any, List, Mapping, Optional, Sequence, Tuple

import yaml

__all__ = ['PayloadScale', 'payload_scale', 'load_scale', 'scale_payload_events', 'MASS_FIELDS',
           'INERTIA_FIELDS']

#: Per event type: the fields that are masses (or a mass flow), scaled by the mass ratio.
MASS_FIELDS = {'payload_step': ('mass_kg',),
               'payload_ramp': ('flow_rate_kg_s', 'initial_mass_kg', 'floor_mass_kg')}
#: Per event type: the (Ixx, Iyy, Izz) fields, scaled axis by axis by the inertia ratios.
INERTIA_FIELDS = {'payload_step': ('inertia_kg_m2',),
                  'payload_ramp': ('full_inertia_kg_m2', 'empty_inertia_kg_m2')}


@dataclass(frozen=True)
class PayloadScale:
    """The factors an aircraft applies to events written for ``reference`` (its payload
    events, or its disturbance loads: the same ratios of nominal mass and inertias)."""

    reference: str                            # the reference aircraft's file
    mass: float                               # mass_kg / mass_kg_ref
    inertia: Tuple[float, float, float]       # I_i / I_i,ref (xx, yy, zz)

    @property
    def is_identity(self) -> bool:
        return self.mass == 1.0 and self.inertia == (1.0, 1.0, 1.0)


def _section(path, name='payload') -> Optional[Mapping[str, Any]]:
    try:
        with open(path, 'r', encoding='utf-8') as fh:
            data = yaml.safe_load(fh)
    except (OSError, yaml.YAMLError) as exc:
        raise ValueError(f'{path}: cannot read the aircraft file ({exc})') from None
    if not isinstance(data, Mapping):
        return None
    return data.get(name)


def _reference_scale(aircraft_path, name) -> Optional[PayloadScale]:
    """The ratios of the aircraft file's section ``name`` (``{reference_aircraft: REF}``) or None."""
    from heli_sim_pkg.plant.params import aircraft_file, aircraft_names, load_params
    if aircraft_path is None:
        return None
    sec = _section(aircraft_path, name)
    if sec is None:
        return None
    field = f'{name}.reference_aircraft'
    ref = sec.get('reference_aircraft') if isinstance(sec, Mapping) else None
    if not isinstance(ref, str) or not ref:
        raise ValueError(f"{aircraft_path}: field '{field}' = {ref!r} must be the name of a "
                         f"shipped aircraft ({', '.join(aircraft_names())})")
    if ref.endswith(('.yaml', '.yml')) or '/' in ref:
        ref_path = ref if os.path.isabs(ref) else os.path.join(
            os.path.dirname(os.path.abspath(aircraft_path)), ref)
        if not os.path.isfile(ref_path):
            raise ValueError(f"{aircraft_path}: field '{field}': file not found: {ref_path}")
    else:
        try:
            ref_path = aircraft_file(ref)
        except ValueError as exc:
            raise ValueError(f"{aircraft_path}: field '{field}': {exc}") from None
    if os.path.abspath(ref_path) == os.path.abspath(aircraft_path):
        raise ValueError(f"{aircraft_path}: field '{field}' = {ref!r} names this aircraft itself")
    if _section(ref_path, name) is not None:
        raise ValueError(f"{aircraft_path}: field '{field}' = {ref!r}: the reference has a "
                         f'{name} section of its own (a chain of references is not allowed)')
    own, base = load_params(str(aircraft_path)), load_params(str(ref_path))
    inertia = tuple(a / b for a, b in zip(own.inertia_diag_kg_m2, base.inertia_diag_kg_m2))
    return PayloadScale(str(ref_path), own.mass_kg / base.mass_kg, inertia)


def payload_scale(aircraft_path) -> Optional[PayloadScale]:
    """The aircraft file's payload rule, or None (no ``payload`` section: events as written).

    ``aircraft_path``: an aircraft YAML (None: the default aircraft, which has no section).
    Raises ValueError naming the file and the field (``payload.reference_aircraft``) for a bad
    section (the section's shape is also checked by ``plant.load_params``).
    """
    return _reference_scale(aircraft_path, 'payload')


def load_scale(aircraft_path) -> Optional[PayloadScale]:
    """The aircraft file's disturbance-load rule, or None (no ``disturbance_loads`` section:
    pulse forces and moments as written).

    The factors are the nominal mass and principal-inertia ratios to the section's
    ``reference_aircraft`` (the same as the payload rule's for the same reference). Raises
    ValueError naming the file and the field (``disturbance_loads.reference_aircraft``).
    """
    return _reference_scale(aircraft_path, 'disturbance_loads')


def scale_payload_events(events: Sequence[Mapping[str, Any]],
                         scale: Optional[PayloadScale]) -> List[dict]:
    """Copies of normalised event specs with the payload fields scaled (others unchanged)."""
    out = []
    for ev in events:
        ev = dict(ev)
        if scale is not None and not scale.is_identity:
            t = ev.get('type')
            for f in MASS_FIELDS.get(t, ()):
                ev[f] = float(ev[f]) * scale.mass
            for f in INERTIA_FIELDS.get(t, ()):
                ev[f] = [float(v) * s for v, s in zip(ev[f], scale.inertia)]
            for f in MASS_FIELDS.get(t, ()) + INERTIA_FIELDS.get(t, ()):
                vals = ev[f] if isinstance(ev[f], list) else [ev[f]]
                if not all(math.isfinite(v) and v > 0 for v in vals):   # pragma: no cover
                    raise ValueError(f'payload event field {f}: scaled to {ev[f]!r}')
        out.append(ev)
    return out
