"""heli_graph: what every node of the graph shares: topic names, QoS, stamps, QoS-event logging, parameters.

This is the only module of the project's ROS side that more than one node imports; it holds the
graph's conventions (docs/graph.md) in one place.  It imports rclpy, so the pure cores never
import it.
"""
import json

from rclpy.event_handler import PublisherEventCallbacks, SubscriptionEventCallbacks
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, SetParametersResult

TOPIC_STATE = '/heli/state'
TOPIC_STATE_ESTIMATE = '/heli/state_estimate'
TOPIC_IMU = '/heli/imu'
TOPIC_GNSS = '/heli/gnss'
TOPIC_ODOM = '/heli/odom'
TOPIC_CLOCK = '/clock'
TOPIC_ROTOR_CMD = '/heli/rotor_cmd'
TOPIC_DISTURBANCE = '/heli/disturbance'
TOPIC_REFERENCE = '/heli/reference'
TOPIC_ATTITUDE_SETPOINT = '/heli/attitude_setpoint'
TOPIC_OBSERVER_POSITION = '/heli/observer/position'
TOPIC_OBSERVER_ATTITUDE = '/heli/observer/attitude'
TOPIC_SIM_STATUS = '/heli/sim_status'
TOPIC_RUN_INFO = '/heli/run_info'

GRAPH_DEPTH = 1000
INPUT_DEPTH = 1000
#: Realtime inputs keep this many samples for the node to check (it uses the newest accepted one):
#: at ~250 messages/s on one input (200 Hz and a hand-sent stream), a node stalled up to 0.2 s
#: still sees every one; 10 lost 2 of 50 spoofed states at load 30 (a test run beside others).
REALTIME_INPUT_DEPTH = 50
LATCHED_DEPTH = 1


def graph_qos():
    """QoS of the graph's data publishers: reliable, transient_local, keep_last(1000) (docs/graph.md).

    Also what the recorder and the test loggers subscribe with: a reader that matches a moment
    late still receives what was published before (up to 1000 messages per topic).
    """
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=GRAPH_DEPTH,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)


def input_qos(mode='lockstep'):
    """QoS of every input subscription of the graph's nodes (docs/graph.md, "QoS").

    Lockstep (the default): reliable, volatile, keep_last(1000). Volatile, so that a publisher
    with the ROS default QoS (reliable, volatile, depth 10: what ``ros2 topic pub`` offers)
    matches; a volatile reader also matches the graph's transient_local publishers. It does not
    get their history: what a late match would lose at the start of a lockstep run is re-sent by
    the simulator's startup handshake. Reliable, so lockstep never loses an answer; deep, so a
    busy node never drops a queued one.

    Realtime: best effort, volatile, keep_last(:data:`REALTIME_INPUT_DEPTH`), the sensor-data
    profile of a flight computer: the newest sample is the only one worth using. A reliable
    reader delivers in order, so one sample that needs a repair holds back every later one
    (measured: commands 50 steps old in bursts on a loaded machine); a best-effort reader does
    not. The node takes every sample waiting and uses the newest one it accepts
    (:func:`make_input` ``latest``/``accept``): each is checked (run id, values) and a rejected
    one counted, so a hand-sent or spoofed sample between two of the graph's is seen and counted
    instead of being overwritten unseen in a history of depth 1 (issue 23: a hand-sent 1e6
    command was never counted). It matches reliable publishers (the graph's, ``ros2 topic pub``'s).
    """
    if mode == 'realtime':
        return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=REALTIME_INPUT_DEPTH,
                          reliability=ReliabilityPolicy.BEST_EFFORT,
                          durability=DurabilityPolicy.VOLATILE)
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=INPUT_DEPTH,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)


MODES = ('lockstep', 'realtime')


def declare_mode(node):
    """The read-only ``mode`` parameter of a graph node: 'lockstep' (default) or 'realtime'."""
    return declare(node, 'mode', 'lockstep', 'lockstep: the simulator waits for every answer, '
                   'inputs reliable and joined step by step; realtime: inputs best effort, newest '
                   'only (docs/graph.md). Set by run_experiment.sh to the simulator\'s mode.',
                   read_only=True, choices=MODES)


def latched_qos():
    """QoS of the status/latched topics (/heli/sim_status, /heli/run_info): reliable, transient_local, depth 1.

    A subscriber that comes late (``ros2 topic echo --once``) gets the CURRENT value, and only it:
    no replay of old statuses.
    """
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=LATCHED_DEPTH,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)


def clock_qos():
    """QoS of /clock: reliable, volatile, keep_last(1000).

    Volatile, as every ROS clock source (rclpy's TimeSource subscribes best-effort, depth 1,
    which is compatible); reliable with a deep history so the recorder, lagging behind a fast
    lockstep run, still receives every tick.
    """
    return QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=GRAPH_DEPTH,
                      reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.VOLATILE)


def _policy_name(event):
    try:
        from rclpy.qos import qos_policy_name_from_kind
        return qos_policy_name_from_kind(event.last_policy_kind)
    except Exception:  # pragma: no cover - older/newer rclpy spellings
        return str(getattr(event, 'last_policy_kind', '?'))


def publisher_events(node, topic):
    """Event callbacks that log an incompatible-QoS offer on ``topic`` (and count it)."""
    def on_incompatible(event):
        node.qos_incompatibilities = getattr(node, 'qos_incompatibilities', 0) + 1
        node.get_logger().error(
            f'incompatible QoS on {topic}: a subscriber requests a {_policy_name(event)} policy '
            f'this publisher does not offer ({event.total_count} so far); it receives nothing. '
            f'This graph offers reliable/transient_local; reliable/volatile readers match too '
            f'(docs/graph.md).')
    return PublisherEventCallbacks(incompatible_qos=on_incompatible)


def subscription_events(node, topic):
    """Event callbacks that log an incompatible-QoS request on ``topic`` (and count it)."""
    def on_incompatible(event):
        node.qos_incompatibilities = getattr(node, 'qos_incompatibilities', 0) + 1
        node.get_logger().error(
            f'incompatible QoS on {topic}: a publisher does not offer the {_policy_name(event)} '
            f'policy this subscription requests ({event.total_count} so far); nothing arrives from it. '
            f'This graph\'s inputs request reliable/volatile (docs/graph.md).')
    return SubscriptionEventCallbacks(incompatible_qos=on_incompatible)


def make_publisher(node, msg_type, topic, qos=None):
    """Publisher with the graph QoS and incompatible-QoS logging."""
    return node.create_publisher(msg_type, topic, qos or graph_qos(),
                                 event_callbacks=publisher_events(node, topic))


def make_subscription(node, msg_type, topic, callback, qos=None, raw=False):
    """Subscription with incompatible-QoS logging; default QoS :func:`graph_qos` (recorders, loggers).

    The graph's nodes subscribe to their inputs with ``qos=input_qos()`` (:func:`make_input`).
    """
    return node.create_subscription(msg_type, topic, callback, qos or graph_qos(),
                                    event_callbacks=subscription_events(node, topic), raw=raw)


def make_input(node, msg_type, topic, callback, raw=False, latest=False, mode='lockstep',
               accept=None):
    """An input subscription of a graph node: :func:`input_qos`, incompatible-QoS logging.

    ``latest=True`` conflates it under :class:`LeanExecutor`: when several messages wait, the
    older ones are taken and dropped (counted in ``sub.heli_conflated``) and the callback gets
    only the newest. The chain nodes (trajectory, disturbance, controllers) read their inputs so:
    in lockstep no two messages of different steps ever wait at once (the simulator publishes
    state k+1 only after every answer to k), so nothing changes; in realtime a node that fell
    behind answers the newest state instead of working through a backlog, which keeps the loop's
    delay bounded (docs/graph.md, "Timing the controllers assume"). ``mode``: :func:`input_qos`.

    ``accept(msg) -> bool`` (not for ``raw``): the input's checks (run id, values), run on EVERY
    message taken, before anything else; it counts and logs what it refuses, and the callback
    gets only accepted messages. Conflated, the callback gets the newest ACCEPTED message, so a
    rejected message is counted even when a newer one supersedes it, and never hides a good one.
    """
    if accept is not None and raw:
        raise ValueError('make_input: accept needs deserialized messages (raw=False)')
    wrapped = callback if accept is None else (lambda m: accept(m) and callback(m))
    sub = make_subscription(node, msg_type, topic, wrapped, qos=input_qos(mode), raw=raw)
    sub.heli_latest = bool(latest)
    sub.heli_conflated = 0
    sub.heli_accept = accept
    sub.heli_callback = callback
    return sub


# ---------------------------------------------------------------------------- run ids
RUN_TAG = ';run='


def tag_frame(frame_id, run_id):
    """``header.frame_id`` carrying a run id: ``'ned'`` -> ``'ned;run=<id>'`` (no id: unchanged)."""
    return f'{frame_id}{RUN_TAG}{run_id}' if run_id else frame_id


def run_of(frame_id):
    """The run id a ``header.frame_id`` carries ('' when it carries none)."""
    i = frame_id.find(RUN_TAG)
    return '' if i < 0 else frame_id[i + len(RUN_TAG):]


def check_run_id(run_id):
    """A run id is '' (untagged) or 1-64 characters of [A-Za-z0-9_-]; returns it or raises ParameterError."""
    import re
    if run_id and not re.fullmatch(r'[A-Za-z0-9_-]{1,64}', run_id):
        raise ParameterError(f"parameter 'run_id' = {run_id!r} must be empty or 1-64 characters "
                             'of A-Z a-z 0-9 _ -')
    return run_id


class RunFilter:
    """Drops and counts input messages that are not of this node's run (docs/graph.md, "Isolation").

    A message belongs to the run whose id its ``header.frame_id`` carries (:func:`tag_frame`;
    '' = untagged). A node with ``run_id`` X accepts only messages of run X: a message of another
    run is ignored and counted (``foreign``, per run id in ``foreign_runs``), and so is an
    untagged one (``untagged``): while a tagged run is in progress an untagged message is a
    spoof, or a message sent by hand without the run's tag (issue 23: a plain rclpy publisher of
    /heli/state was answered by trajectory and disturbance, and their answers flown). Both are
    logged (throttled, naming the topic and what to do). An untagged node (``run_id`` '')
    accepts only untagged messages. Runs started with different ``run_id`` parameters on one
    domain therefore never answer each other, and a hand-sent input reaches a tagged run only
    with the run's tag (``header: {frame_id: 'ned;run=ID'}``).
    """

    def __init__(self, node, run_id):
        self.node = node
        self.run_id = run_id
        self.foreign = 0
        self.foreign_runs = {}
        self.untagged = 0

    def accept(self, msg, topic):
        """True if ``msg`` (with a ``header``) belongs to this node's run; else counted and logged."""
        other = run_of(msg.header.frame_id)
        if other == self.run_id:
            return True
        if not other:   # a tagged node, an untagged message: a spoof, or sent by hand untagged
            self.untagged += 1
            self.node.get_logger().warning(
                f'rejected an untagged message on {topic} while run {self.run_id!r} is in progress '
                f'({self.untagged} so far): a spoof, or sent by hand without the run\'s tag '
                f'(header.frame_id "ned{RUN_TAG}{self.run_id}")', throttle_duration_sec=1.0)
            return False
        self.foreign += 1
        self.foreign_runs[other] = self.foreign_runs.get(other, 0) + 1
        self.node.get_logger().warning(
            f'ignored a message on {topic} of another run (run id {other!r}, this node\'s is '
            f'{self.run_id!r}; {self.foreign} ignored so far)', throttle_duration_sec=1.0)
        return False

    def counts(self):
        """``{'foreign_messages': n, 'untagged_messages': n}``, for a node's status."""
        return {'foreign_messages': self.foreign, 'untagged_messages': self.untagged}


def other_publishers(node, topic, own=1):
    """Fully qualified names of the nodes publishing ``topic`` besides ``node``'s own ``own`` publishers.

    From the ROS graph (discovery), so a publisher that appeared a moment ago may be missing.
    """
    me = (node.get_namespace().rstrip('/') + '/' + node.get_name())
    names = [(i.node_namespace.rstrip('/') + '/' + i.node_name)
             for i in node.get_publishers_info_by_topic(topic)]
    for _ in range(own):
        if me in names:
            names.remove(me)
    return names


# ---------------------------------------------------------------------------- stamps
def stamp_ns(stamp):
    """builtin_interfaces/Time -> integer nanoseconds."""
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def set_stamp(stamp, t_ns):
    """Write integer nanoseconds into a builtin_interfaces/Time (in place); returns it."""
    stamp.sec, stamp.nanosec = divmod(int(t_ns), 1_000_000_000)
    return stamp


def copy_answer_fields(answer, state_msg):
    """Stamp ``answer`` as the answer to ``state_msg`` (lockstep): header, state_stamp, state_step.

    The header's frame_id carries the state's run id with it (:func:`tag_frame`).
    """
    answer.header.stamp = state_msg.header.stamp
    answer.header.frame_id = state_msg.header.frame_id
    answer.state_stamp = state_msg.header.stamp
    answer.state_step = state_msg.step
    return answer


# ---------------------------------------------------------------------------- parameters
def descriptor(description, read_only=False, float_range=None, int_range=None, choices=None):
    """A ParameterDescriptor; ``float_range``/``int_range`` = (lo, hi); ``choices`` listed in text."""
    text = description
    if choices:
        text += ' One of: ' + ', '.join(choices) + '.'
    d = ParameterDescriptor(description=text, read_only=read_only)
    if float_range is not None:
        d.floating_point_range = [FloatingPointRange(from_value=float(float_range[0]),
                                                     to_value=float(float_range[1]), step=0.0)]
    if int_range is not None:
        d.integer_range = [IntegerRange(from_value=int(int_range[0]), to_value=int(int_range[1]), step=1)]
    return d


class ParameterError(ValueError):
    """A parameter value refused where it enters (run_node prints it as one line, exit 2)."""


def _type_name(value):
    return {bool: 'a bool', int: 'an integer', float: 'a number', str: 'a string'}.get(
        type(value), 'a list' if isinstance(value, (list, tuple)) else type(value).__name__)


def _coerce_override(node, name, default):
    """Let an integer stand for a float (``-p duration_s:=60``), also in float arrays.

    rclpy types a parameter by its default: an INTEGER override of a DOUBLE parameter would be
    refused with a traceback. The override is rewritten to the parameter's own type before the
    declaration; anything else is left to the checks of :func:`declare`.
    """
    overrides = getattr(node, '_parameter_overrides', None)
    if not overrides or name not in overrides:
        return
    value = overrides[name].value
    new = None
    if isinstance(default, float) and isinstance(value, int) and not isinstance(value, bool):
        new = Parameter(name, Parameter.Type.DOUBLE, float(value))
    elif (isinstance(default, list) and default and all(isinstance(x, float) for x in default)
          and isinstance(value, (list, tuple)) and value
          and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in value)
          and not all(isinstance(x, float) for x in value)):
        new = Parameter(name, Parameter.Type.DOUBLE_ARRAY, [float(x) for x in value])
    elif (isinstance(default, int) and not isinstance(default, bool) and isinstance(value, float)
          and value.is_integer()):
        new = Parameter(name, Parameter.Type.INTEGER, int(value))
    if new is not None:
        overrides[name] = new


def _override_value(node, name):
    overrides = getattr(node, '_parameter_overrides', None) or {}
    return overrides[name].value if name in overrides else None


def declare(node, name, default, description, read_only=False, float_range=None, int_range=None,
            choices=None):
    """Declare one parameter with a descriptor and check its value where it enters; returns it.

    Integers are accepted for float parameters (also in float arrays). A value of the wrong
    type, outside ``float_range``/``int_range`` or not one of ``choices`` raises
    :class:`ParameterError` naming the parameter, the value and what is allowed (no traceback
    under :func:`run_node`: one line, exit 2). ``choices`` are enforced at the declaration and
    on every later set (:func:`choice_validator`).
    """
    _coerce_override(node, name, default)
    given = _override_value(node, name)
    if given is not None:
        if isinstance(default, bool) != isinstance(given, bool) or (
                type(default) is not type(given) and not (isinstance(default, list)
                                                          and isinstance(given, (list, tuple)))):
            raise ParameterError(f"parameter '{name}' = {given!r} has the wrong type: expected "
                                 f"{_type_name(default)} like the default {default!r}")
    desc = descriptor(description, read_only=read_only, float_range=float_range,
                      int_range=int_range, choices=choices)
    value = given if given is not None else default
    rng = float_range if float_range is not None else int_range
    if rng is not None and isinstance(value, (int, float)) and not isinstance(value, bool):
        if not (rng[0] <= value <= rng[1]):   # also refuses NaN
            raise ParameterError(f"parameter '{name}' = {value!r} is out of range "
                                 f"[{rng[0]!r}, {rng[1]!r}]: {description}")
    if choices and value not in choices:
        raise ParameterError(f"parameter '{name}' = {value!r} is not one of {', '.join(choices)}")
    from rclpy.exceptions import ParameterException
    try:
        result = node.declare_parameter(name, default, desc).value
    except ParameterException as exc:
        raise ParameterError(f"parameter '{name}': {exc}") from None
    if choices:
        _register_choices(node, name, tuple(choices))
    return result


def _register_choices(node, name, choices):
    table = getattr(node, '_heli_choices', None)
    if table is None:
        table = node._heli_choices = {}
        node.add_on_set_parameters_callback(choice_validator(table))
    table[name] = choices


JSON_PARAMETER_NOTE = ('Stored as a one-element JSON list when given as a JSON object, so that '
                       '`ros2 param dump` / `ros2 param load` round-trip (rclpy guesses the type of '
                       'each dumped string: a JSON object would read back as a YAML mapping).')


def declare_json_object(node, name, default_obj, description, read_only=True):
    """Declare a parameter holding a JSON object; returns the parsed object (a dict).

    The value may be given as a JSON object (``'{"type": "hover_hold"}'``) or as a JSON list
    holding one object; it is stored as the list form, which ``ros2 param load`` of a dump reads
    back as a string (a JSON object string reads back as a YAML mapping, and rclpy's
    ``get_parameter_value`` then fails on it). Raises :class:`ParameterError` for anything else.
    """
    overrides = getattr(node, '_parameter_overrides', None)
    text = None
    if overrides is not None and name in overrides:
        text = overrides[name].value
        if not isinstance(text, str):
            raise ParameterError(f"parameter '{name}' = {text!r}: expected a JSON object as a string")
        obj = parse_json_object(name, text)
        overrides[name] = Parameter(name, Parameter.Type.STRING, json.dumps([obj], sort_keys=False))
    default_text = json.dumps([default_obj]) if default_obj is not None else ''
    stored = declare(node, name, default_text, description + ' ' + JSON_PARAMETER_NOTE,
                     read_only=read_only)
    return parse_json_object(name, stored) if stored else None


def parse_json_object(name, text):
    """A JSON object, or a JSON list holding exactly one object -> the dict; else ParameterError."""
    if text == '':
        return None
    try:
        obj = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ParameterError(f"parameter '{name}': not valid JSON ({exc}): {text[:200]!r}") from None
    if isinstance(obj, list) and len(obj) == 1:
        obj = obj[0]
    if not isinstance(obj, dict):
        raise ParameterError(f"parameter '{name}': expected a JSON object, got {text[:200]!r}")
    return obj


def settable(node, names_to_attrs, check=None):
    """Make parameters settable at run time: a successful set updates ``node.<attr>`` at once.

    ``names_to_attrs``: ``{parameter name: attribute name}``. ``check(name, value)`` may return
    a reason to refuse. The range of the descriptor is checked by rclpy before this runs.
    """
    def on_set(params):
        for p in params:
            if p.name in names_to_attrs and check is not None:
                reason = check(p.name, p.value)
                if reason:
                    return SetParametersResult(successful=False, reason=reason)
        for p in params:
            attr = names_to_attrs.get(p.name)
            if attr is not None:
                setattr(node, attr, p.value)
                node.get_logger().info(f'parameter {p.name} set to {p.value!r}: in effect now')
        return SetParametersResult(successful=True)
    node.add_on_set_parameters_callback(on_set)


def choice_validator(choices_by_name):
    """on_set_parameters callback refusing values outside ``{name: (choice, ...)}`` with a reason."""
    def validate(params):
        for p in params:
            allowed = choices_by_name.get(p.name)
            if allowed is not None and p.value not in allowed:
                return SetParametersResult(
                    successful=False,
                    reason=f"parameter '{p.name}' = {p.value!r} is not one of {', '.join(allowed)}")
        return SetParametersResult(successful=True)
    return validate


class StepJoin:
    """Join the messages that answer one state step, from several inputs, in lockstep order.

    ``inputs`` names the streams (e.g. ``('state', 'reference')``). :meth:`put` files a message
    under its step; when every input holds step ``k``, ``on_complete(k, {name: msg})`` runs once
    and its return value is cached as the answer to ``k``. A step at or below the last completed
    one is not recomputed: a repeat of the last step returns the cached answer (idempotent
    answers, docs/graph.md), an older one is counted as stale and dropped.
    """

    def __init__(self, inputs, on_complete):
        self.inputs = tuple(inputs)
        self.on_complete = on_complete
        self.pending = {}
        self.last_step = -1
        self.last_answer = None
        self.stale = 0

    def put(self, name, step, msg):
        """File ``msg`` as input ``name`` for ``step``; returns the answer if this completed a step."""
        if step <= self.last_step:
            if step == self.last_step:
                return self.last_answer
            self.stale += 1
            return None
        slot = self.pending.setdefault(step, {})
        slot[name] = msg
        if len(slot) < len(self.inputs):
            return None
        del self.pending[step]
        for old in [k for k in self.pending if k < step]:  # inputs that never completed
            del self.pending[old]
            self.stale += 1
        self.last_step = step
        self.last_answer = self.on_complete(step, slot)
        return self.last_answer


class LatestJoin:
    """Realtime join: answer each state at once with the newest message of the other input.

    :meth:`put_other` keeps the newest other message (by its ``state_step``; an older one that
    arrives late is ignored). :meth:`put_state` answers a state newer than the last answered one
    with ``on_complete(k, {state_name: state, other_name: newest})``; before any other message
    came, or for a repeated or older state, it answers nothing (a repeat of the last step returns
    the cached answer, as :class:`StepJoin` does). ``stale`` counts the older states ignored.
    """

    def __init__(self, state_name, other_name, on_complete):
        self.state_name, self.other_name = state_name, other_name
        self.on_complete = on_complete
        self.other = None
        self.other_step = -1
        self.last_step = -1
        self.last_answer = None
        self.stale = 0

    def put_other(self, step, msg):
        if step >= self.other_step:
            self.other, self.other_step = msg, step
        return None

    def put_state(self, step, msg):
        if step <= self.last_step:
            if step == self.last_step:
                return self.last_answer
            self.stale += 1
            return None
        if self.other is None:
            return None
        self.last_step = step
        self.last_answer = self.on_complete(step, {self.state_name: msg, self.other_name: self.other})
        return self.last_answer


class LeanExecutor:
    """A single-threaded wait loop for one node, much cheaper per message than rclpy's executors.

    rclpy 7.1's SingleThreadedExecutor rebuilds its wait set through generators and context
    managers on every ``spin_once``: about 340 us of CPU per received message was measured here,
    which made the lockstep graph CPU-bound on 2 cores. This loop keeps one wait set and calls
    the node's callbacks directly: subscriptions (raw or not), services (so ``ros2 param`` works)
    and waitables (the QoS event handlers). No timers, no clients, no callback groups, no
    coroutines beyond the event handlers' — the graph's nodes use none of them.

    ``drain=N`` (the recorder): the ready subscriptions give up to N messages in one pass
    (round robin, so each topic keeps its order and a step's topics stay together), not one
    each per pass, so a loop that waits between passes pays the wait set's cost
    once per batch instead of once per message. A ``make_input(latest=True)`` subscription is
    conflated there too: it gives its newest message once per pass.
    """

    def __init__(self, node, drain=0, until=None):
        # one node, or several of one process (spin_nodes): one wait set for all of them
        self.nodes = list(node) if isinstance(node, (list, tuple)) else [node]
        self.node = self.nodes[0]
        self.drain = int(drain)   # 0: one message per ready subscription and pass
        # drain: a pass also ends early once until() is true (looked at every DRAIN_CHECK messages)
        self.until = until
        self._key = None
        self._ws = None

    def _rebuild(self):
        from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
        from rclpy.waitable import NumberOfEntities

        self.subs = [s for n in self.nodes for s in n.subscriptions]
        self.srvs = [s for n in self.nodes for s in n.services]
        self.waitables = [w for n in self.nodes for w in n.waitables]
        count = NumberOfEntities(len(self.subs), 0, 0, 0, len(self.srvs), 0)
        for w in self.waitables:
            count += w.get_num_entities()
        self._ws = _rclpy.WaitSet(count.num_subscriptions, count.num_guard_conditions,
                                  count.num_timers, count.num_clients, count.num_services,
                                  count.num_events, self.node.context.handle)

    def spin_once(self, timeout_sec=None):
        """Wait up to ``timeout_sec`` (None: forever) and run every ready callback once."""
        n = self.node
        # rclpy's Node keeps its entities in lists (the public properties are generators)
        key = tuple((len(getattr(m, '_subscriptions', ())), len(getattr(m, '_services', ())),
                     len(getattr(m, '_waitables', ()))) for m in self.nodes)
        if self._ws is None or key != self._key:
            self._rebuild()
            self._key = key
        ws = self._ws
        ws.clear_entities()
        for sub in self.subs:
            ws.add_subscription(sub.handle)
        for srv in self.srvs:
            ws.add_service(srv.handle)
        for w in self.waitables:
            w.add_to_wait_set(ws)
        ws.wait(-1 if timeout_sec is None else int(timeout_sec * 1e9))
        if not n.context.ok():
            from rclpy.executors import ExternalShutdownException
            raise ExternalShutdownException()
        ready = ws.get_ready_entities('subscription')
        if ready and self.drain:
            self._drain([sub for sub in self.subs if sub.handle.pointer in ready], self.drain,
                        self.until)
        elif ready:
            for sub in self.subs:
                if sub.handle.pointer in ready:
                    info = sub.handle.take_message(sub.msg_type, sub.raw)
                    if info is not None:
                        self._deliver(sub, info)
        ready = ws.get_ready_entities('service')
        if ready:
            for srv in self.srvs:
                if srv.handle.pointer in ready:
                    request, header = srv.handle.service_take_request(srv.srv_type.Request)
                    if header is not None:
                        srv.send_response(srv.callback(request, srv.srv_type.Response()), header)
        for w in self.waitables:
            if w.is_ready(ws):
                coro = w.execute(w.take_data())
                try:
                    coro.send(None)
                except StopIteration:
                    pass

    @staticmethod
    def _deliver(sub, info):
        """Hand ``info`` (a message just taken from ``sub``) to its callback; a conflated input
        with an ``accept`` check (:func:`make_input`) runs the check on every message waiting
        and gets the newest accepted one (the older accepted ones counted as conflated)."""
        accept = getattr(sub, 'heli_accept', None)
        if accept is None or not getattr(sub, 'heli_latest', False):
            LeanExecutor._call(sub, LeanExecutor._newest(sub, info))
            return
        best = info[0] if accept(info[0]) else None
        while True:
            newer = sub.handle.take_message(sub.msg_type, sub.raw)
            if newer is None:
                break
            if accept(newer[0]):
                if best is not None:
                    sub.heli_conflated += 1
                best = newer[0]
        if best is not None:
            sub.heli_callback(best)

    @staticmethod
    def _newest(sub, info):
        """``info`` (a message just taken from ``sub``), or for a conflated input
        (``make_input(latest=True)``) the newest one it holds, the older ones counted."""
        if getattr(sub, 'heli_latest', False):
            while True:
                newer = sub.handle.take_message(sub.msg_type, sub.raw)
                if newer is None:
                    break
                info = newer
                sub.heli_conflated += 1
        return info

    @staticmethod
    def _call(sub, taken):
        """The subscription's callback with the message, and with rmw's message info (source
        timestamp, publication sequence number) for one marked ``heli_with_info``."""
        if getattr(sub, 'heli_with_info', False):
            sub.callback(taken[0], taken[1])
        else:
            sub.callback(taken[0])

    DRAIN_CHECK = 100
    """A drained pass looks at its ``until`` every this many messages."""

    @staticmethod
    def _drain(subs, most, until=None):
        """What the ready ``subs`` hold, one message of each in turn (round robin: each topic's
        order is kept and the topics of one step stay together, as they arrived), at most
        ``most`` messages: a pass ends even while the publishers keep up with it, and as soon as
        ``until()`` is true (the recorder's stop signal, looked at every :attr:`DRAIN_CHECK`)."""
        taken = 0
        while subs and most > 0:
            left = []
            for sub in subs:
                info = sub.handle.take_message(sub.msg_type, sub.raw)
                if info is None:
                    continue
                if not getattr(sub, 'heli_latest', False):
                    left.append(sub)      # a conflated input gave its newest: nothing is left
                LeanExecutor._deliver(sub, info)
                most -= 1
                taken += 1
                if most <= 0:
                    return
                if until is not None and taken % LeanExecutor.DRAIN_CHECK == 0 and until():
                    return
            subs = left

    def spin(self):
        while self.node.context.ok():
            self.spin_once(1.0)


def flush_publishers(node, timeout_s=5.0, total_s=None):
    """Wait until every subscriber has acknowledged what ``node`` published (reliable QoS).

    Called before a node exits, so a recorder that lags behind still gets the last messages.
    ``timeout_s`` bounds the wait per publisher, ``total_s`` (None: no bound) all of them
    together: a reader that is gone without saying so (SIGKILL, SIGSTOP, or a process stopping
    at the same moment, as under ``ros2 launch``) never acknowledges, and ten publishers at 5 s
    each overran launch's 5-s SIGINT timeout (issue 23 item 10). Publishers without a matched
    subscriber are skipped.
    """
    import time

    from rclpy.duration import Duration

    deadline = None if total_s is None else time.monotonic() + float(total_s)
    for pub in list(getattr(node, '_publishers', ())):
        wait = float(timeout_s)
        if deadline is not None:
            wait = min(wait, deadline - time.monotonic())
            if wait <= 0:
                return
        try:
            if pub.get_subscription_count() == 0:
                continue
            pub.wait_for_all_acked(Duration(seconds=wait))
        except Exception:  # noqa: BLE001 - best effort at shutdown
            pass


def run_node(factory, name, body, args=None):
    """``main()`` of a graph node: init rclpy, build the node, run ``body``, shut down cleanly.

    SIGINT and SIGTERM only set a flag (``stop()`` turns true): ``body(node, stop)`` ends its loop
    and may still publish and flush, which rclpy's own handlers (they shut the context down at
    once) would not allow. The process exits with ``body``'s return value (None = 0). A
    ``ValueError`` from the constructor (a bad parameter) is printed as ``name: reason`` and the
    process exits with 2; so does an OSError (a file named by a parameter) or an rclpy
    parameter exception, and a command line rclpy cannot parse.
    """
    import os
    import signal
    import sys

    import rclpy
    from rclpy.signals import SignalHandlerOptions

    try:
        rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    except Exception as exc:  # noqa: BLE001 - e.g. a malformed -p rule or --params-file
        text = str(exc).strip().splitlines()[0]
        hint = (" (a JSON value must reach rcl as a YAML string: -p \"name:='{...}'\")"
                if 'Unknown YAML event' in text else '')
        print(f'{name}: bad command line or parameter file: {text}{hint}', file=sys.stderr)
        sys.exit(2)
    flag = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: flag.append(1))
    node = None
    code = 0
    try:
        node = factory()
        code = body(node, lambda: bool(flag)) or 0
    except (ValueError, OSError) as exc:   # a bad parameter or file: one line, no traceback
        print(f'{name}: {exc}', file=sys.stderr)
        code = 2
    except Exception as exc:  # noqa: BLE001
        from rclpy.exceptions import ParameterException
        if not isinstance(exc, ParameterException):
            raise
        print(f'{name}: {exc}', file=sys.stderr)
        code = 2
    finally:
        if node is not None:
            node.destroy_node()
        elif code == 2:
            # refused before the node existed: nothing to flush; exit at once (a half-built node's
            # handles must not hold the process in the interpreter's teardown)
            sys.stdout.flush()
            sys.stderr.flush()
            os._exit(2)
        rclpy.try_shutdown()
    sys.exit(code)


FLUSH_TOTAL_S = 2.0
"""An answering node's wait for its readers' acknowledgements at exit, all its publishers
together (:func:`flush_publishers`): inside launch's 5-s SIGINT timeout."""


def _answer_until_stopped(node, stop):
    import time

    nodes = node.nodes if isinstance(node, NodeGroup) else [node]
    executor = LeanExecutor(nodes)  # rclpy 7.1's EventsExecutor delivered nothing here
    while not stop() and nodes[0].context.ok():
        executor.spin_once(0.2)
    deadline = time.monotonic() + FLUSH_TOTAL_S
    for n in nodes:
        counts = getattr(n, 'input_counts', None)
        if counts is not None:   # what it refused, for run_experiment's summary (one line a node)
            n.get_logger().info(f'input counts: {json.dumps(counts(), sort_keys=True)}')
    for n in nodes:
        flush_publishers(n, total_s=max(0.0, deadline - time.monotonic()))


class NodeGroup:
    """Several answering nodes of one process (:func:`spin_nodes`); each is still its own node.

    ``factories``: ``(name, constructor)`` pairs, built in order. If one constructor refuses its
    parameters, the nodes already built are destroyed and the error goes on naming the node
    (``trajectory: ...``), so :func:`run_node` prints one line that says which node refused.
    """

    def __init__(self, factories):
        from rclpy.exceptions import ParameterException
        self.nodes = []
        try:
            for name, factory in factories:
                try:
                    self.nodes.append(factory())
                except (ValueError, OSError, ParameterException) as exc:
                    raise ValueError(f'{name}: {exc}') from exc
        except BaseException:
            self.destroy_node()
            raise

    def destroy_node(self):
        for n in reversed(self.nodes):
            n.destroy_node()
        self.nodes = []


def spin_node(factory, name, args=None):
    """``main()`` of a node that answers messages (:func:`run_node` with a lean spin loop).

    When stopped, the node flushes its publishers, so subscribers that lag, like the recorder,
    still receive everything.
    """
    run_node(factory, name, _answer_until_stopped, args)


def spin_nodes(factories, name, args=None):
    """``main()`` of several answering nodes in one process (composition: docs/graph.md);
    ``factories``: ``(node name, constructor)`` pairs (:class:`NodeGroup`).

    Every node keeps its name, parameters, topics and QoS; one lean wait loop serves them all, so
    a message between two of them and the wake-ups of one step cost one process instead of two.
    """
    run_node(lambda: NodeGroup(factories), name, _answer_until_stopped, args)


DOMAIN_LOCK_DIR = '/tmp/heli_feso_smc_domains'


def claim_domain_id():
    """Take a ROS_DOMAIN_ID in 1..101 that no other run or test on this machine holds.

    The claim is an exclusive flock on ``/tmp/heli_feso_smc_domains/<id>.lock``, held by the
    returned open file until it is closed or the process ends (the kernel drops it then, so a
    crashed run never blocks the next). The tests and the demo use it so that graphs running at
    the same time on one machine never see each other.

    Returns
    -------
    (int, file)
        The domain id and the lock file.
    """
    import fcntl
    import os
    import random
    import time

    os.makedirs(DOMAIN_LOCK_DIR, exist_ok=True)
    ids = list(range(1, 102))
    random.Random(os.getpid() ^ time.monotonic_ns()).shuffle(ids)
    for domain in ids:
        fh = open(os.path.join(DOMAIN_LOCK_DIR, f'{domain}.lock'), 'w')
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except OSError:
            fh.close()
            continue
        return domain, fh
    raise RuntimeError(f'no free ROS_DOMAIN_ID in 1..101 (all locked under {DOMAIN_LOCK_DIR}); '
                       'set ROS_DOMAIN_ID yourself')


SHM_DIR = '/dev/shm'
"""Where Fast DDS keeps its shared-memory transport's segments (``fastrtps_port<N>`` per port)."""


def remove_abandoned_shm_ports(min_age_s=10.0, shm_dir=SHM_DIR):
    """Remove Fast DDS shared-memory ports whose creator died before it had initialised them.

    Fast DDS (the default RMW's DDS) creates one shared-memory segment per port,
    ``fastrtps_port<N>``, and sizes it right after creating it. A process killed between the two
    (a SIGKILL, an OOM kill) leaves an empty file behind, and from then on every participant that
    opens port ``N`` -- the first participant of one ROS domain -- waits forever inside
    ``rcl_node_init`` (boost.interprocess spins until the segment is initialised). Seen here: a
    recorder that never printed a line, on the same domain, until the machine was rebooted.

    Such a segment is an empty ``fastrtps_port<N>`` file older than ``min_age_s`` (a live creator
    sizes it within microseconds); it is removed with its lock file (``_el``) and its named mutex
    (``sem.fastrtps_port<N>_mutex``), and the next participant creates all three afresh. Ports in
    use are never empty and are left alone.

    Returns
    -------
    list of str
        The names of the files removed (empty on a healthy machine, or without ``shm_dir``).
    """
    import os
    import re
    import time

    removed = []
    try:
        names = os.listdir(shm_dir)
    except OSError:
        return removed
    now = time.time()
    for name in names:
        if not re.fullmatch(r'fastrtps_port\d+', name):
            continue
        path = os.path.join(shm_dir, name)
        try:
            st = os.stat(path)
        except OSError:
            continue
        if st.st_size != 0 or now - st.st_mtime < min_age_s:
            continue
        for victim in (name, f'{name}_el', f'sem.{name}_mutex'):
            try:
                os.unlink(os.path.join(shm_dir, victim))
                removed.append(victim)
            except OSError:
                pass
    return removed


def status_message(msg_type, data):
    """A std_msgs/String carrying ``data`` as JSON."""
    msg = msg_type()
    msg.data = json.dumps(data, sort_keys=True)
    return msg


__all__ = [n for n in dir() if n.isupper() or n in (
    'graph_qos', 'input_qos', 'latched_qos', 'clock_qos', 'make_publisher', 'make_subscription',
    'make_input', 'LatestJoin', 'declare_mode', 'MODES', 'tag_frame', 'run_of', 'check_run_id', 'RunFilter', 'ParameterError',
    'declare_json_object', 'parse_json_object', 'settable', 'other_publishers', 'stamp_ns', 'set_stamp',
    'copy_answer_fields', 'StepJoin', 'LeanExecutor', 'flush_publishers', 'claim_domain_id', 'remove_abandoned_shm_ports', 'run_node', 'spin_node', 'spin_nodes', 'NodeGroup', 'descriptor', 'declare', 'choice_validator', 'status_message', 'Parameter')]
