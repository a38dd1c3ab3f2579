"""The demo: the paper's experiments through the real graph, the fair comparison, the report.

``scripts/run_demo.sh`` is this module's command line (after ``scripts/setup.sh``)::

    python -m heli_sim_pkg.campaign.demo [--out DIR] [--quick] [--scenarios NAME_OR_FILE ...]
                                [--controllers smc feso_smc] [--campaigns SPEC ... | --no-campaign]

For each scenario and controller, :func:`heli_sim_pkg.run.experiment.run` (lockstep) records one
bag under ``DIR/runs/<scenario>_<controller>/bag``; then per scenario
:func:`heli_sim_pkg.analysis.analyze` writes metrics, overlaid figures and report.md into
``DIR/<scenario>/``; then :func:`heli_sim_pkg.analysis.paper_report.write_paper_report` writes
``DIR/report.md``, and beside each Markdown report a self-contained ``report.html``
(:mod:`heli_sim_pkg.analysis.html_report`; the top one collects every scenario's interactive
time series). A run that diverges (or fails) is a result: it is reported and the demo goes
on. ``--quick`` runs only the three paper scenarios (the tuned columns then read "not run").

Then the fair comparison (issue 11): every controller type with the gain sets tuned for it by
the same study rules, judged on randomised runs none was tuned on, in process on all cores
(:func:`heli_sim_pkg.campaign.run_campaign`, docs/campaigns.md): ``fair_comparison`` (ideal
profile, gains ``optuna6``) and ``fair_comparison_realistic`` (realistic profile, gains
``tracklag12r``: issue 22 G's studies run to the stop rule, tracking runs across rotor lags
priced by position and command activity, every type from its own newest set by the same
rules, seven types with
``feso_smc_ro`` and ``pid``), and ``fair_comparison_realistic_ap`` (issue 26: the same families
and draws on the second airframe, the ArduPilot SITL helicopter, each type with the set tuned on
it), 102 runs per controller type each; ``--quick`` runs their small versions (6 runs per type
each). The gain sets are the specs' (``heli_sim_pkg/campaigns/``). Each campaign's report is
``DIR/campaign/<spec>/report.md``; its summary table is copied into ``DIR/report.md``, and the
report says which verdicts hold on both airframes (:data:`AIRFRAME_SETS`).

Imports no rclpy itself; the nodes run as processes of :mod:`heli_sim_pkg.run.experiment`.
"""
import argparse
import json
import os
import pathlib
import shutil
import sys
import time

from heli_graph import claim_domain_id

from ..world.scenario import ScenarioError, load_scenario

PAPER_SCENARIOS = ('paper_attitude_gust', 'paper_attitude_payload', 'paper_figure8')
TUNED_SCENARIOS = ('tuned_attitude_gust', 'tuned_attitude_payload', 'tuned_figure8')
REALISTIC_SCENARIOS = ('realistic_attitude_gust', 'realistic_attitude_payload', 'realistic_figure8')
DEFAULT_SCENARIOS = PAPER_SCENARIOS + TUNED_SCENARIOS + REALISTIC_SCENARIOS
DEFAULT_CAMPAIGNS = ('fair_comparison', 'fair_comparison_realistic', 'fair_comparison_realistic_ap')
QUICK_CAMPAIGNS = ('fair_comparison_quick', 'fair_comparison_realistic_quick',
                   'fair_comparison_realistic_ap_quick')
#: Campaigns of one spec flown on each airframe: when all of a tuple ran, the report says which
#: verdicts hold on every airframe (:func:`heli_sim_pkg.campaign.verdict.airframe_verdicts`).
AIRFRAME_SETS = (('fair_comparison_realistic', 'fair_comparison_realistic_ap'),
                 ('fair_comparison_realistic_quick', 'fair_comparison_realistic_ap_quick'))
DEFAULT_CONTROLLERS = ('smc', 'feso_smc')
MARKER = '.heli_demo'


def _workspace():
    from ..run.experiment import workspace
    return workspace()


def prepare_out_dir(out_dir):
    """Create ``out_dir`` or reuse one made by an earlier demo (its old runs are replaced).

    Raises
    ------
    ValueError
        ``out_dir`` exists, is not empty and was not made by the demo (no ``.heli_demo``).
    """
    out = pathlib.Path(out_dir)
    if out.exists() and not out.is_dir():
        raise ValueError(f'--out {out}: exists and is not a directory')
    if out.exists() and any(out.iterdir()) and not (out / MARKER).exists():
        raise ValueError(f'--out {out}: exists, is not empty and was not made by run_demo '
                         f'(no {MARKER} file); refusing to write into it')
    out.mkdir(parents=True, exist_ok=True)
    (out / MARKER).write_text('made by scripts/run_demo.sh; its runs are replaced on a rerun\n')
    return out




def run_demo(out_dir, scenarios=DEFAULT_SCENARIOS, controllers=DEFAULT_CONTROLLERS,
             mode='lockstep', echo=print, notes=(), campaigns=()):
    """Run every (scenario, controller), analyse per scenario, write the top-level report.

    Parameters
    ----------
    out_dir : str or Path
        Output directory (see :func:`prepare_out_dir`).
    scenarios : sequence of str
        Scenario names or YAML paths (validated before any run starts).
    controllers : sequence of str
        ``smc``, ``eso_smc``, ``feso_smc``.
    mode : str
        ``lockstep`` (the demo's) or ``realtime``.
    echo : callable
        Progress printer.
    campaigns : sequence of str
        Campaign specs run after the graph runs (:func:`run_campaigns`); their summaries go
        into the report.

    Returns
    -------
    dict
        ``report`` (Path), ``results`` (run-result dicts), ``total_wall_s``.

    Raises
    ------
    ValueError
        A scenario that does not load (ScenarioError names file and field), an unknown
        controller, an empty list, or a refused ``out_dir``.
    """
    from ..analysis import BagError, analyze
    from ..analysis.paper_report import (failed_run_result, run_result_from_bag,
                                         write_paper_report)
    from ..run.experiment import CONTROLLERS, new_run_id, run
    if not scenarios:
        raise ValueError('scenarios: give at least one scenario')
    if not controllers:
        raise ValueError('controllers: give at least one controller')
    for c in controllers:
        if c not in CONTROLLERS:
            raise ValueError(f"controllers: {c!r} is not one of {', '.join(CONTROLLERS)}")
    loaded = [load_scenario(s) for s in scenarios]  # every scenario checked before any run
    if campaigns:
        from . import load_spec
        for name in campaigns:
            load_spec(name)  # every spec checked before any run (SpecError names the field)
    out = prepare_out_dir(out_dir)
    wall0 = time.monotonic()
    results = []
    n_total = len(loaded) * len(controllers)
    n = 0
    for sc in loaded:
        bags = []
        for ctrl in controllers:
            n += 1
            run_dir = out / 'runs' / f'{sc.name}_{ctrl}'
            if run_dir.exists():
                shutil.rmtree(run_dir)
            echo(f'demo: [{n}/{n_total}] {sc.name} with {ctrl} '
                 f'({sc.duration_s:g} s of sim time, gains {sc.gains}) -> {run_dir}')
            t0 = time.monotonic()
            message = None
            try:
                status = run(sc, ctrl, mode, run_dir, run_id=new_run_id())
            except Exception as exc:  # noqa: BLE001 - one broken run must not end the demo
                status, message = 1, f'{type(exc).__name__}: {exc}'
                echo(f'demo: run failed: {message}')
            wall = time.monotonic() - t0
            bag = run_dir / 'bag'
            if (bag / 'metadata.yaml').exists():
                res = run_result_from_bag(bag, sc.name, ctrl, status, wall, out / sc.name,
                                          run_dir, message)
            else:
                res = failed_run_result(sc.name, ctrl, message or
                                        f'no bag recorded (status {status}; logs in '
                                        f'{run_dir / "logs"})', wall, run_dir,
                                        info={'gains': sc.gains, 'mode': sc.mode})
            results.append(res)
            run_dir.mkdir(parents=True, exist_ok=True)
            (run_dir / 'result.json').write_text(json.dumps(res, indent=2) + '\n')
            if res['metrics'] is not None:
                bags.append(bag)
            state = res['outcome'] + (f' at t = {res["diverged_at_s"]:.2f} s'
                                      if res['outcome'] in ('diverged', 'crashed') else '')
            echo(f'demo: {sc.name}/{ctrl}: {state}, {wall:.1f} s wall')
        if bags:
            try:
                analyze(bags, out / sc.name)
                echo(f'demo: analysis of {sc.name} in {out / sc.name}')
            except (BagError, ValueError) as exc:
                echo(f'demo: analysis of {sc.name} failed: {exc}')
                for res in results:
                    if res['scenario'] == sc.name:
                        res['analysis_dir'] = None
    done = run_campaigns(out, campaigns, echo) if campaigns else []
    total = time.monotonic() - wall0
    report = write_paper_report(results, out, docs_dir=_workspace() / 'docs', total_wall_s=total,
                                notes=notes)
    if done:
        with open(report, 'a', encoding='utf-8') as fh:
            fh.write('\n'.join(campaign_section(out, done)) + '\n')
    _write_html(report, out, results)
    echo(f'demo: {len(results)} runs in {total:.1f} s wall ({total / 60:.1f} min); '
         f'report: {report}')
    return {'report': report, 'results': results, 'total_wall_s': total}


def _write_html(report, out, results):
    """DIR/report.html: the report, linking the scenario and campaign pages, with every
    analysed scenario's interactive time series (their timeseries.json; docs/report.md)."""
    from ..analysis.html_report import read_series, write_html_report
    names = list(dict.fromkeys(r['scenario'] for r in results if r.get('analysis_dir')))
    return write_html_report(report, series=read_series(out / n for n in names), collapsed=True)


def run_campaigns(out_dir, specs, echo=print, workers=None):
    """Run each campaign spec into ``out_dir/campaign/<name>`` and write its report.

    A finished campaign directory is resumed (its rows are kept), so a rerun of the demo only
    flies what is missing. Returns ``[(name, report path or None, error or None)]``; a failed
    campaign is reported, not fatal.
    """
    from . import load_spec, run_campaign, write_report
    done = []
    for name in specs:
        spec = load_spec(name)
        cdir = pathlib.Path(out_dir) / 'campaign' / spec.name
        echo(f'demo: campaign {spec.name} ({len(spec.runs)} runs, in process) -> {cdir}')
        t0 = time.monotonic()
        try:
            run_campaign(spec, cdir, workers=workers, progress=True)
            report = write_report(cdir, spec)
        except Exception as exc:  # noqa: BLE001 - one broken campaign must not end the demo
            echo(f'demo: campaign {spec.name} failed: {type(exc).__name__}: {exc}')
            done.append((spec.name, None, f'{type(exc).__name__}: {exc}'))
            continue
        echo(f'demo: campaign {spec.name}: {time.monotonic() - t0:.0f} s wall; report {report}')
        done.append((spec.name, report, None))
    return done


def campaign_section(out_dir, campaigns, airframe_sets=AIRFRAME_SETS):
    """Markdown lines for DIR/report.md: each campaign's summary table and a link to its report;
    for each tuple of ``airframe_sets`` that all ran, which verdicts hold on every airframe."""
    lines = ['', '## The fair comparison (randomised campaigns, every controller type)', '',
             'Each controller type flies the gain set tuned for it by the same study rules '
             '(docs/results.md sec. 8; how far each study got is in its gain file\'s header), on '
             'randomised scenarios none was tuned on; errors '
             'beside effort, '
             'paired ratios against SMC on the same draws with bootstrap 95 % intervals. How to '
             'read: docs/campaigns.md.', '']
    for name, report, error in campaigns:
        if report is None:
            lines += [f'- `{name}`: failed: {error}', '']
            continue
        rel = os.path.relpath(report, out_dir)
        text = pathlib.Path(report).read_text(encoding='utf-8').splitlines()
        lines += [f'### `{name}` ([full report]({rel}))', '']
        if '## Summary' in text:
            i = text.index('## Summary') + 1
            j = next((k for k in range(i, len(text)) if text[k].startswith('## ')), len(text))
            lines += [ln for ln in text[i:j]]
        lines.append('')
    ran = {name: pathlib.Path(report).parent for name, report, _ in campaigns if report is not None}
    for names in airframe_sets:
        if not all(n in ran for n in names):
            continue
        from .verdict import airframe_verdicts
        lines += [f'### Which verdicts hold on both airframes ({", ".join(f"`{n}`" for n in names)})',
                  '', 'The same families and draws on the ALIGN E1 PLUS and the ArduPilot SITL '
                  'helicopter, each type with the gains tuned for it on that airframe by the same '
                  'study rules (docs/plant.md, "Which verdicts hold on both airframes, with '
                  '`trackap7r`").', '']
        try:
            lines += airframe_verdicts([str(ran[n]) for n in names])
        except ValueError as exc:
            lines.append(f'Not compared: {exc}')
        lines.append('')
    return lines


def rebuild_report(out_dir, scenarios=DEFAULT_SCENARIOS, controllers=DEFAULT_CONTROLLERS,
                   notes=()):
    """Rewrite ``DIR/report.md`` from the ``runs/<scenario>_<controller>/result.json`` files
    of an earlier demo (no run; e.g. after a change of the report builder).

    Raises
    ------
    ValueError
        No result.json for any of the given runs.
    """
    from ..analysis.paper_report import write_paper_report
    out = pathlib.Path(out_dir)
    results = []
    for sc in scenarios:
        name = pathlib.Path(sc).stem
        for ctrl in controllers:
            f = out / 'runs' / f'{name}_{ctrl}' / 'result.json'
            if f.is_file():
                results.append(json.loads(f.read_text()))
    if not results:
        raise ValueError(f'--out {out}: no runs/<scenario>_<controller>/result.json to '
                         'rebuild the report from (run the demo first)')
    notes = list(notes) + ['Rebuilt with `--report-only` from the recorded run results.']
    report = write_paper_report(results, out, docs_dir=_workspace() / 'docs', notes=notes)
    _write_html(report, out, results)
    return report


def main(argv=None):
    ap = argparse.ArgumentParser(
        prog='run_demo.sh',
        description='Run the paper scenarios (paper gains, tuned gains, realistic aircraft) with '
                    'SMC and FESO-SMC through the real ROS 2 graph, the fair comparison of every '
                    'controller type (randomised campaigns), and write the report.')
    ap.add_argument('--out', help='output directory (default: results/demo in the checkout)')
    ap.add_argument('--quick', action='store_true',
                    help='only the three paper-gain scenarios (6 graph runs instead of 18) and '
                         'the small campaigns')
    ap.add_argument('--scenarios', nargs='+', metavar='NAME_OR_FILE',
                    help='run these scenarios instead (names or YAML paths)')
    ap.add_argument('--controllers', nargs='+', default=list(DEFAULT_CONTROLLERS),
                    help='controllers (default: smc feso_smc)')
    ap.add_argument('--campaigns', nargs='+', metavar='SPEC',
                    help='campaign specs after the graph runs (default: fair_comparison '
                         'fair_comparison_realistic fair_comparison_realistic_ap; with --quick '
                         'their _quick versions; with --scenarios none unless given)')
    ap.add_argument('--no-campaign', action='store_true', help='no campaign (graph runs only)')
    ap.add_argument('--report-only', action='store_true',
                    help='no runs: rebuild DIR/report.md from the result.json of earlier runs')
    opts = ap.parse_args(argv)
    if opts.quick and opts.scenarios:
        ap.error('--quick and --scenarios exclude each other')
    scenarios = opts.scenarios or (PAPER_SCENARIOS if opts.quick else DEFAULT_SCENARIOS)
    # the campaigns go with the default scenario list; with --scenarios only when asked for
    if opts.no_campaign or (opts.scenarios and not opts.campaigns):
        campaigns = ()
    else:
        campaigns = opts.campaigns or (QUICK_CAMPAIGNS if opts.quick else DEFAULT_CAMPAIGNS)
    notes = ['`--quick`: only the paper-gain scenarios were run; the tuned columns read '
             '"not run".'] if opts.quick else []
    out = pathlib.Path(opts.out) if opts.out else _workspace() / 'results' / 'demo'
    if opts.report_only:
        try:
            report = rebuild_report(out, scenarios, opts.controllers, notes)
        except ValueError as exc:
            print(f'run_demo: {exc}', file=sys.stderr)
            return 2
        print(f'run_demo: report in {report}')
        return 0
    lock = None
    if not os.environ.get('ROS_DOMAIN_ID'):
        # A domain of its own, so that other graphs on this machine cannot answer our states.
        domain, lock = claim_domain_id()
        os.environ['ROS_DOMAIN_ID'] = str(domain)
        print(f'run_demo: ROS_DOMAIN_ID={domain} (free on this machine; set it to choose)')
    try:
        result = run_demo(out, scenarios, opts.controllers, notes=notes, campaigns=campaigns)
    except (ScenarioError, ValueError) as exc:
        print(f'run_demo: {exc}', file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print('run_demo: interrupted', file=sys.stderr)
        return 130
    finally:
        if lock is not None:
            lock.close()
    print(f'run_demo: report in {result["report"]} (to open in a browser: '
          f'{pathlib.Path(result["report"]).with_suffix(".html")})')
    return 0


if __name__ == '__main__':
    sys.exit(main())
