"""Gain-set recipes: the tuned sets' procedure (code) over its numbers (data).

The numbers (Table 6's b0, fal's zeta, the procedure's parameters, the generated sets, the loop
rates, issue 22's verdict targets, the ``tau``/``tuner``/batch study lists) are
``heli_sim_pkg/config/gain_recipes.yaml``, loaded and validated by :func:`load_recipes` (a bad
field raises :class:`RecipeError`, ``<file>: <field>: <reason>``). The derivation is
:func:`make_tuned` (docs/results.md, "Tuning procedure"); :func:`make_gains` writes the shipped
``gains_<set>_{smc,feso_smc,smc_bl}.yaml``; :func:`ship_study` / :func:`ship_cascade` ship
scripts/tune.sh results as gain sets. ``scripts/tune_study.py`` is the command line.

Pure: PyYAML, the plant's identification (heli_sim_pkg.plant), the control core's
boundary-layer rule; no rclpy, no Dask.
"""

from __future__ import annotations

import copy
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Optional, Tuple

from ..common.errors import ValidationError
from .spec import _isnum

__all__ = ['RecipeError', 'GainRecipes', 'GainSet', 'TunerVariant', 'recipes_path', 'load_recipes',
           'make_tuned', 'smc_bl_from_smc', 'make_gains', 'write_tuned', 'set_fuzzy',
           'ship_study', 'ship_cascade', 'HEADER', 'SMC_BL_HEADER', 'G_M_S2']

G_M_S2 = 9.80665
LOOPS = ('attitude', 'velocity', 'position')
BASE_KEYS = ('omega_att', 'sigma', 'k_ratio', 'eps_ratio', 'rho_obs', 'd_attitude', 'd_velocity',
             'd_position', 'tilt_rate_max', 'accel_max', 'collective_rate_max')
_VECTOR_KEYS = ('d_attitude', 'd_velocity', 'd_position', 'accel_max')
_TOP = ('b0', 'zeta', 'base', 'gain_sets', 'loop_rate_hz', 'verdict_targets', 'tau', 'tuner',
        'batch')
_FUZZY_KEYS = ('error', 'delta_ratio', 'e_scale_ratio', 'beta_lo_ratio', 'beta_hi_ratio')


class RecipeError(ValidationError):
    """The gain-recipe file is invalid: ``<file>: <field>: <reason>`` (:class:`ValidationError`)."""


@dataclass(frozen=True)
class GainSet:
    """One generated gain set: its name, attitude loop only (a 5-set) or the cascade, and the
    procedure parameters it changes."""

    name: str
    attitude_only: bool
    params: dict


@dataclass(frozen=True)
class TunerVariant:
    """One variant of the ``tuner`` study: the tuned5 set with ``params`` and ``fuzzy`` changes,
    flown by ``controllers``."""

    label: str
    controllers: Tuple[str, ...]
    params: dict
    fuzzy: dict


@dataclass(frozen=True)
class GainRecipes:
    """The validated recipe file (every number a float)."""

    b0: dict
    zeta: dict
    base: dict
    gain_sets: Tuple[GainSet, ...]
    loop_rate_hz: dict
    position_targets: dict
    attitude_target: float
    tau_scenario: str
    taus: Tuple[float, ...]
    tau_controllers: Tuple[str, ...]
    tuner_scenario: str
    tuner_variants: Tuple[TunerVariant, ...]
    batch_scenarios: Tuple[str, ...]
    batch_controllers: Tuple[str, ...]
    source_path: str


def recipes_path() -> Path:
    """``heli_sim_pkg/config/gain_recipes.yaml`` of the source checkout, else the installed one."""
    src = Path(__file__).resolve().parent.parent.parent / 'config' / 'gain_recipes.yaml'
    if src.is_file():
        return src
    try:
        from ament_index_python.packages import get_package_share_directory
        share = Path(get_package_share_directory('heli_sim_pkg')) / 'config' / 'gain_recipes.yaml'
        if share.is_file():
            return share
    except Exception:  # noqa: BLE001 - not installed: the source path only
        pass
    return src


# --------------------------------------------------------------------------------------
# loading and validation
# --------------------------------------------------------------------------------------

def _mapping(c, obj, fld, allowed, required=()):
    if not isinstance(obj, dict):
        raise c(fld, f'expected a mapping, got {obj!r}')
    for key in obj:
        if key not in allowed:
            raise c(f'{fld}.{key}' if fld else str(key),
                    f'unknown field (allowed: {", ".join(allowed)})')
    for key in required:
        if key not in obj:
            raise c(f'{fld}.{key}' if fld else key, 'required field is missing')
    return obj


def _num(c, v, fld, positive=False, nonneg=False):
    if not _isnum(v):
        raise c(fld, f'expected a finite number, got {v!r}')
    if positive and not v > 0:
        raise c(fld, f'must be > 0, got {v!r}')
    if nonneg and not v >= 0:
        raise c(fld, f'must be >= 0, got {v!r}')
    return float(v)


def _vec3(c, v, fld, positive=False, nonneg=False):
    if not isinstance(v, list) or len(v) != 3:
        raise c(fld, f'expected a list of 3 numbers, got {v!r}')
    return [_num(c, x, f'{fld}[{i}]', positive, nonneg) for i, x in enumerate(v)]


def _name_list(c, v, fld, check=None):
    if not isinstance(v, list) or not v or not all(isinstance(x, str) and x for x in v):
        raise c(fld, f'expected a non-empty list of names, got {v!r}')
    for i, x in enumerate(v):
        if check is not None:
            check(x, f'{fld}[{i}]')
        if v.index(x) != i:
            raise c(f'{fld}[{i}]', f'{x!r} given twice')
    return tuple(v)


def _params(c, v, fld):
    """Procedure parameters (a subset of ``base``'s keys), validated as ``base`` is."""
    _mapping(c, v, fld, BASE_KEYS)
    out = {}
    for k, x in v.items():
        if k in _VECTOR_KEYS:
            out[k] = _vec3(c, x, f'{fld}.{k}', nonneg=True)
        else:
            out[k] = _num(c, x, f'{fld}.{k}', positive=True)
    return out


def recipes_from_dict(raw, source='<dict>') -> GainRecipes:
    """Validate a recipe mapping (the file's content); :class:`GainRecipes`.

    Raises
    ------
    RecipeError
        ``<source>: <field>: <reason>``.
    """
    from feso_smc_controller_pkg.core.gains import CONTROLLER_TYPES
    from feso_smc_controller_pkg.core.observer import TUNER_ERRORS as _TUNER_ERRORS
    file = str(source)

    def c(fld, reason):
        return RecipeError(file, fld, reason)

    def ctype(x, fld):
        if x not in CONTROLLER_TYPES:
            raise c(fld, f'unknown controller {x!r} (known: {", ".join(CONTROLLER_TYPES)})')

    if not isinstance(raw, dict):
        raise c('', f'the file must hold a mapping of fields, got {type(raw).__name__}')
    _mapping(c, raw, '', _TOP, _TOP)
    b0 = {lp: _vec3(c, v, f'b0.{lp}', positive=True)
          for lp, v in _mapping(c, raw['b0'], 'b0', LOOPS, LOOPS).items()}
    zeta = {lp: _vec3(c, v, f'zeta.{lp}', positive=True)
            for lp, v in _mapping(c, raw['zeta'], 'zeta', LOOPS, LOOPS).items()}
    _mapping(c, raw['base'], 'base', BASE_KEYS, BASE_KEYS)
    base = _params(c, raw['base'], 'base')
    sets = raw['gain_sets']
    if not isinstance(sets, list) or not sets:
        raise c('gain_sets', f'expected a non-empty list of gain sets, got {sets!r}')
    gain_sets = []
    for i, it in enumerate(sets):
        fld = f'gain_sets[{i}]'
        _mapping(c, it, fld, ('name', 'attitude_only', 'params'), ('name', 'attitude_only'))
        name = it['name']
        if not isinstance(name, str) or not name.isidentifier() or name != name.lower():
            raise c(f'{fld}.name', f'expected a lower-case identifier, got {name!r}')
        if any(g.name == name for g in gain_sets):
            raise c(f'{fld}.name', f'gain set {name!r} given twice')
        if not isinstance(it['attitude_only'], bool):
            raise c(f'{fld}.attitude_only', f'expected true or false, got {it["attitude_only"]!r}')
        gain_sets.append(GainSet(name, it['attitude_only'],
                                 _params(c, it.get('params') or {}, f'{fld}.params')))
    rates = _mapping(c, raw['loop_rate_hz'], 'loop_rate_hz', LOOPS, LOOPS)
    rates = {lp: _num(c, v, f'loop_rate_hz.{lp}', positive=True) for lp, v in rates.items()}
    vt = _mapping(c, raw['verdict_targets'], 'verdict_targets', ('position', 'attitude'),
                  ('position', 'attitude'))
    pos_keys = ('ratio', 'ci_high', 'effort_ratio')
    pos_t = {k: _num(c, v, f'verdict_targets.position.{k}', positive=True)
             for k, v in _mapping(c, vt['position'], 'verdict_targets.position', pos_keys,
                                  pos_keys).items()}
    att = _mapping(c, vt['attitude'], 'verdict_targets.attitude', ('ratio',), ('ratio',))
    att_t = _num(c, att['ratio'], 'verdict_targets.attitude.ratio', positive=True)

    def scenario(v, fld):
        if not isinstance(v, str) or not v:
            raise c(fld, f'expected a scenario name or path, got {v!r}')
        return v

    tau = _mapping(c, raw['tau'], 'tau', ('scenario', 'taus', 'controllers'),
                   ('scenario', 'taus', 'controllers'))
    taus = tau['taus']
    if not isinstance(taus, list) or not taus:
        raise c('tau.taus', f'expected a non-empty list of time constants (s), got {taus!r}')
    taus = tuple(_num(c, x, f'tau.taus[{i}]', positive=True) for i, x in enumerate(taus))
    tuner = _mapping(c, raw['tuner'], 'tuner', ('scenario', 'variants'), ('scenario', 'variants'))
    var = tuner['variants']
    if not isinstance(var, list) or not var:
        raise c('tuner.variants', f'expected a non-empty list of variants, got {var!r}')
    variants = []
    for i, it in enumerate(var):
        fld = f'tuner.variants[{i}]'
        _mapping(c, it, fld, ('label', 'controllers', 'params', 'fuzzy'), ('label', 'controllers'))
        if not isinstance(it['label'], str) or not it['label'].strip():
            raise c(f'{fld}.label', f'expected a non-empty label, got {it["label"]!r}')
        fz = _mapping(c, it.get('fuzzy') or {}, f'{fld}.fuzzy', _FUZZY_KEYS)
        fuzzy = {}
        for k, v in fz.items():
            if k == 'error':
                if v not in _TUNER_ERRORS:
                    raise c(f'{fld}.fuzzy.error', f'expected one of {", ".join(_TUNER_ERRORS)}, '
                                                  f'got {v!r}')
                fuzzy[k] = v
            else:
                fuzzy[k] = _num(c, v, f'{fld}.fuzzy.{k}', positive=True)
        variants.append(TunerVariant(it['label'], _name_list(c, it['controllers'],
                                                             f'{fld}.controllers', ctype),
                                     _params(c, it.get('params') or {}, f'{fld}.params'), fuzzy))
    batch = _mapping(c, raw['batch'], 'batch', ('scenarios', 'controllers'),
                     ('scenarios', 'controllers'))
    return GainRecipes(
        b0=b0, zeta=zeta, base=base, gain_sets=tuple(gain_sets), loop_rate_hz=rates,
        position_targets=pos_t, attitude_target=att_t,
        tau_scenario=scenario(tau['scenario'], 'tau.scenario'), taus=taus,
        tau_controllers=_name_list(c, tau['controllers'], 'tau.controllers', ctype),
        tuner_scenario=scenario(tuner['scenario'], 'tuner.scenario'),
        tuner_variants=tuple(variants),
        batch_scenarios=_name_list(c, batch['scenarios'], 'batch.scenarios'),
        batch_controllers=_name_list(c, batch['controllers'], 'batch.controllers', ctype),
        source_path=file)


def load_recipes(path=None) -> GainRecipes:
    """Load and validate the recipe file (default :func:`recipes_path`).

    Raises
    ------
    RecipeError
        ``<file>: <field>: <reason>`` (a missing file, a YAML error, a bad field).
    """
    import yaml

    from heli_sim_pkg.world.scenario import _UniqueKeyLoader   # duplicate keys refused
    path = Path(path) if path is not None else recipes_path()
    try:
        with open(path, encoding='utf-8') as fh:
            raw = yaml.load(fh, Loader=_UniqueKeyLoader)  # noqa: S506 - a safe loader
    except OSError as exc:
        raise RecipeError(str(path), '', f'cannot read: {exc.strerror or exc}') from None
    except yaml.YAMLError as exc:
        raise RecipeError(str(path), '', f'YAML error: {exc}') from None
    return recipes_from_dict(raw, str(path))


# --------------------------------------------------------------------------------------
# the procedure
# --------------------------------------------------------------------------------------

_PLANT = {}


def _identify():
    """b_real (quasi-steady), hover trims and blade-pitch limits from heli_sim_pkg.plant (30 kg)."""
    if _PLANT:
        return _PLANT
    from heli_sim_pkg.plant import control_effectiveness, load_params, trim_hover
    p = load_params()
    trim = trim_hover(p, position_ned=(0.0, 0.0, -10.0))
    col, lon, lat, tail = trim.inputs
    _PLANT.update(
        b_real=dict(control_effectiveness(p, trim).quasi_steady),
        trim={'lat': _r(lat), 'lon': _r(lon) if abs(lon) > 1e-12 else 0.0, 'tail': _r(tail),
              'collective': _r(col)},
        limits={'lat': (-p.lat_cyclic_max_rad, p.lat_cyclic_max_rad),
                'lon': (-p.lon_cyclic_max_rad, p.lon_cyclic_max_rad),
                'tail': (p.tail_collective_min_rad, p.tail_collective_max_rad)})
    return _PLANT


def _r(x, n=7):
    return float(f'{x:.{n}g}')


def _channel_gains(rc, loop, omega, p, ctype, d_bound):
    """c = ω, k = k_ratio·ω, ε = eps_ratio·k; β by Han's bandwidth rule in fal's linear zone."""
    c = [_r(omega)] * 3
    k = [_r(p['k_ratio'] * omega)] * 3
    eps = [_r(p['eps_ratio'] * p['k_ratio'] * omega)] * 3
    sec = {'c': c, 'epsilon': eps, 'k': k, 'b0': list(rc.b0[loop])}
    if ctype == 'smc':
        sec['d_lower'] = [_r(-d) for d in d_bound]
        sec['d_upper'] = [_r(d) for d in d_bound]
        return sec
    wo = p['rho_obs'] * p['k_ratio'] * omega           # observer bandwidth (all poles at -wo)
    z = rc.zeta[loop]
    # linear zone: A = [[-b1,1,0],[-b2 z^(l1-1),0,1],[-b3 z^(l2-1),0,0]] ~ (s + wo)^3
    sec['beta1'] = [_r(3.0 * wo)] * 3
    sec['beta2'] = [_r(3.0 * wo ** 2 * zi ** 0.5) for zi in z]
    sec['beta3'] = [_r(wo ** 3 * zi ** 0.75) for zi in z]
    sec['zeta'] = list(z)
    sec['lambda1'] = [0.5] * 3
    sec['lambda2'] = [0.25] * 3
    sec['fuzzy'] = {'e_scale': list(z), 'de_scale': [_r(100.0 * zi) for zi in z],
                    'delta_beta1_scale': [_r(0.01 * b) for b in sec['beta1']],
                    'delta_beta2_scale': [_r(0.01 * b) for b in sec['beta2']],
                    'delta_beta3_scale': [_r(0.01 * b) for b in sec['beta3']],
                    'beta_lo_ratio': [0.7] * 3, 'beta_hi_ratio': [1.5] * 3}
    return sec


def make_tuned(ctype, params=None, attitude_only=False, tag=None, recipes: Optional[GainRecipes] = None):
    """Gain-file document (dict) of the tuned set for ``ctype`` in {'smc', 'feso_smc'}.

    Procedure (the same for both controllers, per loop L with bandwidth ω_L; the numbers are
    ``recipes``, default :func:`load_recipes`, ``base`` updated by ``params``):
    ω_att = omega_att, ω_vel = ω_att/σ, ω_pos = ω_vel/σ (σ = bandwidth-separation factor);
    c = ω_L, k = k_ratio·ω_L, ε = eps_ratio·k, b0 = Table 6 FESO b0 (a unit choice);
    observer poles all at −ρ·k (Han's bandwidth rule, β2, β3 scaled into fal's linear zone),
    tuner scaling as Table 6 files (e_scale = ζ, de_scale = 100ζ/s, 1 %/step, box 0.7-1.5);
    SMC bounds dL = −D, dU = D with D the disturbance bound of the channel (attitude: the 10 N·m
    pulse over the smallest inertia; outer loops: ``d_velocity``/``d_position``).
    Cascade: position.output velocity_rate, velocity.output tilt_rate.
    """
    rc = recipes or load_recipes()
    pl = _identify()
    b_real, trim_, limits = pl['b_real'], pl['trim'], pl['limits']
    p = dict(rc.base, **(params or {}))
    wa = p['omega_att']
    wv = wa / p['sigma']
    wp = wv / p['sigma']
    att = _channel_gains(rc, 'attitude', wa, p, ctype, p['d_attitude'])
    K = [_r(att['b0'][i] / b_real[a]) for i, a in enumerate(('roll', 'pitch', 'yaw'))]
    trim = [trim_['lat'], trim_['lon'], trim_['tail']]
    lims = [limits['lat'], limits['lon'], limits['tail']]
    att['u_min'] = [_r((lims[i][0] - trim[i]) / K[i], 5) for i in range(3)]
    att['u_max'] = [_r((lims[i][1] - trim[i]) / K[i], 5) for i in range(3)]
    # the rounding must stay inside the plant's limits
    att['u_min'] = [u if trim[i] + K[i] * u >= lims[i][0] - 1e-5 else _r(u * (1 - 1e-5), 5)
                    for i, u in enumerate(att['u_min'])]
    att['u_rate_max'] = [100000.0] * 3
    att['boundary_layer'] = [0.0] * 3
    att['output_to_blade_pitch'] = K
    att['trim_rad'] = trim
    tag = tag or ('tuned5' if attitude_only else 'tuned6')
    doc = {'attitude_controller': {'ros__parameters': {
        'controller_type': ctype, 'gain_table': tag, 'attitude': att}}}
    if attitude_only:
        doc['position_controller'] = {'ros__parameters': {
            'controller_type': ctype, 'gain_table': tag,
            'collective': {'trim_rad': trim_['collective']}}}
        return doc
    pos = _channel_gains(rc, 'position', wp, p, ctype, p['d_position'])
    pos['output'] = 'velocity_rate'
    pos['command_limit'] = [8.0, 8.0, 3.0]
    pos['u_min'] = [_r(-a / b) for a, b in zip(p['accel_max'], rc.b0['position'])]
    pos['u_max'] = [_r(a / b) for a, b in zip(p['accel_max'], rc.b0['position'])]
    pos['u_rate_max'] = [100000.0] * 3
    pos['boundary_layer'] = [0.0] * 3
    vel = _channel_gains(rc, 'velocity', wv, p, ctype, p['d_velocity'])
    kcol = _r(rc.b0['velocity'][2] / b_real['vertical'])
    vel['output'] = 'tilt_rate'
    vel['command_limit'] = [0.35, 0.35, 0.2]
    um = [p['tilt_rate_max'] * G_M_S2 / rc.b0['velocity'][0],
          p['tilt_rate_max'] * G_M_S2 / rc.b0['velocity'][1], p['collective_rate_max'] / kcol]
    vel['u_min'] = [_r(-x) for x in um]
    vel['u_max'] = [_r(x) for x in um]
    vel['u_rate_max'] = [100000.0] * 3
    vel['boundary_layer'] = [0.0] * 3
    doc['position_controller'] = {'ros__parameters': {
        'controller_type': ctype, 'gain_table': tag, 'position': pos, 'velocity': vel,
        'collective': {'trim_rad': trim_['collective'], 'output_to_blade_pitch': kcol}}}
    return doc


def set_fuzzy(doc, **kw):
    """Apply a ``tuner`` variant's fuzzy changes to a feso_smc document (in place; returned)."""
    fz = doc['attitude_controller']['ros__parameters']['attitude']['fuzzy']
    for k, v in kw.items():
        if k == 'delta_ratio':
            for j in (1, 2, 3):
                b = doc['attitude_controller']['ros__parameters']['attitude'][f'beta{j}']
                fz[f'delta_beta{j}_scale'] = [_r(v * x) for x in b]
        elif k == 'e_scale_ratio':
            z = doc['attitude_controller']['ros__parameters']['attitude']['zeta']
            fz['e_scale'] = [_r(v * x) for x in z]
            fz['de_scale'] = [_r(100.0 * v * x) for x in z]
        else:
            fz[k] = v if k == 'error' else [v] * 3
    return doc


def dump_tuned(doc, header=''):
    """The YAML text of a gain document as the shipped generated files are written."""
    import yaml
    return header + yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=100)


def write_tuned(path, doc, header=''):
    with open(path, 'w', encoding='utf-8') as fh:
        fh.write(dump_tuned(doc, header))


# The headers of the generated files, kept byte for byte (they name the script's command, which
# is still the way to regenerate them; the procedure's code is make_tuned here).
HEADER = """# Tuned gain set {tag} ({ctype}): generated by `python scripts/tune_study.py make-gains`
# (scripts/tune_study.py make_tuned; procedure in docs/results.md, "Tuning procedure"). NOT the
# paper's gains: one rule applied equally to SMC and FESO-SMC (same c, k, epsilon, b0 per channel;
# observer poles all at -k (Han's bandwidth rule in fal's linear zone); SMC dL/dU = -/+ D with D
# the ESO-SMC's measured max |x3_hat| on paper_figure8). K = b0 / b_real and the u limits as the
# Table 6 FESO file (same b0). Cascade: position.output velocity_rate, velocity.output tilt_rate.
"""


SMC_BL_HEADER = """# smc_bl gains, set {tag}: GENERATED from gains_{tag}_smc.yaml (same c, epsilon, k, b0, dL, dU, limits,
# output maps; only controller_type and boundary_layer differ; checked by
# feso_smc_controller_pkg/test/test_core_pinned_laws.py). boundary_layer phi per channel =
# core.gains.boundary_layer_width: phi = (epsilon + (dU - dL)/2) / (0.2 * f_s), i.e. the
# layer bandwidth K/phi at 1/5 of the loop rate (Slotine & Li 1991); f_s = 200 Hz attitude,
# 100 Hz position/velocity (the shipped rates). docs/control.md, "smc_bl".
"""  # noqa: E501 (the header of generated gain files, kept byte for byte)


def smc_bl_from_smc(doc, recipes: Optional[GainRecipes] = None):
    """The smc_bl document of an smc gain document (the boundary-layer rule of docs/control.md,
    at the recipes' ``loop_rate_hz``)."""
    from feso_smc_controller_pkg.core.gains import boundary_layer_width
    rc = recipes or load_recipes()
    out = copy.deepcopy(doc)
    for node in out.values():
        par = node['ros__parameters']
        par['controller_type'] = 'smc_bl'
        for loop in ('attitude', 'position', 'velocity'):
            sec = par.get(loop)
            if sec is None:
                continue
            rate = rc.loop_rate_hz[loop]
            sec['boundary_layer'] = [_r(boundary_layer_width(e, lo, hi, rate), 6) for e, lo, hi in
                                     zip(sec['epsilon'], sec['d_lower'], sec['d_upper'])]
    return out


def make_gains(config_dir, recipes: Optional[GainRecipes] = None):
    """Write gains_<set>_{smc,feso_smc,smc_bl}.yaml of every recipe gain set into
    ``config_dir``; the paths written."""
    rc = recipes or load_recipes()
    paths = []
    for gs in rc.gain_sets:
        tag = gs.name
        for ctype in ('smc', 'feso_smc'):
            doc = make_tuned(ctype, params=gs.params, attitude_only=gs.attitude_only, tag=tag,
                             recipes=rc)
            path = os.path.join(config_dir, f'gains_{tag}_{ctype}.yaml')
            write_tuned(path, doc, HEADER.format(tag=tag, ctype=ctype))
            paths.append(path)
            if ctype == 'smc':
                path = os.path.join(config_dir, f'gains_{tag}_smc_bl.yaml')
                write_tuned(path, smc_bl_from_smc(doc, rc),
                            SMC_BL_HEADER.format(tag=tag) + HEADER.format(tag=tag, ctype='smc'))
                paths.append(path)
    return paths


# --------------------------------------------------------------------------------------
# shipping scripts/tune.sh studies as gain sets
# --------------------------------------------------------------------------------------

def _ship_as_set(study_files, ctype, set_name, config_dir, command):
    """Write a study's gain file for ``ctype`` as ``gains_<set_name>_<ctype>.yaml`` in
    ``config_dir`` (its provenance comments kept, each section's ``gain_table`` = the set, a line
    saying which ``tune_study.py`` command shipped it); returns (written path, source path,
    document, header)."""
    import yaml
    src = study_files.format(controller=ctype)
    with open(src, encoding='utf-8') as fh:
        text = fh.read()
    header = ''.join(ln + '\n' for ln in text.splitlines() if ln.startswith('#'))
    doc = yaml.safe_load(text)
    for node in doc.values():
        node['ros__parameters']['gain_table'] = set_name
    path = os.path.join(config_dir, f'gains_{set_name}_{ctype}.yaml')
    write_tuned(path, doc, header + f'# shipped as gain set {set_name} by `scripts/tune_study.py '
                                    f'{command}` from {src}\n')
    return path, src, doc, header


def ship_study(study_files, set_name, cascade_base, config_dir, controllers):
    """Ship attitude-loop studies of scripts/tune.sh as gain sets (docs/results.md, sec. 8).

    For each controller type: ``gains_<set>_<type>.yaml`` is the study's file as written (its
    provenance comments kept, ``gain_table`` = the set); ``gains_<set6>_<type>.yaml`` (the set's
    name with its first ``5`` replaced by ``6``) has the study's ``attitude_controller`` and the
    ``position_controller`` of the cascade base set (``cascade_base``, e.g. tuned6r: the outer
    loops of the same procedure), with the type's ``controller_type``.
    """
    import yaml

    from feso_smc_controller_pkg.loops import gain_file
    set6 = set_name.replace('5', '6', 1)
    paths = []
    for ctype in controllers:
        path, src, doc, header = _ship_as_set(study_files, ctype, set_name, config_dir, 'ship-study')
        paths.append(path)
        with open(gain_file(cascade_base, ctype), encoding='utf-8') as fh:
            base = yaml.safe_load(fh)
        pos = base['position_controller']
        pos['ros__parameters']['controller_type'] = ctype
        pos['ros__parameters']['gain_table'] = set6
        att = doc['attitude_controller']
        att['ros__parameters']['gain_table'] = set6
        path6 = os.path.join(config_dir, f'gains_{set6}_{ctype}.yaml')
        write_tuned(path6, {'attitude_controller': att, 'position_controller': pos},
                    header + f'# shipped as gain set {set6} by `scripts/tune_study.py ship-study`: '
                             f'attitude_controller from {src},\n# position_controller (outer '
                             f'loops) from the {cascade_base} set of the same procedure\n')
        paths.append(path6)
    return paths


def ship_cascade(study_files, set_name, config_dir, controllers):
    """Ship whole-cascade studies of scripts/tune.sh as gain set ``set_name`` (issue 22):
    ``gains_<set>_<type>.yaml`` is the study's file as written (its provenance comments kept,
    both sections' ``gain_table`` = the set)."""
    return [_ship_as_set(study_files, ctype, set_name, config_dir, 'ship-cascade')[0]
            for ctype in controllers]


def pick_best(candidates, controllers, train_path, profile, out_dir, echo=print):
    """Per controller type, the candidate gain file with the lowest training cost on one
    training set and profile, copied to ``out_dir/gains_<type>.yaml`` (then ship it with
    :func:`ship_cascade`); issue 26, tenth session.

    Why: a study re-run after a change of what it is judged on (the estimator's start) can stop
    by the rule at a point worse, under the new cost, than the point the earlier study shipped
    (the sampler takes another path); shipping the worse one would make a type's verdict a
    property of the sampler's path. So every type ships the best point known under the cost it is
    judged on, by the same rule for every type. ``candidates``: path templates with
    ``{controller}`` (a study's output file, a shipped set's file); each scored by
    :func:`heli_sim_pkg.campaign.tuning.training_cost` (the runs, cost and terms of a study's
    trial). A tie keeps the first. The copy keeps the winner's header and adds a line with every
    candidate's cost. Returns ``[(type, chosen path, {path: cost})]``; a missing candidate file
    is refused naming it."""
    from .tuning import load_training_set, read_text, training_cost
    train = load_training_set(train_path)
    os.makedirs(out_dir, exist_ok=True)
    done = []
    for ctype in controllers:
        paths = [t.format(controller=ctype) for t in candidates]
        for pth in paths:
            if not os.path.isfile(pth):
                raise ValueError(f'--candidates: {pth}: no such gain file (for {ctype})')
        costs = {}
        for pth in paths:
            costs[pth] = training_cost(ctype, pth, train, profile)[0]
            echo(f'pick: {ctype}: {pth}: training cost {costs[pth]:.6g}')
        best = min(paths, key=lambda q: (costs[q], paths.index(q)))
        text = read_text(best)
        listed = '; '.join(f'{q}: {costs[q]:.6g}' for q in paths)
        line = (f'# picked by `scripts/tune_study.py pick` (the lowest training cost on '
                f'{train_path}, profile {profile}, of: {listed}): {best}\n')
        head = ''.join(ln + '\n' for ln in text.splitlines() if ln.startswith('#'))
        body = ''.join(ln + '\n' for ln in text.splitlines() if not ln.startswith('#'))
        with open(os.path.join(out_dir, f'gains_{ctype}.yaml'), 'w', encoding='utf-8') as fh:
            fh.write(head + line + body)
        done.append((ctype, best, costs))
    return done
