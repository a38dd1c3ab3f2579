"""The registry of controller types: the built-in ones, ``pid``, and those other installed
packages register through Python entry points (group :data:`ENTRY_POINT_GROUP`).

Pure Python (no rclpy). docs/plugins.md. The built-in types (:data:`BUILTIN_TYPES`) are the
compiled SMC/ESO family of ``core`` (their gains are validated by ``core.gains``); every other
type is an object that meets :mod:`.contract` (``pid`` is the first, shipped here). Entry points
are read once, on the first question asked of the registry; a type that breaks the contract, or
whose name is taken, is refused: it is not registered, and asking for it raises a ValueError
that says why (:func:`refused` lists them).

An entry point's object is the type itself or a class / function that returns it::

    [options.entry_points]
    heli_testbed.controllers =
        my_law = my_package.controller:MY_LAW
"""

import sys
import threading

from .contract import ContractError, check_type

__all__ = ['ENTRY_POINT_GROUP', 'BUILTIN_TYPES', 'names', 'get', 'is_builtin', 'require',
           'register', 'unregister', 'refused', 'reload', 'plugin_names']

ENTRY_POINT_GROUP = 'heli_testbed.controllers'
BUILTIN_TYPES = ('smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro', 'feso_smc_ro')

_lock = threading.RLock()
_types = {}          # name -> type object (plugins, pid included), in registration order
_sources = {}        # name -> where it came from (for duplicate messages)
_refused = {}        # name (or entry point) -> reason
_loaded = False


def _smoke(ctype):
    """Build both laws from the declared defaults (when every gain has one) and check that
    they have step() and reset(): a type whose laws cannot be built is refused at once."""
    gains = {}
    for loop, decl in ctype.gains.items():
        if any(g.default is None for g in decl):
            return
        gains[loop] = {g.name: tuple(g.default) if isinstance(g.default, (list, tuple))
                       else (float(g.default),) for g in decl}
    from .contract import DEFAULT_LIMITS
    for meth in ('attitude_law', 'position_law'):
        try:
            law = getattr(ctype, meth)(gains, DEFAULT_LIMITS)
        except Exception as exc:  # noqa: BLE001 - any failure is the type's: say which
            raise ContractError(f'controller type {ctype.name!r}: {meth}(default gains) raised '
                                f'{type(exc).__name__}: {exc}') from None
        for m in ('step', 'reset'):
            if not callable(getattr(law, m, None)):
                raise ContractError(f'controller type {ctype.name!r}: the object {meth}() '
                                    f'returns has no callable {m}()')


def register(ctype, source='register()'):
    """Register a controller type (checked against the contract; a taken name is refused).

    Returns the type. Raises :class:`~.contract.ContractError` (a ValueError) naming the type
    and the reason."""
    with _lock:
        _ensure_loaded()
        return _register(ctype, source)


def _register(ctype, source):
    check_type(ctype)
    name = ctype.name
    if name in BUILTIN_TYPES:
        raise ContractError(f'controller type {name!r} from {source}: the name is a built-in '
                            'type\'s')
    if name in _types:
        raise ContractError(f'controller type {name!r} from {source}: the name is taken '
                            f'(registered from {_sources[name]})')
    _smoke(ctype)
    _types[name] = ctype
    _sources[name] = source
    _refused.pop(name, None)
    return ctype


def unregister(name):
    """Remove a registered plugin type (tests); the built-ins cannot be removed."""
    with _lock:
        if name in BUILTIN_TYPES:
            raise ValueError(f'controller type {name!r} is built in')
        _types.pop(name, None)
        _sources.pop(name, None)


def _entry_points():
    from importlib.metadata import entry_points
    eps = entry_points()
    if hasattr(eps, 'select'):
        return list(eps.select(group=ENTRY_POINT_GROUP))
    return list(eps.get(ENTRY_POINT_GROUP, ()))      # Python < 3.10


def _ensure_loaded():
    global _loaded
    if _loaded:
        return
    _loaded = True
    from .pid import PID_TYPE
    _register(PID_TYPE, 'feso_smc_controller_pkg (shipped)')
    seen = set()
    for ep in sorted(_entry_points(), key=lambda e: (e.name, e.value)):
        src = f'entry point {ep.name} = {ep.value} (group {ENTRY_POINT_GROUP})'
        if (ep.name, ep.value) in seen:        # the same distribution seen twice on sys.path
            continue
        seen.add((ep.name, ep.value))
        try:
            obj = ep.load()
            if isinstance(obj, type) or (callable(obj) and not hasattr(obj, 'gains')):
                obj = obj()
            if getattr(obj, 'name', None) != ep.name:
                raise ContractError(f'controller type {getattr(obj, "name", None)!r} from {src}: '
                                    f'its name differs from the entry point\'s {ep.name!r}')
            _register(obj, src)
        except Exception as exc:  # noqa: BLE001 - a broken plugin must not break the others
            reason = str(exc) if isinstance(exc, ContractError) else \
                f'{src}: loading it raised {type(exc).__name__}: {exc}'
            if ep.name not in _types:
                _refused[ep.name] = reason
            else:
                _refused[f'{ep.name} ({ep.value})'] = reason
            print(f'heli_testbed: controller type refused: {reason}', file=sys.stderr)


def reload():
    """Forget every plugin type and read the entry points again (tests, after installing one)."""
    global _loaded
    with _lock:
        _types.clear()
        _sources.clear()
        _refused.clear()
        _loaded = False
        try:
            import importlib
            importlib.invalidate_caches()
        except Exception:  # noqa: BLE001
            pass
        _ensure_loaded()


def names():
    """Every registered type: the built-ins, then the plugins in registration order."""
    with _lock:
        _ensure_loaded()
        return BUILTIN_TYPES + tuple(_types)


def plugin_names():
    """The registered plugin types (``pid`` and those from entry points)."""
    with _lock:
        _ensure_loaded()
        return tuple(_types)


def refused():
    """{name: reason} of the entry points refused."""
    with _lock:
        _ensure_loaded()
        return dict(_refused)


def is_builtin(name):
    """True for the compiled SMC/ESO family (:data:`BUILTIN_TYPES`)."""
    return name in BUILTIN_TYPES


def get(name):
    """The plugin type object of ``name`` (None for a built-in type); unknown names raise."""
    if name in BUILTIN_TYPES:
        return None
    with _lock:
        _ensure_loaded()
        t = _types.get(name)
    if t is None:
        require(name)
    return t


def require(name, what='controller_type'):
    """Raise ValueError unless ``name`` is registered: the message lists the registered types
    (and says why a refused one was refused)."""
    known = names()
    if name in known:
        return name
    why = _refused.get(name)
    if why is not None:
        raise ValueError(f'{what}: {name!r} was refused: {why}')
    raise ValueError(f'{what}: unknown controller type {name!r} (registered: '
                     f'{", ".join(known)}; plugins register through the entry-point group '
                     f'{ENTRY_POINT_GROUP}, docs/plugins.md)')
