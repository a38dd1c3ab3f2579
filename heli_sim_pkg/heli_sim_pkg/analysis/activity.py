"""Command activity ("effort"): how hard a controller works its four blade-pitch commands.

Pure: numpy; no rclpy. One function for the bag analysis and the in-process
runner (:func:`command_activity`), and the limits it is measured against
(:func:`activity_limits`). Definitions (docs/analysis.md, "Command activity"), per channel
(``collective``, ``lon``, ``lat``, ``tail``) over the N samples of a span (the whole run, or a
window ``[start_s, end_s)``), command u_k at sim time t_k (the command answering state k):

- ``tv_per_s`` = sum_k |u_k - u_{k-1}| / (t_{N-1} - t_0), rad/s (total variation per second);
- ``at_limit_fraction`` = share of the N samples with u_k <= lower + tol or u_k >= upper - tol
  (tol = ``limit_tol_rad``, default 1e-3 of the travel range: the command sits at, or beyond,
  a travel limit);
- ``at_rate_limit_fraction`` = share of the N - 1 steps with |u_k - u_{k-1}| / (t_k - t_{k-1})
  >= rate limit (a real servo could not follow that step);
- ``hf_power_fraction`` = share of the command's power above ``hf_cutoff_hz``: a Hann-windowed
  periodogram (that of :func:`scipy.signal.periodogram`, mean removed) of the uniformly sampled command,
  sum of the one-sided PSD over the bins f > cutoff divided by the sum over all bins.

A span with fewer than 2 finite samples gives None for every field; a constant command (it
varies by no more than ``CONSTANT_RAD``) gives 0 for every field, never NaN.
"""

from __future__ import annotations

import math
from typing import Optional

import numpy as np

__all__ = ['CHANNELS', 'FIELDS', 'HF_CUTOFF_HZ', 'LIMIT_TOL_FRACTION', 'CONSTANT_RAD',
           'command_activity', 'channel_activity', 'hf_power_fraction', 'activity_limits',
           'travel_limits',
           'ActivityLimitsError']

CHANNELS = ('collective', 'lon', 'lat', 'tail')
"""Command channels, in the order of the command columns (RotorCommand / RotorInputs)."""
FIELDS = ('tv_per_s', 'at_limit_fraction', 'at_rate_limit_fraction', 'hf_power_fraction')
HF_CUTOFF_HZ = 10.0
"""Default cutoff of ``hf_power_fraction``, Hz (issue 10: "share of the command's power above
10 Hz")."""
LIMIT_TOL_FRACTION = 1e-3
"""Default at-limit tolerance as a fraction of the channel's travel range (the controllers' output
limits are stored rounded, e.g. u_max = 88.971, which puts a saturated command ~1e-6 rad off the
plant's limit; 1e-3 of a 0.35 rad range = 3.5e-4 rad = 0.02 deg)."""
CONSTANT_RAD = 1e-12
"""A command whose peak-to-peak over a span is at most this is constant: its hf fraction is 0."""
_RATE_REL_TOL = 1e-9   # |du|/dt >= rate * (1 - tol): a step exactly at the rate limit counts
_UNIFORM_REL_TOL = 1e-6
_FREQ_REL_TOL = 1e-9    # a bin at the cutoff (10.000000000000002 Hz) is not above it


class ActivityLimitsError(ValueError):
    """The rate limits cannot be determined (no servos in the profile and no realistic profile)."""


def _as_limits(name, value, n=4, allow_none=False):
    if value is None and allow_none:
        return (None,) * n
    vals = list(value) if not np.isscalar(value) else [value] * n
    if len(vals) != n:
        raise ValueError(f'{name}: expected {n} values ({", ".join(CHANNELS)}), got {len(vals)}')
    out = []
    for ch, v in zip(CHANNELS, vals):
        if v is None and allow_none:
            out.append(None)
            continue
        v = float(v)
        if math.isnan(v):
            raise ValueError(f'{name}: {ch} = nan')
        out.append(v)
    return tuple(out)


def _uniform(t_s: np.ndarray, u: np.ndarray):
    """(u on a uniform grid, sample rate Hz): linear interpolation onto the median step when
    the samples are not uniform (e.g. a command missing from a bag)."""
    dt = float(np.median(np.diff(t_s)))
    if np.max(np.abs(np.diff(t_s) - dt)) <= _UNIFORM_REL_TOL * dt:
        return u, 1.0 / dt
    n = int(round((t_s[-1] - t_s[0]) / dt)) + 1
    grid = t_s[0] + dt * np.arange(n)
    return np.interp(grid, t_s, u), 1.0 / dt


def hf_power_fraction(t_s, u, cutoff_hz=HF_CUTOFF_HZ) -> Optional[float]:
    """Share of the power of ``u`` (mean removed) above ``cutoff_hz``.

    Parameters
    ----------
    t_s : array (N,)
        Sample times, s, increasing (resampled linearly onto the median step if not uniform).
    u : array (N,)
        The command, rad (finite).
    cutoff_hz : float
        Bins with frequency strictly above this are "high frequency".

    Returns
    -------
    float or None
        In [0, 1]; 0 for a constant command (peak-to-peak <= :data:`CONSTANT_RAD`); None with
        fewer than 2 samples, or when the Nyquist frequency (half the sample rate) is not above
        ``cutoff_hz`` (nothing above the cutoff can be seen).

    Notes
    -----
    Estimator: one periodogram of the whole span, Hann window (periodic), constant detrend,
    one-sided PSD (:func:`scipy.signal.periodogram`); the ratio does not depend on the PSD
    scaling. The Hann window makes the span's ends meet at zero, so a command that trends over
    the span (not periodic) does not leak its end-to-start jump into the high bins. A sine that
    completes a whole number of periods in the span (and sits >= 2 bins from DC and Nyquist)
    keeps its power share exactly. Resolution = 1 / span. Only frequencies up to the Nyquist
    frequency fs/2 exist in a sampled command (fs = the state rate: 100 Hz at 200 Hz); power
    that a controller puts there is counted as high frequency, nothing above fs/2 is seen.
    """
    t = np.asarray(t_s, dtype=float)
    x = np.asarray(u, dtype=float)
    if len(x) < 2:
        return None
    if float(np.ptp(x)) <= CONSTANT_RAD:
        return 0.0
    x, fs = _uniform(t, x)
    edge_hz = cutoff_hz * (1.0 + _FREQ_REL_TOL)  # fs = 1/median(dt) carries rounding
    if not fs / 2.0 > edge_hz:
        return None
    f, pxx = _periodogram(x, fs)
    total = float(np.sum(pxx))
    if not total > 0.0:
        return 0.0
    return float(np.sum(pxx[f > edge_hz]) / total)


def _periodogram(x, fs):
    """(f, one-sided power per bin) of ``x``: mean removed, periodic Hann window, rfft.

    :func:`scipy.signal.periodogram` (``window='hann', detrend='constant', scaling='density'``)
    up to its constant scale 1 / (fs sum(w^2)), which a power share does not see; written out
    because scipy's general path cost ~1.5 ms a call, 20 ms of a campaign run's 130 (the shares
    agree to ~1e-15: heli_sim_pkg/test/test_analysis_activity.py)."""
    n = len(x)
    w = 0.5 - 0.5 * np.cos((2.0 * math.pi / n) * np.arange(n))
    X = np.fft.rfft(w * (x - np.mean(x)))
    p = X.real * X.real + X.imag * X.imag
    p[1:(n + 1) // 2] *= 2.0          # one-sided: the Nyquist bin of an even n is not doubled
    return np.arange(len(p)) * (fs / n), p


def channel_activity(t_s, u, lower, upper, rate_limit_rad_s, hf_cutoff_hz=HF_CUTOFF_HZ,
                     limit_tol_rad=None) -> dict:
    """The four activity fields of one channel over the given samples (non-finite u dropped).

    Parameters
    ----------
    t_s, u : array (N,)
        Sample times (s, increasing) and the command (rad).
    lower, upper : float
        Travel limits, rad.
    rate_limit_rad_s : float or None
        The servo rate limit, rad/s (None: ``at_rate_limit_fraction`` is None).
    hf_cutoff_hz : float
    limit_tol_rad : float, optional
        Default :data:`LIMIT_TOL_FRACTION` * (upper - lower).

    Returns
    -------
    dict
        :data:`FIELDS` -> float (None for fewer than 2 finite samples).
    """
    t = np.asarray(t_s, dtype=float)
    x = np.asarray(u, dtype=float)
    ok = np.isfinite(x)
    t, x = t[ok], x[ok]
    if len(x) < 2:
        return {k: None for k in FIELDS}
    tol = LIMIT_TOL_FRACTION * (upper - lower) if limit_tol_rad is None else float(limit_tol_rad)
    span_s = float(t[-1] - t[0])
    du = np.abs(np.diff(x))
    dt = np.diff(t)
    if float(np.ptp(x)) <= CONSTANT_RAD:
        tv, rate_frac, hf = 0.0, 0.0, 0.0
    else:
        tv = float(np.sum(du) / span_s)
        hf = hf_power_fraction(t, x, hf_cutoff_hz)
        rate_frac = None
        if rate_limit_rad_s is not None:
            rate_frac = float(np.mean(du / dt >= rate_limit_rad_s * (1.0 - _RATE_REL_TOL)))
    if rate_limit_rad_s is None:
        rate_frac = None
    at_lim = float(np.mean((x <= lower + tol) | (x >= upper - tol)))
    return {'tv_per_s': tv, 'at_limit_fraction': at_lim, 'at_rate_limit_fraction': rate_frac,
            'hf_power_fraction': hf}


def _span(t, cmd, mask, lower, upper, rate, hf_cutoff_hz, tol):
    return {ch: channel_activity(t[mask], cmd[mask, i], lower[i], upper[i], rate[i],
                                 hf_cutoff_hz, tol[i])
            for i, ch in enumerate(CHANNELS)}


def command_activity(t_s, command, lower, upper, rate_limit_rad_s, windows=None,
                     hf_cutoff_hz=HF_CUTOFF_HZ, limit_tol_rad=None,
                     rate_limit_source=None) -> dict:
    """Command activity of a run, for the whole run and each window (docs/analysis.md).

    Parameters
    ----------
    t_s : array (N,)
        Sim time of each command's state step, s (strictly increasing).
    command : array (N, 4)
        collective, lon, lat, tail blade pitch commanded (rad) -- the controller's command
        (/heli/rotor_cmd) answering each state step; NaN rows (no command) are skipped.
    lower, upper : sequence of 4 float
        Travel limits per channel, rad (:func:`activity_limits`).
    rate_limit_rad_s : sequence of 4 float (or None entries)
        Servo rate limits, rad/s (None: that channel's ``at_rate_limit_fraction`` is None).
    windows : mapping, optional
        name -> (start_s, end_s): samples with start_s <= t < end_s.
    hf_cutoff_hz : float
        Cutoff of ``hf_power_fraction``, Hz (> 0).
    limit_tol_rad : sequence of 4 float, optional
        At-limit tolerance per channel (default :data:`LIMIT_TOL_FRACTION` of the range).
    rate_limit_source : str, optional
        Where the rate limits come from (copied into the result).

    Returns
    -------
    dict
        ``{'run': {ch: {field: value}}, 'windows': {name: {ch: {...}}},
        'rate_limit_rad_s': {ch: x}, 'travel_limits_rad': {ch: [lower, upper]},
        'at_limit_tol_rad': {ch: tol}, 'hf_cutoff_hz': x, 'rate_limit_source': str or None,
        'samples': N}``; JSON-able (None for what cannot be measured).

    Raises
    ------
    ValueError
        Shapes, limits (lower >= upper, rate <= 0), non-finite or non-increasing times,
        cutoff <= 0, a window with end < start -- naming the argument.
    """
    t = np.asarray(t_s, dtype=float)
    cmd = np.asarray(command, dtype=float)
    if t.ndim != 1:
        raise ValueError(f't_s: expected a 1-D array, got shape {t.shape}')
    if cmd.ndim != 2 or cmd.shape != (len(t), 4):
        raise ValueError(f'command: expected shape ({len(t)}, 4) (collective, lon, lat, tail), '
                         f'got {cmd.shape}')
    if not np.all(np.isfinite(t)):
        raise ValueError('t_s: contains non-finite times')
    if len(t) > 1 and not np.all(np.diff(t) > 0):
        raise ValueError('t_s: times must be strictly increasing')
    lo = _as_limits('lower', lower)
    up = _as_limits('upper', upper)
    rate = _as_limits('rate_limit_rad_s', rate_limit_rad_s, allow_none=True)
    for ch, a, b, r in zip(CHANNELS, lo, up, rate):
        if not (math.isfinite(a) and math.isfinite(b) and a < b):
            raise ValueError(f'lower/upper: {ch}: need finite lower < upper, got [{a}, {b}]')
        if r is not None and not r > 0:
            raise ValueError(f'rate_limit_rad_s: {ch}: must be > 0 (or None), got {r}')
    hf_cutoff_hz = float(hf_cutoff_hz)
    if not (math.isfinite(hf_cutoff_hz) and hf_cutoff_hz > 0):
        raise ValueError(f'hf_cutoff_hz: must be > 0, got {hf_cutoff_hz}')
    tol = tuple(LIMIT_TOL_FRACTION * (b - a) for a, b in zip(lo, up)) if limit_tol_rad is None \
        else _as_limits('limit_tol_rad', limit_tol_rad)
    out = {'run': _span(t, cmd, np.ones(len(t), bool), lo, up, rate, hf_cutoff_hz, tol),
           'windows': {}}
    for name, win in (windows or {}).items():
        start, end = float(win[0]), float(win[1])
        if end < start:
            raise ValueError(f'windows: {name}: end {end} < start {start}')
        mask = (t >= start) & (t < end)
        out['windows'][str(name)] = _span(t, cmd, mask, lo, up, rate, hf_cutoff_hz, tol)
    out['rate_limit_rad_s'] = dict(zip(CHANNELS, rate))
    out['travel_limits_rad'] = {ch: [a, b] for ch, a, b in zip(CHANNELS, lo, up)}
    out['at_limit_tol_rad'] = dict(zip(CHANNELS, (float(x) for x in tol)))
    out['hf_cutoff_hz'] = hf_cutoff_hz
    out['rate_limit_source'] = rate_limit_source
    out['samples'] = int(len(t))
    return out


def _load_realistic():
    """The shipped realistic profile (helper B's loader), or ActivityLimitsError."""
    try:
        from heli_sim_pkg.aircraft.profile import load_profile
    except ImportError as exc:
        raise ActivityLimitsError(
            'profile: no servos given and the realistic profile cannot be loaded '
            f'(heli_sim_pkg.aircraft.profile: {exc}); pass rate limits explicitly') from None
    try:
        return load_profile('realistic')
    except (ValueError, OSError) as exc:
        raise ActivityLimitsError(
            f'profile: no servos given and the realistic profile cannot be loaded ({exc}); '
            'pass rate limits explicitly') from None


def travel_limits(params):
    """``(lower4, upper4)`` travel limits (rad) of the 4 channels from a HeliParams: collective
    [min, max], lon and lat cyclic +-max, tail [min, max] (what ``plant.clip_inputs`` clips to)."""
    lower = (float(params.collective_min_rad), -float(params.lon_cyclic_max_rad),
             -float(params.lat_cyclic_max_rad), float(params.tail_collective_min_rad))
    upper = (float(params.collective_max_rad), float(params.lon_cyclic_max_rad),
             float(params.lat_cyclic_max_rad), float(params.tail_collective_max_rad))
    return lower, upper


def activity_limits(params, profile=None, with_source=False):
    """Travel limits (from the aircraft) and rate limits (from the servos) of the 4 channels.

    Parameters
    ----------
    params : HeliParams
        ``collective_min_rad``/``collective_max_rad``, ``lon_cyclic_max_rad`` (+-),
        ``lat_cyclic_max_rad`` (+-), ``tail_collective_min_rad``/``tail_collective_max_rad``
        (the limits the simulator clips to, ``plant.clip_inputs``).
    profile : Profile, optional
        Its ``servos`` (mapping ``swashplate``/``tail`` -> spec with ``rate_limit_rad_s``) give
        the rate limits. None, or a profile without servos (ideal actuators), uses the shipped
        ``realistic`` profile's servos: the rate a real servo could follow.
    with_source : bool
        Also return where the rate limits come from (``profile <name> servos``).

    Returns
    -------
    (lower4, upper4, rate4) or (lower4, upper4, rate4, source)
        Tuples of float in CHANNELS order (rad, rad, rad/s).

    Raises
    ------
    ActivityLimitsError
        The fallback is needed and the realistic profile cannot be loaded, or it has no servos.
    """
    lower, upper = travel_limits(params)
    servos = getattr(profile, 'servos', None) if profile is not None else None
    src, why = profile, ''
    if not servos:
        why = (' (no profile given)' if profile is None else
               f' (profile {getattr(profile, "name", "?")} has ideal actuators)')
        src = _load_realistic()
        servos = getattr(src, 'servos', None)
        if not servos:
            raise ActivityLimitsError(f'profile: the realistic profile '
                                      f'({getattr(src, "source_path", "?")}) has no servos')
    try:
        sw, tail = servos['swashplate'], servos['tail']
    except KeyError as exc:
        raise ActivityLimitsError(f'profile: servos: missing {exc} (need swashplate and tail)') \
            from None
    rate = (float(sw.rate_limit_rad_s),) * 3 + (float(tail.rate_limit_rad_s),)
    source = f'profile {getattr(src, "name", "?")} servos{why}'
    return (lower, upper, rate, source) if with_source else (lower, upper, rate)

