"""Run one scenario through the real node graph, recorded to a bag (the answering nodes composed
into two processes, :data:`COMPOSED`, in both modes unless ``--separate``: a process per node).

``scripts/run_experiment.sh`` is this module's command line. It validates the scenario before
any node starts, writes the parameters of every node into ``OUT/params.yaml`` (a ROS 2
parameter file, reusable with ``--params-file``), starts the recorder, then the trajectory,
disturbance and controller nodes, then the simulator; prints the simulator's progress (sim
time, real-time factor); and stops everything when the simulator reaches the scenario's end.
A node that dies before that ends the run with its name and a non-zero exit; so does Ctrl-C
(SIGINT/SIGTERM). In every case the recorder is stopped last, so the bag is closed cleanly.

No process outlives the run: each node is started in its own session and its whole process
group is killed if it does not exit after SIGINT.
"""
import argparse
import json
import os
import pathlib
import signal
import subprocess
import sys
import time

import yaml

from feso_smc_controller_pkg.core.gains import CONTROLLER_TYPES

from ..recording.bag import RECORDED_TOPICS
from .inprocess import resolve_rates
from ..world.scenario import ScenarioError, list_scenarios, load_scenario

CONTROLLERS = CONTROLLER_TYPES
MODES = ('lockstep', 'realtime')
# Start order (the recorder first, the simulator last) and stop order (the reverse, recorder last).
# The recorder is off the lockstep chain: at a lower priority it takes the CPU the chain leaves
# idle while it waits for answers, and catches up from the publishers' history (depth 1000).
RECORDER_NICE = 10
RECORDER_FIFO = 20
"""Realtime: the recorder's SCHED_FIFO level, below every flight node's (40-70) and above every
normal process: at nice 10 it got 6 s of CPU in 75 s on a loaded machine and its bag held 30 %
of the states (issue 23); it needs ~10-15 % of a core at 200 Hz. Lockstep keeps nice 10 (no
deadline; it catches up from its queue while the chain waits)."""
REALTIME_ENV = {'RMW_FASTRTPS_PUBLICATION_MODE': 'ASYNCHRONOUS'}
"""Realtime flight nodes (not the recorder): rmw_fastrtps hands each message to Fast DDS's
sending thread instead of sending it in ``publish()``, so a reader whose queue is full (SIGSTOP,
SIGKILL: the writer keeps it until its lease ends) costs that thread, not the control loop
(docs/recording.md, "Faults stay where they happen"). Not set where the environment sets it."""
REALTIME_DDS_PROFILE = ('heli_sim_pkg', 'config', 'fastdds_realtime_udp.xml')
"""Realtime: every process of the run (the recorder too) talks UDP on the loopback interface, no
Fast DDS shared memory (:func:`realtime_transport_env`; docs/graph.md, "Realtime transport")."""
REALTIME_TRANSPORTS = ('udp', 'default')
"""``HELI_REALTIME_TRANSPORT``: ``udp`` (unset: the default) or ``default`` (rmw_fastrtps's own
transports, shared memory included: the behaviour before issue 29's fix, for measurements)."""
_PROFILE_VARS = ('FASTRTPS_DEFAULT_PROFILES_FILE', 'FASTDDS_DEFAULT_PROFILES_FILE')
RECORDER_IDLE_S = 0.3
"""Before the recorder's SIGINT at the end of a run: it is left to take what is queued until its
CPU time grows by less than 2 % over this long (at most RECORDER_CATCH_UP_S)."""
RECORDER_CATCH_UP_S = 15.0
RECORDER_HANG_S = 60.0   # a recorder silent this long is restarted once (Graph._start_recorder)
EXIT_INCOMPLETE_BAG = 3
"""Exit status of run_experiment.sh / stop_graph.sh when the run's bag misses messages of the steps
flown (:func:`check_coverage`; docs/recording.md, "Coverage check")."""
STARTUP_TIMEOUT_S = 60.0  # heli_sim's default startup_timeout_s (its gate gives up after it)
# The lock of the domain this run claimed (choose_domain): handed to every node process, so that
# a background graph holds its domain until its last node exits.
_DOMAIN_LOCK = []
NODES = ('recorder', 'trajectory', 'disturbance', 'attitude_controller', 'position_controller',
         'heli_sim')
# The default layout in both modes (--separate: a process per node): the answering nodes in two
# processes, each node still its own node with its topics and parameters
# (heli_sim_pkg.nodes.composed_node; docs/graph.md, "Composition"). The order of a group's nodes
# is the order its one wait loop serves them in: the attitude loop before the position loop
# (in realtime the process runs at the highest SCHED_FIFO tier of its nodes: group_priority)
COMPOSED = {'environment': ('trajectory', 'disturbance'),
            'flight_computer': ('attitude_controller', 'position_controller')}
WORLD = ('heli_sim', 'trajectory', 'disturbance')
"""The ``world`` layout (``--world``; issue 29): the simulator's process also hosts the environment's
nodes, served by the simulator's own wait loop (``composed heli_sim,trajectory,disturbance``):
three processes instead of four. The process keeps the name ``heli_sim`` (its log, its pid in
``graph.json``) and the simulator's SCHED_FIFO level."""


def workspace():
    return pathlib.Path(os.environ.get('HELI_WS') or pathlib.Path(__file__).resolve().parents[3])


def realtime_transport_env(env):
    """The DDS transport settings of a realtime run's processes, added to ``env`` (a new dict).

    Fast DDS's shared-memory transport puts a participant's incoming messages in a port that every
    sender shares under one interprocess mutex. A normal-priority process that joins the domain
    (``ros2 node list``, ``ros2 topic echo``, any rclpy node) sends its discovery messages into
    the graph's ports; preempted by the graph's SCHED_FIFO threads while it holds a port's mutex,
    it kept the simulator's state from the flight computer for 0.15-0.34 s and the watchdog ended
    the run (issue 29; docs/graph.md, "Realtime transport"). So a realtime run talks UDP on the
    loopback interface only (``REALTIME_DDS_PROFILE``), with discovery on this machine as
    ``ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST`` keeps it (rmw_fastrtps adds shared memory
    whenever the range is LOCALHOST, so the range given to the nodes is SUBNET: the profile's
    interface list keeps every message on ``lo``). Left alone where the environment names its
    own Fast DDS profile file or any discovery range but LOCALHOST (unset is SUBNET in Jazzy;
    scripts/env.sh sets LOCALHOST): the user's choice."""
    env = dict(env)
    choice = env.get('HELI_REALTIME_TRANSPORT', '').strip() or 'udp'
    if choice not in REALTIME_TRANSPORTS:
        raise ValueError(f'HELI_REALTIME_TRANSPORT={env["HELI_REALTIME_TRANSPORT"]!r} is not one of '
                         f'{", ".join(REALTIME_TRANSPORTS)} (udp: the realtime default, loopback '
                         'UDP only; default: rmw_fastrtps\'s own transports, shared memory too)')
    if choice == 'default' or any(env.get(var) for var in _PROFILE_VARS):
        return env
    if env.get('ROS_AUTOMATIC_DISCOVERY_RANGE', '').strip().upper() != 'LOCALHOST':
        return env
    profile = str(workspace().joinpath(*REALTIME_DDS_PROFILE))
    env.update({var: profile for var in _PROFILE_VARS})
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'SUBNET'
    return env


REALTIME_VIEWER_RATE_HZ = 50.0
"""Realtime: /heli/odom, /tf and /heli/reference_pose at this rate of sim time (every 4th state
at 200 Hz): only viewers read them, and every message costs its publisher, the recorder and DDS
CPU (issue 29; docs/graph.md, "Realtime rates"). The bag keeps every state; lockstep publishes
them with every state."""
REALTIME_TELEMETRY_RATE_HZ = 50.0
"""Realtime: the observers' telemetry (/heli/observer/position, /heli/observer/attitude) at this
rate of sim time: the bag's figures and the analysis read it, no node of the loop; 200 + 100
messages per sim-s cost the flight computer's publishes and the recorder's takes (issue 29;
docs/graph.md, "Realtime rates"). Lockstep publishes it with every answer."""


def node_parameters(scenario, controller_type, mode='lockstep', bag_dir='bag', storage='mcap',
                    record=True, run_id=''):
    """The ROS parameters of every node for one run, as ``{node: {name: value}}``.

    The same function feeds ``run_experiment.sh`` and the launch file, so both start the same
    graph. Rates and plant overrides come from the scenario (``resolve_rates``: the defaults the
    in-process runner uses too). A non-empty ``run_id`` goes to every node that reads inputs
    (docs/graph.md, "Run ids"): they then answer only messages of this run.
    """
    if controller_type not in CONTROLLERS:
        raise ValueError(f"controller {controller_type!r} is not one of {', '.join(CONTROLLERS)}")
    if mode not in MODES:
        raise ValueError(f"mode {mode!r} is not one of {', '.join(MODES)}")
    sc = scenario
    r = resolve_rates(sc, None)
    start = [float(x) for x in sc.initial_state.position_ned]
    yaw = float(sc.initial_state.yaw_deg)
    info = {'scenario': sc.to_dict(), 'controller': controller_type, 'mode': mode, 'rates': r}
    sim = {'mode': mode, 'state_rate_hz': r['state_rate_hz'], 'physics_rate_hz': r['physics_rate_hz'],
           'initial_position_ned': start, 'initial_yaw_deg': yaw, 'duration_s': float(sc.duration_s),
           'wait_for_disturbance': True,
           # /heli/state: trajectory, disturbance (+ recorder); /heli/state_estimate: the two
           # controllers (+ recorder)
           'min_state_subscribers': 3 if record else 2, 'min_estimate_subscribers': 3 if record else 2,
           # /clock (volatile): the recorder, so the bag has every tick from step 0
           'min_clock_subscribers': 1 if record else 0,
           'profile': sc.plant.profile, 'seed': int(sc.seed),
           'run_info': json.dumps(info)}
    if sc.plant.flapping_time_constant_s is not None:
        sim['flapping_time_constant_s'] = float(sc.plant.flapping_time_constant_s)
    if sc.plant.aircraft is not None:
        sim['aircraft_file'] = str(sc.plant.aircraft)
    sim['ground_height_m'] = float(sc.ground.height_m)
    sim['ground_enabled'] = bool(sc.ground.enabled)
    controller = {'controller_type': controller_type, 'gains': sc.gains,
                  'state_rate_hz': r['state_rate_hz'], 'mode': mode}
    params = {
        'heli_sim': sim,
        'trajectory': {'trajectory': json.dumps(sc.to_dict()['trajectory']),
                       'initial_position_ned': start, 'initial_yaw_deg': yaw, 'mode': mode},
        'disturbance': {'disturbances': json.dumps(sc.flown_disturbances()), 'seed': int(sc.seed),
                        'duration_s': float(sc.duration_s), 'mode': mode},
        'position_controller': dict(controller, position_rate_hz=r['position_rate_hz']),
        'attitude_controller': dict(controller, attitude_rate_hz=r['attitude_rate_hz']),
        # the graph's topics and the ecosystem's (/tf, /tf_static, /diagnostics: docs/recording.md)
        'recorder': {'output': str(bag_dir), 'storage': storage, 'topics': list(RECORDED_TOPICS)},
    }
    if mode == 'realtime':   # the viewers' topics at a lower rate (docs/graph.md, "Realtime rates")
        params['heli_sim']['viewer_rate_hz'] = REALTIME_VIEWER_RATE_HZ
        params['trajectory']['viewer_rate_hz'] = REALTIME_VIEWER_RATE_HZ
        for node in ('position_controller', 'attitude_controller'):
            params[node]['telemetry_rate_hz'] = REALTIME_TELEMETRY_RATE_HZ
    if run_id:
        graph_check_run_id(run_id)
        for node in ('heli_sim', 'trajectory', 'disturbance', 'position_controller',
                     'attitude_controller'):
            params[node]['run_id'] = run_id
    return params


def graph_check_run_id(run_id):
    """``run_id`` if valid (``heli_graph.check_run_id``, the nodes' rule), else ValueError
    naming ``--run-id``."""
    from heli_graph import ParameterError, check_run_id
    try:
        return check_run_id(run_id)
    except ParameterError:
        raise ValueError(f'--run-id {run_id!r}: must be 1-64 characters of A-Z a-z 0-9 _ - '
                         "(or '' for untagged messages)") from None


def new_run_id():
    """A fresh run id: 8 random hex digits (two runs on one domain never share one by accident).

    Never one that reads as a number (``12345678``, ``510876e5``: about 1 in 27 draws): typed by
    hand as ``-p run_id:=...`` it would be an integer or a double, which the nodes refuse.
    """
    import secrets
    while True:
        run_id = secrets.token_hex(4)
        if not _reads_as_non_string(run_id):
            return run_id


_RCL_BOOL_WORDS = {'true', 'false', 'yes', 'no', 'on', 'off', 'y', 'n'}


def _reads_as_non_string(text):
    """Whether rcl's parameter-file parser would type this plain YAML scalar as a bool, an
    integer or a double (it tries them before a string: ``510876e5`` is 5.10876e10)."""
    word = text.strip().lower()
    if word in _RCL_BOOL_WORDS or word in ('.inf', '-.inf', '+.inf', '.nan'):
        return True
    try:
        float(text)
    except ValueError:
        return False
    return True


class _NoAliasDumper(yaml.SafeDumper):
    """rcl's parameter-file parser refuses YAML aliases: write every value out. A string that
    rcl would read as a number or a bool (PyYAML leaves ``510876e5`` plain) is quoted."""

    def ignore_aliases(self, data):
        return True


def _represent_str(dumper, data):
    style = "'" if _reads_as_non_string(data) else None
    return dumper.represent_scalar('tag:yaml.org,2002:str', data, style=style)


_NoAliasDumper.add_representer(str, _represent_str)


def write_params_file(params, path):
    """Write ``{node: {name: value}}`` as a ROS 2 parameter file."""
    doc = {node: {'ros__parameters': values} for node, values in params.items()}
    pathlib.Path(path).write_text(yaml.dump(doc, Dumper=_NoAliasDumper, sort_keys=False, width=1000))


# Realtime priorities (docs/graph.md, "Realtime protocol", decision): a flight computer runs its
# control tasks under a fixed-priority real-time scheduler, above everything else on the
# computer, the inner loop above the outer. Here: the simulator (the world and its clock) first,
# the attitude loop, the position loop, then the reference and disturbance streams, all
# SCHED_FIFO; the recorder stays a normal process at nice 10. Measured (bench_realtime, 20 s,
# tuned_figure8, feso_smc, 2026-12-15 21:4x): late commands idle 23-41 % at nice -10 for every
# node, 0.2-0.3 % with these levels; one core kept busy: diverged at 5-16 s at nice -10, flew
# with 0.2-1 % late here. The same levels at one priority for all gave 9 % (idle): the order
# matters, not only being above the rest. Where SCHED_FIFO is not allowed (no root,
# CAP_SYS_NICE or RLIMIT_RTPRIO), the same order as nice values; where neither is, the default.
# Lockstep needs no priority: a busy machine only makes it slower.
REALTIME_FIFO = {'heli_sim': 70, 'attitude_controller': 60, 'position_controller': 50,
                 'trajectory': 40, 'disturbance': 40}
REALTIME_NICE = {'heli_sim': -15, 'attitude_controller': -15, 'position_controller': -10,
                 'trajectory': -5, 'disturbance': -5}


def group_priority(name, table):
    """A process's realtime level in ``table`` (:data:`REALTIME_FIFO`, :data:`REALTIME_NICE`):
    a node's own, or for a :data:`COMPOSED` group its highest node's (the flight computer at the
    attitude loop's SCHED_FIFO 60, the environment at the streams' 40). One process is one
    thread of Python work (the GIL), so its nodes cannot preempt each other whatever their
    threads' levels; its wait loop serves them in the group's order instead, the attitude loop
    first (docs/graph.md, "Composition in realtime")."""
    levels = [table[n] for n in COMPOSED.get(name, (name,))]
    return max(levels) if table is REALTIME_FIFO else min(levels)

#: ``HELI_REALTIME_PRIORITY``: ``fifo`` (the default: SCHED_FIFO, else nice, else none), ``nice``
#: (the nice levels only), ``none`` (every node at the default priority).
PRIORITY_POLICIES = ('fifo', 'nice', 'none')


def realtime_priority_policy(env=None):
    """The realtime priority policy asked for by ``HELI_REALTIME_PRIORITY`` (default ``fifo``).

    Raises
    ------
    ValueError
        Naming the variable, for a value not in :data:`PRIORITY_POLICIES`.
    """
    value = (os.environ if env is None else env).get('HELI_REALTIME_PRIORITY', '') or 'fifo'
    if value not in PRIORITY_POLICIES:
        raise ValueError(f'HELI_REALTIME_PRIORITY: must be one of {", ".join(PRIORITY_POLICIES)}, '
                         f'got {value!r}')
    return value


def _set_priority(fifo, nice):
    """In a child before exec: SCHED_FIFO at ``fifo`` if given and allowed, else ``nice`` if
    allowed, else nothing (the parent reads what the child got: :func:`process_priority`)."""
    if fifo:
        try:
            os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(fifo))
            return
        except OSError:
            pass
    if nice:
        try:
            os.nice(nice)
        except OSError:
            pass


def process_priority(pid):
    """What process ``pid`` runs at: ``'SCHED_FIFO 60'``, ``'nice -10'`` or ``'default'``
    (None when it cannot be read)."""
    try:
        if os.sched_getscheduler(pid) == os.SCHED_FIFO:
            return f'SCHED_FIFO {os.sched_getparam(pid).sched_priority}'
        nice = os.getpriority(os.PRIO_PROCESS, pid)
    except OSError:
        return None
    return f'nice {nice}' if nice else 'default'


class Graph:
    """The node processes of one run."""

    def __init__(self, out_dir, params_file, env, mode='lockstep', compose=False):
        self.out_dir = pathlib.Path(out_dir)
        self.params_file = params_file
        self.env = env
        self.mode = mode
        self.world = compose == 'world'
        self.compose = bool(compose)
        self.procs = {}            # process name (a node, or a COMPOSED group) -> Popen, start order
        self.priority_refused = []
        self.priorities = {}
        self.shm_removed = []
        (self.out_dir / 'logs').mkdir(parents=True, exist_ok=True)

    def start(self, node, nice=0, fifo=None):
        """Start ``node``; ``nice`` > 0 lowers its CPU priority (the recorder: see docs/graph.md);
        ``fifo`` (a SCHED_FIFO level) or ``nice`` < 0 raise it where the system allows (else the
        next of them, else the default priority). :attr:`priorities` records what the process
        got, and :attr:`priority_refused` the nodes that got less than asked."""
        log = open(self.out_dir / 'logs' / f'{node}.log', 'wb')
        what = ['composed', ','.join(COMPOSED[node])] if node in COMPOSED else [node]
        if node == 'heli_sim' and self.world:
            what = ['composed', ','.join(WORLD)]
        cmd = ['bash', str(workspace() / 'scripts' / 'node.sh'), *what, '--ros-args',
               '--params-file', str(self.params_file)]
        env = self.env
        if self.mode == 'realtime':
            env = realtime_transport_env(env)
        if self.mode == 'realtime' and node != 'recorder':
            env = dict(REALTIME_ENV, **env)
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                env=env, start_new_session=True,
                                pass_fds=tuple(fh.fileno() for fh in _DOMAIN_LOCK),
                                preexec_fn=(lambda: _set_priority(fifo, nice))
                                if (nice or fifo) else None)
        proc.log_file = log
        self.procs[node] = proc
        got = process_priority(proc.pid)      # set before exec: Popen returns after the exec
        self.priorities[node] = got
        asked = f'SCHED_FIFO {fifo}' if fifo else (f'nice {nice}' if nice < 0 else None)
        if asked is not None and got != asked:
            self.priority_refused.append(node)
        return proc

    def start_all(self, record=True):
        """Start the recorder (and wait until it is ready), then every other node, simulator last.

        Raises
        ------
        RuntimeError
            If the recorder did not come up (its log is in the message).
        """
        from heli_graph import remove_abandoned_shm_ports
        # a node killed at the wrong moment of an earlier run can leave a shared-memory port that
        # makes every later participant of its domain hang (heli_graph.remove_abandoned_shm_ports)
        self.shm_removed = remove_abandoned_shm_ports()
        if record:
            self._start_recorder()
        policy = realtime_priority_policy(self.env) if self.mode == 'realtime' else 'none'
        names = (list(COMPOSED) + ['heli_sim']) if self.compose else list(NODES[1:])
        if self.world:
            names.remove('environment')
        for name in names:
            self.start(name, nice=group_priority(name, REALTIME_NICE) if policy != 'none' else 0,
                       fifo=group_priority(name, REALTIME_FIFO) if policy == 'fifo' else None)

    def describe(self):
        """The mode and the layout: 'lockstep, composed: ...' (the processes with their nodes) or
        'realtime, a process per node' (--separate)."""
        if self.world:
            return (f'{self.mode}, composed: {self.label("flight_computer")}; '
                    f'{self.label("heli_sim")}')
        return self.mode + (', composed: ' + '; '.join(self.label(g) for g in COMPOSED)
                            if self.compose else ', a process per node')

    def label(self, name):
        """A process's name for messages: the node, or the group with its nodes."""
        if name == 'heli_sim' and self.world:
            return f'heli_sim ({", ".join(WORLD)})'
        return f'{name} ({", ".join(COMPOSED[name])})' if name in COMPOSED else name

    def start_notes(self, prog):
        """What the user should know about how :meth:`start_all` went (lines to print)."""
        notes = []
        if self.shm_removed:
            notes.append(f'{prog}: removed {len(self.shm_removed)} abandoned Fast DDS shared-memory '
                         f'file(s) left by a killed process ({", ".join(self.shm_removed)})')
        if self.mode == 'realtime':
            got = ', '.join(f'{self.label(n)} {self.priorities.get(n)}' for n in self.procs)
            notes.append(f'{prog}: realtime priorities: {got}')
        if self.priority_refused:
            notes.append(f'{prog}: {", ".join(self.priority_refused)}: less than the asked '
                         'realtime priority (SCHED_FIFO needs root, CAP_SYS_NICE or RLIMIT_RTPRIO; '
                         'a negative nice root or CAP_SYS_NICE): deadlines may slip on a busy '
                         'machine (docs/graph.md)')
        return notes

    def _start_recorder(self):
        """Start the recorder and wait for 'recorder ready'; a recorder still running but not ready
        within ``RECORDER_HANG_S`` is killed and started once more (its log, with the stacks its
        start-up watchdog wrote, kept as ``recorder.hung.log``). Seen in clean-clone test runs,
        about once per full run: a recorder that stayed silent until it was killed, on a quiet
        machine (docs/testing.md). A recorder that exits with an error is not retried."""
        fifo = None
        if self.mode == 'realtime' and realtime_priority_policy(self.env) == 'fifo':
            fifo = RECORDER_FIFO
        for attempt in (1, 2):
            self.start('recorder', nice=RECORDER_NICE, fifo=fifo)
            # a hang guard, not a speed bound: a recorder at nice 10 on a saturated machine has
            # been seen to take tens of seconds (clean-clone run beside other test runs)
            wait = RECORDER_HANG_S if attempt == 1 else 2 * RECORDER_HANG_S
            if self.wait_for_line('recorder', 'recorder ready', wait):
                return
            proc = self.procs['recorder']
            bag = self.out_dir / 'bag'
            if attempt == 2 or proc.poll() is not None or (bag.exists() and any(bag.iterdir())):
                break
            self.stop('recorder', timeout_s=2.0)
            log = self.out_dir / 'logs' / 'recorder.log'
            log.replace(log.with_name('recorder.hung.log'))
            if bag.exists():
                bag.rmdir()
        raise RuntimeError(f'the recorder did not start:\n{self.log_text("recorder")}')

    def log_text(self, node):
        return (self.out_dir / 'logs' / f'{node}.log').read_text(errors='replace')

    def wait_for_line(self, node, text, timeout_s):
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline:
            if text in self.log_text(node):
                return True
            if self.procs[node].poll() is not None:
                return False
            time.sleep(0.05)
        return False

    def wait_until_stepping(self, hang_guard_s=None):
        """Wait until the simulator steps (its first ``progress:`` line); returns None, or what
        went wrong: the simulator exited first (its error lines), another node died first, or
        (the hang guard, default its startup timeout + 60 s) it never started."""
        sim = self.procs['heli_sim']
        deadline = time.monotonic() + (hang_guard_s or STARTUP_TIMEOUT_S + 60.0)
        while time.monotonic() < deadline:
            text = self.log_text('heli_sim')
            if 'progress:' in text:
                return None
            if sim.poll() is not None:
                errors = '\n'.join(ln for ln in text.splitlines() if 'ERROR' in ln) or text[-2000:]
                return (f'heli_sim exited with status {sim.returncode} before its first step; every '
                        f'node of this run is stopped:\n{errors}')
            dead = self.dead()
            if dead:
                name, code = dead[0]
                tail = '\n'.join(self.log_text(name).splitlines()[-15:])
                return (f'node {self.label(name)} exited with status {code} before the simulator '
                        f'stepped; every node of this run is stopped. Its log ends with:\n{tail}')
            time.sleep(0.1)
        return (f'heli_sim did not step within {hang_guard_s or STARTUP_TIMEOUT_S + 60.0:g} s; '
                'every node of this run is stopped')

    def refused(self):
        """Whether the simulator refused to start (another simulator on the domain)."""
        return 'refusing to start' in self.log_text('heli_sim') or \
            'started before this one, steps on' in self.log_text('heli_sim')

    def set_aside_foreign_bag(self):
        """After a refusal: the run's bag holds only what the OTHER run published (this run's
        simulator never stepped), so it is moved to ``OUT/bag.other_run`` where no analysis
        takes it for this run's; returns a sentence saying so ('' if there was no bag)."""
        bag = self.out_dir / 'bag'
        if not self.refused() or not bag.exists():
            return ''
        target = self.out_dir / 'bag.other_run'
        if target.exists():
            import shutil
            shutil.rmtree(target)
        bag.replace(target)
        return (f'\n{bag} held only the other run\'s messages (this run never stepped): moved to '
                f'{target}, not analysed')

    def input_counts(self):
        """``{node: counts}`` from each node's last ``input counts:`` log line (what it refused)."""
        import re
        out = {}
        for name in self.procs:
            if name == 'recorder' or (name == 'heli_sim' and not self.world):
                continue    # the world process's log also holds its hosted nodes' lines
            try:
                text = self.log_text(name)
            except OSError:
                continue
            for m in re.finditer(r'\[([^\]\[]+)\]: input counts: (\{.*\})', text):
                try:
                    out[m.group(1)] = json.loads(m.group(2))
                except ValueError:
                    pass
        return out

    def dead(self):
        """Nodes that exited (name, code), in start order, the simulator excluded."""
        return [(n, p.returncode) for n, p in self.procs.items()
                if n != 'heli_sim' and p.poll() is not None]

    def cpu_seconds(self, node):
        """User + system CPU time of a running node so far (Linux /proc), s; None if gone."""
        proc = self.procs.get(node)
        return None if proc is None else process_cpu_s(proc.pid)

    def stop(self, node, timeout_s=10.0):
        proc = self.procs.get(node)
        if proc is None:
            return None
        if proc.poll() is None:
            try:
                os.killpg(proc.pid, signal.SIGINT)
            except ProcessLookupError:
                pass
            try:
                proc.wait(timeout_s)
            except subprocess.TimeoutExpired:
                pass
        try:
            os.killpg(proc.pid, signal.SIGKILL)  # whatever is left of its group
        except (ProcessLookupError, PermissionError):
            pass
        proc.wait()
        proc.log_file.close()
        return proc.returncode

    def stop_all(self):
        for node in reversed(list(self.procs)):     # the simulator first, the recorder last
            if node == 'recorder':
                recorder_catch_up(self.procs[node].pid)
            self.stop(node)


def process_cpu_s(pid):
    """User + system CPU of process ``pid`` (every thread) so far, s; None if it is gone.

    ``pid`` may also name one thread as ``'PID/task/TID'`` (its own CPU only)."""
    try:
        fields = pathlib.Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    except (OSError, IndexError):
        return None
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def recorder_catch_up(pid, idle_s=RECORDER_IDLE_S, most_s=RECORDER_CATCH_UP_S):
    """Wait (at most ``most_s``) until the recorder ``pid`` is idle: its CPU time grew by less
    than 2 % of ``idle_s`` over ``idle_s``. Called once every other node has stopped: what is
    still queued for it is final, and its SIGINT drain (0.5 s) would cut a longer backlog.
    Returns the seconds waited."""
    t0 = time.monotonic()
    last = process_cpu_s(pid)
    while last is not None and time.monotonic() - t0 < most_s:
        time.sleep(idle_s)
        now = process_cpu_s(pid)
        if now is None or now - last < 0.02 * idle_s:
            break
        last = now
    return time.monotonic() - t0


def final_status(out_dir):
    """The simulator's final status (the JSON of its ``finished:`` log line) of a run, or None."""
    log = pathlib.Path(out_dir) / 'logs' / 'heli_sim.log'
    lines = [ln for ln in log.read_text(errors='replace').splitlines() if 'finished:' in ln] \
        if log.exists() else []
    if not lines:
        return None
    return json.loads(lines[-1][lines[-1].index('finished:') + len('finished:'):])


def check_coverage(out_dir, echo=print, prog='run_experiment'):
    """Check the run's bag against the steps the simulator flew (its final status); print the result.

    Every per-step topic of the simulator must hold every step 0 .. the final ``step``; the other
    recorded topics must have no silence longer than :data:`heli_sim_pkg.recording.bag.GAP_MIN_S` or 5 of
    their periods (:func:`heli_sim_pkg.recording.bag.topic_coverage`). Returns True (complete), False (an
    error was printed, naming each incomplete topic and its sim-time gaps) or None (nothing to
    check: no bag, or no final status in ``OUT/logs/heli_sim.log``, which is said).
    """
    from ..recording.bag import bag_stamps, topic_coverage
    out_dir = pathlib.Path(out_dir)
    bag = out_dir / 'bag'
    if not (bag / 'metadata.yaml').exists():
        if bag.exists():
            echo(f'{prog}: ERROR: {bag} has no metadata.yaml (the recorder did not close it; '
                 f'scripts/recover_bag.py {bag} recovers what was written)')
            return False
        return None
    status = final_status(out_dir)
    last = None if status is None else status.get('published_step', status.get('step'))
    if last is None:
        echo(f'{prog}: bag coverage not checked: no final status in {out_dir / "logs" / "heli_sim.log"}')
        return None
    try:
        params = yaml.safe_load((out_dir / 'params.yaml').read_text())
        rate = float(params['heli_sim']['ros__parameters']['state_rate_hz'])
        stamps = bag_stamps(bag)
    except (OSError, KeyError, TypeError, ValueError) as exc:
        echo(f'{prog}: ERROR: bag coverage cannot be checked: {exc}')
        return False
    sim = params['heli_sim']['ros__parameters']
    # /heli/odom at a lower viewer rate (realtime) is checked for gaps, not for every step
    thinned = ('/heli/odom',) if float(sim.get('viewer_rate_hz', 0.0) or 0.0) > 0 else ()
    cov = topic_coverage(stamps, round(1e9 / rate), int(last), not_per_step=thinned)
    mode = params['heli_sim']['ros__parameters'].get('mode', 'lockstep')
    (out_dir / 'coverage.json').write_text(json.dumps(cov, indent=1))
    if cov['complete']:
        echo(f'{prog}: bag complete: every recorded topic covers the {cov["steps"]} steps flown '
             f'({sum(c["messages"] for c in cov["topics"].values())} messages checked)')
        return True
    from ..recording.bag import STEP_TOPICS
    if mode == 'realtime' and not any(cov['topics'][t]['gaps_s'] for t in STEP_TOPICS
                                      if t in cov['topics']):
        # every state recorded: the recorder kept up (its queues would have lost states too);
        # a realtime node that is starved answers only the newest state, so this is its silence
        echo(f'{prog}: WARNING: the recorder got every state of the {cov["steps"]} steps flown, '
             'but these nodes\' topics were silent (realtime: a node starved of CPU answers the '
             'newest state only; docs/recording.md, "Coverage check"):')
        for line in cov['problems']:
            echo(f'  {line}')
        return True
    echo(f'{prog}: ERROR: the bag is incomplete: messages of the steps flown (0..{cov["steps"] - 1}) '
         'are missing (not recorded; in realtime a node\'s topic may also not have been sent; '
         'docs/recording.md, "Coverage check"):')
    for line in cov['problems']:
        echo(f'  {line}')
    from ..recording.bag import unfinished_splits
    if unfinished_splits(bag):
        echo(f'{prog}: the recorder did not finish its last split (killed?): '
             f'scripts/recover_bag.py {bag} recovers what it had written out')
    return False


def default_compose(mode, compose=None):
    """The layout a run gets: ``compose`` if given (``'world'``, True: composed, False: a process
    per node), else in lockstep composed (docs/graph.md, "Composition") and in realtime the world
    layout (:data:`WORLD`: issue 29, three processes; "The world process")."""
    if compose == 'world':
        return compose
    if compose is None:
        return 'world' if mode == 'realtime' else True
    return bool(compose)


def prepare_graph(scenario, controller_type, mode, out_dir, storage='mcap', record=True,
                  duration_s=None, run_id='', compose=None):
    """Check ``out_dir`` (its bag directory must be new), write ``OUT/params.yaml``; a Graph to start.

    ``duration_s`` overrides the scenario's duration for the simulator (0: until stopped);
    ``run_id`` (default none) tags every message of the run (:func:`node_parameters`);
    ``compose`` runs the answering nodes as the two processes of ``COMPOSED``; ``'world'`` the
    flight computer and the simulator's process with the environment's nodes (:data:`WORLD`);
    ``False`` gives every node a process of its own; ``None`` (the default): :func:`default_compose`.
    """
    out_dir = pathlib.Path(out_dir)
    bag_dir = out_dir / 'bag'
    if bag_dir.exists() and any(bag_dir.iterdir()):
        raise ValueError(f'{bag_dir} already exists and is not empty: choose another --out')
    if mode == 'realtime':
        realtime_priority_policy()          # a bad HELI_REALTIME_PRIORITY: refused before any node
        realtime_transport_env(os.environ)  # a bad HELI_REALTIME_TRANSPORT: the same
    out_dir.mkdir(parents=True, exist_ok=True)
    params = node_parameters(scenario, controller_type, mode, bag_dir, storage, record, run_id)
    if duration_s is not None:
        params['heli_sim']['duration_s'] = float(duration_s)
    write_params_file(params, out_dir / 'params.yaml')
    return Graph(out_dir, out_dir / 'params.yaml', dict(os.environ), mode,
                 default_compose(mode, compose))


def run(scenario, controller_type, mode, out_dir, storage='mcap', echo=print, record=True,
        run_id='', compose=None):
    """Run the graph; returns the exit status (0: the scenario ran to its end and the bag holds it).

    ``record=False`` runs without the recorder (benchmarks of the graph alone); ``run_id``: see
    :func:`node_parameters`; ``compose``: :func:`prepare_graph`. After the nodes stopped the bag's
    coverage is checked (:func:`check_coverage`): a bag that misses messages of the steps flown
    turns a status 0 into :data:`EXIT_INCOMPLETE_BAG`.
    """
    status = _run(scenario, controller_type, mode, out_dir, storage, echo, record, run_id, compose)
    if record and status in (0, 130) and check_coverage(out_dir, echo) is False and status == 0:
        status = EXIT_INCOMPLETE_BAG
    return status


def _run(scenario, controller_type, mode, out_dir, storage='mcap', echo=print, record=True,
         run_id='', compose=None):
    out_dir = pathlib.Path(out_dir)
    bag_dir = out_dir / 'bag'
    graph = prepare_graph(scenario, controller_type, mode, out_dir, storage, record,
                          run_id=run_id, compose=compose)

    stop = []

    def on_signal(signum, _frame):
        stop.append(signum)

    old = {s: signal.signal(s, on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
    wall0 = time.monotonic()
    status = 1
    refused = False
    try:
        try:
            graph.start_all(record)
        except RuntimeError as exc:
            echo(f'run_experiment: {exc}')
            return 1
        echo(f'run_experiment: {scenario.name} with {controller_type} ({graph.describe()}), '
             f'{scenario.duration_s:g} s of sim time'
             + (f', run id {run_id}' if run_id else '') + f'; logs in {out_dir / "logs"}')
        for line in graph.start_notes('run_experiment'):
            echo(line)
        sim = graph.procs['heli_sim']
        printed = 0
        while sim.poll() is None and not stop:
            dead = graph.dead()
            if dead:
                name, code = dead[0]
                echo(f'run_experiment: node {graph.label(name)} exited with status {code} before the end of the '
                     f'run; its log ({out_dir / "logs" / (name + ".log")}) ends with:')
                echo('\n'.join(graph.log_text(name).splitlines()[-15:]))
                return 1
            lines = [ln for ln in graph.log_text('heli_sim').splitlines() if 'progress:' in ln]
            for ln in lines[printed:]:
                echo('  ' + ln[ln.index('progress:'):])
            printed = len(lines)
            time.sleep(0.2)
        if stop:
            echo(f'run_experiment: interrupted (signal {stop[0]}): stopping every node')
            status = 130
            return status
        status = sim.returncode
        cpu = {n: graph.cpu_seconds(n) for n in graph.procs if n != 'heli_sim'}
        cpu = {n: c for n, c in cpu.items() if c is not None}
        if cpu:
            echo('run_experiment: CPU time per process (s): ' +
                 ', '.join(f'{n} {c:.2f}' for n, c in cpu.items()))
        if status != 0:
            echo('run_experiment: heli_sim stopped with an error:')
            echo('\n'.join(ln for ln in graph.log_text('heli_sim').splitlines() if 'ERROR' in ln))
            refused = graph.refused()
        else:
            data = final_status(out_dir)
            if data:
                echo(f'run_experiment: finished {data["sim_time_s"]:.2f} s of sim time in '
                     f'{time.monotonic() - wall0:.1f} s wall (graph real-time factor '
                     f'{data["realtime_factor"]:.2f}); missed commands {data["missed_commands"]}, '
                     f'late {data["late_commands"]}, rejected: commands {data["rejected_commands"]}, '
                     f'disturbances {data["rejected_disturbances"]}, untagged messages '
                     f'{data.get("untagged_messages", 0)}, other runs\' {data["foreign_messages"]}; '
                     f'other /heli/state publishers seen {data["other_state_publishers"]}')
        return status
    finally:
        graph.stop_all()
        for s, h in old.items():
            signal.signal(s, h)
        refusals = {n: {k: v for k, v in c.items() if v} for n, c in graph.input_counts().items()}
        refusals = {n: c for n, c in refusals.items() if c}
        if refusals:
            echo('run_experiment: inputs refused by the other nodes: ' + '; '.join(
                f'{n} ' + ', '.join(f'{k} {v}' for k, v in sorted(c.items()))
                for n, c in refusals.items()))
        if refused:
            note = graph.set_aside_foreign_bag()
            if note:
                echo('run_experiment: ' + note.strip())
        elif bag_dir.exists():
            echo(f'run_experiment: bag: {bag_dir}')


def start_background(scenario, controller_type, mode, out_dir, storage='mcap', record=True,
                     duration_s=None, echo=print, run_id='', compose=None):
    """Start the graph and return at once (scripts/start_graph.sh); :func:`stop_background` stops it.

    Every node runs in a session of its own, so the graph outlives the shell that started it. The
    process ids go to ``OUT/graph.json``. ``duration_s`` overrides the scenario's (0: the simulator
    runs until stopped).
    """
    out_dir = pathlib.Path(out_dir)
    if (out_dir / 'graph.json').exists():
        raise ValueError(f'{out_dir / "graph.json"} exists: a graph of that directory may still run '
                         f'(scripts/stop_graph.sh {out_dir})')
    graph = prepare_graph(scenario, controller_type, mode, out_dir, storage, record, duration_s,
                          run_id, compose)
    try:
        graph.start_all(record)
    except RuntimeError:
        graph.stop_all()
        raise
    (out_dir / 'graph.json').write_text(json.dumps({n: p.pid for n, p in graph.procs.items()}))
    # the graph runs once the simulator steps; one that refuses to start (another simulator on
    # the domain), or a node that dies first, stops every node it started, and says so
    problem = graph.wait_until_stepping()
    if problem:
        graph.stop_all()
        (out_dir / 'graph.json').unlink()
        raise RefusedRun(problem + graph.set_aside_foreign_bag())
    for proc in graph.procs.values():
        proc.log_file.close()
    start_supervisor(out_dir, graph.env)
    echo(f'start_graph: {scenario.name} with {controller_type} ({graph.describe()}) running in the background '
         f'(ROS_DOMAIN_ID={os.environ.get("ROS_DOMAIN_ID", "0")}'
         + (f', run id {run_id}' if run_id else '') + f'); logs in {out_dir / "logs"}')
    for line in graph.start_notes('start_graph'):
        echo(line)
    echo(f'start_graph: stop it with: scripts/stop_graph.sh {out_dir}')
    return out_dir


SUPERVISE_POLL_S = 0.2
"""How often a background graph's supervisor looks whether its simulator still runs, s."""


def start_supervisor(out_dir, env):
    """Start the supervisor of a background graph (:func:`supervise`), in a session of its own;
    its pid goes to ``OUT/supervisor.pid`` (stop_graph.sh stops it first), its log to
    ``OUT/logs/supervisor.log``."""
    out_dir = pathlib.Path(out_dir)
    log = open(out_dir / 'logs' / 'supervisor.log', 'wb')
    try:
        proc = subprocess.Popen([sys.executable, '-m', 'heli_sim_pkg.run.experiment', '--supervise',
                                 str(out_dir)], stdout=log, stderr=subprocess.STDOUT,
                                stdin=subprocess.DEVNULL, env=env, start_new_session=True)
    finally:
        log.close()
    (out_dir / 'supervisor.pid').write_text(str(proc.pid))
    return proc


def simulator_exit(out_dir):
    """How a background graph's simulator ended, from its log: None (a clean end: its
    ``finished:`` line and no ``stopped:`` error), else the reason (its error line, or that it
    left no final status: killed)."""
    log = pathlib.Path(out_dir) / 'logs' / 'heli_sim.log'
    text = log.read_text(errors='replace') if log.exists() else ''
    stopped = [ln.split('stopped: ', 1)[1] for ln in text.splitlines() if 'stopped: ' in ln]
    if stopped:
        return stopped[-1]
    if final_status(out_dir) is None:
        return 'it exited without a final status (killed, or it crashed)'
    return None


def supervise(out_dir, poll_s=SUPERVISE_POLL_S, echo=print):
    """The supervisor of a graph started by :func:`start_background` (issue 29): wait until its
    simulator exits; if it stopped with an error or without a final status, stop every other node
    the way stop_graph.sh does (SIGINT, the recorder last once it has caught up, SIGKILL after
    10 s), so no node is left at SCHED_FIFO waiting for states that never come. A clean end (the
    run's duration flown, or the simulator stopped by a signal) leaves the graph to stop_graph.sh,
    as before. Ends on its own when ``OUT/graph.json`` is gone (stop_graph.sh ran). Returns 0."""
    out_dir = pathlib.Path(out_dir)
    path = out_dir / 'graph.json'
    try:
        pids = json.loads(path.read_text())
    except (OSError, ValueError) as exc:
        echo(f'supervisor: no graph to watch ({exc})')
        return 0
    sim = pids.get('heli_sim')
    while path.exists() and sim is not None and _alive(sim):
        time.sleep(poll_s)
    if not path.exists():
        return 0
    reason = simulator_exit(out_dir)
    if reason is None:
        echo('supervisor: heli_sim ended cleanly; the other nodes wait for scripts/stop_graph.sh')
        return 0
    rest = {n: p for n, p in pids.items() if n != 'heli_sim'}
    echo(f'supervisor: heli_sim stopped with an error ({reason}): stopping '
         f'{", ".join(n for n in rest if _alive(rest[n])) or "nothing (every node gone)"}')
    killed = _stop_pids(rest)
    echo('supervisor: the graph is down' + (f' (killed: {", ".join(killed)})' if killed else '')
         + f'; scripts/stop_graph.sh {out_dir} checks the bag')
    return 0


def _stop_pids(pids, timeout_s=10.0):
    """SIGINT to each node of ``{name: pid}`` in reverse start order (the recorder last, once it
    has caught up), SIGKILL to its process group after ``timeout_s``; the names killed."""
    killed = []
    for node in reversed(list(pids)):    # graph.json keeps the start order: the simulator first
        pid = pids.get(node)
        if pid is None or not _alive(pid):
            continue
        if node == 'recorder':
            recorder_catch_up(pid)
        try:
            os.killpg(pid, signal.SIGINT)
        except ProcessLookupError:
            continue
        deadline = time.monotonic() + timeout_s
        while _alive(pid) and time.monotonic() < deadline:
            time.sleep(0.05)
        if _alive(pid):
            killed.append(node)
        try:
            os.killpg(pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
    return killed


class RefusedRun(RuntimeError):
    """The graph did not start (the simulator refused, or a node died first): every node stopped."""


def _alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    try:  # a zombie (our own child, not yet reaped) counts as gone
        return pathlib.Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()[0] != 'Z'
    except OSError:
        return False


def stop_background(out_dir, timeout_s=10.0, echo=print):
    """Stop a graph started by :func:`start_background`: SIGINT to each node, the recorder last.

    A node still running after ``timeout_s`` gets SIGKILL (its whole process group). Returns the
    names of the nodes that had to be killed.
    """
    out_dir = pathlib.Path(out_dir)
    path = out_dir / 'graph.json'
    if not path.exists():
        raise ValueError(f'{path} not found: no graph was started with --out {out_dir}')
    pids = json.loads(path.read_text())
    _stop_supervisor(out_dir)
    killed = _stop_pids(pids, timeout_s)
    path.unlink()
    echo(f'stop_graph: stopped the graph of {out_dir}' + (f' (killed: {", ".join(killed)})' if killed else ''))
    return killed


def _stop_supervisor(out_dir):
    """Stop the supervisor of a background graph (it would otherwise see the simulator go)."""
    path = pathlib.Path(out_dir) / 'supervisor.pid'
    try:
        pid = int(path.read_text())
    except (OSError, ValueError):
        return
    if _alive(pid):
        try:
            os.kill(pid, signal.SIGTERM)
        except ProcessLookupError:
            pass
        deadline = time.monotonic() + 5.0
        while _alive(pid) and time.monotonic() < deadline:
            time.sleep(0.02)
    path.unlink(missing_ok=True)


class DomainInUse(RuntimeError):
    """The ROS_DOMAIN_ID asked for is held by another run on this machine (its lock)."""


def _lineage():
    """This process and its ancestors."""
    pids, pid = set(), os.getpid()
    while pid > 1 and pid not in pids:
        pids.add(pid)
        try:
            pid = int(pathlib.Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            break
    return pids


def lock_holders(path):
    """``{pid: command line}`` of the processes that have ``path`` open (Linux /proc), but this one."""
    path = os.path.realpath(path)
    found = {}
    for entry in os.listdir('/proc'):
        if not entry.isdigit() or int(entry) == os.getpid():
            continue
        try:
            for fd in os.listdir(f'/proc/{entry}/fd'):
                if os.readlink(f'/proc/{entry}/fd/{fd}') == path:
                    cmd = pathlib.Path(f'/proc/{entry}/cmdline').read_bytes()
                    found[int(entry)] = cmd.replace(b'\0', b' ').decode(errors='replace').strip()
                    break
        except OSError:
            continue
    return found


def lock_domain(domain):
    """Take the lock of ``ROS_DOMAIN_ID=domain`` (the one :func:`heli_graph.claim_domain_id`
    takes), for a run that was given its domain.

    Returns the open lock file (held by this process and the nodes it starts), or None when the
    lock is held by this process's own lineage (the test, the demo or the script that set
    ROS_DOMAIN_ID and holds the domain for its runs).

    Raises
    ------
    DomainInUse
        When another run on this machine holds it: the message names the domain and the
        processes holding it.
    """
    import fcntl

    from heli_graph import DOMAIN_LOCK_DIR
    os.makedirs(DOMAIN_LOCK_DIR, exist_ok=True)
    path = os.path.join(DOMAIN_LOCK_DIR, f'{domain}.lock')
    fh = open(path, 'w')
    try:
        fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        return fh
    except OSError:
        fh.close()
    holders = lock_holders(path)
    if set(holders) & _lineage():
        return None
    def short(cmd):   # 'python .../lib/heli_sim_pkg/recorder --ros-args ...' -> 'recorder'
        words = cmd.split()
        prog = next((w for w in words[1:] if '/' in w), words[0] if words else '?')
        return os.path.basename(prog)
    named = ', '.join(f'pid {pid} ({short(cmd)})' for pid, cmd in sorted(holders.items())[:6])
    raise DomainInUse(f'ROS_DOMAIN_ID={domain} is in use by another run on this machine (its lock '
                      f'{path} is held by {named or "a process of another user"}): refusing to '
                      'start, no node started. Stop that run (scripts/stop_graph.sh DIR), or unset '
                      'ROS_DOMAIN_ID to get a free domain')


def choose_domain(echo=print, prog='run_experiment'):
    """Give the run a ROS_DOMAIN_ID of its own, or lock the one the environment sets.

    Unset: a free domain is claimed with :func:`heli_graph.claim_domain_id` (a lock under /tmp
    held by this process and the nodes it starts), so two runs on one machine never share a
    domain by accident. Set (as run_demo.sh and the tests do): that domain's lock is taken the
    same way (:func:`lock_domain`); held by another run on this machine, the run is refused
    before any node starts (:class:`DomainInUse`); held by this process's parent (the demo, a
    test) it is used. A second simulator that no lock knows of (another machine, a hand-started
    one) is refused by heli_sim itself (docs/graph.md, "Isolation").
    """
    if os.environ.get('ROS_DOMAIN_ID'):
        text = os.environ['ROS_DOMAIN_ID'].strip()
        if not text.isdigit():
            raise DomainInUse(f'ROS_DOMAIN_ID={text!r} is not a domain id (a whole number)')
        lock = lock_domain(int(text))
        if lock is not None:
            _DOMAIN_LOCK.append(lock)
        return int(text)
    from heli_graph import claim_domain_id
    domain, lock = claim_domain_id()
    _DOMAIN_LOCK.append(lock)
    os.environ['ROS_DOMAIN_ID'] = str(domain)
    echo(f'{prog}: ROS_DOMAIN_ID={domain} (free on this machine; set ROS_DOMAIN_ID to choose)')
    return domain


def main(argv=None):
    args = sys.argv[1:] if argv is None else list(argv)
    # start_graph.sh is this program with --background: its messages name it
    prog = 'start_graph' if '--background' in args else 'run_experiment'
    ap = argparse.ArgumentParser(
        prog=f'{prog}.sh',
        description='Run a scenario through the real ROS 2 graph and record it to a rosbag2 bag.')
    ap.add_argument('--list', action='store_true', help='list the named scenarios and exit')
    ap.add_argument('--scenario', help='scenario name (see --list) or path of a scenario YAML')
    ap.add_argument('--controller', choices=CONTROLLERS, default='feso_smc')
    ap.add_argument('--mode', choices=MODES, default='lockstep')
    ap.add_argument('--out', help='output directory (default results/<scenario>_<controller>_<mode>)')
    ap.add_argument('--storage', choices=('mcap', 'sqlite3'), default='mcap')
    ap.add_argument('--no-analysis', action='store_true', help='do not analyse the bag (metrics, figures, report)')
    ap.add_argument('--background', action='store_true',
                    help='start the graph and return (scripts/start_graph.sh); no analysis')
    ap.add_argument('--duration', type=float, help='with --background: sim duration, s (0: until stopped)')
    ap.add_argument('--no-record', action='store_true', help='with --background: no recorder')
    ap.add_argument('--run-id', default=None, metavar='ID',
                    help='tag every message of the run with ID (default: 8 random hex digits, '
                         "printed; '' for untagged messages): nodes of other runs on the same "
                         'domain are ignored and counted (docs/graph.md, "Run ids")')
    ap.add_argument('--stop', metavar='DIR', help='stop the background graph of DIR (scripts/stop_graph.sh)')
    layout = ap.add_mutually_exclusive_group()
    layout.add_argument('--compose', dest='compose', action='store_const', const=True, default=None,
                        help='run trajectory+disturbance and position+attitude controller as two '
                             'processes, each still its own node (the default in lockstep: fewer '
                             'wake-ups and CPU on few cores; in realtime each process at its '
                             'nodes\' highest priority; docs/graph.md, "Composition")')
    layout.add_argument('--world', dest='compose', action='store_const', const='world',
                        help='composed, and the simulator\'s process hosts trajectory and '
                             'disturbance too: three processes (the default in realtime; '
                             'docs/graph.md, "The world process")')
    layout.add_argument('--separate', dest='compose', action='store_const', const=False,
                        help='every node a process of its own (in realtime each at its own '
                             'SCHED_FIFO tier)')
    ap.add_argument('--supervise', metavar='DIR', help=argparse.SUPPRESS)  # start_background's
    opts = ap.parse_args(args)
    if opts.supervise:
        return supervise(opts.supervise)
    if opts.stop:
        try:
            stop_background(opts.stop)
        except ValueError as exc:
            print(f'stop_graph: {exc}', file=sys.stderr)
            return 2
        # the bag against the steps flown: an incomplete one is an error (docs/recording.md)
        return EXIT_INCOMPLETE_BAG if check_coverage(opts.stop, prog='stop_graph') is False else 0
    if opts.list:
        for name, desc in list_scenarios():
            print(f'{name:28s} {desc}')
        return 0
    if not opts.scenario:
        ap.error('--scenario is required (or --list)')
    try:
        scenario = load_scenario(opts.scenario)
    except ScenarioError as exc:
        print(f'{prog}: invalid scenario: {exc}', file=sys.stderr)
        return 2
    out = opts.out or str(workspace() / 'results' / f'{scenario.name}_{opts.controller}_{opts.mode}')
    run_id = new_run_id() if opts.run_id is None else opts.run_id
    try:
        if run_id:
            graph_check_run_id(run_id)
    except ValueError as exc:
        print(f'{prog}: {exc}', file=sys.stderr)
        return 2
    try:
        choose_domain(prog=prog)
    except DomainInUse as exc:
        print(f'{prog}: {exc}', file=sys.stderr)
        return 2
    if opts.background:
        try:
            start_background(scenario, opts.controller, opts.mode, out, opts.storage,
                             not opts.no_record, opts.duration, run_id=run_id, compose=opts.compose)
        except RefusedRun as exc:
            print(f'start_graph: {exc}', file=sys.stderr)
            return 1
        except (ValueError, RuntimeError) as exc:
            print(f'start_graph: {exc}', file=sys.stderr)
            return 2
        return 0
    try:
        status = run(scenario, opts.controller, opts.mode, out, opts.storage, run_id=run_id,
                     compose=opts.compose)
    except ValueError as exc:
        print(f'run_experiment: {exc}', file=sys.stderr)
        return 2
    if status == 0 and not opts.no_analysis:
        from ..analysis.cli import analyze_to    # in process: no call into the source tree
        status = analyze_to([str(pathlib.Path(out) / 'bag')], str(pathlib.Path(out) / 'analysis'))
        if status == 0:
            print(f'run_experiment: metrics and figures in {pathlib.Path(out) / "analysis"}')
    return status


if __name__ == '__main__':
    sys.exit(main())
