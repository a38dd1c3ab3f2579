"""heli_graph.runs: run ids in ``header.frame_id`` and the filter that keeps the runs of one domain
apart (docs/graph.md, "Isolation").
"""
from .parameters import ParameterError

RUN_TAG = ';run='


def tag_frame(frame_id, run_id):
    """``header.frame_id`` carrying a run id: ``'ned'`` -> ``'ned;run=<id>'`` (no id: unchanged)."""
    return f'{frame_id}{RUN_TAG}{run_id}' if run_id else frame_id


def run_of(frame_id):
    """The run id a ``header.frame_id`` carries ('' when it carries none)."""
    i = frame_id.find(RUN_TAG)
    return '' if i < 0 else frame_id[i + len(RUN_TAG):]


def check_run_id(run_id):
    """A run id is '' (untagged) or 1-64 characters of [A-Za-z0-9_-]; returns it or raises ParameterError."""
    import re
    if run_id and not re.fullmatch(r'[A-Za-z0-9_-]{1,64}', run_id):
        raise ParameterError(f"parameter 'run_id' = {run_id!r} must be empty or 1-64 characters "
                             'of A-Z a-z 0-9 _ -')
    return run_id


class RunFilter:
    """Drops and counts input messages that are not of this node's run (docs/graph.md, "Isolation").

    A message belongs to the run whose id its ``header.frame_id`` carries (:func:`tag_frame`;
    '' = untagged). A node with ``run_id`` X accepts only messages of run X: a message of another
    run is ignored and counted (``foreign``, per run id in ``foreign_runs``), and so is an
    untagged one (``untagged``): while a tagged run is in progress an untagged message is a
    spoof, or a message sent by hand without the run's tag (issue 23: a plain rclpy publisher of
    /heli/state was answered by trajectory and disturbance, and their answers flown). Both are
    logged (throttled, naming the topic and what to do). An untagged node (``run_id`` '')
    accepts only untagged messages. Runs started with different ``run_id`` parameters on one
    domain therefore never answer each other, and a hand-sent input reaches a tagged run only
    with the run's tag (``header: {frame_id: 'ned;run=ID'}``).
    """

    def __init__(self, node, run_id):
        self.node = node
        self.run_id = run_id
        self.foreign = 0
        self.foreign_runs = {}
        self.untagged = 0

    def accept(self, msg, topic):
        """True if ``msg`` (with a ``header``) belongs to this node's run; else counted and logged."""
        other = run_of(msg.header.frame_id)
        if other == self.run_id:
            return True
        if not other:   # a tagged node, an untagged message: a spoof, or sent by hand untagged
            self.untagged += 1
            self.node.get_logger().warning(
                f'rejected an untagged message on {topic} while run {self.run_id!r} is in progress '
                f'({self.untagged} so far): a spoof, or sent by hand without the run\'s tag '
                f'(header.frame_id "ned{RUN_TAG}{self.run_id}")', throttle_duration_sec=1.0)
            return False
        self.foreign += 1
        self.foreign_runs[other] = self.foreign_runs.get(other, 0) + 1
        self.node.get_logger().warning(
            f'ignored a message on {topic} of another run (run id {other!r}, this node\'s is '
            f'{self.run_id!r}; {self.foreign} ignored so far)', throttle_duration_sec=1.0)
        return False

    def counts(self):
        """``{'foreign_messages': n, 'untagged_messages': n}``, for a node's status."""
        return {'foreign_messages': self.foreign, 'untagged_messages': self.untagged}


def other_publishers(node, topic, own=1):
    """Fully qualified names of the nodes publishing ``topic`` besides ``node``'s own ``own`` publishers.

    From the ROS graph (discovery), so a publisher that appeared a moment ago may be missing.
    """
    me = (node.get_namespace().rstrip('/') + '/' + node.get_name())
    names = [(i.node_namespace.rstrip('/') + '/' + i.node_name)
             for i in node.get_publishers_info_by_topic(topic)]
    for _ in range(own):
        if me in names:
            names.remove(me)
    return names
