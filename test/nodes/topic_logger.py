"""Test node: writes every message of some topics, serialized, to a JSON-lines file.

    topic_logger.py OUT.jsonl TOPIC:TYPE [TOPIC:TYPE ...]      (TYPE like interfaces_pkg/HeliState)

Each line: {"topic": ..., "hex": serialized CDR bytes}. Runs until SIGINT/SIGTERM, then drains
what is still queued and exits; the file is flushed after every message.
"""
import importlib
import json
import signal
import sys
import time

import heli_graph as graph
import rclpy
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions


def main():
    out_path, specs = sys.argv[1], sys.argv[2:]
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    stop = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.append(1))
    node = Node('test_topic_logger')
    out = open(out_path, 'w')
    last = [time.monotonic()]

    def writer(topic):
        def cb(raw):
            out.write(json.dumps({'topic': topic, 'hex': bytes(raw).hex()}) + '\n')
            out.flush()
            last[0] = time.monotonic()
        return cb

    for spec in specs:
        topic, type_name = spec.split(':')
        pkg, name = type_name.split('/')
        cls = getattr(importlib.import_module(f'{pkg}.msg'), name)
        qos = graph.clock_qos() if topic == graph.TOPIC_CLOCK else graph.graph_qos()
        graph.make_subscription(node, cls, topic, writer(topic), qos=qos, raw=True)
    print('topic_logger ready', flush=True)
    ex = graph.LeanExecutor(node)
    while not stop:
        ex.spin_once(timeout_sec=0.1)
    last[0] = time.monotonic()
    while time.monotonic() - last[0] < 0.5:  # drain
        ex.spin_once(timeout_sec=0.05)
    out.close()
    node.destroy_node()
    rclpy.try_shutdown()


if __name__ == '__main__':
    main()
