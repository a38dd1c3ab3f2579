"""heli_graph.joins: joining the messages that answer one state step (lockstep: :class:`StepJoin`;
realtime: :class:`LatestJoin`). No rclpy.
"""

class StepJoin:
    """Join the messages that answer one state step, from several inputs, in lockstep order.

    ``inputs`` names the streams (e.g. ``('state', 'reference')``). :meth:`put` files a message
    under its step; when every input holds step ``k``, ``on_complete(k, {name: msg})`` runs once
    and its return value is cached as the answer to ``k``. A step at or below the last completed
    one is not recomputed: a repeat of the last step returns the cached answer (idempotent
    answers, docs/graph.md), an older one is counted as stale and dropped.
    """

    def __init__(self, inputs, on_complete):
        self.inputs = tuple(inputs)
        self.on_complete = on_complete
        self.pending = {}
        self.last_step = -1
        self.last_answer = None
        self.stale = 0

    def put(self, name, step, msg):
        """File ``msg`` as input ``name`` for ``step``; returns the answer if this completed a step."""
        if step <= self.last_step:
            if step == self.last_step:
                return self.last_answer
            self.stale += 1
            return None
        slot = self.pending.setdefault(step, {})
        slot[name] = msg
        if len(slot) < len(self.inputs):
            return None
        del self.pending[step]
        for old in [k for k in self.pending if k < step]:  # inputs that never completed
            del self.pending[old]
            self.stale += 1
        self.last_step = step
        self.last_answer = self.on_complete(step, slot)
        return self.last_answer


class LatestJoin:
    """Realtime join: answer each state at once with the newest message of the other input.

    :meth:`put_other` keeps the newest other message (by its ``state_step``; an older one that
    arrives late is ignored). :meth:`put_state` answers a state newer than the last answered one
    with ``on_complete(k, {state_name: state, other_name: newest})``; before any other message
    came, or for a repeated or older state, it answers nothing (a repeat of the last step returns
    the cached answer, as :class:`StepJoin` does). ``stale`` counts the older states ignored.
    """

    def __init__(self, state_name, other_name, on_complete):
        self.state_name, self.other_name = state_name, other_name
        self.on_complete = on_complete
        self.other = None
        self.other_step = -1
        self.last_step = -1
        self.last_answer = None
        self.stale = 0

    def put_other(self, step, msg):
        if step >= self.other_step:
            self.other, self.other_step = msg, step
        return None

    def put_state(self, step, msg):
        if step <= self.last_step:
            if step == self.last_step:
                return self.last_answer
            self.stale += 1
            return None
        if self.other is None:
            return None
        self.last_step = step
        self.last_answer = self.on_complete(step, {self.state_name: msg, self.other_name: self.other})
        return self.last_answer
