"""The two controller nodes: thin shells around ``loops.PositionLoop`` and ``loops.AttitudeLoop``.

Each node joins, per state step, the state with its other input (the reference, or the attitude
setpoint), calls the loop's ``answer`` and publishes the answer stamped as the answer to that
state (docs/graph.md). Gains: the YAML gain file named by ``gains`` (a shipped table name or a
path) gives every gain parameter its default; each is declared as a ROS parameter, so
``--params-file`` and ``-p attitude.c:=[...]`` override them; the config is then built from the
declared values (``core.gains.config_from_params``), which validates them.
"""
import heli_graph as graph
import yaml
from heli_graph import convert
from interfaces_pkg.msg import (AttitudeSetpoint, HeliState, ObserverState, RotorCommand,
                                TrajectoryReference)
from rcl_interfaces.msg import SetParametersResult
from rclpy.node import Node

from .core.cascade import AttitudeSetpoint as CoreSetpoint
from .diagnostics import ControllerDiagnostics
from .core.gains import CONTROLLER_TYPES, config_from_params, flatten_params
from .loops import AttitudeLoop, PositionLoop, gain_file
from .plugins.registry import is_builtin, require


# A hover, for warm_up: the first call of the compiled law loads numba's cached code (~0.5-0.7 s
# measured in a fresh clone). A throwaway loop makes that call while the node starts, not at the
# first state it answers: in realtime that would be the first half second of flight without
# commands (seen: a clean-clone realtime run diverged at 0.72 s, its attitude controller silent).
HOVER_STATE = {'position_ned_m': (0.0, 0.0, -10.0), 'velocity_ned_m_s': (0.0, 0.0, 0.0),
               'velocity_body_m_s': (0.0, 0.0, 0.0), 'euler_rad': (0.0, 0.0, 0.0),
               'body_rates_rad_s': (0.0, 0.0, 0.0)}
HOVER_REFERENCE = {'position_ned': (0.0, 0.0, -10.0), 'velocity_ned': (0.0, 0.0, 0.0),
                   'accel_ned': (0.0, 0.0, 0.0), 'yaw_rad': 0.0, 'yaw_rate_rad_s': 0.0,
                   'yaw_acc_rad_s2': 0.0, 'attitude_mode': False,
                   'attitude_rad': (0.0, 0.0, 0.0), 'attitude_rate_rad_s': (0.0, 0.0, 0.0),
                   'attitude_acc_rad_s2': (0.0, 0.0, 0.0)}


class ControllerNode(Node):
    """Common shell: parameters, gains, the step join and the publishing of answers."""

    node_name = ''
    rate_name = ''
    rate_default = 0.0
    default_gains = ''
    second_input = ('', None, '')  # (name, msg type, topic)

    def __init__(self):
        super().__init__(self.node_name)
        # the registry's types: the built-in ones, pid, and those of installed plugin packages
        # (entry-point group heli_testbed.controllers, docs/plugins.md)
        self.controller_type = graph.declare(
            self, 'controller_type', 'feso_smc', 'Control law (a registered controller type).',
            read_only=True, choices=tuple(CONTROLLER_TYPES))
        require(self.controller_type, 'parameter controller_type')
        self.plugin = not is_builtin(self.controller_type)
        gains = graph.declare(self, 'gains', self.default_gains, 'Gain file: a shipped table name '
                              '(table5, table6, ...) or the path of a gain YAML.', read_only=True)
        self.state_rate_hz = graph.declare(self, 'state_rate_hz', 200.0, 'Rate of /heli/state, Hz '
                                           '(the simulator\'s state_rate_hz).', float_range=(1.0, 2000.0))
        self.loop_rate_hz = graph.declare(self, self.rate_name, self.rate_default, 'Loop rate, Hz; '
                                          'state_rate_hz / rate must be a whole number.',
                                          float_range=(1.0, 2000.0))
        self.run_id = graph.check_run_id(graph.declare(
            self, 'run_id', '', 'Answer only inputs of this run id (header.frame_id "ned;run=ID"; '
            'empty: untagged inputs); others, and untagged ones when set, are ignored and '
            'counted (docs/graph.md, "Isolation").', read_only=True))
        self.runs = graph.RunFilter(self, self.run_id)
        self.telemetry_rate_hz = graph.declare(
            self, 'telemetry_rate_hz', 0.0, f'Rate of {self.observer_topic} (the observers\' '
            'telemetry: the bag and its figures read it, no node of the loop) in sim time, Hz; 0 = '
            'with every answer. run_experiment.sh sets 50 in realtime (docs/graph.md, "Realtime '
            'rates").', read_only=True, float_range=(0.0, 2000.0))
        self.telemetry_rate = graph.SimTimeRate(self.telemetry_rate_hz)
        path = gain_file(gains, self.controller_type) if not str(gains).endswith('.yaml') else gains
        self.gain_path = path
        self.gain_values = self._declare_gains(path)
        self.loop = self.make_loop()
        self.warm_up(self.make_loop())
        self.add_on_set_parameters_callback(self._validate)
        self.faults_logged = 0

        self.pub_answer = graph.make_publisher(self, self.answer_type, self.answer_topic)
        self.pub_observer = graph.make_publisher(self, ObserverState, self.observer_topic)
        name, msg_type, topic = self.second_input
        self.mode = graph.declare_mode(self)
        # what the flight computer knows (the truth itself on the ideal profile), never /heli/state
        estimate = graph.TOPIC_STATE_ESTIMATE
        if self.mode == 'lockstep':
            # each state joined with the other input of the same step (docs/graph.md)
            self.join = graph.StepJoin(('state', name), self._answer)
            on_state = lambda m: self._publish(self.join.put('state', m.step, m))  # noqa: E731
            on_other = lambda m: self._publish(self.join.put(name, m.state_step, m))  # noqa: E731
        else:
            # realtime, as a flight computer's inner loop runs: each state is answered at once
            # with the newest other input (the reference or the slower loop's setpoint), so the
            # command's delay is one hop, not the whole chain
            self.join = graph.LatestJoin('state', name, self._answer)
            on_state = lambda m: self._publish(self.join.put_state(m.step, m))  # noqa: E731
            on_other = lambda m: self._publish(self.join.put_other(m.state_step, m))  # noqa: E731
        # conflated (latest=True): a controller that fell behind answers the newest state; in
        # lockstep nothing is ever dropped (heli_graph.make_input)
        # every waiting message is checked for its run id first (counted if refused), the
        # newest accepted one is answered; non-finite values are the loop's faults (output held)
        # the state read from its bytes (heli_graph.StateView: the same doubles, no message built)
        graph.make_input(self, HeliState, estimate, on_state, latest=True, mode=self.mode,
                         accept=lambda m: self.runs.accept(m, estimate), view=graph.StateView)
        graph.make_input(self, msg_type, topic, on_other, latest=True, mode=self.mode,
                         accept=lambda m: self.runs.accept(m, topic))
        self.diagnostics = ControllerDiagnostics(self)   # /diagnostics (issue 27)
        self.get_logger().info(f'{self.controller_type} at {self.loop_rate_hz:g} Hz (state '
                               f'{self.state_rate_hz:g} Hz, {self.mode}), gains {path}')

    def input_counts(self):
        """What this node refused of its inputs (logged when it stops: heli_graph.spin_node):
        other runs' and untagged messages, and inputs with non-finite values (the loop's faults:
        the output is held, nothing integrated), by the kind of the second input."""
        name = self.second_input[0]
        return dict(self.runs.counts(), **{f'non_finite_state_or_{name}': self.loop.fault_count,
                                           'stale_states': self.join.stale})

    # ------------------------------------------------------------------ parameters
    def _declare_gains(self, path):
        try:
            with open(path, 'r', encoding='utf-8') as fh:
                doc = yaml.safe_load(fh) or {}
        except yaml.YAMLError as exc:
            raise ValueError(f"parameter 'gains': {path}: not valid YAML "
                             f"({str(exc).splitlines()[0]})") from None
        if not isinstance(doc, dict):
            raise ValueError(f"parameter 'gains': {path}: expected a ROS 2 parameter file (a mapping)")
        section = (doc.get(self.node_name) or {}).get('ros__parameters')
        if not isinstance(section, dict):
            raise ValueError(f'{path}: no {self.node_name}: ros__parameters section')
        values = {}
        for key, default in flatten_params(section).items():
            if key in ('controller_type',):
                continue
            if isinstance(default, list) and all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                                 for x in default):
                default = [float(x) for x in default]  # ROS arrays are homogeneous: [0.01, 0, 0.16]
            values[key] = graph.declare(self, key, default, f'Gain from {path} (docs/control.md).',
                                        read_only=True)
        self._refuse_stray_gain_overrides(path, section, values)
        return values

    def _refuse_stray_gain_overrides(self, path, section, declared):
        """A ``-p`` or parameter-file override of a gain the file does not have is refused,
        naming it: rclpy keeps an override of a parameter nobody declares and never applies it,
        so ``-p attitude.input_lag_s:=[..]`` on a file without that key (or a typo such as
        ``attitude.eps``) would fly the file's gains without a word. A gain is a key under one
        of the file's loop sections (``attitude``; ``position``, ``velocity``)."""
        sections = {k for k, v in section.items() if isinstance(v, dict)}
        overrides = getattr(self, '_parameter_overrides', None)
        if overrides is None:       # rclpy keeps the node's overrides there since Foxy
            raise RuntimeError('rclpy.Node has no _parameter_overrides: cannot check the gain '
                               'overrides of this node')
        stray = sorted(n for n in overrides if n.split('.')[0] in sections and n not in declared)
        if stray:
            import difflib
            loop = stray[0].split('.')[0]
            known = sorted(k for k in declared if k.split('.')[0] == loop)
            # matched within the loop (the shared '<loop>.' prefix would make any key look
            # close: 'attitude.input_lag' against 'attitude.u_max')
            names = [k[len(loop) + 1:] for k in known]
            hint = [f'{loop}.{n}' for n in
                    difflib.get_close_matches(stray[0][len(loop) + 1:], names, n=1)]
            raise ValueError(f'parameter {stray[0]!r}: {path} has no such gain for '
                             f'{self.controller_type!r}, so the override would be ignored'
                             + (f"; did you mean '{hint[0]}'?" if hint else '')
                             + f' (overrides set only gains the file has; its {loop} gains: '
                             f'{", ".join(known)})'
                             + (f'; also not in the file: {", ".join(stray[1:])}' if stray[1:] else ''))

    def _validate(self, params):
        for p in params:
            if p.name in ('state_rate_hz', self.rate_name):
                state = p.value if p.name == 'state_rate_hz' else self.state_rate_hz
                rate = p.value if p.name == self.rate_name else self.loop_rate_hz
                ratio = state / rate
                if abs(ratio - round(ratio)) > 1e-9 or ratio < 1:
                    return SetParametersResult(successful=False, reason=(
                        f'{p.name} = {p.value}: state_rate_hz / {self.rate_name} = {ratio:g} '
                        'must be a whole number >= 1'))
        for p in params:
            if p.name == 'state_rate_hz':
                self.state_rate_hz = p.value
            elif p.name == self.rate_name:
                self.loop_rate_hz = p.value
            else:
                continue
            self.loop = self.make_loop()
            self.get_logger().warning(f'{p.name} set to {p.value}: loop rebuilt, observers restarted')
        return SetParametersResult(successful=True)

    # ------------------------------------------------------------------ answers
    def _answer(self, step, msgs):
        state = msgs['state']
        tick = self.loop._tick          # loops._loop_period moves it when a loop period starts
        values = state.values() if isinstance(state, graph.StateView) else convert.state_from_msg(state)
        out, telemetry, faults = self.compute(step, values, msgs)
        if faults > self.faults_logged:
            self.faults_logged = faults
            self.get_logger().warning(f'step {step}: non-finite input, output held '
                                      f'({faults} fault(s) so far)', throttle_duration_sec=1.0)
        # a new loop period (the loop's own tick moved on); in realtime only those are published
        # (docs/graph.md): a held repeat tells the newest-value join of the next node nothing,
        # and every message costs each reader's CPU
        new_period = self.loop._tick != tick
        return graph.copy_answer_fields(out, state), (state, telemetry, faults), new_period

    def _publish(self, answer):
        if answer is not None and (answer[2] or self.mode != 'realtime'):
            # the answer first; the telemetry message is built after it has gone
            self.pub_answer.publish(answer[0])
            state, telemetry, faults = answer[1]
            if self.telemetry_rate.due(graph.stamp_ns(state.header.stamp)):
                obs = convert.observer_state_msg(self.controller_type, telemetry, faults)
                self.pub_observer.publish(graph.copy_answer_fields(obs, state))
            self.diagnostics.maybe_publish(state, faults)


class PositionControllerNode(ControllerNode):
    node_name = 'position_controller'
    rate_name = 'position_rate_hz'
    rate_default = 100.0
    default_gains = 'table6'
    second_input = ('reference', TrajectoryReference, graph.TOPIC_REFERENCE)
    answer_type = AttitudeSetpoint
    answer_topic = graph.TOPIC_ATTITUDE_SETPOINT
    observer_topic = graph.TOPIC_OBSERVER_POSITION

    def make_loop(self):
        v = self.gain_values
        if self.plugin:
            from .plugins.loops import PluginPositionLoop
            cfg = config_from_params(v, self.node_name, self.controller_type, self.gain_path)
            return PluginPositionLoop(cfg, self.controller_type, self.state_rate_hz,
                                      self.loop_rate_hz)
        if 'position.c' in v:
            cfg = config_from_params(v, self.node_name, self.controller_type, self.gain_path)
            return PositionLoop(cfg, self.controller_type, self.state_rate_hz, self.loop_rate_hz)
        trim = v.get('collective.trim_rad')  # attitude-only gain set (Table 5)
        if trim is None:
            raise ValueError(f'{self.gain_path}: neither position gains nor collective.trim_rad')
        return PositionLoop(None, self.controller_type, self.state_rate_hz, self.loop_rate_hz, trim)

    def compute(self, step, state, msgs):
        sp, tel, faults = self.loop.answer(step, state, convert.reference_from_msg(msgs['reference']))
        return convert.setpoint_msg(sp), tel, faults

    def warm_up(self, loop):
        loop.answer(0, HOVER_STATE, dict(HOVER_REFERENCE, attitude_mode=loop.core is None))


class AttitudeControllerNode(ControllerNode):
    node_name = 'attitude_controller'
    rate_name = 'attitude_rate_hz'
    rate_default = 200.0
    default_gains = 'table6'
    second_input = ('setpoint', AttitudeSetpoint, graph.TOPIC_ATTITUDE_SETPOINT)
    answer_type = RotorCommand
    answer_topic = graph.TOPIC_ROTOR_CMD
    observer_topic = graph.TOPIC_OBSERVER_ATTITUDE

    def make_loop(self):
        cfg = config_from_params(self.gain_values, self.node_name, self.controller_type, self.gain_path)
        if self.plugin:
            from .plugins.loops import PluginAttitudeLoop
            return PluginAttitudeLoop(cfg, self.controller_type, self.state_rate_hz,
                                      self.loop_rate_hz)
        return AttitudeLoop(cfg, self.controller_type, self.state_rate_hz, self.loop_rate_hz)

    def compute(self, step, state, msgs):
        sp = CoreSetpoint(**convert.setpoint_fields(msgs['setpoint']))
        cmd, tel, faults = self.loop.answer(step, state, sp)
        return convert.rotor_command_msg(cmd), tel, faults

    def warm_up(self, loop):
        loop.answer(0, HOVER_STATE, CoreSetpoint(collective_rad=0.1))


def main_position(args=None):
    graph.spin_node(PositionControllerNode, 'position_controller', args)


def main_attitude(args=None):
    graph.spin_node(AttitudeControllerNode, 'attitude_controller', args)
