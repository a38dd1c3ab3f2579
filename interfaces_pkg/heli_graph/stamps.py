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
