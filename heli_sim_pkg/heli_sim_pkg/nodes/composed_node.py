"""Several answering nodes of the graph in one process (composition), each still its own node.

    composed NODE[,NODE...] [--ros-args ...]

NODE: trajectory, disturbance, position_controller, attitude_controller. Every node keeps its
name, its parameters (a ``--params-file`` section per node, as in separate processes), its topics
and their QoS; one lean wait loop (``heli_graph.LeanExecutor``) serves them all. The simulator
runs a loop of its own: it may only come first (``heli_sim,trajectory,disturbance``: the world
process of a realtime run, its loop serving the others; docs/graph.md, "The world process"); the
recorder is not composable. ``run_experiment.sh --compose`` starts
the lockstep graph as ``trajectory,disturbance`` and ``position_controller,attitude_controller``
(docs/graph.md, "Composition": why, and what it gains).
"""
import sys

import heli_graph as graph


def _factories():
    from feso_smc_controller_pkg.controller_node import AttitudeControllerNode, PositionControllerNode
    from trajectory_pkg.trajectory_node import TrajectoryNode

    from .disturbance_node import DisturbanceNode
    return {'trajectory': TrajectoryNode, 'disturbance': DisturbanceNode,
            'position_controller': PositionControllerNode,
            'attitude_controller': AttitudeControllerNode}


COMPOSABLE = ('trajectory', 'disturbance', 'position_controller', 'attitude_controller')


def parse_names(text):
    """'a,b' -> ['a', 'b']; ValueError naming the bad entry (unknown, repeated or none).
    ``heli_sim`` may come first (the world process: its loop serves the other nodes)."""
    names = [n.strip() for n in str(text).split(',') if n.strip()]
    if not names:
        raise ValueError(f'composed: no node given (one or more of {", ".join(COMPOSABLE)}, '
                         'separated by commas)')
    for n in names[1:] if names[0] == 'heli_sim' else names:
        if n not in COMPOSABLE:
            raise ValueError(f'composed: {n!r} is not a composable node (one of '
                             f'{", ".join(COMPOSABLE)}; heli_sim and recorder run their own loops)')
    if len(set(names)) != len(names):
        raise ValueError(f'composed: a node is named twice in {text!r}')
    return names


def main(args=None):
    argv = list(sys.argv if args is None else args)
    if len(argv) < 2 or argv[1].startswith('-'):
        print(f'usage: composed NODE[,NODE...] [--ros-args ...]  (NODE: {", ".join(COMPOSABLE)})',
              file=sys.stderr)
        sys.exit(2)
    try:
        names = parse_names(argv[1])
    except ValueError as exc:
        print(exc, file=sys.stderr)
        sys.exit(2)
    classes = _factories()
    if names[0] == 'heli_sim':    # the world process: the simulator's loop serves the others
        from .heli_sim_node import HeliSimNode
        graph.run_node(lambda: graph.NodeGroup([('heli_sim', HeliSimNode)] +
                                               [(n, classes[n]) for n in names[1:]]),
                       'composed', lambda group, stop: group.nodes[0].run(stop, group.nodes[1:]),
                       [argv[0]] + argv[2:])
        return
    graph.spin_nodes([(n, classes[n]) for n in names], 'composed', [argv[0]] + argv[2:])


if __name__ == '__main__':
    main()
