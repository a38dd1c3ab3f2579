"""The cascade of Fig. 4: position -> velocity -> attitude, 3 channels per loop.

Channel definitions (see docs/control.md):

- position loop, channels (x north, y east, z up = −z_NED): x1 = position (m),
  x2 = velocity (m/s), u = velocity command (m/s); b0 ≈ 1 (Table 6).
- velocity loop, same axes: x1 = velocity (m/s), x2 = acceleration (m/s²),
  u_x, u_y = tilt demand (rad) in NED axes (a ≈ g·u), u_z = collective-like
  climb command; b0 ≈ g for x, y (Table 6). With ``velocity_output='tilt_rate'``
  (ours) the outputs are integrated instead: tilt rate = (b0/g)·u, collective rate
  = K_col·u_z, so the channel really is v̈ = x3 + b0·u; likewise
  ``position_output='velocity_rate'`` integrates v̇_cmd = b0·u.
- attitude loop, channels (φ, θ, ψ): x1 = Euler angle (rad), x2 = Euler rate
  (rad/s, from body rates by E(φ, θ)), u -> (δ_lat, δ_lon, δ_TR) via
  δ = δ_trim + K·u.
"""

from typing import NamedTuple

import numpy as np

from . import kernel as K
from .gains import AttitudeConfig, PositionConfig
from .smc import ChannelController

G_M_S2 = 9.80665  # standard gravity: tilt -> horizontal acceleration at hover (a ≈ g·tilt)

__all__ = ['VehicleState', 'Reference', 'AttitudeSetpoint', 'RotorCommand', 'AttitudeResult',
           'PositionResult', 'CascadeResult', 'euler_rates', 'wrap_pi', 'AttitudeController',
           'PositionVelocityController', 'Cascade', 'outer_law']


_NAN3 = (float('nan'),) * 3


class VehicleState(NamedTuple):
    """Measured state: NED position (m), NED velocity (m/s), Z-Y-X Euler (φ, θ, ψ) rad,
    FRD body rates (p, q, r) rad/s, and the NED ground acceleration (m/s², HeliState
    ``acceleration_ground``; read only by a velocity loop with ``acceleration_source:
    measured``, NaN when not known)."""

    position_ned: tuple
    velocity_ned: tuple
    euler_rad: tuple
    body_rates: tuple
    accel_ned: tuple = _NAN3


class Reference(NamedTuple):
    """Trajectory reference in NED (m, m/s, m/s²) with yaw (rad) and yaw rate (rad/s)."""

    position_ned: tuple
    velocity_ned: tuple = (0.0, 0.0, 0.0)
    accel_ned: tuple = (0.0, 0.0, 0.0)
    yaw_rad: float = 0.0
    yaw_rate_rad_s: float = 0.0


class AttitudeSetpoint(NamedTuple):
    """Attitude loop reference (rad, rad/s, rad/s²) and the collective (rad)."""

    roll: float = 0.0
    pitch: float = 0.0
    yaw: float = 0.0
    roll_rate: float = 0.0
    pitch_rate: float = 0.0
    yaw_rate: float = 0.0
    roll_acc: float = 0.0
    pitch_acc: float = 0.0
    yaw_acc: float = 0.0
    collective_rad: float = 0.0


class RotorCommand(NamedTuple):
    """Blade-pitch commands (rad), signs as docs/conventions.md."""

    collective_rad: float
    lon_cyclic_rad: float
    lat_cyclic_rad: float
    tail_collective_rad: float


class AttitudeResult(NamedTuple):
    """Output of :meth:`AttitudeController.step`."""

    command: RotorCommand
    telemetry: tuple
    fault: str = ''
    fault_count: int = 0


class PositionResult(NamedTuple):
    """Output of :meth:`PositionVelocityController.step`.

    ``velocity_command`` is (north, east, up) m/s; ``tilt_command_ned`` the
    velocity loop's (u_x, u_y) in rad.
    """

    setpoint: AttitudeSetpoint
    velocity_command: tuple
    tilt_command_ned: tuple
    position_telemetry: tuple
    velocity_telemetry: tuple
    fault: str = ''
    fault_count: int = 0


class CascadeResult(NamedTuple):
    """Output of :meth:`Cascade.step`."""

    command: RotorCommand
    setpoint: AttitudeSetpoint
    attitude: AttitudeResult
    position: PositionResult


def wrap_pi(a):
    """Wrap an angle to [−π, π)."""
    return K.wrap_pi(float(a))


def euler_rates(euler_rad, body_rates):
    """Z-Y-X Euler rates (φ̇, θ̇, ψ̇) from body rates (p, q, r), α̇ = E(φ, θ)·ω (eq. 25/29)."""
    phi, theta, _ = euler_rad
    p, q, r = body_rates
    return K.euler_rates(float(phi), float(theta), float(p), float(q), float(r))


def _rows(channels_gains, laws, substep_safety, orders=None):
    """Channel controllers whose compiled-law rows are the rows of stacked (P, S, C) arrays
    (``orders``: each channel's observer order, None = the type's default)."""
    n = len(channels_gains)
    P, S = np.zeros((n, K.N_PARAMS)), np.zeros((n, K.N_STATE))
    C = np.zeros((n, 4, 4, 3, 4), dtype=np.int64)
    chans = []
    orders = orders or [None] * n
    for i, (g, law, order) in enumerate(zip(channels_gains, laws, orders)):
        ch = ChannelController(g, law, substep_safety, rows=(P[i], S[i]), order=order)
        C[i] = ch._cells
        chans.append(ch)
    return tuple(chans), P, S, C


_BAD = 'non-finite or invalid input'


def outer_law(controller_type):
    """Law of the position/velocity channels for a controller type, at the default order.

    ``feso_smc_gyro`` changes the attitude loop only (the gyro is the measured rate); its
    position and velocity loops are, by default (``observer_order: full``), the ``feso_smc``
    ones (docs/control.md, "feso_smc_gyro"). ``feso_smc_ro`` is reduced-order in every loop
    (its law is the ``feso_smc_gyro`` law). The gain file's ``<loop>.observer_order`` overrides
    the order per loop (:class:`~.gains.LoopGains`).
    """
    return {'feso_smc_gyro': 'feso_smc', 'feso_smc_ro': 'feso_smc_gyro'}.get(controller_type,
                                                                          controller_type)


def _set_input_lags(channels, lags):
    """Give each reduced-order channel's observer its input-lag time constant (s)."""
    for ch, lag in zip(channels, lags):
        if ch.gyro:
            ch.observer.input_lag_s = lag


class AttitudeController:
    """Attitude loop: 3 channels (roll, pitch, yaw) -> rotor command.

    Parameters
    ----------
    config : AttitudeConfig
        Gains, K = output_to_blade_pitch and trim (from the plant's identification).
    substep_safety : float
        Observer sub-step safety factor.
    """

    def __init__(self, config, substep_safety=0.5):
        if not isinstance(config, AttitudeConfig):
            raise ValueError(f'AttitudeController: config must be AttitudeConfig, got {type(config)}')
        self.config = config
        loop = config.attitude
        self.controller_type = loop.controller_type
        self.channels, self._P, self._S, self._C = _rows(
            loop.channels, [loop.controller_type] * len(loop.channels), substep_safety,
            [loop.observer_order] * len(loop.channels))
        # the attitude loop's reduced ESO models the lag of its output (attitude.input_lag_s)
        _set_input_lags(self.channels, config.input_lag_s)
        self._A = np.zeros(K.N_ATT_PARAMS)
        self._A[K.A_K0:K.A_K2 + 1] = config.output_to_blade_pitch
        self._A[K.A_TRIM0:K.A_TRIM2 + 1] = config.trim_rad
        self._AS = np.zeros(K.N_ATT_STATE)
        self.fault_count = 0
        t = config.trim_rad
        self._last = AttitudeResult(RotorCommand(0.0, t[1], t[0], t[2]),
                                    tuple(c.telemetry for c in self.channels))

    @property
    def _yaw_cont(self):
        """The continuous (unwrapped) yaw measurement of the last step (rad)."""
        return float(self._AS[K.AS_YAW_CONT])

    @property
    def _yaw_raw(self):
        """The last raw yaw measurement (None before the first step)."""
        return float(self._AS[K.AS_YAW_RAW]) if self._AS[K.AS_HAS_YAW] else None

    def step(self, state, setpoint, dt):
        """One attitude step.

        Parameters
        ----------
        state : VehicleState
            Uses ``euler_rad`` and ``body_rates``.
        setpoint : AttitudeSetpoint
        dt : float
            Period (s).

        Returns
        -------
        AttitudeResult
            On non-finite input: the last valid command, ``fault`` set, counter up.
        """
        sp = setpoint
        try:
            (phi, theta, psi), (p, q, r) = state.euler_rad, state.body_rates
            ok = K.attitude_step(
                self._P, self._S, self._C, self._A, self._AS, float(phi), float(theta),
                float(psi), float(p), float(q), float(r), float(sp.roll), float(sp.pitch),
                float(sp.yaw), float(sp.roll_rate), float(sp.pitch_rate), float(sp.yaw_rate),
                float(sp.roll_acc), float(sp.pitch_acc), float(sp.yaw_acc),
                float(sp.collective_rad), float(dt))
        except TypeError:          # None (or a non-number) in the input
            ok = False
        if not ok:
            self.fault_count += 1
            r = self._last
            self._last = AttitudeResult(r.command, r.telemetry,
                                        f'attitude: {_BAD} (state, setpoint or dt)',
                                        self.fault_count)
            return self._last
        AS = self._AS
        cmd = RotorCommand(collective_rad=sp.collective_rad, lon_cyclic_rad=float(AS[K.AS_LON]),
                           lat_cyclic_rad=float(AS[K.AS_LAT]),
                           tail_collective_rad=float(AS[K.AS_TAIL]))
        self._last = AttitudeResult(cmd, telemetry_rows(self.channels, self._S), '',
                                    self.fault_count)
        return self._last


def telemetry_rows(channels, S):
    """The channels' ChannelTelemetry after a compiled step (their state rows ``S``, read in
    one ``tolist``)."""
    return tuple(ch.telemetry_of(row)
                 for ch, row in zip(channels, S[:, K.S_T_X1:K.S_T_BAD + 1].tolist()))


class PositionVelocityController:
    """Position loop -> velocity loop -> attitude setpoint and collective.

    Parameters
    ----------
    config : PositionConfig
    substep_safety : float
        Observer sub-step safety factor.
    g_m_s2 : float
        Gravity (only used by :meth:`tilt_to_attitude`'s docs; the b0 carries it).

    Notes
    -----
    Position channel i: x_g = p_ref, ẋ_g = v_ref, ẍ_g = a_ref; y = p, ẏ = v.
    Velocity channel i: x_g = v_cmd (position output), ẋ_g = a_ref, ẍ_g = 0; y = v,
    ẏ = backward difference of v, or the state's measured acceleration
    (``acceleration_source: measured``), filtered by ``acceleration_filter_s``. z is up (= −NED z). Tilt demand in
    NED (u_x, u_y) is rotated by the measured yaw ψ into heading axes: forward
    u_f = cosψ·u_x + sinψ·u_y, right u_r = −sinψ·u_x + cosψ·u_y; θ_cmd = −u_f
    (forward accel ≈ −g·θ), φ_cmd = u_r (right accel ≈ g·φ).
    """

    def __init__(self, config, substep_safety=0.5):
        if not isinstance(config, PositionConfig):
            raise ValueError(f'PositionVelocityController: config must be PositionConfig, '
                             f'got {type(config)}')
        self.config = config
        pl, vl = config.position, config.velocity
        laws = [pl.controller_type] * len(pl.channels) + [vl.controller_type] * len(vl.channels)
        orders = [pl.observer_order] * len(pl.channels) + [vl.observer_order] * len(vl.channels)
        chans, self._P, self._S, self._C = _rows(pl.channels + vl.channels, laws,
                                                 substep_safety, orders)
        self.position, self.velocity = chans[:3], chans[3:]
        self.fault_count = 0
        # integrated commands of the rate modes (docs/control.md, "Cascade options")
        self.position_rate_mode = config.position_output == 'velocity_rate'
        self.velocity_rate_mode = config.velocity_output == 'tilt_rate'
        Q = self._Q = np.zeros(K.N_POS_PARAMS)
        Q[K.Q_POS_RATE_MODE] = 1.0 if self.position_rate_mode else 0.0
        Q[K.Q_VEL_RATE_MODE] = 1.0 if self.velocity_rate_mode else 0.0
        Q[K.Q_PLIM0:K.Q_PLIM2 + 1] = config.position_command_limit
        Q[K.Q_VLIM0:K.Q_VLIM2 + 1] = config.velocity_command_limit
        Q[K.Q_KK0], Q[K.Q_KK1] = (self.velocity[0].gains.b0 / G_M_S2,
                                  self.velocity[1].gains.b0 / G_M_S2)
        Q[K.Q_COL_PER_U] = config.collective_per_u
        Q[K.Q_COL_TRIM] = config.collective_trim_rad
        Q[K.Q_ACC_TAU] = config.acceleration_filter_s
        Q[K.Q_NO_FF] = 0.0 if config.feed_forward else 1.0
        Q[K.Q_JERK_FF] = 1.0 if config.jerk_feed_forward else 0.0
        Q[K.Q_ACC_MEASURED] = 1.0 if config.acceleration_source == 'measured' else 0.0
        # the velocity loop's reduced ESO models the lag of its command (velocity.input_lag_s)
        _set_input_lags(self.velocity, config.input_lag_s)
        self._QS = np.zeros(K.N_POS_STATE)
        sp = AttitudeSetpoint(collective_rad=config.collective_trim_rad)
        self._last = PositionResult(sp, (0.0, 0.0, 0.0), (0.0, 0.0),
                                    tuple(c.telemetry for c in self.position),
                                    tuple(c.telemetry for c in self.velocity))

    @property
    def v_cmd(self):
        """[north, east, up] m/s: the integrated command of position_output velocity_rate."""
        return self._QS[K.QS_VCMD0:K.QS_VCMD2 + 1].tolist()

    @property
    def tilt_ned(self):
        """[north, east] rad: the integrated tilt of velocity_output tilt_rate."""
        return self._QS[K.QS_TILT0:K.QS_TILT1 + 1].tolist()

    @property
    def collective_offset_rad(self):
        """rad: the integrated collective offset of velocity_output tilt_rate."""
        return float(self._QS[K.QS_COL_OFFSET])

    @property
    def _v_prev(self):
        """(north, east, up) velocity of the previous step (None before the first)."""
        QS = self._QS
        return QS[K.QS_VPREV0:K.QS_VPREV2 + 1].tolist() if QS[K.QS_HAS_VPREV] else None

    @staticmethod
    def tilt_to_attitude(u_x, u_y, yaw_rad):
        """NED tilt demand (rad) -> (roll, pitch) commands (rad) at heading ψ."""
        return K.tilt_to_attitude(float(u_x), float(u_y), float(yaw_rad))

    def step(self, state, reference, dt):
        """One position+velocity step.

        Parameters
        ----------
        state : VehicleState
        reference : Reference
        dt : float
            Period of this loop (s).

        Returns
        -------
        PositionResult
            On non-finite input: the last valid result, ``fault`` set, counter up.
        """
        r = reference
        try:
            (pn, pe, pd), (vn, ve, vd), (phi, theta, psi) = (state.position_ned,
                                                            state.velocity_ned, state.euler_rad)
            an, ae, ad = state.accel_ned
            (rpn, rpe, rpd), (rvn, rve, rvd), (ran, rae, rad) = (r.position_ned, r.velocity_ned,
                                                                r.accel_ned)
            ok = K.position_step(
                self._P, self._S, self._C, self._Q, self._QS, float(pn), float(pe), float(pd),
                float(vn), float(ve), float(vd), float(an), float(ae), float(ad), float(phi),
                float(theta), float(psi),
                float(rpn), float(rpe), float(rpd), float(rvn), float(rve), float(rvd),
                float(ran), float(rae), float(rad), float(r.yaw_rad), float(r.yaw_rate_rad_s),
                float(dt))
        except TypeError:          # None (or a non-number) in the input
            ok = False
        if not ok:
            self.fault_count += 1
            L = self._last
            self._last = PositionResult(L.setpoint, L.velocity_command, L.tilt_command_ned,
                                        L.position_telemetry, L.velocity_telemetry,
                                        f'position: {_BAD} (state, reference or dt)',
                                        self.fault_count)
            return self._last
        o = self._QS[K.QS_ROLL:K.QS_OUT_TILT1 + 1].tolist()
        sp = AttitudeSetpoint(roll=o[0], pitch=o[1], yaw=r.yaw_rad, roll_rate=o[2],
                              pitch_rate=o[3], yaw_rate=r.yaw_rate_rad_s, collective_rad=o[4])
        tel = telemetry_rows(self.position + self.velocity, self._S)
        self._last = PositionResult(sp, (o[5], o[6], o[7]), (o[8], o[9]), tel[:3], tel[3:], '',
                                    self.fault_count)
        return self._last


class Cascade:
    """Both halves in one object, the outer loops decimated.

    Parameters
    ----------
    attitude_config : AttitudeConfig
    position_config : PositionConfig
    outer_decimation : int
        The position/velocity loops run every ``outer_decimation``-th call with
        period ``outer_decimation·dt``; the attitude loop runs every call.
    substep_safety : float
    """

    def __init__(self, attitude_config, position_config, outer_decimation=2, substep_safety=0.5):
        if not (isinstance(outer_decimation, int) and outer_decimation >= 1):
            raise ValueError(f'Cascade: outer_decimation must be an int >= 1, got {outer_decimation!r}')
        self.attitude = AttitudeController(attitude_config, substep_safety)
        self.outer = PositionVelocityController(position_config, substep_safety)
        self.outer_decimation = outer_decimation
        self._count = 0
        self._outer_result = None

    def step(self, state, reference, dt):
        """One attitude-rate step (dt = attitude period, s); returns CascadeResult."""
        if self._count % self.outer_decimation == 0 or self._outer_result is None:
            self._outer_result = self.outer.step(state, reference, dt * self.outer_decimation)
        self._count += 1
        att = self.attitude.step(state, self._outer_result.setpoint, dt)
        return CascadeResult(att.command, self._outer_result.setpoint, att, self._outer_result)
