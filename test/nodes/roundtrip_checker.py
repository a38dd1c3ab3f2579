"""Test node: publish one random message of every interfaces_pkg type, await the echo, compare.

Prints one line 'RESULT <json>' with, per type, whether the echo came back and equalled the
original field for field, then exits (0 when all matched).
"""
import json
import sys
import time

import rclpy
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy

sys.path.insert(0, __file__.rsplit('/', 1)[0])
from msg_fill import INTERFACE_MSGS, make, msg_class, to_data  # noqa: E402


def main(timeout_s=30.0):
    rclpy.init()
    node = Node('roundtrip_checker')
    qos = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
    sent, got, pubs = {}, {}, {}
    for i, name in enumerate(INTERFACE_MSGS):
        cls = msg_class(f'interfaces_pkg/{name}')
        sent[name] = make(name, seed=1000 + i)
        pubs[name] = node.create_publisher(cls, f'/rt/in/{name}', qos)
        node.create_subscription(cls, f'/rt/out/{name}',
                                 lambda m, n=name: got.setdefault(n, m), qos)
    deadline = time.monotonic() + timeout_s
    last_send = 0.0
    while len(got) < len(INTERFACE_MSGS) and time.monotonic() < deadline:
        if time.monotonic() - last_send > 0.5:  # resend until matched (discovery takes time)
            for name, pub in pubs.items():
                if name not in got and pub.get_subscription_count() > 0:
                    pub.publish(sent[name])
            last_send = time.monotonic()
        rclpy.spin_once(node, timeout_sec=0.05)
    result = {}
    for name in INTERFACE_MSGS:
        if name not in got:
            result[name] = 'no echo'
        else:
            a, b = to_data(sent[name]), to_data(got[name])
            result[name] = 'ok' if a == b else f'mismatch: sent {a} got {b}'
    print('RESULT ' + json.dumps(result), flush=True)
    node.destroy_node()
    rclpy.try_shutdown()
    return 0 if all(v == 'ok' for v in result.values()) else 1


if __name__ == '__main__':
    sys.exit(main())
