"""The contract of a controller type (docs/plugins.md): what a loop receives and returns.

Pure Python (no rclpy). A controller type is an object with

- ``name`` (a lower-case identifier, unique in the registry) and ``description`` (str);
- ``gains``: the declaration of every gain, a mapping loop -> tuple of :class:`Gain`, with
  loops from :data:`LOOPS` (``attitude`` is read from the gain file's ``attitude_controller``
  section, ``position``, ``velocity`` and ``collective`` from ``position_controller``);
- ``attitude_law(gains, limits)`` and ``position_law(gains, limits)``: fresh law objects
  (``gains`` = {loop: {gain name: tuple of floats}}, validated against the declaration;
  ``limits`` = :class:`Limits`);
- optional ``default_gains`` (path of the gain file used when a gain set has no file of this
  type) and ``gain_dirs`` (directories searched for ``gains_<set>_<name>.yaml``).

A law object has ``reset()`` (back to the state of a fresh law) and

- attitude law: ``step(setpoint, estimate, dt, limits) -> (AttitudeOutput, telemetry)``;
- position law: ``step(reference, estimate, dt, limits) -> (AttitudeSetpoint, telemetry)``,

with ``setpoint`` a :class:`~..core.cascade.AttitudeSetpoint`, ``reference`` a
:class:`PositionReference`, ``estimate`` an :class:`Estimate` (what the flight computer knows:
the navigation filter's state, the gyro's rates), ``dt`` the loop period (s) and ``telemetry``
a sequence of :class:`~..loops.ChannelTelemetry` (3 rows for the attitude loop: roll, pitch,
yaw; 6 for the position loop: x, y, z, vx, vy, vz, z up); :func:`channel` builds a row. The
inputs are finite (the loop wrapper holds the output and counts a fault before a law sees a
NaN); a law must return finite numbers (a non-finite output is a fault of the law: held and
counted, never sent).
"""

import math
import re
from typing import NamedTuple

__all__ = ['Gain', 'Limits', 'Estimate', 'PositionReference', 'AttitudeOutput', 'LOOPS',
           'LOOP_NODES', 'NAME_RE', 'channel', 'check_type', 'ContractError', 'DEFAULT_LIMITS']

#: the gain file's loops and the node section each is read from
LOOP_NODES = {'attitude': 'attitude_controller', 'position': 'position_controller',
              'velocity': 'position_controller', 'collective': 'position_controller'}
LOOPS = tuple(LOOP_NODES)
NAME_RE = re.compile(r'^[a-z][a-z0-9_]{0,39}$')
NAN = float('nan')


class ContractError(ValueError):
    """A controller type that breaks the contract (the message names the type and the reason)."""


class Gain(NamedTuple):
    """One declared gain.

    Attributes
    ----------
    name : str
        Key in the loop's section (``attitude.rate_p``); a lower-case identifier.
    size : int
        3 (one value per channel of the loop) or 1 (a scalar).
    default : tuple of float or None
        The value when the gain file does not give it; None = required.
    bounds : (float, float)
        Inclusive [low, high] every value must lie in (the gain file is refused otherwise).
    tune : (float, float) or None
        Multiplier range [low, high] (0 < low <= 1 <= high) ``tune.sh`` searches log-uniformly
        about the base file's value (one multiplier scales all channels); None = not searched.
        The project's rule for every type is (0.25, 4.0) (docs/campaigns.md, "Tuning").
    unit, doc : str
    """

    name: str
    size: int = 3
    default: tuple = None
    bounds: tuple = (-math.inf, math.inf)
    tune: tuple = None
    unit: str = ''
    doc: str = ''


class Limits(NamedTuple):
    """What the aircraft can take (blade pitch, rad; tilt rad; speed m/s), the same for every
    type: the gain file's ``limits`` section (either node), else these defaults (the shipped
    ALIGN E1 PLUS file's input limits, heli_sim_pkg/config/align_e1_plus.yaml)."""

    collective_rad: tuple = (-0.10, 0.30)
    lon_cyclic_rad: float = 0.15
    lat_cyclic_rad: float = 0.15
    tail_rad: tuple = (-0.35, 0.35)
    tilt_rad: float = 0.35
    speed_h_m_s: float = 8.0
    speed_v_m_s: float = 3.0


DEFAULT_LIMITS = Limits()


class Estimate(NamedTuple):
    """What the flight computer knows (``/heli/state_estimate``): NED position (m), NED velocity
    (m/s), Z-Y-X Euler angles (rad), FRD body rates (rad/s, the gyro on a profile with sensors)."""

    position_ned: tuple
    velocity_ned: tuple
    euler_rad: tuple
    body_rates: tuple


class PositionReference(NamedTuple):
    """The trajectory's reference (NED, SI): position, velocity, acceleration, yaw and its rate
    and acceleration."""

    position_ned: tuple
    velocity_ned: tuple
    accel_ned: tuple
    yaw_rad: float
    yaw_rate_rad_s: float
    yaw_acc_rad_s2: float


class AttitudeOutput(NamedTuple):
    """The attitude law's blade-pitch commands (rad); the collective is the setpoint's."""

    lon_cyclic_rad: float
    lat_cyclic_rad: float
    tail_collective_rad: float


def channel(name, reference, measurement, u, s=NAN, x1_hat=NAN, x2_hat=NAN, x3_hat=NAN,
            beta1=NAN, beta2=NAN, beta3=NAN):
    """One telemetry row (the ObserverChannel fields); fields a law has no use for stay NaN."""
    from ..loops import ChannelTelemetry
    return ChannelTelemetry(name, float(reference), float(measurement), float(x1_hat),
                            float(x2_hat), float(x3_hat), float(beta1), float(beta2),
                            float(beta3), float(s), float(u))


def _check_gain(tname, loop, g):
    where = f'controller type {tname!r}: gains.{loop}'
    if not isinstance(g, Gain):
        raise ContractError(f'{where}: expected a plugins.Gain, got {type(g).__name__}')
    if not isinstance(g.name, str) or not NAME_RE.match(g.name):
        raise ContractError(f'{where}: gain name {g.name!r} is not a lower-case identifier')
    w = f'{where}.{g.name}'
    if g.size not in (1, 3):
        raise ContractError(f'{w}: size must be 1 or 3, got {g.size!r}')
    try:
        lo, hi = (float(x) for x in g.bounds)
    except (TypeError, ValueError):
        raise ContractError(f'{w}: bounds must be (low, high), got {g.bounds!r}') from None
    if math.isnan(lo) or math.isnan(hi) or not lo <= hi:
        raise ContractError(f'{w}: bounds must be (low, high) with low <= high, got {g.bounds!r}')
    if g.default is not None:
        d = tuple(g.default) if isinstance(g.default, (list, tuple)) else (g.default,)
        if len(d) != g.size or not all(isinstance(x, (int, float)) and not isinstance(x, bool)
                                       and math.isfinite(x) and lo <= x <= hi for x in d):
            raise ContractError(f'{w}: default {g.default!r} is not {g.size} finite value(s) '
                                f'within bounds {g.bounds!r}')
    if g.tune is not None:
        try:
            tlo, thi = (float(x) for x in g.tune)
        except (TypeError, ValueError):
            raise ContractError(f'{w}: tune must be (low, high) multipliers, got {g.tune!r}') from None
        if not (0.0 < tlo <= 1.0 <= thi < math.inf):
            raise ContractError(f'{w}: tune must be multipliers with 0 < low <= 1 <= high, got '
                                f'{g.tune!r}')


def check_type(ctype):
    """Raise :class:`ContractError` naming the type and the reason if ``ctype`` breaks the
    contract (module docstring); returns ``ctype``."""
    name = getattr(ctype, 'name', None)
    if not isinstance(name, str) or not NAME_RE.match(name):
        raise ContractError(f'controller type {name!r} ({type(ctype).__name__}): name must be a '
                            'lower-case identifier (a-z, 0-9, _; at most 40)')
    if not isinstance(getattr(ctype, 'description', None), str):
        raise ContractError(f'controller type {name!r}: description must be a str')
    gains = getattr(ctype, 'gains', None)
    if not isinstance(gains, dict) or not gains:
        raise ContractError(f'controller type {name!r}: gains must be a non-empty mapping '
                            f'loop -> tuple of Gain, got {type(gains).__name__}')
    for loop, decl in gains.items():
        if loop not in LOOP_NODES:
            raise ContractError(f'controller type {name!r}: gains: unknown loop {loop!r} '
                                f'(loops: {", ".join(LOOPS)})')
        if not isinstance(decl, (tuple, list)):
            raise ContractError(f'controller type {name!r}: gains.{loop} must be a tuple of Gain')
        seen = set()
        for g in decl:
            _check_gain(name, loop, g)
            if g.name in seen:
                raise ContractError(f'controller type {name!r}: gains.{loop}.{g.name} declared '
                                    'twice')
            seen.add(g.name)
    coll = {g.name: g for g in gains.get('collective', ())}
    if 'attitude' not in gains or 'trim_rad' not in coll or coll['trim_rad'].size != 1:
        raise ContractError(f'controller type {name!r}: gains must declare an attitude loop and '
                            "collective.trim_rad (size 1: the hover collective the attitude "
                            'tests hold, docs/plugins.md)')
    for meth in ('attitude_law', 'position_law'):
        if not callable(getattr(ctype, meth, None)):
            raise ContractError(f'controller type {name!r}: has no callable {meth}(gains, limits)')
    for attr in ('default_gains',):
        v = getattr(ctype, attr, None)
        if v is not None and not isinstance(v, str):
            raise ContractError(f'controller type {name!r}: {attr} must be a path (str) or None')
    dirs = getattr(ctype, 'gain_dirs', ())
    if not isinstance(dirs, (tuple, list)) or not all(isinstance(d, str) for d in dirs):
        raise ContractError(f'controller type {name!r}: gain_dirs must be a tuple of paths')
    return ctype
