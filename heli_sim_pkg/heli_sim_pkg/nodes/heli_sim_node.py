"""Node ``heli_sim``: the 6-DOF helicopter, stepped in lockstep with the controllers or in real time.

A thin shell around :class:`heli_sim_pkg.sim.simulator.Simulator` (docs/graph.md for the protocol):
it turns parameters into a Simulator, RotorCommand/Disturbance messages into its intake calls, and
its outputs into HeliState, Odometry and Clock messages.
"""
import json
import math
import os
import socket
import time

import heli_graph as graph
import rclpy
import yaml
from heli_graph import convert as messages
from interfaces_pkg.msg import Disturbance, GnssFix, HeliState, RotorCommand
from nav_msgs.msg import Odometry
from rclpy.node import Node
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import Imu
from std_msgs.msg import String

from . import ros_outputs
from ..aircraft.profile import load_profile
from ..plant import DEFAULT_PARAMS_PATH, load_params
from ..sim.assembly import assemble
from ..sim.simulator import SimulationCrashed, SimulationDiverged

MODES = ('lockstep', 'realtime')
NAME_WAIT_S = 5.0
"""How long a refusal waits for the other simulator's node name to be discovered, s."""
MAX_DURATION_S = 86400.0   # one day of sim time (17 M states at 200 Hz): beyond, a unit mistake
# Lockstep startup handshake: state 0 is sent again after this long without its answers, so an
# input matched a moment late (volatile readers get no history) cannot stall or change a run.
STARTUP_RESEND_S = 3.0
# Realtime start: state 0 is sent again this often until the first valid command came (the clock
# waits; a resend is a few small messages, and the chain needs about three to close).
REALTIME_RESEND_S = 0.05
# After the startup gate opens: keep spinning this long (discovery of another simulator on the
# domain, and the last reader/writer pairings) before state 0.
STARTUP_SETTLE_S = 0.5
# Fast DDS participants announce themselves every 3 s (the default announcement period); one
# that existed before this node (a recorder or logger started first, another simulator) may be
# discovered only then. State 0 waits until this node has existed that long, so every reader
# (also a volatile one, like /clock's) is matched, and another simulator is seen for sure.
DISCOVERY_PERIOD_S = 3.0
# Realtime watchdog default (command_timeout_s < 0): 25 ms (five periods of the default 200 Hz
# attitude loop; at least two state periods) without a new valid command counts a step missed
# and holds the last command; after max_consecutive_missed such steps in a row the trim is held
# and the run ends (docs/graph.md, "Watchdog").
REALTIME_COMMAND_TIMEOUT_S = 0.025
LOCKSTEP_COMMAND_TIMEOUT_S = 2.0
# A realtime simulator started alone (no reader asked for: min_*_subscribers all 0) starts
# stepping after ALONE_SETTLE_S instead of waiting out DISCOVERY_PERIOD_S, so `ros2 topic echo`
# sees states within 2 s; another simulator it discovers in its first YOUNG_CHECK_S stops it.
YOUNG_CHECK_S = DISCOVERY_PERIOD_S + 1.0
ALONE_SETTLE_S = 0.1


SLOW_PUBLISH_MS = 2.0
"""Realtime: a step whose publishes took longer than this (wall) is counted in ``slow_publishes``
of the status (with ``publish_max_ms``): 40 % of the 5-ms period at 200 Hz."""

STALL_BOUND_FRACTION = 0.5
"""Realtime: the simulator's own loop more than this fraction of ``command_timeout_s`` (12.5 ms
at the default 25 ms, at least two state periods) behind its clock is a *simulator stall*
(docs/graph.md, "Simulator stalls"): the clock slips to now instead of flying the missed steps at
once on the last command, the stall is counted as the simulator's (``sim_stalls``,
``sim_stall_max_ms``, ``sim_slipped_s`` in the status), and command age is timed from the first
state sent after it. A smaller overrun is caught up as before (a few steps within the watchdog's
timeout)."""

TEST_STALL_ENV = 'HELI_TEST_SIM_STALL'
"""Test hook: ``AT_S:FOR_S`` (e.g. ``1.5:0.3``) makes a realtime simulator sleep ``FOR_S`` s once,
right after the first state it publishes at or after ``AT_S`` s of sim time: a stall of its own
loop on purpose (test_realtime_faults). Unset or empty: nothing."""


def test_stall(env=None):
    """(at_s, for_s) of :data:`TEST_STALL_ENV`, or None; a bad value is a ValueError naming it."""
    text = (os.environ if env is None else env).get(TEST_STALL_ENV, '').strip()
    if not text:
        return None
    try:
        at_s, for_s = (float(x) for x in text.split(':'))
    except ValueError:
        raise ValueError(f'{TEST_STALL_ENV}={text!r}: expected AT_S:FOR_S (sim seconds, then the '
                         'stall in wall seconds), e.g. 1.5:0.3') from None
    if not (math.isfinite(at_s) and math.isfinite(for_s) and at_s >= 0 and 0 < for_s <= 60):
        raise ValueError(f'{TEST_STALL_ENV}={text!r}: AT_S must be >= 0 and FOR_S in (0, 60] s')
    return at_s, for_s


FLUSH_TOTAL_S = 2.0
"""At exit, the wait for the readers' acknowledgements, all publishers together: a lagging
recorder gets the last messages; a reader that is gone (SIGKILL, or stopping at the same time,
as under ``ros2 launch``) costs at most this, inside launch's 5-s SIGINT timeout."""


def default_aircraft_file():
    """The installed aircraft YAML (share/heli_sim_pkg/config), else the source one."""
    try:
        from ament_index_python.packages import get_package_share_directory
        path = os.path.join(get_package_share_directory('heli_sim_pkg'), 'config', 'align_e1_plus.yaml')
        if os.path.exists(path):
            return path
    except Exception:
        pass
    return str(DEFAULT_PARAMS_PATH)


class HeliSimNode(Node):
    """See the module docstring and README (parameters, topics)."""

    def __init__(self):
        super().__init__('heli_sim')
        self.created_wall = time.monotonic()
        d = lambda name, default, text, **kw: graph.declare(self, name, default, text, **kw)  # noqa: E731
        self.mode = d('mode', 'lockstep', 'lockstep: wait for the command answering each state; '
                      'realtime: step on the wall clock.', read_only=True, choices=MODES)
        state_rate = d('state_rate_hz', 200.0, 'State publication (and lockstep step) rate, Hz.',
                       read_only=True, float_range=(1.0, 2000.0))
        physics_rate = d('physics_rate_hz', 1000.0, 'RK4 rate, Hz; a whole multiple of state_rate_hz.',
                         read_only=True, float_range=(1.0, 20000.0))
        aircraft = d('aircraft_file', '', 'Aircraft parameter YAML; empty = the installed '
                     'config/align_e1_plus.yaml.', read_only=True)
        tau = d('flapping_time_constant_s', -1.0, 'Override of the flapping time constant of the '
                'aircraft file and the profile, s; negative = keep theirs.', read_only=True,
                float_range=(-1.0, 1.0))
        profile_name = d('profile', 'ideal', 'Aircraft profile: ideal, realistic or the path of a '
                         'profile YAML (servos, delays, sensors, estimator; docs/aircraft.md).',
                         read_only=True)
        seed = d('seed', 0, 'Sensor-noise seed (the scenario\'s seed).', read_only=True,
                 int_range=(0, 2**31 - 1))
        position = d('initial_position_ned', [0.0, 0.0, -10.0], 'Initial position (trimmed hover), NED, m.',
                     read_only=True)
        yaw_deg = d('initial_yaw_deg', 0.0, 'Initial heading, deg.', read_only=True,
                    float_range=(-360.0, 360.0))
        ground_height = d('ground_height_m', 0.0, 'Ground plane height above z = 0, m (NED down = '
                          '-height); a state whose skids touch it ends the run as crashed.',
                          read_only=True, float_range=(-10000.0, 10000.0))
        ground_enabled = d('ground_enabled', True, 'False: no ground (the run may fly through it).',
                           read_only=True)
        self.duration_s = d('duration_s', 0.0, 'Stop after this much sim time, s; 0 = run until stopped.',
                            read_only=True, float_range=(0.0, MAX_DURATION_S))
        self.command_timeout_s = d('command_timeout_s', -1.0, 'Lockstep: how long to wait for the '
                                   'command answering a state before going on with the last one, s '
                                   f'(negative: {LOCKSTEP_COMMAND_TIMEOUT_S:g} s). Realtime: the '
                                   'watchdog; a step whose newest command is older than this is '
                                   'missed and the last command holds (negative: '
                                   f'{REALTIME_COMMAND_TIMEOUT_S * 1e3:g} ms, five periods of a 200 Hz '
                                   'attitude loop, at least two state periods). At least 0.001 s '
                                   'when given (settable, in effect at once).',
                                   float_range=(-1.0, 600.0))
        self.startup_timeout_s = d('startup_timeout_s', 60.0, 'How long to wait for the graph at '
                                   'startup (discovery) and, in lockstep, for the first answers, s '
                                   '(settable).', float_range=(0.1, 3600.0))
        self.wait_for_disturbance = d('wait_for_disturbance', False, 'Lockstep: also wait for the '
                                      'disturbance answering each state (set when a disturbance '
                                      'node runs, so its effect is deterministic).', read_only=True)
        self.min_state_subscribers = d('min_state_subscribers', 0, 'Startup gate: wait until '
                                       '/heli/state has this many subscribers.', read_only=True,
                                       int_range=(0, 100))
        reject = d('command_reject_rad', 0.6, 'Commands with any |blade pitch| beyond this are '
                   'rejected as corrupt, rad (valid ones beyond the physical limits are saturated).',
                   read_only=True, float_range=(0.01, 3.2))
        self.run_id = graph.check_run_id(d(
            'run_id', '', 'Run id carried in the header.frame_id of /heli/state and '
            '/heli/state_estimate ("ned;run=ID") and in /heli/run_info; commands and disturbances '
            'of another run id are ignored and counted (docs/graph.md, Isolation). Empty: untagged.',
            read_only=True))
        self.run_info_obj = graph.declare_json_object(
            self, 'run_info', None, 'JSON object describing the run (scenario, controller), '
            'published latched on /heli/run_info for the bag.')
        self.max_missed = d('max_consecutive_missed', 25, 'Lockstep: stop the run with an error after '
                            'this many steps in a row without a command (the controllers are gone). '
                            'Realtime: after this many missed steps the failsafe holds the trim '
                            'inputs (settable).', int_range=(1, 1_000_000))
        self.controller_wait_s = d('controller_wait_s', -1.0, 'Realtime: how long to wait for a '
                                   'publisher of /heli/rotor_cmd, then for its first command (state 0 '
                                   'held and sent again), before flying open loop on the trim inputs, '
                                   's; negative = startup_timeout_s, 0 = start at once (lockstep '
                                   'always waits).', read_only=True,
                                   float_range=(-1.0, 3600.0))
        self.status_period_s = d('status_period_s', 1.0, 'Wall-clock period of /heli/sim_status and '
                                 'of the progress log line, s.', float_range=(0.05, 3600.0))
        self.viewer_rate_hz = d('viewer_rate_hz', 0.0, f'Rate of {graph.TOPIC_ODOM} and /tf (for '
                                'the viewers: no node of the graph reads them) in sim time, Hz; 0 '
                                '= with every state. run_experiment.sh sets 50 in realtime '
                                '(docs/graph.md, "Realtime rates").', read_only=True,
                                float_range=(0.0, 2000.0))
        self.viewer_rate = graph.SimTimeRate(self.viewer_rate_hz)

        self._state_rate_hz = state_rate
        self.command_timeout_s = self.command_timeout_s     # negative: the mode's default
        if len(position) != 3 or not all(math.isfinite(x) for x in position):
            raise ValueError(f'parameter initial_position_ned = {list(position)} must be 3 finite numbers (m)')
        profile = load_profile(profile_name)
        aircraft_path = aircraft or default_aircraft_file()
        try:
            aircraft_params = load_params(aircraft_path)
        except yaml.YAMLError as exc:
            raise ValueError(f"parameter 'aircraft_file': {aircraft_path}: not valid YAML "
                             f"({str(exc).splitlines()[0]})") from None
        def build():   # the one assembly, shared with the in-process runner
            return assemble(
                aircraft_params, profile, state_rate, physics_rate, position, math.radians(yaw_deg),
                flapping_time_constant_s=tau if tau >= 0.0 else None, seed=seed,
                ground_height_m=ground_height if ground_enabled else None, reject_limit_rad=reject)
        try:
            self.sim, params, _ = build()
        except ValueError as exc:
            if 'below the ground' not in str(exc):
                raise
            raise ValueError(f'parameters initial_position_ned / ground_height_m: {exc}') from None
        if self.mode == 'realtime':
            # realtime steps each physics sub-step on its own (Simulator.advance(before_substep)):
            # the first such call loads that path of the compiled plant (5-9 ms measured in a
            # fresh process, 0.04 ms after), which published state 1 late and counted the
            # answer to state 1 late in nearly every run (issue 29). A throwaway simulator makes
            # that call here, before the clock starts; the run's own simulator is not touched
            build()[0].advance(lambda _i: None)
        self.min_estimate_subscribers = d('min_estimate_subscribers', 0, 'Startup gate: wait until '
                                          f'{graph.TOPIC_STATE_ESTIMATE} has this many subscribers '
                                          '(the controllers).', read_only=True, int_range=(0, 100))
        self.min_clock_subscribers = d('min_clock_subscribers', 0, 'Startup gate: wait until '
                                       f'{graph.TOPIC_CLOCK} is matched with this many subscribers '
                                       '(the recorder): /clock is volatile, so a reader matched '
                                       'after the start misses the first ticks.', read_only=True,
                                       int_range=(0, 100))
        self.get_logger().info(
            f'{self.mode} at {state_rate:g} Hz (physics {physics_rate:g} Hz), trim collective '
            f'{self.sim.trim_inputs[0]:.5f} rad, roll {math.degrees(self.sim.trim.state[6]):.3f} deg, '
            f'aircraft {aircraft or default_aircraft_file()}, profile {profile.name} '
            f'(flapping {params.tau_flap_s:g} s)')

        self.pub_state = graph.make_publisher(self, HeliState, graph.TOPIC_STATE)
        self.pub_estimate = graph.make_publisher(self, HeliState, graph.TOPIC_STATE_ESTIMATE)
        layer = self.sim.layer
        self.pub_imu = self.pub_gnss = None
        if layer is not None and layer.imu is not None:
            self.pub_imu = graph.make_publisher(self, Imu, graph.TOPIC_IMU)
            self.imu_sigma = layer.imu_white_sigma()
        if layer is not None and layer.gnss is not None:
            self.pub_gnss = graph.make_publisher(self, GnssFix, graph.TOPIC_GNSS)
        self.pub_odom = graph.make_publisher(self, Odometry, graph.TOPIC_ODOM)
        self.pub_clock = graph.make_publisher(self, ClockMsg, graph.TOPIC_CLOCK, graph.clock_qos())
        # latched: a late `ros2 topic echo --once` gets the current value, nothing older
        self.pub_status = graph.make_publisher(self, String, graph.TOPIC_SIM_STATUS, graph.latched_qos())
        self.pub_info = graph.make_publisher(self, String, graph.TOPIC_RUN_INFO, graph.latched_qos())
        self.ros_out = ros_outputs.SimRosOutputs(self)   # /tf, /tf_static, /diagnostics (issue 27)
        # volatile inputs: `ros2 topic pub` (default QoS) matches, so do the graph's publishers
        # realtime: best effort, newest only (heli_graph.input_qos); lockstep: reliable, every one
        # One input path (docs/graph.md, "Inputs"): every message is checked for its run id,
        # then its values, before any staleness or timing rule; each rejection is counted by
        # kind and logged. Realtime: every waiting sample is checked, the newest accepted used.
        self.runs = graph.RunFilter(self, self.run_id)
        if self.mode == 'lockstep':
            self.sub_cmd = graph.make_input(self, RotorCommand, graph.TOPIC_ROTOR_CMD,
                                            self._on_command, mode=self.mode)
            self.sub_dist = graph.make_input(self, Disturbance, graph.TOPIC_DISTURBANCE,
                                             self._on_disturbance, mode=self.mode)
        else:
            self.sub_cmd = graph.make_input(self, RotorCommand, graph.TOPIC_ROTOR_CMD,
                                            self._take_command, mode=self.mode, latest=True,
                                            accept=self._accept_command)
            self.sub_dist = graph.make_input(self, Disturbance, graph.TOPIC_DISTURBANCE,
                                             self._take_disturbance, mode=self.mode, latest=True,
                                             accept=self._accept_disturbance)
        self.frame_id = graph.tag_frame(messages.FRAME_NED, self.run_id)
        graph.settable(self, {'command_timeout_s': 'command_timeout_s',
                              'startup_timeout_s': 'startup_timeout_s',
                              'status_period_s': 'status_period_s',
                              'max_consecutive_missed': 'max_missed'},
                       check=self._check_setting)

        # lockstep answers not yet used, checked on intake: state_step -> the inputs (or the
        # disturbance's arguments), None for an answer that was rejected (the last valid holds)
        self.commands = {}
        self.disturbances = {}
        self.counters = {'missed_commands': 0, 'missed_disturbances': 0, 'late_commands': 0,
                         'stale_messages': 0, 'startup_resends': 0, 'other_state_publishers': 0,
                         'other_state_publishers_now': 0, 'sim_stalls': 0}
        self.other_sims = []      # other publishers of /heli/state present now (names), reported
        self.seen_publishers = {}  # every other /heli/state publisher ever seen: gid -> node name
        self.own_state_gid = None
        self.watchdog_note = None  # what the watchdog saw, for an error that ends the run later
        self.failsafe = None      # realtime watchdog: None, 'hold' or 'trim'
        self.last_command_wall = None
        # where a lockstep step's wall time goes: waiting for the graph's answers vs this node
        self.timing = {'wait_for_answers_s': 0.0, 'own_work_s': 0.0, 'startup_hold_s': 0.0,
                       # realtime: the wall time of each step's publishes (issue 23: a stopped or
                       # dead reader must not delay them; docs/recording.md, "Faults stay where
                       # they happen")
                       'publish_max_ms': 0.0, 'slow_publishes': 0,
                       # realtime: the simulator's own stalls (STALL_BOUND_FRACTION): the longest,
                       # and the wall time the clock slipped over them all (sim time behind wall)
                       'sim_stall_max_ms': 0.0, 'sim_slipped_s': 0.0,
                       'first_state_after_s': None}   # node creation -> state 0 sent, wall s
        self.got_command = False
        self.got_disturbance = False
        # realtime, while stepping: (arrival wall time, apply, value, step) of the inputs taken
        # during the current period, applied by its batch at the sub-steps after their arrival
        self.arrivals = None
        self.wall_start = None
        self.wall_end = None   # set when the stepping ends: the real-time factor excludes shutdown
        self.last_status_wall = 0.0
        self.refused = False
        self.alone = False
        self.younger_than = None   # another, older simulator found stepping (the alone check)
        self.created_unix_s = time.time()
        self.sim_id = f'{socket.gethostname()}:{os.getpid()}:{self.created_unix_s:.6f}'
        self.error = None
        self.crashed = None       # the ground contact record that ended the run, if any
        self.finished = False
        self.test_stall = test_stall() if self.mode == 'realtime' else None

    # ------------------------------------------------------------------ parameters
    def _command_timeout(self, value, state_rate_hz):
        """command_timeout_s as given, or (negative) the mode's default; 0 <= value < 0.001 refused."""
        if value < 0:
            return (LOCKSTEP_COMMAND_TIMEOUT_S if self.mode == 'lockstep'
                    else max(REALTIME_COMMAND_TIMEOUT_S, 2.0 / state_rate_hz))
        if value < 0.001:
            raise graph.ParameterError(f"parameter 'command_timeout_s' = {value!r} must be at least "
                                       '0.001 s, or negative for the mode\'s default')
        return value

    def _check_setting(self, name, value):
        if name == 'command_timeout_s' and 0 <= value < 0.001:
            return f'command_timeout_s = {value!r}: at least 0.001 s, or negative for the default'
        return None

    @property
    def command_timeout_s(self):
        return self._command_timeout_s

    @command_timeout_s.setter
    def command_timeout_s(self, value):
        # a run-time set (heli_graph.settable) may be negative: the mode's default
        rate = getattr(self, '_state_rate_hz', None)
        self._command_timeout_s = self._command_timeout(value, rate) if rate else value

    # ------------------------------------------------------------------ intake
    # One path for both modes: run id (RunFilter), then the values (Simulator.check_*), then,
    # for what is left, lockstep's staleness rule or realtime's timing.
    def _reject(self, kind, msg, reason):
        counter = f'rejected_{kind}s'
        self.sim.reject(counter, reason)
        topic = graph.TOPIC_ROTOR_CMD if kind == 'command' else graph.TOPIC_DISTURBANCE
        text = (f'rejected {topic} for step {msg.state_step}: {reason} (rejected so far: '
                f'{self.sim.counters[counter]}); the last valid {kind} holds')
        # throttled per call site: one site per kind, so one kind never hides the other
        if kind == 'command':
            self.get_logger().warning(text, throttle_duration_sec=1.0)
        else:
            self.get_logger().warning(text, throttle_duration_sec=1.0)

    def _accept_command(self, msg):
        """Realtime: the run id and the values of a command, before its timing."""
        if not self.runs.accept(msg, graph.TOPIC_ROTOR_CMD):
            return False
        reason = self.sim.check_command(messages.rotor_inputs_tuple(msg.inputs))
        if reason:
            self._reject('command', msg, reason)
            return False
        return True

    def _accept_disturbance(self, msg):
        if not self.runs.accept(msg, graph.TOPIC_DISTURBANCE):
            return False
        reason = self.sim.check_disturbance(**messages.disturbance_args(msg))
        if reason:
            self._reject('disturbance', msg, reason)
            return False
        return True

    def _on_command(self, msg):
        """Lockstep: checked, then filed under its step; a rejected answer still answers its step
        (the last valid command holds, no wait), a valid one always wins over it."""
        if self.runs.accept(msg, graph.TOPIC_ROTOR_CMD):
            inputs = messages.rotor_inputs_tuple(msg.inputs)
            self._answer_for_step('command', msg, inputs, self.sim.check_command(inputs),
                                  self.commands)

    def _on_disturbance(self, msg):
        if self.runs.accept(msg, graph.TOPIC_DISTURBANCE):
            args = messages.disturbance_args(msg)
            self._answer_for_step('disturbance', msg, args, self.sim.check_disturbance(**args),
                                  self.disturbances)

    def _answer_for_step(self, kind, msg, value, reason, table):
        """Lockstep: file a checked answer under its state step in ``table``. A rejected one
        (``reason``) is counted and logged, and still answers its step (``None``: the last valid
        input holds); an answer to a step already flown is stale."""
        k = msg.state_step
        if reason:
            self._reject(kind, msg, reason)
            if k >= self.sim.step:
                table.setdefault(k, None)
            return
        if k < self.sim.step:
            self.counters['stale_messages'] += 1
            return
        table[k] = value

    def _command_taken(self, step):
        self.got_command = True
        self.last_command_wall = time.monotonic()
        if self.failsafe is not None:
            self.get_logger().warning(f'rotor commands are back (step {step}): '
                                      f'failsafe {self.failsafe} ended')
            self.failsafe = None
            self.watchdog_note = None

    def _take_command(self, msg):
        """Realtime: an accepted command (``_accept_command``), applied at the next sub-step.

        Late (it answers an older state than the one last published) is judged on arrival and
        counted when the command is applied, as ``commands`` is: a command that arrives in the
        run's last period and is never applied counts in neither (it made late_commands exceed
        commands by one, now and then, in test_sim_fault_paths)."""
        late = msg.state_step < self.sim.step
        inputs = messages.rotor_inputs_tuple(msg.inputs)
        if self.arrivals is None:           # not stepping (the start hold): applied at once
            if late:
                self.counters['late_commands'] += 1
            self._apply_command(inputs, msg.state_step)
        else:   # stepping: filed with its arrival time, applied by the period's batch (run_realtime)
            self.arrivals.append((time.monotonic(), self._apply_arrived_late_command if late
                                  else self._apply_arrived_command, inputs, msg.state_step))
            self._command_taken(msg.state_step)   # the watchdog times its arrival

    def _apply_arrived_late_command(self, inputs, step):
        self.counters['late_commands'] += 1
        self._apply_arrived_command(inputs, step)

    def _apply_arrived_command(self, inputs, step):
        reason = self.sim.apply_command(inputs)
        if reason:   # checked on intake: cannot happen; counted by apply_command if it did
            self.get_logger().warning(f'rejected /heli/rotor_cmd for step {step}: {reason}',
                                      throttle_duration_sec=1.0)

    def _apply_command(self, inputs, step):
        reason = self.sim.apply_command(inputs)
        if reason:   # checked on intake: cannot happen; counted by apply_command if it did
            self.get_logger().warning(f'rejected /heli/rotor_cmd for step {step}: {reason}',
                                      throttle_duration_sec=1.0)
        else:
            self._command_taken(step)

    def _take_disturbance(self, msg):
        args = messages.disturbance_args(msg)
        if self.arrivals is None:
            self._apply_disturbance(args, msg.state_step)
        else:
            self.arrivals.append((time.monotonic(), self._apply_disturbance, args, msg.state_step))
            self.got_disturbance = True

    def _apply_disturbance(self, args, step):
        reason = self.sim.apply_disturbance(**args)
        if reason:
            self.get_logger().warning(f'rejected /heli/disturbance for step {step}: {reason}',
                                      throttle_duration_sec=1.0)
        else:
            self.got_disturbance = True

    # ------------------------------------------------------------------ output
    def publish_state(self):
        out = self.sim.outputs()
        # serialized here (heli_graph.state_bytes: the bytes of messages.state_msg, without
        # building it), once for both topics on the ideal profile
        state = graph.state_bytes(out, self.frame_id)
        layer = self.sim.layer
        est_out = None
        if layer is None:
            estimate = state                  # ideal profile: the controllers see the truth
        else:
            est_out = self.sim.estimate()
            estimate = graph.state_bytes(est_out, self.frame_id)
        if self.mode == 'realtime':
            # what the controllers read first: the inner loop's hop starts at once
            self.pub_estimate.publish(estimate)
            self.pub_state.publish(state)
        else:
            self.pub_state.publish(state)
            self.pub_estimate.publish(estimate)
        if layer is not None:
            if self.pub_imu is not None:
                gyro, accel = layer.last_imu
                self.pub_imu.publish(messages.imu_msg(out['stamp_ns'], gyro, accel, *self.imu_sigma))
            if self.pub_gnss is not None and layer.last_gnss is not None:
                self.pub_gnss.publish(messages.gnss_msg(layer.last_gnss, self.sim.step,
                                                        self.sim.step_ns))
                self.ros_out.publish_gnss(layer.last_gnss, layer.gnss.sigmas, self.sim.step_ns)
        if self.viewer_rate.due(out['stamp_ns']):
            self.pub_odom.publish(messages.odometry_msg(out))
            self.ros_out.publish_tf(out, est_out)
        if self.timing['first_state_after_s'] is None:
            self.timing['first_state_after_s'] = time.monotonic() - self.created_wall
        clock = ClockMsg()
        graph.set_stamp(clock.clock, out['stamp_ns'])
        self.pub_clock.publish(clock)
        self.last_published_step = self.sim.step
        return state

    def resend_state(self, state):
        """Lockstep startup handshake: state 0 again (the nodes answer a repeat from their cache)."""
        self.counters['startup_resends'] += 1
        self.pub_state.publish(state)
        if self.sim.layer is None:
            self.pub_estimate.publish(state)
        else:
            self.pub_estimate.publish(graph.state_bytes(self.sim.estimate(), self.frame_id))

    def status(self):
        end = self.wall_end if self.wall_end is not None else time.monotonic()
        wall = end - self.wall_start if self.wall_start else 0.0
        sim_s = self.sim.time_ns * 1e-9
        data = {'node': 'heli_sim', 'mode': self.mode, 'step': self.sim.step, 'sim_time_s': sim_s,
                'wall_time_s': wall, 'realtime_factor': (sim_s / wall) if wall > 0 else 0.0,
                'finished': self.finished, 'error': self.error, 'run_id': self.run_id,
                # the last state sent (lockstep stopped by a signal has advanced one further):
                # the end-of-run coverage check counts the bag's steps up to it
                'published_step': getattr(self, 'last_published_step', None),
                'failsafe': self.failsafe, 'crashed': self.crashed, 'sim_id': self.sim_id,
                'created_unix_s': self.created_unix_s}
        data.update(self.sim.counters)
        data.update(self.counters)
        data.update(self.runs.counts())
        data['other_state_publisher_names'] = sorted(set(self.seen_publishers.values()))
        data['command_timeout_s'] = self.command_timeout_s
        data.update(self.timing)
        data['cpu_time_s'] = time.process_time()
        return data

    def publish_status(self, force=False):
        now = time.monotonic()
        if not force and now - self.last_status_wall < self.status_period_s:
            return
        self.last_status_wall = now
        self.check_other_simulators()
        data = self.status()
        self.pub_status.publish(graph.status_message(String, data))
        self.ros_out.publish_diagnostics(self.sim.time_ns, data, final=force)
        self.get_logger().info(
            f'progress: sim {data["sim_time_s"]:.2f} s, wall {data["wall_time_s"]:.2f} s, '
            f'real-time factor {data["realtime_factor"]:.2f}, missed {data["missed_commands"]}, '
            f'late {data["late_commands"]}, rejected: commands {data["rejected_commands"]}, '
            f'disturbances {data["rejected_disturbances"]}, untagged {data["untagged_messages"]}, '
            f'foreign {data["foreign_messages"]}, stale {data["stale_messages"]}')

    def done(self):
        return self.duration_s > 0 and self.sim.time_ns >= round(self.duration_s * 1e9)

    # ------------------------------------------------------------------ lockstep
    def wait_for(self, executor, predicate, timeout_s, stop):
        deadline = time.monotonic() + timeout_s
        while not predicate():
            if stop() or not rclpy.ok():
                return False
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                return False
            executor.spin_once(timeout_sec=min(remaining, 0.05))
        return True

    def domain_text(self):
        return f'ROS_DOMAIN_ID={os.environ.get("ROS_DOMAIN_ID", "0")}'

    def check_other_simulators(self):
        """Report another publisher of /heli/state (another run's simulator, or a spoof); returns them.

        ``other_state_publishers`` counts every other publisher ever seen (by its DDS endpoint),
        so a spoofer that came and went stays in the final status; ``_now`` those present.
        """
        infos = self.get_publishers_info_by_topic(graph.TOPIC_STATE)
        me = self.get_namespace().rstrip('/') + '/' + self.get_name()
        named = [((i.node_namespace.rstrip('/') + '/' + i.node_name), bytes(i.endpoint_gid))
                 for i in infos]
        if self.own_state_gid is None:
            mine = [gid for name, gid in named if name == me]
            if len(mine) == 1:
                self.own_state_gid = mine[0]
        others = []
        dropped_own = False
        for name, gid in named:
            if gid == self.own_state_gid or (self.own_state_gid is None and name == me
                                             and not dropped_own):
                dropped_own = True
                continue
            others.append(name)
            if gid not in self.seen_publishers or '_UNKNOWN_' in self.seen_publishers[gid]:
                self.seen_publishers[gid] = name
        self.counters['other_state_publishers'] = len(self.seen_publishers)
        self.counters['other_state_publishers_now'] = len(others)
        if others and others != self.other_sims:
            self.get_logger().error(
                f'another publisher of {graph.TOPIC_STATE} on {self.domain_text()}: '
                f'{", ".join(others)}: its states reach this run\'s nodes, which reject them unless '
                'they carry this run\'s id (give every run a domain of its own: run_experiment.sh '
                'picks a free one when ROS_DOMAIN_ID is unset)')
        self.other_sims = others
        return others

    def startup_gate(self, executor, stop):
        """Wait until the graph is there; refuse to start beside another simulator on the domain.

        Lockstep waits for the subscribers of the state topics and a publisher of
        /heli/rotor_cmd; realtime waits for the subscribers only (with no controller the
        simulator holds the trim inputs and flies open loop). Then it spins
        ``STARTUP_SETTLE_S`` more, so that another simulator's /heli/state is discovered.
        """
        lockstep = self.mode == 'lockstep'
        wait_cmd_s = self.startup_timeout_s if self.controller_wait_s < 0 else self.controller_wait_s
        # realtime, no reader asked for: the simulator alone (by hand, `ros2 topic echo` to
        # watch): no wait for a controller, and a short settle (issue 23: it waited 60 s)
        alone = not lockstep and not (self.min_state_subscribers or self.min_estimate_subscribers
                                      or self.min_clock_subscribers)
        if alone:
            wait_cmd_s = 0.0
        self.alone = alone
        t0 = time.monotonic()
        refuse = []

        def have_cmd():
            return (self.count_publishers(graph.TOPIC_ROTOR_CMD) >= 1
                    or (not lockstep and time.monotonic() - t0 >= wait_cmd_s))

        def other_sim():
            if not refuse:
                others = graph.other_publishers(self, graph.TOPIC_STATE)
                if others:
                    refuse.append(others)
            return bool(refuse)

        gate = lambda: other_sim() or (  # noqa: E731
            self.count_subscribers(graph.TOPIC_STATE) >= self.min_state_subscribers
            and self.count_subscribers(graph.TOPIC_STATE_ESTIMATE) >= self.min_estimate_subscribers
            and self.pub_clock.get_subscription_count() >= self.min_clock_subscribers
            and have_cmd())
        self.get_logger().info(f'waiting for {self.min_state_subscribers} subscriber(s) of '
                               f'{graph.TOPIC_STATE}, {self.min_estimate_subscribers} of '
                               f'{graph.TOPIC_STATE_ESTIMATE}' +
                               (f', {self.min_clock_subscribers} of {graph.TOPIC_CLOCK}'
                                if self.min_clock_subscribers else '') +
                               f' and a publisher of {graph.TOPIC_ROTOR_CMD}' +
                               ('' if lockstep else f' (at most {wait_cmd_s:g} s: then open loop on trim)') +
                               f' on {self.domain_text()}' +
                               (f', run id {self.run_id!r}' if self.run_id else ''))
        ok = self.wait_for(executor, gate, self.startup_timeout_s, stop)
        if ok and not refuse:   # settle: discovery of another simulator, the last pairings
            settle = max(STARTUP_SETTLE_S,
                         DISCOVERY_PERIOD_S - (time.monotonic() - self.created_wall))
            if alone:           # an older simulator seen later still stops it (sim_status)
                settle = ALONE_SETTLE_S
            self.wait_for(executor, other_sim, settle, stop)
        if refuse:
            # DDS can report the other endpoint before the ROS graph has its node's name
            # (_NODE_NAME_UNKNOWN_): give the name up to NAME_WAIT_S to arrive, so the error
            # names the other node (the refusal does not wait for it)
            deadline = time.monotonic() + NAME_WAIT_S
            while (any('_UNKNOWN_' in n for n in refuse[0]) and time.monotonic() < deadline
                   and not stop() and rclpy.ok()):
                executor.spin_once(timeout_sec=0.1)
                again = graph.other_publishers(self, graph.TOPIC_STATE)
                if again:
                    refuse[0] = again
            self.error = (f'another simulator publishes {graph.TOPIC_STATE} on {self.domain_text()} '
                          f'(node {", ".join(refuse[0])}): refusing to start, its nodes would answer '
                          'this run\'s states and this run theirs. Stop it, or use another domain '
                          '(run_experiment.sh picks a free one when ROS_DOMAIN_ID is unset)')
            self.refused = True
            return False
        if ok:
            self.publish_run_info()   # only a run that starts: a refused one sends nothing
            if alone:
                self._watch_for_older_simulators()
            if not lockstep and self.count_publishers(graph.TOPIC_ROTOR_CMD) == 0:
                self.get_logger().warning(f'no publisher of {graph.TOPIC_ROTOR_CMD}: flying open loop '
                                          'on the trim inputs until commands come')
            return not stop()
        if not stop():
            self.error = (f'startup: no controller found within {self.startup_timeout_s} s '
                          f'({self.count_subscribers(graph.TOPIC_STATE)} subscriber(s) of '
                          f'{graph.TOPIC_STATE}, {self.count_subscribers(graph.TOPIC_STATE_ESTIMATE)} '
                          f'of {graph.TOPIC_STATE_ESTIMATE}, {self.pub_clock.get_subscription_count()} '
                          f'of {graph.TOPIC_CLOCK}, {self.count_publishers(graph.TOPIC_ROTOR_CMD)} '
                          f'publisher(s) of {graph.TOPIC_ROTOR_CMD})')
        return False

    def run_lockstep(self, executor, stop):
        if not self.startup_gate(executor, stop):
            return
        self.wall_start = time.monotonic()
        first = True
        consecutive = 0
        while not stop() and rclpy.ok():
            t_step = time.monotonic()
            k = self.sim.step
            state = self.publish_state()
            self.publish_status()
            if self.done():
                break
            timeout = self.startup_timeout_s if first else self.command_timeout_s
            need_dist = self.wait_for_disturbance
            ready = lambda: k in self.commands and (not need_dist or k in self.disturbances)  # noqa: E731
            t_wait = time.monotonic()
            if first:   # startup handshake: state 0 again until its answers came (idempotent)
                answered = False
                while not answered and not stop() and time.monotonic() - t_wait < timeout:
                    answered = self.wait_for(executor, ready, min(STARTUP_RESEND_S,
                                                                  timeout - (time.monotonic() - t_wait)), stop)
                    # only for an answer that can still come (a publisher of it exists)
                    lost = (k not in self.commands or (
                        need_dist and k not in self.disturbances
                        and self.count_publishers(graph.TOPIC_DISTURBANCE) > 0))
                    if lost and not answered and not stop() and time.monotonic() - t_wait < timeout:
                        self.get_logger().warning(f'no answer to state 0 within {STARTUP_RESEND_S} s: '
                                                  'sending it again (an input matched late)')
                        self.resend_state(state)
            else:
                answered = self.wait_for(executor, ready, timeout, stop)
            t_work = time.monotonic()
            if k > 0:  # step 0's wait is discovery, not the graph's speed
                self.timing['wait_for_answers_s'] += t_work - t_wait
            if not answered:
                if stop():
                    break
                if k not in self.commands:
                    self.counters['missed_commands'] += 1
                    consecutive += 1
                    if consecutive >= self.max_missed:
                        self.error = (f'no rotor command for {consecutive} steps in a row (steps '
                                      f'{k - consecutive + 1}..{k}): is attitude_controller running?')
                        return
                    self.get_logger().warning(f'no rotor command answered step {k} within {timeout} s: '
                                              'going on with the last command', throttle_duration_sec=1.0)
                if need_dist and k not in self.disturbances:
                    self.counters['missed_disturbances'] += 1
                    self.get_logger().warning(f'no disturbance answered step {k} within {timeout} s',
                                              throttle_duration_sec=1.0)
            first = False
            if k in self.commands:
                consecutive = 0
            if k in self.disturbances:
                args = self.disturbances.pop(k)
                if args is not None:       # None: its answer was rejected, the last valid holds
                    self._apply_disturbance(args, k)
            if k in self.commands:
                inputs = self.commands.pop(k)
                if inputs is not None:
                    self._apply_command(inputs, k)
            self.sim.advance()
            self.timing['own_work_s'] += time.monotonic() - t_step - (t_work - t_wait)

    # ------------------------------------------------------------------ realtime
    def publish_run_info(self):
        info = dict(self.run_info_obj) if self.run_info_obj else {'mode': self.mode}
        info['run_id'] = self.run_id
        self.pub_info.publish(String(data=json.dumps(info)))
        self.ros_out.publish_static()   # /tf_static (latched), also only for a run that starts

    def _watch_for_older_simulators(self):
        """The simulator alone starts before discovery is sure (DISCOVERY_PERIOD_S): for its first
        YOUNG_CHECK_S it reads /heli/sim_status (latched; only a simulator that steps sends it)
        and stops, refusing, if another simulator that was created before it is stepping there.
        A younger one is left to refuse itself (at its gate, or by this same check)."""
        def on_status(msg):
            if self.younger_than is not None or time.monotonic() - self.created_wall > YOUNG_CHECK_S:
                return
            try:
                data = json.loads(msg.data)
            except ValueError:
                return
            other = data.get('sim_id')
            if other and other != self.sim_id and data.get('created_unix_s', math.inf) < self.created_unix_s:
                self.younger_than = other
        self.create_subscription(String, graph.TOPIC_SIM_STATUS, on_status, graph.latched_qos())

    def run_realtime(self, executor, stop):
        if not self.startup_gate(executor, stop):
            return
        period = self.sim.dt_s
        sub = period / self.sim.substeps
        state = self.publish_state()
        if not self.hold_for_first_answers(executor, state, stop):
            return
        self.wall_start = time.monotonic()
        tick = self.wall_start
        consecutive = 0
        arrivals = self.arrivals = []

        def apply_arrived(i):
            """Before physics sub-step i of the period that started at ``tick``: apply every
            input that arrived before the sub-step's wall time tick + i*sub, in arrival order."""
            due = tick + i * sub
            n = 0
            for arrival in arrivals:
                if arrival[0] >= due:
                    break
                arrival[1](arrival[2], arrival[3])
                n += 1
            if n:
                del arrivals[:n]

        while not stop() and rclpy.ok() and not self.done():
            # one wake-up per message or at the period's end, not one per physics sub-step:
            # the inputs taken meanwhile carry their arrival time, and the period's sub-steps
            # are integrated at its end, each with the inputs that had arrived before its own
            # wall time (the same as stepping each sub-step at its time; docs/graph.md)
            end = tick + period
            while True:
                remaining = end - time.monotonic()
                if remaining <= 0:
                    break
                executor.spin_once(timeout_sec=remaining)
            behind = -remaining
            stalled = behind > self.stall_bound_s(period)
            if stalled:   # its own stall: slip the clock, do not fly the missed steps open loop
                tick, end = end + behind - period, end + behind
                self.sim_stall(behind, period)
            self.sim.advance(apply_arrived)   # a command is applied at the next sub-step
            tick = end
            if not stalled:     # a stall is the simulator's: no controller could answer in it
                consecutive = self.watchdog(consecutive)
            t_pub = time.perf_counter()
            self.publish_state()
            if stalled:         # command age from the first state sent after the stall
                consecutive = 0
                if self.last_command_wall is not None:
                    self.last_command_wall = max(self.last_command_wall, time.monotonic())
                self.publish_status(force=True)   # the stall in the status, the bag, /diagnostics
            pub_ms = (time.perf_counter() - t_pub) * 1e3
            if pub_ms > SLOW_PUBLISH_MS:
                self.timing['slow_publishes'] += 1
            if pub_ms > self.timing['publish_max_ms']:
                self.timing['publish_max_ms'] = pub_ms
            self.publish_status()
            if self.test_stall is not None and self.sim.time_ns >= self.test_stall[0] * 1e9:
                self.get_logger().warning(f'{TEST_STALL_ENV}: stalling the simulator\'s loop for '
                                          f'{self.test_stall[1]:g} s at step {self.sim.step} (test hook)')
                time.sleep(self.test_stall[1])
                self.test_stall = None
            if self.failsafe == 'trim':     # the watchdog ended the run (self.error says why)
                break
            if self.younger_than is not None:
                self.error = (f'another simulator ({self.younger_than}), started before this one, '
                              f'steps on {self.domain_text()}: this one (started alone) stops '
                              'after discovering it; its nodes would answer this run\'s states. '
                              'Use another domain')
                self.get_logger().error(self.error)
                break

    def hold_for_first_answers(self, executor, state, stop):
        """Realtime start: hold state 0 until the loop is closed, then start the clock.

        The startup gate only knows that this node's own topics are matched; a pair of the other
        nodes (trajectory -> position controller -> attitude controller) may still be discovering
        each other, and best-effort messages sent before a match are lost. So, as lockstep's
        handshake does, state 0 is sent again every ``REALTIME_RESEND_S`` until the first valid
        rotor command (and, when a disturbance node runs, the first valid disturbance) has come:
        a command means the whole chain answered (each controller answers only once it has its
        other input). With no command publisher, or ``controller_wait_s`` = 0, nothing is held;
        after ``controller_wait_s`` (negative: ``startup_timeout_s``) the clock starts anyway,
        flying the trim open loop until commands come. Returns False when stopped.
        """
        wait_s = self.startup_timeout_s if self.controller_wait_s < 0 else self.controller_wait_s
        if wait_s == 0 or self.count_publishers(graph.TOPIC_ROTOR_CMD) == 0:
            return not stop()
        t0 = time.monotonic()

        def need_disturbance():
            return not self.got_disturbance and self.count_publishers(graph.TOPIC_DISTURBANCE) > 0

        def closed():
            return self.got_command and not need_disturbance()

        while not closed():
            if stop() or not rclpy.ok():
                return False
            if time.monotonic() - t0 >= wait_s:
                self.timing['startup_hold_s'] = time.monotonic() - t0
                missing = [t for t, miss in ((graph.TOPIC_ROTOR_CMD, not self.got_command),
                                             (graph.TOPIC_DISTURBANCE, need_disturbance())) if miss]
                self.get_logger().warning(
                    f'realtime start: no valid {" or ".join(missing)} answered state 0 within '
                    f'controller_wait_s = {wait_s:g} s '
                    f'({self.counters["startup_resends"]} resends): starting the clock anyway' +
                    ('' if self.got_command else ', open loop on the trim inputs until commands come'))
                return True
            self.wait_for(executor, closed, REALTIME_RESEND_S, stop)
            if not closed() and not stop():
                self.resend_state(state)
        self.timing['startup_hold_s'] = time.monotonic() - t0
        return not stop()

    def stall_bound_s(self, period):
        """Realtime: how far behind its clock the loop may fall and still catch up (s)."""
        return max(2.0 * period, STALL_BOUND_FRACTION * self.command_timeout_s)

    def sim_stall(self, behind_s, period):
        """Count and log a stall of the simulator's own loop (``behind_s`` behind its clock)."""
        self.counters['sim_stalls'] += 1
        self.timing['sim_stall_max_ms'] = max(self.timing['sim_stall_max_ms'], behind_s * 1e3)
        self.timing['sim_slipped_s'] += behind_s
        self.get_logger().warning(
            f'simulator stall: its own loop was {behind_s * 1e3:.1f} ms behind its clock at step '
            f'{self.sim.step} (sim {self.sim.time_ns * 1e-9:.3f} s; bound '
            f'{self.stall_bound_s(period) * 1e3:.1f} ms): the clock slips by it, the '
            f'{int(behind_s / period)} missed steps are not flown open loop, and the watchdog '
            f'times command age from the next state (stall {self.counters["sim_stalls"]}, '
            f'{self.timing["sim_slipped_s"]:.3f} s slipped in all)')

    def command_publishers(self):
        """The nodes publishing /heli/rotor_cmd (from discovery), for the watchdog's report."""
        names = sorted({(i.node_namespace.rstrip('/') + '/' + i.node_name)
                        for i in self.get_publishers_info_by_topic(graph.TOPIC_ROTOR_CMD)})
        return ', '.join(names) if names else f'no node publishes {graph.TOPIC_ROTOR_CMD} any more'

    def watchdog(self, consecutive):
        """Realtime: count a step whose newest command is older than command_timeout_s (missed).

        Receiver-style failsafe (docs/graph.md, "Watchdog"): the last valid command holds; after
        ``max_consecutive_missed`` missed steps in a row the trim inputs are held and the run
        ends with an error naming the silent publisher(s) of /heli/rotor_cmd. A command that
        comes back during the hold ends the failsafe. With no command ever received (the
        simulator alone) the trim holds and nothing is missed.
        """
        if not self.got_command:
            return 0
        age = time.monotonic() - self.last_command_wall
        if age <= self.command_timeout_s:
            return 0
        consecutive += 1
        self.counters['missed_commands'] += 1
        k = self.sim.step
        if self.failsafe is None:
            self.failsafe = 'hold'
            silent = self.command_publishers()
            self.watchdog_note = (f'watchdog: no rotor command from {silent} for {age:.3f} s '
                                  f'(> command_timeout_s = {self.command_timeout_s:g} s) at step {k}, '
                                  f'sim {self.sim.time_ns * 1e-9:.3f} s: last command held')
            self.get_logger().warning(self.watchdog_note)
        if self.failsafe == 'hold' and consecutive >= self.max_missed:
            self.failsafe = 'trim'
            self.sim.inputs = self.sim.trim_inputs
            self.error = (f'watchdog: no rotor command for {age:.3f} s ({consecutive} steps in a row, '
                          f'steps {k - consecutive + 1}..{k}): {self.command_publishers()} went '
                          'silent (stopped, hung or starved of CPU; is attitude_controller running?). '
                          'Failsafe: trim inputs held; the run ends here')
            self.get_logger().error(self.error)
        return consecutive

    def run(self, stop, hosted=()):
        """The run; ``hosted``: other nodes of this process (the world process), served by the
        simulator's wait loop after its own subscriptions, flushed after it at the end."""
        executor = graph.LeanExecutor([self, *hosted])
        try:
            if self.mode == 'lockstep':
                self.run_lockstep(executor, stop)
            else:
                self.run_realtime(executor, stop)
            self.finished = self.done()
            self.wall_end = time.monotonic()
        except SimulationDiverged as exc:
            self.wall_end = time.monotonic()
            self.error = str(exc)
            if self.watchdog_note:   # why it diverged: the commands had stopped first
                self.error = f'{exc}, after the commands had stopped ({self.watchdog_note})'
            if isinstance(exc, SimulationCrashed):
                self.crashed = exc.crash
            last = exc.last_good
            self.get_logger().error(
                f'{exc}. Last good state: position NED {tuple(round(x, 3) for x in last["position_ned_m"])} m, '
                f'attitude {tuple(round(math.degrees(x), 2) for x in last["euler_rad"])} deg, '
                f'rates {tuple(round(x, 3) for x in last["body_rates_rad_s"])} rad/s')
        if not self.refused:    # a refused simulator sends nothing into the other run's domain
            self.publish_status(force=True)
        # the final status is logged before the flush: a launch that ends the process after its
        # SIGINT timeout (5 s) still leaves it; the flush waits for the acks of the readers
        # still there, FLUSH_TOTAL_S in all (heli_graph.flush_publishers)
        if self.error:
            self.get_logger().error(f'stopped: {self.error}')
        else:
            self.get_logger().info(f'finished: {json.dumps(self.status(), sort_keys=True)}')
        deadline = time.monotonic() + FLUSH_TOTAL_S
        for n in hosted:
            counts = getattr(n, 'input_counts', None)
            if counts is not None:   # what it refused (run_experiment's summary reads the line)
                n.get_logger().info(f'input counts: {json.dumps(counts(), sort_keys=True)}')
        for n in (self, *hosted):
            graph.flush_publishers(n, total_s=max(0.0, deadline - time.monotonic()))
        return 1 if self.error else 0


def main(args=None):
    graph.run_node(HeliSimNode, 'heli_sim', lambda node, stop: node.run(stop), args)


if __name__ == '__main__':
    main()
