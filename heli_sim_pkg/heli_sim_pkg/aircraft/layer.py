"""The aircraft around the plant for one run: command delay, servos, sensors, estimator.

Pure Python (no rclpy). :class:`heli_sim_pkg.sim.simulator.Simulator` owns one
:class:`AircraftLayer` when the run's profile is not ideal; the ``heli_sim`` node and the
in-process runner therefore apply exactly the same layer (docs/aircraft.md, docs/sensors.md).

Order within one state step k -> k+1 (lockstep):

1. the held command (the last valid one the controllers sent, answering state k) enters the
   command delay line; what leaves it (the command of ``d`` steps before) is the servo demand
   for the whole period (``d = command_delay_s * state_rate``; d = 0: the command itself);
2. at each physics sub-step the servos move towards the demand (rate limit, lag, deadband,
   resolution) and the plant integrates with the servo positions as blade pitch;
3. at the new state, the sensors sample the truth (IMU every step; GNSS and altimeter at their
   rate, delivered after their latency) and the estimator updates: what the controllers read
   at step k+1 is that estimate.

Realtime mode passes a ``before_substep`` hook: a command is applied at the first sub-step after
it arrives (the graph's own transport and computation delay is real), so the configured
``command_delay_s`` is not added there (docs/graph.md).
"""

import math

from ..plant import clip_inputs
from .sensors import specific_force_body   # at module level: sense() runs every state step

NAN3 = (math.nan, math.nan, math.nan)


def resolve_params(params, profile, flapping_time_constant_s=None):
    """The plant parameters of a run: the aircraft file, then the profile, then the scenario.

    Parameters
    ----------
    params : HeliParams
        From the aircraft file.
    profile : Profile or None
        ``profile.flapping_time_constant_s`` (if not None) overrides the file's value.
    flapping_time_constant_s : float, optional
        The scenario's ``plant.flapping_time_constant_s`` (or the node parameter); overrides both.
    """
    tau = None
    if profile is not None and profile.flapping_time_constant_s is not None:
        tau = profile.flapping_time_constant_s
    if flapping_time_constant_s is not None:
        tau = flapping_time_constant_s
    if tau is not None:
        params = params.replace(flapping_time_constant_s=float(tau))
    return params


def is_ideal(profile):
    """True when the profile changes nothing around the plant (the estimate is the truth)."""
    return profile is None or (profile.ideal_sensing and not profile.servos
                               and not profile.command_delay_s)


class AircraftLayer:
    """Command delay, servo bank, sensors and estimator of one run.

    Parameters
    ----------
    profile : heli_sim_pkg.aircraft.profile.Profile
    params : HeliParams
        The run's plant parameters (travel limits, gravity).
    state_rate_hz, physics_rate_hz : float
    trim_inputs : 4-tuple
        Initial servo positions and the content of the delay line before the first command.
    seed : int
        Noise seed (the scenario's ``seed``); each sensor draws from its own stream.
    """

    def __init__(self, profile, params, state_rate_hz, physics_rate_hz, trim_inputs, seed=0):
        from .sensors import Altimeter, DelayLine, Gnss, Imu, make_rng, whole_steps
        from .servos import ServoBank

        self.profile = profile
        self.params = params
        self.state_rate_hz = float(state_rate_hz)
        self.dt_s = 1.0 / self.state_rate_hz
        seed = int(seed)
        self.delay_steps = whole_steps(f'{profile.source_path}: timing.command_delay_s',
                                       profile.command_delay_s, self.state_rate_hz)
        trim = tuple(float(x) for x in trim_inputs)
        self._delay = DelayLine(self.delay_steps, trim) if self.delay_steps else None
        lo = (params.collective_min_rad, -params.lon_cyclic_max_rad, -params.lat_cyclic_max_rad,
              params.tail_collective_min_rad)
        hi = (params.collective_max_rad, params.lon_cyclic_max_rad, params.lat_cyclic_max_rad,
              params.tail_collective_max_rad)
        self.servos = None
        if profile.servos:
            specs = tuple(profile.servo_for_channel(i) for i in range(4))
            self.servos = ServoBank(specs, lo, hi, clip_inputs(params, trim), 1.0 / float(physics_rate_hz))
        self.demand = trim
        self.imu = self.gnss = self.altimeter = self.estimator = None
        if not profile.ideal_sensing:
            if abs(profile.imu.rate_hz - self.state_rate_hz) > 1e-9:
                raise ValueError(f'{profile.source_path}: sensors.imu.rate_hz = {profile.imu.rate_hz!r} '
                                 f'must equal the run\'s state rate {self.state_rate_hz:g} Hz (the IMU is '
                                 'sampled at every state step)')
            self.imu = Imu(profile.imu, self.dt_s, make_rng(seed, 'imu'))
            if profile.gnss is not None:
                self.gnss = Gnss(profile.gnss, self.state_rate_hz, make_rng(seed, 'gnss'))
            if profile.altimeter is not None:
                self.altimeter = Altimeter(profile.altimeter, self.state_rate_hz,
                                           make_rng(seed, 'altimeter'))
        self.last_imu = None        # (gyro3, accel3) of the current step
        self.last_gnss = None       # GnssFix delivered at the current step, or None
        self.last_altimeter = None  # AltimeterReading delivered at the current step, or None
        self.estimate = None        # dict of the current step (None: ideal sensing)
        self.servo_rate_limited_steps = [0, 0, 0, 0]

    def imu_white_sigma(self):
        """(gyro rad/s, accel m/s^2) white-noise sigma of one IMU sample: density * sqrt(rate)."""
        spec = self.profile.imu
        root = math.sqrt(spec.rate_hz)
        return spec.gyro.noise_density * root, spec.accel.noise_density * root

    # ------------------------------------------------------------------ actuation
    def begin_period(self, held_inputs):
        """Lockstep: the held command enters the delay line; returns the demand of this period."""
        cmd = tuple(held_inputs)
        self.demand = self._delay.push(cmd) if self._delay is not None else cmd
        return self.demand

    def actuate(self, demand):
        """One physics sub-step of the servos towards ``demand``; returns the blade pitch used."""
        if self.servos is None:
            return clip_inputs(self.params, demand)
        pos = self.servos.update(demand)
        return pos

    # ------------------------------------------------------------------ sensing
    def sense(self, k, state, deriv, out):
        """Sample the sensors at state ``k`` and update the estimate.

        Parameters
        ----------
        k : int
        state, deriv : sequence of 14 float
            The true plant state and its derivative (with the inputs and disturbance in force).
        out : dict
            ``plant_outputs`` of ``state``.

        Returns the estimate (dict of the STATE keys) or None with ideal sensing.
        """
        if self.imu is None:
            return None
        f_body = specific_force_body(state, deriv, self.params.gravity_m_s2)
        gyro, accel = self.imu.sample(out['body_rates_rad_s'], f_body)
        self.last_imu = (gyro, accel)
        self.last_gnss = None if self.gnss is None else self.gnss.step(
            k, out['position_ned_m'], out['velocity_ned_m_s'], out['euler_rad'][2])
        self.last_altimeter = None if self.altimeter is None else self.altimeter.step(
            k, out['position_ned_m'][2])
        if self.estimator is None:
            from .estimator import FlightEstimator
            self.estimator = FlightEstimator(self.profile.estimator, self.profile.imu,
                                             self.profile.gnss, self.profile.altimeter, self.dt_s,
                                             out, self.params.gravity_m_s2,
                                             gyro_turn_on_bias_rad_s=self.imu.gyro_turn_on_bias)
        self.estimate = self.estimator.update(k, gyro, accel, self.last_gnss, self.last_altimeter)
        return self.estimate
