"""Node ``disturbance``: plays a disturbance schedule on sim time, on /heli/disturbance.

Thin shell around :class:`heli_sim_pkg.world.disturbances.DisturbanceSchedule`: for each
``/heli/state`` (step k, stamp t_k) it publishes ``schedule.sample(t_k)`` stamped as the answer
to that state (docs/graph.md). The schedule is a pure function of time and seed, so a run
repeats exactly. Run heli_sim with ``wait_for_disturbance:=true`` in lockstep so every step
applies the disturbance of its own time.
"""
import json

import heli_graph as graph
from heli_graph.convert import disturbance_msg
from interfaces_pkg.msg import Disturbance, HeliState
from rclpy.node import Node

from ..world.disturbances import DisturbanceSchedule, make_event


def schedule_from_json(text, seed, duration_s):
    """Build a schedule from the JSON list of events of a scenario (docs/scenarios.md)."""
    try:
        events = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ValueError(f'parameter disturbances: not valid JSON ({exc}): {text!r}') from None
    if not isinstance(events, list):
        raise ValueError(f'parameter disturbances: expected a JSON list of events, got {text!r}')
    return DisturbanceSchedule([make_event(ev, i) for i, ev in enumerate(events)], seed=seed,
                               horizon_s=duration_s if duration_s > 0 else None)


class DisturbanceNode(Node):
    def __init__(self):
        super().__init__('disturbance')
        text = graph.declare(self, 'disturbances', '[]', 'Events as JSON: the `disturbances` list of a '
                             'scenario (docs/scenarios.md), e.g. [{"type": "pulse", "start_s": 5, '
                             '"width_s": 1, "moment_nm": 10, "axes": ["x"]}].', read_only=True)
        seed = graph.declare(self, 'seed', 0, 'Seed of the turbulence generator.', read_only=True,
                             int_range=(0, 2**31 - 1))
        duration = graph.declare(self, 'duration_s', 0.0, 'Run duration, s (end of open-ended '
                                 'turbulence; events must start before it); 0 = open.',
                                 read_only=True, float_range=(0.0, 86400.0))
        self.run_id = graph.check_run_id(graph.declare(
            self, 'run_id', '', 'Answer only states of this run id (header.frame_id "ned;run=ID"; '
            'empty: untagged states); others, and untagged ones when set, are ignored and '
            'counted (docs/graph.md, "Isolation").', read_only=True))
        self.runs = graph.RunFilter(self, self.run_id)
        self.schedule = schedule_from_json(text, seed, duration)
        self.pub = graph.make_publisher(self, Disturbance, graph.TOPIC_DISTURBANCE)
        self.join = graph.StepJoin(('state',), self._answer)
        self.mode = graph.declare_mode(self)
        # every waiting state is checked for its run id (counted if refused), the newest accepted
        # answered; read from its bytes (heli_graph.StateView: header and step, no message built)
        graph.make_input(self, HeliState, graph.TOPIC_STATE, self._on_state, latest=True,
                         mode=self.mode, accept=lambda m: self.runs.accept(m, graph.TOPIC_STATE),
                         view=graph.StateView)
        self.get_logger().info(f'{len(self.schedule.events)} disturbance event(s), seed {seed}')

    def _on_state(self, m):
        self._publish(self.join.put('state', m.step, m))

    def input_counts(self):
        """What this node refused of its inputs (logged when it stops: heli_graph.spin_node)."""
        return dict(self.runs.counts(), stale_states=self.join.stale)

    def _answer(self, step, msgs):
        state = msgs['state']
        sample = self.schedule.sample(graph.stamp_ns(state.header.stamp) * 1e-9)
        return graph.copy_answer_fields(disturbance_msg(sample), state)

    def _publish(self, answer):
        if answer is not None:
            self.pub.publish(answer)


def main(args=None):
    graph.spin_node(DisturbanceNode, 'disturbance', args)


if __name__ == '__main__':
    main()
