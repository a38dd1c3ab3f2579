"""In-process closed-loop runner: the lockstep graph of docs/graph.md in one Python loop.

No rclpy, no DDS. Step k (exactly the graph's order):

1. ``outputs = sim.outputs()`` (state k, the truth, as the HeliState message carries it: float64
   fields) and ``estimate = sim.estimate()`` (what the controllers read, /heli/state_estimate;
   the truth itself on the ideal profile);
2. reference = ``trajectory_pkg.reference.reference_at(trajectory, t_k)`` at
   t_k = ``sim.time_ns * 1e-9`` (the function the trajectory node uses: one code path);
3. disturbance = ``schedule.sample(t_k)`` -> ``sim.apply_disturbance`` (values as float, as the
   Disturbance message carries them);
4. setpoint = ``PositionLoop.answer(k, estimate, reference)``;
5. command = ``AttitudeLoop.answer(k, estimate, setpoint)``; ``sim.apply_command(command)``;
6. ``sim.advance()``.

The loops are :mod:`feso_smc_controller_pkg.loops`, the same code the controller nodes run.
"""

import gc
import hashlib
import itertools
import json
import math
import os
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from feso_smc_controller_pkg.core.gains import BOUND_TYPES, BUILTIN_TYPES
from feso_smc_controller_pkg.loops import gain_path, loop_configs, loops_from_configs
from trajectory_pkg.reference import reference_at, reference_rows

from ..analysis.activity import activity_limits, command_activity
from ..analysis.tracking import tracking_errors, window_stats
from ..aircraft.profile import Profile
from ..common import layout as LY
from ..common.layout import TEL_FIELDS
from ..common.memo import ValueMemo
from ..plant import check_envelope
from ..plant.kernel import N_INPUTS as PK_N_INPUTS
from ..plant.ground import skid_clearance_m
from ..world.scenario import Scenario, load_scenario
from ..sim.assembly import assemble
from ..sim.simulator import (MAX_DISTURBANCE_FORCE_N, MAX_DISTURBANCE_MOMENT_NM, MAX_WIND_M_S,
                             SimulationCrashed, SimulationDiverged, Simulator)

__all__ = ['RunResult', 'run_scenario', 'DEFAULT_RATES', 'TEL_FIELDS']

LOOPS = ('auto', 'compiled', 'python')
DEFAULT_RATES = {'state_rate_hz': 200.0, 'physics_rate_hz': 1000.0, 'attitude_rate_hz': 200.0,
                 'position_rate_hz': 100.0}
_STATE_KEYS = ('position_ned_m', 'velocity_ned_m_s', 'velocity_body_m_s', 'euler_rad',
               'body_rates_rad_s', 'accel_ned_m_s2')


@dataclass
class RunResult:
    """Everything one run produced.

    Attributes
    ----------
    scenario : str
    controller_type : str
    gains : str
        Gain file used.
    t_s : ndarray (N,)
        State stamps (s), t_k = k / state_rate_hz.
    position_ned_m, velocity_ned_m_s, euler_rad, body_rates_rad_s : ndarray (N, 3)
    reference_position_ned_m : ndarray (N, 3)
        NaN in attitude mode.
    reference_attitude_rad : ndarray (N, 3)
        Attitude reference (attitude mode) or (NaN, NaN, yaw ref).
    setpoint : ndarray (N, 4)
        roll, pitch, yaw (rad), collective (rad) of step k's setpoint.
    command : ndarray (N, 4)
        collective, lon, lat, tail (rad) answering step k.
    telemetry : dict
        channel name -> ndarray (N, len(TEL_FIELDS)).
    metrics : dict
        window -> error -> axis -> {max_abs, rms, ptp, drift}: the one metrics engine's
        :func:`heli_sim_pkg.analysis.tracking.window_stats` of
        :func:`~heli_sim_pkg.analysis.tracking.tracking_errors` (a bag of the run gives the same,
        :func:`~heli_sim_pkg.analysis.metrics.bag_tracking_stats`).
    wall_time_s, real_time_factor : float
        Wall time of the closed loop (s) and simulated s per wall s.
    cpu_time_s : float
        CPU time of this process over the same loop (``time.process_time``), s: on a shared
        machine ``simulated s / cpu_time_s`` is the figure one dedicated core would give. A plain
        attribute, not a dataclass field (a timing: results compared field by field stay equal).
    diverged : str or None
        Reason if the sim left its envelope (the arrays stop at the last good step).
    crashed : dict or None
        The ground contact that ended the run (:func:`heli_sim_pkg.plant.ground.ground_contact`:
        ``t_s``, ``impact_speed_m_s``, ``descent_rate_m_s``, ``roll_deg``, ``pitch_deg``, ...;
        the arrays stop at the last step above the ground); None if it did not touch it.
    fault_counts : dict
    sim_counters : dict
    profile : str
        The aircraft profile's name.
    estimate : dict
        ``position_ned_m``, ``velocity_ned_m_s``, ``euler_rad``, ``body_rates_rad_s`` of the
        estimate the controllers read (ndarray (N, 3) each; equal to the truth on the ideal
        profile).
    command_activity : dict
        Effort of the commands (:func:`heli_sim_pkg.analysis.activity.command_activity`).
    """

    scenario: str
    controller_type: str
    gains: str
    t_s: np.ndarray
    position_ned_m: np.ndarray
    velocity_ned_m_s: np.ndarray
    euler_rad: np.ndarray
    body_rates_rad_s: np.ndarray
    reference_position_ned_m: np.ndarray
    reference_attitude_rad: np.ndarray
    setpoint: np.ndarray
    command: np.ndarray
    telemetry: dict
    metrics: dict = field(default_factory=dict)
    wall_time_s: float = 0.0
    real_time_factor: float = 0.0
    diverged: str = None
    fault_counts: dict = field(default_factory=dict)
    sim_counters: dict = field(default_factory=dict)
    profile: str = 'ideal'
    estimate: dict = field(default_factory=dict)
    command_activity: dict = field(default_factory=dict)
    loop: str = 'python'
    crashed: dict = None
    cpu_time_s = 0.0            # not a field (no annotation): set by run_scenario


def _message_floats(out):
    """The _STATE_KEYS vectors of ``out`` as tuples of Python floats (in that key order)."""
    p, vn, vb, e, w, a = (out['position_ned_m'], out['velocity_ned_m_s'], out['velocity_body_m_s'],
                          out['euler_rad'], out['body_rates_rad_s'], out['accel_ned_m_s2'])
    return {'position_ned_m': (float(p[0]), float(p[1]), float(p[2])),
            'velocity_ned_m_s': (float(vn[0]), float(vn[1]), float(vn[2])),
            'velocity_body_m_s': (float(vb[0]), float(vb[1]), float(vb[2])),
            'euler_rad': (float(e[0]), float(e[1]), float(e[2])),
            'body_rates_rad_s': (float(w[0]), float(w[1]), float(w[2])),
            'accel_ned_m_s2': (float(a[0]), float(a[1]), float(a[2]))}


def _rows_array(rows, width):
    """(len(rows), width) float array of equal-length rows (np.fromiter: ~10x faster than
    np.array on a list of tuples, the same values)."""
    return np.fromiter(itertools.chain.from_iterable(rows), dtype=float,
                       count=len(rows) * width).reshape(-1, width)


def _rates(scenario, overrides):
    r = dict(DEFAULT_RATES)
    for k in r:
        v = getattr(scenario.rates, k)
        if v is not None:
            r[k] = float(v)
    # lockstep: a loop cannot run faster than the state it answers. A scenario that asks for
    # a faster attitude loop without setting the state rate gets the state rate raised to it.
    if scenario.rates.state_rate_hz is None and r['attitude_rate_hz'] > r['state_rate_hz']:
        r['state_rate_hz'] = r['attitude_rate_hz']
    if overrides:
        for k, v in overrides.items():
            if k not in r:
                raise ValueError(f'rates: unknown rate {k!r} (known {sorted(r)})')
            r[k] = float(v)
    return r


def resolve_rates(scenario, overrides=None):
    """The rates of a run (Hz): defaults, then the scenario's ``rates``, then ``overrides``.

    Shared with the graph (``heli_sim_pkg.run.experiment``), so both run at the same rates.
    """
    return _rates(scenario, overrides)


def run_scenario(scenario, controller_type, recorder=None, gains=None, duration_s=None,
                 rates=None, params=None, plant_overrides=None, profile=None, seed=None,
                 loop=None):
    """Run a scenario closed loop in process.

    Parameters
    ----------
    scenario : Scenario or str
        A loaded scenario, or a name/path for :func:`heli_sim_pkg.world.scenario.load_scenario`.
    controller_type : str
        One of ``feso_smc_controller_pkg.core.gains.CONTROLLER_TYPES``.
    recorder : callable, optional
        ``recorder(step, outputs, reference, disturbance, setpoint, att_telem, pos_telem,
        command, estimate, layer)`` every step (outputs = ``Simulator.outputs()``, the truth;
        estimate = ``Simulator.estimate()``; layer = ``Simulator.layer``, the aircraft layer
        with the step's sensor samples, None on the ideal profile; reference = the dict given to the position loop,
        disturbance = the DisturbanceSample, command = RotorCommand).
    gains : str, optional
        Gain file path or set name (default: the scenario's ``gains``, e.g. ``table5``).
    duration_s : float, optional
        Shorter run (default: the scenario's).
    rates : dict, optional
        Overrides of state/physics/attitude/position rates (Hz).
    params : HeliParams, optional
        Plant parameters (default: the scenario's aircraft file, or the shipped one).
    plant_overrides : dict, optional
        ``params.replace(**plant_overrides)`` after the scenario's overrides.
    profile : str or Profile, optional
        Aircraft profile (default: the scenario's ``plant.profile``).
    seed : int, optional
        Sensor-noise seed (default: the scenario's ``seed``).
    loop : {'auto', 'compiled', 'python'}, optional
        Which implementation of the lockstep loop runs (``RunResult.loop`` says which did):
        ``compiled`` (:mod:`heli_sim_pkg.run.closed_loop`, the whole run in one numba call; a
        ValueError says why when it cannot serve the run), ``python`` (the loop below, the
        graph's code path step by step), ``auto`` (compiled where it can, else Python: a
        recorder callback, a run that meets a bad input, or a run that touches the ground: the
        compiled loop has no ground, so such a run is flown again by the Python loop from the
        start, which stops at the contact; ``compiled`` raises for it). Both give the same numbers bit for
        bit (test_closed_loop_compiled.py). Default: ``$HELI_INPROCESS_LOOP``, else ``auto``.

    Returns
    -------
    RunResult
    """
    # A run allocates ~20 small containers per step into growing record lists and makes no
    # reference cycles: the cyclic garbage collector, which would rescan those lists every few
    # hundred allocations (30-40 % of a 60-s run measured), is paused for the run, then restored.
    gc_was_enabled = gc.isenabled()
    gc.disable()
    try:
        return _run_scenario(scenario, controller_type, recorder, gains, duration_s, rates,
                             params, plant_overrides, profile, seed,
                             loop or os.environ.get('HELI_INPROCESS_LOOP') or 'auto')
    finally:
        if gc_was_enabled:
            gc.enable()


def _setup(scenario, controller_type, gains, duration_s, rates, params, plant_overrides, profile,
           seed):
    """Everything a run needs before its first step (a fresh simulator and fresh loops)."""
    r = _rates(scenario, rates)
    sim, params, profile = assemble(
        scenario.plant.aircraft if params is None else params,
        profile if isinstance(profile, Profile) else (profile or scenario.plant.profile),
        r['state_rate_hz'], r['physics_rate_hz'], scenario.initial_state.position_ned,
        scenario.initial_state.yaw_rad,
        flapping_time_constant_s=scenario.plant.flapping_time_constant_s,
        plant_overrides=plant_overrides, seed=scenario.seed if seed is None else int(seed),
        ground_height_m=scenario.ground.height_or_none)
    gains = gains or scenario.gains
    pos_loop, att_loop = loops_from_configs(*_loop_configs(gains, controller_type),
                                            controller_type, r['state_rate_hz'],
                                            r['attitude_rate_hz'], r['position_rate_hz'])
    dur = scenario.duration_s if duration_s is None else min(float(duration_s), scenario.duration_s)
    return _Run(r, params, profile, gains, pos_loop, att_loop, sim, scenario.make_trajectory(),
                scenario.make_disturbance_schedule(), scenario.mode == 'attitude', dur,
                int(round(dur * r['state_rate_hz'])) + 1, _table_keys(scenario))


def _loop_configs(gains, controller_type):
    """loops.loop_configs, kept per gain-file content (real path and SHA-1 of the bytes: a
    tuner rewriting a file within one mtime tick still gets its new gains); the configs are
    frozen, and each run builds its own fresh loops from them."""
    path = gain_path(gains, controller_type)
    try:
        with open(path, 'rb') as fh:
            digest = hashlib.sha1(fh.read()).digest()
    except OSError:
        return loop_configs(gains, controller_type)      # its error names the file
    return _CONFIGS.get((os.path.realpath(path), digest, controller_type),
                        lambda: loop_configs(path, controller_type))


_CONFIGS = ValueMemo(max_bytes=256 * 64)     # ~256 entries (64 bytes counted per value)


def _table_keys(scenario):
    """(reference key, disturbance key): every input of make_trajectory and of
    make_disturbance_schedule, by value (JSON of the sections; floats written exactly)."""
    def js(obj):        # the sections are read-only mappings and tuples
        return json.dumps(obj, sort_keys=True,
                          default=lambda o: dict(o) if isinstance(o, Mapping) else repr(o))
    ini = scenario.initial_state
    return ((js(scenario.trajectory), tuple(ini.position_ned), ini.yaw_deg),
            (js(scenario.disturbances), scenario.seed, scenario.duration_s))


class _Run(NamedTuple):
    rates: dict
    params: object
    profile: object
    gains: object
    pos_loop: object
    att_loop: object
    sim: Simulator
    traj: object
    sched: object
    attitude_mode: bool
    dur: float
    N: int              # states recorded: steps 0 .. N - 1
    keys: tuple         # (reference, disturbance): what the per-step tables depend on


class _Records(NamedTuple):
    """What a loop recorded: k_done steps of t, truth S (12), estimate E (12, None = truth),
    reference R (6), setpoint + command C (8), telemetry name -> (k_done, 10)."""
    t: np.ndarray
    S: np.ndarray
    E: object
    R: np.ndarray
    C: np.ndarray
    tel: dict
    k_done: int
    diverged: object
    wall_s: float
    cpu_s: float
    loop: str
    crashed: object = None


def _run_scenario(scenario, controller_type, recorder, gains, duration_s, rates, params,
                  plant_overrides, profile, seed, loop):
    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    if loop not in LOOPS:
        raise ValueError(f'loop: must be one of {LOOPS}, got {loop!r}')
    args = (scenario, controller_type, gains, duration_s, rates, params, plant_overrides, profile,
            seed)
    run = _setup(*args)
    rec = None
    if loop != 'python':
        why = _compiled_unsupported(run, recorder)
        if why is None:
            rec = _compiled_loop(run)
            if rec is None:
                why = 'the run met a case the compiled loop leaves to Python (a bad input)'
                run = _setup(*args)          # from the start: the loops' state has moved on
            elif _touches_ground(run, rec):
                # the compiled loop has no ground: it flew on through it. The Python loop, run
                # from the start, stops at the contact (runs are deterministic: the same steps
                # up to it); a crash is a failure, rare, so its run pays the slower loop
                rec = None
                why = 'the run touched the ground (the compiled loop leaves crashes to Python)'
                run = _setup(*args)
        if why is not None and loop == 'compiled':
            raise ValueError(f'loop: compiled loop not usable for this run: {why}')
    if rec is None:
        rec = _python_loop(run, scenario, recorder)
    return _result(run, rec, scenario, controller_type, duration_s)


def _compiled_unsupported(run, recorder):
    """Why the compiled loop cannot run this one (None: it can)."""
    if recorder is not None:
        return 'a recorder callback is given (it is called with the Python objects of each step)'
    if run.pos_loop.controller_type not in BUILTIN_TYPES:
        return (f'{run.pos_loop.controller_type!r} is a plugin type (the compiled loop has the '
                'built-in laws only; docs/plugins.md)')
    if run.pos_loop.core is None and not run.attitude_mode:
        return 'a trajectory reference with an attitude-only gain set'
    return None


def _disturbance_key(d):
    """A DisturbanceSample as a comparable key of Python floats (the Disturbance message's
    fields); :func:`_sim_disturbance` turns it into the simulator's arguments."""
    # tolist(): Python floats, compared by value as the array elements would be
    d_key = (tuple(d.force_body_n.tolist()), tuple(d.moment_body_nm.tolist()),
             tuple(d.wind_ned_m_s.tolist()), d.mass_override_kg,
             None if d.inertia_override_kg_m2 is None else tuple(d.inertia_override_kg_m2))
    return d_key


def _python_loop(run, scenario, recorder):
    """The lockstep loop in Python (the module docstring's steps, the graph's code path)."""
    r, sim, traj, sched, attitude_mode, N = (run.rates, run.sim, run.traj, run.sched,
                                             run.attitude_mode, run.N)
    pos_loop, att_loop = run.pos_loop, run.att_loop
    sensing = sim.layer is not None
    rec_t, rec_s, rec_r, rec_c, rec_e = [], [], [], [], []
    tel_rows = {}
    nan3 = (math.nan, math.nan, math.nan)
    diverged = crashed = None
    # Disturbance: the schedule is piecewise constant; the message-field conversion (floats) is
    # redone only when the sample changes (same values handed to the sim either way).
    last_d_key = None
    d_args = d_kw = None
    wall0 = time.perf_counter()
    cpu0 = time.process_time()
    k_done = 0
    pos_answer, att_answer = pos_loop.answer, att_loop.answer
    for k in range(N):
        out = sim.outputs()
        tk = sim.time_ns * 1e-9
        # float64 message fields (plant_outputs gives tuples of Python floats; the conversion
        # keeps a numpy-typed output from ever slipping through)
        truth = _message_floats(out)
        if sensing:
            est = sim.estimate()
            state = _message_floats(est)
        else:
            est, state = out, truth
        ref = reference_at(traj, tk)
        d = sched.sample(tk)
        d_key = _disturbance_key(d)
        if d_key != last_d_key:
            last_d_key = d_key
            d_args, d_kw = _sim_disturbance(d_key)
        sim.apply_disturbance(*d_args, **d_kw)
        sp, pos_tel, _ = pos_answer(k, state, ref)
        cmd, att_tel, _ = att_answer(k, state, sp)
        sim.apply_command((cmd.collective_rad, cmd.lon_cyclic_rad, cmd.lat_cyclic_rad,
                           cmd.tail_collective_rad))
        if recorder is not None:
            recorder(k, out, ref, d, sp, att_tel, pos_tel, cmd, est, sim.layer)
        # record step k (plain lists: numpy row assignment per step is the slower path)
        rec_t.append(tk)
        rec_s.append(truth['position_ned_m'] + truth['velocity_ned_m_s'] + truth['euler_rad']
                     + truth['body_rates_rad_s'])
        if sensing:
            rec_e.append(state['position_ned_m'] + state['velocity_ned_m_s'] + state['euler_rad']
                         + state['body_rates_rad_s'])
        rec_r.append(nan3 + ref['attitude_rad'] if attitude_mode
                     else ref['position_ned'] + (math.nan, math.nan, ref['yaw_rad']))
        rec_c.append((sp.roll, sp.pitch, sp.yaw, sp.collective_rad, cmd.collective_rad,
                      cmd.lon_cyclic_rad, cmd.lat_cyclic_rad, cmd.tail_collective_rad))
        for ch in att_tel:
            rows = tel_rows.get(ch.name)
            if rows is None:
                rows = tel_rows[ch.name] = [None] * N
            rows[k] = ch
        for ch in pos_tel:
            rows = tel_rows.get(ch.name)
            if rows is None:
                rows = tel_rows[ch.name] = [None] * N
            rows[k] = ch
        k_done = k + 1
        if k == N - 1:
            break
        try:
            sim.advance()
        except SimulationCrashed as exc:
            crashed = exc.crash
            break
        except SimulationDiverged as exc:
            diverged = f't = {(k + 1) / r["state_rate_hz"]:.3f} s: {exc.reason}'
            break
    wall = time.perf_counter() - wall0
    cpu = time.process_time() - cpu0
    S = _rows_array(rec_s, LY.N_STATE)
    E = _rows_array(rec_e, LY.N_STATE) if sensing else None
    R = _rows_array(rec_r, LY.N_REFERENCE)
    C = _rows_array(rec_c, LY.N_SETPOINT_COMMAND)
    nan_row = (math.nan,) * LY.N_TEL
    # loops.ChannelTelemetry = (name, *TEL_FIELDS, fault): fields 1..10 in TEL_FIELDS order
    tel = {n: _rows_array([nan_row if ch is None else ch[1:1 + LY.N_TEL] for ch in v[:k_done]],
                          LY.N_TEL)
           for n, v in tel_rows.items()}
    return _Records(np.array(rec_t, dtype=float), S, E, R, C, tel, k_done, diverged, wall, cpu,
                    'python', crashed)


def _sim_disturbance(d_key):
    """Simulator.apply_disturbance arguments (floats) of a disturbance key."""
    d_args = (tuple(float(x) for x in d_key[0]), tuple(float(x) for x in d_key[1]),
              tuple(float(x) for x in d_key[2]))
    d_kw = {}
    if d_key[3] is not None:
        d_kw = {'mass_kg': float(d_key[3]), 'inertia_diag': tuple(float(x) for x in d_key[4])}
    return d_args, d_kw


def _compiled_loop(run):
    """The lockstep loop as one compiled call (:mod:`heli_sim_pkg.run.closed_loop`); None when the
    run meets a case that loop leaves to Python (the caller then runs :func:`_python_loop`)."""
    from . import closed_loop as CL
    r, sim, traj, sched, N = run.rates, run.sim, run.traj, run.sched, run.N
    pos_loop, att_loop, attitude_mode = run.pos_loop, run.att_loop, run.attitude_mode
    wall0 = time.perf_counter()
    cpu0 = time.process_time()
    plant = sim.plant
    # reference and disturbance tables: the trajectory's and the schedule's numbers at every
    # step (reference_rows / sample_table: bit for bit those of reference_at / sample)
    t = np.arange(N, dtype=np.int64) * sim.step_ns * 1e-9
    # kept per scenario (a campaign's controllers share a draw, a study's trials its training
    # set): pure functions of the keys; copied out, so no run can change another's
    grid = (N, sim.step_ns)
    Rt, modes = _TABLES.get(('reference', run.keys[0], grid),
                            lambda: reference_rows(traj, t))
    if not np.all(modes == attitude_mode):
        return None
    Rt = Rt.copy()
    wind, force, moment, mass, inertia, D = _TABLES.get(
        ('disturbance', run.keys[1], grid), lambda: _disturbance_table(sched, t))
    D = D.copy()
    # a disturbance the simulator would reject: the Python loop (it counts and holds)
    if not (np.all(np.isfinite(D)) and np.abs(force).max() <= MAX_DISTURBANCE_FORCE_N
            and np.abs(moment).max() <= MAX_DISTURBANCE_MOMENT_NM
            and np.abs(wind).max() <= MAX_WIND_M_S):
        return None
    # mass properties: the simulator takes each new override (its checks, the plant's new
    # constants), in step order; kidx[k] = the constants in force over step k
    mass_key = ('mass', run.keys[1], grid, run.params, plant.mass_kg,
                tuple(plant.inertia_diag_kg_m2), plant.rotors_on)
    k0 = plant._k                   # the constants before any override (this run's own)
    masses = _TABLES.get(mass_key, lambda: _mass_table(sim, wind, force, moment, mass, inertia))
    if masses is None:
        return None
    kt, kidx, final = masses
    kt, kidx = [k0] + kt[1:], kidx.copy()
    if final is not None and (final[0], final[1]) != (plant.mass_kg,
                                                       tuple(plant.inertia_diag_kg_m2)):
        plant.set_mass_properties(*final)          # where the overrides leave the plant
    pc, ac = pos_loop.core, att_loop.core
    observer = pos_loop.controller_type not in BOUND_TYPES
    if pc is None:      # attitude-only gain set (attitude mode): position rows are not used
        position = CL.unused_position(pos_loop.decimation, pos_loop.dt_s,
                                      pos_loop.collective_trim_rad)
    else:
        position = CL.PositionIn(pc._P, pc._S, pc._C, pc._Q, pc._QS, pos_loop.decimation,
                                 pos_loop.dt_s, observer, pos_loop.collective_trim_rad)
    attitude = CL.AttitudeIn(ac._P, ac._S, ac._C, ac._A, ac._AS, att_loop.decimation,
                             att_loop.dt_s, att_loop.controller_type not in BOUND_TYPES)
    n_sub = sim.substeps
    vel0 = np.array(sim.outputs()['velocity_ned_m_s'], dtype=float)
    plant_in = CL.PlantIn(np.array(plant.state, dtype=float), np.zeros((n_sub, PK_N_INPUTS)),
                          np.array(kt), kidx, D, sim.dt_s / n_sub, n_sub, vel0,
                          np.array(sim._limits + (sim.reject_limit_rad,)))
    s = plant_in.s
    records = CL.new_records(N, fill=0.0)
    # the aircraft layer (docs/aircraft.md): its delay line and servos run compiled, from the
    # Python objects' own state; its sensors and estimator stay Python (AircraftLayer.sense
    # after every step, the graph's code), so a run with sensors is stepped one state at a time
    layer = sim.layer
    ly = CL.plant_alone(N)
    if layer is not None:
        DB, dstate, SV, SS = ly.DB, ly.dstate, ly.SV, ly.SS
        if layer._delay is not None:
            DB = np.array(layer._delay._buf, dtype=float).reshape(-1, 4)
            dstate[:] = (layer._delay.d_steps, layer._delay._i)
        if layer.servos is not None:
            bank = layer.servos
            for i, lo, hi, ideal, db, res, alpha, m in bank._chan:
                SV[i] = (lo, hi, 1.0 if ideal else 0.0, db, res, alpha, m)
            SS[0], SS[1], SS[2] = bank._pos, bank._target, [float(x) for x in bank._limited]
        ly = ly._replace(mode=1 if layer.servos is None else 2, DB=DB,
                         sensing=layer.imu is not None)
    sensing, E, A = ly.sensing, ly.E, ly.A
    X = CL.LoopInputs(N, attitude_mode, Rt, plant_in, ly, position, attitude, records)
    if sensing:
        est0 = sim.estimate()
        _state_row(E[0], est0)
        A[0] = est0['accel_ned_m_s2']
    else:
        A[0] = sim.accel_ned_m_s2
    k_end = 1 if sensing else N
    k, diverged = 0, None
    loop = CL.specialised(X)
    while True:
        k, status = loop(k, k_end, X)
        if status == CL.FALLBACK:
            return None
        if status == CL.FINISHED:
            break
        if status == CL.ENVELOPE:
            # the plant kernel's conservative flag: the full envelope check, as Simulator.advance
            reason = check_envelope(s.tolist())
            if reason is not None:
                diverged = f't = {k / r["state_rate_hz"]:.3f} s: {reason}'
                break
        if sensing:
            # Simulator._sense at the new state k: the truth's outputs and the plant derivative
            # (ly.ds, computed in the compiled step); then the estimate
            state = s.tolist()
            out = {'position_ned_m': (state[0], state[1], state[2]),
                   'velocity_ned_m_s': tuple(vel0.tolist()),
                   'euler_rad': (state[6], state[7], state[8]),
                   'body_rates_rad_s': (state[9], state[10], state[11])}
            est = layer.sense(k, state, tuple(ly.ds.tolist()), out)
            _state_row(E[k], est)
            A[k] = est['accel_ned_m_s2']
            k_end = k + 1
        elif status == CL.ENVELOPE:
            k_end = N
    k_done = k
    wall = time.perf_counter() - wall0
    cpu = time.process_time() - cpu0
    c = sim.counters
    counters = records.counters
    c['commands'], c['saturated_commands'] = int(counters[0]), int(counters[1])
    c['disturbances'] = k_done
    nan3 = np.full((k_done, 3), np.nan)
    if attitude_mode:
        R = np.hstack([nan3, Rt[:k_done, CL.RT_ATT:CL.RT_ATT + 3]])
    else:
        R = np.hstack([Rt[:k_done, CL.RT_POS:CL.RT_POS + 3], nan3[:, :2],
                       Rt[:k_done, CL.RT_YAW:CL.RT_YAW + 1]])
    tel = {n: records.Tatt[:k_done, i].copy() for i, n in enumerate(LY.ATT_CHANNELS)}
    if not attitude_mode:
        tel.update({n: records.Tpos[:k_done, i].copy() for i, n in enumerate(LY.POS_CHANNELS)})
    return _Records(t[:k_done], records.S[:k_done], E[:k_done] if sensing else None, R,
                    records.C[:k_done], tel, k_done, diverged, wall, cpu, 'compiled')


def _touches_ground(run, rec):
    """Whether a recorded state of ``rec`` has the skids at or below the ground (the test
    Simulator.advance makes on each new state, :func:`heli_sim_pkg.plant.ground.skid_clearance_m`).
    Candidates are found with numpy within a 1e-9 m margin and confirmed with the scalar test
    on the same floats, so the answer is the Simulator's."""
    g = run.sim.ground_height_m
    if g is None or rec.k_done == 0:
        return False
    S = rec.S
    skid = run.params.skid_height_m
    clear = -g - S[:, 2] - skid * np.cos(S[:, 6]) * np.cos(S[:, 7])
    for k in np.flatnonzero(clear <= 1e-9):
        row = S[k]
        state = (row[0], row[1], row[2], 0.0, 0.0, 0.0, row[6], row[7])
        if not skid_clearance_m(state, g, skid) > 0.0:
            return True
    return False


#: Tables kept between runs (heli_sim_pkg.common.memo.ValueMemo): reference, disturbance, mass rows.
_TABLES = ValueMemo(max_bytes=96 << 20)


def _disturbance_table(sched, t):
    """(wind, force, moment, mass, inertia, D) at the times ``t``: the schedule's sample_table and
    the plant kernel's input columns 4..12 (D)."""
    wind, force, moment, mass, inertia = sched.sample_table(t)
    return wind, force, moment, mass, inertia, np.hstack([wind, force, moment])


def _mass_table(sim, wind, force, moment, mass, inertia):
    """The plant constants in force over each step: (constants list, kidx, final (mass,
    inertia) or None); None when the simulator rejects an override (the Python loop counts it).

    The simulator takes each new override (its checks, the plant's new constants), in step
    order; kidx[k] = the index of the constants in force over step k."""
    plant = sim.plant
    kidx = np.zeros(len(mass), dtype=np.int64)
    kt = [plant._k]
    has = ~np.isnan(mass)
    new = np.flatnonzero(has & ~(np.r_[False, has[:-1]] & np.r_[True, mass[1:] == mass[:-1]]
                                 & np.r_[True, np.all(inertia[1:] == inertia[:-1], axis=1)]))
    final = None
    for k in new:
        if sim.apply_disturbance(tuple(force[k].tolist()), tuple(moment[k].tolist()),
                                 tuple(wind[k].tolist()), mass_kg=float(mass[k]),
                                 inertia_diag=tuple(inertia[k].tolist())) is not None:
            return None
        if plant._k is not kt[-1]:
            kt.append(plant._k)
        kidx[k:] = len(kt) - 1
        final = (plant.mass_kg, tuple(plant.inertia_diag_kg_m2))
    return kt, kidx, final


def _state_row(row, est):
    """The 12 values the controllers read, from an estimate/outputs dict, into a float64 row
    (the values _message_floats gives the Python loop)."""
    for name in LY.STATE_FIELDS:
        row[LY.state_block(name)] = est[name]


def _result(run, rec, scenario, controller_type, duration_s):
    """RunResult and metrics from a loop's records."""
    r, params, profile, dur, sim = run.rates, run.params, run.profile, run.dur, run.sim
    S, k_done, wall, attitude_mode = rec.S, rec.k_done, rec.wall_s, run.attitude_mode
    E = S if rec.E is None else rec.E
    R, C = rec.R, rec.C
    pos_loop, att_loop = run.pos_loop, run.att_loop
    blk = LY.state_block
    sp, cm = slice(LY.C_SETPOINT, LY.C_SETPOINT + 4), slice(LY.C_COMMAND, LY.C_COMMAND + 4)
    res = RunResult(scenario.name, controller_type, str(run.gains), rec.t,
                    S[:, blk('position_ned_m')], S[:, blk('velocity_ned_m_s')],
                    S[:, blk('euler_rad')], S[:, blk('body_rates_rad_s')],
                    R[:, LY.R_POS:LY.R_POS + 3], R[:, LY.R_ATT:LY.R_ATT + 3],
                    C[:, sp], C[:, cm], rec.tel, wall_time_s=wall,
                    real_time_factor=(k_done - 1) / r['state_rate_hz'] / wall if wall > 0 else 0.0,
                    diverged=rec.diverged,
                    fault_counts={'position': pos_loop.fault_count, 'attitude': att_loop.fault_count},
                    sim_counters=dict(sim.counters), profile=profile.name,
                    estimate={name: E[:, blk(name)] for name in LY.STATE_FIELDS},
                    loop=rec.loop, crashed=rec.crashed)
    errors = tracking_errors(res.euler_rad, res.setpoint[:, :3],
                             None if attitude_mode else res.position_ned_m,
                             None if attitude_mode else res.reference_position_ned_m,
                             estimate_euler_rad=res.estimate['euler_rad'])
    windows = {k: (float(a), float(b)) for k, (a, b) in scenario.windows.items()}
    if duration_s is not None:
        windows = {k: (a, min(b, dur + 1e-9)) for k, (a, b) in windows.items() if a < dur}
    res.cpu_time_s = rec.cpu_s
    res.metrics = window_stats(res.t_s, errors, windows)
    lower, upper, rate, source = activity_limits(params, profile, with_source=True)
    res.command_activity = command_activity(res.t_s, res.command, lower, upper, rate, windows,
                                            rate_limit_source=source)
    return res
