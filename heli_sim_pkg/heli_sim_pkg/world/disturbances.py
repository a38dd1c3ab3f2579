"""Disturbance schedule: pulses, payload changes and wind (steady, 1-cosine gust, Dryden).

Pure core: numpy, scipy.linalg and the standard library only (no rclpy). The ``disturbance``
node samples a :class:`DisturbanceSchedule` at sim time and publishes the result; the plant
adds forces/moments in the body frame (FRD), the wind in NED, and takes the mass/inertia
overrides as its new mass properties.

Every ``sample(t_s)`` is a pure function of ``t_s`` and of the schedule's seed: the Dryden
turbulence is precomputed on a fixed time grid when the schedule is built, and linearly
interpolated between grid points, so a run repeats exactly whatever the sampling order.

Timing convention: every interval is half-open, ``start_s <= t < start_s + width_s``; an
override (payload) applies for ``t >= start_s``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, List, Mapping, Optional, Sequence, Tuple

import numpy as np
import scipy.linalg

__all__ = [
    'DisturbanceSample', 'DisturbanceSpecError', 'Pulse', 'PayloadStep', 'PayloadRamp',
    'SteadyWind', 'Gust1Cos', 'Dryden', 'DisturbanceSchedule', 'make_event',
    'normalize_event_spec', 'scale_load_events', 'LOAD_FIELDS', 'EVENT_TYPES', 'dryden_parameters', 'dryden_psd',
    'TABLE4_INITIAL_MASS_KG', 'TABLE4_INITIAL_INERTIA_KG_M2', 'TABLE4_MODIFY_MASS_KG',
    'TABLE4_MODIFY_INERTIA_KG_M2',
]

# Paper Table 4 (ALIGN E1 PLUS): initial and "modify" (payload dropped) mass properties.
TABLE4_INITIAL_MASS_KG = 30.0
TABLE4_INITIAL_INERTIA_KG_M2 = (0.51, 0.69, 1.26)
TABLE4_MODIFY_MASS_KG = 15.0
TABLE4_MODIFY_INERTIA_KG_M2 = (0.42, 0.57, 0.91)

_FT = 0.3048  # m per ft


class DisturbanceSpecError(ValueError):
    """Invalid disturbance event/schedule; ``field`` names the field (e.g. ``width_s``)."""

    def __init__(self, field_name: str, reason: str, index: Optional[int] = None):
        self.field = field_name
        self.index = index
        self.reason = reason
        where = f'disturbances[{index}].{field_name}' if index is not None else field_name
        self.path = where
        super().__init__(f'{where}: {reason}')


@dataclass(frozen=True)
class DisturbanceSample:
    """Disturbance at one instant.

    Attributes
    ----------
    force_body_n : numpy.ndarray, shape (3,)
        External force in the body frame FRD (N), added to the plant's forces.
    moment_body_nm : numpy.ndarray, shape (3,)
        External moment about the body axes FRD (N*m).
    wind_ned_m_s : numpy.ndarray, shape (3,)
        Wind velocity (air relative to ground) in NED (m/s); z positive down.
    mass_override_kg : float or None
        The plant's mass from now on, or None (no payload event has started).
    inertia_override_kg_m2 : numpy.ndarray, shape (3,), or None
        The plant's principal inertias (Ixx, Iyy, Izz) from now on, or None.
    """

    force_body_n: np.ndarray
    moment_body_nm: np.ndarray
    wind_ned_m_s: np.ndarray
    mass_override_kg: Optional[float]
    inertia_override_kg_m2: Optional[np.ndarray]


# --------------------------------------------------------------------------------------
# Events
# --------------------------------------------------------------------------------------

def _v3(value, name) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.shape != (3,) or not np.all(np.isfinite(arr)):
        raise DisturbanceSpecError(name, f'expected 3 finite numbers, got {value!r}')
    return arr


def _nonneg(value, name) -> float:
    v = float(value)
    if not math.isfinite(v) or v < 0.0:
        raise DisturbanceSpecError(name, f'must be a finite number >= 0, got {value!r}')
    return v


def _pos(value, name) -> float:
    v = float(value)
    if not math.isfinite(v) or v <= 0.0:
        raise DisturbanceSpecError(name, f'must be a finite number > 0, got {value!r}')
    return v


class Pulse:
    """Rectangular force and/or moment pulse (the paper's "rectangular wave disturbance").

    On for ``start_s <= t < start_s + width_s``.

    Parameters
    ----------
    start_s : float
        Start time (s), >= 0.
    width_s : float
        Width (s), > 0.
    force_body_n, moment_body_nm : sequence of 3 float
        Force (N) and moment (N*m) in the body frame FRD while on.
    """

    kind = 'pulse'

    def __init__(self, start_s: float, width_s: float, force_body_n=(0.0, 0.0, 0.0),
                 moment_body_nm=(0.0, 0.0, 0.0)):
        self.start_s = _nonneg(start_s, 'start_s')
        self.width_s = _pos(width_s, 'width_s')
        self.force_body_n = _v3(force_body_n, 'force_body_n')
        self.moment_body_nm = _v3(moment_body_nm, 'moment_body_nm')

    @property
    def end_s(self) -> float:
        """First instant at which the pulse is off again (s)."""
        return self.start_s + self.width_s

    def active(self, t_s):
        """True while the pulse is on (half-open interval); elementwise on an array of times."""
        return (self.start_s <= t_s) & (t_s < self.end_s)


class PayloadStep:
    """Mass properties jump to new values at ``start_s`` and hold (paper Table 4 "modify").

    Parameters
    ----------
    start_s : float
        Time of the change (s), >= 0.
    mass_kg : float
        New mass (kg), > 0.
    inertia_kg_m2 : sequence of 3 float
        New principal inertias Ixx, Iyy, Izz (kg*m^2), > 0.
    """

    kind = 'payload_step'

    def __init__(self, start_s: float, mass_kg: float = TABLE4_MODIFY_MASS_KG,
                 inertia_kg_m2=TABLE4_MODIFY_INERTIA_KG_M2):
        self.start_s = _nonneg(start_s, 'start_s')
        self.mass_kg = _pos(mass_kg, 'mass_kg')
        self.inertia_kg_m2 = _v3(inertia_kg_m2, 'inertia_kg_m2')
        if np.any(self.inertia_kg_m2 <= 0):
            raise DisturbanceSpecError('inertia_kg_m2', f'must be > 0, got {list(inertia_kg_m2)}')

    @property
    def end_s(self) -> float:
        """End of the change (s): a step is instantaneous."""
        return self.start_s

    def mass_properties(self, t_s: float) -> Tuple[float, np.ndarray]:
        """(mass_kg, inertia_kg_m2) for ``t_s >= start_s``."""
        return self.mass_kg, self.inertia_kg_m2.copy()


class PayloadRamp:
    """Spraying: mass falls at a constant flow rate from ``initial_mass_kg`` to ``floor_mass_kg``.

    m(t) = max(floor, m0 - flow * (t - start_s)) for t >= start_s, i.e. the ramp lasts
    (m0 - floor) / flow seconds and then holds at the floor. Inertias are interpolated
    linearly by mass fraction, I(t) = I_empty + f (I_full - I_empty) with
    f = (m - floor) / (m0 - floor): the tank is treated as a mass whose inertia contribution
    scales with its content (a simplification; the centre of mass is assumed fixed).

    Parameters
    ----------
    start_s : float
        Start of spraying (s), >= 0.
    flow_rate_kg_s : float
        Mass flow (kg/s), > 0.
    initial_mass_kg, floor_mass_kg : float
        Mass at the start and when the tank is empty (kg); 0 < floor < initial.
    full_inertia_kg_m2, empty_inertia_kg_m2 : sequence of 3 float
        Inertias at initial and floor mass (kg*m^2), > 0.
    """

    kind = 'payload_ramp'

    def __init__(self, start_s: float, flow_rate_kg_s: float,
                 initial_mass_kg: float = TABLE4_INITIAL_MASS_KG,
                 floor_mass_kg: float = TABLE4_MODIFY_MASS_KG,
                 full_inertia_kg_m2=TABLE4_INITIAL_INERTIA_KG_M2,
                 empty_inertia_kg_m2=TABLE4_MODIFY_INERTIA_KG_M2):
        self.start_s = _nonneg(start_s, 'start_s')
        self.flow_rate_kg_s = _pos(flow_rate_kg_s, 'flow_rate_kg_s')
        self.initial_mass_kg = _pos(initial_mass_kg, 'initial_mass_kg')
        self.floor_mass_kg = _pos(floor_mass_kg, 'floor_mass_kg')
        if self.floor_mass_kg >= self.initial_mass_kg:
            raise DisturbanceSpecError('floor_mass_kg', f'must be < initial_mass_kg='
                                       f'{self.initial_mass_kg}, got {self.floor_mass_kg}')
        self.full_inertia_kg_m2 = _v3(full_inertia_kg_m2, 'full_inertia_kg_m2')
        self.empty_inertia_kg_m2 = _v3(empty_inertia_kg_m2, 'empty_inertia_kg_m2')
        for name, arr in (('full_inertia_kg_m2', self.full_inertia_kg_m2),
                          ('empty_inertia_kg_m2', self.empty_inertia_kg_m2)):
            if np.any(arr <= 0):
                raise DisturbanceSpecError(name, f'must be > 0, got {arr.tolist()}')

    @property
    def end_s(self) -> float:
        """Time the floor mass is reached (s)."""
        return self.start_s + (self.initial_mass_kg - self.floor_mass_kg) / self.flow_rate_kg_s

    def mass_properties(self, t_s: float) -> Tuple[float, np.ndarray]:
        """(mass_kg, inertia_kg_m2) for ``t_s >= start_s``."""
        m = max(self.floor_mass_kg,
                self.initial_mass_kg - self.flow_rate_kg_s * (t_s - self.start_s))
        frac = (m - self.floor_mass_kg) / (self.initial_mass_kg - self.floor_mass_kg)
        inertia = self.empty_inertia_kg_m2 + frac * (self.full_inertia_kg_m2 - self.empty_inertia_kg_m2)
        return m, inertia


class SteadyWind:
    """Constant wind (NED, m/s) for ``start_s <= t < end_s`` (end None: to the end)."""

    kind = 'steady_wind'

    def __init__(self, wind_ned_m_s, start_s: float = 0.0, end_s: Optional[float] = None):
        self.wind_ned_m_s = _v3(wind_ned_m_s, 'wind_ned_m_s')
        self.start_s = _nonneg(start_s, 'start_s')
        self.end_s = None if end_s is None else float(end_s)
        if self.end_s is not None and self.end_s <= self.start_s:
            raise DisturbanceSpecError('end_s', f'must be > start_s={self.start_s}, got {end_s!r}')

    def active(self, t_s):
        """True while the wind blows (half-open interval); elementwise on an array of times."""
        return (t_s >= self.start_s) & (True if self.end_s is None else t_s < self.end_s)

    def wind(self, t_s: float) -> np.ndarray:
        """Wind (NED, m/s) at ``t_s``."""
        return self.wind_ned_m_s.copy() if self.active(t_s) else np.zeros(3)


class Gust1Cos:
    """Discrete 1-cosine gust (MIL-F-8785C 3.7.4 shape), NED amplitude vector.

    ``shape='full'`` (default): v = (A/2)(1 - cos(2 pi (t - start)/duration)) on
    [start, start + duration), zero outside: the gust rises and falls, peak A at mid-time.
    ``shape='ramp'``: the MIL-F-8785C half form, v = (A/2)(1 - cos(pi (t - start)/duration))
    on [start, start + duration) and v = A afterwards (a smooth step into a new wind).
    The standard gives the gust length d_m in metres; with a nominal airspeed V the
    duration is d_m / V (``length_m`` and ``airspeed_m_s`` may be given instead of
    ``duration_s``).

    Parameters
    ----------
    amplitude_ned_m_s : sequence of 3 float
        Peak gust velocity vector (NED, m/s).
    start_s : float
        Gust start (s).
    duration_s : float
        Duration (s), > 0.
    shape : {'full', 'ramp'}
    """

    kind = 'gust_1cos'

    def __init__(self, amplitude_ned_m_s, start_s: float, duration_s: float, shape: str = 'full'):
        self.amplitude_ned_m_s = _v3(amplitude_ned_m_s, 'amplitude_ned_m_s')
        self.start_s = _nonneg(start_s, 'start_s')
        self.duration_s = _pos(duration_s, 'duration_s')
        if shape not in ('full', 'ramp'):
            raise DisturbanceSpecError('shape', f"must be 'full' or 'ramp', got {shape!r}")
        self.shape = shape

    @property
    def end_s(self) -> float:
        """End of the gust's shaped part (s)."""
        return self.start_s + self.duration_s

    def wind(self, t_s: float) -> np.ndarray:
        """Gust velocity (NED, m/s) at ``t_s``."""
        if t_s < self.start_s:
            return np.zeros(3)
        x = (t_s - self.start_s) / self.duration_s
        if x >= 1.0:
            return np.zeros(3) if self.shape == 'full' else self.amplitude_ned_m_s.copy()
        k = 2.0 * math.pi if self.shape == 'full' else math.pi
        return self.amplitude_ned_m_s * (0.5 * (1.0 - math.cos(k * x)))


def dryden_parameters(altitude_m: float, wind_speed_20ft_m_s: Optional[float] = None,
                      intensity_m_s: Optional[float] = None):
    """Low-altitude Dryden scale lengths and intensities (MIL-F-8785C / MIL-HDBK-1797).

    With h in ft (clamped to [10, 1000] ft, the low-altitude model's range):
    L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2 (ft);
    sigma_w = 0.1 W20 (or the given ``intensity_m_s``),
    sigma_u = sigma_v = sigma_w / (0.177 + 0.000823 h)^0.4.

    Parameters
    ----------
    altitude_m : float
        Height above ground (m), > 0.
    wind_speed_20ft_m_s : float, optional
        W20, mean wind speed at 20 ft (m/s): 7.7 light, 15.4 moderate, 23.2 severe (15/30/45 kt).
    intensity_m_s : float, optional
        sigma_w directly (m/s). Exactly one of the two.

    Returns
    -------
    (lengths_m, sigmas_m_s) : tuple of two numpy arrays of shape (3,)
        (L_u, L_v, L_w) in m and (sigma_u, sigma_v, sigma_w) in m/s.
    """
    if (wind_speed_20ft_m_s is None) == (intensity_m_s is None):
        raise DisturbanceSpecError('wind_speed_20ft_m_s',
                                   'give exactly one of wind_speed_20ft_m_s and intensity_m_s')
    h_ft = min(max(_pos(altitude_m, 'altitude_m') / _FT, 10.0), 1000.0)
    den = 0.177 + 0.000823 * h_ft
    l_uv_m = h_ft / den ** 1.2 * _FT
    l_w_m = h_ft * _FT
    if intensity_m_s is not None:
        sigma_w = _nonneg(intensity_m_s, 'intensity_m_s')
    else:
        sigma_w = 0.1 * _nonneg(wind_speed_20ft_m_s, 'wind_speed_20ft_m_s')
    sigma_uv = sigma_w / den ** 0.4
    return np.array([l_uv_m, l_uv_m, l_w_m]), np.array([sigma_uv, sigma_uv, sigma_w])


def dryden_psd(omega_rad_s, length_m: float, sigma_m_s: float, airspeed_m_s: float,
               component: str) -> np.ndarray:
    """One-sided Dryden PSD in time, Phi(omega) with integral over omega in [0, inf) = sigma^2.

    u: Phi = sigma^2 (2L / (pi V)) / (1 + (L omega / V)^2);
    v, w: Phi = sigma^2 (L / (pi V)) (1 + 3 (L omega / V)^2) / (1 + (L omega / V)^2)^2.
    Units: (m/s)^2 per (rad/s).
    """
    w = np.asarray(omega_rad_s, dtype=float)
    a = (length_m * w / airspeed_m_s) ** 2
    if component == 'u':
        return sigma_m_s ** 2 * (2.0 * length_m / (math.pi * airspeed_m_s)) / (1.0 + a)
    return sigma_m_s ** 2 * (length_m / (math.pi * airspeed_m_s)) * (1.0 + 3.0 * a) / (1.0 + a) ** 2


def _dryden_state_space(length_m: float, sigma_m_s: float, v_m_s: float, component: str):
    """Continuous (A, B, C) of the handbook filter driven by white noise of intensity pi.

    With E[n(t) n(t')] = pi delta(t - t'), the output's one-sided PSD equals dryden_psd.
    u: H = sigma sqrt(2L/(pi V)) / (1 + T s); v, w: H = sigma sqrt(L/(pi V)) (1 + sqrt(3) T s)
    / (1 + T s)^2, T = L / V.
    """
    t = length_m / v_m_s
    if component == 'u':
        g = sigma_m_s * math.sqrt(2.0 * length_m / (math.pi * v_m_s))
        return np.array([[-1.0 / t]]), np.array([[1.0]]), np.array([[g / t]])
    g = sigma_m_s * math.sqrt(length_m / (math.pi * v_m_s))
    # H = g (1 + sqrt3 T s) / (T s + 1)^2 = (g/T^2)(1 + sqrt3 T s) / (s + 1/T)^2, controllable form
    a = np.array([[0.0, 1.0], [-1.0 / t ** 2, -2.0 / t]])
    b = np.array([[0.0], [1.0]])
    c = np.array([[g / t ** 2, g * math.sqrt(3.0) / t]])
    return a, b, c


class Dryden:
    """Dryden turbulence (MIL-F-8785C low altitude), seeded and precomputed on a fixed grid.

    The disturbance node does not know the vehicle's state, so the "frozen turbulence"
    airspeed V (for a hovering helicopter: the mean wind speed past it) and the altitude
    are fixed per event. u is along ``heading_deg`` (the mean wind direction, from north
    toward east), v horizontal and to its right, w down; the output is rotated to NED.

    Each component is the handbook filter driven by white noise, discretised exactly
    (zero-order-hold-free: the sampled process has exactly the continuous process's
    autocorrelation at the grid points; Van Loan's method for the noise covariance), and
    started from its stationary distribution, so it is stationary from ``start_s`` (the
    turbulence therefore starts with a value of order sigma at ``start_s``, not from 0).
    Between grid points the value is linearly interpolated; outside [start_s, end_s) it is 0.

    Parameters
    ----------
    airspeed_m_s : float
        Nominal V (m/s), > 0.
    altitude_m : float
        Nominal height above ground (m), > 0.
    wind_speed_20ft_m_s, intensity_m_s : float
        Exactly one (see :func:`dryden_parameters`).
    start_s : float
        Start (s), >= 0.
    end_s : float or None
        End (s); None: the schedule's horizon.
    heading_deg : float
        Direction of the u axis in the horizontal plane (deg from north toward east).
    dt_s : float
        Grid step (s), > 0.
    """

    kind = 'dryden'

    def __init__(self, airspeed_m_s: float, altitude_m: float,
                 wind_speed_20ft_m_s: Optional[float] = None, intensity_m_s: Optional[float] = None,
                 start_s: float = 0.0, end_s: Optional[float] = None, heading_deg: float = 0.0,
                 dt_s: float = 0.01):
        self.airspeed_m_s = _pos(airspeed_m_s, 'airspeed_m_s')
        self.altitude_m = _pos(altitude_m, 'altitude_m')
        self.lengths_m, self.sigmas_m_s = dryden_parameters(altitude_m, wind_speed_20ft_m_s,
                                                            intensity_m_s)
        self.start_s = _nonneg(start_s, 'start_s')
        self.end_s = None if end_s is None else float(end_s)
        if self.end_s is not None and self.end_s <= self.start_s:
            raise DisturbanceSpecError('end_s', f'must be > start_s={self.start_s}, got {end_s!r}')
        self.heading_deg = float(heading_deg)
        self.dt_s = _pos(dt_s, 'dt_s')
        self._grid = None  # (n+1, 3) NED samples, set by generate()

    def generate_components(self, n_steps: int, rng: np.random.Generator) -> np.ndarray:
        """Draw ``n_steps + 1`` grid samples of (u, v, w) (m/s) at spacing dt_s."""
        out = np.empty((n_steps + 1, 3))
        for j, comp in enumerate('uvw'):
            a, b, c = _dryden_state_space(self.lengths_m[j], self.sigmas_m_s[j],
                                          self.airspeed_m_s, comp)
            n = a.shape[0]
            q = math.pi * (b @ b.T)
            # Van Loan: exact discrete transition and noise covariance over dt
            m = np.zeros((2 * n, 2 * n))
            m[:n, :n] = -a
            m[:n, n:] = q
            m[n:, n:] = a.T
            e = scipy.linalg.expm(m * self.dt_s)
            ad = e[n:, n:].T
            qd = ad @ e[:n, n:]
            qd = 0.5 * (qd + qd.T)
            p_inf = scipy.linalg.solve_continuous_lyapunov(a, -q)
            ld = np.linalg.cholesky(qd + 1e-300 * np.eye(n))
            l0 = np.linalg.cholesky(p_inf)
            noise = rng.standard_normal((n_steps + 1, n))
            x = l0 @ noise[0]
            ys = np.empty(n_steps + 1)
            ys[0] = float((c @ x)[0])
            if n == 1:
                ad0, ld0, c0, x0 = float(ad[0, 0]), float(ld[0, 0]), float(c[0, 0]), float(x[0])
                nz = noise[1:, 0].tolist()
                for k in range(n_steps):
                    x0 = ad0 * x0 + ld0 * nz[k]
                    ys[k + 1] = c0 * x0
            else:
                a00, a01, a10, a11 = (float(v) for v in ad.ravel())
                l00, l10, l11 = float(ld[0, 0]), float(ld[1, 0]), float(ld[1, 1])
                c0, c1 = float(c[0, 0]), float(c[0, 1])
                x0, x1 = float(x[0]), float(x[1])
                n0, n1 = noise[1:, 0].tolist(), noise[1:, 1].tolist()
                for k in range(n_steps):
                    e0 = l00 * n0[k]
                    e1 = l10 * n0[k] + l11 * n1[k]
                    x0, x1 = a00 * x0 + a01 * x1 + e0, a10 * x0 + a11 * x1 + e1
                    ys[k + 1] = c0 * x0 + c1 * x1
            out[:, j] = ys
        return out

    def generate(self, horizon_s: Optional[float], rng: np.random.Generator) -> None:
        """Precompute the NED grid from start_s to end_s (or ``horizon_s``)."""
        end = self.end_s if self.end_s is not None else horizon_s
        if end is None:
            raise DisturbanceSpecError('end_s', 'dryden needs end_s or a schedule horizon_s')
        if end <= self.start_s:
            raise DisturbanceSpecError('end_s', f'turbulence ends at {end} s, not after its start '
                                       f'{self.start_s} s')
        self._end_used = float(end)
        n_steps = int(math.ceil((end - self.start_s) / self.dt_s))
        uvw = self.generate_components(n_steps, rng)
        h = math.radians(self.heading_deg)
        ch, sh = math.cos(h), math.sin(h)
        rot = np.array([[ch, -sh, 0.0], [sh, ch, 0.0], [0.0, 0.0, 1.0]])  # wind axes -> NED
        self._grid = uvw @ rot.T

    def wind(self, t_s: float) -> np.ndarray:
        """Turbulence velocity (NED, m/s) at ``t_s`` (linear interpolation on the grid)."""
        if self._grid is None:
            raise RuntimeError('Dryden.generate() has not been called (use DisturbanceSchedule)')
        if t_s < self.start_s or t_s >= self._end_used:
            return np.zeros(3)
        x = (t_s - self.start_s) / self.dt_s
        k = int(math.floor(x))
        k = min(k, self._grid.shape[0] - 2)
        f = x - k
        return (1.0 - f) * self._grid[k] + f * self._grid[k + 1]


# --------------------------------------------------------------------------------------
# Schedule
# --------------------------------------------------------------------------------------

class DisturbanceSchedule:
    """All disturbance events of a run; ``sample(t)`` sums them.

    Pulses add; winds (steady, gusts, turbulence) add. Payload events set the mass
    properties from their start on; the latest started payload event wins. Two payload
    events whose active spans overlap are refused (a step's span is its instant; a ramp's
    is [start_s, end_s)); so is any event starting at or after ``horizon_s``.

    Parameters
    ----------
    events : sequence of event objects
        Pulse, PayloadStep, PayloadRamp, SteadyWind, Gust1Cos, Dryden.
    seed : int
        Seed of the turbulence; Dryden event i draws from
        ``numpy.random.default_rng([seed, i])``.
    horizon_s : float, optional
        Run duration (s): end of open-ended turbulence, and events must start before it.

    Raises
    ------
    DisturbanceSpecError
        Naming ``disturbances[i].<field>`` and the reason.
    """

    def __init__(self, events: Sequence[Any], seed: int = 0, horizon_s: Optional[float] = None):
        if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
            raise DisturbanceSpecError('seed', f'must be an integer >= 0, got {seed!r}')
        self.seed = int(seed)
        self.horizon_s = None if horizon_s is None else _pos(horizon_s, 'horizon_s')
        self.events = list(events)
        self._pulses: List[Pulse] = []
        self._winds: List[Any] = []
        self._payloads: List[Tuple[int, Any]] = []
        for i, ev in enumerate(self.events):
            if self.horizon_s is not None and ev.start_s >= self.horizon_s:
                raise DisturbanceSpecError('start_s', f'event starts at {ev.start_s} s, at or after '
                                           f'the end of the run ({self.horizon_s} s)', i)
            if isinstance(ev, Pulse):
                self._pulses.append(ev)
            elif isinstance(ev, (PayloadStep, PayloadRamp)):
                self._payloads.append((i, ev))
            elif isinstance(ev, (SteadyWind, Gust1Cos)):
                self._winds.append(ev)
            elif isinstance(ev, Dryden):
                if (self.horizon_s is not None and ev.end_s is not None
                        and ev.end_s > self.horizon_s):
                    raise DisturbanceSpecError('end_s', f'{ev.end_s} s is after the end of the run '
                                               f'({self.horizon_s} s)', i)
                try:
                    ev.generate(self.horizon_s, np.random.default_rng([self.seed, i]))
                except DisturbanceSpecError as exc:
                    raise DisturbanceSpecError(exc.field, exc.reason, i) from None
                self._winds.append(ev)
            else:
                raise DisturbanceSpecError('type', f'unknown event object {ev!r}', i)
        order = sorted(self._payloads, key=lambda p: p[1].start_s)
        for (i_a, a), (i_b, b) in zip(order, order[1:]):
            if b.start_s <= a.start_s or b.start_s < a.end_s:
                raise DisturbanceSpecError(
                    'start_s', f'payload events overlap: {b.kind} at {b.start_s} s starts while '
                    f'disturbances[{i_a}] ({a.kind}, {a.start_s}-{a.end_s} s) is active', i_b)
        self._payloads = order

    def sample(self, t_s: float) -> DisturbanceSample:
        """Disturbance at sim time ``t_s`` (s); a pure function of t_s and the seed."""
        t = float(t_s)
        force = np.zeros(3)
        moment = np.zeros(3)
        for p in self._pulses:
            if p.active(t):
                force += p.force_body_n
                moment += p.moment_body_nm
        wind = np.zeros(3)
        for w in self._winds:
            wind += w.wind(t)
        mass, inertia = None, None
        for _, ev in self._payloads:
            if t >= ev.start_s:
                mass, inertia = ev.mass_properties(t)
        return DisturbanceSample(force, moment, wind, mass, inertia)

    def sample_table(self, times_s):
        """:meth:`sample` at every time of ``times_s``, as arrays (the same numbers, bit for bit).

        Returns
        -------
        wind, force, moment : ndarray (N, 3)
            NED wind (m/s), body force (N) and moment (N m): the same sums in the same order as
            :meth:`sample` (from zero, event by event), so equal to its arrays element for element.
        mass : ndarray (N,)
            The mass override (kg), NaN where :meth:`sample` gives None.
        inertia : ndarray (N, 3)
            The inertia override (kg m²), NaN where :meth:`sample` gives None.

        Pulses and steady winds are evaluated on the whole array (the same comparisons and
        additions); gusts, turbulence and ramps call their own ``wind`` / ``mass_properties`` at
        each time, as :meth:`sample` does.
        """
        t = np.asarray(times_s, dtype=float)
        n = len(t)
        force, moment, wind = np.zeros((n, 3)), np.zeros((n, 3)), np.zeros((n, 3))
        for p in self._pulses:
            on = p.active(t)[:, None]
            # an inactive pulse adds nothing in sample(): adding 0.0 would turn a -0.0 into 0.0
            force = np.where(on, force + p.force_body_n, force)
            moment = np.where(on, moment + p.moment_body_nm, moment)
        for w in self._winds:
            if isinstance(w, SteadyWind):      # wind() adds its value or zeros(3): so here
                wind = wind + np.where(w.active(t)[:, None], w.wind_ned_m_s, 0.0)
            else:
                wind = wind + np.array([w.wind(float(x)) for x in t]).reshape(n, 3)
        mass = np.full(n, np.nan)
        inertia = np.full((n, 3), np.nan)
        for _, ev in self._payloads:
            on = np.flatnonzero(t >= ev.start_s)
            if isinstance(ev, PayloadStep) and len(on):    # the same properties at every time
                mass[on], inertia[on] = ev.mass_properties(float(t[on[0]]))
            else:
                for k in on:
                    mass[k], inertia[k] = ev.mass_properties(float(t[k]))
        return wind, force, moment, mass, inertia


# --------------------------------------------------------------------------------------
# Specs (scenario `disturbances` list items) -> events
# --------------------------------------------------------------------------------------

_REQ = object()
_AXES = ('x', 'y', 'z')

# type -> {field: (kind, default)}
_EVENT_SPECS = {
    'pulse': {'start_s': ('float>=0', _REQ), 'width_s': ('float>0', _REQ),
              'moment_nm': ('num_or_vec3', None), 'force_n': ('num_or_vec3', None),
              'axes': ('axes', ['x', 'y', 'z'])},
    'payload_step': {'start_s': ('float>=0', _REQ), 'mass_kg': ('float>0', TABLE4_MODIFY_MASS_KG),
                     'inertia_kg_m2': ('vec3', list(TABLE4_MODIFY_INERTIA_KG_M2))},
    'payload_ramp': {'start_s': ('float>=0', _REQ), 'flow_rate_kg_s': ('float>0', _REQ),
                     'initial_mass_kg': ('float>0', TABLE4_INITIAL_MASS_KG),
                     'floor_mass_kg': ('float>0', TABLE4_MODIFY_MASS_KG),
                     'full_inertia_kg_m2': ('vec3', list(TABLE4_INITIAL_INERTIA_KG_M2)),
                     'empty_inertia_kg_m2': ('vec3', list(TABLE4_MODIFY_INERTIA_KG_M2))},
    'steady_wind': {'wind_ned_m_s': ('vec3', _REQ), 'start_s': ('float>=0', 0.0),
                    'end_s': ('float>0', None)},
    'gust_1cos': {'amplitude_ned_m_s': ('vec3', _REQ), 'start_s': ('float>=0', _REQ),
                  'duration_s': ('float>0', None), 'length_m': ('float>0', None),
                  'airspeed_m_s': ('float>0', None), 'shape': ('str', 'full')},
    'dryden': {'airspeed_m_s': ('float>0', _REQ), 'altitude_m': ('float>0', _REQ),
               'wind_speed_20ft_m_s': ('float>=0', None), 'intensity_m_s': ('float>=0', None),
               'start_s': ('float>=0', 0.0), 'end_s': ('float>0', None),
               'heading_deg': ('float', 0.0), 'dt_s': ('float>0', 0.01)},
}

EVENT_TYPES = tuple(sorted(_EVENT_SPECS))
"""Names accepted in an event spec's ``type`` field."""


def _num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(float(v))


def _check(kind: str, v: Any, name: str, index: Optional[int]) -> Any:
    def err(reason):
        return DisturbanceSpecError(name, reason, index)
    if kind.startswith('float'):
        if not _num(v):
            raise err(f'expected a finite number, got {v!r}')
        v = float(v)
        if kind == 'float>0' and v <= 0:
            raise err(f'must be > 0, got {v!r}')
        if kind == 'float>=0' and v < 0:
            raise err(f'must be >= 0, got {v!r}')
        return v
    if kind == 'vec3':
        if not isinstance(v, (list, tuple)) or len(v) != 3 or not all(_num(x) for x in v):
            raise err(f'expected a list of 3 finite numbers, got {v!r}')
        return [float(x) for x in v]
    if kind == 'num_or_vec3':
        if _num(v):
            return float(v)
        return _check('vec3', v, name, index)
    if kind == 'axes':
        if (not isinstance(v, (list, tuple)) or not v or any(a not in _AXES for a in v)
                or len(set(v)) != len(v)):
            raise err(f"expected a non-empty list of distinct axes from ['x', 'y', 'z'], got {v!r}")
        return list(v)
    if kind == 'str':
        if not isinstance(v, str):
            raise err(f'expected a string, got {v!r}')
        return v
    raise AssertionError(kind)


def normalize_event_spec(spec: Mapping[str, Any], index: Optional[int] = None) -> dict:
    """Validate one event spec (a scenario ``disturbances`` item); return it with defaults.

    Raises
    ------
    DisturbanceSpecError
        Naming ``disturbances[index].<field>`` and the reason.
    """
    if not isinstance(spec, Mapping):
        raise DisturbanceSpecError('type', f'an event must be a mapping, got {spec!r}', index)
    etype = spec.get('type')
    if etype not in _EVENT_SPECS:
        raise DisturbanceSpecError('type', f'unknown event type {etype!r} '
                                   f'(known: {", ".join(EVENT_TYPES)})', index)
    allowed = _EVENT_SPECS[etype]
    for key in spec:
        if key != 'type' and key not in allowed:
            raise DisturbanceSpecError(str(key), f'unknown field for {etype} '
                                       f'(allowed: type, {", ".join(sorted(allowed))})', index)
    out = {'type': etype}
    for key, (kind, default) in allowed.items():
        if key in spec and spec[key] is not None:
            out[key] = _check(kind, spec[key], key, index)
        elif default is _REQ:
            raise DisturbanceSpecError(key, 'required field is missing', index)
        else:
            out[key] = default
    if etype == 'pulse' and out['moment_nm'] is None and out['force_n'] is None:
        raise DisturbanceSpecError('moment_nm', 'a pulse needs moment_nm and/or force_n', index)
    if etype == 'gust_1cos':
        if out['duration_s'] is None:
            if out['length_m'] is None or out['airspeed_m_s'] is None:
                raise DisturbanceSpecError('duration_s', 'give duration_s, or length_m with '
                                           'airspeed_m_s', index)
            out['duration_s'] = out['length_m'] / out['airspeed_m_s']
        elif out['length_m'] is not None and (
                out['airspeed_m_s'] is None
                or abs(out['length_m'] / out['airspeed_m_s'] - out['duration_s']) > 1e-9):
            raise DisturbanceSpecError('length_m', 'give either duration_s or length_m with '
                                       'airspeed_m_s, not both (unless they agree)', index)
        if out['shape'] not in ('full', 'ramp'):
            raise DisturbanceSpecError('shape', f"must be 'full' or 'ramp', got {out['shape']!r}",
                                       index)
    if etype == 'dryden' and (out['wind_speed_20ft_m_s'] is None) == (out['intensity_m_s'] is None):
        raise DisturbanceSpecError('wind_speed_20ft_m_s', 'give exactly one of '
                                   'wind_speed_20ft_m_s and intensity_m_s', index)
    for key in ('end_s',):
        if out.get(key) is not None and out[key] <= out['start_s']:
            raise DisturbanceSpecError(key, f'must be > start_s={out["start_s"]}, got {out[key]}',
                                       index)
    if etype == 'payload_ramp' and out['floor_mass_kg'] >= out['initial_mass_kg']:
        raise DisturbanceSpecError('floor_mass_kg', f'must be < initial_mass_kg='
                                   f'{out["initial_mass_kg"]}, got {out["floor_mass_kg"]}', index)
    return out


def _axes_vector(amplitude, axes) -> list:
    if isinstance(amplitude, list):
        return amplitude
    return [amplitude if a in axes else 0.0 for a in _AXES]


#: Per event type: the fields that are loads on the airframe, (force fields, moment fields). Only
#: the pulse has any: winds (steady, 1-cosine gust, Dryden) are air velocities, payload events
#: mass properties (their own rule: heli_sim_pkg.aircraft.payload).
LOAD_FIELDS = {'pulse': (('force_n',), ('moment_nm',))}


def scale_load_events(events: Sequence[Mapping[str, Any]], mass_ratio: float,
                      inertia_ratio: Sequence[float]) -> List[dict]:
    """Copies of normalised event specs with their loads scaled to another airframe.

    Each force (N) is multiplied by ``mass_ratio`` (m / m_ref) and each moment (N m), axis by axis,
    by ``inertia_ratio`` (I_i / I_i,ref), so the event gives the airframe the linear and angular
    accelerations it gives the reference. A scalar amplitude with ``axes`` becomes the 3-vector it
    stands for (``axes`` then no longer matters, as for any vector amplitude), since the axes
    scale differently. Events without loads, and ``None`` fields, are copied unchanged.

    Raises
    ------
    DisturbanceSpecError
        A ratio that is not finite and > 0 (``mass_ratio`` / ``inertia_ratio``).
    """
    if not _num(mass_ratio) or mass_ratio <= 0:
        raise DisturbanceSpecError('mass_ratio', f'must be a finite number > 0, got {mass_ratio!r}')
    ratio_i = [float(x) for x in inertia_ratio] if len(inertia_ratio) == 3 else None
    if ratio_i is None or not all(_num(x) and x > 0 for x in ratio_i):
        raise DisturbanceSpecError('inertia_ratio', f'expected 3 finite numbers > 0, got '
                                   f'{inertia_ratio!r}')
    out = []
    for ev in events:
        ev = dict(ev)
        force_fields, moment_fields = LOAD_FIELDS.get(ev.get('type'), ((), ()))
        for fields, ratios in ((force_fields, [float(mass_ratio)] * 3), (moment_fields, ratio_i)):
            for f in fields:
                if ev.get(f) is None:
                    continue
                vec = _axes_vector(ev[f], ev.get('axes', list(_AXES)))
                ev[f] = [float(v) * r for v, r in zip(vec, ratios)]
        out.append(ev)
    return out


def make_event(spec: Mapping[str, Any], index: Optional[int] = None):
    """Build one event object from a spec (see docs/scenarios.md for the fields).

    A pulse's ``moment_nm`` / ``force_n`` is either a 3-vector (body FRD) or a scalar
    amplitude applied on each axis listed in ``axes`` (default all three).
    """
    s = normalize_event_spec(spec, index)
    t = s['type']
    try:
        if t == 'pulse':
            m = _axes_vector(s['moment_nm'] or 0.0, s['axes'])
            f = _axes_vector(s['force_n'] or 0.0, s['axes'])
            return Pulse(s['start_s'], s['width_s'], f, m)
        if t == 'payload_step':
            return PayloadStep(s['start_s'], s['mass_kg'], s['inertia_kg_m2'])
        if t == 'payload_ramp':
            return PayloadRamp(s['start_s'], s['flow_rate_kg_s'], s['initial_mass_kg'],
                               s['floor_mass_kg'], s['full_inertia_kg_m2'], s['empty_inertia_kg_m2'])
        if t == 'steady_wind':
            return SteadyWind(s['wind_ned_m_s'], s['start_s'], s['end_s'])
        if t == 'gust_1cos':
            return Gust1Cos(s['amplitude_ned_m_s'], s['start_s'], s['duration_s'], s['shape'])
        if t == 'dryden':
            return Dryden(s['airspeed_m_s'], s['altitude_m'], s['wind_speed_20ft_m_s'],
                          s['intensity_m_s'], s['start_s'], s['end_s'], s['heading_deg'], s['dt_s'])
    except DisturbanceSpecError as exc:
        if exc.index is None and index is not None:
            raise DisturbanceSpecError(exc.field, exc.reason, index) from None
        raise
    raise AssertionError(t)
