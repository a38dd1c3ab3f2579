"""heli_graph.qos: the graph's QoS profiles, incompatible-QoS logging, and the publishers and
subscriptions built with them (docs/graph.md, "QoS").
"""
from rclpy.event_handler import PublisherEventCallbacks, SubscriptionEventCallbacks
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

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
               accept=None, view=None):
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

    ``view(raw bytes) -> object`` (e.g. :class:`StateView`): the input is taken serialized and
    read by ``view`` instead of being built as a message (issue 29: building a HeliState was
    most of a small node's CPU per state); ``accept`` and the callback get the view. Bytes it
    cannot read (``ValueError``) are rejected, counted in ``sub.heli_unreadable`` and logged.
    """
    if accept is not None and raw:
        raise ValueError('make_input: accept needs deserialized messages (raw=False)')
    if view is not None and raw:
        raise ValueError('make_input: view reads the serialized bytes itself (raw=False)')
    wrapped = callback if accept is None else (lambda m: accept(m) and callback(m))
    if view is not None:   # under another executor than LeanExecutor: read here
        inner = wrapped
        wrapped = lambda m: inner(view(m) if isinstance(m, (bytes, bytearray)) else m)  # noqa: E731
    sub = make_subscription(node, msg_type, topic, wrapped, qos=input_qos(mode),
                            raw=raw or view is not None)
    sub.heli_latest = bool(latest)
    sub.heli_conflated = 0
    sub.heli_accept = accept
    sub.heli_callback = callback
    sub.heli_view = view
    sub.heli_unreadable = 0
    sub.heli_node = node
    return sub
