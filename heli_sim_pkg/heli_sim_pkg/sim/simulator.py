"""The simulator's bookkeeping around the plant: steps, stamps, command and disturbance intake.

Pure Python (no rclpy): the ``heli_sim`` node and the in-process runner both drive a
:class:`Simulator`, so a lockstep graph run and an in-process run apply exactly the same rules.

Rules (docs/graph.md, docs/plant.md):
- Step ``k`` is at ``t_k = k * step_ns`` nanoseconds (integers: no drift).
- The run starts from the hover trim at the given position and heading; until a valid command
  arrives the trim inputs are held.
- A command with a non-finite value, or a value beyond ``reject_limit_rad`` (no blade pitch of
  this aircraft comes near it: it is a corrupted or mis-scaled message), is rejected and counted;
  the last valid command holds. A valid command beyond the aircraft's physical limits is
  saturated there by the plant (and counted as saturated).
- A disturbance with a non-finite value, a value beyond the documented physical bounds below,
  or a mass/inertia override outside [1/10, 10] x the aircraft's own is rejected and counted; the
  last valid one holds (the aircraft's mass and inertia are kept).
- A state outside the sanity envelope (``plant.check_envelope``) stops the run with
  :class:`SimulationDiverged`, which carries the last good state; it is never published.
- With a ground (``ground_height_m`` not None), a state whose skids touch it
  (:mod:`heli_sim_pkg.plant.ground`) stops the run with :class:`SimulationCrashed` (a
  ``SimulationDiverged`` whose ``crash`` holds the time, impact speed and attitude of the
  contact state); like a divergence, that state is never published.
- With a non-ideal aircraft profile (docs/aircraft.md), the command passes a delay line and the
  servos before it reaches the rotor, and the controllers read :meth:`Simulator.estimate` (the
  flight computer's estimate from the simulated sensors) instead of the truth
  (:mod:`heli_sim_pkg.aircraft.layer`). With the ideal profile nothing changes: the estimate is
  the truth, bit for bit.
"""
import math

import numpy as np

from ..aircraft.layer import NAN3, AircraftLayer, is_ideal
from ..plant import HeliPlant, check_envelope, clip_inputs, plant_outputs, trim_hover
from ..plant.kernel import ground_acceleration_kernel
from ..plant.ground import crash_reason, ground_contact, skid_clearance_m

ZERO3 = (0.0, 0.0, 0.0)

# Physical bounds of a disturbance message (docs/graph.md, "Inputs"). Beyond them a message is
# corrupt or mis-scaled (e.g. kN for N, km/h for m/s), like a command beyond reject_limit_rad.
#: Per-axis external force, N: ~3.4 g on the 30 kg aircraft, far beyond any gust or payload load.
MAX_DISTURBANCE_FORCE_N = 1000.0
#: Per-axis external moment, N m: 50x the paper's 10 N m pulse; the main rotor's whole
#: control moment is of the order of 100 N m.
MAX_DISTURBANCE_MOMENT_NM = 500.0
#: Per-axis wind, m/s: 60 m/s is a category-4 hurricane (Saffir-Simpson, 58-70 m/s).
MAX_WIND_M_S = 60.0
#: A mass/inertia override must lie within [1/f, f] x the aircraft's own values: a payload
#: cannot make the aircraft ten times heavier or lighter.
MASS_OVERRIDE_FACTOR = 10.0


class SimulationDiverged(RuntimeError):
    """The state left the sanity envelope; ``last_good`` holds the step and outputs before it."""

    def __init__(self, step, reason, last_good_step, last_good_outputs):
        super().__init__(f'simulation diverged at step {step}: {reason}; '
                         f'stopped at the last good state (step {last_good_step})')
        self.step = step
        self.reason = reason
        self.last_good_step = last_good_step
        self.last_good = last_good_outputs


class SimulationCrashed(SimulationDiverged):
    """The skids touched the ground; ``crash`` is the contact record
    (:func:`heli_sim_pkg.plant.ground.ground_contact`), ``last_good`` the state before it."""

    def __init__(self, step, crash, last_good_step, last_good_outputs):
        super().__init__(step, crash_reason(crash), last_good_step, last_good_outputs)
        RuntimeError.__init__(self, f'simulation crashed at step {step}: {self.reason}; stopped '
                                    f'at the last state above the ground (step {last_good_step})')
        self.crash = crash


def _finite(values):
    return all(math.isfinite(v) for v in values)


class Simulator:
    """Plant + step counter + command/disturbance intake.

    Parameters
    ----------
    params : heli_sim_pkg.plant.HeliParams
    state_rate_hz : float
        Publication rate; one :meth:`advance` is ``1/state_rate_hz`` seconds. It must give a
        whole number of nanoseconds per step (200 Hz -> 5,000,000 ns).
    physics_rate_hz : float
        RK4 rate; must be a whole multiple of ``state_rate_hz``.
    position_ned : sequence of 3 float
        Initial position, NED, m.
    yaw_rad : float
        Initial heading, rad.
    reject_limit_rad : float
        Commands with any |blade pitch| beyond this are rejected (default 0.6 rad = 34 deg).
    profile : heli_sim_pkg.aircraft.profile.Profile, optional
        The aircraft profile (servos, delays, sensors, estimator). None or an ideal profile: the
        plant alone, the estimate is the truth. ``params`` must already carry the profile's
        flapping lag (:func:`heli_sim_pkg.aircraft.layer.resolve_params`).
    seed : int
        Sensor-noise seed (the scenario's ``seed``).
    ground_height_m : float or None
        Height of the ground plane above the world's z = 0, m (NED down = -height); None: no
        ground. The start must be above it (``params.skid_height_m``), else ValueError.
    """

    def __init__(self, params, state_rate_hz=200.0, physics_rate_hz=1000.0,
                 position_ned=ZERO3, yaw_rad=0.0, reject_limit_rad=0.6, profile=None, seed=0,
                 ground_height_m=None):
        state_rate_hz = float(state_rate_hz)
        physics_rate_hz = float(physics_rate_hz)
        if not (math.isfinite(state_rate_hz) and state_rate_hz > 0):
            raise ValueError(f'state_rate_hz = {state_rate_hz!r} must be > 0')
        step_ns = 1e9 / state_rate_hz
        if abs(step_ns - round(step_ns)) > 1e-6:
            raise ValueError(f'state_rate_hz = {state_rate_hz!r} does not give a whole number of '
                             f'nanoseconds per step ({step_ns!r} ns)')
        ratio = physics_rate_hz / state_rate_hz
        if not (math.isfinite(ratio) and ratio >= 1 and abs(ratio - round(ratio)) < 1e-9):
            raise ValueError(f'physics_rate_hz = {physics_rate_hz!r} must be a whole multiple of '
                             f'state_rate_hz = {state_rate_hz!r}')
        if not (reject_limit_rad > 0):
            raise ValueError(f'reject_limit_rad = {reject_limit_rad!r} must be > 0')
        self.params = params
        self.state_rate_hz = state_rate_hz
        self.step_ns = int(round(step_ns))
        self.dt_s = self.step_ns * 1e-9
        self.substeps = int(round(ratio))
        self.reject_limit_rad = float(reject_limit_rad)
        trim = trim_hover(params, position_ned=tuple(float(x) for x in position_ned),
                          yaw_rad=float(yaw_rad))
        self.trim = trim
        self.ground_height_m = None
        if ground_height_m is not None:
            g = float(ground_height_m)
            if not math.isfinite(g):
                raise ValueError(f'ground_height_m = {ground_height_m!r} must be finite (m)')
            clear = skid_clearance_m(trim.state, g, params.skid_height_m)
            if not clear > 0.0:
                raise ValueError(f'initial position {tuple(position_ned)} (NED, m): the skids '
                                 f'({params.skid_height_m} m below the CG) are {-clear:.3f} m '
                                 f'below the ground at height {g} m: start above the ground')
            self.ground_height_m = g
        self.plant = HeliPlant(params, physics_rate_hz=physics_rate_hz, state=trim.state)
        self.nominal_mass_kg = float(self.plant.mass_kg)
        self.nominal_inertia_kg_m2 = tuple(float(x) for x in self.plant.inertia_diag_kg_m2)
        self.trim_inputs = tuple(trim.inputs)
        self.inputs = self.trim_inputs          # held command (valid, before saturation)
        self._clip_of = None                    # the held command whose clipped value is _clipped
        self._limits = (params.collective_min_rad, params.collective_max_rad,
                        params.lon_cyclic_max_rad, params.lat_cyclic_max_rad,
                        params.tail_collective_min_rad, params.tail_collective_max_rad)
        self._clipped = None
        self._last_disturbance = None           # the argument objects last accepted (fast path)
        self.applied_inputs = self.trim_inputs  # what the plant used over the last step
        self.force_body_n = ZERO3
        self.moment_body_nm = ZERO3
        self.wind_ned_m_s = ZERO3
        self.step = 0
        self.counters = {'rejected_commands': 0, 'saturated_commands': 0,
                         'rejected_disturbances': 0, 'commands': 0, 'disturbances': 0}
        self.last_reject_reason = None
        self.profile = profile
        self.layer = None
        self.accel_ned_m_s2 = ZERO3             # the truth's ground acceleration (outputs())
        if not is_ideal(profile):
            self.layer = AircraftLayer(profile, params, state_rate_hz, physics_rate_hz,
                                       self.trim_inputs, seed)
            self._sense()
        else:
            self._truth_acceleration()

    # ------------------------------------------------------------------ time
    @property
    def time_ns(self):
        """Stamp of the current state, ns."""
        return self.step * self.step_ns

    # ------------------------------------------------------------------ intake
    def apply_command(self, inputs):
        """Take a rotor command (4 blade-pitch angles, rad). Returns None, or the rejection reason."""
        if type(inputs) is tuple and len(inputs) == 4:
            # fast path of the common case (the same checks, written out for 4 values)
            a, b, c, d = inputs
            a, b, c, d = float(a), float(b), float(c), float(d)
            if (math.isfinite(a) and math.isfinite(b) and math.isfinite(c) and math.isfinite(d)
                    and max(abs(a), abs(b), abs(c), abs(d)) <= self.reject_limit_rad):
                values = (a, b, c, d)
                c_min, c_max, lon_max, lat_max, t_min, t_max = self._limits
                # clip_inputs written out (the same min/max, the same order)
                clipped = (min(max(a, c_min), c_max), min(max(b, -lon_max), lon_max),
                           min(max(c, -lat_max), lat_max), min(max(d, t_min), t_max))
                return self._accept_command(values, clipped)
        values = tuple(float(x) for x in inputs)
        if len(values) != 4 or not _finite(values):
            return self._reject('rejected_commands', f'non-finite rotor command {values}')
        worst = max(abs(v) for v in values)
        if worst > self.reject_limit_rad:
            return self._reject('rejected_commands',
                                f'rotor command {values} has |blade pitch| {worst:.3f} rad beyond the '
                                f'rejection limit {self.reject_limit_rad} rad')
        return self._accept_command(values, clip_inputs(self.params, values))

    def check_command(self, inputs):
        """Why ``inputs`` (4 blade-pitch angles, rad) would be rejected, or None; changes nothing.

        The node runs it on every command as it arrives, before any staleness or timing rule
        (docs/graph.md, "Inputs"), and counts a rejection with :meth:`reject`;
        :meth:`apply_command` applies the same rules.
        """
        try:
            values = tuple(float(x) for x in inputs)
        except (TypeError, ValueError):
            return f'rotor command {inputs!r} is not 4 numbers'
        if len(values) != 4 or not _finite(values):
            return f'non-finite rotor command {values}'
        worst = max(abs(v) for v in values)
        if worst > self.reject_limit_rad:
            return (f'rotor command {values} has |blade pitch| {worst:.3f} rad beyond the '
                    f'rejection limit {self.reject_limit_rad} rad')
        return None

    def check_disturbance(self, force_body_n, moment_body_nm, wind_ned_m_s, mass_kg=None,
                          inertia_diag=None):
        """Why this disturbance would be rejected, or None; changes nothing (:meth:`check_command`)."""
        f = tuple(float(x) for x in force_body_n)
        m = tuple(float(x) for x in moment_body_nm)
        w = tuple(float(x) for x in wind_ned_m_s)
        return self._disturbance_problem(f, m, w, mass_kg, inertia_diag)

    def reject(self, counter, reason):
        """Count a rejection found by :meth:`check_command` / :meth:`check_disturbance`
        (``counter``: 'rejected_commands' or 'rejected_disturbances'); returns ``reason``."""
        return self._reject(counter, reason)

    def _disturbance_problem(self, f, m, w, mass_kg, inertia_diag):
        if len(f) != 3 or len(m) != 3 or len(w) != 3 or not _finite(f + m + w):
            return f'non-finite disturbance force={f} moment={m} wind={w}'
        for name, vec, bound, unit in (('force', f, MAX_DISTURBANCE_FORCE_N, 'N'),
                                       ('moment', m, MAX_DISTURBANCE_MOMENT_NM, 'N m'),
                                       ('wind', w, MAX_WIND_M_S, 'm/s')):
            if max(abs(x) for x in vec) > bound:
                return (f'disturbance {name} {vec} {unit} beyond the physical bound '
                        f'{bound:g} {unit} per axis')
        if mass_kg is not None:
            mass_kg = float(mass_kg)
            inertia = tuple(float(x) for x in inertia_diag)
            if not (math.isfinite(mass_kg) and mass_kg > 0 and len(inertia) == 3 and _finite(inertia)
                    and min(inertia) > 0):
                return f'mass override {mass_kg!r} kg / inertia {inertia} must be finite and > 0'
            k = MASS_OVERRIDE_FACTOR
            nominal = (self.nominal_mass_kg,) + self.nominal_inertia_kg_m2
            for value, ref, what in zip((mass_kg,) + inertia, nominal,
                                        ('mass kg', 'Ixx kg m^2', 'Iyy kg m^2', 'Izz kg m^2')):
                if not (ref / k <= value <= ref * k):
                    return (f'mass override {what} = {value!r} outside [{ref / k:g}, '
                            f'{ref * k:g}] (1/{k:g}..{k:g} x the aircraft\'s {ref:g})')
        return None

    def _accept_command(self, values, clipped):
        """Hold a valid command (and its clipped form, so _clipped_inputs need not redo it)."""
        if clipped != values:
            self.counters['saturated_commands'] += 1
        self.counters['commands'] += 1
        self.inputs = values
        self._clip_of, self._clipped = values, clipped
        return None

    def _clipped_inputs(self):
        """clip_inputs(params, self.inputs), computed once per held command."""
        if self.inputs is not self._clip_of:
            self._clip_of, self._clipped = self.inputs, clip_inputs(self.params, self.inputs)
        return self._clipped

    def apply_disturbance(self, force_body_n, moment_body_nm, wind_ned_m_s,
                          mass_kg=None, inertia_diag=None):
        """Take a disturbance (held from the next step on). Returns None, or the rejection reason."""
        last = self._last_disturbance
        if (last is not None and force_body_n is last[0] and moment_body_nm is last[1]
                and wind_ned_m_s is last[2] and mass_kg is last[3] and inertia_diag is last[4]
                and (mass_kg is None or self.plant.mass_kg == mass_kg)):
            # the very objects (tuples, immutable) accepted last time: accepted again, no change
            self.counters['disturbances'] += 1
            return None
        self._last_disturbance = None
        f = tuple(float(x) for x in force_body_n)
        m = tuple(float(x) for x in moment_body_nm)
        w = tuple(float(x) for x in wind_ned_m_s)
        problem = self._disturbance_problem(f, m, w, mass_kg, inertia_diag)
        if problem:
            return self._reject('rejected_disturbances', problem)
        if mass_kg is not None:
            mass_kg = float(mass_kg)
            inertia = tuple(float(x) for x in inertia_diag)
            if (float(mass_kg), inertia) != (self.plant.mass_kg, tuple(self.plant.inertia_diag_kg_m2)):
                self.plant.set_mass_properties(float(mass_kg), inertia)
        self.force_body_n, self.moment_body_nm, self.wind_ned_m_s = f, m, w
        self.counters['disturbances'] += 1
        if (type(force_body_n) is tuple and type(moment_body_nm) is tuple
                and type(wind_ned_m_s) is tuple and (mass_kg is None or type(inertia_diag) is tuple)):
            self._last_disturbance = (force_body_n, moment_body_nm, wind_ned_m_s,
                                      mass_kg, inertia_diag)
        return None

    def _reject(self, counter, reason):
        self.counters[counter] += 1
        self.last_reject_reason = reason
        return reason

    # ------------------------------------------------------------------ stepping
    def advance(self, before_substep=None):
        """Integrate one state period with the held command and disturbance; step += 1.

        Parameters
        ----------
        before_substep : callable, optional
            ``before_substep(i)`` runs before physics sub-step ``i`` (0 .. substeps-1) and may
            change the held command (``apply_command``). Realtime mode uses it to apply a command
            at the first sub-step after it arrived, as an actuator update would; lockstep passes
            nothing (the command is fixed for the whole period).

        Raises
        ------
        SimulationDiverged
            If the new state is outside the sanity envelope (the plant keeps the last good state).
        """
        plant = self.plant
        before = plant.state        # the plant replaces its state list at a step, never edits it
        before_time = plant.time_s
        h = self.dt_s
        layer = self.layer
        if layer is not None:
            new, applied = self._advance_layer(layer, h, before_substep)
        elif before_substep is None:
            applied = self._clipped_inputs()
            new = plant.advance(h, applied, self.wind_ned_m_s, self.force_body_n,
                                self.moment_body_nm, n_substeps=self.substeps)
        else:
            for i in range(self.substeps):
                before_substep(i)
                applied = self._clipped_inputs()
                new = plant.advance(h / self.substeps, applied, self.wind_ned_m_s,
                                    self.force_body_n, self.moment_body_nm, n_substeps=1)
        # the kernel's flag clears a state well inside the default envelope; else the full check
        reason = None if plant.inside_envelope else check_envelope(new)
        if reason is not None:
            last_good = plant_outputs(before, self.plant.mass_kg, self.plant.inertia_diag_kg_m2)
            self.plant.set_state(before, before_time)
            raise SimulationDiverged(self.step + 1, reason, self.step, last_good)
        g = self.ground_height_m
        if g is not None and not skid_clearance_m(new, g, self.params.skid_height_m) > 0.0:
            out = plant_outputs(new, self.plant.mass_kg, self.plant.inertia_diag_kg_m2)
            crash = ground_contact(new, out['velocity_ned_m_s'],
                                   (self.step + 1) * self.step_ns * 1e-9, g,
                                   self.params.skid_height_m)
            last_good = plant_outputs(before, self.plant.mass_kg, self.plant.inertia_diag_kg_m2)
            self.plant.set_state(before, before_time)
            raise SimulationCrashed(self.step + 1, crash, self.step, last_good)
        self.applied_inputs = applied
        self.step += 1
        if layer is not None:
            self._sense()
        else:
            self._truth_acceleration()
        return new

    def _advance_layer(self, layer, h, before_substep):
        """One state period through the aircraft layer (delay line, servos at each sub-step)."""
        n = self.substeps
        hs = h / n
        demand = layer.begin_period(self.inputs) if before_substep is None else None
        args = (self.wind_ned_m_s, self.force_body_n, self.moment_body_nm)
        if layer.servos is None and before_substep is None:
            applied = clip_inputs(self.params, demand)
            return self.plant.advance(h, applied, *args, n_substeps=n), applied
        if before_substep is None:
            # lockstep: the demand is fixed for the period and the servos do not depend on the
            # plant, so their n positions come first and the plant integrates the n sub-steps in
            # one kernel call (the same numbers as n advance() calls of one sub-step each)
            positions = [layer.actuate(demand) for _ in range(n)]
            return self.plant.advance_sequence(h, positions, *args), positions[-1]
        for i in range(n):
            before_substep(i)
            demand = self.inputs
            applied = layer.actuate(demand)
            new = self.plant.advance(hs, applied, *args, n_substeps=1)
        return new, applied

    def _derivative_now(self):
        """The plant's state and its derivative with the inputs and disturbance in force over
        the step that produced it (what the accelerometer sees, Simulator._sense)."""
        state = self.plant.state
        return state, self.plant.derivative(state, self.applied_inputs, self.wind_ned_m_s,
                                            self.force_body_n, self.moment_body_nm)

    def _set_acceleration(self, state, deriv):
        """HeliState.acceleration_ground of the truth: the derivative of the ground velocity at
        the published state (plant.kernel.ground_acceleration_kernel), m/s^2."""
        a = np.empty(3)
        ground_acceleration_kernel(np.array(state, dtype=np.float64),
                                   np.array(deriv, dtype=np.float64), a)
        self.accel_ned_m_s2 = tuple(a.tolist())

    def _truth_acceleration(self):
        self._set_acceleration(*self._derivative_now())

    def _sense(self):
        state, deriv = self._derivative_now()
        self._set_acceleration(state, deriv)
        out = self.plant.outputs()
        self.layer.sense(self.step, state, deriv, out)

    def estimate(self):
        """What the flight computer knows at the current step (what the controllers read).

        The same keys as :meth:`outputs`. Ideal profile: :meth:`outputs` itself (the truth).
        Otherwise the estimator's position, velocities, attitude, rates and ground acceleration
        (``accel_ned_m_s2``: R·f_b + g − b̂, FlightEstimator.update); the quantities a
        flight computer does not estimate (flapping, mass, inertia, the servos' positions) are
        NaN.
        """
        if self.layer is None or self.layer.estimate is None:
            return self.outputs()
        e = self.layer.estimate
        return {'position_ned_m': e['position_ned_m'], 'velocity_body_m_s': e['velocity_body_m_s'],
                'velocity_ned_m_s': e['velocity_ned_m_s'], 'euler_rad': e['euler_rad'],
                'accel_ned_m_s2': e['accel_ned_m_s2'],
                'body_rates_rad_s': e['body_rates_rad_s'], 'flapping_rad': (math.nan, math.nan),
                'mass_kg': math.nan, 'inertia_diag_kg_m2': NAN3, 'step': self.step,
                'stamp_ns': self.time_ns, 'applied_inputs': (math.nan,) * 4}

    def outputs(self):
        """Message quantities of the current state (``plant_outputs`` + step, stamp, applied inputs
        and ``accel_ned_m_s2``, the ground acceleration: the derivative of the ground velocity at
        this state with the inputs and disturbance of the step that produced it, m/s^2)."""
        out = self.plant.outputs()
        out['step'] = self.step
        out['stamp_ns'] = self.time_ns
        out['applied_inputs'] = self.applied_inputs
        out['accel_ned_m_s2'] = self.accel_ned_m_s2
        return out
