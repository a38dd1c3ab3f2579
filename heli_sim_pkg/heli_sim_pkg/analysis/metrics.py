"""Metrics of a bag (metrics.json), computed by the one metrics engine (:mod:`.tracking`).

Definitions (docs/analysis.md): for each state step k with sim time t_k in [start_s, end_s):
attitude error e_k = state Euler angle(k) - attitude setpoint answering k (yaw wrapped to
[-pi, pi) rad, then in deg); position error = state position(k) - reference position answering k
(NED, m). A step counts when its three axes are finite. max_abs = max |e_k|, rms = sqrt(mean
e_k^2) (:func:`~heli_sim_pkg.analysis.tracking.window_stats`, which the in-process runner calls
on its own arrays). Time is the state's stamp in integer nanoseconds times 1e-9, as the runner's
``k * step_ns * 1e-9``, so a run and its bag select the same steps: a test computes a lockstep
graph run's metrics from its bag and the same run's in process and finds them equal.
Command activity (effort) of /heli/rotor_cmd: :mod:`heli_sim_pkg.analysis.activity`.
Estimation error: /heli/state_estimate(k) - /heli/state(k) per axis, when the bag has it.
Attitude control error: /heli/state_estimate(k) Euler angle - attitude setpoint answering k (the
error the law acts on; ``attitude_control_*`` keys, null without /heli/state_estimate).
"""

from __future__ import annotations

import math
from typing import Dict, Optional

import numpy as np

from heli_sim_pkg.analysis.activity import (ActivityLimitsError, activity_limits,
                                            command_activity, travel_limits)
from heli_sim_pkg.analysis.run import BagError, Run, align
from heli_sim_pkg.common.layout import ATT_CHANNELS, POS_AXES, VEL_AXES
from heli_sim_pkg.analysis.tracking import tracking_errors, window_stats, wrap_pi  # noqa: F401

__all__ = ['compute_metrics', 'bag_tracking_stats',
           'attitude_errors_deg', 'position_errors_m', 'wrap_deg',
           'ERROR_KEYS', 'STATUS_COUNTERS', 'ESTIMATION_GROUPS', 'estimation_errors',
           'commands_of', 'bag_activity_limits', 'run_command_activity', 'estimation_metrics',
           'estimate_is_truth']

ERROR_KEYS = ('attitude_max_abs_error_deg', 'attitude_rms_error_deg',
              'position_max_abs_error_m', 'position_rms_error_m')
STATUS_COUNTERS = ('missed_commands', 'late_commands', 'rejected_commands', 'finished', 'error',
                   'crashed')
_ATT = ATT_CHANNELS
_POS = POS_AXES
ESTIMATION_GROUPS = (
    # (key in metrics.json, state columns, axis names, unit scale)
    ('position_m', POS_AXES, _POS, 1.0),
    ('velocity_m_s', VEL_AXES, _POS, 1.0),
    ('attitude_deg', ATT_CHANNELS, _ATT, math.degrees(1.0)),
    ('rates_deg_s', ('p', 'q', 'r'), ('p', 'q', 'r'), math.degrees(1.0)),
)
"""Estimate-minus-truth groups: NED position (m) and velocity (m/s), Euler angles (deg, yaw
wrapped to [-180, 180)), body rates (deg/s)."""
ROTOR_COLUMNS = ('collective', 'lon_cyclic', 'lat_cyclic', 'tail_collective')


def wrap_deg(angle_deg):
    """Wrap to [-180, 180) deg."""
    return (np.asarray(angle_deg) + 180.0) % 360.0 - 180.0


def _bag_errors(run: Run):
    """:func:`tracking_errors` of a bag's steps: (t_s, errors); position errors only where the
    step has a position reference (NaN rows elsewhere), none when no step has one."""
    st = run.state
    sp = align(run.setpoint, st['step'])
    euler = np.column_stack([st[a] for a in _ATT])
    setp = np.column_stack([sp[a] for a in _ATT])
    pos = ref_pos = None
    if run.reference is not None:
        ref = align(run.reference, st['step'])
        valid = ref['attitude_mode'] == 0.0  # NaN (missing) and 1 (attitude mode) are excluded
        if valid.any():
            pos = np.column_stack([st[a] for a in _POS])
            ref_pos = np.column_stack([np.where(valid, ref[a], np.nan) for a in _POS])
    est = None
    if run.state_estimate is not None:
        e = align(run.state_estimate, st['step'])
        est = np.column_stack([e[a] for a in _ATT])
    return st['t_s'], tracking_errors(euler, setp, pos, ref_pos, estimate_euler_rad=est)


def bag_tracking_stats(run: Run, samples=False) -> dict:
    """:func:`window_stats` of a bag over the evaluation span and every scenario window: the
    form of ``RunResult.metrics`` (``{'evaluation': ..., window: ...}``)."""
    t, errors = _bag_errors(run)
    windows = {'evaluation': tuple(run.scenario['evaluation']), **run.scenario['windows']}
    return window_stats(t, errors, windows, samples=samples)


def attitude_errors_deg(run: Run) -> Optional[Dict[str, np.ndarray]]:
    """``{'t_s', 'roll', 'pitch', 'yaw'}`` state minus setpoint per state step, deg (NaN where
    the step has no setpoint; :func:`tracking_errors`); None without /heli/attitude_setpoint."""
    if run.setpoint is None:
        return None
    t, errors = _bag_errors(run)
    att = errors['attitude_deg'][0]
    return {'t_s': t, **{ax: att[:, i] for i, ax in enumerate(_ATT)}}


def position_errors_m(run: Run) -> Optional[Dict[str, np.ndarray]]:
    """``{'t_s', 'x', 'y', 'z'}`` state minus reference position per state step, m (NaN where
    the step has no reference or the reference is in attitude mode); None when no step has a
    position reference."""
    if run.reference is None:
        return None
    st = run.state
    ref = align(run.reference, st['step'])
    valid = ref['attitude_mode'] == 0.0  # NaN (missing) and 1 (attitude mode) are excluded
    if not valid.any():
        return None
    out = {'t_s': st['t_s']}
    for ax in _POS:
        out[ax] = np.where(valid, st[ax] - ref[ax], np.nan)
    return out


def _none_if_nan(x):
    return None if math.isnan(x) else x


def _span(stats) -> dict:
    """metrics.json's error keys of one window of :func:`bag_tracking_stats` (``samples=True``):
    max_abs and rms per axis (None without a step) and the sample counts."""
    att, pos = stats['attitude_deg'], stats.get('position_m')

    def per_axis(st, axes, what):
        return None if st is None else {a: _none_if_nan(st[a][what]) for a in axes}

    ctl = stats.get('attitude_control_deg')
    return {'attitude_max_abs_error_deg': per_axis(att, _ATT, 'max_abs'),
            'attitude_rms_error_deg': per_axis(att, _ATT, 'rms'),
            'position_max_abs_error_m': per_axis(pos, _POS, 'max_abs'),
            'position_rms_error_m': per_axis(pos, _POS, 'rms'),
            'attitude_control_max_abs_error_deg': per_axis(ctl, _ATT, 'max_abs'),
            'attitude_control_rms_error_deg': per_axis(ctl, _ATT, 'rms'),
            'attitude_samples': att['samples'], 'position_samples': 0 if pos is None else pos['samples']}


def estimation_errors(run: Run) -> Optional[Dict[str, dict]]:
    """``{'t_s': array, group: {axis: array}}``: /heli/state_estimate minus /heli/state at the
    same step (groups :data:`ESTIMATION_GROUPS`; NaN where a step has no estimate or the
    estimator does not know a field); None without /heli/state_estimate."""
    if run.state_estimate is None:
        return None
    est = align(run.state_estimate, run.state['step'])
    out = {'t_s': run.state['t_s']}
    for key, cols, axes, scale in ESTIMATION_GROUPS:
        g = {ax: scale * (est[c] - run.state[c]) for c, ax in zip(cols, axes)}
        if key == 'attitude_deg':
            g['yaw'] = wrap_deg(g['yaw'])
        out[key] = g
    return out


def estimate_is_truth(run: Run) -> bool:
    """True when /heli/state_estimate equals /heli/state bit for bit in every compared field on
    every step that has both (the ``ideal`` profile: the controllers see the truth)."""
    if run.state_estimate is None or not len(run.state_estimate['step']):
        return False
    st = align(run.state, run.state_estimate['step'])
    if not np.isfinite(st['t_s']).any():
        return False
    have = np.isfinite(st['t_s'])
    return all(np.array_equal(run.state_estimate[c][have], st[c][have])
               for _key, cols, _axes, _scale in ESTIMATION_GROUPS for c in cols)


def _est_span(err, start_s, end_s) -> dict:
    mask = (err['t_s'] >= start_s) & (err['t_s'] < end_s)
    out = {'start_s': start_s, 'end_s': end_s, 'samples': 0}
    for key, _cols, axes, _scale in ESTIMATION_GROUPS:
        rms, mx = {}, {}
        for ax in axes:
            e = err[key][ax][mask]
            e = e[np.isfinite(e)]
            out['samples'] = max(out['samples'], len(e))
            rms[ax] = float(math.sqrt(np.mean(e ** 2))) if len(e) else None
            mx[ax] = float(np.max(np.abs(e))) if len(e) else None
        out[key] = {'rms': rms, 'max_abs': mx}
    return out


def estimation_metrics(run: Run) -> Optional[dict]:
    """``estimation_error`` of metrics.json: RMS and max |estimate - truth| per axis of each
    :data:`ESTIMATION_GROUPS` group over the evaluation span (``evaluation`` [start, end],
    ``samples``) and per window (``windows``), and ``identical_to_truth``
    (:func:`estimate_is_truth`); None without /heli/state_estimate."""
    err = estimation_errors(run)
    if err is None:
        return None
    ev = run.scenario['evaluation']
    out = _est_span(err, ev[0], ev[1])
    out['evaluation'] = [out.pop('start_s'), out.pop('end_s')]
    out['identical_to_truth'] = estimate_is_truth(run)
    out['windows'] = {name: _est_span(err, a, b)
                      for name, (a, b) in run.scenario['windows'].items()}
    return out


def commands_of(run: Run):
    """``(t_s, command (N, 4))`` of /heli/rotor_cmd: each command at the sim time of the state
    it answers (commands whose state is not in the bag are dropped); None without commands."""
    rc = run.rotor_cmd
    if rc is None or not len(rc['step']):
        return None
    t = align(run.state, rc['step'])['t_s']
    keep = np.isfinite(t)
    if not keep.any():
        return None
    cmd = np.column_stack([rc[c] for c in ROTOR_COLUMNS])[keep]
    return t[keep], cmd


def bag_activity_limits(run: Run):
    """``(lower4, upper4, rate4, source)`` for a run's command activity.

    Travel limits from the scenario's ``plant.aircraft`` file (else the shipped aircraft);
    rate limits from the scenario's ``plant.profile`` servos, else the shipped realistic
    profile's (:func:`~heli_sim_pkg.analysis.activity.activity_limits`). ``source`` says which;
    when no rate limit can be found the rates are None (``at_rate_limit_fraction`` null) and
    ``source`` says why.
    """
    from heli_sim_pkg.plant import load_params
    plant = run.scenario.get('plant') or {}
    notes = []
    aircraft = plant.get('aircraft')
    try:
        params = load_params(aircraft) if aircraft else load_params()
    except (ValueError, OSError) as exc:
        notes.append(f'travel limits of the shipped aircraft (scenario aircraft: {exc})')
        params = load_params()
    profile = None
    name = plant.get('profile') or 'ideal'
    try:
        from heli_sim_pkg.aircraft.profile import load_profile
        profile = load_profile(name)
    except (ImportError, ValueError, OSError) as exc:
        notes.append(f'profile {name!r} not loaded ({exc})')
    try:
        lower, upper, rate, source = activity_limits(params, profile, with_source=True)
    except ActivityLimitsError as exc:
        (lower, upper), rate, source = travel_limits(params), (None,) * 4, \
            f'no rate limits: {exc}'
    return lower, upper, rate, '; '.join([source] + notes)


def run_command_activity(run: Run, limits=None) -> Optional[dict]:
    """``command_activity`` of metrics.json: :func:`~.activity.command_activity` of
    /heli/rotor_cmd over the whole run (``run``), the evaluation span (window ``evaluation``)
    and each scenario window; None without /heli/rotor_cmd.

    Parameters
    ----------
    run : Run
    limits : tuple, optional
        ``(lower4, upper4, rate4[, source])``; default :func:`bag_activity_limits`.
    """
    tc = commands_of(run)
    if tc is None:
        return None
    lim = bag_activity_limits(run) if limits is None else tuple(limits)
    lower, upper, rate = lim[:3]
    source = lim[3] if len(lim) > 3 else 'given'
    windows = {'evaluation': tuple(run.scenario['evaluation']), **run.scenario['windows']}
    return command_activity(tc[0], tc[1], lower, upper, rate, windows=windows,
                            rate_limit_source=source)


def compute_metrics(run: Run, limits=None) -> dict:
    """The metrics dict of one run (written as metrics.json).

    Keys: ``scenario``, ``controller``, ``mode``, ``bag``, ``sim_time_s``, ``wall_time_s``,
    ``realtime_factor``, the four :data:`ERROR_KEYS` (each ``{roll, pitch, yaw}`` or
    ``{x, y, z}``; position ones None without a position reference),
    ``attitude_control_max_abs_error_deg`` and ``attitude_control_rms_error_deg`` (the estimate
    minus the setpoint; None without /heli/state_estimate), ``evaluation``
    ``[start_s, end_s]``, ``attitude_samples``, ``position_samples``, ``steps``,
    ``windows`` {name: the same error keys over that window}, and the sim_status counters
    (:data:`STATUS_COUNTERS`, None without a /heli/sim_status), ``command_activity``
    (:func:`run_command_activity`, None without /heli/rotor_cmd) and ``estimation_error``
    (:func:`estimation_metrics`, None without /heli/state_estimate).

    Parameters
    ----------
    run : Run
    limits : tuple, optional
        Travel and rate limits of the command activity, ``(lower4, upper4, rate4[, source])``
        (default: from the scenario's aircraft and profile, :func:`bag_activity_limits`).

    Raises
    ------
    BagError
        No /heli/attitude_setpoint; no /heli/reference in a run that is not attitude-only
        (scenario ``mode`` other than ``attitude``).
    """
    if run.setpoint is None:
        raise BagError(run.path, 'missing: attitude metrics need it', '/heli/attitude_setpoint')
    if run.reference is None and run.scenario.get('mode') != 'attitude':
        raise BagError(run.path, 'missing: position metrics need it (only an attitude-only '
                                 'scenario may lack it)', '/heli/reference')
    stats = bag_tracking_stats(run, samples=True)
    status = run.sim_status or {}
    t_last = float(run.state['t_s'][-1])
    ev = run.scenario['evaluation']
    out = {
        'scenario': run.scenario.get('name'),
        'controller': run.controller,
        'mode': run.mode,
        'bag': run.path,
        'sim_time_s': float(status['sim_time_s']) if 'sim_time_s' in status else t_last,
        'wall_time_s': status.get('wall_time_s'),
        'realtime_factor': status.get('realtime_factor'),
        'steps': int(status['step']) if 'step' in status else int(run.state['step'][-1]),
    }
    out['evaluation'] = [ev[0], ev[1]]
    out.update(_span(stats['evaluation']))
    out['windows'] = {}
    for name, (start, end) in run.scenario['windows'].items():
        out['windows'][name] = {'start_s': start, 'end_s': end, **_span(stats[name])}
    for key in STATUS_COUNTERS:
        out[key] = status.get(key) if run.sim_status is not None else None
    out['command_activity'] = run_command_activity(run, limits)
    out['estimation_error'] = estimation_metrics(run)
    from heli_sim_pkg.analysis.coverage import coverage_metrics  # issue 13: damaged bags
    out['coverage'] = coverage_metrics(run)
    return out
