"""Node ``trajectory``: streams the reference on /heli/reference, answering each state.

Thin shell: the trajectory is ``trajectory_pkg.trajectories.make_trajectory(spec)``; for each
``/heli/state`` message (step k, stamp t_k) it publishes the reference at t_k, stamped as the
answer to that state (docs/graph.md), in lockstep and in realtime alike, so references are a
pure function of sim time.
"""
import math

import heli_graph as graph
from geometry_msgs.msg import PoseStamped
from heli_graph import conventions
from heli_graph.convert import reference_msg
from interfaces_pkg.msg import HeliState, TrajectoryReference
from rclpy.node import Node


from .reference import reference_at
from .trajectories import make_trajectory


class TrajectoryNode(Node):
    def __init__(self):
        super().__init__('trajectory')
        spec_dict = graph.declare_json_object(
            self, 'trajectory', {'type': 'hover_hold'},
            'Trajectory spec as JSON: the `trajectory` section of a scenario '
            '(docs/scenarios.md), e.g. {"type": "figure8_climb", "size_x_m": 40}.')
        position = graph.declare(self, 'initial_position_ned', [0.0, 0.0, -10.0],
                                 'Default start position for specs that omit it, NED, m.', read_only=True)
        yaw_deg = graph.declare(self, 'initial_yaw_deg', 0.0, 'Default yaw for specs that omit it, deg.',
                                read_only=True, float_range=(-360.0, 360.0))
        self.run_id = graph.check_run_id(graph.declare(
            self, 'run_id', '', 'Answer only states of this run id (header.frame_id "ned;run=ID"; '
            'empty: untagged states); others, and untagged ones when set, are ignored and '
            'counted (docs/graph.md, "Isolation").', read_only=True))
        self.runs = graph.RunFilter(self, self.run_id)
        if len(position) != 3 or not all(math.isfinite(x) for x in position):
            raise ValueError(f"parameter 'initial_position_ned' = {list(position)} must be 3 finite "
                             'numbers (m)')
        self.trajectory = make_trajectory(spec_dict, list(position), yaw_deg)
        self.pub = graph.make_publisher(self, TrajectoryReference, graph.TOPIC_REFERENCE)
        # the reference as a pose in map (ENU/FLU) for RViz/Foxglove (issue 27, docs/graph.md)
        self.pub_pose = (graph.make_publisher(self, PoseStamped, conventions.TOPIC_REFERENCE_POSE)
                         if graph.declare(self, 'reference_pose', True, 'Also publish '
                                          f'{conventions.TOPIC_REFERENCE_POSE} (PoseStamped in map).',
                                          read_only=True) else None)
        self.pose_rate = graph.SimTimeRate(graph.declare(
            self, 'viewer_rate_hz', 0.0, f'Rate of {conventions.TOPIC_REFERENCE_POSE} (for the '
            'viewers) in sim time, Hz; 0 = with every reference. run_experiment.sh sets 50 in '
            'realtime (docs/graph.md, "Realtime rates").', read_only=True,
            float_range=(0.0, 2000.0)))
        self.join = graph.StepJoin(('state',), self._answer)
        self.mode = graph.declare_mode(self)
        # every waiting state is checked for its run id (counted if refused), the newest accepted
        # answered; read from its bytes (heli_graph.StateView: header and step, no message built)
        graph.make_input(self, HeliState, graph.TOPIC_STATE, self._on_state, latest=True,
                         mode=self.mode, accept=lambda m: self.runs.accept(m, graph.TOPIC_STATE),
                         view=graph.StateView)
        self.get_logger().info(f'trajectory {spec_dict.get("type")} ready')

    def _on_state(self, m):
        self._publish(self.join.put('state', m.step, m))

    def input_counts(self):
        """What this node refused of its inputs (logged when it stops: heli_graph.spin_node)."""
        return dict(self.runs.counts(), stale_states=self.join.stale)

    def _answer(self, step, msgs):
        state = msgs['state']
        t_s = graph.stamp_ns(state.header.stamp) * 1e-9
        return graph.copy_answer_fields(reference_msg(reference_at(self.trajectory, t_s)), state)

    def _publish(self, answer):
        if answer is not None:
            self.pub.publish(answer)
            if self.pub_pose is not None and self.pose_rate.due(graph.stamp_ns(answer.state_stamp)):
                self.pub_pose.publish(conventions.reference_pose_from_msg(answer))


def main(args=None):
    graph.spin_node(TrajectoryNode, 'trajectory', args)


if __name__ == '__main__':
    main()
