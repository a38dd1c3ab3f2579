"""Gain files of plugin types, validated by the type's own declaration (docs/plugins.md).

The file has the same form as a built-in type's (a ROS 2 parameter file with an
``attitude_controller`` and a ``position_controller`` section, nested or dotted keys): every key
under a declared loop must be a declared gain of that loop, of its size, finite and within its
bounds; a declared gain the file leaves out takes its default (an error if it has none). A
``limits`` section (either node) overrides :class:`~.contract.Limits`; ``controller_type`` and
``gain_table`` are allowed; any other key is refused, naming it.
"""

import math
from typing import NamedTuple

from .contract import DEFAULT_LIMITS, LOOP_NODES, Limits

__all__ = ['PluginConfig', 'plugin_config', 'limits_from_params', 'OTHER_KEYS']

OTHER_KEYS = ('controller_type', 'gain_table')
_LIMIT_SIZES = {'collective_rad': 2, 'lon_cyclic_rad': 1, 'lat_cyclic_rad': 1, 'tail_rad': 2,
                'tilt_rad': 1, 'speed_h_m_s': 1, 'speed_v_m_s': 1}


class PluginConfig(NamedTuple):
    """A validated plugin gain section: the type's name, the node, {loop: {gain: tuple}}, the
    limits."""

    controller_type: str
    node_name: str
    gains: dict
    limits: Limits


def _values(v, size, where):
    vals = list(v) if isinstance(v, (list, tuple)) else [v]
    if len(vals) != size:
        raise ValueError(f'{where}: expected {size} value(s), got {v!r}')
    out = []
    for x in vals:
        if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
            raise ValueError(f'{where}: expected finite numbers, got {v!r}')
        out.append(float(x))
    return tuple(out)


def limits_from_params(params, where):
    """The :class:`~.contract.Limits` of flat parameters' ``limits.*`` keys (defaults
    otherwise)."""
    kw = {}
    for key, v in params.items():
        if not key.startswith('limits.'):
            continue
        name = key[len('limits.'):]
        if name not in _LIMIT_SIZES:
            raise ValueError(f'{where}: {key}: unknown limit (known: '
                             f'{", ".join("limits." + k for k in _LIMIT_SIZES)})')
        vals = _values(v, _LIMIT_SIZES[name], f'{where}: {key}')
        if _LIMIT_SIZES[name] == 2:
            if not vals[0] < vals[1]:
                raise ValueError(f'{where}: {key}: expected [low, high] with low < high, got {v!r}')
            kw[name] = vals
        else:
            if not vals[0] > 0.0:
                raise ValueError(f'{where}: {key}: must be > 0, got {v!r}')
            kw[name] = vals[0]
    return DEFAULT_LIMITS._replace(**kw)


def plugin_config(ctype, params, node_name, where='params'):
    """Validate the flat parameters of ``node_name`` against ``ctype``'s declaration.

    Returns :class:`PluginConfig`. Raises ValueError naming ``where``, the key and the reason.
    """
    loops = [lp for lp, node in LOOP_NODES.items() if node == node_name and lp in ctype.gains]
    if node_name not in ('attitude_controller', 'position_controller'):
        raise ValueError(f'{where}: node_name must be attitude_controller or position_controller, '
                         f'got {node_name!r}')
    declared = {lp: {g.name: g for g in ctype.gains[lp]} for lp in loops}
    for key in params:
        if key in OTHER_KEYS or key.startswith('limits.'):
            continue
        loop, _, gname = key.partition('.')
        if loop not in declared:
            own = ', '.join(loops) or 'none'
            raise ValueError(f'{where}: {key}: not a gain of controller type {ctype.name!r} '
                             f'(its loops in {node_name}: {own}; docs/plugins.md)')
        if gname not in declared[loop]:
            raise ValueError(f'{where}: {key}: controller type {ctype.name!r} declares no gain '
                             f'{gname!r} in {loop} (declared: {", ".join(declared[loop])})')
    gains = {}
    for loop in loops:
        gains[loop] = {}
        for g in ctype.gains[loop]:
            key = f'{loop}.{g.name}'
            if key in params:
                v = params[key]
            elif g.default is not None:
                v = g.default
            else:
                raise ValueError(f'{where}: missing gain {key} (controller type {ctype.name!r} '
                                 'declares it without a default)')
            vals = _values(v, g.size, f'{where}: {key}')
            lo, hi = g.bounds
            for x in vals:
                if not lo <= x <= hi:
                    raise ValueError(f'{where}: {key}: {x!r} is outside the bounds [{lo}, {hi}] '
                                     f'controller type {ctype.name!r} declares')
            gains[loop][g.name] = vals
    return PluginConfig(ctype.name, node_name, gains, limits_from_params(params, where))
