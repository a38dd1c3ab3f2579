"""The flight computer's state estimator of the realistic aircraft (pure Python, no numpy in the loop).

What the controllers of the realistic profile read instead of the truth. Design (docs/sensors.md):

* **Gyro low-pass**: second-order Butterworth biquad per axis (as ArduPilot's ``INS_GYRO_FILTER``,
  ``LowPassFilter2p``: bilinear transform with pre-warping); the output body rate is the filtered
  gyro minus the estimated bias. The attitude integrates the unfiltered, bias-corrected gyro.
* **Attitude**: the explicit complementary filter with bias estimation of Mahony, Hamel & Pflimlin,
  "Nonlinear complementary filters on the special orthogonal group", IEEE TAC 53(5), 2008
  (eq. 32-33: ``q_dot = 1/2 q (x) (w_y - b_hat + k_P w_mes)``, ``b_hat_dot = -k_I w_mes``),
  with two vector measurements:

  - *gravity, compensated by the linear acceleration*: over each GNSS interval the mean specific
    force the filter sees in NED, ``ra = mean(R_hat f)``, is compared with what GNSS says it was,
    ``ga = dv_gnss/dt - g`` (the drift correction of Premerlani & Bizard's DCM, "Direction
    Cosine Matrix IMU: Theory", 2009, as in ArduPilot's ``AP_AHRS_DCM``): ``w_mes = ra x ga``,
    both at the fix's measured (delayed) time, so manoeuvres do not tilt the estimate;
  - *heading*: the GNSS dual-antenna heading against the estimated yaw at the measured time.

  Both corrections are applied when a fix arrives, as a rotation of ``k_P T w_mes`` (T the fix
  interval) and a bias step ``-k_I T w_mes``.
* **Position and velocity**: one Kalman filter per NED axis, states ``(p, v, b)`` (``b``: the
  acceleration bias seen on that axis), driven by the accelerometer rotated to NED plus gravity.
  The filter runs at a *delayed horizon* (``D`` steps behind, D the largest sensor latency, as
  PX4 EKF2): GNSS position/velocity and the altimeter are fused exactly at their measured step,
  in time order. The current estimate is the horizon state re-propagated through the stored
  accelerations; because each axis is linear, that is kept in O(1): the current state is
  propagated every step and a correction ``dx`` fused at the horizon ``n`` steps back moves it by
  ``F^n dx`` (:meth:`FlightEstimator.repropagated_current` recomputes it the long way).

Lag of the estimate (docs/sensors.md): body rate = the biquad's group delay (~5.6 ms at 40 Hz);
attitude = the gyro integration, no low-pass (corrections are low-frequency, bandwidth ~k_P);
position/velocity = accelerometer-propagated to the current step (no GNSS latency in the output).
"""

import difflib
import math
from dataclasses import dataclass, fields

from .sensors import decimation, whole_steps, wrap_pi

_PI = math.pi


# ============================================================================ spec
@dataclass(frozen=True)
class EstimatorSpec:
    """Settings of :class:`FlightEstimator` (the profile's ``estimator:`` section).

    Every field has a default, so ``estimator: {}`` gives the documented design.

    Attributes
    ----------
    gyro_filter_hz : float
        Cutoff of the second-order Butterworth gyro low-pass, Hz (0 = no filter; must be below
        the IMU's Nyquist rate). Default 40 Hz (ArduPilot ``INS_GYRO_FILTER``: 20-50 Hz on small
        vehicles; 40 Hz costs ~5.6 ms of group delay).
    tilt_kp_per_s : float
        Mahony proportional gain of the gravity (tilt) correction, 1/s (the tilt correction's
        bandwidth, rad/s). Default 0.5.
    tilt_ki_per_s2 : float
        Mahony integral (gyro-bias) gain of the tilt correction, 1/s^2. Default 0.0625
        (= k_P^2 / 4: critically damped bias loop, time constant 2 / k_P = 4 s).
    heading_kp_per_s : float
        Proportional gain of the GNSS-heading correction, 1/s. Default 0.5.
    heading_ki_per_s2 : float
        Integral (yaw gyro-bias) gain of the heading correction, 1/s^2. Default 0.0625.
    linear_accel_compensation : bool
        True (default): the tilt reference is ``dv_gnss/dt - g`` (linear acceleration
        compensated); False: plain gravity ``-g`` (Mahony's quasi-static assumption).
    accel_noise_m_s2_sqrt_hz : float
        Position/velocity Kalman filter: white acceleration noise density on each NED axis
        (accelerometer noise plus the attitude error's g * tilt), m/s^2/sqrt(Hz). Default 0.02
        (5x the ADIS16448-class density; 0.05 gives 1.7 cm/s of velocity error instead of 1.2).
    accel_bias_walk_m_s3_sqrt_hz : float
        Random walk of each axis' acceleration-bias state, m/s^3/sqrt(Hz). Default 0.01.
    initial_position_sigma_m, initial_velocity_sigma_m_s : float
        Initial standard deviations (the estimator starts on the truth). Default 0.01 m, 0.01 m/s.
    initial_accel_bias_sigma_m_s2 : float
        Initial standard deviation of the bias states, m/s^2. Default 0.2 (the ADIS16448-class
        turn-on bias).
    initial_gyro_bias : str
        The gyro-bias estimate the run starts with: ``'zero'`` (default: a flight computer just
        booted, its bias loop converging with time constant 2 / k_P from 0 while the gyro reads
        its turn-on bias) or ``'converged'`` (the estimate equals the gyro's turn-on bias, as
        after the boot-time gyro calibration and a flight long enough for the bias loop to
        settle: the estimator already starts aligned on the true attitude and position, and a
        run starts in trimmed flight; the realistic profiles, eighth session, docs/sensors.md).
    """

    gyro_filter_hz: float = 40.0
    tilt_kp_per_s: float = 0.5
    tilt_ki_per_s2: float = 0.0625
    heading_kp_per_s: float = 0.5
    heading_ki_per_s2: float = 0.0625
    linear_accel_compensation: bool = True
    accel_noise_m_s2_sqrt_hz: float = 0.02
    accel_bias_walk_m_s3_sqrt_hz: float = 0.01
    initial_position_sigma_m: float = 0.01
    initial_velocity_sigma_m_s: float = 0.01
    initial_accel_bias_sigma_m_s2: float = 0.2
    initial_gyro_bias: str = 'zero'

    @classmethod
    def from_mapping(cls, m, field_prefix='estimator'):
        """Build from a mapping (a profile's ``estimator:`` section); absent fields: defaults.

        Parameters
        ----------
        m : Mapping or None
            Field -> value (None or {} for all defaults).
        field_prefix : str
            Prefix of the field names in error messages (``'estimator'``).

        Returns
        -------
        EstimatorSpec

        Raises
        ------
        ValueError
            ``f'{field_prefix}.{name}: {reason}'`` for an unknown field (with a "did you mean"
            hint), a non-number, a non-finite or out-of-bounds value, or a non-boolean flag.
        """
        if m is None:
            m = {}
        if not hasattr(m, 'items'):
            raise ValueError(f'{field_prefix}: expected a mapping of estimator fields, got {m!r}')
        known = {f.name: f for f in fields(cls)}
        kwargs = {}
        for key, value in m.items():
            name = f'{field_prefix}.{key}'
            if key not in known:
                hint = difflib.get_close_matches(str(key), known, n=1)
                did = f"did you mean '{hint[0]}'? " if hint else ''
                raise ValueError(f'{name}: unknown field; {did}known fields: {", ".join(known)}')
            if key == 'linear_accel_compensation':
                if not isinstance(value, bool):
                    raise ValueError(f'{name}: expected true or false, got {value!r}')
                kwargs[key] = value
                continue
            if key == 'initial_gyro_bias':
                if value not in INITIAL_GYRO_BIAS:
                    raise ValueError(f'{name}: expected one of {", ".join(INITIAL_GYRO_BIAS)}, '
                                     f'got {value!r}')
                kwargs[key] = value
                continue
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError(f'{name}: expected a number, got {value!r}')
            x = float(value)
            lo, lo_strict, hi, why = _BOUNDS[key]
            if not math.isfinite(x):
                raise ValueError(f'{name}: {value!r} is not finite')
            if x < lo or (lo_strict and x == lo):
                raise ValueError(f'{name}: {value!r} must be {">" if lo_strict else ">="} {lo:g}')
            if x > hi:
                raise ValueError(f'{name}: {value!r} is above {hi:g} ({why})')
            kwargs[key] = x
        return cls(**kwargs)

    def to_dict(self):
        """The fields as a plain dict (round-trips through :meth:`from_mapping`)."""
        return {f.name: getattr(self, f.name) for f in fields(self)}


INITIAL_GYRO_BIAS = ('zero', 'converged')
"""Values of ``estimator.initial_gyro_bias``."""

# name -> (lower bound, strict, upper bound, why the upper bound)
_BOUNDS = {
    'gyro_filter_hz': (0.0, False, 5000.0, 'IMUs sample at <= 10 kHz'),
    'tilt_kp_per_s': (0.0, True, 20.0, 'the correction would follow the GNSS noise; 0.1-2 is usual'),
    'tilt_ki_per_s2': (0.0, False, 20.0, 'a bias loop faster than the correction itself'),
    'heading_kp_per_s': (0.0, True, 20.0, 'the correction would follow the GNSS noise; 0.1-2 is usual'),
    'heading_ki_per_s2': (0.0, False, 20.0, 'a bias loop faster than the correction itself'),
    'accel_noise_m_s2_sqrt_hz': (0.0, True, 10.0, 'an accelerometer that bad would be useless'),
    'accel_bias_walk_m_s3_sqrt_hz': (0.0, True, 10.0, 'a bias that moves that fast is not a bias'),
    'initial_position_sigma_m': (0.0, True, 100.0, 'the estimator starts on the truth'),
    'initial_velocity_sigma_m_s': (0.0, True, 100.0, 'the estimator starts on the truth'),
    'initial_accel_bias_sigma_m_s2': (0.0, True, 50.0, 'five g of accelerometer bias'),
}


# ============================================================================ helpers
def euler_to_quaternion(phi, theta, psi):
    """Z-Y-X Euler angles -> unit quaternion (w, x, y, z) of the body -> NED rotation."""
    cr, sr = math.cos(0.5 * phi), math.sin(0.5 * phi)
    cp, sp = math.cos(0.5 * theta), math.sin(0.5 * theta)
    cy, sy = math.cos(0.5 * psi), math.sin(0.5 * psi)
    return (cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy)


def quaternion_to_euler(q0, q1, q2, q3):
    """Unit quaternion (body -> NED) -> Z-Y-X (roll, pitch, yaw), yaw in (-pi, pi]."""
    phi = math.atan2(2.0 * (q0 * q1 + q2 * q3), 1.0 - 2.0 * (q1 * q1 + q2 * q2))
    s = 2.0 * (q0 * q2 - q3 * q1)
    theta = math.asin(1.0 if s > 1.0 else (-1.0 if s < -1.0 else s))
    psi = math.atan2(2.0 * (q0 * q3 + q1 * q2), 1.0 - 2.0 * (q2 * q2 + q3 * q3))
    if psi == -_PI:
        psi = _PI
    return phi, theta, psi


def _rotvec_quaternion(x, y, z):
    """Quaternion of the rotation vector (x, y, z), rad (exact)."""
    a = math.sqrt(x * x + y * y + z * z)
    if a < 1e-12:
        return 1.0, 0.5 * x, 0.5 * y, 0.5 * z
    s = math.sin(0.5 * a) / a
    return math.cos(0.5 * a), s * x, s * y, s * z


def _biquad_coefficients(cutoff_hz, sample_hz):
    """Second-order Butterworth low-pass, bilinear transform with pre-warping (LowPassFilter2p)."""
    ohm = math.tan(_PI * cutoff_hz / sample_hz)
    k = 2.0 * math.cos(_PI / 4.0) * ohm
    c = 1.0 + k + ohm * ohm
    b0 = ohm * ohm / c
    return b0, 2.0 * b0, b0, 2.0 * (ohm * ohm - 1.0) / c, (1.0 - k + ohm * ohm) / c


def _vec3(name, v):
    out = (float(v[0]), float(v[1]), float(v[2]))
    if len(v) != 3 or not all(math.isfinite(x) for x in out):
        raise ValueError(f'initial.{name}: expected 3 finite values, got {v!r}')
    return out


# ============================================================================ estimator
class FlightEstimator:
    """Attitude, rates, position and velocity as the flight computer has them.

    Parameters
    ----------
    spec : EstimatorSpec, Mapping or None
        Estimator settings (None or {}: the defaults).
    imu_spec : ImuSpec
        Used for the sample rate (must be ``1 / dt_s``).
    gnss_spec : GnssSpec
        Rate and latency (whole state steps) and the measurement sigmas (the Kalman filter's
        measurement noise). Required: without GNSS nothing bounds position and heading.
    altimeter_spec : AltimeterSpec or None
        Optional height measurement (``-down``), fused on the down axis.
    dt_s : float
        State step = IMU sample interval, s.
    initial : dict
        ``plant_outputs()``-style dict of the true state at the step of the first :meth:`update`
        (keys ``position_ned_m``, ``velocity_ned_m_s``, ``euler_rad``, ``body_rates_rad_s``):
        the flight computer starts aligned; bias estimates start at 0 (the gyro's: see
        ``gyro_turn_on_bias_rad_s``).
    gravity_m_s2 : float
        Gravity, m/s^2.
    gyro_turn_on_bias_rad_s : sequence of 3 float, optional
        The gyro's turn-on bias (``Imu.gyro_turn_on_bias``): the gyro-bias estimate's start
        when ``spec.initial_gyro_bias`` is ``'converged'`` (required then), unused otherwise.

    Raises
    ------
    ValueError
        Bad spec values (naming the field), a missing GNSS, a gyro filter above Nyquist.
    """

    def __init__(self, spec, imu_spec, gnss_spec, altimeter_spec, dt_s, initial, gravity_m_s2,
                 gyro_turn_on_bias_rad_s=None):
        if spec is None or hasattr(spec, 'items'):
            spec = EstimatorSpec.from_mapping(spec or {})
        self.spec = spec
        dt = float(dt_s)
        if not (math.isfinite(dt) and dt > 0.0):
            raise ValueError(f'dt_s: {dt_s!r} must be a finite value > 0')
        rate = 1.0 / dt
        if imu_spec is not None and abs(float(imu_spec.rate_hz) * dt - 1.0) > 1e-9:
            raise ValueError(f'imu.rate_hz: {imu_spec.rate_hz!r} Hz does not match dt_s = {dt_s!r} s')
        if gnss_spec is None:
            raise ValueError('gnss: the estimator needs a GNSS (position, velocity and heading); '
                             'without one position and yaw drift without bound')
        self.dt_s = dt
        self.g = g = float(gravity_m_s2)
        # --- sensor timing (whole steps, checked as the sensors check them)
        self.gnss_decimation = decimation('gnss.rate_hz', gnss_spec.rate_hz, rate)
        self.gnss_delay_steps = whole_steps('gnss.latency_s', gnss_spec.latency_s, rate)
        self.alt_delay_steps = 0
        self._alt_r = None
        if altimeter_spec is not None:
            decimation('altimeter.rate_hz', altimeter_spec.rate_hz, rate)
            self.alt_delay_steps = whole_steps('altimeter.latency_s', altimeter_spec.latency_s, rate)
            self._alt_r = max(float(altimeter_spec.sigma_m), 1e-4) ** 2
        self.horizon_steps = max(self.gnss_delay_steps, self.alt_delay_steps)
        self._r_pos_h = max(float(gnss_spec.horizontal_sigma_m), 1e-4) ** 2
        self._r_pos_v = max(float(gnss_spec.vertical_sigma_m), 1e-4) ** 2
        self._r_vel_h = max(float(gnss_spec.velocity_sigma_m_s), 1e-4) ** 2
        self._r_vel_v = max(float(gnss_spec.vertical_velocity_sigma_m_s), 1e-4) ** 2
        # --- gyro low-pass
        fc = spec.gyro_filter_hz
        if fc > 0.0:
            if fc >= 0.5 * rate:
                raise ValueError(f'estimator.gyro_filter_hz: {fc!r} Hz must be below the IMU\'s '
                                 f'Nyquist rate {0.5 * rate:g} Hz (or 0 for no filter)')
            self._bq = _biquad_coefficients(fc, rate)
        else:
            self._bq = None
        # --- Mahony gains per fix interval
        t_fix = self.gnss_decimation * dt
        self._fix_interval_s = t_fix
        self._kp_t, self._ki_t = spec.tilt_kp_per_s, spec.tilt_ki_per_s2
        self._kp_h, self._ki_h = spec.heading_kp_per_s, spec.heading_ki_per_s2
        self._lin_comp = bool(spec.linear_accel_compensation)
        # --- Kalman filter constants
        self._h2 = 0.5 * dt * dt
        qa = spec.accel_noise_m_s2_sqrt_hz ** 2
        self._q_pp, self._q_pv, self._q_vv = qa * dt ** 3 / 3.0, qa * dt * dt / 2.0, qa * dt
        self._q_bb = spec.accel_bias_walk_m_s3_sqrt_hz ** 2 * dt
        # --- initial state (aligned on the truth)
        pos = _vec3('position_ned_m', initial['position_ned_m'])
        vel = _vec3('velocity_ned_m_s', initial['velocity_ned_m_s'])
        eul = _vec3('euler_rad', initial['euler_rad'])
        rates = _vec3('body_rates_rad_s', initial['body_rates_rad_s'])
        self._q = euler_to_quaternion(*eul)
        self._bg = [0.0, 0.0, 0.0]
        if spec.initial_gyro_bias == 'converged':
            if gyro_turn_on_bias_rad_s is None:
                raise ValueError('estimator.initial_gyro_bias: converged needs the gyro\'s '
                                 'turn-on bias (gyro_turn_on_bias_rad_s), got none')
            self._bg = list(_vec3('gyro_turn_on_bias_rad_s', gyro_turn_on_bias_rad_s))
        if self._bq is not None:
            b0, b1, b2, a1, a2 = self._bq
            dc = [w / (1.0 + a1 + a2) for w in rates]     # the biquad at rest at the true rate
            self._lp = [[x, x] for x in dc]
        self._rate_out = rates
        # per-axis KF state at the horizon and at the current step: [p, v, b]
        self._xh = [[pos[i], vel[i], 0.0] for i in range(3)]
        self._xc = [[pos[i], vel[i], 0.0] for i in range(3)]
        sp, sv, sb = (spec.initial_position_sigma_m ** 2, spec.initial_velocity_sigma_m_s ** 2,
                      spec.initial_accel_bias_sigma_m_s2 ** 2)
        # covariances (pp, pv, pb, vv, vb, bb): the N and E axes share theirs (same model and data)
        self._p_h = [sp, 0.0, 0.0, sv, 0.0, sb]
        self._p_v = [sp, 0.0, 0.0, sv, 0.0, sb]
        # --- histories (rings indexed by step % size)
        self._na = self.horizon_steps + 2
        self._abar = [None] * self._na            # KF input over (j-1, j], NED, m/s^2
        ns = self.gnss_delay_steps + 2 * self.gnss_decimation + 2
        self._ns = ns
        self._sf = [None] * ns                    # specific force in NED at step j
        self._yaw = [0.0] * ns                    # estimated yaw at step j
        self._pending = []                        # (measured_step, order, kind, value)
        self._k = None
        self._k0 = None
        self._h = None
        self._prev_gyro = None
        self._prev_a = None
        self._prev_fix = None                     # (measured_step, velocity) of the last fix
        self._g_ned = (0.0, 0.0, g)
        self.fixes_used = 0
        self.late_measurements = 0

    # ------------------------------------------------------------------ public
    @property
    def gyro_bias_estimate(self):
        """Current gyro-bias estimate, rad/s."""
        return tuple(self._bg)

    @property
    def accel_bias_estimate_ned(self):
        """Current acceleration-bias states of the N, E, D filters, m/s^2."""
        return tuple(x[2] for x in self._xc)

    def update(self, k, gyro, accel, gnss_fix, altimeter_reading):
        """One state step: IMU sample of step k and the measurements delivered at step k.

        Parameters
        ----------
        k : int
            State step (consecutive; the first call is at the step ``initial`` describes).
        gyro : sequence of 3 float
            Gyro sample, rad/s.
        accel : sequence of 3 float
            Accelerometer sample (specific force, body), m/s^2.
        gnss_fix : GnssFix or None
            Fix delivered at step k (``measured_step`` <= k).
        altimeter_reading : AltimeterReading or None
            Reading delivered at step k.

        Returns
        -------
        dict
            ``position_ned_m``, ``velocity_ned_m_s``, ``velocity_body_m_s``, ``euler_rad``
            (Z-Y-X, yaw in (-pi, pi]), ``body_rates_rad_s``, ``accel_ned_m_s2`` (the ground
            acceleration R(q)·f + (0, 0, g) − b̂, q the published attitude, f this step's
            accelerometer sample, b̂ the acceleration-bias states after this step's fusion):
            tuples of 3 floats.
        """
        dt = self.dt_s
        gx, gy, gz = float(gyro[0]), float(gyro[1]), float(gyro[2])
        bg = self._bg
        q0, q1, q2, q3 = self._q
        if self._k is None:
            self._k0 = self._h = k
        elif k != self._k + 1:
            raise ValueError(f'update: k = {k} after k = {self._k}: the estimator must be updated '
                             'at every state step, in order')
        else:
            # --- attitude: integrate the bias-corrected gyro (trapezoid over the step), exact
            pg = self._prev_gyro
            wx = 0.5 * (gx + pg[0]) - bg[0]
            wy = 0.5 * (gy + pg[1]) - bg[1]
            wz = 0.5 * (gz + pg[2]) - bg[2]
            r0, r1, r2, r3 = _rotvec_quaternion(wx * dt, wy * dt, wz * dt)
            q0, q1, q2, q3 = (q0 * r0 - q1 * r1 - q2 * r2 - q3 * r3,
                              q0 * r1 + q1 * r0 + q2 * r3 - q3 * r2,
                              q0 * r2 - q1 * r3 + q2 * r0 + q3 * r1,
                              q0 * r3 + q1 * r2 - q2 * r1 + q3 * r0)
            n = 1.0 / math.sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3)
            q0, q1, q2, q3 = q0 * n, q1 * n, q2 * n, q3 * n
        self._k = k
        self._prev_gyro = (gx, gy, gz)
        self._q = (q0, q1, q2, q3)
        # --- specific force in NED (R(q) f) and the KF input
        fx, fy, fz = float(accel[0]), float(accel[1]), float(accel[2])
        sn, se, sd = self._rotate(q0, q1, q2, q3, fx, fy, fz)
        an, ae, ad = sn, se, sd + self.g
        self._sf[k % self._ns] = (sn, se, sd)
        self._yaw[k % self._ns] = math.atan2(2.0 * (q0 * q3 + q1 * q2),
                                             1.0 - 2.0 * (q2 * q2 + q3 * q3))
        if self._prev_a is not None:
            pa = self._prev_a
            abar = (0.5 * (an + pa[0]), 0.5 * (ae + pa[1]), 0.5 * (ad + pa[2]))
            self._abar[k % self._na] = abar
            self._propagate_x(self._xc, abar)
        self._prev_a = (an, ae, ad)
        # --- measurements
        if gnss_fix is not None:
            self._attitude_correction(k, gnss_fix)
            m = gnss_fix.measured_step
            p, v = gnss_fix.position_ned_m, gnss_fix.velocity_ned_m_s
            self._pending.append((m, 0, float(p[0]), float(p[1]), float(p[2]),
                                  float(v[0]), float(v[1]), float(v[2])))
        if altimeter_reading is not None:
            if self._alt_r is None:
                raise ValueError(f'estimator: an altimeter reading at step {k}, but the aircraft '
                                 f'has no altimeter (sensors.altimeter): nothing to fuse it with')
            self._pending.append((altimeter_reading.measured_step, 1,
                                  -float(altimeter_reading.height_m)))
        # --- Kalman filter at the delayed horizon, then the current state follows
        target = k - self.horizon_steps
        if target < self._k0:
            target = self._k0
        while self._h < target:
            self._h += 1
            self._predict_horizon(self._abar[self._h % self._na])
            if self._pending:
                self._fuse_pending(k)
        if self._pending:
            self._fuse_pending(k)
        # --- outputs
        q0, q1, q2, q3 = self._q
        phi, theta, psi = quaternion_to_euler(q0, q1, q2, q3)
        xc = self._xc
        vn, ve, vd = xc[0][1], xc[1][1], xc[2][1]
        vb = self._rotate(q0, -q1, -q2, -q3, vn, ve, vd)   # R^T v
        # the ground acceleration: this step's accelerometer sample rotated to NED by the
        # published attitude (after this step's correction), plus gravity, minus the KF's
        # acceleration-bias estimate (docs/sensors.md, "The estimate's acceleration")
        cn, ce, cd = self._rotate(q0, q1, q2, q3, fx, fy, fz)
        return {
            'position_ned_m': (xc[0][0], xc[1][0], xc[2][0]),
            'velocity_ned_m_s': (vn, ve, vd),
            'velocity_body_m_s': vb,
            'euler_rad': (phi, theta, psi),
            'body_rates_rad_s': self._filter_rates(gx, gy, gz),
            'accel_ned_m_s2': (cn - xc[0][2], ce - xc[1][2], cd + self.g - xc[2][2]),
        }

    def repropagated_current(self):
        """The current [p, v, b] per axis recomputed from the horizon state and the stored inputs.

        The slow, literal form of the O(1) bookkeeping of :meth:`update` (for tests).
        """
        out = [list(x) for x in self._xh]
        for j in range(self._h + 1, self._k + 1):
            self._propagate_x(out, self._abar[j % self._na])
        return out

    # ------------------------------------------------------------------ internals
    @staticmethod
    def _rotate(q0, q1, q2, q3, x, y, z):
        """R(q) (x, y, z) for the unit quaternion q (body -> NED)."""
        return ((1.0 - 2.0 * (q2 * q2 + q3 * q3)) * x + 2.0 * (q1 * q2 - q0 * q3) * y
                + 2.0 * (q1 * q3 + q0 * q2) * z,
                2.0 * (q1 * q2 + q0 * q3) * x + (1.0 - 2.0 * (q1 * q1 + q3 * q3)) * y
                + 2.0 * (q2 * q3 - q0 * q1) * z,
                2.0 * (q1 * q3 - q0 * q2) * x + 2.0 * (q2 * q3 + q0 * q1) * y
                + (1.0 - 2.0 * (q1 * q1 + q2 * q2)) * z)

    def _filter_rates(self, gx, gy, gz):
        bg = self._bg
        if self._bq is None:
            return (gx - bg[0], gy - bg[1], gz - bg[2])
        b0, b1, b2, a1, a2 = self._bq
        out = []
        for st, x, b in zip(self._lp, (gx, gy, gz), bg):
            d1, d2 = st
            d0 = x - d1 * a1 - d2 * a2                  # direct form II
            out.append(d0 * b0 + d1 * b1 + d2 * b2 - b)
            st[0], st[1] = d0, d1
        return (out[0], out[1], out[2])

    def _propagate_x(self, xs, abar):
        """x <- F x + G a for each axis: p += dt v + dt^2/2 (a - b), v += dt (a - b)."""
        dt, h2 = self.dt_s, self._h2
        for x, a in zip(xs, abar):
            acc = a - x[2]
            x[0] += dt * x[1] + h2 * acc
            x[1] += dt * acc

    def _predict_horizon(self, abar):
        self._propagate_x(self._xh, abar)
        dt, h2 = self.dt_s, self._h2
        qpp, qpv, qvv, qbb = self._q_pp, self._q_pv, self._q_vv, self._q_bb
        for P in (self._p_h, self._p_v):
            a, b, c, d, e, f = P
            # F P F^T, F = [[1, dt, -dt^2/2], [0, 1, -dt], [0, 0, 1]]
            r10 = a + dt * b - h2 * c
            r11 = b + dt * d - h2 * e
            r12 = c + dt * e - h2 * f
            r21 = d - dt * e
            r22 = e - dt * f
            P[0] = r10 + dt * r11 - h2 * r12 + qpp
            P[1] = r11 - dt * r12 + qpv
            P[2] = r12
            P[3] = r21 - dt * r22 + qvv
            P[4] = r22
            P[5] = f + qbb

    def _fuse_pending(self, k):
        """Fuse every pending measurement measured at or before the horizon (time order)."""
        h = self._h
        keep = []
        ready = []
        for item in self._pending:
            (ready if item[0] <= h else keep).append(item)
        if not ready:
            return
        self._pending = keep
        ready.sort(key=lambda it: (it[0], it[1]))
        n_back = k - h
        for item in ready:
            if item[0] < h:
                self.late_measurements += 1
            if item[1] == 0:
                self.fixes_used += 1
                self._fuse(0, self._p_h, 0, item[2], self._r_pos_h, n_back, shared=True)
                self._fuse(1, self._p_h, 0, item[3], self._r_pos_h, n_back, shared=False)
                self._fuse(2, self._p_v, 0, item[4], self._r_pos_v, n_back, shared=False)
                self._fuse(0, self._p_h, 1, item[5], self._r_vel_h, n_back, shared=True)
                self._fuse(1, self._p_h, 1, item[6], self._r_vel_h, n_back, shared=False)
                self._fuse(2, self._p_v, 1, item[7], self._r_vel_v, n_back, shared=False)
            else:
                self._fuse(2, self._p_v, 0, item[2], self._alt_r, n_back, shared=False)

    def _fuse(self, axis, P, row, z, r, n_back, shared):
        """Scalar update of one axis at the horizon; the current state moves by F^n dx.

        ``row`` 0: position measurement, 1: velocity. The N and E axes share one covariance:
        ``shared=True`` on the N update computes the gain without updating P, the E update
        (same gain) updates it.
        """
        a, b, c, d, e, f = P
        if row == 0:
            s = a + r
            k0, k1, k2 = a / s, b / s, c / s
        else:
            s = d + r
            k0, k1, k2 = b / s, d / s, e / s
        x = self._xh[axis]
        y = z - x[row]
        dp, dv, db = k0 * y, k1 * y, k2 * y
        x[0] += dp
        x[1] += dv
        x[2] += db
        # the current state is the horizon state re-propagated n steps: it moves by F^n dx
        tn = n_back * self.dt_s
        xc = self._xc[axis]
        xc[0] += dp + tn * dv - 0.5 * tn * tn * db
        xc[1] += dv - tn * db
        xc[2] += db
        if shared:
            return
        # P <- (I - K H) P  (six unique entries)
        if row == 0:
            P[:] = [a - k0 * a, b - k0 * b, c - k0 * c, d - k1 * b, e - k1 * c, f - k2 * c]
        else:
            P[:] = [a - k0 * b, b - k0 * d, c - k0 * e, d - k1 * d, e - k1 * e, f - k2 * e]

    def _attitude_correction(self, k, fix):
        """Mahony correction from one fix: tilt (linear-acceleration compensated) and heading."""
        m = fix.measured_step
        ns = self._ns
        if not (k - ns < m <= k) or m < self._k0:
            return                                   # older than the history: nothing to compare
        q0, q1, q2, q3 = self._q
        # heading: the dual-antenna heading against the estimated yaw at the measured step
        e_psi = wrap_pi(float(fix.heading_rad) - self._yaw[m % ns])
        cx = cy = 0.0
        prev = self._prev_fix
        vel = (float(fix.velocity_ned_m_s[0]), float(fix.velocity_ned_m_s[1]),
               float(fix.velocity_ned_m_s[2]))
        self._prev_fix = (m, vel)
        t_int = self._fix_interval_s
        if prev is not None and k - ns < prev[0] < m and self._sf[prev[0] % ns] is not None:
            m0, v0 = prev
            n = m - m0
            t_int = n * self.dt_s
            # mean specific force in NED over (m0, m] (trapezoid) as the filter saw it
            s0, s1 = self._sf[m0 % ns], self._sf[m % ns]
            rn, re, rd = 0.5 * (s0[0] + s1[0]), 0.5 * (s0[1] + s1[1]), 0.5 * (s0[2] + s1[2])
            for j in range(m0 + 1, m):
                s = self._sf[j % ns]
                rn += s[0]
                re += s[1]
                rd += s[2]
            rn, re, rd = rn / n, re / n, rd / n
            # what it was: dv/dt - g (GNSS), or -g under the quasi-static assumption
            if self._lin_comp:
                gn, ge, gd = ((vel[0] - v0[0]) / t_int, (vel[1] - v0[1]) / t_int,
                              (vel[2] - v0[2]) / t_int - self.g)
            else:
                gn, ge, gd = 0.0, 0.0, -self.g
            nr = math.sqrt(rn * rn + re * re + rd * rd)
            ng = math.sqrt(gn * gn + ge * ge + gd * gd)
            if nr > 1e-3 and ng > 1e-3:
                inv = 1.0 / (nr * ng)
                # w_mes = ra x ga (NED): rotates the estimate's specific force onto the reference;
                # its vertical part is left to the heading
                cx = (re * gd - rd * ge) * inv
                cy = (rd * gn - rn * gd) * inv
        # rotation correction (NED): left-multiply q by exp(k_P T w_mes)
        kt, kh = self._kp_t * t_int, self._kp_h * t_int
        r0, r1, r2, r3 = _rotvec_quaternion(kt * cx, kt * cy, kh * e_psi)
        q0, q1, q2, q3 = (r0 * q0 - r1 * q1 - r2 * q2 - r3 * q3,
                          r0 * q1 + r1 * q0 + r2 * q3 - r3 * q2,
                          r0 * q2 - r1 * q3 + r2 * q0 + r3 * q1,
                          r0 * q3 + r1 * q2 - r2 * q1 + r3 * q0)
        nq = 1.0 / math.sqrt(q0 * q0 + q1 * q1 + q2 * q2 + q3 * q3)
        self._q = (q0 * nq, q1 * nq, q2 * nq, q3 * nq)
        # gyro bias (Mahony eq. 33, b_dot = -k_I w_mes, body axes): b -= k_I T R^T w_mes
        it, ih = self._ki_t * t_int, self._ki_h * t_int
        bx, by, bz = self._rotate(q0, -q1, -q2, -q3, it * cx, it * cy, ih * e_psi)
        self._bg[0] -= bx
        self._bg[1] -= by
        self._bg[2] -= bz
        # the history after the measured step was built on the old attitude: move it too
        dpsi = kh * e_psi
        for j in range(m + 1, k + 1):
            i = j % ns
            self._yaw[i] = wrap_pi(self._yaw[i] + dpsi)
            s = self._sf[i]
            ax, ay = kt * cx, kt * cy
            self._sf[i] = (s[0] + ay * s[2] - dpsi * s[1], s[1] + dpsi * s[0] - ax * s[2],
                           s[2] + ax * s[1] - ay * s[0])
