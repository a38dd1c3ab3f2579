"""Fair tuning: one optimizer, one budget, one search-space rule for every controller type.

Pure core (Optuna, numpy, PyYAML; Dask only when trials run on a cluster); no rclpy.
docs/campaigns.md ("Tuning") gives the reasons; in short:

- **Search space** (the same rule for every type): for each loop the training set exercises
  (``attitude``; plus ``velocity`` and ``position`` when a training scenario flies the cascade)
  and each gain group the base gain file holds for that loop, one log-uniform multiplier in
  [1/4, 4] scales the group on all three channels (the base's channel ratios are kept):

  ========================  =========================================================  ======
  group                     parameters (power of the multiplier)                       types
  ========================  =========================================================  ======
  ``c``                     ``c`` (sliding-surface slope)                              all
  ``k``                     ``k`` (reaching-law gain)                                  all
  ``epsilon``               ``epsilon`` (reaching-law switching gain)                  all
  ``bound``                 ``d_lower``, ``d_upper`` (the SMC's disturbance bound)      those whose file has them
  ``observer``              ``beta1`` (1), ``beta2`` (2), ``beta3`` (3) and the tuner  those whose file has them
                            steps ``fuzzy.delta_betaJ_scale`` (same powers): the
                            observer bandwidth ω_o (poles (s + ω_o)^3: 3ω, 3ω², ω³)
  ``fuzzy``                 ``fuzzy.delta_beta{1,2,3}_scale`` (the tuner's step)        types that run the tuner
  ``boundary_layer``        ``boundary_layer``                                         files with a nonzero one
  ``acceleration_filter``   ``velocity.acceleration_filter_s`` (a scalar, s; only the  files with a nonzero one
                            ``per_axis_filter`` rule)
  ========================  =========================================================  ======

  A group a type lacks is simply absent. ``b0`` (a unit choice: the output maps are
  K = b0 / b_real), the limits and the trims are not searched.
- **Sampler**: Optuna's TPE (multivariate, constant liar for the parallel batch), seeded; the
  base gain set (every multiplier 1) is enqueued as trial 0, so the result is never worse than
  the base on the training set. Trials are asked and told in batches of ``batch`` (default 4,
  independent of the number of workers), and the sampler is re-seeded from (seed, trial number)
  before every ask: a study is a pure function of (training set, controller, profile, seed,
  trials, batch), whatever the cluster, and a resumed study equals an uninterrupted one.
- **Cost** of a trial: the weighted mean over the training runs (scenario x seed) of
  ``w_ar·att_rms + w_am·att_max + w_pr·pos_rms + w_pm·pos_max + w_act·activity + limit``,
  see :class:`CostWeights`; a diverged run costs ``divergence_penalty·(2 − flown fraction)``.
"""

from __future__ import annotations

import copy
import hashlib
import json
import math
import os
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict, dataclass, field, fields
from pathlib import Path
from typing import Dict, Tuple, Union

import numpy as np
import yaml

from .spec import SpecError, _mapping, _isnum, _read_yaml

__all__ = ['CostWeights', 'TrainingSet', 'TuneResult', 'load_training_set', 'search_space',
           'apply_multipliers', 'search_ranges', 'evaluate_run', 'run_cost', 'training_cost',
           'tune', 'write_gain_file',
           'MULT_LOW', 'MULT_HIGH', 'GROUPS']

MULT_LOW, MULT_HIGH = 0.25, 4.0
"""Range of every multiplier (log-uniform)."""
GROUPS = (('c', (('c', 1),)), ('k', (('k', 1),)), ('epsilon', (('epsilon', 1),)),
          ('bound', (('d_lower', 1), ('d_upper', 1))),
          ('observer', (('beta1', 1), ('beta2', 2), ('beta3', 3),
                        ('fuzzy.delta_beta1_scale', 1), ('fuzzy.delta_beta2_scale', 2),
                        ('fuzzy.delta_beta3_scale', 3))),
          ('fuzzy', (('fuzzy.delta_beta1_scale', 1), ('fuzzy.delta_beta2_scale', 1),
                     ('fuzzy.delta_beta3_scale', 1))),
          ('boundary_layer', (('boundary_layer', 1),)),
          ('acceleration_filter', (('acceleration_filter_s', 1),)),
          ('input_lag', (('input_lag_s', 1),)))
"""Gain groups of the built-in types: (group, ((key, power), ...)). ``boundary_layer`` and
``input_lag`` (the reduced ESO's input-lag model, ``<loop>.input_lag_s``; seventh session) are
searched only where the base file's value is not all zero (a zero scaled stays zero), so no
study of a file without them changes."""
_LOOP_NODE = {'attitude': 'attitude_controller', 'velocity': 'position_controller',
              'position': 'position_controller'}
_TRAIN_FIELDS = ('name', 'description', 'base_gains', 'seeds', 'scenarios', 'cost',
                 'search_space', 'loops')
LOOPS = ('attitude', 'velocity', 'position')
"""The loops of the cascade, inner to outer (a training set's ``loops`` field)."""
SEARCH_SPACES = ('per_loop', 'per_axis', 'per_axis_filter')
"""Search-space rules: ``per_loop`` (one multiplier per loop and group, all three channels:
the studies before issue 22), ``per_axis`` (in the position and velocity loops one multiplier
per group and axis group, ``h`` = channels x, y and ``v`` = channel z; the attitude loop as
``per_loop``) and ``per_axis_filter`` (issue 22 E: ``per_axis`` plus one multiplier on the
velocity loop's ``acceleration_filter_s``, a loop-level scalar, for files whose τ is nonzero: a
zero, the raw difference every bound type flies, scaled stays zero, as ``boundary_layer``).
Only ``per_axis_filter`` searches the filter, so the studies of the other rules are unchanged."""
FILTER_GROUPS = ('acceleration_filter',)
"""Groups searched only by the ``per_axis_filter`` rule (loop-level scalars, never split)."""
AXIS_GROUPS = {'h': (0, 1), 'v': (2,)}
"""Channels of each axis group (position/velocity loops, ``per_axis``)."""
PER_AXIS_LOOPS = ('position', 'velocity')
DEFAULT_MIN_TRIALS = 30
"""Fewest trials before the convergence rule may stop a study (:func:`convergence`)."""
_TRAIN_SCEN = ('scenario', 'duration_s', 'weight', 'plant', 'cost', 'window')
_TRAIN_PLANT = ('flapping_time_constant_s',)
"""Plant fields a training entry may override (``plant:``; issue 22: a training set that spans
rotor lags flies one scenario at several lags)."""


@dataclass(frozen=True)
class CostWeights:
    """Weights of the tuning cost (per training run; docs/campaigns.md).

    Attributes
    ----------
    attitude_rms_weight : float
        Per deg of attitude RMS error (mean over the axes, mean over the scenario's windows).
    attitude_max_weight : float
        Per deg of attitude max |error| (largest axis, mean over the windows).
    position_rms_weight, position_max_weight : float
        Per m, the same for position (trajectory scenarios; 0 in attitude mode).
    activity_weight : float
        Per rad/s of command activity (``tv_per_s`` summed over the 4 channels, whole run).
    limit_penalty : float
        Per unit of the largest ``at_limit_fraction`` above ``limit_allowance``.
    limit_allowance : float
        Share of the run a command may sit at a travel limit without penalty.
    divergence_penalty : float
        A diverged (or failed) run costs ``divergence_penalty * (2 - flown fraction)``.
    """

    attitude_rms_weight: float = 1.0
    attitude_max_weight: float = 0.5
    position_rms_weight: float = 1.0
    position_max_weight: float = 0.5
    activity_weight: float = 0.01
    limit_penalty: float = 100.0
    limit_allowance: float = 0.01
    divergence_penalty: float = 1000.0


@dataclass(frozen=True)
class TrainingSet:
    """A validated training set: runs (scenario x seed) and the cost weights."""

    name: str
    description: str
    base_gains: Union[str, Dict[str, str]]     # one base, or {type: base, 'default': base}
    runs: Tuple[dict, ...]          # {'label', 'scenario' (dict), 'duration_s', 'weight', 'seed', 'cost' (CostWeights)}
    cost: CostWeights
    loops: Tuple[str, ...]
    source_path: str
    sha1: str
    search: str = 'per_loop'


@dataclass
class TuneResult:
    """What :func:`tune` returns."""

    study_name: str
    storage: str
    best_trial: int
    best_cost: float
    best_params: dict
    terms: dict
    out_path: str
    trials_complete: int
    wall_time_s: float
    seconds_per_trial: float = math.nan
    history: list = field(default_factory=list)
    convergence: dict = field(default_factory=dict)


# --------------------------------------------------------------------------------------
# training set
# --------------------------------------------------------------------------------------

def load_training_set(path) -> TrainingSet:
    """Load and validate a training-set YAML (docs/campaigns.md)::

        name: gust_train
        description: one line
        base_gains: tuned5           # shipped set or path template with {controller}
        # or a base per type (issue 22 G): {feso_smc: track6r, default: tracklag8r}
        seeds: [0, 1]                # scenario seeds: every scenario runs once per seed
        scenarios:
          - {scenario: tuned_attitude_gust, duration_s: 8.0, weight: 1.0}
          # an entry's own cost: overrides of the set's weights for this run only (issue 22 E)
          - {scenario: train_helix_climb_ramp, cost: {attitude_rms_weight: 0}}
          # the window its cost reads (default: the mean over all its windows, `evaluation`,
          # the whole run, included), as a campaign family's `window` (seventh session)
          - {scenario: tuned_attitude_gust, window: disturbance}
        cost: {activity_weight: 0.01}   # overrides of CostWeights
        search_space: per_axis       # per_loop (default) or per_axis (SEARCH_SPACES)
        # the loops searched (default: every loop the runs exercise, attitude alone for a set
        # of attitude-mode runs); a cascade re-tuned a stage at a time (issue 22, the seventh
        # session): [attitude] searches the inner loop's gains with the outer loops' held,
        # judged on every run of the set
        loops: [attitude]

    Raises
    ------
    SpecError
        ``<file>: <field>: <reason>``.
    """
    from heli_sim_pkg.world.scenario import ScenarioError, load_scenario, scenario_from_dict
    path = Path(path)
    file = str(path)
    raw = _read_yaml(path, file)

    def c(fld, reason):
        return SpecError(file, fld, reason)

    if not isinstance(raw, dict):
        raise c('', 'the file must hold a mapping of fields')
    _mapping(c, raw, '', _TRAIN_FIELDS)
    for key in ('name', 'description', 'scenarios'):
        if raw.get(key) is None:
            raise c(key, 'required field is missing')
    name = raw['name']
    if not isinstance(name, str) or not name.replace('_', '').isalnum():
        raise c('name', f'expected an identifier, got {name!r}')
    seeds = raw.get('seeds', [0])
    if (not isinstance(seeds, list) or not seeds
            or any(isinstance(s, bool) or not isinstance(s, int) or s < 0 for s in seeds)):
        raise c('seeds', f'expected a non-empty list of integers >= 0, got {seeds!r}')
    if len(set(seeds)) != len(seeds):
        raise c('seeds', f'a seed is given twice: {seeds!r}')
    cost_raw = raw.get('cost') or {}
    names = [f.name for f in fields(CostWeights)]
    _mapping(c, cost_raw, 'cost', names)
    for k, v in cost_raw.items():
        if not _isnum(v) or v < 0:
            raise c(f'cost.{k}', f'expected a number >= 0, got {v!r}')
    cost = CostWeights(**{k: float(v) for k, v in cost_raw.items()})

    def entry_cost(it, fld):
        # a run's own weights: the set's, with the entry's `cost:` overrides (issue 22 E)
        over = it.get('cost')
        if over is None:
            return cost, ''
        _mapping(c, over, f'{fld}.cost', names)
        for k, v in over.items():
            if not _isnum(v) or v < 0:
                raise c(f'{fld}.cost.{k}', f'expected a number >= 0, got {v!r}')
        tag = ''.join(f'+{k}={float(v):g}' for k, v in over.items())
        return CostWeights(**{**asdict(cost), **{k: float(v) for k, v in over.items()}}), tag
    search = raw.get('search_space', 'per_loop')
    if search not in SEARCH_SPACES:
        raise c('search_space', f'expected one of {", ".join(SEARCH_SPACES)}, got {search!r}')
    base = _base_gains_field(raw.get('base_gains', 'tuned5'), path, c)
    scen = raw['scenarios']
    if not isinstance(scen, list) or not scen:
        raise c('scenarios', f'expected a non-empty list, got {scen!r}')
    runs, loops = [], ['attitude']
    for i, it in enumerate(scen):
        fld = f'scenarios[{i}]'
        if isinstance(it, str):
            it = {'scenario': it}
        _mapping(c, it, fld, _TRAIN_SCEN)
        sname = it.get('scenario')
        if sname is None:
            raise c(f'{fld}.scenario', 'required field is missing')
        if isinstance(sname, str) and (sname.endswith(('.yaml', '.yml')) or '/' in sname) \
                and not Path(sname).is_absolute():
            sname = str((path.resolve().parent / sname))
        try:
            sc = load_scenario(sname)
        except ScenarioError as exc:
            raise c(f'{fld}.scenario', str(exc)) from None
        dur = it.get('duration_s')
        if dur is not None and not (_isnum(dur) and dur > 0):
            raise c(f'{fld}.duration_s', f'expected a duration > 0 (s), got {dur!r}')
        w = it.get('weight', 1.0)
        if not _isnum(w) or w <= 0:
            raise c(f'{fld}.weight', f'expected a weight > 0, got {w!r}')
        if sc.mode == 'trajectory':
            loops = ['attitude', 'velocity', 'position']
        doc = sc.to_dict()
        doc.pop('source_path', None)
        over = it.get('plant') or {}
        _mapping(c, over, f'{fld}.plant', _TRAIN_PLANT)
        tag = ''
        for k, v in over.items():
            if not _isnum(v) or v <= 0:
                raise c(f'{fld}.plant.{k}', f'expected a number > 0 (s), got {v!r}')
            doc.setdefault('plant', {})[k] = float(v)
            tag += f'+{k}={float(v):g}'
        if over:
            try:        # the scenario's own rules on the overridden value (e.g. its rate)
                scenario_from_dict(doc, f'{file} ({fld})')
            except ScenarioError as exc:
                raise c(f'{fld}.plant', str(exc)) from None
        run_w, cost_tag = entry_cost(it, fld)
        win = it.get('window')
        if win is not None:
            if not isinstance(win, str) or win not in sc.windows:
                raise c(f'{fld}.window', f'expected a window of scenario {sc.name} '
                                         f'({", ".join(sc.windows)}), got {win!r}')
            end = sc.duration_s if dur is None else min(float(dur), sc.duration_s)
            if sc.windows[win][0] >= end:
                raise c(f'{fld}.window', f'window {win} starts at {sc.windows[win][0]:g} s, '
                                         f'after the run ends ({end:g} s)')
            cost_tag += f'@{win}'
        for s in seeds:
            d = copy.deepcopy(doc)
            d['seed'] = int(s)
            run = {'label': f'{sc.name}{tag}{cost_tag}/s{s}', 'scenario': d,
                   'duration_s': None if dur is None or dur >= sc.duration_s else float(dur),
                   'weight': float(w), 'seed': int(s), 'cost': run_w}
            if win is not None:
                run['window'] = win
            runs.append(run)
    if raw.get('loops') is not None:
        want = raw['loops']
        if (not isinstance(want, list) or not want
                or any(not isinstance(x, str) or x not in LOOPS for x in want)):
            raise c('loops', f'expected a non-empty list of loops from {", ".join(LOOPS)}, '
                             f'got {want!r}')
        if len(set(want)) != len(want):
            raise c('loops', f'a loop is given twice: {want!r}')
        idle = [x for x in want if x not in loops]
        if idle:
            raise c('loops', f'{", ".join(idle)}: no run of the set flies this loop (only '
                             f'trajectory-mode runs fly the velocity and position loops)')
        loops = [x for x in LOOPS if x in want]
    with open(path, 'rb') as fh:
        sha = hashlib.sha1(fh.read()).hexdigest()
    return TrainingSet(name=name, description=str(raw['description']).strip(), base_gains=base,
                       runs=tuple(runs), cost=cost, loops=tuple(loops), source_path=str(path),
                       sha1=sha, search=search)


BASE_DEFAULT = 'default'
"""The key of a ``base_gains`` mapping that names the base of every type without its own."""


def _base_one(base, path, c, fld):
    """One base: a gain-set name or a path template (a relative path is the file's)."""
    if not isinstance(base, str) or not base:
        raise c(fld, f'expected a gain-set name or a path template, got {base!r}')
    if base.endswith(('.yaml', '.yml')) or '/' in base:
        if not Path(base).is_absolute():
            base = str((path.resolve().parent / base))
    return base


def _base_gains_field(base, path, c):
    """The validated ``base_gains`` field: one base for every type (a string), or a mapping
    ``{<controller type>: base, default: base}`` naming a base per type (issue 22 G: one
    training set whose types start from their own newest gain sets). Every key is a known
    controller type or ``default``; a mapping without ``default`` is a base only for the types
    it names (another type is refused when its study starts)."""
    if not isinstance(base, dict):
        return _base_one(base, path, c, 'base_gains')
    from feso_smc_controller_pkg.core.gains import CONTROLLER_TYPES
    if not base:
        raise c('base_gains', 'expected a gain-set name, a path template or a non-empty '
                              'mapping {controller type: base, default: base}, got {}')
    out = {}
    for k, v in base.items():
        if not isinstance(k, str) or (k != BASE_DEFAULT and k not in CONTROLLER_TYPES):
            raise c(f'base_gains.{k}', f'unknown controller type {k!r} (expected one of '
                                       f'{", ".join(CONTROLLER_TYPES)} or {BASE_DEFAULT!r})')
        out[k] = _base_one(v, path, c, f'base_gains.{k}')
    return out


# --------------------------------------------------------------------------------------
# search space and gain documents
# --------------------------------------------------------------------------------------

def base_of(base, controller: str) -> str:
    """The base (a set name or a path template) a training set's ``base_gains`` names for
    ``controller``: the string itself, or the mapping's entry for the type, else its
    ``default``."""
    if not isinstance(base, dict):
        return base
    if controller in base:
        return base[controller]
    if BASE_DEFAULT in base:
        return base[BASE_DEFAULT]
    raise ValueError(f'base_gains: no base for controller {controller} (the mapping names '
                     f'{", ".join(base)} and no {BASE_DEFAULT!r})')


def base_gain_path(base, controller: str) -> str:
    """The base gain file of ``controller``: a shipped set name or a path template, or the
    entry of a per-type mapping (:func:`base_of`)."""
    from feso_smc_controller_pkg.loops import gain_file
    base = base_of(base, controller)
    if base.endswith(('.yaml', '.yml')) or '/' in base:
        p = base.format(controller=controller)
        if not Path(p).is_file():
            raise FileNotFoundError(f'base_gains: no file {p} for controller {controller}')
        return p
    return gain_file(base, controller)


def _section(doc, loop):
    return doc[_LOOP_NODE[loop]]['ros__parameters'].get(loop)


def _get(sec, dotted):
    cur = sec
    for part in dotted.split('.'):
        if not isinstance(cur, dict) or part not in cur:
            return None
        cur = cur[part]
    return cur


def _tuner_enabled(doc, loop, controller):
    from feso_smc_controller_pkg.core.gains import flatten_params, loop_from_params
    params = flatten_params(doc[_LOOP_NODE[loop]]['ros__parameters'])
    try:
        lg = loop_from_params(params, loop, controller, 'base')
    except ValueError:
        return False
    fz = lg.channels[0].fuzzy
    return bool(fz is not None and fz.enabled)


def search_space(doc, controller, loops, per_axis=False, filters=False):
    """Ordered parameter names of the search space for this base file.

    ``<loop>.<group>`` (all three channels), or with ``per_axis`` in the position and velocity
    loops ``<loop>.<group>.h`` (channels x, y) and ``<loop>.<group>.v`` (channel z). With
    ``filters`` (the ``per_axis_filter`` rule) also ``velocity.acceleration_filter`` where the
    base file's ``velocity.acceleration_filter_s`` is nonzero.
    """
    names = []
    plugin = _plugin_type(controller)
    if plugin is not None:
        return _plugin_search_space(doc, plugin, loops, per_axis)
    for loop in loops:
        sec = _section(doc, loop)
        if not isinstance(sec, dict):
            continue
        for group, keys in GROUPS:
            first = _get(sec, keys[0][0])
            if first is None:
                continue
            if group == 'fuzzy' and not _tuner_enabled(doc, loop, controller):
                continue
            if group == 'observer' and not any(_get(sec, k) is not None for k, _ in keys[:3]):
                continue
            if group in ('boundary_layer', 'input_lag') and not any(float(x) != 0.0 for x in first):
                continue
            if group in FILTER_GROUPS:
                if filters and loop == 'velocity' and float(first) > 0.0:
                    names.append(f'{loop}.{group}')
                continue
            if per_axis and loop in PER_AXIS_LOOPS:
                names.extend(f'{loop}.{group}.{ax}' for ax in AXIS_GROUPS)
            else:
                names.append(f'{loop}.{group}')
    return names


def _plugin_type(controller):
    """The plugin type object of ``controller`` (None for a built-in type)."""
    from feso_smc_controller_pkg.plugins.registry import get, is_builtin
    return None if is_builtin(controller) else get(controller)


def _plugin_search_space(doc, ctype, loops, per_axis):
    """A plugin type's search space: every gain its declaration gives a ``tune`` range, in the
    loops the training set exercises, whose base value is not all zero (a zero scaled stays
    zero); per_axis splits 3-channel gains of the position and velocity loops into h / v."""
    names = []
    for loop in loops:
        sec = _section(doc, loop) if loop in ctype.gains else None
        if not isinstance(sec, dict):
            sec = {}
        for g in ctype.gains.get(loop, ()):
            if g.tune is None:
                continue
            v = sec.get(g.name, g.default)
            if v is None:
                continue
            vals = v if isinstance(v, (list, tuple)) else [v]
            if not any(float(x) != 0.0 for x in vals):
                continue
            if per_axis and loop in PER_AXIS_LOOPS and g.size == 3:
                names.extend(f'{loop}.{g.name}.{ax}' for ax in AXIS_GROUPS)
            else:
                names.append(f'{loop}.{g.name}')
    return names


def search_ranges(controller, space):
    """{parameter: (low, high)} multiplier ranges: [MULT_LOW, MULT_HIGH] for the built-in
    types' groups; a plugin type's declared ``tune`` range for its gains."""
    plugin = _plugin_type(controller)
    if plugin is None:
        return {n: (MULT_LOW, MULT_HIGH) for n in space}
    out = {}
    for n in space:
        loop, gname, _ = _split_name(n)
        g = {x.name: x for x in plugin.gains[loop]}[gname]
        out[n] = (float(g.tune[0]), float(g.tune[1]))
    return out


def _split_name(name):
    """(loop, group, channels or None) of a search-space parameter name."""
    parts = name.split('.')
    if len(parts) == 3 and parts[2] in AXIS_GROUPS:
        return parts[0], parts[1], AXIS_GROUPS[parts[2]]
    if len(parts) != 2:
        raise ValueError(f'search space: bad parameter name {name!r}')
    return parts[0], parts[1], None


def _r(x, n=7):
    return float(f'{x:.{n}g}')


def apply_multipliers(base_doc, multipliers, controller, tag):
    """The gain document with every searched group scaled (values rounded to 7 digits)."""
    doc = copy.deepcopy(base_doc)
    plugin = _plugin_type(controller)
    for name, m in multipliers.items():
        loop, group, chans = _split_name(name)
        sec = _section(doc, loop)
        if plugin is not None:
            # a declared gain, scaled alone (power 1), kept within its declared bounds
            g = {x.name: x for x in plugin.gains[loop]}[group]
            if sec is None:
                sec = doc[_LOOP_NODE[loop]]['ros__parameters'][loop] = {}
            vals = sec.get(group, g.default)
            vals = list(vals) if isinstance(vals, (list, tuple)) else [vals]
            lo, hi = g.bounds
            sec[group] = [min(hi, max(lo, _r(float(v) * float(m))))
                          if chans is None or i in chans else v for i, v in enumerate(vals)]
            continue
        for key, power in dict(GROUPS)[group]:
            parent = sec
            parts = key.split('.')
            for p in parts[:-1]:
                parent = parent.get(p) if isinstance(parent, dict) else None
            if not isinstance(parent, dict) or parts[-1] not in parent:
                continue
            f = float(m) ** power
            vals = parent[parts[-1]]
            if group in FILTER_GROUPS:          # a loop-level scalar (seconds)
                parent[parts[-1]] = _r(float(vals) * f)
                continue
            if chans is not None and len(vals) != 3:
                raise ValueError(f'{loop}.{key}: per-axis multiplier {name} needs 3 channel '
                                 f'values, got {vals!r}')
            parent[parts[-1]] = [_r(float(v) * f) if chans is None or i in chans else v
                                 for i, v in enumerate(vals)]
    for node in ('attitude_controller', 'position_controller'):
        if node in doc:
            doc[node]['ros__parameters']['controller_type'] = controller
            doc[node]['ros__parameters']['gain_table'] = tag
    return doc


def _dump(doc):
    return yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=100)


# --------------------------------------------------------------------------------------
# cost
# --------------------------------------------------------------------------------------

def evaluate_run(controller, gains_text, scenario_doc, duration_s=None, window=None):
    """Fly one training run with the gains given as YAML text; the raw terms (dict).

    ``window``: read the error terms in that window of the scenario only (a training entry's
    ``window``), else the mean over all its windows.

    Returns ``{'att_rms', 'att_max', 'pos_rms', 'pos_max' (deg / m, mean over windows),
    'activity' (rad/s, NaN if unavailable), 'limit' (max at_limit_fraction), 'diverged' (bool),
    'flown' (fraction of the run flown), 'error' (str or None), 'wall_time_s', 'sim_time_s'}``.
    """
    from heli_sim_pkg.run.inprocess import run_scenario
    from heli_sim_pkg.world.scenario import scenario_from_dict
    t0 = time.perf_counter()
    fd, tmp = tempfile.mkstemp(prefix='heli_trial_', suffix='.yaml')
    with os.fdopen(fd, 'w', encoding='utf-8') as fh:
        fh.write(gains_text)
    out = {'att_rms': math.nan, 'att_max': math.nan, 'pos_rms': 0.0, 'pos_max': 0.0,
           'activity': math.nan, 'limit': math.nan, 'diverged': False, 'flown': 0.0,
           'error': None, 'sim_time_s': 0.0}
    try:
        sc = scenario_from_dict(scenario_doc, 'training run')
        res = run_scenario(sc, controller, gains=tmp, duration_s=duration_s)
    except Exception as exc:  # noqa: BLE001 - a failed run is a (penalised) cost
        out['error'] = f'{type(exc).__name__}: {exc}'
        out['wall_time_s'] = time.perf_counter() - t0
        return out
    finally:
        os.unlink(tmp)
    dur = sc.duration_s if duration_s is None else min(float(duration_s), sc.duration_s)
    end = float(res.t_s[-1]) if len(res.t_s) else 0.0
    out['sim_time_s'] = end
    out['flown'] = min(1.0, end / dur) if dur > 0 else 0.0
    # a crash (the skids touched the ground, issue 26) costs what a divergence costs
    out['diverged'] = bool(res.diverged) or bool(getattr(res, 'crashed', None))
    # an entry's window only (validated at load; a run that ended before it has none: its
    # terms are NaN, priced as 0, and a diverged run is the divergence penalty anyway)
    wins = (list(res.metrics.values()) if window is None
            else [res.metrics[window]] if window in res.metrics else [])

    def agg(err, stat, red):
        vals = []
        for w in wins:
            m = w.get(err)
            if not m:
                continue
            x = [m[a][stat] for a in m if m[a][stat] is not None and math.isfinite(m[a][stat])]
            if x:
                vals.append(red(x))
        return float(np.mean(vals)) if vals else math.nan

    out['att_rms'] = agg('attitude_deg', 'rms', np.mean)
    out['att_max'] = agg('attitude_deg', 'max_abs', max)
    if sc.mode == 'trajectory':
        out['pos_rms'] = agg('position_m', 'rms', np.mean)
        out['pos_max'] = agg('position_m', 'max_abs', max)
    act = (getattr(res, 'command_activity', None) or {}).get('run') or {}
    if act:
        tv = [(act.get(ch) or {}).get('tv_per_s') for ch in ('collective', 'lon', 'lat', 'tail')]
        lim = [(act.get(ch) or {}).get('at_limit_fraction') for ch in ('collective', 'lon', 'lat', 'tail')]
        out['activity'] = float(sum(x for x in tv if x is not None))
        out['limit'] = float(max((x for x in lim if x is not None), default=math.nan))
    out['wall_time_s'] = time.perf_counter() - t0
    return out


def run_cost(terms, w: CostWeights):
    """(cost, weighted terms) of one training run (see :class:`CostWeights`)."""
    if terms['error'] is not None or terms['diverged']:
        pen = w.divergence_penalty * (2.0 - terms['flown'])
        return pen, {'att_rms': 0.0, 'att_max': 0.0, 'pos_rms': 0.0, 'pos_max': 0.0,
                     'activity': 0.0, 'limit': 0.0, 'divergence': pen}

    def z(x):
        return 0.0 if x is None or not math.isfinite(x) else float(x)
    wt = {'att_rms': w.attitude_rms_weight * z(terms['att_rms']),
          'att_max': w.attitude_max_weight * z(terms['att_max']),
          'pos_rms': w.position_rms_weight * z(terms['pos_rms']),
          'pos_max': w.position_max_weight * z(terms['pos_max']),
          'activity': w.activity_weight * z(terms['activity']),
          'limit': w.limit_penalty * max(0.0, z(terms['limit']) - w.limit_allowance),
          'divergence': 0.0}
    return float(sum(wt.values())), wt


def trial_cost(run_terms, train: TrainingSet):
    """(cost, mean weighted terms, mean raw terms) over the training runs (weighted)."""
    tot_w = sum(r['weight'] for r in train.runs)
    cost, wterms, raw = 0.0, {}, {}
    for r, t in zip(train.runs, run_terms):
        c, wt = run_cost(t, r.get('cost') or train.cost)
        f = r['weight'] / tot_w
        cost += f * c
        for k, v in wt.items():
            wterms[k] = wterms.get(k, 0.0) + f * v
        for k in ('att_rms', 'att_max', 'pos_rms', 'pos_max', 'activity', 'limit'):
            v = t[k]
            raw[k] = raw.get(k, 0.0) + f * (v if v is not None and math.isfinite(v) else 0.0)
    raw['diverged_runs'] = int(sum(bool(t['diverged'] or t['error']) for t in run_terms))
    raw['activity_available'] = all(math.isfinite(t['activity']) for t in run_terms
                                    if not (t['diverged'] or t['error']))
    return float(cost), wterms, raw


def training_runs(train: TrainingSet, profile):
    """[(scenario document, duration_s, window)] of a training set flown on ``profile``, as a
    study flies them."""
    runs = []
    for r in train.runs:
        d = copy.deepcopy(r['scenario'])
        d['plant']['profile'] = profile
        runs.append((d, r['duration_s'], r.get('window')))
    return runs


def training_cost(controller, gain_path, train: TrainingSet, profile):
    """(cost, mean weighted terms, mean raw terms) of a gain file on a training set and
    profile: what a study's trial of those gains would score (the same runs, cost and terms)."""
    text = read_text(gain_path)
    terms = [evaluate_run(controller, text, d, du, win)
             for d, du, win in training_runs(train, profile)]
    return trial_cost(terms, train)


# --------------------------------------------------------------------------------------
# the study
# --------------------------------------------------------------------------------------

def _git_commit():
    try:
        root = Path(__file__).resolve().parents[3]
        return subprocess.run(['git', '-C', str(root), 'describe', '--always', '--dirty'],
                              capture_output=True, text=True, timeout=10).stdout.strip() or 'unknown'
    except Exception:  # noqa: BLE001
        return 'unknown'


def _sampler(seed, trial_number, trials):
    import optuna
    n_startup = min(10, max(2, trials // 4))
    return optuna.samplers.TPESampler(seed=int(seed) * 100003 + int(trial_number),
                                      multivariate=True, constant_liar=True,
                                      n_startup_trials=n_startup)


class _deferred_interrupt:
    """Hold SIGINT/SIGTERM back while a trial is asked (main thread only): a trial stopped
    half-asked has no gain set to evaluate on resume. The signal is delivered on exit."""

    def __enter__(self):
        import signal
        import threading
        self._got, self._old = [], {}
        if threading.current_thread() is not threading.main_thread():
            return self
        for sig in (signal.SIGINT, signal.SIGTERM):
            self._old[sig] = signal.getsignal(sig)
            signal.signal(sig, lambda signum, frame: self._got.append(signum))
        return self

    def __exit__(self, *exc):
        import signal
        for sig, h in self._old.items():
            signal.signal(sig, h)
        if self._got:
            os.kill(os.getpid(), self._got[0])
        return False


def _storage(url):
    import optuna
    if url.startswith('sqlite:') or '://' in url:
        return optuna.storages.RDBStorage(url)
    return url


def write_gain_file(path, doc, provenance: dict):
    """Write the gain document with the provenance as comments (one ``# key: value`` a line)."""
    lines = ['# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the '
             'paper\'s gains.',
             '# One optimizer, one budget and one search-space rule for every controller type '
             '(docs/campaigns.md).']
    for k, v in provenance.items():
        txt = v if isinstance(v, str) else json.dumps(v, sort_keys=True)
        lines.append(f'# {k}: {txt}')
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(path).with_name(f'.{Path(path).name}.tmp')
    tmp.write_text('\n'.join(lines) + '\n' + _dump(doc), encoding='utf-8')
    os.replace(tmp, path)


def convergence(values, tol=0.01):
    """The stop rule of a study: has the best cost improved by less than ``tol`` (relative)
    over the last third of the trials?

    ``values`` are the trial costs in trial-number order (``None``/NaN for a trial without a
    cost). With n trials and m = ceil(2n/3), the best of the first m trials ``best_before`` and
    the best of all n ``best``: ``improvement = (best_before - best) / |best_before|``, and the
    study has converged when ``improvement < tol``. Returns a dict with ``n``, ``m``,
    ``best_before``, ``best``, ``improvement``, ``converged`` and ``curve`` (the best cost after
    each trial).
    """
    curve, best = [], math.inf
    for v in values:
        if v is not None and math.isfinite(v) and v < best:
            best = float(v)
        curve.append(best)
    n = len(curve)
    if n == 0:
        return {'n': 0, 'm': 0, 'best_before': math.nan, 'best': math.nan,
                'improvement': math.nan, 'converged': False, 'curve': []}
    m = max(1, math.ceil(2 * n / 3))
    before, best = curve[m - 1], curve[-1]
    if not math.isfinite(before):
        imp = math.inf if math.isfinite(best) else math.nan
    elif before == 0.0:
        imp = 0.0
    else:
        imp = (before - best) / abs(before)
    return {'n': n, 'm': m, 'best_before': before, 'best': best, 'improvement': imp,
            'converged': bool(imp == imp and imp < tol), 'curve': curve}


def tune(controller, profile, trials, train, out, storage=None, workers=None, seed=0,
         scheduler=None, batch=4, study_name=None, progress=True, _after_tell=None,
         until_converged=None, min_trials=DEFAULT_MIN_TRIALS, export_only=False,
         export_trial=None, export_note=None):
    """Tune ``controller`` on a training set; write the best gains to ``out``.

    Parameters
    ----------
    controller : str
        A controller type (``CONTROLLER_TYPES``).
    profile : str
        Aircraft profile the training runs fly (``ideal``, ``realistic`` or a path).
    trials : int
        Total number of trials of the study (a resumed study runs only the missing ones); with
        ``until_converged`` the maximum.
    train : TrainingSet or path
    out : path
        Gain file to write (a ROS 2 parameter file; both node sections).
    storage : str, optional
        Optuna storage URL (default ``sqlite:///<out without .yaml>.optuna.db``): giving the
        same URL again continues the same study.
    workers : int, optional
        Local Dask cluster size (default all cores; ``0`` = evaluate in this process).
    seed : int
        Sampler seed.
    scheduler : str or distributed.Client, optional
        An existing Dask cluster instead of a local one.
    batch : int
        Trials asked (and evaluated in parallel) per round; part of the study's definition.
    study_name : str, optional
        Default ``<controller>-<profile>-<training set>-s<seed>``.
    progress : bool
        Print one line per trial on stderr.
    until_converged : float, optional
        Stop rule (:func:`convergence`): after each batch, once ``min_trials`` trials are done,
        stop when the best cost has improved by less than this fraction (0.01 = 1 %) over the
        last third of the trials; ``trials`` stays the maximum. The rule only decides when to
        stop asking: the trials are those of the same study without it, so a converged study
        continued with a larger maximum goes on where it stopped.
    min_trials : int
        Fewest trials before the stop rule may stop (default 30).
    export_only : bool
        Run no trial: write the best finished trial of the study (which must exist, made with
        this definition) to ``out``, its header saying how many trials were finished and how
        many asked but unfinished (ignored, not re-evaluated), so a study still running in
        another process, or one stopped before its rule, can be shipped as far as it got
        (issue 22 G). Nothing is written to the study.
    export_trial : int, optional
        With ``export_only``: write this finished trial instead of the best one (a point of the
        study's position-activity front, issue 22 H: ``heli_sim_pkg.campaign.front``); the
        header's ``exported`` line names it and the study's best.
    export_note : dict, optional
        With ``export_only``: more ``# key: value`` header lines (why this trial was chosen).

    Returns
    -------
    TuneResult
    """
    import optuna
    from feso_smc_controller_pkg.core.gains import CONTROLLER_TYPES
    from feso_smc_controller_pkg.loops import load_loops, read_gain_doc
    from .spec import profile_label

    if controller not in CONTROLLER_TYPES:
        raise ValueError(f'--controller: unknown controller {controller!r} '
                         f'(known: {", ".join(CONTROLLER_TYPES)})')
    if not isinstance(train, TrainingSet):
        train = load_training_set(train)
    if int(trials) < 1:
        raise ValueError(f'--trials: must be >= 1, got {trials}')
    if (export_trial is not None or export_note) and not export_only:
        raise ValueError('export_trial/export_note: only with export_only (--export-best)')
    if int(batch) < 1:
        raise ValueError(f'--batch: must be >= 1, got {batch}')
    trials, batch = int(trials), int(batch)
    if until_converged is not None and not (_isnum(until_converged) and until_converged > 0):
        raise ValueError(f'--until-converged: expected a fraction > 0, got {until_converged!r}')
    if int(min_trials) < 1:
        raise ValueError(f'--min-trials: must be >= 1, got {min_trials}')
    min_trials = int(min_trials)
    try:
        base_path = base_gain_path(train.base_gains, controller)
    except ValueError as exc:         # a per-type mapping without this type: name the file
        raise ValueError(f'{train.source_path}: {exc}') from None
    base_doc = read_gain_doc(base_path)
    space = search_space(base_doc, controller, train.loops,
                         per_axis=train.search in ('per_axis', 'per_axis_filter'),
                         filters=train.search == 'per_axis_filter')
    if not space:
        raise ValueError(f'{base_path}: no searchable gain group for {controller}')
    prof = profile
    runs = training_runs(train, prof)
    # validated now (an unknown profile is refused before any trial)
    from heli_sim_pkg.world.scenario import ScenarioError, scenario_from_dict
    for d, _, _ in runs:
        try:
            scenario_from_dict(d, f'{train.source_path} ({d["name"]})')
        except ScenarioError as exc:
            raise ValueError(f'--profile: {exc}') from None
    out = str(out)
    storage = storage or f'sqlite:///{os.path.splitext(os.path.abspath(out))[0]}.optuna.db'
    study_name = study_name or f'{controller}-{profile_label(prof)}-{train.name}-s{seed}'
    definition = {'controller': controller, 'profile': prof, 'train_sha1': train.sha1,
                  'seed': int(seed), 'batch': batch, 'space': space,
                  'range': [MULT_LOW, MULT_HIGH], 'base_gains': read_text(base_path)}
    ranges = search_ranges(controller, space)
    if _plugin_type(controller) is not None:       # its declared ranges define the study
        definition['range'] = {n: list(r) for n, r in ranges.items()}
    def_hash = hashlib.sha1(json.dumps(definition, sort_keys=True).encode()).hexdigest()
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    try:
        st = _storage(storage)
    except Exception as exc:  # noqa: BLE001 - sqlalchemy errors: name the argument
        raise ValueError(f'--storage: cannot open {storage}: {type(exc).__name__}: '
                         f'{str(exc).splitlines()[0]}') from None
    if export_only and study_name not in {x.study_name for x in
                                          optuna.get_all_study_summaries(storage=st)}:
        raise ValueError(f'--export-best: no study {study_name!r} in {storage} to export')
    study = optuna.create_study(study_name=study_name, storage=st, direction='minimize',
                                sampler=_sampler(seed, 0, trials), load_if_exists=True)
    if study.user_attrs.get('definition_sha1') not in (None, def_hash):
        raise ValueError(f'--storage: study {study_name!r} in {storage} was made with another '
                         f'definition (controller, profile, training set, seed, batch or base '
                         f'gains differ): use another --storage or --study')
    if not study.trials and not export_only:
        study.set_user_attr('definition_sha1', def_hash)
        study.set_user_attr('definition', {k: v for k, v in definition.items() if k != 'base_gains'})
        study.enqueue_trial({n: 1.0 for n in space})
    tag = f'tuned_{controller}_{profile_label(prof)}'

    def trial_doc(params):
        return apply_multipliers(base_doc, {n: params[n] for n in space}, controller, tag)

    client = close = None
    if export_only:
        if not any(t.state == optuna.trial.TrialState.COMPLETE
                   for t in study.get_trials(deepcopy=False)):
            raise ValueError(f'--export-best: study {study_name!r} in {storage} has no finished '
                             f'trial to export')
        if export_trial is not None:
            chosen = [t for t in study.get_trials(deepcopy=False) if t.number == export_trial]
            if not chosen or chosen[0].state != optuna.trial.TrialState.COMPLETE:
                raise ValueError(f'--export-trial: study {study_name!r} in {storage} has no '
                                 f'finished trial {export_trial!r}')
    elif not (workers is not None and int(workers) == 0 and scheduler is None):
        from .runner import _open_client
        client, close = _open_client(scheduler, workers)

    def evaluate(batch_trials):
        """[(trial, [run terms])] for trials (frozen or live) in this batch."""
        texts = [_dump(trial_doc(t.params)) for t in batch_trials]
        jobs = [(controller, txt, d, du, win) for txt in texts for d, du, win in runs]
        if client is None:
            res = [evaluate_run(*j) for j in jobs]
        else:
            futs = client.map(evaluate_run, *zip(*jobs), pure=False)
            res = client.gather(futs)
        n = len(runs)
        return [res[i * n:(i + 1) * n] for i in range(len(batch_trials))]

    def tell(trial, run_terms, wall):
        number = trial.number
        cost, wterms, raw = trial_cost(run_terms, train)
        # user attributes first: a finished trial cannot be changed
        for key, val in (('terms', wterms), ('raw', raw), ('wall_time_s', wall),
                         ('runs', [{k: t[k] for k in ('diverged', 'error', 'flown')}
                                   for t in run_terms])):
            study._storage.set_trial_user_attr(trial._trial_id, key, val)
        study.tell(number, cost)
        errs = [t['error'] for t in run_terms if t['error']]
        if progress:
            print(f'trial {number}: cost {cost:.4g} (' + ', '.join(
                f'{k} {v:.3g}' for k, v in wterms.items() if v) + f'), batch {wall:.1f} s'
                + (f'; {len(errs)} run(s) failed: {errs[0]}' if errs else ''),
                file=sys.stderr, flush=True)
        if errs and len(errs) == len(run_terms) and all(
                v == 1.0 for v in trial.params.values()):
            # the base gains cannot even start a run: a set-up error, not a bad trial
            raise ValueError(f'{train.source_path}: the training runs fail with the base gains '
                             f'({base_path}) on profile {prof}: {errs[0]}')
        if _after_tell is not None:
            _after_tell(number)

    t_start = time.perf_counter()
    n_eval = 0
    try:
        TS = optuna.trial.TrialState
        stale = [t for t in study.get_trials(deepcopy=False) if t.state == TS.RUNNING]
        n_unfinished = len(stale)
        if export_only:
            stale = []
        partial = [t for t in stale if set(t.params) != set(space)]
        if partial:
            # asked but not every parameter suggested when the run was stopped (before the
            # asks were made uninterruptible): no gain set to evaluate; told FAIL (no cost),
            # so this study differs from an uninterrupted one by these trials
            print(f'study {study_name}: {len(partial)} trial(s) left half-asked by an '
                  f'interrupted run (trial {", ".join(str(t.number) for t in partial)}: '
                  f'{len(partial[0].params)} of {len(space)} parameters): told as failed',
                  file=sys.stderr, flush=True)
            for t in partial:
                study.tell(t.number, state=TS.FAIL)
            stale = [t for t in stale if t not in partial]
        if stale:
            print(f'study {study_name}: re-evaluating {len(stale)} trial(s) left running by an '
                  f'interrupted run', file=sys.stderr, flush=True)
            t0 = time.perf_counter()
            for t, rt in zip(stale, evaluate(stale)):
                tell(t, rt, time.perf_counter() - t0)
                n_eval += 1

        def n_done():
            return sum(t.state in (TS.COMPLETE, TS.FAIL, TS.PRUNED)
                       for t in study.get_trials(deepcopy=False))

        def conv():
            done_trials = sorted((t for t in study.get_trials(deepcopy=False)
                                  if t.state in (TS.COMPLETE, TS.FAIL, TS.PRUNED)),
                                 key=lambda t: t.number)
            return convergence([t.value if t.state == TS.COMPLETE else None
                                for t in done_trials], until_converged or 0.01)

        def stop_now(n):
            if until_converged is None or n < min_trials:
                return False
            cv = conv()
            if cv['converged'] and progress:
                print(f'study {study_name}: converged after {n} trials (best {cv["best"]:.4g}, '
                      f'{100 * cv["improvement"]:.2f} % better than after trial {cv["m"]}: '
                      f'< {100 * until_converged:g} %)', file=sys.stderr, flush=True)
            return cv['converged']

        done = n_done()
        if progress:
            print(f'study {study_name} ({storage}): {done} of {trials} trials done, space '
                  f'{", ".join(space)}', file=sys.stderr, flush=True)
        while not export_only and done < trials and not stop_now(done):
            k = min(batch, trials - done)
            asked = []
            for _ in range(k):
                with _deferred_interrupt():      # a trial is asked whole or not at all
                    study.sampler = _sampler(seed, len(study.get_trials(deepcopy=False)), trials)
                    tr = study.ask()
                    for n in space:
                        tr.suggest_float(n, *ranges[n], log=True)
                asked.append(tr)
            t0 = time.perf_counter()
            for tr, rt in zip(asked, evaluate(asked)):
                tell(tr, rt, time.perf_counter() - t0)
                n_eval += 1
            done = n_done()
    finally:
        if close is not None:
            close()
    wall = time.perf_counter() - t_start
    best = study.best_trial
    study_best = best
    if export_only and export_trial is not None:
        best = chosen[0]            # found and checked finished above
    doc = trial_doc(best.params)
    provenance = {
        'study': study_name, 'storage': storage, 'trial': best.number,
        'cost': best.value, 'cost_terms': best.user_attrs.get('terms'),
        'raw_terms': best.user_attrs.get('raw'), 'controller': controller,
        'profile': prof, 'training_set': f'{train.source_path} (sha1 {train.sha1[:12]})',
        'training_runs': [r['label'] for r in train.runs], 'trials': trials, 'batch': batch,
        'sampler': 'optuna TPESampler(multivariate, constant_liar), seed ' + str(seed),
        'search_space': {n: list(ranges[n]) for n in space},
        'multipliers': {n: best.params[n] for n in space}, 'base_gains': base_path,
        'cost_weights': asdict(train.cost), 'git_commit': _git_commit(),
    }
    if train.search != 'per_loop':
        provenance['search_space_rule'] = train.search
    if export_only:
        which = ('best' if export_trial is None else
                 f'trial {best.number} (the study\'s best)' if best.number == study_best.number
                 else f'trial {best.number} (not the study\'s best: trial {study_best.number}, '
                      f'cost {study_best.value:.6g})')
        provenance['exported'] = (
            f'{which} of the {n_done()} finished trials, written at '
            f'{time.strftime("%Y-%m-%d %H:%M", time.gmtime())} UTC by --export-best without '
            f'running a trial ({n_unfinished} asked but unfinished then: ignored)')
        for k, v in (export_note or {}).items():
            provenance[k] = v
    if until_converged is not None:
        cv0 = conv()
        provenance['stop_rule'] = (f'best cost improved by < {100 * until_converged:g} % over '
                                   f'the last third of the trials, after >= {min_trials}, at most '
                                   f'{trials}')
        provenance['trials_done'] = cv0['n']
        # the rule's verdict: below its minimum number of trials (a study exported or cut
        # before it) it is not met, whatever the curve says; the curve's figures follow
        met = cv0['converged'] and cv0['n'] >= min_trials
        short = '' if cv0['n'] >= min_trials else f'; fewer than the rule\'s {min_trials} trials'
        provenance['converged'] = (f'{met}: best {cv0["best"]:.6g} after '
                                   f'{cv0["n"]} trials, {cv0["best_before"]:.6g} after '
                                   f'{cv0["m"]} ({100 * cv0["improvement"]:.3f} %{short})')
    write_gain_file(out, doc, provenance)
    load_loops(out, controller)        # the written file loads (refuses a bad one loudly)
    hist = [(t.number, t.value) for t in study.get_trials(deepcopy=False)
            if t.state == optuna.trial.TrialState.COMPLETE]
    cv = conv()
    cv['rule'] = (None if until_converged is None else
                  {'tol': float(until_converged), 'min_trials': min_trials, 'max_trials': trials})
    return TuneResult(study_name=study_name, storage=storage, best_trial=best.number,
                      best_cost=float(best.value), best_params=dict(best.params),
                      terms={'weighted': best.user_attrs.get('terms'),
                             'raw': best.user_attrs.get('raw')},
                      out_path=out, trials_complete=len(hist), wall_time_s=wall,
                      seconds_per_trial=wall / n_eval if n_eval else math.nan, history=hist,
                      convergence=cv)


def read_text(path):
    with open(path, encoding='utf-8') as fh:
        return fh.read()
