"""/diagnostics of a controller node (issue 27): a thin publisher helper.

The report (heli_graph.conventions: level, key-values) is published with an answer at most once
per ``diagnostics_period_s`` of wall time, stamped with the answered state's sim time. Nothing is
published while the controller answers nothing (a monitor then shows it STALE; the simulator's
own report names the missing commands).
"""
import time

import heli_graph as graph
from diagnostic_msgs.msg import DiagnosticArray
from heli_graph import conventions


class ControllerDiagnostics:
    def __init__(self, node):
        self.node = node
        self.period_s = graph.declare(node, 'diagnostics_period_s', 1.0, 'Wall-clock period of '
                                      '/diagnostics, s; 0 = no /diagnostics.',
                                      read_only=True, float_range=(0.0, 3600.0))
        self.pub = (graph.make_publisher(node, DiagnosticArray, conventions.TOPIC_DIAGNOSTICS)
                    if self.period_s > 0 else None)
        self.last_wall = 0.0
        self.previous = None

    def status(self, step, faults):
        n = self.node
        return {'node': n.get_name(), 'controller_type': n.controller_type,
                'loop_rate_hz': n.loop_rate_hz, 'state_rate_hz': n.state_rate_hz, 'mode': n.mode,
                'step': int(step), 'fault_count': int(faults), 'run_id': n.run_id,
                'foreign_messages': n.runs.foreign,
                'conflated_inputs': sum(getattr(s, 'heli_conflated', 0) for s in n.subscriptions)}

    def maybe_publish(self, state_msg, faults):
        """With an answer to ``state_msg``: a report when the period has passed."""
        if self.pub is None:
            return
        now = time.monotonic()
        if now - self.last_wall < self.period_s:
            return
        self.last_wall = now
        data = self.status(state_msg.step, faults)
        level, text = conventions.controller_level(data, self.previous)
        self.previous = data
        self.pub.publish(conventions.diagnostic_array(graph.stamp_ns(state_msg.header.stamp), [
            conventions.diagnostic_status(f'{data["node"]}: controller', level, text, data,
                                          hardware_id=data['node'])]))
