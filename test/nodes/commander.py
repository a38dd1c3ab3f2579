"""Test node: answers every /heli/state with a RotorCommand, scripted by command-line options.

    commander.py [--wobble RAD] [--nan-at STEP] [--silent-after STEP] [--slam-at STEP]

The command is the state's own applied (trim) inputs plus ``wobble * sin(step / 10)`` on the
cyclics (deterministic, so two runs must match bit for bit); ``--nan-at`` sends a NaN collective
at one step, ``--silent-after`` stops answering after a step, ``--slam-at`` commands full cyclic
from a step on (the aircraft must then leave the envelope).
"""
import argparse
import math

import heli_graph as graph
from interfaces_pkg.msg import HeliState, RotorCommand
from rclpy.node import Node


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--wobble', type=float, default=0.002)
    ap.add_argument('--nan-at', type=int, default=-1)
    ap.add_argument('--silent-after', type=int, default=-1)
    ap.add_argument('--slam-at', type=int, default=-1)
    opts = ap.parse_args()

    def factory():
        node = Node('test_commander')
        pub = graph.make_publisher(node, RotorCommand, graph.TOPIC_ROTOR_CMD)
        trim = {}

        def on_state(s):
            if 0 <= opts.silent_after < s.step:
                return
            if not trim:
                trim['u'] = s.applied_inputs
            cmd = graph.copy_answer_fields(RotorCommand(), s)
            u = trim['u']
            w = opts.wobble * math.sin(s.step / 10.0)
            cmd.inputs.collective = u.collective
            cmd.inputs.lon_cyclic = u.lon_cyclic + w
            cmd.inputs.lat_cyclic = u.lat_cyclic - w
            cmd.inputs.tail_collective = u.tail_collective
            if s.step == opts.nan_at:
                cmd.inputs.collective = float('nan')
            if 0 <= opts.slam_at <= s.step:
                cmd.inputs.lat_cyclic = 0.15
            pub.publish(cmd)

        graph.make_subscription(node, HeliState, graph.TOPIC_STATE, on_state)
        return node

    graph.spin_node(factory, 'commander')


if __name__ == '__main__':
    main()
