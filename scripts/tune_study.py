#!/usr/bin/env python3
"""Batch runs, the tuned gain sets and the SMC vs FESO-SMC study (docs/results.md).

    python scripts/tune_study.py tau     # flapping-lag sweep on paper_attitude_gust
    python scripts/tune_study.py make-gains [--config-dir DIR]   # writes gains_tuned{5,6}{,r}_*.yaml
    python scripts/tune_study.py ship-study --set optuna5r --cascade-base tuned6r \
        --study-files 'results/tune/gains_attitude_{controller}_realistic.yaml'
        # ships the scripts/tune.sh results: gains_<set>_<type>.yaml (the study's file) and
        # gains_<set with 6>_<type>.yaml (its attitude loop + the cascade base's outer loops)
    python scripts/tune_study.py ship-cascade --set track6r \
        --study-files 'results/tune22/gains_{controller}_realistic.yaml'
        # ships whole-cascade studies as they are: gains_<set>_<type>.yaml (issue 22)
    python scripts/tune_study.py verdict DIR [DIR ...]   # issue 22's targets from campaign tables
    python scripts/tune_study.py tuner [--out DIR]   # why FESO does not beat SMC: option sweep

Batches (scenarios x controllers) are ``scripts/run_batch.sh``; ``tau`` and ``tuner`` are
batches too (heli_sim_pkg.campaign.batch, on the campaign's Dask runner): ``tau`` writes
``DIR/metrics.md`` and ``DIR/metrics.csv`` as run_batch.sh does, both ``DIR/results.parquet``.
"""
import argparse
import json
import math
import os
import sys

# ---- tuned gain sets: ONE procedure for SMC and FESO-SMC (docs/results.md, "Tuning procedure")
G_M_S2 = 9.80665
# unit choices (b0 only scales u, since every output map is K = b0 / b_real): Table 6 FESO-SMC b0
B0 = {'attitude': [1.15, 0.32, 0.65], 'velocity': [7.21, 9.35, 1.27], 'position': [2.41, 0.79, 0.92]}
ZETA = {'attitude': [0.005, 0.01, 0.01], 'velocity': [0.01, 0.01, 0.01],
        'position': [0.01, 0.01, 0.01]}
B_REAL, TRIM, LIMITS = {}, {}, {}


def _identify():
    """b_real (quasi-steady), hover trims and blade-pitch limits from heli_sim_pkg.plant (30 kg)."""
    if B_REAL:
        return
    from heli_sim_pkg.plant import control_effectiveness, load_params, trim_hover
    p = load_params()
    trim = trim_hover(p, position_ned=(0.0, 0.0, -10.0))
    B_REAL.update(control_effectiveness(p, trim).quasi_steady)
    col, lon, lat, tail = trim.inputs
    TRIM.update({'lat': _r(lat), 'lon': _r(lon) if abs(lon) > 1e-12 else 0.0, 'tail': _r(tail),
                 'collective': _r(col)})
    LIMITS.update({'lat': (-p.lat_cyclic_max_rad, p.lat_cyclic_max_rad),
                   'lon': (-p.lon_cyclic_max_rad, p.lon_cyclic_max_rad),
                   'tail': (p.tail_collective_min_rad, p.tail_collective_max_rad)})
# Disturbance bound D per channel (x3 units) for the SMC's dL = -D, dU = +D, see make_tuned.
# D = max |x3_hat| of the ESO-SMC run of the same set on paper_figure8 (60 s), rounded up to
# 2 significant digits (measured: attitude 34.66/25.25/29.16 rad/s^2, position 0.027/0.063/0.21
# m/s^2, velocity 2.669/6.357/14.10 m/s^3).
TUNED = {'omega_att': 50.0, 'sigma': 5.0, 'k_ratio': 2.0, 'eps_ratio': 0.01, 'rho_obs': 1.0,
         'd_attitude': [35.0, 26.0, 30.0], 'd_velocity': [2.7, 6.4, 15.0],
         'd_position': [0.027, 0.064, 0.21],
         'tilt_rate_max': 1.0, 'accel_max': [3.0, 3.0, 2.0], 'collective_rate_max': 0.5}


def _r(x, n=7):
    return float(f'{x:.{n}g}')


def _channel_gains(loop, omega, p, ctype, d_bound):
    """c = ω, k = k_ratio·ω, ε = eps_ratio·k; β by Han's bandwidth rule in fal's linear zone."""
    c = [_r(omega)] * 3
    k = [_r(p['k_ratio'] * omega)] * 3
    eps = [_r(p['eps_ratio'] * p['k_ratio'] * omega)] * 3
    sec = {'c': c, 'epsilon': eps, 'k': k, 'b0': list(B0[loop])}
    if ctype == 'smc':
        sec['d_lower'] = [_r(-d) for d in d_bound]
        sec['d_upper'] = [_r(d) for d in d_bound]
        return sec
    wo = p['rho_obs'] * p['k_ratio'] * omega           # observer bandwidth (all poles at -wo)
    z = ZETA[loop]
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


# The realistic base sets tuned5r / tuned6r (docs/results.md, "Base gains for the realistic
# profile"): the same procedure with the attitude bandwidth lowered to where the realistic
# profile's lags cost about 40 deg of phase: at omega = 10 rad/s the 0.05 s rotor lag costs
# atan(0.5) = 26.6 deg, the 13.3 ms swashplate servo atan(0.133) = 7.6 deg, the 5 ms command
# delay and the ~5 ms of the 40 Hz gyro filter 2 * 0.05 rad = 5.7 deg: 39.9 deg. At the ideal
# sets' 50 rad/s the same lags cost 68 + 34 + 29 = 131 deg: no loop closes there on that aircraft.
REALISTIC = {'omega_att': 10.0}
GAIN_SETS = (('tuned6', False, {}), ('tuned5', True, {}),
             ('tuned6r', False, REALISTIC), ('tuned5r', True, REALISTIC))


def make_tuned(ctype, params=None, attitude_only=False, tag=None):
    """Gain-file document (dict) of the tuned set for ``ctype`` in {'smc', 'feso_smc'}.

    Procedure (the same for both controllers, per loop L with bandwidth ω_L):
    ω_att = omega_att, ω_vel = ω_att/σ, ω_pos = ω_vel/σ (σ = bandwidth-separation factor);
    c = ω_L, k = k_ratio·ω_L, ε = eps_ratio·k, b0 = Table 6 FESO b0 (a unit choice);
    observer poles all at −ρ·k (Han's bandwidth rule, β2, β3 scaled into fal's linear zone),
    tuner scaling as Table 6 files (e_scale = ζ, de_scale = 100ζ/s, 1 %/step, box 0.7-1.5);
    SMC bounds dL = −D, dU = D with D the disturbance bound of the channel (attitude: the 10 N·m
    pulse over the smallest inertia; outer loops: ``d_velocity``/``d_position``).
    Cascade: position.output velocity_rate, velocity.output tilt_rate.
    """
    _identify()
    p = dict(TUNED, **(params or {}))
    wa = p['omega_att']
    wv = wa / p['sigma']
    wp = wv / p['sigma']
    att = _channel_gains('attitude', wa, p, ctype, p['d_attitude'])
    K = [_r(att['b0'][i] / B_REAL[a]) for i, a in enumerate(('roll', 'pitch', 'yaw'))]
    trim = [TRIM['lat'], TRIM['lon'], TRIM['tail']]
    lims = [LIMITS['lat'], LIMITS['lon'], LIMITS['tail']]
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
            'collective': {'trim_rad': TRIM['collective']}}}
        return doc
    pos = _channel_gains('position', wp, p, ctype, p['d_position'])
    pos['output'] = 'velocity_rate'
    pos['command_limit'] = [8.0, 8.0, 3.0]
    pos['u_min'] = [_r(-a / b) for a, b in zip(p['accel_max'], B0['position'])]
    pos['u_max'] = [_r(a / b) for a, b in zip(p['accel_max'], B0['position'])]
    pos['u_rate_max'] = [100000.0] * 3
    pos['boundary_layer'] = [0.0] * 3
    vel = _channel_gains('velocity', wv, p, ctype, p['d_velocity'])
    kcol = _r(B0['velocity'][2] / B_REAL['vertical'])
    vel['output'] = 'tilt_rate'
    vel['command_limit'] = [0.35, 0.35, 0.2]
    um = [p['tilt_rate_max'] * G_M_S2 / B0['velocity'][0], p['tilt_rate_max'] * G_M_S2 / B0['velocity'][1],
          p['collective_rate_max'] / kcol]
    vel['u_min'] = [_r(-x) for x in um]
    vel['u_max'] = [_r(x) for x in um]
    vel['u_rate_max'] = [100000.0] * 3
    vel['boundary_layer'] = [0.0] * 3
    doc['position_controller'] = {'ros__parameters': {
        'controller_type': ctype, 'gain_table': tag, 'position': pos, 'velocity': vel,
        'collective': {'trim_rad': TRIM['collective'], 'output_to_blade_pitch': kcol}}}
    return doc


def write_tuned(path, doc, header=''):
    import yaml
    with open(path, 'w', encoding='utf-8') as fh:
        fh.write(header)
        yaml.safe_dump(doc, fh, sort_keys=False, default_flow_style=None, width=100)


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
LOOP_RATE_HZ = {'attitude': 200.0, 'position': 100.0, 'velocity': 100.0}


def smc_bl_from_smc(doc):
    """The smc_bl document of an smc gain document (the boundary-layer rule of docs/control.md)."""
    import copy

    from feso_smc_controller_pkg.core.gains import boundary_layer_width
    out = copy.deepcopy(doc)
    for node in out.values():
        par = node['ros__parameters']
        par['controller_type'] = 'smc_bl'
        for loop, rate in LOOP_RATE_HZ.items():
            sec = par.get(loop)
            if sec is None:
                continue
            sec['boundary_layer'] = [_r(boundary_layer_width(e, lo, hi, rate), 6) for e, lo, hi in
                                     zip(sec['epsilon'], sec['d_lower'], sec['d_upper'])]
    return out


def make_gains(config_dir):
    """Write gains_<set>_{smc,feso_smc,smc_bl}.yaml for tuned6, tuned5 and tuned6r, tuned5r."""
    paths = []
    for tag, att_only, params in GAIN_SETS:
        for ctype in ('smc', 'feso_smc'):
            doc = make_tuned(ctype, params=params, attitude_only=att_only, tag=tag)
            path = os.path.join(config_dir, f'gains_{tag}_{ctype}.yaml')
            write_tuned(path, doc, HEADER.format(tag=tag, ctype=ctype))
            paths.append(path)
            if ctype == 'smc':
                path = os.path.join(config_dir, f'gains_{tag}_smc_bl.yaml')
                write_tuned(path, smc_bl_from_smc(doc),
                            SMC_BL_HEADER.format(tag=tag) + HEADER.format(tag=tag, ctype='smc'))
                paths.append(path)
    return paths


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


POSITION_TARGETS = {'ratio': 1.0, 'ci_high': 1.2, 'effort_ratio': 0.6}
ATTITUDE_TARGET = 0.7


def verdict(dirs, ref='smc', ref_gains=None, pool=False):
    """Markdown lines: per campaign table (``DIR/results.parquet``), family and controller the
    paired median headline-error ratio against ``ref`` [95 % CI], the win rate, the median effort
    and its ratio to the reference's median effort, and issue 22's targets (position families:
    ratio <= 1.0, CI upper end <= 1.2, effort <= 0.6x; attitude families: ratio <= 0.7).
    ``ref_gains``: pair against the reference with that gain set instead of the same set;
    ``pool``: one table of the rows of every directory (campaigns of one spec and seed: the same
    draws, checked)."""
    import numpy as np
    import pyarrow.parquet as pq

    from heli_sim_pkg.campaign.report import headline_error, paired_comparison
    md = []
    tables = [(d, pq.read_table(os.path.join(d, 'results.parquet')).to_pylist()) for d in dirs]
    if pool:
        tables = [(' + '.join(dirs), [r for _, rows in tables for r in rows])]
    for d, rows in tables:
        draws = {}
        for r in rows:
            sc = json.loads(r['scenario_json'])
            sc.pop('gains', None)
            key = (r['label'], r['replicate'])
            if draws.setdefault(key, sc) != sc:
                raise ValueError(f'{d}: run {key} was drawn differently in two rows: pool only '
                                 f'campaigns of one spec and seed')
        md += [f'### {d}', '', '| family | controller | gains | error / ref [95 % CI] | wins | '
               'effort | effort / ref | targets |', '| --- | --- | --- | --- | --- | --- | --- | --- |']
        fams = []
        for r in rows:
            if r['family'] not in fams:
                fams.append(r['family'])
        for fam in fams:
            fr = [r for r in rows if r['family'] == fam]
            position = any(r['status'] == 'ok' and r['position_max_abs_error_m_x'] is not None
                           and not math.isnan(r['position_max_abs_error_m_x']) for r in fr)
            variants = []
            for r in fr:
                if (r['controller'], r['gains']) not in variants:
                    variants.append((r['controller'], r['gains']))
            for c, g in variants:
                mine = {(r['label'], r['replicate']): r for r in fr if (r['controller'], r['gains']) == (c, g)}
                refs = {(r['label'], r['replicate']): r for r in fr
                        if (r['controller'], r['gains']) == (ref, ref_gains or g)}
                eff = float(np.nanmedian([r['tv_per_s_sum'] if r['status'] == 'ok' else np.nan
                                          for r in mine.values()]))
                eff_ref = float(np.nanmedian([r['tv_per_s_sum'] if r['status'] == 'ok' else np.nan
                                              for r in refs.values()])) if refs else math.nan
                if c == ref and (ref_gains is None or g == ref_gains):
                    med = float(np.median([headline_error(r, position) for r in mine.values()]))
                    md.append(f'| {fam} | {c} | {g} | (reference: {med:.3g} '
                              f'{"m" if position else "deg"}) | | {eff:.3g} | 1 | |')
                    continue
                common = sorted(set(mine) & set(refs))
                e = paired_comparison([headline_error(mine[k], position) for k in common],
                                      [headline_error(refs[k], position) for k in common])
                er = eff / eff_ref if eff_ref else math.nan
                if position:
                    ok = (e['median_ratio'] <= POSITION_TARGETS['ratio']
                          and e['ci_high'] <= POSITION_TARGETS['ci_high']
                          and er <= POSITION_TARGETS['effort_ratio'])
                else:
                    ok = e['median_ratio'] <= ATTITUDE_TARGET
                ndiv = sum(r['status'] != 'ok' for r in mine.values())
                md.append(f'| {fam} | {c} | {g} | {e["median_ratio"]:.3g} [{e["ci_low"]:.3g}, '
                          f'{e["ci_high"]:.3g}] | {100 * e["win_rate"]:.0f} % | {eff:.3g} | {er:.2f} '
                          f'| {"met" if ok else "not met"}{f", {ndiv} not ok" if ndiv else ""} |')
        md.append('')
    return md


def _set_fuzzy(doc, **kw):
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


# (label, controller types, make_tuned params, fuzzy modifications)
TUNER_VARIANTS = [
    ('tuned5 (rho 1, D measured)', ('smc', 'eso_smc', 'feso_smc'), {}, {}),
    ('tuner e = y - x1_hat', ('feso_smc',), {}, {'error': 'negative_innovation'}),
    ('tuner e = x_g - y (tracking)', ('feso_smc',), {}, {'error': 'tracking'}),
    ('tuner step 5 %/step', ('feso_smc',), {}, {'delta_ratio': 0.05}),
    ('tuner step 5 %/step, box 0.7-3', ('feso_smc',), {}, {'delta_ratio': 0.05,
                                                            'beta_hi_ratio': 3.0}),
    ('tuner e_scale 0.2 zeta', ('feso_smc',), {}, {'e_scale_ratio': 0.2}),
    ('tuner e_scale 5 zeta', ('feso_smc',), {}, {'e_scale_ratio': 5.0}),
    ('observer rho 0.5', ('eso_smc', 'feso_smc'), {'rho_obs': 0.5}, {}),
    ('observer rho 1.5', ('eso_smc', 'feso_smc'), {'rho_obs': 1.5}, {}),
    ('SMC D x 0.25', ('smc',), {'d_attitude': [8.75, 6.5, 7.5]}, {}),
    ('SMC D x 0 (no bound term)', ('smc',), {'d_attitude': [0.0, 0.0, 0.0]}, {}),
    ('SMC D x 2', ('smc',), {'d_attitude': [70.0, 52.0, 60.0]}, {}),
]


def tuner_study(out_dir, scenario='paper_attitude_gust', workers=None):
    """Max attitude error in the ``disturbance`` window per variant; markdown lines. The runs
    go on the campaign runner (heli_sim_pkg.campaign.batch), rows in ``out_dir/results.parquet``."""
    import yaml

    from heli_sim_pkg.campaign.batch import BatchJob, run_batch
    jobs = []
    for i, (label, ctypes, params, fuzzy) in enumerate(TUNER_VARIANTS):
        for ctype in ctypes:
            kind = 'smc' if ctype == 'smc' else 'feso_smc'
            doc = make_tuned(kind, params, attitude_only=True)
            if fuzzy and kind == 'feso_smc':
                _set_fuzzy(doc, **fuzzy)
            text = yaml.safe_dump(doc, sort_keys=False, default_flow_style=None, width=100)
            jobs.append((label, BatchJob(scenario, ctype, gains=f'tuner{i}_{kind}', gains_text=text)))
    rows = run_batch([j for _, j in jobs], out_dir, workers=workers, progress=False, name='tuner')
    res = []
    for (label, job), row in zip(jobs, rows):
        if row['status'] in ('error', 'lost'):
            res.append({'label': label, 'controller': job.controller, 'error': row['error']})
            continue
        m = json.loads(row['metrics_json'])['metrics']['disturbance']['attitude_deg']
        res.append({'label': label, 'controller': job.controller, 'diverged': row['diverged_reason'],
                    'max': [math.nan if m[a]['max_abs'] is None else m[a]['max_abs']
                            for a in ('roll', 'pitch', 'yaw')]})
    ref = {r['controller']: r['max'] for r in res if r['label'].startswith('tuned5') and 'max' in r}
    md = [f'Scenario {scenario}, window disturbance, max |attitude error| (deg)', '',
          '| variant | controller | roll | pitch | yaw | / SMC (tuned5) r/p/y | diverged |',
          '| --- | --- | --- | --- | --- | --- | --- |']
    for r in res:
        if 'error' in r:
            md.append(f"| {r['label']} | {r['controller']} | ERROR {r['error']} | | | | |")
            continue
        rat = '/'.join(f'{a / b:.2f}' for a, b in zip(r['max'], ref.get('smc', [math.nan] * 3)))
        md.append(f"| {r['label']} | {r['controller']} | "
                  + ' | '.join(f'{x:.3f}' for x in r['max']) + f" | {rat} | {r['diverged'] or 'no'} |")
    os.makedirs(out_dir, exist_ok=True)
    with open(os.path.join(out_dir, 'tuner.md'), 'w', encoding='utf-8') as fh:
        fh.write('\n'.join(md) + '\n')
    return md


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    sub = ap.add_subparsers(dest='cmd', required=True)
    t = sub.add_parser('tau')
    t.add_argument('--out', default='results/tau')
    t.add_argument('--taus', default='0.005,0.01,0.02,0.035,0.05')
    t.add_argument('--workers', type=int, default=None, help='local cluster size (0 = serial)')
    g = sub.add_parser('make-gains')
    g.add_argument('--config-dir', default=os.path.join(
        os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'feso_smc_controller_pkg',
        'config'))
    sh = sub.add_parser('ship-study')
    sh.add_argument('--set', required=True, help='gain-set name, e.g. optuna5r')
    sh.add_argument('--cascade-base', required=True, help='set whose outer loops complete it')
    sh.add_argument('--study-files', required=True, help='path template with {controller}')
    sh.add_argument('--controllers', default='smc,smc_bl,eso_smc,feso_smc,feso_smc_gyro')
    sh.add_argument('--config-dir', default=os.path.join(
        os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'feso_smc_controller_pkg',
        'config'))
    sc = sub.add_parser('ship-cascade')
    sc.add_argument('--set', required=True, help='gain-set name, e.g. track6r')
    sc.add_argument('--study-files', required=True, help='path template with {controller}')
    sc.add_argument('--controllers', default='smc,smc_bl,eso_smc,feso_smc,feso_smc_gyro,feso_smc_ro')
    sc.add_argument('--config-dir', default=os.path.join(
        os.path.dirname(os.path.dirname(os.path.abspath(__file__))), 'feso_smc_controller_pkg',
        'config'))
    v = sub.add_parser('verdict')
    v.add_argument('dirs', nargs='+', help='campaign output directories (results.parquet)')
    v.add_argument('--ref', default='smc')
    v.add_argument('--ref-gains', default=None, help='pair against the reference with this set')
    v.add_argument('--pool', action='store_true', help='one table of every directory\'s rows')
    u = sub.add_parser('tuner')
    u.add_argument('--out', default='results/tuner')
    u.add_argument('--scenario', default='paper_attitude_gust')
    u.add_argument('--workers', type=int, default=None, help='local cluster size (0 = serial)')
    a = ap.parse_args(argv)
    if a.cmd == 'make-gains':
        for pth in make_gains(a.config_dir):
            print(pth)
        return 0
    if a.cmd == 'ship-study':
        for pth in ship_study(a.study_files, a.set, a.cascade_base, a.config_dir,
                              a.controllers.split(',')):
            print(pth)
        return 0
    if a.cmd == 'ship-cascade':
        for pth in ship_cascade(a.study_files, a.set, a.config_dir, a.controllers.split(',')):
            print(pth)
        return 0
    if a.cmd == 'verdict':
        print('\n'.join(verdict(a.dirs, a.ref, a.ref_gains, a.pool)))
        return 0
    if a.cmd == 'tuner':
        print('\n'.join(tuner_study(a.out, a.scenario, a.workers)))
        return 0
    # tau: the flapping-lag sweep, a batch of paper_attitude_gust with the scenario's lag set
    from heli_sim_pkg.campaign.batch import BatchJob, batch_tables
    jobs = [BatchJob('paper_attitude_gust', c, plant={'flapping_time_constant_s': float(x)},
                     name=f'paper_attitude_gust tau={float(x)}')
            for x in a.taus.split(',') for c in ('smc', 'eso_smc', 'feso_smc')]
    md = batch_tables(jobs, a.out, workers=a.workers)
    print('\n'.join(md))
    return 0


if __name__ == '__main__':
    sys.exit(main())
