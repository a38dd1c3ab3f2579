"""Node ``recorder``: every graph topic, raw (serialized, never decoded), into one split bag.

Thin shell around :class:`heli_sim_pkg.bag.SplitBagWriter`; the bag layout and the analysis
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
    Topics to record (default: every topic of ``heli_sim_pkg.bag.GRAPH_TOPICS``; also accepted:
    ``ECOSYSTEM_TOPICS``, /tf, /tf_static, /diagnostics, which a run records: docs/recording.md).
flush_duration_s : float
    Sim time after which the open MCAP chunk / sqlite3 transaction is written to the file
    (default 1.0): a SIGKILL or crash loses less than this once ``scripts/recover_bag.py``
    has recovered the unfinished split (docs/recording.md).
flush_period_s : float
    Wall-clock period of an extra flush while data is held (default 1.0; 0 = off): a stalled
    simulation does not keep its last second in memory.

Shutdown (docs/recording.md): SIGINT and SIGTERM set a flag; the spin loop then drains what is
already queued -- until one pass takes no message or ``DRAIN_MAX_S`` has passed, whichever
comes first, also while data keeps flowing -- closes the bag, logs the counts per topic and
exits 0. A write error (disk full) is logged naming the bag and the free space; the recorder
then exits 1 with every closed file listed and readable.

Run: ``scripts/start_recorder.sh --ros-args -p output:=/tmp/run1`` or
``python -m heli_sim_pkg.recorder_node --ros-args -p output:=/tmp/run1``.
"""

import faulthandler
import importlib
import signal
import sys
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
from rclpy.qos import QoSPolicyKind, QoSProfile  # noqa: E402
from rclpy.signals import SignalHandlerOptions  # noqa: E402

from heli_sim_pkg.bag import (BagWriteError, GRAPH_TOPICS, RECORDED_TOPICS, SimStamper,  # noqa: E402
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


def topic_qos(topic: str) -> QoSProfile:
    """The subscription QoS of ``topic``: the graph's own (heli_graph, docs/graph.md)."""
    return graph.clock_qos() if topic == graph.TOPIC_CLOCK else graph.graph_qos()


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
        for topic, typ in chosen.items():
            events = SubscriptionEventCallbacks(
                incompatible_qos=lambda ev, t=topic: self._on_incompatible(t, ev))
            self.subs.append(self.create_subscription(
                msg_class(typ), topic, lambda raw, t=topic: self._on_msg(t, raw),
                topic_qos(topic), raw=True, event_callbacks=events))
        faulthandler.cancel_dump_traceback_later()
        self.get_logger().info(f'recorder ready: {len(self.subs)} topics -> {output} '
                               f'({storage}, split every {split} s of sim time, flushed every '
                               f'{flush_sim} s of sim time)')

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


def main(args=None):
    """Entry point: init (own signal handling), record until SIGINT/SIGTERM, drain, close."""
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop = {'flag': False}

    def _handler(signum, _frame):
        stop['flag'] = True

    signal.signal(signal.SIGINT, _handler)
    signal.signal(signal.SIGTERM, _handler)
    try:
        node = Recorder()
    except ValueError as exc:
        print(f'recorder: {exc}', file=sys.stderr, flush=True)
        rclpy.try_shutdown()
        return 2
    executor = graph.LeanExecutor(node, drain=BATCH_MAX)
    t_stop = None
    try:
        while not stop['flag'] and node.write_error is None:
            n = node.received
            executor.spin_once(timeout_sec=0.1)
            node.maybe_flush()
            if node.received != n:
                time.sleep(BATCH_S)   # let a batch queue up: one wake-up for many messages
        if node.write_error is None:
            t_stop = time.monotonic()
            node.get_logger().info(f'stop signal: draining (what is queued, at most '
                                   f'{DRAIN_MAX_S} s)')
            before, stamp0 = node.received, node.stamper.latest_ns
            while time.monotonic() - t_stop < DRAIN_MAX_S:
                n = node.received
                executor.spin_once(timeout_sec=0.02)
                if node.received == n:
                    break   # nothing was queued
            node.get_logger().info(
                f'drained {node.received - before} messages in '
                f'{time.monotonic() - t_stop:.3f} s (sim time {stamp0 / 1e9:.3f} -> '
                f'{node.stamper.latest_ns / 1e9:.3f} s)')
    finally:
        node.close()
        if t_stop is not None:
            node.get_logger().info(f'stopped {time.monotonic() - t_stop:.3f} s after the stop '
                                   'signal')
        node.destroy_node()
        rclpy.try_shutdown()
    return EXIT_WRITE_ERROR if node.write_error is not None else 0


if __name__ == '__main__':
    sys.exit(main())
