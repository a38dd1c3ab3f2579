"""Test helper node: publishes N known messages on every graph topic with the graph QoS, then exits.

    python test/nodes/fake_graph_publisher.py EXPECTED_JSON [N] [SEED] [READERS_JSON]

Content: every field random (seeded, test/nodes/msg_fill.py), header stamps increasing by 0.1 s
of sim time, ``step``/``state_step`` = message index; the String topics carry JSON.

Waits until every topic has a subscriber (with READERS_JSON ``{topic: n}``: n subscribers on those
topics; with two recorders, leaving once the first has matched would give the second nothing, as
a late reader gets the transient_local history only from a live publisher), publishes round-robin
over the topics, waits for every message to be acknowledged (``wait_for_all_acked``), writes
``{topic: [hex of serialized bytes, ...]}`` to EXPECTED_JSON (rclpy.serialization.serialize_message:
exactly the bytes on the wire) and exits 0.
"""
import json
import pathlib
import random
import sys
import time

import rclpy
from rclpy.duration import Duration
from rclpy.serialization import serialize_message

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import msg_fill  # noqa: E402

from heli_sim_pkg.recording.bag import GRAPH_TOPICS  # noqa: E402
from heli_sim_pkg.nodes.recorder_node import msg_class  # noqa: E402


def graph_qos(topic):
    """The graph's own publisher QoS (heli_graph), deep enough for every message of the burst
    (the latched status topics too: this helper publishes a burst on every topic)."""
    import heli_graph
    return heli_graph.clock_qos() if topic == '/clock' else heli_graph.graph_qos()


def fill(msg, rng):
    """msg_fill.fill, plus fixed-size arrays (``double[36]`` of Odometry's covariances)."""
    for field, type_str in msg.get_fields_and_field_types().items():
        if type_str.endswith(']') and not type_str.startswith('sequence<'):
            inner, size = type_str[:-1].split('[')
            setattr(msg, field, [msg_fill._value(inner, rng, field) for _ in range(int(size))])
        elif '/' in type_str and not type_str.startswith('sequence<'):
            fill(getattr(msg, field), rng)
        else:
            setattr(msg, field, msg_fill._value(type_str, rng, field))
    return msg


def make_msg(topic, typ, k, rng):
    cls = msg_class(typ)
    msg = cls()
    sec, nanosec = divmod(k * 100_000_000, 1_000_000_000)
    if typ == 'std_msgs/msg/String':
        msg.data = json.dumps({'topic': topic, 'k': k, 'step': k, 'finished': False})
        return msg
    fill(msg, rng)
    if typ == 'rosgraph_msgs/msg/Clock':
        msg.clock.sec, msg.clock.nanosec = sec, nanosec
        return msg
    msg.header.stamp.sec, msg.header.stamp.nanosec = sec, nanosec
    if hasattr(msg, 'state_step'):
        msg.state_step = k
        msg.state_stamp.sec, msg.state_stamp.nanosec = sec, nanosec
    if hasattr(msg, 'step'):
        msg.step = k
    return msg


def main():
    out = pathlib.Path(sys.argv[1])
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 10
    seed = int(sys.argv[3]) if len(sys.argv) > 3 else 0
    readers = json.loads(sys.argv[4]) if len(sys.argv) > 4 else {}
    unknown = sorted(set(readers) - set(GRAPH_TOPICS))
    if unknown:
        print(f'fake_graph_publisher: READERS_JSON: {unknown} are not graph topics', flush=True)
        return 2
    rng = random.Random(seed)
    rclpy.init()
    node = rclpy.create_node('fake_graph_publisher')
    pubs = {t: node.create_publisher(msg_class(typ), t, graph_qos(t))
            for t, typ in GRAPH_TOPICS.items()}
    deadline = time.monotonic() + 20.0
    while any(p.get_subscription_count() < readers.get(t, 1) for t, p in pubs.items()):
        if time.monotonic() > deadline:
            print('fake_graph_publisher: no subscriber on some topics', flush=True)
            return 3
        time.sleep(0.05)
    time.sleep(0.3)  # let the matching settle on both sides
    expected = {t: [] for t in GRAPH_TOPICS}
    for k in range(n):
        for topic, typ in GRAPH_TOPICS.items():
            msg = make_msg(topic, typ, k, rng)
            expected[topic].append(serialize_message(msg).hex())
            pubs[topic].publish(msg)
        time.sleep(0.005)
    ok = all(p.wait_for_all_acked(Duration(seconds=10)) for p in pubs.values())
    out.write_text(json.dumps(expected))
    print(f'fake_graph_publisher: published {n} per topic, all acked: {ok}', flush=True)
    node.destroy_node()
    rclpy.try_shutdown()
    return 0 if ok else 4


if __name__ == '__main__':
    sys.exit(main())
