#!/usr/bin/env python3
"""The tuned gain sets and the SMC vs FESO-SMC studies (docs/results.md): the command line.

    python scripts/tune_study.py tau [--out DIR]   # flapping-lag sweep on paper_attitude_gust
    python scripts/tune_study.py make-gains [--config-dir DIR]   # writes gains_tuned{5,6}{,r}_*.yaml
    python scripts/tune_study.py ship-study --set optuna5r --cascade-base tuned6r \
        --study-files 'results/tune/gains_attitude_{controller}_realistic.yaml'
        # ships the scripts/tune.sh results: gains_<set>_<type>.yaml (the study's file) and
        # gains_<set with 6>_<type>.yaml (its attitude loop + the cascade base's outer loops)
    python scripts/tune_study.py ship-cascade --set track6r \
        --study-files 'results/tune22/gains_{controller}_realistic.yaml'
        # ships whole-cascade studies as they are: gains_<set>_<type>.yaml (issue 22)
    python scripts/tune_study.py pick --train FILE --profile P --candidates 'A_{controller}.yaml' \
        'B_{controller}.yaml' --out-dir DIR   # per type the file with the lowest training cost
    python scripts/tune_study.py verdict DIR [DIR ...]   # issue 22's targets from campaign tables
    python scripts/tune_study.py verdict --airframes DIR DIR   # which verdicts hold on both airframes
    python scripts/tune_study.py front --study STORAGE[::NAME] [--study ...] [--train FILE \
        --export-at 0.6,0.8 --relative-to smc:477 --set-prefix front9r [--ship]] [--plot PNG]
        # the studies' position-activity fronts (issue 22 H); exports front points as gain sets
    python scripts/tune_study.py tuner [--out DIR]   # why FESO does not beat SMC: option sweep

The numbers (the gain-set recipes, the verdict targets, the tau and tuner study lists) are
heli_sim_pkg/config/gain_recipes.yaml (``--recipes FILE`` for another); the code is
heli_sim_pkg.campaign: ``recipes`` (the tuning procedure, make-gains, ship-*), ``verdict`` and
``batch`` (``tau`` and ``tuner`` are batches on the campaign's Dask runner: ``DIR/results.parquet``;
``tau`` also ``DIR/metrics.md`` and ``DIR/metrics.csv`` as scripts/run_batch.sh writes them).
Batches of scenarios x controllers: scripts/run_batch.sh. Exit status 2 on bad input (the
message names the file, field and reason).
"""
import argparse
import json
import math
import os
import sys

_CONFIG = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                       'feso_smc_controller_pkg', 'config')


def tuner_study(out_dir, recipes, scenario=None, workers=None):
    """Max attitude error in the ``disturbance`` window per ``tuner`` variant of the recipes;
    markdown lines (also ``out_dir/tuner.md``; the runs in ``out_dir/results.parquet``)."""
    from heli_sim_pkg.campaign.batch import BatchJob, run_batch
    from heli_sim_pkg.campaign.recipes import dump_tuned, make_tuned, set_fuzzy
    scenario = scenario or recipes.tuner_scenario
    jobs = []
    for i, v in enumerate(recipes.tuner_variants):
        for ctype in v.controllers:
            kind = 'smc' if ctype == 'smc' else 'feso_smc'
            doc = make_tuned(kind, v.params, attitude_only=True, recipes=recipes)
            if v.fuzzy and kind == 'feso_smc':
                set_fuzzy(doc, **v.fuzzy)
            jobs.append((v.label, BatchJob(scenario, ctype, gains=f'tuner{i}_{kind}',
                                           gains_text=dump_tuned(doc))))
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
    first = recipes.tuner_variants[0].label
    ref = {r['controller']: r['max'] for r in res if r['label'] == first and 'max' in r}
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
    ap.add_argument('--recipes', default=None,
                    help='recipe file (default heli_sim_pkg/config/gain_recipes.yaml)')
    sub = ap.add_subparsers(dest='cmd', required=True)
    t = sub.add_parser('tau')
    t.add_argument('--out', default='results/tau')
    t.add_argument('--taus', default=None, help="comma-separated (default: the recipes' tau.taus)")
    t.add_argument('--workers', type=int, default=None, help='local cluster size (0 = serial)')
    g = sub.add_parser('make-gains')
    g.add_argument('--config-dir', default=_CONFIG)
    sh = sub.add_parser('ship-study')
    sh.add_argument('--set', required=True, help='gain-set name, e.g. optuna5r')
    sh.add_argument('--cascade-base', required=True, help='set whose outer loops complete it')
    sh.add_argument('--study-files', required=True, help='path template with {controller}')
    sh.add_argument('--controllers', default='smc,smc_bl,eso_smc,feso_smc,feso_smc_gyro')
    sh.add_argument('--config-dir', default=_CONFIG)
    sc = sub.add_parser('ship-cascade')
    sc.add_argument('--set', required=True, help='gain-set name, e.g. track6r')
    sc.add_argument('--study-files', required=True, help='path template with {controller}')
    sc.add_argument('--controllers', default='smc,smc_bl,eso_smc,feso_smc,feso_smc_gyro,feso_smc_ro')
    sc.add_argument('--config-dir', default=_CONFIG)
    pk = sub.add_parser('pick', help='per type the candidate file with the lowest training cost')
    pk.add_argument('--train', required=True, help='the training set the candidates are judged on')
    pk.add_argument('--profile', required=True, help='the profile they are judged on')
    pk.add_argument('--candidates', nargs='+', required=True,
                    help='path templates with {controller}; a tie keeps the first')
    pk.add_argument('--controllers', default='smc,smc_bl,eso_smc,feso_smc,feso_smc_gyro,feso_smc_ro,pid')
    pk.add_argument('--out-dir', required=True, help='writes OUT_DIR/gains_<type>.yaml')
    v = sub.add_parser('verdict')
    v.add_argument('dirs', nargs='+', help='campaign output directories (results.parquet)')
    v.add_argument('--ref', default='smc')
    v.add_argument('--ref-gains', default=None, help='pair against the reference with this set')
    v.add_argument('--pool', action='store_true', help='one table of every directory\'s rows')
    v.add_argument('--airframes', action='store_true',
                   help='one table per airframe (the same spec on each): which verdicts hold on '
                        'every airframe and which depend on it (issue 26)')
    f = sub.add_parser('front', help='position-activity fronts of tuning studies (issue 22 H)')
    f.add_argument('--study', action='append', required=True, metavar='STORAGE[::NAME]',
                   help='an Optuna storage (URL or .db path; read only), ::NAME if it holds '
                        'several studies; repeat for more studies')
    f.add_argument('--train', default=None, help='the studies\' training file (for --export-at)')
    f.add_argument('--export-at', default=None, metavar='L1,L2,...',
                   help='activity levels: fractions of --relative-to, else rad/s')
    f.add_argument('--relative-to', default=None, metavar='CTRL-best|CTRL:N|RAD_S',
                   help='reference activity of the levels (a study\'s best trial, a trial)')
    f.add_argument('--max-attitude', default=None, metavar='X|ref',
                   help='only trials whose attitude terms are <= X (ref: the --relative-to '
                        'trial\'s)')
    f.add_argument('--set-prefix', default='front', help='gain sets <prefix>_a060 ...')
    f.add_argument('--export-dir', default='results/front', help='where the exports go')
    f.add_argument('--ship', action='store_true',
                   help='also ship each level as a gain set into --config-dir (ship-cascade)')
    f.add_argument('--config-dir', default=_CONFIG)
    f.add_argument('--plot', default=None, help='write a figure of the fronts (PNG)')
    u = sub.add_parser('tuner')
    u.add_argument('--out', default='results/tuner')
    u.add_argument('--scenario', default=None, help="default: the recipes' tuner.scenario")
    u.add_argument('--workers', type=int, default=None, help='local cluster size (0 = serial)')
    a = ap.parse_args(argv)

    from heli_sim_pkg.campaign import recipes as R
    try:
        rc = R.load_recipes(a.recipes)
        return _run(a, rc, R)
    except ValueError as exc:     # RecipeError, SpecError, ScenarioError: file: field: reason
        print(f'tune_study: {exc}', file=sys.stderr)
        return 2


def _run(a, rc, R):
    if a.cmd == 'make-gains':
        for pth in R.make_gains(a.config_dir, rc):
            print(pth)
        return 0
    if a.cmd == 'ship-study':
        for pth in R.ship_study(a.study_files, a.set, a.cascade_base, a.config_dir,
                                a.controllers.split(',')):
            print(pth)
        return 0
    if a.cmd == 'ship-cascade':
        for pth in R.ship_cascade(a.study_files, a.set, a.config_dir, a.controllers.split(',')):
            print(pth)
        return 0
    if a.cmd == 'pick':
        for ctype, best, _ in R.pick_best(a.candidates, a.controllers.split(','), a.train,
                                          a.profile, a.out_dir):
            print(f'{ctype}: {best}')
        return 0
    if a.cmd == 'verdict':
        from heli_sim_pkg.campaign.verdict import airframe_verdicts, verdict
        if a.airframes:
            if a.pool or a.ref_gains:
                raise ValueError('verdict --airframes: --pool and --ref-gains do not apply (each '
                                 'table is paired with its own reference)')
            print('\n'.join(airframe_verdicts(a.dirs, a.ref)))
        else:
            print('\n'.join(verdict(a.dirs, a.ref, a.ref_gains, a.pool, rc)))
        return 0
    if a.cmd == 'tuner':
        print('\n'.join(tuner_study(a.out, rc, a.scenario, a.workers)))
        return 0
    if a.cmd == 'front':
        return _front(a, R)
    # tau: the flapping-lag sweep, a batch of the recipes' scenario with the scenario's lag set
    from heli_sim_pkg.campaign.batch import BatchJob, batch_tables
    taus = rc.taus if a.taus is None else [float(x) for x in a.taus.split(',')]
    jobs = [BatchJob(rc.tau_scenario, c, plant={'flapping_time_constant_s': float(x)},
                     name=f'{rc.tau_scenario} tau={float(x)}')
            for x in taus for c in rc.tau_controllers]
    md = batch_tables(jobs, a.out, workers=a.workers)
    print('\n'.join(md))
    return 0


def _front(a, R):
    from heli_sim_pkg.campaign import front as F
    fronts = []
    for spec in a.study:
        storage, _, name = spec.partition('::')
        fronts.append(F.load_front(storage, name or None))
    ref = F.reference_activity(a.relative_to, fronts) if a.relative_to else None
    att = None
    if a.max_attitude == 'ref':
        if not a.relative_to:
            raise F.FrontError('--max-attitude ref: needs --relative-to a trial')
        att = F.reference_activity(a.relative_to, fronts, want_point=True).attitude
    elif a.max_attitude is not None:
        try:
            att = float(a.max_attitude)
        except ValueError:
            raise F.FrontError(f'--max-attitude: expected a number or ref, got '
                               f'{a.max_attitude!r}') from None
    for f in fronts:
        print('\n'.join(F.front_table(f, f'{f.controller}: {f.label}', att)))
    if ref is not None:
        print(f'reference activity: {ref[1]}\n')
    if a.export_at is not None:
        if not a.train:
            raise F.FrontError('--export-at: needs --train (the studies\' training file)')
        try:
            levels = [float(x) for x in a.export_at.split(',') if x.strip()]
        except ValueError:
            raise F.FrontError(f'--export-at: expected comma-separated numbers, got '
                               f'{a.export_at!r}') from None
        md, out = F.export_levels(fronts, levels, a.train, a.export_dir, a.set_prefix, ref, att)
        print('\n'.join(md))
        for _, _, pth in out:
            print(pth)
        if a.ship:
            for name in dict.fromkeys(n for n, _, _ in out):
                ctrls = [c for n, c, _ in out if n == name]
                tmpl = os.path.join(a.export_dir, f'gains_{name}_{{controller}}.yaml')
                for pth in R.ship_cascade(tmpl, name, a.config_dir, ctrls):
                    print(pth)
    if a.plot:
        print(F.plot_fronts(fronts, a.plot, ref))
    return 0


if __name__ == '__main__':
    sys.exit(main())
