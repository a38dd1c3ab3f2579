"""Node ``recorder``: every graph topic, raw (serialized, never decoded), into one split bag.

Thin shell around :class:`heli_sim_pkg.recording.bag.SplitBagWriter`; the bag layout and the analysis
are described in docs/analysis.md.

Parameters
----------
output : str
    Bag directory (required). An existing non-empty directory is refused.
storage : str
    ``mcap`` (default) or ``sqlite3``.
split_duration_s : float
    Sim-time length of one storage file (default 5.0).
topics : string array
    Topics to record (default: every topic of ``heli_sim_pkg.recording.bag.GRAPH_TOPICS``; also accepted:
    ``ECOSYSTEM_TOPICS``, /tf, /tf_static, /diagnostics, which a run records: docs/recording.md).
flush_duration_s : float
    Sim time after which the open MCAP chunk / sqlite3 transaction is written to the file
    (default 1.0): a SIGKILL or crash loses less than this once ``scripts/recover_bag.py``
    has recovered the unfinished split (docs/recording.md).
flush_period_s : float
    Wall-clock period of an extra flush while data is held (default 1.0; 0 = off): a stalled
    simulation does not keep its last second in memory.

Shutdown (docs/recording.md): SIGINT and SIGTERM are taken by a thread of their own at their
arrival (:class:`StopSignal`); a drain pass in progress ends within 100 messages, then the spin
loop drains what is already queued -- until one pass takes no message or ``DRAIN_MAX_S`` has
passed since the signal arrived, whichever comes first, also while data keeps flowing --
closes the bag, logs the counts per topic and the time since the signal, and exits 0. A write
error (disk full) is logged naming the bag and the free space; the recorder
then exits 1 with every closed file listed and readable.

Run: ``scripts/start_recorder.sh --ros-args -p output:=/tmp/run1`` or
``python -m heli_sim_pkg.nodes.recorder_node --ros-args -p output:=/tmp/run1``.
"""

import collections
import faulthandler
import importlib
import signal
import sys
import threading
import time

STARTUP_STACK_DUMP_S = 20.0
"""A recorder not ready this long after its start writes every thread's Python stack to its log
(:func:`faulthandler.dump_traceback_later`; once, the run goes on): clean-clone test runs have
seen, about once per full run, a recorder that stayed silent until it was killed, and this says
where it waits (docs/testing.md, "DDS in the tests"). Armed only when this module is the
program (the ``recorder`` entry point or ``python -m``), before the imports that could hang."""
if __name__ == '__main__' or sys.argv[0].rsplit('/', 1)[-1] == 'recorder':
    faulthandler.dump_traceback_later(STARTUP_STACK_DUMP_S)

import heli_graph as graph  # noqa: E402 (after the watchdog on purpose)
import rclpy  # noqa: E402
from rclpy.event_handler import SubscriptionEventCallbacks  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.qos import DurabilityPolicy, QoSPolicyKind, QoSProfile  # noqa: E402
from rclpy.signals import SignalHandlerOptions  # noqa: E402

from heli_sim_pkg.recording.bag import (BagWriteError, GRAPH_TOPICS, RECORDED_TOPICS, SimStamper,  # noqa: E402
                                        SplitBagWriter)

DRAIN_MAX_S = 0.5
"""After a stop signal the recorder takes what is already queued for at most this long (wall)."""

BATCH_S = 0.01
"""After a pass that took messages the recorder sleeps this long (wall); the next pass takes the
batch that queued up meanwhile (``LeanExecutor(drain=BATCH_MAX)``), so the wait set's cost is paid
once per batch, not once per message: 0.5-0.7 ms of CPU per recorded step instead of 1.1-1.4
(docs/recording.md, "Batches"). DDS acknowledges a message when it reaches the reader's queue
(depth 1000), not when it is taken: nothing waits for the recorder's sleep."""

BATCH_MAX = 2000
"""At most this many messages per pass (~0.1 s of writing): the stop flag and the wall-clock
flush are looked at between passes, also when the graph publishes as fast as they are taken."""

EXIT_WRITE_ERROR = 1
"""Exit status after a write error (disk full): the bag holds what was written before it."""


def policy_name(kind) -> str:
    """Name of an rclpy ``QoSPolicyKind`` (bit flags: 1 INVALID, 2 DURABILITY, 4 DEADLINE, ...).

    rclpy reports the incompatible policy of a QoS event as one of these flag values, not as
    an index; an unknown value is returned as its number.
    """
    try:
        return QoSPolicyKind(int(kind)).name
    except (ValueError, TypeError):
        return str(kind)


VOLATILE_TOPICS = (graph.TOPIC_STATE, graph.TOPIC_STATE_ESTIMATE, graph.TOPIC_CLOCK)
"""Recorded with one volatile subscription: a default-QoS publisher (``ros2 topic pub``: reliable,
volatile, depth 10), e.g. a spoofed state, matches it, and the simulator's startup gate
(``min_state_subscribers``, ``min_estimate_subscribers``, ``min_clock_subscribers``) holds the
first step until the recorder's reader is matched, so the transient-local history is not needed
(docs/recording.md, "What is recorded")."""

DUAL_TOPICS = (graph.TOPIC_ROTOR_CMD, graph.TOPIC_DISTURBANCE, graph.TOPIC_REFERENCE,
               graph.TOPIC_ATTITUDE_SETPOINT)
"""The answering nodes' outputs, which a user can also send by hand: a transient-local
subscription (the graph's history, for a reader matched after the node's first messages) AND a
volatile one (default-QoS publishers, which a transient-local reader cannot match). A graph
message reaches both; the second copy is recognised by its writer's source timestamp and
publication sequence number and not written."""

DEPTH = 1000
"""History depth of every recorder subscription but the latched topics' (5 s at 200 Hz)."""

SEEN_MAX = 20000
"""Per dual topic: how many (source timestamp, sequence number) keys of messages taken once are
kept to recognise their second copy (far more than the two queues can differ by)."""


def topic_qos(topic: str, volatile: bool = False) -> QoSProfile:
    """The recorder's subscription QoS of ``topic``: reliable, depth :data:`DEPTH`; volatile for
    :data:`VOLATILE_TOPICS` (and the second subscription of a dual topic), transient-local for
    the rest (the latched topics too: a deep reader queue keeps every status the recorder has
    not taken yet)."""
    qos = graph.graph_qos()
    qos.depth = DEPTH
    if volatile or topic in VOLATILE_TOPICS:
        qos.durability = DurabilityPolicy.VOLATILE
    return qos


def msg_class(type_name: str):
    """``pkg/msg/Name`` -> the rclpy message class."""
    pkg, _, name = type_name.split('/')
    return getattr(importlib.import_module(f'{pkg}.msg'), name)


class Recorder(Node):
    """Raw subscriptions on the chosen topics, written to a :class:`SplitBagWriter`."""

    def __init__(self):
        super().__init__('recorder')
        self.declare_parameter('output', '')
        self.declare_parameter('storage', 'mcap')
        self.declare_parameter('split_duration_s', 5.0)
        self.declare_parameter('topics', list(GRAPH_TOPICS))
        self.declare_parameter('flush_duration_s', 1.0)
        self.declare_parameter('flush_period_s', 1.0)
        output = self.get_parameter('output').value
        storage = self.get_parameter('storage').value
        split = self.get_parameter('split_duration_s').value
        topics = list(self.get_parameter('topics').value)
        flush_sim = self.get_parameter('flush_duration_s').value
        self.flush_period_s = float(self.get_parameter('flush_period_s').value or 0.0)
        if not output:
            raise ValueError('output: the parameter is required (the bag directory to write)')
        unknown = [t for t in topics if t not in RECORDED_TOPICS]
        if unknown:
            raise ValueError(f'topics: {unknown} are not graph topics (known: '
                             f'{", ".join(RECORDED_TOPICS)})')
        chosen = {t: RECORDED_TOPICS[t] for t in topics}
        self.writer = SplitBagWriter(output, storage=storage, split_duration_s=split,
                                     topics=chosen, flush_duration_s=flush_sim)
        self.stamper = SimStamper(chosen)
        self.received = 0
        self.write_error = None
        self.last_flush_time = time.monotonic()
        self.subs = []
        self.seen = {}          # dual topic -> keys of messages taken once (OrderedDict)
        self.duplicates = 0
        for topic, typ in chosen.items():
            # a dual topic's transient-local reader cannot match a volatile publisher: its
            # volatile twin records that one, so that mismatch is not an error
            self.subs.append(self._subscribe(topic, typ, topic_qos(topic),
                                             durability_covered=topic in DUAL_TOPICS))
            if topic in DUAL_TOPICS:
                self.seen[topic] = collections.OrderedDict()
                self.subs.append(self._subscribe(topic, typ, topic_qos(topic, volatile=True)))
        faulthandler.cancel_dump_traceback_later()
        self.get_logger().info(f'recorder ready: {len(chosen)} topics -> {output} '
                               f'({storage}, split every {split} s of sim time, flushed every '
                               f'{flush_sim} s of sim time)')

    def _subscribe(self, topic, typ, qos, durability_covered=False):
        def on_incompatible(ev, t=topic):
            if durability_covered and policy_name(ev.last_policy_kind) == 'DURABILITY':
                return
            self._on_incompatible(t, ev)
        events = SubscriptionEventCallbacks(incompatible_qos=on_incompatible)
        if topic not in DUAL_TOPICS:
            return self.create_subscription(msg_class(typ), topic,
                                            lambda raw, t=topic: self._on_msg(t, raw), qos,
                                            raw=True, event_callbacks=events)
        sub = self.create_subscription(msg_class(typ), topic,
                                       lambda raw, info, t=topic: self._on_dual(t, raw, info),
                                       qos, raw=True, event_callbacks=events)
        sub.heli_with_info = True      # heli_graph.LeanExecutor passes rmw's message info
        return sub

    def _on_dual(self, topic, raw, info):
        """A message of a dual topic: written unless it is the second copy of one already taken
        (the same writer's source timestamp and sequence number, through the other subscription)."""
        key = (info.get('source_timestamp'), info.get('publication_sequence_number'))
        seen = self.seen[topic]
        if key in seen:
            del seen[key]
            self.duplicates += 1
            return
        seen[key] = None
        if len(seen) > SEEN_MAX:
            seen.popitem(last=False)
        self._on_msg(topic, raw)

    def _on_incompatible(self, topic, event):
        self.get_logger().error(f'incompatible QoS on {topic}: policy '
                                f'{policy_name(event.last_policy_kind)} '
                                f'(total {event.total_count})')

    def _on_msg(self, topic, raw):
        self.received += 1
        if self.write_error is not None:
            return
        try:
            stamp = self.stamper.stamp(topic, raw)
        except ValueError as exc:
            self.get_logger().error(f'{topic}: message not recorded: {exc}')
            return
        try:
            self.writer.write(topic, stamp, raw)
        except BagWriteError as exc:
            self._on_write_error(exc)

    def _on_write_error(self, exc):
        self.write_error = exc
        self.get_logger().error(f'recording stopped: {exc}')

    def maybe_flush(self):
        """The wall-clock flush (``flush_period_s``); called from the spin loop."""
        if self.flush_period_s <= 0 or self.write_error is not None:
            return
        now = time.monotonic()
        if now - self.last_flush_time >= self.flush_period_s:
            self.last_flush_time = now
            try:
                self.writer.flush()
            except BagWriteError as exc:
                self._on_write_error(exc)

    def close(self):
        """Close the bag and log the counts per topic."""
        try:
            self.writer.close()
        except BagWriteError as exc:
            self._on_write_error(exc)
        counts = ', '.join(f'{t}: {n}' for t, n in self.writer.counts.items())
        self.get_logger().info(f'bag closed: {self.writer.path} ({len(self.writer.files)} '
                               f'files, {sum(self.writer.counts.values())} messages; {counts})')


class StopSignal:
    """SIGINT/SIGTERM, timed from their arrival (docs/recording.md, "Stop on SIGINT/SIGTERM").

    The two signals are blocked in every thread (set before rclpy starts the DDS threads, which
    inherit the mask) and taken by a thread of their own in :func:`signal.sigwait`, which wakes
    when the signal is delivered, whatever the main thread is doing (a long drain pass, a split
    close), and notes the time. A Python handler would run only when the main thread next runs
    Python code between two calls into rcl: that is what the log used to time from (issue 23:
    "stopped 1.3 s after the stop signal" 22 s after it).
    """

    SIGNALS = (signal.SIGINT, signal.SIGTERM)

    def __init__(self):
        self.at = None          # time.monotonic() at the first signal's arrival
        self.signum = None
        signal.pthread_sigmask(signal.SIG_BLOCK, self.SIGNALS)
        self._thread = threading.Thread(target=self._wait, name='stop-signal', daemon=True)
        self._thread.start()

    def _wait(self):
        while True:
            signum = signal.sigwait(self.SIGNALS)
            if self.at is None:
                self.at = time.monotonic()
                self.signum = signum

    def __call__(self):
        return self.at is not None

    def since(self):
        """Seconds since the signal arrived (0 before it)."""
        return 0.0 if self.at is None else time.monotonic() - self.at


def main(args=None):
    """Entry point: init (own signal handling), record until SIGINT/SIGTERM, drain, close."""
    stop = StopSignal()      # before rclpy.init: its threads inherit the blocked signals
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    try:
        node = Recorder()
    except ValueError as exc:
        print(f'recorder: {exc}', file=sys.stderr, flush=True)
        rclpy.try_shutdown()
        return 2
    executor = graph.LeanExecutor(node, drain=BATCH_MAX, until=stop)
    stopping = False
    try:
        while not stop() and node.write_error is None:
            n = node.received
            executor.spin_once(timeout_sec=0.1)
            node.maybe_flush()
            if node.received != n and not stop():
                time.sleep(BATCH_S)   # let a batch queue up: one wake-up for many messages
        if node.write_error is None:
            stopping = True
            node.get_logger().info(f'stop signal: draining (what is queued, until {DRAIN_MAX_S} s '
                                   f'after the signal; {signal.Signals(stop.signum).name} arrived '
                                   f'{stop.since():.3f} s ago)')
            before, stamp0 = node.received, node.stamper.latest_ns
            # the drain passes end on their own deadline, not on the stop flag
            executor.until = lambda: stop.since() >= DRAIN_MAX_S
            t_drain = time.monotonic()
            while stop.since() < DRAIN_MAX_S:
                n = node.received
                executor.spin_once(timeout_sec=0.02)
                if node.received == n:
                    break   # nothing was queued
            node.get_logger().info(
                f'drained {node.received - before} messages in '
                f'{time.monotonic() - t_drain:.3f} s (sim time {stamp0 / 1e9:.3f} -> '
                f'{node.stamper.latest_ns / 1e9:.3f} s)')
    finally:
        node.close()
        if stopping:
            node.get_logger().info(f'stopped {stop.since():.3f} s after the stop signal arrived '
                                   f'({node.duplicates} second copies of dual-topic messages '
                                   'not written)')
        node.destroy_node()
        rclpy.try_shutdown()
    return EXIT_WRITE_ERROR if node.write_error is not None else 0


if __name__ == '__main__':
    sys.exit(main())
