"""The top-level "paper vs this project" report of a demo run (``DIR/report.md``).

Pure: numpy + the analysis package; no rclpy. Input: one *run result* dict per (scenario,
controller) -- made from a bag by :func:`run_result_from_bag`, or by hand (tests) -- and the
paper's claims in :data:`PAPER_RESULTS`, the ONE place where the paper's numbers live.

Definitions used for the table (docs/report.md, docs/analysis.md):

- *fluctuation* = max |state - setpoint| in the named window (``max_abs`` of metrics.json), deg;
- *drift* = mean error over the last 1 s of the window minus the mean error over its first
  1 s, deg (:func:`drift_deg`);
- *position error* = max |state - reference| per axis (NED, m) over the window;
- a run whose simulator stopped with an error (left the sanity envelope) is *diverged at
  t = sim time of the stop*; its values are not used for a verdict of the claim about it.

Verdicts per gain set: ``reproduced`` / ``partly`` / ``not reproduced`` / ``not run``, by the
thresholds written in each row's ``rule`` (shown in the report). The row's overall verdict is
``reproduced`` if every gain set that ran reproduced it, ``not reproduced`` if none did,
else ``partly``.
"""

from __future__ import annotations

import datetime
import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Dict, List, Mapping, Optional, Sequence

import numpy as np

__all__ = ['PaperResult', 'PAPER_RESULTS', 'SCENARIO_ROLES', 'GAIN_GROUPS', 'VERDICTS',
           'drift_deg', 'run_result_from_bag', 'failed_run_result', 'evaluate',
           'combine_verdicts', 'write_paper_report', 'effort_text', 'tv_text', 'controller_name']

REPRODUCED, PARTLY, NOT_REPRODUCED, NOT_RUN = 'reproduced', 'partly', 'not reproduced', 'not run'
VERDICTS = (REPRODUCED, PARTLY, NOT_REPRODUCED, NOT_RUN)
_ATT = ('roll', 'pitch', 'yaw')

# scenario name -> (paper test, gain group). Only these feed the "paper vs this project" table;
# every other scenario is listed under "What was run".
SCENARIO_ROLES = {
    'paper_attitude_gust': ('attitude_gust', 'paper'),
    'paper_attitude_payload': ('attitude_payload', 'paper'),
    'paper_figure8': ('figure8', 'paper'),
    'tuned_attitude_gust': ('attitude_gust', 'tuned'),
    'tuned_attitude_payload': ('attitude_payload', 'tuned'),
    'tuned_figure8': ('figure8', 'tuned'),
}
GAIN_GROUPS = {'paper': "paper's gains (Tables 5/6)", 'tuned': 'tuned gains (tuned5/tuned6)'}
DRIFT_AVERAGE_S = 1.0   # width of the averages at each end of a window for the drift
VISIBLE_DEG = 0.05      # "none visible": below this on every axis (our threshold; docs/report.md)


# ----------------------------------------------------------------------------- run results
def drift_deg(run, window, average_s=DRIFT_AVERAGE_S) -> Optional[Dict[str, float]]:
    """Drift of the attitude error over ``window``: mean of the last ``average_s`` minus the
    mean of the first ``average_s`` (deg, per axis); None without samples at both ends.

    Parameters
    ----------
    run : heli_sim_pkg.analysis.Run
    window : (float, float)
        ``[start_s, end_s)`` of sim time.
    average_s : float
        Width of each average, s (> 0).
    """
    from heli_sim_pkg.analysis.metrics import attitude_errors_deg
    if not average_s > 0:
        raise ValueError(f'average_s: must be > 0, got {average_s!r}')
    err = attitude_errors_deg(run)
    if err is None:
        return None
    start, end = float(window[0]), float(window[1])
    t = err['t_s']
    first = (t >= start) & (t < min(start + average_s, end))
    last = (t >= max(end - average_s, start)) & (t < end)
    out = {}
    for ax in _ATT:
        a, b = err[ax][first], err[ax][last]
        a, b = a[np.isfinite(a)], b[np.isfinite(b)]
        if not len(a) or not len(b):
            return None
        out[ax] = float(np.mean(b) - np.mean(a))
    return out


def _scenario_info(sc: Mapping, rates: Optional[Mapping]) -> dict:
    tau = (sc.get('plant') or {}).get('flapping_time_constant_s')
    if tau is None:
        try:
            from heli_sim_pkg.plant.params import load_params
            tau = load_params().tau_flap_s
        except Exception:  # noqa: BLE001 - the report still works without the plant default
            tau = None
    return {'gains': sc.get('gains'), 'mode': sc.get('mode'), 'duration_s': sc.get('duration_s'),
            'rates': dict(rates) if rates else dict(sc.get('rates') or {}),
            'flapping_time_constant_s': tau}


def run_result_from_bag(bag, scenario_name, controller, exit_status=0, wall_time_s=None,
                        analysis_dir=None, run_dir=None, message=None) -> dict:
    """The run-result dict of one recorded run (loads the bag, computes metrics and drifts).

    Parameters
    ----------
    bag : str or Path
        The run's rosbag2 directory.
    scenario_name, controller : str
    exit_status : int
        ``experiment.run``'s status (0: reached the scenario's end).
    wall_time_s : float, optional
        Wall time of the whole run (start-up included), s.
    analysis_dir, run_dir : Path, optional
        Where the per-scenario analysis (report.md, figures) and the run (logs) are.
    message : str, optional
        Why the run failed, if it did and the bag does not say.

    Returns
    -------
    dict
        ``scenario``, ``controller``, ``outcome`` (``completed`` | ``diverged`` | ``crashed``
        (ground contact) | ``failed``), ``diverged_at_s`` (also the contact time of a crash),
        ``error``, ``metrics`` (compute_metrics), ``drift_deg``
        {window: {roll, pitch, yaw}}, ``info`` (gains, mode, rates, flapping τ), ``wall_time_s``,
        ``bag``, ``analysis_dir``, ``run_dir``. A bag that cannot be read gives
        :func:`failed_run_result` with the BagError's message.
    """
    from heli_sim_pkg.analysis import BagError, compute_metrics, load_run
    try:
        run = load_run(bag)
        metrics = compute_metrics(run)
    except BagError as exc:
        return failed_run_result(scenario_name, controller, message or str(exc), wall_time_s,
                                 run_dir=run_dir)
    drift = {name: drift_deg(run, (w[0], w[1])) for name, w in run.scenario['windows'].items()}
    status = run.sim_status or {}
    error = status.get('error') or None
    if status.get('crashed'):
        # the skids touched the ground (docs/plant.md, "The ground"): a failure, at the contact
        outcome, at = 'crashed', status['crashed'].get('t_s', status.get('sim_time_s'))
        error = error or f'crashed at t = {at}'
    elif error:
        outcome = 'diverged' if 'diverged' in str(error) else 'failed'
        at = status.get('sim_time_s', metrics['sim_time_s'])
    elif exit_status != 0 or not status.get('finished', exit_status == 0):
        outcome, at = 'failed', None
        error = message or f'run ended with status {exit_status} at t = {metrics["sim_time_s"]:.2f} s'
    else:
        outcome, at = 'completed', None
    return {'scenario': scenario_name, 'controller': controller, 'outcome': outcome,
            'diverged_at_s': float(at) if at is not None else None, 'error': error,
            'metrics': metrics, 'drift_deg': drift,
            'info': _scenario_info(run.scenario, (run.run_info or {}).get('rates')),
            'wall_time_s': wall_time_s, 'bag': str(bag),
            'analysis_dir': str(analysis_dir) if analysis_dir else None,
            'run_dir': str(run_dir) if run_dir else None}


def failed_run_result(scenario_name, controller, error, wall_time_s=None, run_dir=None,
                      info=None) -> dict:
    """A run result with no usable bag (``outcome = failed``, no metrics)."""
    return {'scenario': scenario_name, 'controller': controller, 'outcome': 'failed',
            'diverged_at_s': None, 'error': str(error), 'metrics': None, 'drift_deg': {},
            'info': dict(info or {}), 'wall_time_s': wall_time_s, 'bag': None,
            'analysis_dir': None, 'run_dir': str(run_dir) if run_dir else None}


# ----------------------------------------------------------------------------- claim checks
class _Skip(Exception):
    """A needed run is missing or unusable: the cell says why (text, verdict)."""

    def __init__(self, text, verdict):
        super().__init__(text)
        self.text, self.verdict = text, verdict


_CTRL_NAME = {'smc': 'SMC', 'feso_smc': 'FESO-SMC', 'eso_smc': 'ESO-SMC', 'smc_bl': 'SMC-BL',
              'feso_smc_gyro': 'FESO-SMC-gyro', 'feso_smc_ro': 'FESO-SMC-ro', 'pid': 'PID'}
"""The report's name of each shipped controller type (the README's prose names: SMC, FESO-SMC,
ESO-SMC; the variants as FESO-SMC-<suffix>, the autopilot-style cascade as PID). A type from
another package (docs/plugins.md) is named by its registered name (:func:`controller_name`)."""


def controller_name(controller):
    """The report's display name of ``controller`` (its registered name if not shipped)."""
    return _CTRL_NAME.get(controller, controller)


def _need(group, test, controller, diverged_verdict=NOT_REPRODUCED):
    res = (group.get(test) or {}).get(controller)
    name = controller_name(controller)
    if res is None:
        raise _Skip('not run', NOT_RUN)
    if res['outcome'] in ('diverged', 'crashed'):
        raise _Skip(f'{name} {res["outcome"]} at t = {res["diverged_at_s"]:.2f} s',
                    diverged_verdict)
    if res['outcome'] != 'completed' or res['metrics'] is None:
        raise _Skip(f'{name} run failed: {res["error"]}', NOT_RUN)
    return res


def _win(res, window, key):
    m = res['metrics']
    span = m if window == 'evaluation' else m['windows'].get(window)
    if span is None or span.get(key) is None:
        raise _Skip(f'no window {window!r} in {res["scenario"]}', NOT_RUN)
    return span[key]


def _rpy(d, digits=3):
    return ' / '.join('-' if d.get(a) is None else f'{d[a]:.{digits}f}' for a in d)


def _band(value, lo, hi, lo2, hi2):
    if lo <= value <= hi:
        return REPRODUCED
    return PARTLY if lo2 <= value <= hi2 else NOT_REPRODUCED


def _max_vals(d):
    vals = [v for v in d.values() if v is not None]
    if not vals:
        raise _Skip('no samples', NOT_RUN)
    return max(vals)


def _att_bound(controller, bound, partly_factor=2.0):
    def check(group):
        res = _need(group, 'attitude_gust', controller)
        mx = _win(res, 'disturbance', 'attitude_max_abs_error_deg')
        worst = _max_vals(mx)
        verdict = _band(worst, 0.0, bound, 0.0, partly_factor * bound)
        return f'{_rpy(mx)} deg (r/p/y)', verdict
    return check


def _ratio_text(r):
    return ' / '.join(f'{x:.3g}' for x in r)


def _gust_ratio(group):
    smc = _win(_need(group, 'attitude_gust', 'smc'), 'disturbance', 'attitude_max_abs_error_deg')
    feso = _win(_need(group, 'attitude_gust', 'feso_smc'), 'disturbance',
                'attitude_max_abs_error_deg')
    r = [feso[a] / smc[a] if smc[a] else math.inf for a in _ATT]
    if all(x <= 0.2 for x in r):
        verdict = REPRODUCED
    elif all(x < 1.0 for x in r) or any(x <= 0.2 for x in r):
        verdict = PARTLY
    else:
        verdict = NOT_REPRODUCED
    worse = sum(x >= 1.0 for x in r)
    note = f', FESO-SMC worse on {worse} of 3 axes' if worse else ''
    return f'FESO/SMC = {_ratio_text(r)} (r/p/y){note}', verdict


def _payload_drift(group):
    res = _need(group, 'attitude_payload', 'smc')
    d = (res.get('drift_deg') or {}).get('payload')
    if d is None:
        raise _Skip('no drift (window payload missing)', NOT_RUN)
    verdict = _band(abs(d['roll']), 0.1, 0.4, 0.05, 0.8)
    return f'roll drift {d["roll"]:+.3f} deg (all r/p/y {_rpy(d)})', verdict


def _payload_fluct(axis, paper_deg):
    def check(group):
        res = _need(group, 'attitude_payload', 'smc')
        mx = _win(res, 'payload', 'attitude_max_abs_error_deg')
        v = mx[axis]
        verdict = _band(v, 0.5 * paper_deg, 2 * paper_deg, 0.25 * paper_deg, 4 * paper_deg)
        return f'{axis} {v:.3f} deg', verdict
    return check


def _payload_feso(group):
    feso = _need(group, 'attitude_payload', 'feso_smc')
    mx = _win(feso, 'payload', 'attitude_max_abs_error_deg')
    d = (feso.get('drift_deg') or {}).get('payload') or {}
    text = f'FESO-SMC fluctuation {_rpy(mx)}, drift {_rpy(d) if d else "-"} deg'
    if _max_vals(mx) < VISIBLE_DEG and all(abs(v) < VISIBLE_DEG for v in d.values()):
        return text, REPRODUCED
    try:
        smc = _win(_need(group, 'attitude_payload', 'smc'), 'payload',
                   'attitude_max_abs_error_deg')
    except _Skip:
        return text, NOT_REPRODUCED
    return text, PARTLY if all(mx[a] < smc[a] for a in _ATT) else NOT_REPRODUCED


def _fig8_smc(axis, paper_m):
    def check(group):
        res = _need(group, 'figure8', 'smc', diverged_verdict=PARTLY)
        v = _win(res, 'evaluation', 'position_max_abs_error_m')[axis]
        verdict = REPRODUCED if v > paper_m else (PARTLY if v > 0.5 * paper_m else NOT_REPRODUCED)
        return f'SMC {axis} {v:.3f} m', verdict
    return check


def _fig8_payload(group):
    res = _need(group, 'figure8', 'smc', diverged_verdict=PARTLY)
    mx = _win(res, 'payload', 'position_max_abs_error_m')
    v = max(mx['x'], mx['y'])
    return f'SMC max x / y {mx["x"]:.3f} / {mx["y"]:.3f} m', _band(v, 2.0, 8.0, 1.0, 16.0)


def _fig8_feso(group):
    res = _need(group, 'figure8', 'feso_smc')
    mx = _win(res, 'evaluation', 'position_max_abs_error_m')
    v = _max_vals(mx)
    verdict = REPRODUCED if v <= 2.0 else (PARTLY if v <= 4.0 else NOT_REPRODUCED)
    return f'FESO-SMC x / y / z {mx["x"]:.3f} / {mx["y"]:.3f} / {mx["z"]:.3f} m', verdict


def _headline_attitude(group):
    ratios, parts = [], []
    for test, window in (('attitude_gust', 'disturbance'), ('attitude_payload', 'payload'),
                         ('figure8', 'disturbance')):
        try:
            smc = _max_vals(_win(_need(group, test, 'smc'), window, 'attitude_max_abs_error_deg'))
            feso = _max_vals(_win(_need(group, test, 'feso_smc'), window,
                                  'attitude_max_abs_error_deg'))
        except _Skip as skip:
            parts.append(f'{test}: {skip.text}')
            if skip.verdict != NOT_RUN:
                ratios.append(math.inf if 'FESO' in skip.text else 0.0)
            continue
        ratios.append(feso / smc if smc else math.inf)
        parts.append(f'{test} {ratios[-1]:.3g}')
    if not ratios:
        raise _Skip('; '.join(parts) or 'not run', NOT_RUN)
    if all(r <= 0.2 for r in ratios):
        verdict = REPRODUCED
    elif any(r <= 0.2 for r in ratios) or all(r < 1 for r in ratios):
        verdict = PARTLY
    else:
        verdict = NOT_REPRODUCED
    return 'FESO/SMC worst-axis max: ' + '; '.join(parts), verdict


def _headline_position(group):
    feso = _need(group, 'figure8', 'feso_smc')
    f = _win(feso, 'evaluation', 'position_max_abs_error_m')
    fh = max(f['x'], f['y'])
    try:
        smc = _need(group, 'figure8', 'smc')
    except _Skip as skip:
        if skip.verdict == NOT_RUN:
            raise
        return f'{skip.text}; FESO-SMC max horizontal {fh:.3f} m', PARTLY
    s = _win(smc, 'evaluation', 'position_max_abs_error_m')
    sh = max(s['x'], s['y'])
    r = sh / fh if fh else math.inf
    verdict = REPRODUCED if r >= 2 else (PARTLY if r > 1 else NOT_REPRODUCED)
    return f'SMC/FESO max horizontal = {sh:.3f} / {fh:.3f} m = {r:.3g}', verdict


@dataclass(frozen=True)
class PaperResult:
    """One result of the paper to reproduce (paper-notes, "The paper's results").

    Attributes
    ----------
    key : str
        Short identifier.
    section : str
        Where the paper states it.
    test : str
        ``attitude_gust`` | ``attitude_payload`` | ``figure8`` | ``headline``.
    claim : str
        The paper's statement.
    paper_value : str
        The paper's number, as printed in the table.
    rule : str
        Our verdict rule (thresholds) for this row.
    check : callable
        ``check(group) -> (text, verdict)``; ``group`` = {test: {controller: run result}}.
    why : str
        One line: what docs/results.md found behind our numbers for this result (the
        explanation; the verdict itself is computed from the bags).
    effort : tuple
        ``(test, window, controllers)`` whose command activity (TV per second per channel,
        metrics.json ``command_activity``) is shown beside our numbers; ``()``: none.
    """

    key: str
    section: str
    test: str
    claim: str
    paper_value: str
    rule: str
    check: Callable
    why: str = ''
    effort: tuple = ()


# THE paper's numbers (and only here).
PAPER_RESULTS = (
    PaperResult('gust_smc', 'sec. 3.1.1, Fig. 6', 'attitude_gust',
                'SMC attitude fluctuation under the amplitude-10 pulse', '≤ 0.1°',
                'reproduced: worst axis ≤ 0.1°; partly ≤ 0.2°', _att_bound('smc', 0.1),
                "our plant's absolute scale; the SMC's sgn() switching on the blade-pitch limits "
                '(results.md sec. 1)',
                effort=('attitude_gust', 'disturbance', ('smc',))),
    PaperResult('gust_feso', 'sec. 3.1.1, Fig. 6', 'attitude_gust',
                'FESO-SMC attitude fluctuation under the pulse', '≤ 0.02°',
                'reproduced: worst axis ≤ 0.02°; partly ≤ 0.04°', _att_bound('feso_smc', 0.02),
                'x̂3 of the observer lags a 1-s pulse; the tuner changes β by ≤ 1 %/step '
                '(results.md sec. 1, 6)',
                effort=('attitude_gust', 'disturbance', ('feso_smc',))),
    PaperResult('gust_ratio', 'sec. 3.1.1', 'attitude_gust',
                'FESO-SMC fluctuation 1/5 of SMC', 'FESO/SMC ≤ 0.2',
                'reproduced: every axis ≤ 0.2; partly: every axis < 1 or one ≤ 0.2',
                _gust_ratio,
                'the SMC uses the measured rate x2, the observer types see the pulse only through '
                'x̂3 after the observer lag (results.md sec. 6)',
                effort=('attitude_gust', 'disturbance', ('smc', 'feso_smc'))),
    PaperResult('payload_smc_roll_drift', 'sec. 3.1.2, Fig. 8', 'attitude_payload',
                'SMC roll drifts after mass 30 → 15 kg', '0.2° over 5 s',
                'reproduced: abs(drift) 0.1-0.4°; partly 0.05-0.8°', _payload_drift,
                'no controller drifts here: hover trim held in attitude mode, gains unchanged '
                '(results.md sec. 2)',
                effort=('attitude_payload', 'payload', ('smc',))),
    PaperResult('payload_smc_pitch', 'sec. 3.1.2, Fig. 8', 'attitude_payload',
                'SMC pitch fluctuation after the payload change', '~0.4°',
                'reproduced: 0.2-0.8°; partly 0.1-1.6°', _payload_fluct('pitch', 0.4),
                "the SMC's chattering band (sgn() with no boundary layer) (results.md sec. 2)",
                effort=('attitude_payload', 'payload', ('smc',))),
    PaperResult('payload_smc_yaw', 'sec. 3.1.2, Fig. 8', 'attitude_payload',
                'SMC yaw fluctuation after the payload change', '~0.2°',
                'reproduced: 0.1-0.4°; partly 0.05-0.8°', _payload_fluct('yaw', 0.2),
                "the SMC's chattering band (results.md sec. 2)",
                effort=('attitude_payload', 'payload', ('smc',))),
    PaperResult('payload_feso', 'sec. 3.1.2, Fig. 8', 'attitude_payload',
                'FESO-SMC: no visible fluctuation or drift', 'none visible',
                f'reproduced: every axis fluctuation and abs(drift) < {VISIBLE_DEG}°; partly: '
                'below SMC on every axis', _payload_feso,
                'observer types do not chatter; with tuned5 the tuner matters (FESO/ESO 0.01-0.05)'
                ' (results.md sec. 2, 5)',
                effort=('attitude_payload', 'payload', ('feso_smc',))),
    PaperResult('fig8_smc_x', 'sec. 3.2, Fig. 11', 'figure8',
                'SMC position error in X', '> 6 m',
                'reproduced: > 6 m; partly > 3 m (or SMC diverged)', _fig8_smc('x', 6.0),
                'paper gains: a bang-bang tilt limit cycle of the velocity loop, not disturbance '
                'error; tuned: SMC holds x (results.md sec. 3, 5)',
                effort=('figure8', 'evaluation', ('smc',))),
    PaperResult('fig8_smc_y', 'sec. 3.2, Fig. 11', 'figure8',
                'SMC position error in Y', '> 12 m',
                'reproduced: > 12 m; partly > 6 m (or SMC diverged)', _fig8_smc('y', 12.0),
                "as X; tuned SMC's y error comes after the payload drop (results.md sec. 3, 5)",
                effort=('figure8', 'evaluation', ('smc',))),
    PaperResult('fig8_smc_payload', 'sec. 3.2, Fig. 11', 'figure8',
                'SMC error sustained after the payload change (t = 20 s)', '~4 m',
                'max of x, y in window payload; reproduced 2-8 m; partly 1-16 m', _fig8_payload,
                'paper gains: the limit cycle continues; tuned: 2.0 m in y after the drop '
                '(results.md sec. 3, 5)',
                effort=('figure8', 'payload', ('smc',))),
    PaperResult('fig8_feso', 'sec. 3.2, Fig. 11', 'figure8',
                'FESO-SMC position error', 'within 2 m',
                'reproduced: every axis ≤ 2 m; partly ≤ 4 m', _fig8_feso,
                'Table 6 outer loops: relative-degree gain ≈ 200 and no bandwidth separation, the '
                'observer types leave the envelope (results.md sec. 3)',
                effort=('figure8', 'evaluation', ('feso_smc',))),
    PaperResult('headline_attitude', 'abstract, sec. 4', 'headline',
                'attitude error of FESO-SMC vs SMC', '1/5 of SMC',
                'ratio of worst-axis max errors (gust, payload, figure-8 disturbance windows); '
                'reproduced: all ≤ 0.2; partly: one ≤ 0.2 or all < 1', _headline_attitude,
                'the gust favours the SMC, the payload favours FESO-SMC (results.md sec. 1, 2, 5, '
                '6)'),
    PaperResult('headline_position', 'abstract, sec. 4', 'headline',
                'position accuracy of FESO-SMC vs SMC', '> 2× better',
                'SMC/FESO max horizontal error (figure-8); reproduced ≥ 2; partly > 1',
                _headline_position,
                'paper gains: FESO-SMC diverges; tuned: centimetres vs 2 m (results.md sec. 3, 5)',
                effort=('figure8', 'evaluation', ('smc', 'feso_smc'))),
)


_CHANNELS = ('collective', 'lon', 'lat', 'tail')   # = analysis.activity.CHANNELS


def _activity_span(res, window='evaluation') -> Optional[dict]:
    """The command activity of a run result over ``window`` (``run``: the whole run; the
    evaluation span is the window ``evaluation``); None without one."""
    act = ((res or {}).get('metrics') or {}).get('command_activity')
    if not act:
        return None
    if window == 'run':
        return act.get('run')
    return (act.get('windows') or {}).get(window)


def tv_text(span: Optional[Mapping]) -> str:
    """``a / b / c / d``: tv_per_s of collective / lon / lat / tail (rad/s), ``-`` if unknown."""
    if not span:
        return '-'
    return ' / '.join('-' if (span.get(c) or {}).get('tv_per_s') is None
                      else f'{span[c]["tv_per_s"]:.3g}' for c in _CHANNELS)


def effort_text(group: Mapping, spec: tuple) -> str:
    """Effort beside a result: ``TV coll/lon/lat/tail (rad/s): SMC a / b / c / d; ...`` of the
    runs named by a :class:`PaperResult`'s ``effort`` spec in one gain group ('' if none)."""
    if not spec:
        return ''
    test, window, controllers = spec
    parts = []
    for ctrl in controllers:
        span = _activity_span((group.get(test) or {}).get(ctrl), window)
        if span:
            parts.append(f'{controller_name(ctrl)} {tv_text(span)}')
    return ('TV coll/lon/lat/tail (rad/s): ' + '; '.join(parts)) if parts else ''


def _groups(results: Sequence[Mapping]) -> Dict[str, dict]:
    groups = {g: {} for g in GAIN_GROUPS}
    for res in results:
        role = SCENARIO_ROLES.get(res['scenario'])
        if role is None:
            continue
        test, gain_group = role
        groups[gain_group].setdefault(test, {})[res['controller']] = res
    return groups


def combine_verdicts(verdicts: Sequence[str]) -> str:
    """Overall verdict of a row from its per-gain-set verdicts (``not run`` ones ignored)."""
    ran = [v for v in verdicts if v != NOT_RUN]
    if not ran:
        return NOT_RUN
    if all(v == REPRODUCED for v in ran):
        return REPRODUCED
    if all(v == NOT_REPRODUCED for v in ran):
        return NOT_REPRODUCED
    return PARTLY


def evaluate(results: Sequence[Mapping]) -> List[dict]:
    """One row per :data:`PAPER_RESULTS` entry.

    Returns
    -------
    list of dict
        ``key``, ``section``, ``claim``, ``paper_value``, ``rule``, ``cells``
        {gain group: {'text', 'verdict'}}, ``verdict`` (:func:`combine_verdicts`).
    """
    groups = _groups(results)
    rows = []
    for pr in PAPER_RESULTS:
        cells = {}
        for g, group in groups.items():
            try:
                text, verdict = pr.check(group)
            except _Skip as skip:
                text, verdict = skip.text, skip.verdict
            cells[g] = {'text': text, 'verdict': verdict}
        rows.append({'key': pr.key, 'section': pr.section, 'claim': pr.claim,
                     'paper_value': pr.paper_value, 'rule': pr.rule, 'cells': cells,
                     'verdict': combine_verdicts([c['verdict'] for c in cells.values()])})
    return rows


# ----------------------------------------------------------------------------- the report
# (item, this project, doc) -- the decisions of this project that differ from / fill the paper.
DIFFERENCES = (
    ('plant model and parameters', 'our 6-DOF rotor/tail/fuselage model with the Table 4 '
     'ALIGN E1 PLUS mass properties (the paper cites [33] only)', 'plant.md'),
    ('flapping lag τ', 'first-order flapping, τ = 0.005 s in the paper scenarios (near '
     'quasi-steady, what the paper\'s gains need); realistic 0.035-0.07 s breaks them',
     'plant.md'),
    ('"amplitude 10" disturbance', 'a 10 N·m body moment on all three axes (fits the ~20 rad/s² '
     'jump of x3 in Fig. 7)', 'scenarios.md'),
    ('figure-8 size and speed', '40 m × 20 m lemniscate of Gerono, period 40 s, climb 0.3 m/s, '
     '5-s ramp-in, 60 s (the paper gives none)', 'scenarios.md'),
    ('loop rates', 'state 200 Hz, physics 1000 Hz RK4, attitude 200 Hz, position/velocity '
     '100 Hz', 'control.md'),
    ('discretisation', 'Euler ESO with sub-steps, discrete reaching law, stability margins '
     'checked per loop', 'control.md'),
    ('controller output → blade pitch', 'δ = δ_trim + K·u, K = b0 / b_real from the plant\'s '
     'identified effectiveness; attitude u limited to the blade-pitch limits', 'conventions.md'),
    ('SMC baseline', 'derived from ref. [31] (exponential reaching law with dL, dU); the paper '
     'does not print it', 'control.md'),
    ('fuzzy tuner universes and β bounds', 'e, ė scaling from ζ, Δβ = 1 % β_nom per step, β in '
     '0.7-1.5 × nominal (the paper gives none)', 'control.md'),
    ('tuned gains', 'tuned5/tuned6: one bandwidth-separation procedure for every controller, '
     'rate-mode cascade (the paper\'s Table 6 cascade cannot hold the figure-8 on this plant)',
     'results.md'),
)


def _cell(text) -> str:
    """Text safe inside a Markdown table cell (pipes escaped, no newlines)."""
    return str(text).replace('|', '\\|').replace('\n', ' ')


def _rel(target: Path, base: Path) -> str:
    return os.path.relpath(Path(target).resolve(), Path(base).resolve())


def _fmt(v, spec='.3g'):
    if v is None:
        return '-'
    if isinstance(v, float):
        return format(v, spec)
    return str(v)


def _outcome_text(res):
    if res['outcome'] in ('diverged', 'crashed'):
        return f'**{res["outcome"]} at t = {res["diverged_at_s"]:.2f} s**'
    if res['outcome'] == 'failed':
        return f'**failed**: {res["error"]}'
    return 'completed'


def _rates_text(rates):
    short = {'state_rate_hz': 'state', 'physics_rate_hz': 'phys', 'attitude_rate_hz': 'att',
             'position_rate_hz': 'pos'}
    return ', '.join(f'{short.get(k, k)} {float(v):g}' for k, v in rates.items()) or '-'


def write_paper_report(results: Sequence[Mapping], out_dir, docs_dir=None, total_wall_s=None,
                       title='FESO-SMC vs SMC: the paper vs this project', notes=()) -> Path:
    """Write ``out_dir/report.md``: what was run, the paper-vs-ours table, the differences.

    Parameters
    ----------
    results : sequence of dict
        Run results (:func:`run_result_from_bag`, :func:`failed_run_result`).
    out_dir : str or Path
        Where report.md goes; links are relative to it.
    docs_dir : str or Path, optional
        The project's docs/ (default: the checkout's, from ``HELI_WS`` or this file).
    total_wall_s : float, optional
        Wall time of the whole demo, s.
    notes : sequence of str
        Extra lines under the title (e.g. ``--quick``).

    Returns
    -------
    Path
        The report.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    if docs_dir is None:
        ws = os.environ.get('HELI_WS') or Path(__file__).resolve().parents[3]
        docs_dir = Path(ws) / 'docs'
    docs = Path(docs_dir)
    if not docs.is_dir():
        raise ValueError(f'docs_dir: {docs} is not a directory (the project docs are linked)')

    def doc(name, anchor=''):
        return f'[{name}]({_rel(docs / name, out)}{anchor})'

    lines = [f'# {title}', '',
             f'Generated {datetime.datetime.now().strftime("%Y-%m-%d %H:%M")}'
             + (f'; total wall time {total_wall_s:.1f} s' if total_wall_s is not None else '')
             + f'. How to read it: {doc("report.md")}; metric definitions: {doc("analysis.md")}; '
             f'why the numbers are what they are: {doc("results.md")}.', '']
    lines += list(notes) + ([''] if notes else [])

    # --- what was run
    lines += ['## What was run', '',
              'Effort = total variation per second of the commands collective / lon / lat / '
              'tail (rad/s) over the evaluation span (command_activity of metrics.json, '
              f'{doc("analysis.md")}).', '',
              '| scenario | controller | gains | mode | rates (Hz) | flapping τ (s) | outcome | '
              'sim time (s) | wall time (s) | graph RTF | missed / late / rejected | '
              'effort TV (rad/s) | analysis |',
              '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |']
    for res in results:
        m = res.get('metrics') or {}
        info = res.get('info') or {}
        links = '-'
        if res.get('analysis_dir'):
            a = Path(res['analysis_dir'])
            links = ', '.join(f'[{f.stem}]({_rel(f, out)})'
                              for f in [a / 'report.md'] + sorted(a.glob('*.png')) if f.exists())
        counters = ' / '.join(_fmt(m.get(k)) for k in
                              ('missed_commands', 'late_commands', 'rejected_commands'))
        lines.append(
            f'| {res["scenario"]} | {res["controller"]} | {_fmt(info.get("gains"))} | '
            f'{_fmt(m.get("mode"))} | {_rates_text(info.get("rates") or {})} | '
            f'{_fmt(info.get("flapping_time_constant_s"))} | {_cell(_outcome_text(res))} | '
            f'{_fmt(m.get("sim_time_s"), ".2f")} | {_fmt(res.get("wall_time_s"), ".1f")} | '
            f'{_fmt(m.get("realtime_factor"), ".2f")} | {counters} | '
            f'{tv_text(_activity_span(res) or _activity_span(res, "run"))} | {links or "-"} |')

    # --- paper vs ours
    rows = evaluate(results)
    groups = _groups(results)
    lines += ['', '## Paper vs this project', '',
              'Fluctuation = max |state − setpoint| in the named window; drift = mean error over '
              f'the last {DRIFT_AVERAGE_S:g} s of the window minus the mean over its first '
              f'{DRIFT_AVERAGE_S:g} s; position error = max |state − reference| per axis. '
              'Windows: gust `disturbance` [5, 8) s, payload `payload` [5, 10) s, figure-8 '
              'whole run [0, 60) s and `payload` [20, 60) s. Under our numbers, the effort of '
              'the runs they come from: TV = total variation per second of the commands '
              'collective / lon / lat / tail (rad/s) in the same window. The verdict rule of '
              'each row is in the table under this one.', '',
              '| paper result (section) | paper | ours, paper\'s gains | ours, tuned gains | '
              'verdict | reason |', '| --- | --- | --- | --- | --- | --- |']
    for row in rows:
        c = row['cells']
        why = next(p.why for p in PAPER_RESULTS if p.key == row['key'])
        reason = (f'paper gains {c["paper"]["verdict"]}, tuned {c["tuned"]["verdict"]}: '
                  f'{_cell(why).replace("results.md", doc("results.md"), 1)}')
        spec = next(p.effort for p in PAPER_RESULTS if p.key == row['key'])
        ours = []
        for g in ('paper', 'tuned'):
            eff = effort_text(groups[g], spec)
            ours.append(_cell(c[g]['text']) + (f'<br>{_cell(eff)}' if eff else ''))
        lines.append(f'| {_cell(row["claim"])} ({row["section"]}) | {_cell(row["paper_value"])} | '
                     f'{ours[0]} | {ours[1]} | **{row["verdict"]}** | {reason} |')
    lines += ['', '| result | verdict rule (ours) |', '| --- | --- |']
    lines += [f'| {_cell(row["claim"])} | {_cell(row["rule"])} |' for row in rows]
    bad = [r for r in results if r['outcome'] != 'completed']
    if bad:
        lines += ['', 'Runs that did not complete (shown in the table as such, not hidden): '
                  + '; '.join(f'{r["scenario"]}/{r["controller"]}: {_outcome_text(r)}'
                              + (f' ({_cell(r["error"])})'
                                 if r['outcome'] in ('diverged', 'crashed') else '')
                              for r in bad) + '.']

    # --- differences
    lines += ['', '## Decisions of this project (where the paper is silent or differs)', '']
    lines += [f'- **{item}**: {text} ({doc(name)}).' for item, text, name in DIFFERENCES]
    path = out / 'report.md'
    path.write_text('\n'.join(lines) + '\n', encoding='utf8')
    return path
