"""The import graph of heli_sim_pkg by layer (issue 24): no upward import, no cycle, no stray module.

Every subpackage of ``heli_sim_pkg/heli_sim_pkg`` has a layer (``LAYERS``, lowest first). A module
may import its own subpackage and any lower layer, never a higher one or a peer of its own rank,
lazily (inside a function) or not: a lazy upward import is still a dependency a reader must
follow, and the one way the layers could grow a cycle. The module-level imports form no cycle.
Only ``__init__.py`` sits at the top of the package's Python folder (nodes live in ``nodes/``).
The source is read with ``ast`` (nothing is imported), so the test needs no ROS.
"""
import ast
from pathlib import Path

import pytest

PKG_DIR = Path(__file__).resolve().parents[1] / 'heli_sim_pkg'

# lowest first; a tuple holds peers (same rank: neither imports the other)
LAYERS = (
    ('common',),                        # caches
    ('plant',),                         # the 6-DOF model and its kernel
    ('aircraft',),                      # profiles, servos, sensors, estimator around the plant
    ('sim', 'world', 'recording'),      # the simulator; scenarios and disturbances; the bag library
    ('analysis',),                      # one metrics engine, fed by runs and by bags; figures, report
    ('run',),                           # in-process runner, compiled loop, graph driver
    ('campaign',),                      # specs, Dask runner, tuning, campaign report, the demo
    ('nodes',),                         # the node shells
)
RANK = {name: i for i, group in enumerate(LAYERS) for name in group}

# Outside nodes/, only these modules may import rclpy or heli_graph (lazily or not): the graph
# driver and the demo (domain locks, run-id checks: heli_graph's plain helpers) and the in-process
# bag (rclpy's serializer, heli_graph's message conversions).
ROS_OUTSIDE_NODES = {'run.experiment', 'run.inprocess_bag', 'campaign.demo'}


def _modules():
    """{dotted name below heli_sim_pkg: path} of every module of the package."""
    out = {}
    for path in sorted(PKG_DIR.rglob('*.py')):
        parts = list(path.relative_to(PKG_DIR).with_suffix('').parts)
        if parts[-1] == '__init__':
            parts = parts[:-1]
        out['.'.join(parts)] = path
    return out


def _imports(name, path):
    """[(imported module below heli_sim_pkg or a foreign top name, line, module_level)]."""
    tree = ast.parse(path.read_text(), str(path))
    is_pkg = path.name == '__init__.py'
    here = name.split('.') if name else []
    package = here if is_pkg else here[:-1]
    top_level = {id(n) for n in tree.body}
    for node in tree.body:   # imports under a module-level if/try still run at import time
        if isinstance(node, (ast.If, ast.Try)):
            top_level |= {id(n) for n in ast.walk(node)}
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for a in node.names:
                out.append((a.name, node.lineno, id(node) in top_level))
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package[:len(package) - (node.level - 1)]
                mod = '.'.join(['heli_sim_pkg', *base] + ([node.module] if node.module else []))
            else:
                mod = node.module
            if node.module is None:        # from . import x: x may be a module
                for a in node.names:
                    out.append((f'{mod}.{a.name}', node.lineno, id(node) in top_level))
            else:
                out.append((mod, node.lineno, id(node) in top_level))
    return out


def _internal(mod, modules):
    """'heli_sim_pkg.a.b.c' -> the longest known module name ('a.b'), or None if foreign."""
    parts = mod.split('.')
    if parts[0] != 'heli_sim_pkg':
        return None
    parts = parts[1:]
    while parts and '.'.join(parts) not in modules:
        parts = parts[:-1]
    return '.'.join(parts)


def test_only_init_at_the_top_and_every_subpackage_has_a_layer():
    top = sorted(p.name for p in PKG_DIR.iterdir() if p.suffix == '.py')
    assert top == ['__init__.py'], f'modules at the top of heli_sim_pkg/heli_sim_pkg: {top}'
    subs = sorted(p.name for p in PKG_DIR.iterdir() if p.is_dir() and (p / '__init__.py').is_file())
    assert sorted(RANK) == subs, 'a subpackage without a layer (or a layer without a folder)'
    strays = sorted(p.name for p in PKG_DIR.iterdir()
                    if p.is_dir() and p.name != '__pycache__' and not (p / '__init__.py').is_file())
    assert strays == [], f'folders without __init__.py: {strays}'


def _layer_violations(modules, root=PKG_DIR):
    bad = []
    for name, path in modules.items():
        if not name:
            continue
        src = name.split('.')[0]
        for mod, line, _ in _imports(name, path):
            tgt = _internal(mod, modules)
            if tgt is None or tgt == '':
                continue
            dst = tgt.split('.')[0]
            if dst != src and RANK[dst] >= RANK[src]:
                bad.append(f'{path.relative_to(root)}:{line}: {src} (layer {RANK[src]}) '
                           f'imports {tgt} (layer {RANK[dst]})')
    return bad


def test_no_upward_or_sideways_import():
    assert _layer_violations(_modules()) == []


def test_the_check_finds_an_upward_import(tmp_path):
    """The checker itself: a plant module importing the runner is reported, with its line."""
    modules = _modules()
    fake = tmp_path / 'plant_fake.py'
    fake.write_text('import math\n\n\ndef f():\n    from ..run.inprocess import run_scenario\n')
    some = {k: v for k, v in modules.items() if k in ('run', 'run.inprocess', 'plant')}
    assert _layer_violations(some) == []
    bad = _layer_violations({'plant.fake': fake, **some}, root=tmp_path)
    assert len(bad) == 1 and 'plant_fake.py:5' in bad[0] and 'run.inprocess' in bad[0]


def test_no_import_cycle_at_module_level():
    modules = _modules()
    graph = {}
    for name, path in modules.items():
        deps = set()
        for mod, _, top in _imports(name, path):
            tgt = _internal(mod, modules)
            if top and tgt is not None and tgt != name:
                deps.add(tgt)
        graph[name] = deps
    assert _cycles(graph) == []


def _cycles(graph):
    """The cycles a depth-first walk of ``graph`` ({node: set of nodes}) meets."""
    state, stack, cycles = {}, [], []

    def visit(n):
        state[n] = 1
        stack.append(n)
        for d in sorted(graph.get(n, ())):
            if state.get(d) == 1:
                cycles.append(stack[stack.index(d):] + [d])
            elif d not in state:
                visit(d)
        stack.pop()
        state[n] = 2

    for n in sorted(graph):
        if n not in state:
            visit(n)
    return cycles


def test_the_cycle_check_finds_a_cycle():
    assert _cycles({'a': {'b'}, 'b': {'c'}, 'c': set()}) == []
    assert _cycles({'a': {'b'}, 'b': {'c'}, 'c': {'a'}}) == [['a', 'b', 'c', 'a']]


@pytest.mark.parametrize('foreign', ['rclpy', 'heli_graph'])
def test_ros_only_in_the_node_shells(foreign):
    modules = _modules()
    bad = []
    for name, path in modules.items():
        if name.split('.')[0] == 'nodes' or name in ROS_OUTSIDE_NODES:
            continue
        for mod, line, _ in _imports(name, path):
            if mod.split('.')[0] == foreign:
                bad.append(f'{path.relative_to(PKG_DIR)}:{line}: {mod}')
    assert bad == []
