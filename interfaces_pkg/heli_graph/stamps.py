"""heli_graph.stamps: builtin_interfaces/Time in integer nanoseconds, and stamping a lockstep answer.

No rclpy: works on any message with the standard fields.
"""

def stamp_ns(stamp):
    """builtin_interfaces/Time -> integer nanoseconds."""
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def set_stamp(stamp, t_ns):
    """Write integer nanoseconds into a builtin_interfaces/Time (in place); returns it."""
    stamp.sec, stamp.nanosec = divmod(int(t_ns), 1_000_000_000)
    return stamp


def copy_answer_fields(answer, state_msg):
    """Stamp ``answer`` as the answer to ``state_msg`` (lockstep): header, state_stamp, state_step.

    The header's frame_id carries the state's run id with it (:func:`tag_frame`).
    """
    answer.header.stamp = state_msg.header.stamp
    answer.header.frame_id = state_msg.header.frame_id
    answer.state_stamp = state_msg.header.stamp
    answer.state_step = state_msg.step
    return answer


class SimTimeRate:
    """A per-state stream thinned to ``rate_hz`` of sim time: :meth:`due` is true for the first
    state of each period of ``1/rate_hz`` (counted from t = 0), false for the others and for a
    repeated state; ``rate_hz`` 0: every state. For the viewer topics in realtime (issue 29:
    every message costs its publisher and each reader CPU; docs/graph.md, "Realtime rates")."""

    def __init__(self, rate_hz):
        self.rate_hz = float(rate_hz)
        self._millihertz = round(self.rate_hz * 1000)   # integer arithmetic on the stamps
        self._last = None

    def due(self, t_ns):
        if self._millihertz <= 0:
            return True
        period = int(t_ns) * self._millihertz // 1_000_000_000_000
        if period == self._last:
            return False
        self._last = period
        return True
