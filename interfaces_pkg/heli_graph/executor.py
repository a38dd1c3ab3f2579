"""heli_graph.executor: the lean wait loop (:class:`LeanExecutor`), a node's ``main()``
(:func:`run_node`, :func:`spin_node`, :func:`spin_nodes` with :class:`NodeGroup` for composition)
and the flush of publishers at exit.
"""
import json
import os
import time

EVENTS_PERIOD_S = 0.5
"""How often :class:`LeanExecutor` looks at the QoS event handlers (incompatible QoS: a log line
and a count), s: not on every pass (issue 29)."""


GC_FREEZE_ENV = 'HELI_GC_FREEZE'
"""Set to ``0`` to leave the start-up objects to the garbage collector (:func:`freeze_start_up`;
the benchmarks' A/B switch, docs/graph.md "Garbage collection")."""


def freeze_start_up(env=None):
    """Move every object alive now (after a node's construction: the imports of numba, scipy and
    rclpy, the compiled kernels, the node) into the collector's permanent generation
    (``gc.freeze()``); returns whether it did (``HELI_GC_FREEZE=0``: not).

    A full collection of a controller process scans its ~130,000 start-up objects: 70-80 ms on a
    quiet core, more than 130 ms on a loaded one, during which the process answers nothing. In
    realtime that stalled the rotor commands past the watchdog's 25 ms, and once 25 steps in a row
    (the failsafe ended the run, issue 29: in both layouts). Frozen, they are never scanned again;
    what a node allocates later is collected as before. The results do not change (the collector
    frees memory, it computes nothing): lockstep stays bit for bit.
    """
    import gc

    if (os.environ if env is None else env).get(GC_FREEZE_ENV, '1') == '0':
        return False
    gc.collect()
    gc.freeze()
    return True


class LeanExecutor:
    """A single-threaded wait loop for one node, much cheaper per message than rclpy's executors.

    rclpy 7.1's SingleThreadedExecutor rebuilds its wait set through generators and context
    managers on every ``spin_once``: about 340 us of CPU per received message was measured here,
    which made the lockstep graph CPU-bound on 2 cores. This loop keeps one wait set and calls
    the node's callbacks directly: subscriptions (raw or not), services (so ``ros2 param`` works)
    and waitables (the QoS event handlers). No timers, no clients, no callback groups, no
    coroutines beyond the event handlers' — the graph's nodes use none of them.

    ``drain=N`` (the recorder): the ready subscriptions give up to N messages in one pass
    (round robin, so each topic keeps its order and a step's topics stay together), not one
    each per pass, so a loop that waits between passes pays the wait set's cost
    once per batch instead of once per message. A ``make_input(latest=True)`` subscription is
    conflated there too: it gives its newest message once per pass.

    The waitables (every publisher's and subscription's QoS event handlers: 8-20 per node, each
    added through a Python lock and checked in Python) are in the wait set at most once every
    :data:`EVENTS_PERIOD_S` of wall time, not on every pass: they were 15 % of a realtime
    simulator's busy CPU (py-spy, docs/graph.md "Where a realtime step's CPU goes"), for events
    that only log an incompatible QoS, now up to half a second later.
    """

    def __init__(self, node, drain=0, until=None):
        # one node, or several of one process (spin_nodes): one wait set for all of them
        self.nodes = list(node) if isinstance(node, (list, tuple)) else [node]
        self.node = self.nodes[0]
        self.drain = int(drain)   # 0: one message per ready subscription and pass
        # drain: a pass also ends early once until() is true (looked at every DRAIN_CHECK messages)
        self.until = until
        self._key = None
        self._ws = None
        self._events_due = 0.0    # monotonic time from which the event handlers are waited on

    def _rebuild(self):
        from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
        from rclpy.waitable import NumberOfEntities

        self.subs = [s for n in self.nodes for s in n.subscriptions]
        self.srvs = [s for n in self.nodes for s in n.services]
        self.waitables = [w for n in self.nodes for w in n.waitables]
        count = NumberOfEntities(len(self.subs), 0, 0, 0, len(self.srvs), 0)
        for w in self.waitables:
            count += w.get_num_entities()
        self._ws = _rclpy.WaitSet(count.num_subscriptions, count.num_guard_conditions,
                                  count.num_timers, count.num_clients, count.num_services,
                                  count.num_events, self.node.context.handle)

    def spin_once(self, timeout_sec=None):
        """Wait up to ``timeout_sec`` (None: forever) and run every ready callback once."""
        n = self.node
        # rclpy's Node keeps its entities in lists (the public properties are generators)
        key = tuple((len(getattr(m, '_subscriptions', ())), len(getattr(m, '_services', ())),
                     len(getattr(m, '_waitables', ()))) for m in self.nodes)
        if self._ws is None or key != self._key:
            self._rebuild()
            self._key = key
        ws = self._ws
        ws.clear_entities()
        for sub in self.subs:
            ws.add_subscription(sub.handle)
        for srv in self.srvs:
            ws.add_service(srv.handle)
        events = bool(self.waitables) and time.monotonic() >= self._events_due
        if events:
            self._events_due = time.monotonic() + EVENTS_PERIOD_S
            for w in self.waitables:
                w.add_to_wait_set(ws)
        elif self.waitables:   # no pass waits past the next look at the event handlers
            due = max(0.0, self._events_due - time.monotonic())
            timeout_sec = due if timeout_sec is None else min(timeout_sec, due)
        ws.wait(-1 if timeout_sec is None else int(timeout_sec * 1e9))
        if not n.context.ok():
            from rclpy.executors import ExternalShutdownException
            raise ExternalShutdownException()
        ready = ws.get_ready_entities('subscription')
        if ready and self.drain:
            self._drain([sub for sub in self.subs if sub.handle.pointer in ready], self.drain,
                        self.until)
        elif ready:
            for sub in self.subs:
                if sub.handle.pointer in ready:
                    info = self._take(sub)
                    if info is not None:
                        self._deliver(sub, info)
        ready = ws.get_ready_entities('service')
        if ready:
            for srv in self.srvs:
                if srv.handle.pointer in ready:
                    request, header = srv.handle.service_take_request(srv.srv_type.Request)
                    if header is not None:
                        srv.send_response(srv.callback(request, srv.srv_type.Response()), header)
        for w in (self.waitables if events else ()):
            if w.is_ready(ws):
                coro = w.execute(w.take_data())
                try:
                    coro.send(None)
                except StopIteration:
                    pass

    @staticmethod
    def _take(sub):
        """The next message of ``sub`` as (message, info), or None; an input with a ``view``
        (:func:`make_input`) gives (its view of the bytes, info), and bytes it cannot read are
        counted (``sub.heli_unreadable``), logged and skipped."""
        while True:
            info = sub.handle.take_message(sub.msg_type, sub.raw)
            view = getattr(sub, 'heli_view', None)
            if info is None or view is None:
                return info
            try:
                return view(info[0]), info[1]
            except ValueError as exc:
                sub.heli_unreadable += 1
                sub.heli_node.get_logger().warning(
                    f'rejected a message on {sub.topic_name}: {exc} ({sub.heli_unreadable} so '
                    'far)', throttle_duration_sec=1.0)

    @staticmethod
    def _deliver(sub, info):
        """Hand ``info`` (a message just taken from ``sub``) to its callback; a conflated input
        with an ``accept`` check (:func:`make_input`) runs the check on every message waiting
        and gets the newest accepted one (the older accepted ones counted as conflated)."""
        accept = getattr(sub, 'heli_accept', None)
        if accept is None or not getattr(sub, 'heli_latest', False):
            LeanExecutor._call(sub, LeanExecutor._newest(sub, info))
            return
        best = info[0] if accept(info[0]) else None
        while True:
            newer = LeanExecutor._take(sub)
            if newer is None:
                break
            if accept(newer[0]):
                if best is not None:
                    sub.heli_conflated += 1
                best = newer[0]
        if best is not None:
            sub.heli_callback(best)

    @staticmethod
    def _newest(sub, info):
        """``info`` (a message just taken from ``sub``), or for a conflated input
        (``make_input(latest=True)``) the newest one it holds, the older ones counted."""
        if getattr(sub, 'heli_latest', False):
            while True:
                newer = LeanExecutor._take(sub)
                if newer is None:
                    break
                info = newer
                sub.heli_conflated += 1
        return info

    @staticmethod
    def _call(sub, taken):
        """The subscription's callback with the message, and with rmw's message info (source
        timestamp, publication sequence number) for one marked ``heli_with_info``."""
        if getattr(sub, 'heli_with_info', False):
            sub.callback(taken[0], taken[1])
        else:
            sub.callback(taken[0])

    DRAIN_CHECK = 100
    """A drained pass looks at its ``until`` every this many messages."""

    @staticmethod
    def _drain(subs, most, until=None):
        """What the ready ``subs`` hold, one message of each in turn (round robin: each topic's
        order is kept and the topics of one step stay together, as they arrived), at most
        ``most`` messages: a pass ends even while the publishers keep up with it, and as soon as
        ``until()`` is true (the recorder's stop signal, looked at every :attr:`DRAIN_CHECK`)."""
        taken = 0
        while subs and most > 0:
            left = []
            for sub in subs:
                info = LeanExecutor._take(sub)
                if info is None:
                    continue
                if not getattr(sub, 'heli_latest', False):
                    left.append(sub)      # a conflated input gave its newest: nothing is left
                LeanExecutor._deliver(sub, info)
                most -= 1
                taken += 1
                if most <= 0:
                    return
                if until is not None and taken % LeanExecutor.DRAIN_CHECK == 0 and until():
                    return
            subs = left

    def spin(self):
        while self.node.context.ok():
            self.spin_once(1.0)


def flush_publishers(node, timeout_s=5.0, total_s=None):
    """Wait until every subscriber has acknowledged what ``node`` published (reliable QoS).

    Called before a node exits, so a recorder that lags behind still gets the last messages.
    ``timeout_s`` bounds the wait per publisher, ``total_s`` (None: no bound) all of them
    together: a reader that is gone without saying so (SIGKILL, SIGSTOP, or a process stopping
    at the same moment, as under ``ros2 launch``) never acknowledges, and ten publishers at 5 s
    each overran launch's 5-s SIGINT timeout (issue 23 item 10). Publishers without a matched
    subscriber are skipped.
    """
    import time

    from rclpy.duration import Duration

    deadline = None if total_s is None else time.monotonic() + float(total_s)
    for pub in list(getattr(node, '_publishers', ())):
        wait = float(timeout_s)
        if deadline is not None:
            wait = min(wait, deadline - time.monotonic())
            if wait <= 0:
                return
        try:
            if pub.get_subscription_count() == 0:
                continue
            pub.wait_for_all_acked(Duration(seconds=wait))
        except Exception:  # noqa: BLE001 - best effort at shutdown
            pass


def run_node(factory, name, body, args=None):
    """``main()`` of a graph node: init rclpy, build the node, run ``body``, shut down cleanly.

    SIGINT and SIGTERM only set a flag (``stop()`` turns true): ``body(node, stop)`` ends its loop
    and may still publish and flush, which rclpy's own handlers (they shut the context down at
    once) would not allow. The process exits with ``body``'s return value (None = 0). A
    ``ValueError`` from the constructor (a bad parameter) is printed as ``name: reason`` and the
    process exits with 2; so does an OSError (a file named by a parameter) or an rclpy
    parameter exception, and a command line rclpy cannot parse.
    """
    import os
    import signal
    import sys

    import rclpy
    from rclpy.signals import SignalHandlerOptions

    try:
        rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    except Exception as exc:  # noqa: BLE001 - e.g. a malformed -p rule or --params-file
        text = str(exc).strip().splitlines()[0]
        hint = (" (a JSON value must reach rcl as a YAML string: -p \"name:='{...}'\")"
                if 'Unknown YAML event' in text else '')
        print(f'{name}: bad command line or parameter file: {text}{hint}', file=sys.stderr)
        sys.exit(2)
    flag = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: flag.append(1))
    node = None
    code = 0
    try:
        node = factory()
        freeze_start_up()
        code = body(node, lambda: bool(flag)) or 0
    except (ValueError, OSError) as exc:   # a bad parameter or file: one line, no traceback
        print(f'{name}: {exc}', file=sys.stderr)
        code = 2
    except Exception as exc:  # noqa: BLE001
        from rclpy.exceptions import ParameterException
        if not isinstance(exc, ParameterException):
            raise
        print(f'{name}: {exc}', file=sys.stderr)
        code = 2
    finally:
        if node is not None:
            node.destroy_node()
        elif code == 2:
            # refused before the node existed: nothing to flush; exit at once (a half-built node's
            # handles must not hold the process in the interpreter's teardown)
            sys.stdout.flush()
            sys.stderr.flush()
            os._exit(2)
        rclpy.try_shutdown()
    sys.exit(code)


FLUSH_TOTAL_S = 2.0
"""An answering node's wait for its readers' acknowledgements at exit, all its publishers
together (:func:`flush_publishers`): inside launch's 5-s SIGINT timeout."""


def _answer_until_stopped(node, stop):
    import time

    nodes = node.nodes if isinstance(node, NodeGroup) else [node]
    executor = LeanExecutor(nodes)  # rclpy 7.1's EventsExecutor delivered nothing here
    while not stop() and nodes[0].context.ok():
        executor.spin_once(0.2)
    deadline = time.monotonic() + FLUSH_TOTAL_S
    for n in nodes:
        counts = getattr(n, 'input_counts', None)
        if counts is not None:   # what it refused, for run_experiment's summary (one line a node)
            n.get_logger().info(f'input counts: {json.dumps(counts(), sort_keys=True)}')
    for n in nodes:
        flush_publishers(n, total_s=max(0.0, deadline - time.monotonic()))


class NodeGroup:
    """Several answering nodes of one process (:func:`spin_nodes`); each is still its own node.

    ``factories``: ``(name, constructor)`` pairs, built in order. If one constructor refuses its
    parameters, the nodes already built are destroyed and the error goes on naming the node
    (``trajectory: ...``), so :func:`run_node` prints one line that says which node refused.
    """

    def __init__(self, factories):
        from rclpy.exceptions import ParameterException
        self.nodes = []
        try:
            for name, factory in factories:
                try:
                    self.nodes.append(factory())
                except (ValueError, OSError, ParameterException) as exc:
                    raise ValueError(f'{name}: {exc}') from exc
        except BaseException:
            self.destroy_node()
            raise

    def destroy_node(self):
        for n in reversed(self.nodes):
            n.destroy_node()
        self.nodes = []


def spin_node(factory, name, args=None):
    """``main()`` of a node that answers messages (:func:`run_node` with a lean spin loop).

    When stopped, the node flushes its publishers, so subscribers that lag, like the recorder,
    still receive everything.
    """
    run_node(factory, name, _answer_until_stopped, args)


def spin_nodes(factories, name, args=None):
    """``main()`` of several answering nodes in one process (composition: docs/graph.md);
    ``factories``: ``(node name, constructor)`` pairs (:class:`NodeGroup`).

    Every node keeps its name, parameters, topics and QoS; one lean wait loop serves them all, so
    a message between two of them and the wake-ups of one step cost one process instead of two.
    """
    run_node(lambda: NodeGroup(factories), name, _answer_until_stopped, args)
