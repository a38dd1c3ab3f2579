#!/usr/bin/env python3
"""Outer-loop structure ablation (issue 22): what the paper's outer-loop structure costs.

    python scripts/ablate.py                       # the table of docs/results.md
    python scripts/ablate.py --draws 2 --quick     # a short check (the suite runs a smaller one)
    python scripts/ablate.py --out results/ablate --variants feso_smc/full feso_smc_ro
    python scripts/ablate.py --rotor-lag --gains track6r --draws 8   # issue 22 C: the slow rotor
    python scripts/ablate.py --lag-model --gains tracklag6r --draws 8  # issue 22 D: input-lag model
    python scripts/ablate.py --sensors --gains tracklag7r --draws 6    # issue 22 E: the estimate

Every variant flies, in process, on the shipped code:

- ``realistic_figure8`` (the whole 60-s scenario, realistic aircraft: the controllers read the
  estimate) and
- the first ``--draws`` draws of the ``figure8_variants`` and ``spraying_turbulence`` families of
  the ``fair_comparison_realistic`` campaign (the campaign's own runs: same scenario, seed and
  window, and the campaign's row function ``heli_sim_pkg.campaign.runner.run_one``).

A variant is a controller type with its shipped gain file (``--gains``, default optuna6r) and
a structure edit of that file: the observer order of the position and velocity loops (``full``
the paper's ESO, ``reduced`` x2 measured and only x3 observed: docs/control.md, "Observer
order"), the velocity loop's acceleration filter, fal's zone rule, feed-forward off, the
controllers reading the truth instead of the estimate (the realistic profile without its
sensors: servos, delay and rotor lag kept), per-axis gain factors. ``smc`` with its own file is
the reference.

Per variant and case: the headline position error (the campaign report's: the largest max
|error| over x, y, z, m), the RMS position error (the norm of the per-axis RMS, m) and the
effort (``tv_per_s_sum``: total variation per second of the four blade-pitch commands, rad/s,
heli_sim_pkg/analysis/activity.py); each against smc on the same case (ratios), summarised per
family by the median. Prints the markdown table and writes ``OUT/ablation.json`` and
``OUT/ablation.md``.
"""
import argparse
import copy
import dataclasses
import datetime
import json
import math
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time

import yaml

from feso_smc_controller_pkg.core.fal import fal_zone_rule
from feso_smc_controller_pkg.loops import gain_file

WS = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FIG8 = 'realistic_figure8'
FAMILIES = ('figure8_variants', 'spraying_turbulence')
FAMILY_LABEL = {FIG8: 'realistic_figure8', 'figure8_variants': 'figure-8 draws',
                'spraying_turbulence': 'spraying draws'}


@dataclasses.dataclass(frozen=True)
class Variant:
    """One row of the table: a controller type, its gain file and the structure edits."""

    name: str
    controller: str
    orders: tuple = None          # (position, velocity) observer order; None: the file's
    acceleration_filter_s: float = None
    fal: str = None               # None, 'linear' (λ = 1, same poles) or 'p95' (ζ = innovation)
    feed_forward: bool = True
    truth: bool = False           # the controllers read the truth (no sensors)
    axis_gains: tuple = ()        # ((loop, key, axes, factor), ...)
    note: str = ''
    flapping_lag_s: float = None  # the scenario's rotor lag overridden (None: the case's own)
    input_lag_s: tuple = None     # velocity.input_lag_s (x, y, z), the reduced ESO's input-lag model
    jerk_ff: bool = False         # velocity.jerk_feed_forward: the reference's jerk as ẍ_g
    acceleration_source: str = None   # velocity.acceleration_source; None: the file's


def _v(name, ctype, **kw):
    return Variant(name, ctype, **kw)


# The table of docs/results.md, "Outer-loop structure: ablation"
VARIANTS = [
    _v('smc', 'smc', note='reference'),
    _v('smc/no-ff', 'smc', feed_forward=False),
    _v('eso_smc/full', 'eso_smc', orders=('full', 'full'), note='paper structure'),
    _v('eso_smc/reduced', 'eso_smc', orders=('reduced', 'reduced')),
    _v('feso_smc/full', 'feso_smc', orders=('full', 'full'), note='paper structure'),
    _v('feso_smc/full/truth', 'feso_smc', orders=('full', 'full'), truth=True),
    _v('feso_smc/full/no-ff', 'feso_smc', orders=('full', 'full'), feed_forward=False),
    _v('feso_smc/full/fal-linear', 'feso_smc', orders=('full', 'full'), fal='linear'),
    _v('feso_smc/full/fal-p95', 'feso_smc', orders=('full', 'full'), fal='p95'),
    _v('feso_smc/reduced', 'feso_smc', orders=('reduced', 'reduced')),
    _v('feso_smc_gyro/full', 'feso_smc_gyro', orders=('full', 'full'), note='as shipped'),
    _v('feso_smc_gyro/full/truth', 'feso_smc_gyro', orders=('full', 'full'), truth=True),
    _v('feso_smc_gyro/pos-reduced', 'feso_smc_gyro', orders=('reduced', 'full')),
    _v('feso_smc_gyro/vel-reduced', 'feso_smc_gyro', orders=('full', 'reduced')),
    _v('feso_smc_gyro/reduced', 'feso_smc_gyro', orders=('reduced', 'reduced'),
       acceleration_filter_s=0.0, note='raw acceleration'),
    _v('feso_smc_ro', 'feso_smc_ro', note='as shipped (tau 0.02 s)'),
    _v('feso_smc_ro/truth', 'feso_smc_ro', truth=True),
    _v('feso_smc_ro/no-ff', 'feso_smc_ro', feed_forward=False),
    _v('feso_smc_ro/axis', 'feso_smc_ro',
       axis_gains=(('velocity', ('c', 'epsilon', 'k'), (2,), 4.0),
                   ('position', ('c', 'epsilon', 'k'), (0, 1), 2.0)),
       note='issue 22 hand gains: vertical velocity x4, horizontal position x2'),
]
# --rotor-lag (issue 22 C): why the reduced-order loops lose with a slow rotor. Each row edits
# one gain group of the shipped file (factors on c, k, b0 or the observer's β3: a factor m on β3
# moves the reduced observer's L by m^(1/3), so ×8 doubles it) or the case's rotor lag.
_ATT = (0, 1, 2)
_H = (0, 1)
ROTOR_VARIANTS = [
    _v('smc', 'smc', note='reference'),
    _v('smc/lag-0.05', 'smc', flapping_lag_s=0.05, note="the same draws at the profile's lag"),
    _v('feso_smc_ro', 'feso_smc_ro', note='as shipped'),
    _v('feso_smc_ro/lag-0.05', 'feso_smc_ro', flapping_lag_s=0.05,
       note="the same draws at the profile's lag"),
    _v('feso_smc_ro/acc-raw', 'feso_smc_ro', acceleration_filter_s=0.0,
       note='velocity loop: acceleration unfiltered'),
    _v('feso_smc_ro/acc-0.05', 'feso_smc_ro', acceleration_filter_s=0.05,
       note='velocity loop: acceleration filter 0.05 s'),
    _v('feso_smc_ro/vel-L-x2', 'feso_smc_ro', axis_gains=(('velocity', ('beta3',), _ATT, 8.0),),
       note='velocity observer twice as fast'),
    _v('feso_smc_ro/vel-L-x0.5', 'feso_smc_ro',
       axis_gains=(('velocity', ('beta3',), _ATT, 0.125),), note='velocity observer half as fast'),
    _v('feso_smc_ro/att-L-x0.5', 'feso_smc_ro',
       axis_gains=(('attitude', ('beta3',), _ATT, 0.125),), note='attitude observer half as fast'),
    _v('feso_smc_ro/att-ck-x0.5', 'feso_smc_ro',
       axis_gains=(('attitude', ('c', 'k'), _ATT, 0.5),), note='attitude surface and reaching x0.5'),
    _v('feso_smc_ro/att-b0-x2', 'feso_smc_ro', axis_gains=(('attitude', ('b0',), _ATT, 2.0),),
       note='attitude b0 x2 (command gain halved)'),
    _v('feso_smc_ro/vel-h-ck-x0.5', 'feso_smc_ro',
       axis_gains=(('velocity', ('c', 'k'), _H, 0.5),), note='horizontal velocity c, k x0.5'),
    _v('feso_smc_ro/pos-h-ck-x0.5', 'feso_smc_ro',
       axis_gains=(('position', ('c', 'k'), _H, 0.5),), note='horizontal position c, k x0.5'),
    _v('feso_smc_ro/pos-h-ck-x0.7', 'feso_smc_ro',
       axis_gains=(('position', ('c', 'k'), _H, 0.7),), note='horizontal position c, k x0.7'),
]
ROTOR_FAMILIES = (('fair_comparison_realistic_unseen', 'figure8_slow_rotor_all_axes'),
                  ('fair_comparison_realistic', 'figure8_variants'))
# --lag-model (issue 22 D): structural fixes of the engineered outer loops against the rotor's
# lag, on the gain set given (tracklag6r): the velocity loop's reduced ESO told the lag of its
# command (velocity.input_lag_s, docs/control.md "Input-lag model": a design value, the same for
# every draw), and for comparison the levers of --rotor-lag
_LAG = 0.02 + 1.0 / 24.15871 + 0.05     # the design rule's value for tracklag6r (docs/control.md)
LAG_VARIANTS = [
    _v('smc', 'smc', note='reference'),
    _v('feso_smc_ro', 'feso_smc_ro', note='as shipped'),
    _v('feso_smc_ro/ulag-0.025', 'feso_smc_ro', input_lag_s=(0.025, 0.025, 0.0),
       note='input-lag model 0.025 s (x, y)'),
    _v('feso_smc_ro/ulag-0.05', 'feso_smc_ro', input_lag_s=(0.05, 0.05, 0.0),
       note='input-lag model 0.05 s (x, y)'),
    _v('feso_smc_ro/ulag-0.1', 'feso_smc_ro', input_lag_s=(0.1, 0.1, 0.0),
       note='input-lag model 0.1 s (x, y)'),
    _v('feso_smc_ro/ulag-rule', 'feso_smc_ro', input_lag_s=(_LAG, _LAG, 0.0),
       note=f'input-lag model by the rule, {_LAG:.3f} s (x, y)'),
    _v('feso_smc_ro/ulag-rule-z', 'feso_smc_ro', input_lag_s=(_LAG, _LAG, 0.05),
       note='the rule (x, y) and 0.05 s (z)'),
    _v('feso_smc_ro/ulag-rule/vel-L-x2', 'feso_smc_ro', input_lag_s=(_LAG, _LAG, 0.0),
       axis_gains=(('velocity', ('beta3',), _ATT, 8.0),),
       note='the rule and a twice faster velocity observer'),
    _v('feso_smc_ro/vel-L-x2', 'feso_smc_ro', axis_gains=(('velocity', ('beta3',), _ATT, 8.0),),
       note='velocity observer twice as fast'),
    _v('feso_smc_ro/acc-raw', 'feso_smc_ro', acceleration_filter_s=0.0,
       note='velocity loop: acceleration unfiltered'),
    _v('smc/jerk-ff', 'smc', jerk_ff=True, note="velocity loop: the reference's jerk as feed-forward"),
    _v('feso_smc_ro/jerk-ff', 'feso_smc_ro', jerk_ff=True,
       note="velocity loop: the reference's jerk as feed-forward"),
    _v('feso_smc_ro/jerk-ff/vel-L-x2', 'feso_smc_ro', jerk_ff=True,
       axis_gains=(('velocity', ('beta3',), _ATT, 8.0),),
       note='jerk feed-forward and a twice faster velocity observer'),
    _v('feso_smc_ro/jerk-ff/ulag-rule', 'feso_smc_ro', jerk_ff=True, input_lag_s=(_LAG, _LAG, 0.0),
       note='jerk feed-forward and the input-lag model'),
]
LAG_FAMILIES = (('fair_comparison_realistic', 'figure8_variants'),
                ('fair_comparison_realistic', 'spraying_turbulence'),
                ('fair_comparison_realistic_unseen', 'figure8_slow_rotor_all_axes'))
FAMILY_LABEL['figure8_slow_rotor_all_axes'] = 'slow-rotor figure-8 draws (unseen)'
# --sensors (issue 22 E): what the estimate costs each law on the draws of --lag-model. The
# `truth` rows fly the realistic profile without its sensors and estimator (rotor lag, delay and
# servos kept); the other rows the levers the estimate's noise limits (the acceleration filter,
# the velocity observer's speed), each on the estimate and on the truth.
SENSOR_VARIANTS = [
    _v('smc', 'smc', note='reference'),
    _v('smc/truth', 'smc', truth=True, note='the controllers read the truth'),
    _v('feso_smc_ro', 'feso_smc_ro', note='as shipped'),
    _v('feso_smc_ro/truth', 'feso_smc_ro', truth=True, note='the controllers read the truth'),
    _v('feso_smc_ro/acc-0.01', 'feso_smc_ro', acceleration_filter_s=0.01,
       note='acceleration filter 0.01 s'),
    _v('feso_smc_ro/vel-L-x2', 'feso_smc_ro', axis_gains=(('velocity', ('beta3',), _ATT, 8.0),),
       note='velocity observer twice as fast'),
    _v('feso_smc_ro/vel-L-x2/truth', 'feso_smc_ro', truth=True,
       axis_gains=(('velocity', ('beta3',), _ATT, 8.0),),
       note='velocity observer twice as fast, on the truth'),
    _v('feso_smc_ro/vel-h-ck-x2', 'feso_smc_ro', axis_gains=(('velocity', ('c', 'k'), _H, 2.0),),
       note='horizontal velocity c, k x2'),
    _v('feso_smc_ro/vel-h-ck-x2/truth', 'feso_smc_ro', truth=True,
       axis_gains=(('velocity', ('c', 'k'), _H, 2.0),),
       note='horizontal velocity c, k x2, on the truth'),
    # issue 22 F: the velocity loop's acceleration measured (HeliState.acceleration_ground: the
    # estimator's R·f_b + g − b̂; on the truth rows the plant's), the same gains
    _v('smc/acc-measured', 'smc', acceleration_source='measured',
       note='velocity loop: the measured acceleration'),
    _v('smc/acc-measured/truth', 'smc', acceleration_source='measured', truth=True,
       note='the measured acceleration, on the truth'),
    _v('smc/acc-measured/acc-0.02', 'smc', acceleration_source='measured',
       acceleration_filter_s=0.02, note='the measured acceleration, filter 0.02 s'),
    _v('feso_smc_ro/acc-measured', 'feso_smc_ro', acceleration_source='measured',
       note='velocity loop: the measured acceleration'),
    _v('feso_smc_ro/acc-measured/truth', 'feso_smc_ro', acceleration_source='measured',
       truth=True, note='the measured acceleration, on the truth'),
    _v('feso_smc_ro/acc-measured/acc-0.01', 'feso_smc_ro', acceleration_source='measured',
       acceleration_filter_s=0.01, note='the measured acceleration, filter 0.01 s'),
    _v('feso_smc_ro/acc-measured/acc-0.05', 'feso_smc_ro', acceleration_source='measured',
       acceleration_filter_s=0.05, note='the measured acceleration, filter 0.05 s'),
]
QUICK = ('smc', 'feso_smc/full', 'feso_smc/reduced', 'feso_smc_gyro/full', 'feso_smc_ro',
         'feso_smc_ro/truth', 'feso_smc_ro/no-ff', 'feso_smc/full/fal-linear')


def truth_profile(out_dir):
    """The realistic profile without its sensors and estimator (the controllers read the
    truth; rotor lag, delay and servos kept): a profile file in ``out_dir``."""
    src = os.path.join(WS, 'heli_sim_pkg', 'config', 'profile_realistic.yaml')
    doc = yaml.safe_load(open(src, encoding='utf-8'))
    doc.pop('sensors', None)
    doc.pop('estimator', None)
    doc['name'] = 'realistic_truth'
    doc['description'] = 'the realistic profile without sensors (ablation: the truth)'
    path = os.path.join(out_dir, 'profile_realistic_truth.yaml')
    with open(path, 'w', encoding='utf-8') as fh:
        yaml.safe_dump(doc, fh, sort_keys=False)
    return path


def _loops(doc):
    return {'attitude': doc['attitude_controller']['ros__parameters']['attitude'],
            'position': doc['position_controller']['ros__parameters']['position'],
            'velocity': doc['position_controller']['ros__parameters']['velocity']}


def edited_gains(variant, gains, out_dir, innovations=None):
    """The variant's gain file (a copy of the type's shipped file with its edits), its path."""
    src = gain_file(gains, variant.controller)
    doc = yaml.safe_load(open(src, encoding='utf-8'))
    loops = _loops(doc)
    if variant.orders is not None:
        for loop, order in zip(('position', 'velocity'), variant.orders):
            loops[loop]['observer_order'] = order
    if variant.acceleration_filter_s is not None:
        loops['velocity']['acceleration_filter_s'] = variant.acceleration_filter_s
    if not variant.feed_forward:
        loops['position']['feed_forward'] = False
    if variant.input_lag_s is not None:
        loops['velocity']['input_lag_s'] = [float(x) for x in variant.input_lag_s]
    if variant.jerk_ff:
        loops['velocity']['jerk_feed_forward'] = True
    if variant.acceleration_source is not None:
        loops['velocity']['acceleration_source'] = variant.acceleration_source
    for loop, keys, axes, factor in variant.axis_gains:
        for key in keys:
            loops[loop][key] = [v * factor if i in axes else v for i, v in enumerate(loops[loop][key])]
    if variant.fal is not None:
        for loop in ('position', 'velocity'):
            L = loops[loop]
            for i in range(3):
                zeta_new = None
                if variant.fal == 'p95':
                    zeta_new = max(L['zeta'][i], innovations[loop][i])
                b2, b3, z, l1, l2 = fal_zone_rule(L['beta2'][i], L['beta3'][i], L['zeta'][i],
                                                  L['lambda1'][i], L['lambda2'][i], zeta_new)
                f = L.get('fuzzy') or {}
                for key, new in (('beta2', b2), ('beta3', b3)):
                    scale = f'delta_{key}_scale'     # the tuner's step keeps its relative size
                    if scale in f:
                        f[scale][i] = f[scale][i] * new / L[key][i]
                    L[key][i] = new
                L['zeta'][i], L['lambda1'][i], L['lambda2'][i] = z, l1, l2
    path = os.path.join(out_dir, f'gains_{variant.name.replace("/", "_")}.yaml')
    with open(path, 'w', encoding='utf-8') as fh:
        fh.write(f'# ablation variant {variant.name} of {src}\n')
        yaml.safe_dump(doc, fh, sort_keys=False)
    return path


def innovations_p95(gains_path, controller, duration_s):
    """95th percentile of |x̂1 − y| per outer loop and axis on realistic_figure8 (the
    expected innovation of fal's zone rule)."""
    import numpy as np

    from heli_sim_pkg.run.inprocess import run_scenario
    res = run_scenario(FIG8, controller, gains=gains_path, duration_s=duration_s)
    i1, im = 2, 1         # TEL_FIELDS: x1_hat, measurement
    out = {}
    for loop, names in (('position', ('x', 'y', 'z')), ('velocity', ('vx', 'vy', 'vz'))):
        out[loop] = [float(np.percentile(np.abs(res.telemetry[n][:, i1] - res.telemetry[n][:, im]),
                                         95)) for n in names]
    return out


def _headline(row):
    if row['status'] != 'ok':
        return math.inf
    return max(row[f'position_max_abs_error_m_{a}'] for a in 'xyz')


def _rms(row):
    if row['status'] != 'ok':
        return math.inf
    return math.sqrt(sum(row[f'position_rms_error_m_{a}'] ** 2 for a in 'xyz'))


def cases(draws, duration_s, families=None):
    """(case id, family, campaign Run or None for realistic_figure8). ``families``: (spec,
    family) pairs instead of realistic_figure8 and the fair comparison's two families."""
    from heli_sim_pkg.campaign.spec import load_spec
    if families is None:
        out = [(FIG8, FIG8, None)]
        families = tuple(('fair_comparison_realistic', f) for f in FAMILIES)
    else:
        out = []
    specs = {}
    for spec_name, fam in families:
        spec = specs.setdefault(spec_name, load_spec(spec_name))
        runs = sorted((r for r in spec.runs if r.family == fam and r.controller == 'smc'),
                      key=lambda r: r.replicate)[:draws]
        out += [(f'{fam}/r{r.replicate:03d}', fam, r) for r in runs]
    return out


def fly(variant, gains_path, case, truth_path, duration_s):
    """One run: its campaign-style row (the campaign's row function for the draws)."""
    from heli_sim_pkg.campaign.runner import run_one
    from heli_sim_pkg.campaign.spec import Run
    _cid, _fam, run = case
    if run is None:       # realistic_figure8 as a one-off Run of the same row function
        from heli_sim_pkg.world.scenario import load_scenario
        sc = load_scenario(FIG8).to_dict()
        run = Run(0, FIG8, '', FIG8, FIG8, FIG8, variant.controller, 'ablation', gains_path,
                  'realistic', 0, sc.get('seed', 0), None, sc, {}, os.path.join(WS, 'heli_sim_pkg',
                                                                              'scenarios'))
    scen = copy.deepcopy(run.scenario)
    if variant.flapping_lag_s is not None:
        scen.setdefault('plant', {})['flapping_time_constant_s'] = variant.flapping_lag_s
    if truth_path is not None:
        scen.setdefault('plant', {})['profile'] = truth_path
    if duration_s is not None:
        from heli_sim_pkg.campaign.spec import truncate_scenario
        scen = truncate_scenario(scen, duration_s)
    run = dataclasses.replace(run, controller=variant.controller, gains_file=gains_path,
                              gains_text='', scenario=scen)
    if run.window != 'evaluation' and run.window not in (scen.get('windows') or {}):
        run = dataclasses.replace(run, window='evaluation')     # a cut run lost its window
    row = run_one(run, 'ablation')
    if row['status'] == 'error':
        raise RuntimeError(f'{variant.name} on {case[0]}: {row["error"]}')
    return {'max_m': _headline(row), 'rms_m': _rms(row), 'effort': row['tv_per_s_sum'],
            'status': row['status']}


def _median(xs):
    xs = [x for x in xs if not math.isnan(x)]
    return statistics.median(xs) if xs else math.nan


def summarise(results, case_list):
    """Per variant and family: median ratios against smc on the same cases."""
    ref = results['smc']
    table = {}
    for name, per_case in results.items():
        fams = {}
        for cid, fam, _run in case_list:
            r, s = per_case[cid], ref[cid]
            f = fams.setdefault(fam, {'max': [], 'rms': [], 'effort': [], 'diverged': 0,
                                      'max_m': [], 'rms_m': []})
            f['max'].append(r['max_m'] / s['max_m'])
            f['rms'].append(r['rms_m'] / s['rms_m'])
            f['effort'].append(r['effort'] / s['effort'])
            f['max_m'].append(r['max_m'])
            f['rms_m'].append(r['rms_m'])
            f['diverged'] += r['status'] != 'ok'
        table[name] = {fam: {'n': len(f['max']), 'max_ratio': _median(f['max']),
                             'rms_ratio': _median(f['rms']), 'effort_ratio': _median(f['effort']),
                             'max_m': _median(f['max_m']), 'rms_m': _median(f['rms_m']),
                             'diverged': f['diverged']} for fam, f in fams.items()}
    return table


def _fmt(x, nd=2):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return '—'
    if math.isinf(x):
        return 'div.'
    return f'{x:.{nd}f}' if abs(x) >= 0.01 or x == 0 else f'{x:.2g}'


def markdown(table, variants, fams, header):
    lines = [header, '',
             '| variant | note | ' + ' | '.join(
                 f'{FAMILY_LABEL[f]}: max / RMS / effort ×smc' for f in fams) + ' |',
             '| --- | --- | ' + ' | '.join('---' for _ in fams) + ' |']
    for v in variants:
        cells = []
        for f in fams:
            t = table[v.name][f]
            if v.name == 'smc':
                cells.append(f'{_fmt(t["max_m"], 3)} m / {_fmt(t["rms_m"], 3)} m / 1')
            else:
                div = f' ({t["diverged"]} div.)' if t['diverged'] else ''
                cells.append(f'{_fmt(t["max_ratio"])} / {_fmt(t["rms_ratio"])} / '
                             f'{_fmt(t["effort_ratio"])}{div}')
        lines.append(f'| {v.name} | {v.note} | ' + ' | '.join(cells) + ' |')
    return '\n'.join(lines)


def measure_acceleration(taus=(0.01, 0.02, 0.05, 0.1), controller='feso_smc_ro', gains='optuna6r'):
    """The velocity loop's measured x2 (the acceleration) from what the flight computer has, on
    realistic_figure8 (60 s), against the truth's mean acceleration over each 100-Hz loop period
    (Δv_true/T): the raw difference of the estimate's velocity (what the loop differentiates),
    its first-order low-pass, and the estimator's specific force plus gravity rotated to NED
    (R(φ̂, θ̂, ψ̂)·f_imu + g), and since issue 22 F the estimate's acceleration_ground
    (R·f + g − b̂, what the loop reads with ``acceleration_source: measured``). RMS and max
    |error| per NED axis, m/s², after the first second. Returns the table's lines."""
    import numpy as np

    from heli_sim_pkg.run.inprocess import run_scenario
    g0 = 9.80665
    rec = []

    def recorder(step, outputs, reference, disturbance, setpoint, att, pos, command, estimate,
                 layer):
        phi, th, psi = estimate['euler_rad']
        cf, sf, ct, st, cp, sp = (math.cos(phi), math.sin(phi), math.cos(th), math.sin(th),
                                  math.cos(psi), math.sin(psi))
        R = np.array([[ct * cp, sf * st * cp - cf * sp, cf * st * cp + sf * sp],
                      [ct * sp, sf * st * sp + cf * cp, cf * st * sp - sf * cp],
                      [-st, sf * ct, cf * ct]])
        rec.append((outputs['velocity_ned_m_s'], estimate['velocity_ned_m_s'],
                    R @ np.asarray(layer.last_imu[1]) + np.array([0.0, 0.0, g0]),
                    estimate['accel_ned_m_s2'], outputs['accel_ned_m_s2']))
    run_scenario(FIG8, controller, gains=gains, recorder=recorder)
    vt, ve, sf_ned, a_meas, a_truth = (np.array([r[i] for r in rec]) for i in range(5))
    dt = 0.01                                  # the position loop's period (every 2nd state)
    a_true = np.diff(vt[::2], axis=0) / dt
    a_raw = np.diff(ve[::2], axis=0) / dt
    n = len(a_true)
    a_sf = 0.5 * (sf_ned[1:-1:2][:n] + sf_ned[2::2][:n])   # the two IMU samples of the period

    def lowpass(x, tau):
        y, gain = np.zeros_like(x), 1.0 - math.exp(-dt / tau)
        for i in range(1, len(x)):
            y[i] = y[i - 1] + gain * (x[i] - y[i - 1])
        return y
    rows = [('raw difference of the estimated velocity (tau 0)', a_raw)]
    rows += [(f'low-pass of that difference, tau {tau:g} s', lowpass(a_raw, tau)) for tau in taus]
    rows += [(f'(the truth itself low-passed, tau {tau:g} s: the lag alone)', lowpass(a_true, tau))
             for tau in taus]
    rows += [('specific force + g, rotated to NED (estimator attitude)', a_sf)]
    # issue 22 F: HeliState.acceleration_ground of the estimate (R·f + g − b̂), what the loop
    # reads with acceleration_source: measured: its sample at the loop's step, and filtered
    a_m = a_meas[2::2][:n]
    rows += [('acceleration_ground of the estimate (R f + g - b), at the loop step', a_m)]
    rows += [(f'  the same, low-pass tau {tau:g} s', lowpass(a_m, tau)) for tau in taus[:2]]
    rows += [('(acceleration_ground of the truth, at the loop step)', a_truth[2::2][:n])]
    lines = ['| acceleration source | RMS error N / E / D (m/s²) | max error N / E / D (m/s²) |',
             '| --- | --- | --- |']
    keep = slice(100, None)
    for name, a in rows:
        e = (a - a_true)[keep]
        rms, mx = np.sqrt((e ** 2).mean(axis=0)), np.abs(e).max(axis=0)
        lines.append(f'| {name} | ' + ' / '.join(f'{x:.3f}' for x in rms) + ' | '
                     + ' / '.join(f'{x:.2f}' for x in mx) + ' |')
    tr = np.sqrt((a_true[keep] ** 2).mean(axis=0))
    lines.append('| (the true acceleration itself, RMS) | ' + ' / '.join(f'{x:.3f}' for x in tr)
                 + ' | |')
    return lines


def _git_commit():
    try:
        return subprocess.run(['git', '-C', WS, 'rev-parse', '--short', 'HEAD'], capture_output=True,
                              text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return 'unknown'


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--gains', default='optuna6r', help='gain set of every type (default optuna6r)')
    ap.add_argument('--draws', type=int, default=6,
                    help='draws per campaign family (default 6; 0: realistic_figure8 only)')
    ap.add_argument('--duration', type=float, default=None,
                    help='cut every run to this many seconds (a short check; default: whole runs)')
    ap.add_argument('--quick', action='store_true', help=f'only the variants {", ".join(QUICK)}')
    ap.add_argument('--variants', nargs='+', default=None, help='variant names (default: all)')
    ap.add_argument('--out', default=os.path.join(WS, 'results', 'ablate'), help='output directory')
    ap.add_argument('--rotor-lag', action='store_true',
                    help='instead of the structure table: why the reduced-order loops lose with a '
                         'slow rotor (the unseen slow-rotor figure-8 draws and the fair '
                         "comparison's figure-8 draws; variants ROTOR_VARIANTS; docs/results.md)")
    ap.add_argument('--lag-model', action='store_true',
                    help='instead: the velocity loop\'s input-lag model and the levers of '
                         '--rotor-lag on the fair comparison\'s figure-8 and spraying draws and '
                         'the unseen slow-rotor figure-8 (variants LAG_VARIANTS; issue 22 D)')
    ap.add_argument('--sensors', action='store_true',
                    help='instead: what the estimate costs each law (truth rows) and the levers '
                         'its noise limits, on the draws of --lag-model (variants '
                         'SENSOR_VARIANTS; issue 22 E)')
    ap.add_argument('--acceleration', action='store_true',
                    help='instead: the velocity loop\'s acceleration sources against the truth '
                         '(docs/control.md, "Observer order")')
    args = ap.parse_args(argv)
    if args.acceleration:
        print('\n'.join(measure_acceleration()))
        return 0
    if args.draws < 0:
        ap.error(f'--draws: must be >= 0, got {args.draws}')
    if args.duration is not None and not args.duration > 0:
        ap.error(f'--duration: must be > 0, got {args.duration}')
    if sum((args.rotor_lag, args.lag_model, args.sensors)) > 1:
        ap.error('--rotor-lag, --lag-model and --sensors: choose one table')
    table_variants = (ROTOR_VARIANTS if args.rotor_lag else LAG_VARIANTS if args.lag_model
                      else SENSOR_VARIANTS if args.sensors else VARIANTS)
    families = (ROTOR_FAMILIES if args.rotor_lag else LAG_FAMILIES
                if args.lag_model or args.sensors else None)
    names = {v.name for v in table_variants}
    wanted = args.variants or (QUICK if args.quick and table_variants is VARIANTS
                               else [v.name for v in table_variants])
    unknown = [w for w in wanted if w not in names]
    if unknown:
        ap.error(f'--variants: unknown {unknown} (known: '
                 f'{", ".join(v.name for v in table_variants)})')
    variants = [v for v in table_variants if v.name in wanted or v.name == 'smc']
    os.makedirs(args.out, exist_ok=True)
    t0 = time.time()
    case_list = cases(args.draws, args.duration, families)
    fams = [f for f in (FIG8,) + FAMILIES + tuple(f for _s, f in ROTOR_FAMILIES)
            if any(c[1] == f for c in case_list)]
    fams = list(dict.fromkeys(fams))
    results, files = {}, {}
    with tempfile.TemporaryDirectory(prefix='ablate_') as tmp:
        truth = truth_profile(tmp)
        innov = None
        for v in variants:
            if v.fal == 'p95' and innov is None:
                base = edited_gains(dataclasses.replace(v, fal=None), args.gains, tmp)
                innov = innovations_p95(base, v.controller, args.duration)
            path = edited_gains(v, args.gains, tmp, innov)
            files[v.name] = open(path, encoding='utf-8').read()
            results[v.name] = {c[0]: fly(v, path, c, truth if v.truth else None, args.duration)
                               for c in case_list}
            print(f'  {v.name}: done ({time.time() - t0:.0f} s)', file=sys.stderr, flush=True)
    table = summarise(results, case_list)
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')
    n = {f: sum(c[1] == f for c in case_list) for f in fams}
    header = (('Rotor-lag ablation' if args.rotor_lag else 'Input-lag model ablation'
               if args.lag_model else 'Sensor ablation' if args.sensors
               else 'Outer-loop structure ablation')
              + f', {stamp}, commit {_git_commit()}, gains '
              f'{args.gains}; cases: ' + ', '.join(f'{FAMILY_LABEL[f]} ({n[f]})' for f in fams)
              + (f'; runs cut to {args.duration:g} s' if args.duration else '')
              + '. smc row: its median max and RMS position error (m); other rows: median '
              'ratios to smc on the same cases (max |error|, RMS error, effort tv_per_s_sum).')
    md = markdown(table, variants, fams, header)
    host = (f'host: {platform.node()} {platform.machine()} {os.cpu_count()} cpus, load '
            f'{" ".join(f"{x:.2f}" for x in os.getloadavg())}, python {platform.python_version()}; '
            f'{time.time() - t0:.0f} s wall')
    print(md)
    print(host)
    with open(os.path.join(args.out, 'ablation.md'), 'w', encoding='utf-8') as fh:
        fh.write(md + '\n\n' + host + '\n')
    with open(os.path.join(args.out, 'ablation.json'), 'w', encoding='utf-8') as fh:
        json.dump({'header': header, 'host': host, 'gains': args.gains, 'draws': args.draws,
                   'duration_s': args.duration, 'innovations_p95': innov,
                   'variants': [dataclasses.asdict(v) for v in variants],
                   'cases': [c[0] for c in case_list], 'results': results, 'table': table,
                   'gain_files': files}, fh, indent=1, sort_keys=True,
                  default=lambda o: None if isinstance(o, float) and math.isnan(o) else str(o))
    return 0


if __name__ == '__main__':
    sys.exit(main())
