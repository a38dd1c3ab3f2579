"""Error metrics of a run over the scenario's evaluation span and named windows.

Definitions (docs/analysis.md): for each state step k with sim time t_k in [start_s, end_s):
attitude error e_k = state Euler angle(k) - attitude setpoint answering k (yaw wrapped to
[-180, 180) deg); position error = state position(k) - reference position answering k (NED, m).
max_abs = max |e_k|, rms = sqrt(mean e_k^2) over the steps that have both.
"""

from __future__ import annotations

import math
from typing import Dict, Optional

import numpy as np

from heli_sim_pkg.analysis.run import BagError, Run, align

__all__ = ['compute_metrics', 'attitude_errors_deg', 'position_errors_m', 'wrap_deg',
           'ERROR_KEYS', 'STATUS_COUNTERS']

ERROR_KEYS = ('attitude_max_abs_error_deg', 'attitude_rms_error_deg',
              'position_max_abs_error_m', 'position_rms_error_m')
STATUS_COUNTERS = ('missed_commands', 'late_commands', 'rejected_commands', 'finished', 'error')
_ATT = ('roll', 'pitch', 'yaw')
_POS = ('x', 'y', 'z')


def wrap_deg(angle_deg):
    """Wrap to [-180, 180) deg."""
    return (np.asarray(angle_deg) + 180.0) % 360.0 - 180.0


def attitude_errors_deg(run: Run) -> Optional[Dict[str, np.ndarray]]:
    """``{'t_s', 'roll', 'pitch', 'yaw'}`` state minus setpoint per state step, deg (NaN where
    the step has no setpoint); None without /heli/attitude_setpoint."""
    if run.setpoint is None:
        return None
    sp = align(run.setpoint, run.state['step'])
    out = {'t_s': run.state['t_s']}
    for ax in _ATT:
        out[ax] = np.degrees(run.state[ax] - sp[ax])
    out['yaw'] = wrap_deg(out['yaw'])
    return out


def position_errors_m(run: Run) -> Optional[Dict[str, np.ndarray]]:
    """``{'t_s', 'x', 'y', 'z'}`` state minus reference position per state step, m (NaN where
    the step has no reference or the reference is in attitude mode); None when no step has a
    position reference."""
    if run.reference is None:
        return None
    ref = align(run.reference, run.state['step'])
    valid = ref['attitude_mode'] == 0.0  # NaN (missing) and 1 (attitude mode) are excluded
    if not valid.any():
        return None
    out = {'t_s': run.state['t_s']}
    for ax in _POS:
        out[ax] = np.where(valid, run.state[ax] - ref[ax], np.nan)
    return out


def _stats(err: Optional[dict], axes, start_s, end_s):
    if err is None:
        return None, None, 0
    mask = (err['t_s'] >= start_s) & (err['t_s'] < end_s)
    mx, rms, n = {}, {}, 0
    for ax in axes:
        e = err[ax][mask]
        e = e[np.isfinite(e)]
        n = max(n, len(e))
        mx[ax] = float(np.max(np.abs(e))) if len(e) else None
        rms[ax] = float(math.sqrt(np.mean(e ** 2))) if len(e) else None
    return mx, rms, n


def _span(att, pos, start_s, end_s) -> dict:
    amax, arms, na = _stats(att, _ATT, start_s, end_s)
    pmax, prms, npos = _stats(pos, _POS, start_s, end_s)
    return {'start_s': start_s, 'end_s': end_s,
            'attitude_max_abs_error_deg': amax, 'attitude_rms_error_deg': arms,
            'position_max_abs_error_m': pmax, 'position_rms_error_m': prms,
            'attitude_samples': na, 'position_samples': npos}


def compute_metrics(run: Run) -> dict:
    """The metrics dict of one run (written as metrics.json).

    Keys: ``scenario``, ``controller``, ``mode``, ``bag``, ``sim_time_s``, ``wall_time_s``,
    ``realtime_factor``, the four :data:`ERROR_KEYS` (each ``{roll, pitch, yaw}`` or
    ``{x, y, z}``; position ones None without a position reference), ``evaluation``
    ``[start_s, end_s]``, ``attitude_samples``, ``position_samples``, ``steps``,
    ``windows`` {name: the same error keys over that window}, and the sim_status counters
    (:data:`STATUS_COUNTERS`, None without a /heli/sim_status).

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
    att = attitude_errors_deg(run)
    pos = position_errors_m(run)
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
    span = _span(att, pos, ev[0], ev[1])
    out['evaluation'] = [span.pop('start_s'), span.pop('end_s')]
    out.update(span)
    out['windows'] = {}
    for name, (start, end) in run.scenario['windows'].items():
        out['windows'][name] = _span(att, pos, start, end)
    for key in STATUS_COUNTERS:
        out[key] = status.get(key) if run.sim_status is not None else None
    return out
