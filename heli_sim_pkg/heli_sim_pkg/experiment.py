"""Run one scenario through the real node graph, recorded to a bag (lockstep: the answering nodes
composed into two processes, :data:`COMPOSED`, unless ``--separate``; realtime: a process per node).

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

from .bag import RECORDED_TOPICS
from .inprocess import resolve_rates
from .scenario import ScenarioError, list_scenarios, load_scenario

CONTROLLERS = CONTROLLER_TYPES
MODES = ('lockstep', 'realtime')
# Start order (the recorder first, the simulator last) and stop order (the reverse, recorder last).
# The recorder is off the lockstep chain: at a lower priority it takes the CPU the chain leaves
# idle while it waits for answers, and catches up from the publishers' history (depth 1000).
RECORDER_NICE = 10
RECORDER_HANG_S = 60.0   # a recorder silent this long is restarted once (Graph._start_recorder)
# The lock of the domain this run claimed (choose_domain): handed to every node process, so that
# a background graph holds its domain until its last node exits.
_DOMAIN_LOCK = []
NODES = ('recorder', 'trajectory', 'disturbance', 'attitude_controller', 'position_controller',
         'heli_sim')
# Lockstep's default layout (--separate: a process per node): the answering nodes in two
# processes, each node still its own node with its topics and parameters
# (heli_sim_pkg.composed_node; docs/graph.md, "Composition")
COMPOSED = {'environment': ('trajectory', 'disturbance'),
            'flight_computer': ('attitude_controller', 'position_controller')}


def workspace():
    return pathlib.Path(os.environ.get('HELI_WS') or pathlib.Path(__file__).resolve().parents[2])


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
    controller = {'controller_type': controller_type, 'gains': sc.gains,
                  'state_rate_hz': r['state_rate_hz'], 'mode': mode}
    params = {
        'heli_sim': sim,
        'trajectory': {'trajectory': json.dumps(sc.to_dict()['trajectory']),
                       'initial_position_ned': start, 'initial_yaw_deg': yaw, 'mode': mode},
        'disturbance': {'disturbances': json.dumps(sc.to_dict()['disturbances']), 'seed': int(sc.seed),
                        'duration_s': float(sc.duration_s), 'mode': mode},
        'position_controller': dict(controller, position_rate_hz=r['position_rate_hz']),
        'attitude_controller': dict(controller, attitude_rate_hz=r['attitude_rate_hz']),
        # the graph's topics and the ecosystem's (/tf, /tf_static, /diagnostics: docs/recording.md)
        'recorder': {'output': str(bag_dir), 'storage': storage, 'topics': list(RECORDED_TOPICS)},
    }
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
        cmd = ['bash', str(workspace() / 'scripts' / 'node.sh'), *what, '--ros-args',
               '--params-file', str(self.params_file)]
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                env=self.env, start_new_session=True,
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
        if self.compose:
            for group in COMPOSED:
                self.start(group)
            self.start('heli_sim')
            return
        policy = realtime_priority_policy(self.env) if self.mode == 'realtime' else 'none'
        for node in NODES[1:]:
            self.start(node, nice=REALTIME_NICE[node] if policy != 'none' else 0,
                       fifo=REALTIME_FIFO[node] if policy == 'fifo' else None)

    def describe(self):
        """The mode and the layout: 'lockstep, composed: ...' (the processes with their nodes) or
        'realtime, a process per node'."""
        return self.mode + (', composed: ' + '; '.join(self.label(g) for g in COMPOSED)
                            if self.compose else ', a process per node')

    def label(self, name):
        """A process's name for messages: the node, or the group with its nodes."""
        return f'{name} ({", ".join(COMPOSED[name])})' if name in COMPOSED else name

    def start_notes(self, prog):
        """What the user should know about how :meth:`start_all` went (lines to print)."""
        notes = []
        if self.shm_removed:
            notes.append(f'{prog}: removed {len(self.shm_removed)} abandoned Fast DDS shared-memory '
                         f'file(s) left by a killed process ({", ".join(self.shm_removed)})')
        if self.mode == 'realtime':
            got = ', '.join(f'{n} {self.priorities.get(n)}' for n in NODES[1:] if n in self.procs)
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
        for attempt in (1, 2):
            self.start('recorder', nice=RECORDER_NICE)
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

    def dead(self):
        """Nodes that exited (name, code), in start order, the simulator excluded."""
        return [(n, p.returncode) for n, p in self.procs.items()
                if n != 'heli_sim' and p.poll() is not None]

    def cpu_seconds(self, node):
        """User + system CPU time of a running node so far (Linux /proc), s; None if gone."""
        proc = self.procs.get(node)
        try:
            fields = pathlib.Path(f'/proc/{proc.pid}/stat').read_text().rsplit(')', 1)[1].split()
        except (OSError, AttributeError, IndexError):
            return None
        return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')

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
            self.stop(node)


def final_status(out_dir):
    """The simulator's final status (the JSON of its ``finished:`` log line) of a run, or None."""
    log = pathlib.Path(out_dir) / 'logs' / 'heli_sim.log'
    lines = [ln for ln in log.read_text(errors='replace').splitlines() if 'finished:' in ln] \
        if log.exists() else []
    if not lines:
        return None
    return json.loads(lines[-1][lines[-1].index('finished:') + len('finished:'):])


def default_compose(mode, compose=None):
    """The layout a run gets: ``compose`` if given, else composed in lockstep and a process per
    node in realtime (docs/graph.md, "Composition")."""
    return mode == 'lockstep' if compose is None else bool(compose)


def prepare_graph(scenario, controller_type, mode, out_dir, storage='mcap', record=True,
                  duration_s=None, run_id='', compose=None):
    """Check ``out_dir`` (its bag directory must be new), write ``OUT/params.yaml``; a Graph to start.

    ``duration_s`` overrides the scenario's duration for the simulator (0: until stopped);
    ``run_id`` (default none) tags every message of the run (:func:`node_parameters`);
    ``compose`` (lockstep only) runs the answering nodes as the two processes of ``COMPOSED``;
    ``False`` gives every node a process of its own; ``None`` (the default): :func:`default_compose`.
    """
    if compose and mode != 'lockstep':
        raise ValueError('--compose is for lockstep runs: in realtime every node keeps its own '
                         'process and its own realtime priority (docs/graph.md, "Composition")')
    out_dir = pathlib.Path(out_dir)
    bag_dir = out_dir / 'bag'
    if bag_dir.exists() and any(bag_dir.iterdir()):
        raise ValueError(f'{bag_dir} already exists and is not empty: choose another --out')
    if mode == 'realtime':
        realtime_priority_policy()          # a bad HELI_REALTIME_PRIORITY: refused before any node
    out_dir.mkdir(parents=True, exist_ok=True)
    params = node_parameters(scenario, controller_type, mode, bag_dir, storage, record, run_id)
    if duration_s is not None:
        params['heli_sim']['duration_s'] = float(duration_s)
    write_params_file(params, out_dir / 'params.yaml')
    return Graph(out_dir, out_dir / 'params.yaml', dict(os.environ), mode,
                 default_compose(mode, compose))


def run(scenario, controller_type, mode, out_dir, storage='mcap', echo=print, record=True,
        run_id='', compose=None):
    """Run the graph; returns the exit status (0: the scenario ran to its end).

    ``record=False`` runs without the recorder (benchmarks of the graph alone); ``run_id``: see
    :func:`node_parameters`; ``compose``: :func:`prepare_graph`.
    """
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
        else:
            data = final_status(out_dir)
            if data:
                echo(f'run_experiment: finished {data["sim_time_s"]:.2f} s of sim time in '
                     f'{time.monotonic() - wall0:.1f} s wall (graph real-time factor '
                     f'{data["realtime_factor"]:.2f}); missed commands {data["missed_commands"]}, '
                     f'late {data["late_commands"]}, rejected {data["rejected_commands"]}')
        return status
    finally:
        graph.stop_all()
        for s, h in old.items():
            signal.signal(s, h)
        if bag_dir.exists():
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
    for proc in graph.procs.values():
        proc.log_file.close()
    echo(f'start_graph: {scenario.name} with {controller_type} ({graph.describe()}) running in the background '
         f'(ROS_DOMAIN_ID={os.environ.get("ROS_DOMAIN_ID", "0")}'
         + (f', run id {run_id}' if run_id else '') + f'); logs in {out_dir / "logs"}')
    for line in graph.start_notes('start_graph'):
        echo(line)
    echo(f'start_graph: stop it with: scripts/stop_graph.sh {out_dir}')
    return out_dir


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
    killed = []
    for node in reversed(list(pids)):    # graph.json keeps the start order: the simulator first
        pid = pids.get(node)
        if pid is None or not _alive(pid):
            continue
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
    path.unlink()
    echo(f'stop_graph: stopped the graph of {out_dir}' + (f' (killed: {", ".join(killed)})' if killed else ''))
    return killed


def choose_domain(echo=print, prog='run_experiment'):
    """Give the run a ROS_DOMAIN_ID of its own unless the environment sets one (as run_demo.sh).

    A free domain is claimed with :func:`heli_graph.claim_domain_id` (a lock under /tmp held by
    this process and the nodes it starts), so two runs on one machine never share a domain by
    accident. With ROS_DOMAIN_ID set, that domain is used; a second simulator there is refused
    by heli_sim itself (docs/graph.md, "Isolation").
    """
    if os.environ.get('ROS_DOMAIN_ID'):
        return int(os.environ['ROS_DOMAIN_ID'])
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
    ap.add_argument('--no-analysis', action='store_true', help='do not run analyze_bag.py on the bag')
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
                             'processes, each still its own node (lockstep only; lockstep\'s default: '
                             'faster on few cores, docs/graph.md, "Composition")')
    layout.add_argument('--separate', dest='compose', action='store_const', const=False,
                        help='every node a process of its own (realtime\'s only layout)')
    opts = ap.parse_args(args)
    if opts.stop:
        try:
            stop_background(opts.stop)
        except ValueError as exc:
            print(f'stop_graph: {exc}', file=sys.stderr)
            return 2
        return 0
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
    choose_domain(prog=prog)
    if opts.background:
        try:
            start_background(scenario, opts.controller, opts.mode, out, opts.storage,
                             not opts.no_record, opts.duration, run_id=run_id, compose=opts.compose)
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
        analysis = [sys.executable, str(workspace() / 'scripts' / 'analyze_bag.py'),
                    str(pathlib.Path(out) / 'bag'), '--out', str(pathlib.Path(out) / 'analysis')]
        status = subprocess.call(analysis)
        if status == 0:
            print(f'run_experiment: metrics and figures in {pathlib.Path(out) / "analysis"}')
    return status


if __name__ == '__main__':
    sys.exit(main())
