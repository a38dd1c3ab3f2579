"""Offline analysis of bags of the graph: load, metrics, figures, report (docs/analysis.md).

Pure: rosbags + numpy + matplotlib (Agg); no rclpy. The names below are imported on first use
(PEP 562), so ``heli_sim_pkg.analysis.activity`` -- used by the in-process runner -- does not
pull in rosbags or matplotlib.

>>> run = load_run('/tmp/run1')            # doctest: +SKIP
>>> metrics = compute_metrics(run)         # doctest: +SKIP
>>> analyze(['/tmp/smc', '/tmp/feso'], '/tmp/report')   # doctest: +SKIP
"""
import importlib
import json
from pathlib import Path

_EXPORTS = {
    'run': ('BagError', 'Run', 'load_run', 'align', 'resolve_scenario', 'ANALYSED_TOPICS',
            'DamagedBagWarning', 'bag_coverage'),
    'coverage': ('coverage_metrics', 'coverage_report_lines'),
    'metrics': ('compute_metrics', 'attitude_errors_deg', 'position_errors_m', 'wrap_deg',
                'bag_activity_limits', 'run_command_activity', 'estimation_errors',
                'estimation_metrics', 'bag_tracking_stats'),
    'tracking': ('tracking_errors', 'window_stats'),
    'figures': ('plot_runs', 'write_report', 'event_marks', 'run_labels'),
    'activity': ('CHANNELS', 'command_activity', 'activity_limits', 'travel_limits'),
}
_WHERE = {name: mod for mod, names in _EXPORTS.items() for name in names}

__all__ = ['analyze'] + list(_WHERE)


def __getattr__(name):
    mod = _WHERE.get(name)
    if mod is None:
        raise AttributeError(f'module {__name__!r} has no attribute {name!r}')
    value = getattr(importlib.import_module(f'{__name__}.{mod}'), name)
    globals()[name] = value
    return value


def __dir__():
    return sorted(set(globals()) | set(__all__))


def analyze(bags, out_dir, scenario=None) -> dict:
    """Load every bag, write metrics JSON, the figures, report.md and report.html (the same with
    the figures inlined and interactive time series, :mod:`.html_report`) into ``out_dir``.

    One bag: ``metrics.json`` is its metrics dict. Several: ``metrics_<label>.json`` per run and
    ``metrics.json`` = ``{"runs": [metrics, ...]}`` in the order given.

    Returns
    -------
    dict
        ``{'metrics': [...], 'figures': [paths], 'report': path, 'html': path}``.

    Raises
    ------
    BagError
        From :func:`load_run` / :func:`compute_metrics`, naming the bag.
    """
    from heli_sim_pkg.analysis.figures import plot_runs, run_labels, write_report
    from heli_sim_pkg.analysis.metrics import compute_metrics
    from heli_sim_pkg.analysis.run import load_run
    if not bags:
        raise ValueError('bags: give at least one bag directory')
    runs = [load_run(b, scenario=scenario) for b in bags]
    metrics = [compute_metrics(r) for r in runs]
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    if len(runs) == 1:
        (out / 'metrics.json').write_text(json.dumps(metrics[0], indent=2) + '\n')
    else:
        for lab, m in zip(run_labels(runs), metrics):
            safe = ''.join(c if c.isalnum() or c in '-_' else '_' for c in lab)
            (out / f'metrics_{safe}.json').write_text(json.dumps(m, indent=2) + '\n')
        (out / 'metrics.json').write_text(json.dumps({'runs': metrics}, indent=2) + '\n')
    figures = plot_runs(runs, out, metrics)
    report = write_report(runs, metrics, figures, out)
    from heli_sim_pkg.analysis.html_report import run_series, write_html_report, write_series
    series = run_series(runs, run_labels(runs))
    write_series(series, out)            # timeseries.json: for the demo's top report.html
    html = write_html_report(report, series=[series])
    return {'metrics': metrics, 'figures': figures, 'report': report, 'html': html}
