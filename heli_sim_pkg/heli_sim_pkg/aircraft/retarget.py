"""Retarget a gain file to another aircraft: its plant-dependent values from that aircraft's
identification (pure: PyYAML + the plant; no rclpy).

A gain file holds the law's gains (c, k, b0, observer, fuzzy tuner: what the controller sees)
and, beside them, values that only map the controller's output onto this aircraft's blade pitch
(docs/control.md, test/test_closed_loop_mapping.py): ``attitude.output_to_blade_pitch``
K = b0 / b_real (quasi-steady, at the hover trim), ``attitude.trim_rad`` (lat, lon, tail),
``attitude.u_min/u_max`` = (blade-pitch limit - trim) / K, ``collective.trim_rad`` and
``collective.output_to_blade_pitch`` = velocity b0_z / b_real,vertical. :func:`retarget_gains`
recomputes exactly those for ``params`` and leaves every gain as it is, so the retargeted file
makes the new aircraft look, to the controller, like the one the gains were tuned on at low
frequency (the same b0); its rotor lag, damping and couplings stay its own.
"""

import copy

from ..plant import control_effectiveness, trim_hover

__all__ = ['retarget_gains', 'plant_mapping']

_ATT_CH = ('roll', 'pitch', 'yaw')


def plant_mapping(params, position_ned=(0.0, 0.0, -10.0)):
    """(trim, quasi-steady b_real per channel) of ``params`` at hover."""
    trim = trim_hover(params, position_ned=position_ned)
    return trim, control_effectiveness(params, trim).quasi_steady


def retarget_gains(doc, params, tag=None, position_ned=(0.0, 0.0, -10.0)):
    """A copy of the gain document ``doc`` (the parsed YAML) mapped onto ``params``.

    ``tag``: the new ``gain_table`` value (default: unchanged). Raises ValueError naming the
    missing key if ``doc`` is not a gain file.
    """
    trim, qs = plant_mapping(params, position_ned)
    col, lon, lat, tail = trim.inputs
    out = copy.deepcopy(doc)
    try:
        att = out['attitude_controller']['ros__parameters']['attitude']
        b0 = att['b0']
    except (KeyError, TypeError) as exc:
        raise ValueError(f'not a gain file: missing attitude_controller.ros__parameters.attitude.b0 '
                         f'({exc})') from None
    k = [float(b0[i]) / qs[ch] for i, ch in enumerate(_ATT_CH)]
    trims = [lat, lon, tail]
    lims = [(-params.lat_cyclic_max_rad, params.lat_cyclic_max_rad),
            (-params.lon_cyclic_max_rad, params.lon_cyclic_max_rad),
            (params.tail_collective_min_rad, params.tail_collective_max_rad)]
    att['output_to_blade_pitch'] = k
    att['trim_rad'] = trims
    att['u_min'] = [(lo - t) / kk for (lo, _), t, kk in zip(lims, trims, k)]
    att['u_max'] = [(hi - t) / kk for (_, hi), t, kk in zip(lims, trims, k)]
    for node in out.values():
        rp = node.get('ros__parameters', {}) if isinstance(node, dict) else {}
        if tag is not None and 'gain_table' in rp:
            rp['gain_table'] = tag
    pc = out.get('position_controller', {}).get('ros__parameters')
    if pc is not None:
        colsec = pc.setdefault('collective', {})
        colsec['trim_rad'] = col
        if 'velocity' in pc:
            colsec['output_to_blade_pitch'] = float(pc['velocity']['b0'][2]) / qs['vertical']
    return out
