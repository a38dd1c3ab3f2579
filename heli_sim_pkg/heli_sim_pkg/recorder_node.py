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
    Topics to record (default: every topic of ``heli_sim_pkg.bag.GRAPH_TOPICS``).

Shutdown: SIGINT and SIGTERM set a flag; the spin loop then drains (takes messages until
``DRAIN_QUIET_S`` pass without one), closes the bag, logs the counts per topic and exits 0.

Run: ``scripts/start_recorder.sh --ros-args -p output:=/tmp/run1`` or
``python -m heli_sim_pkg.recorder_node --ros-args -p output:=/tmp/run1``.
"""

import importlib
import signal
import sys
import time

import heli_graph as graph
import rclpy
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.node import Node
from rclpy.qos import QoSProfile
from rclpy.signals import SignalHandlerOptions

from heli_sim_pkg.bag import GRAPH_TOPICS, SimStamper, SplitBagWriter

DRAIN_QUIET_S = 0.5
"""After a stop signal, the recorder keeps taking messages until this long passes without one."""

_POLICY_NAMES = {0: 'INVALID', 1: 'DURABILITY', 2: 'DEADLINE', 3: 'LIVELINESS',
                 4: 'RELIABILITY', 5: 'HISTORY', 6: 'LIFESPAN', 7: 'DEPTH',
                 8: 'LIVELINESS_LEASE_DURATION', 9: 'AVOID_ROS_NAMESPACE_CONVENTIONS'}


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
        output = self.get_parameter('output').value
        storage = self.get_parameter('storage').value
        split = self.get_parameter('split_duration_s').value
        topics = list(self.get_parameter('topics').value)
        if not output:
            raise ValueError('output: the parameter is required (the bag directory to write)')
        unknown = [t for t in topics if t not in GRAPH_TOPICS]
        if unknown:
            raise ValueError(f'topics: {unknown} are not graph topics (known: '
                             f'{", ".join(GRAPH_TOPICS)})')
        chosen = {t: GRAPH_TOPICS[t] for t in topics}
        self.writer = SplitBagWriter(output, storage=storage, split_duration_s=split,
                                     topics=chosen)
        self.stamper = SimStamper(chosen)
        self.last_msg_time = time.monotonic()
        self.subs = []
        for topic, typ in chosen.items():
            events = SubscriptionEventCallbacks(
                incompatible_qos=lambda ev, t=topic: self._on_incompatible(t, ev))
            self.subs.append(self.create_subscription(
                msg_class(typ), topic, lambda raw, t=topic: self._on_msg(t, raw),
                topic_qos(topic), raw=True, event_callbacks=events))
        self.get_logger().info(f'recorder ready: {len(self.subs)} topics -> {output} '
                               f'({storage}, split every {split} s of sim time)')

    def _on_incompatible(self, topic, event):
        policy = _POLICY_NAMES.get(int(event.last_policy_kind), str(event.last_policy_kind))
        self.get_logger().error(f'incompatible QoS on {topic}: policy {policy} '
                                f'(total {event.total_count})')

    def _on_msg(self, topic, raw):
        self.last_msg_time = time.monotonic()
        try:
            stamp = self.stamper.stamp(topic, raw)
        except ValueError as exc:
            self.get_logger().error(f'{topic}: message not recorded: {exc}')
            return
        self.writer.write(topic, stamp, raw)

    def close(self):
        """Close the bag and log the counts per topic."""
        self.writer.close()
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
    executor = graph.LeanExecutor(node)
    try:
        while not stop['flag']:
            executor.spin_once(timeout_sec=0.1)
        node.get_logger().info('stop signal: draining')
        node.last_msg_time = time.monotonic()
        while time.monotonic() - node.last_msg_time < DRAIN_QUIET_S:
            executor.spin_once(timeout_sec=0.05)
    finally:
        node.close()
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
