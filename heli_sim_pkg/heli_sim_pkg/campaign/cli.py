"""Command lines of scripts/run_campaign.sh, scripts/run_batch.sh and scripts/tune.sh
(docs/campaigns.md).

    python -m heli_sim_pkg.campaign.cli campaign --spec FILE [--scheduler ADDRESS] [--out DIR]
                                                 [--workers N] [--list] [--no-report]
    python -m heli_sim_pkg.campaign.cli batch [--out DIR] [--gains SET] [--controllers a,b]
                                              [--scheduler ADDRESS] [--workers N] [SCENARIO ...]
    python -m heli_sim_pkg.campaign.cli tune --controller TYPE --profile ideal|realistic
                                             --trials N --train FILE [--storage URL]
                                             [--workers N] [--seed S] [--batch B] --out GAINS.yaml

Exit codes: 0 done, 2 bad input (spec, training set, arguments: the message names the file,
field and reason; nothing ran), 130 interrupted by SIGINT (Ctrl-C) or SIGTERM (finished work is
kept: run the same command again to resume).
"""

import argparse
import sys


def _graceful_sigterm():
    """SIGTERM ends a campaign or a study like Ctrl-C: the finished work is kept.

    SIGINT is (re)armed too: a process started from a background job of a non-interactive shell
    (``cmd &`` in a script, as scripts/test.sh runs pytest) inherits SIGINT *ignored*, and Python
    then installs no KeyboardInterrupt handler, so Ctrl-C / ``kill -INT`` would do nothing.
    """
    import signal

    def handler(signum, frame):
        raise KeyboardInterrupt(f'signal {signum}')
    signal.signal(signal.SIGTERM, handler)
    signal.signal(signal.SIGINT, signal.default_int_handler)


def campaign_main(argv=None):
    """``scripts/run_campaign.sh``."""
    from .spec import SpecError, list_specs, load_spec
    ap = argparse.ArgumentParser(prog='run_campaign.sh',
                                 description='Monte Carlo campaign: one row per run in '
                                             'DIR/results.parquet, and DIR/report.md.')
    ap.add_argument('--spec', help='campaign spec: a shipped name (see --list) or a YAML path')
    ap.add_argument('--scheduler', default=None,
                    help='address of an existing Dask scheduler (tcp://HOST:PORT); default: a '
                         'LocalCluster; "serial": a plain loop in this process')
    ap.add_argument('--out', default=None, help='output directory (default results/campaign_<name>)')
    ap.add_argument('--workers', type=int, default=None,
                    help='local cluster size (default: all cores; 0 = serial, no Dask)')
    ap.add_argument('--list', action='store_true', help='list the shipped specs and exit')
    ap.add_argument('--no-report', action='store_true', help='only the table, no report.md')
    ap.add_argument('--no-progress', action='store_true', help='no progress bar')
    ap.add_argument('--seed', type=int, default=None,
                    help="replace the spec's seed (another draw of every run: e.g. a second seed "
                         "of a fair comparison)")
    ap.add_argument('--gains', default=None,
                    help="replace the spec's gains: comma-separated shipped set names or paths")
    ap.add_argument('--controllers', default=None,
                    help="replace the spec's controllers: comma-separated types")
    a = ap.parse_args(argv)
    if a.list:
        for name, desc, n in list_specs():
            print(f'{name:24s} {n:5d} runs  {desc}')
        return 0
    if not a.spec:
        ap.error('--spec is required (or --list)')
    if a.workers is not None and a.workers < 0:
        print('run_campaign: --workers: must be >= 0', file=sys.stderr)
        return 2
    overrides = {}
    if a.seed is not None:
        overrides['seed'] = a.seed
    if a.gains is not None:
        overrides['gains'] = [g.strip() for g in a.gains.split(',') if g.strip()]
    if a.controllers is not None:
        overrides['controllers'] = [c.strip() for c in a.controllers.split(',') if c.strip()]
    try:
        spec = load_spec(a.spec, **overrides)
    except SpecError as exc:
        print(f'run_campaign: {exc}', file=sys.stderr)
        return 2
    out = a.out or f'results/campaign_{spec.name}'
    from .runner import run_campaign
    _graceful_sigterm()
    try:
        path = run_campaign(spec, out, scheduler=a.scheduler, workers=a.workers,
                            progress=not a.no_progress)
    except KeyboardInterrupt:
        print(f'run_campaign: interrupted; the finished runs are in {out}/results.parquet: run '
              f'the same command again to resume', file=sys.stderr)
        return 130
    except ValueError as exc:       # SpecError (a run cannot start), a foreign table
        print(f'run_campaign: {exc}', file=sys.stderr)
        return 2
    print(f'table: {path}')
    if not a.no_report:
        from .report import write_report
        print(f'report: {write_report(out, spec=spec)}')
    return 0


def batch_main(argv=None):
    """``scripts/run_batch.sh``: scenarios x controllers on the campaign runner, metrics tables."""
    from .batch import BatchJob, batch_tables
    from .recipes import load_recipes
    ap = argparse.ArgumentParser(prog='run_batch.sh',
                                 description='Scenarios x controllers (each scenario as its file '
                                             'says) on the campaign runner: DIR/results.parquet, '
                                             'DIR/metrics.csv and DIR/metrics.md.')
    ap.add_argument('scenarios', nargs='*', default=None,
                    help='shipped scenario names or YAML paths (default: batch.scenarios of '
                         'heli_sim_pkg/config/gain_recipes.yaml, the paper\'s three)')
    ap.add_argument('--out', default='results/batch', help='output directory')
    ap.add_argument('--gains', default=None,
                    help="gain set (or file) for every run (default: each scenario's own)")
    ap.add_argument('--controllers', default=None,
                    help='comma-separated types (default: batch.controllers of the recipes)')
    ap.add_argument('--scheduler', default=None,
                    help='address of an existing Dask scheduler (default: a LocalCluster)')
    ap.add_argument('--workers', type=int, default=None,
                    help='local cluster size (default: all cores; 0 = serial, no Dask)')
    ap.add_argument('--no-progress', action='store_true', help='no progress bar')
    a = ap.parse_args(argv)
    if a.workers is not None and a.workers < 0:
        print('run_batch: --workers: must be >= 0', file=sys.stderr)
        return 2
    _graceful_sigterm()
    try:
        rc = load_recipes() if not a.scenarios or a.controllers is None else None
        scenarios = a.scenarios or list(rc.batch_scenarios)
        ctypes = ([c.strip() for c in a.controllers.split(',') if c.strip()]
                  if a.controllers is not None else list(rc.batch_controllers))
        jobs = [BatchJob(s, c, a.gains) for s in scenarios for c in ctypes]
        md = batch_tables(jobs, a.out, scheduler=a.scheduler, workers=a.workers,
                          progress=not a.no_progress)
    except KeyboardInterrupt:
        print(f'run_batch: interrupted; the finished runs are in {a.out}/results.parquet: run '
              f'the same command again to resume', file=sys.stderr)
        return 130
    except ValueError as exc:   # ValidationError (scenario, gain set, recipes), a foreign --out
        print(f'run_batch: {exc}', file=sys.stderr)
        return 2
    print('\n'.join(md))
    return 0


def tune_main(argv=None):
    """``scripts/tune.sh``."""
    from .spec import SpecError
    ap = argparse.ArgumentParser(prog='tune.sh',
                                 description='Tune one controller type with Optuna on a training '
                                             'set; writes a ROS 2 gain file.')
    ap.add_argument('--controller', required=True)
    ap.add_argument('--profile', required=True, help='ideal, realistic, or a profile YAML')
    ap.add_argument('--trials', required=True, type=int)
    ap.add_argument('--train', required=True, help='training-set YAML')
    ap.add_argument('--storage', default=None,
                    help='Optuna storage URL (default sqlite:///<out>.optuna.db); again = resume')
    ap.add_argument('--study', default=None, help='study name (default controller-profile-train-sSEED)')
    ap.add_argument('--workers', type=int, default=None,
                    help='local Dask cluster size (default all cores; 0 = in this process)')
    ap.add_argument('--scheduler', default=None, help='an existing Dask scheduler (tcp://HOST:PORT)')
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument('--batch', type=int, default=4,
                    help='trials per parallel round (part of the study definition; default 4)')
    ap.add_argument('--out', required=True, help='gain file to write (YAML)')
    ap.add_argument('--until-converged', type=float, default=None, metavar='TOL',
                    help='stop when the best cost improved by less than TOL (0.01 = 1 %%) over '
                         'the last third of the trials; --trials is then the maximum')
    ap.add_argument('--min-trials', type=int, default=None,
                    help='fewest trials before --until-converged may stop (default 30)')
    ap.add_argument('--export-best', action='store_true',
                    help='run no trial: write the best finished trial of the study to --out (a '
                         'study running in another process, or stopped before its rule)')
    ap.add_argument('--export-trial', type=int, default=None, metavar='N',
                    help='with --export-best: write finished trial N instead of the best (a '
                         'front point: scripts/tune_study.py front, issue 22 H)')
    a = ap.parse_args(argv)
    if a.export_trial is not None and not a.export_best:
        print('tune: --export-trial: only with --export-best', file=sys.stderr)
        return 2
    from .tuning import DEFAULT_MIN_TRIALS, load_training_set, tune
    _graceful_sigterm()
    try:
        train = load_training_set(a.train)
        res = tune(a.controller, a.profile, a.trials, train, a.out, storage=a.storage,
                   workers=a.workers, seed=a.seed, scheduler=a.scheduler, batch=a.batch,
                   study_name=a.study, until_converged=a.until_converged,
                   min_trials=DEFAULT_MIN_TRIALS if a.min_trials is None else a.min_trials,
                   export_only=a.export_best, export_trial=a.export_trial)
    except KeyboardInterrupt:
        print('tune: interrupted; the finished trials are in the study: run the same command '
              'again to resume', file=sys.stderr)
        return 130
    except (SpecError, ValueError, FileNotFoundError) as exc:
        print(f'tune: {exc}', file=sys.stderr)
        return 2
    w = res.terms.get('weighted') or {}
    print(f'study {res.study_name} ({res.storage}): {res.trials_complete} trials, best trial '
          f'{res.best_trial}, cost {res.best_cost:.4g}')
    print('cost terms: ' + ', '.join(f'{k} {v:.4g}' for k, v in w.items()))
    print('multipliers: ' + ', '.join(f'{k} {v:.4g}' for k, v in res.best_params.items()))
    cv = res.convergence or {}
    if cv.get('rule'):
        why = ('maximum reached' if res.trials_complete >= a.trials else
               'exported before the rule or the maximum' if a.export_best else 'stopped early')
        if cv['converged'] and cv['n'] < cv['rule']['min_trials']:
            why = f'fewer than the rule\'s {cv["rule"]["min_trials"]} trials'
        met = cv['converged'] and cv['n'] >= cv['rule']['min_trials']
        print(f'stop rule: {"converged" if met else f"NOT converged ({why})"}'
              f' after {cv["n"]} trials: best {cv["best"]:.4g}, {100 * cv["improvement"]:.2f} % '
              f'better than after trial {cv["m"]} (tolerance {100 * cv["rule"]["tol"]:g} %)')
        curve = cv['curve']
        marks = sorted({min(len(curve), max(1, round(len(curve) * f))) for f in
                        (0.1, 0.2, 1 / 3, 0.5, 2 / 3, 0.8, 1.0)})
        print('best-cost curve: ' + ', '.join(f'{i}: {curve[i - 1]:.4g}' for i in marks))
    print(f'gains: {res.out_path}')
    if res.seconds_per_trial == res.seconds_per_trial:
        print(f'time per trial: {res.seconds_per_trial:.2f} s (wall, this session)')
    return 0


def main(argv=None):
    argv = list(sys.argv[1:] if argv is None else argv)
    mains = {'campaign': campaign_main, 'batch': batch_main, 'tune': tune_main}
    if not argv or argv[0] not in mains:
        print('usage: python -m heli_sim_pkg.campaign.cli {campaign|batch|tune} ...', file=sys.stderr)
        return 2
    return mains[argv[0]](argv[1:])


if __name__ == '__main__':
    sys.exit(main())
