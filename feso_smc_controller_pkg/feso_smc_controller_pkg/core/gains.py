"""Validated gain/config objects and the YAML gain-file loader.

Gain files are ROS 2 parameter files::

    attitude_controller:
      ros__parameters:
        controller_type: feso_smc
        attitude:
          c: [108.0, 129.0, 95.0]
          ...

Nested sections are flattened to dotted names (``attitude.c``), which is how a ROS
node declares them; dotted keys are accepted as well. See docs/control.md.
"""

import math
from dataclasses import dataclass

from .observer import TUNER_ERRORS

__all__ = ['CONTROLLER_TYPES', 'BUILTIN_TYPES', 'POSITION_OUTPUTS', 'VELOCITY_OUTPUTS', 'FuzzyConfig',
           'ChannelGains', 'LoopGains', 'AttitudeConfig', 'PositionConfig', 'load_gains',
           'flatten_params', 'config_from_params', 'loop_from_params', 'read_gain_doc',
           'gains_from_doc', 'BOUND_TYPES', 'FUZZY_TYPES', 'boundary_layer_width',
           'BOUNDARY_LAYER_SAMPLING_FRACTION', 'OBSERVER_ORDERS', 'default_observer_order',
           'ACCELERATION_SOURCES']

# smc: the paper's SMC baseline (bounds dL, dU, sgn). eso_smc / feso_smc: eq. 18-19 with the plain /
# fuzzy ESO. smc_bl: the SMC with a boundary layer sat(s/φ) (φ from boundary_layer_width).
# feso_smc_gyro: FESO-SMC whose attitude surface uses the measured (gyro) Euler rate and a
# reduced-order ESO for x3 only (observer.ReducedESO). feso_smc_ro (ours, issue 22): the same
# reduced-order structure in every loop (x2 = the navigation filter's velocity in the position
# loop, its acceleration in the velocity loop). docs/control.md derives them.
BUILTIN_TYPES = ('smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro', 'feso_smc_ro')


class _RegistryView(tuple):
    """CONTROLLER_TYPES: the registry's names (plugins.registry.names(): the built-in types,
    then ``pid`` and the types other packages register through entry points, docs/plugins.md),
    read when asked (``in``, iteration, ``len``, indexing, ``repr``), so a type registered after
    this module was imported is in it."""

    def _names(self):
        from ..plugins.registry import names
        return names()

    def __contains__(self, x):
        return x in self._names()

    def __iter__(self):
        return iter(self._names())

    def __len__(self):
        return len(self._names())

    def __getitem__(self, i):
        return self._names()[i]

    def __repr__(self):
        return repr(self._names())

    def __eq__(self, other):
        return tuple(self._names()) == other

    __hash__ = tuple.__hash__

    def index(self, x, *a):
        return self._names().index(x, *a)

    def count(self, x):
        return self._names().count(x)


CONTROLLER_TYPES = _RegistryView()
BOUND_TYPES = ('smc', 'smc_bl')                 # no observer: measured y, ẏ and the bounds dL, dU
FUZZY_TYPES = ('feso_smc', 'feso_smc_gyro', 'feso_smc_ro')     # the fuzzy tuner is on
# The observer's order per loop (gain-file field ``<loop>.observer_order``, docs/control.md,
# "Observer order"): 'full' = the paper's ESO (x̂1, x̂2, x̂3, eq. 13); 'reduced' = x2 measured,
# only the total disturbance x3 observed (observer.ReducedESO).
OBSERVER_ORDERS = ('full', 'reduced')


def default_observer_order(controller_type, loop):
    """The observer order of ``loop`` when the gain file does not say: 'reduced' for
    ``feso_smc_ro`` (every loop) and for ``feso_smc_gyro``'s attitude loop, 'full' for every other
    observer type and loop (the paper's structure), None for the bound types (no observer)."""
    if controller_type in BOUND_TYPES:
        return None
    if controller_type == 'feso_smc_ro' or (controller_type == 'feso_smc_gyro' and loop == 'attitude'):
        return 'reduced'
    return 'full'
# Slotine & Li (1991), sec. 7.2-7.3: a closed-loop bandwidth should stay below about 1/5 of the
# sampling rate. smc_bl puts the boundary layer's own bandwidth K/φ there (docs/control.md).
BOUNDARY_LAYER_SAMPLING_FRACTION = 0.2
# Cascade options (docs/control.md, "Cascade options"): what the outer loops' outputs are.
# 'velocity' / 'tilt': the paper's literal reading (the output IS the next loop's reference).
# 'velocity_rate' / 'tilt_rate': the output is integrated into it (ours), so that each channel
# really is the double integrator x1'' = x3 + b0*u of eq. 2.
POSITION_OUTPUTS = ('velocity', 'velocity_rate')
# The velocity loop's measured x2 (gain-file field ``velocity.acceleration_source``, docs/control.md,
# "Acceleration source"): 'differenced' = the backward difference of the measured velocity over the
# outer period (the paper's ẏ; the default, every older file); 'measured' = the acceleration the
# state message carries (HeliState.acceleration_ground: the plant's on the ideal profile, the
# estimator's R·f_b + g − b̂ on the realistic one). acceleration_filter_s applies to either.
ACCELERATION_SOURCES = ('differenced', 'measured')
VELOCITY_OUTPUTS = ('tilt', 'tilt_rate')
INF = float('inf')


def boundary_layer_width(epsilon, d_lower, d_upper, loop_rate_hz,
                         fraction=BOUNDARY_LAYER_SAMPLING_FRACTION):
    """Boundary-layer width φ of ``smc_bl`` (the rule of docs/control.md, "smc_bl").

    The SMC's switched part is K·sgn(s) with K = ε + (dU − dL)/2 (the reaching term plus the
    bound term d̂). Inside the layer sat(s/φ) makes it the linear gain K/φ; the rule puts that
    bandwidth at ``fraction`` of the loop's sampling rate (Slotine & Li: <= f_s/5):

        K/φ = fraction · f_s   ⇔   φ = K / (fraction · f_s) = K·T / fraction

    i.e. the layer is 1/fraction (5) times the sgn law's quasi-sliding band K·T.

    Parameters
    ----------
    epsilon, d_lower, d_upper : float
        Reaching gain ε and disturbance bounds dL <= dU of the channel.
    loop_rate_hz : float
        Rate of the loop the channel runs in (Hz).
    fraction : float
        Fraction of the sampling rate, in (0, 1].

    Returns
    -------
    float
        φ (unit of s).
    """
    for n, v in (('epsilon', epsilon), ('loop_rate_hz', loop_rate_hz), ('fraction', fraction)):
        if not (math.isfinite(v) and v > 0.0):
            raise ValueError(f'boundary_layer_width: {n} must be finite and > 0, got {v!r}')
    if not d_lower <= d_upper:
        raise ValueError(f'boundary_layer_width: d_lower {d_lower!r} is above d_upper {d_upper!r}')
    if fraction > 1.0:
        raise ValueError(f'boundary_layer_width: fraction must be <= 1, got {fraction!r}')
    k_switch = epsilon + 0.5 * (d_upper - d_lower)
    return k_switch / (fraction * loop_rate_hz)


def _num(name, v, positive=False, nonneg=False, allow_inf=False):
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise ValueError(f'{name}: expected a number, got {v!r}')
    v = float(v)
    if math.isnan(v) or (math.isinf(v) and not allow_inf):
        raise ValueError(f'{name}: must be finite, got {v!r}')
    if positive and not v > 0.0:
        raise ValueError(f'{name}: must be > 0, got {v!r}')
    if nonneg and not v >= 0.0:
        raise ValueError(f'{name}: must be >= 0, got {v!r}')
    return v


@dataclass(frozen=True)
class FuzzyConfig:
    """Scaling of the fuzzy tuner for one channel (our choice; the paper gives none).

    Parameters
    ----------
    e_scale : float
        Physical |e| = |x̂1 − y| mapped to the universe edge 1 (channel unit).
    de_scale : float
        Physical |ė| mapped to 1 (channel unit / s).
    delta_scale : tuple of 3 float
        Gain step per control step for a normalised Δβ_j of 1 (eq. 16).
    beta_lo_ratio, beta_hi_ratio : float
        β_j is kept in [lo·β_j,nom, hi·β_j,nom]; 0 < lo <= 1 <= hi.
    enabled : bool
        False gives the plain ESO (controller type ``eso_smc``).
    error : {'innovation', 'negative_innovation', 'tracking'}
        The tuner's e(t) (key ``<loop>.fuzzy.error``): x̂1 − y (default), y − x̂1, x_g − y.
    name : str
        Channel name used in error messages.
    """

    e_scale: float
    de_scale: float
    delta_scale: tuple
    beta_lo_ratio: float = 0.7
    beta_hi_ratio: float = 1.5
    enabled: bool = True
    name: str = 'channel'
    error: str = 'innovation'

    def __post_init__(self):
        n = self.name
        if self.error not in TUNER_ERRORS:
            raise ValueError(f'{n.split(".")[0]}.fuzzy.error: must be one of {TUNER_ERRORS}, '
                             f'got {self.error!r}')
        object.__setattr__(self, 'e_scale', _num(f'{n}.fuzzy.e_scale', self.e_scale, positive=True))
        object.__setattr__(self, 'de_scale', _num(f'{n}.fuzzy.de_scale', self.de_scale, positive=True))
        ds = tuple(self.delta_scale)
        if len(ds) != 3:
            raise ValueError(f'{n}.fuzzy.delta_scale: expected 3 values, got {self.delta_scale!r}')
        object.__setattr__(self, 'delta_scale',
                           tuple(_num(f'{n}.fuzzy.delta_beta{j + 1}_scale', d, nonneg=True)
                                 for j, d in enumerate(ds)))
        lo = _num(f'{n}.fuzzy.beta_lo_ratio', self.beta_lo_ratio, positive=True)
        hi = _num(f'{n}.fuzzy.beta_hi_ratio', self.beta_hi_ratio, positive=True)
        if lo > 1.0:
            raise ValueError(f'{n}.fuzzy.beta_lo_ratio: must be <= 1, got {lo!r}')
        if hi < 1.0:
            raise ValueError(f'{n}.fuzzy.beta_hi_ratio: must be >= 1, got {hi!r}')
        object.__setattr__(self, 'beta_lo_ratio', lo)
        object.__setattr__(self, 'beta_hi_ratio', hi)
        object.__setattr__(self, 'enabled', bool(self.enabled))


@dataclass(frozen=True)
class ChannelGains:
    """Gains of one second-order channel (eq. 12/18, Tables 5/6).

    Parameters
    ----------
    name : str
        Channel name (e.g. ``attitude.roll``), used in error messages.
    c, epsilon, k, b0 : float
        Sliding surface slope c (eq. 5), reaching law ε, k (eq. 7), nominal control
        gain b0 (eq. 2). All > 0.
    d_lower, d_upper : float or None
        Disturbance bounds dL <= dU of the SMC baseline (Tables 5/6).
    beta1, beta2, beta3, zeta : float or None
        Observer gains (eq. 13) and the fal linear-zone width ζ (the tables' ξ row).
    lambda1, lambda2 : float
        fal exponents (Han's 0.5 and 0.25; not in the paper).
    u_min, u_max : float
        Output saturation (channel unit); ±inf = none.
    u_rate_max : float
        Output rate limit (channel unit / s); inf = none.
    boundary_layer : float
        0 = sgn() as in the paper; > 0 = sat(s/φ) with φ = boundary_layer.
    fuzzy : FuzzyConfig or None
        Tuner scaling (FESO only).
    """

    name: str
    c: float
    epsilon: float
    k: float
    b0: float
    d_lower: float = None
    d_upper: float = None
    beta1: float = None
    beta2: float = None
    beta3: float = None
    zeta: float = None
    lambda1: float = 0.5
    lambda2: float = 0.25
    u_min: float = -INF
    u_max: float = INF
    u_rate_max: float = INF
    boundary_layer: float = 0.0
    fuzzy: FuzzyConfig = None

    def __post_init__(self):
        n = self.name
        for key in ('c', 'epsilon', 'k', 'b0'):
            object.__setattr__(self, key, _num(f'{n}.{key}', getattr(self, key), positive=True))
        for key in ('lambda1', 'lambda2'):
            object.__setattr__(self, key, _num(f'{n}.{key}', getattr(self, key), positive=True))
        for key in ('d_lower', 'd_upper', 'beta1', 'beta2', 'beta3', 'zeta'):
            v = getattr(self, key)
            if v is not None:
                pos = key.startswith('beta') or key == 'zeta'
                object.__setattr__(self, key, _num(f'{n}.{key}', v, positive=pos))
        if (self.d_lower is None) != (self.d_upper is None):
            raise ValueError(f'{n}: d_lower and d_upper must be given together')
        if self.d_lower is not None and self.d_lower > self.d_upper:
            raise ValueError(f'{n}.d_lower: {self.d_lower!r} is above d_upper {self.d_upper!r}')
        obs = [getattr(self, k) for k in ('beta1', 'beta2', 'beta3', 'zeta')]
        if any(v is None for v in obs) and not all(v is None for v in obs):
            raise ValueError(f'{n}: beta1, beta2, beta3 and zeta must be given together')
        umin = _num(f'{n}.u_min', self.u_min, allow_inf=True)
        umax = _num(f'{n}.u_max', self.u_max, allow_inf=True)
        if umin >= umax:
            raise ValueError(f'{n}.u_min: {umin!r} must be below u_max {umax!r}')
        object.__setattr__(self, 'u_min', umin)
        object.__setattr__(self, 'u_max', umax)
        object.__setattr__(self, 'u_rate_max',
                           _num(f'{n}.u_rate_max', self.u_rate_max, positive=True, allow_inf=True))
        object.__setattr__(self, 'boundary_layer',
                           _num(f'{n}.boundary_layer', self.boundary_layer, nonneg=True))

    @property
    def has_bounds(self):
        """True if dL, dU are set (needed by the SMC baseline)."""
        return self.d_lower is not None

    @property
    def has_observer(self):
        """True if β1..β3 and ζ are set (needed by ESO/FESO types)."""
        return self.beta1 is not None

    def require(self, controller_type):
        """Raise ValueError if the gains do not suit ``controller_type``."""
        if controller_type not in BUILTIN_TYPES:
            raise ValueError(f'{self.name}: controller_type must be one of {BUILTIN_TYPES}, '
                             f'got {controller_type!r}')
        if controller_type in BOUND_TYPES and not self.has_bounds:
            raise ValueError(f'{self.name}: controller_type {controller_type} needs d_lower and '
                             'd_upper')
        if controller_type == 'smc_bl' and not self.boundary_layer > 0.0:
            raise ValueError(f'{self.name}.boundary_layer: controller_type smc_bl needs a '
                             f'boundary layer > 0, got {self.boundary_layer!r} (use a '
                             'gains_*_smc_bl.yaml file; rule in docs/control.md)')
        if controller_type not in BOUND_TYPES and not self.has_observer:
            raise ValueError(f'{self.name}: controller_type {controller_type} needs '
                             'beta1, beta2, beta3, zeta')
        if controller_type in FUZZY_TYPES and self.fuzzy is None:
            raise ValueError(f'{self.name}: controller_type {controller_type} needs fuzzy scaling')


@dataclass(frozen=True)
class LoopGains:
    """One loop (3 channels), its controller type and its observer order.

    ``observer_order`` (``'full'`` / ``'reduced'``, :data:`OBSERVER_ORDERS`): None takes the
    type's default (:func:`default_observer_order`); the bound types have none (None).
    """

    name: str
    controller_type: str
    channels: tuple
    observer_order: str = None

    def __post_init__(self):
        if self.controller_type not in BUILTIN_TYPES:
            raise ValueError(f'{self.name}.controller_type: must be one of {BUILTIN_TYPES}, '
                             f'got {self.controller_type!r}')
        if len(self.channels) != 3:
            raise ValueError(f'{self.name}: expected 3 channels, got {len(self.channels)}')
        order = self.observer_order
        if order is None:
            order = default_observer_order(self.controller_type, self.name)
        elif self.controller_type in BOUND_TYPES:
            raise ValueError(f'{self.name}.observer_order: controller_type {self.controller_type} '
                             f'has no observer, got {order!r} (remove the field)')
        elif order not in OBSERVER_ORDERS:
            raise ValueError(f'{self.name}.observer_order: must be one of {OBSERVER_ORDERS}, '
                             f'got {order!r}')
        object.__setattr__(self, 'observer_order', order)
        for ch in self.channels:
            ch.require(self.controller_type)

    @property
    def reduced(self):
        """True if the loop's observers are reduced-order (x2 measured, x3 observed)."""
        return self.observer_order == 'reduced'


def _input_lag(name, v, loop):
    """The validated ``<name>.input_lag_s`` of ``loop`` (3 values, s, >= 0; a value > 0 needs
    the loop's observer reduced-order: the input-lag model is the reduced ESO's)."""
    if not isinstance(v, (list, tuple)) or len(v) != 3:
        raise ValueError(f'{name}.input_lag_s: expected 3 values, got {v!r}')
    lag = tuple(_num(f'{name}.input_lag_s[{i}]', x, nonneg=True) for i, x in enumerate(v))
    if any(x > 0.0 for x in lag) and not loop.reduced:
        order = loop.observer_order
        raise ValueError(f'{name}.input_lag_s: models the input of the reduced-order ESO; '
                         f'needs {name}.observer_order reduced, got '
                         f'{"no observer" if order is None else repr(order)} (controller_type '
                         f'{loop.controller_type}), values {list(lag)!r}')
    return lag


@dataclass(frozen=True)
class AttitudeConfig:
    """Attitude loop (roll, pitch, yaw) and its output-to-blade-pitch map.

    ``δ = trim_rad + output_to_blade_pitch · u`` per channel, outputs in the order
    (lat_cyclic, lon_cyclic, tail_collective) for (roll, pitch, yaw).

    ``input_lag_s`` (key ``attitude.input_lag_s``; roll, pitch, yaw; s, >= 0): the design time
    constant of the chain between the attitude law's output and the moment it produces (command
    delay, servo, the rotor's flapping lag), modelled in the attitude loop's reduced ESO as the
    velocity loop's ``velocity.input_lag_s`` is (docs/control.md, "Input-lag model"; seventh
    session). 0 (default) = no model, the law as before. A value > 0 needs the attitude loop
    reduced-order (``feso_smc_gyro``, ``feso_smc_ro`` or ``attitude.observer_order: reduced``).
    """

    attitude: LoopGains
    output_to_blade_pitch: tuple = (1.0, 1.0, 1.0)
    trim_rad: tuple = (0.0, 0.0, 0.0)
    input_lag_s: tuple = (0.0, 0.0, 0.0)

    def __post_init__(self):
        for key in ('output_to_blade_pitch', 'trim_rad'):
            v = tuple(getattr(self, key))
            if len(v) != 3:
                raise ValueError(f'attitude.{key}: expected 3 values, got {v!r}')
            object.__setattr__(self, key, tuple(
                _num(f'attitude.{key}[{i}]', x, positive=(key == 'output_to_blade_pitch'))
                for i, x in enumerate(v)))
        object.__setattr__(self, 'input_lag_s', _input_lag('attitude', self.input_lag_s,
                                                           self.attitude))


@dataclass(frozen=True)
class PositionConfig:
    """Position and velocity loops (x north, y east, z up) and the collective map.

    ``collective = collective_trim_rad + collective_per_u · u_z`` with u_z the
    vertical velocity-loop output (``velocity_output='tilt'``).

    Parameters
    ----------
    position, velocity : LoopGains
    collective_trim_rad : float
        Hover collective (rad).
    collective_per_u : float
        K_col = b0_vz / b_real,vertical (rad of collective per unit of u_z).
    position_output : {'velocity', 'velocity_rate'}
        ``velocity`` (paper, literal): v_cmd = u. ``velocity_rate`` (ours): v̇_cmd = b0·u,
        v_cmd integrated and clipped to ±``position_command_limit`` (m/s).
    velocity_output : {'tilt', 'tilt_rate'}
        ``tilt`` (paper, literal): tilt = u (rad), collective = trim + K_col·u_z.
        ``tilt_rate`` (ours): tilt rate = (b0/g)·u, collective rate = K_col·u_z; the tilt is
        clipped to ±``velocity_command_limit[0:2]`` (rad), the collective offset to
        ±``velocity_command_limit[2]`` (rad).
    position_command_limit, velocity_command_limit : tuple of 3 float
        Bounds of the integrated commands (rate modes only), > 0.
    acceleration_filter_s : float
        Key ``velocity.acceleration_filter_s``: time constant τ (s, >= 0) of a first-order
        low-pass on the velocity loop's measured acceleration (the backward difference of the
        measured velocity, its channels' ẏ). 0 (default) = the raw difference, as before
        (docs/control.md, "Observer order"). It filters either acceleration source.
    acceleration_source : {'differenced', 'measured'}
        Key ``velocity.acceleration_source``: the velocity loop's measured acceleration (its
        channels' ẏ). ``differenced`` (default, the paper's ẏ): the backward difference of the
        measured velocity over the outer period; ``measured``: the state's ground-frame
        acceleration (``accel_ned_m_s2``, HeliState ``acceleration_ground``; docs/control.md,
        "Acceleration source").
    feed_forward : bool
        Key ``position.feed_forward``: True (default) gives the position channels the
        reference's velocity and acceleration (ẋ_g, ẍ_g); False gives them 0 (an ablation).
    input_lag_s : tuple of 3 float
        Key ``velocity.input_lag_s`` (x, y, z; s, >= 0): the design time constant of the
        response to the velocity loop's command (the tilt through the attitude loop and the
        rotor; the collective), modelled in the velocity loop's reduced ESO: its b0·u passes
        through a first-order lag of this time constant (the lagged-input ESO, docs/control.md
        "Input-lag model"). 0 (default) = no model, the law as before. A value > 0 needs
        ``velocity.observer_order: reduced``.
    jerk_feed_forward : bool
        Key ``velocity.jerk_feed_forward``: True gives the velocity channels the reference's
        jerk as ẍ_g (the backward difference of the reference acceleration over the outer
        period; docs/control.md "Jerk feed-forward"); False (default) gives them 0, as before.
    """

    position: LoopGains
    velocity: LoopGains
    collective_trim_rad: float = 0.0
    collective_per_u: float = 1.0
    position_output: str = 'velocity'
    velocity_output: str = 'tilt'
    position_command_limit: tuple = (8.0, 8.0, 3.0)
    velocity_command_limit: tuple = (0.35, 0.35, 0.2)
    acceleration_filter_s: float = 0.0
    feed_forward: bool = True
    input_lag_s: tuple = (0.0, 0.0, 0.0)
    jerk_feed_forward: bool = False
    acceleration_source: str = 'differenced'

    def __post_init__(self):
        if self.acceleration_source not in ACCELERATION_SOURCES:
            raise ValueError(f'velocity.acceleration_source: must be one of {ACCELERATION_SOURCES}, '
                             f'got {self.acceleration_source!r}')
        if not isinstance(self.jerk_feed_forward, bool):
            raise ValueError(f'velocity.jerk_feed_forward: must be true or false, got '
                             f'{self.jerk_feed_forward!r}')
        object.__setattr__(self, 'input_lag_s', _input_lag('velocity', self.input_lag_s,
                                                           self.velocity))
        if not isinstance(self.feed_forward, bool):
            raise ValueError(f'position.feed_forward: must be true or false, got '
                             f'{self.feed_forward!r}')
        object.__setattr__(self, 'acceleration_filter_s',
                           _num('velocity.acceleration_filter_s', self.acceleration_filter_s,
                                nonneg=True))
        object.__setattr__(self, 'collective_trim_rad',
                           _num('collective.trim_rad', self.collective_trim_rad))
        object.__setattr__(self, 'collective_per_u',
                           _num('collective.output_to_blade_pitch', self.collective_per_u,
                                positive=True))
        for key, allowed in (('position_output', POSITION_OUTPUTS),
                             ('velocity_output', VELOCITY_OUTPUTS)):
            v = getattr(self, key)
            if v not in allowed:
                raise ValueError(f"{key.replace('_', '.', 1)}: must be one of {allowed}, got {v!r}")
        for key in ('position_command_limit', 'velocity_command_limit'):
            name = key.replace('_', '.', 1)
            v = getattr(self, key)
            if not isinstance(v, (list, tuple)) or len(v) != 3:
                raise ValueError(f'{name}: expected 3 values, got {v!r}')
            object.__setattr__(self, key, tuple(_num(f'{name}[{i}]', x, positive=True)
                                                for i, x in enumerate(v)))


def flatten_params(d, prefix=''):
    """Flatten nested dicts to dotted names (ROS 2 parameter naming)."""
    out = {}
    for k, v in d.items():
        key = f'{prefix}{k}'
        if isinstance(v, dict):
            out.update(flatten_params(v, key + '.'))
        else:
            out[key] = v
    return out


_CHANNEL_NAMES = {'attitude': ('roll', 'pitch', 'yaw'),
                  'position': ('x', 'y', 'z'),
                  'velocity': ('x', 'y', 'z')}


def _list3(params, key, where, default=None):
    if key not in params:
        if default is not None:
            return [default] * 3
        raise ValueError(f'{where}: missing parameter {key!r}')
    v = params[key]
    if not isinstance(v, (list, tuple)) or len(v) != 3:
        raise ValueError(f'{where}: parameter {key!r} must be a list of 3 numbers, got {v!r}')
    return list(v)


def loop_from_params(params, loop, controller_type, where='params'):
    """Build a :class:`LoopGains` from flat dotted parameters.

    Parameters
    ----------
    params : dict
        Flat parameters (``attitude.c`` ...).
    loop : {'attitude', 'position', 'velocity'}
        Section name.
    controller_type : {'smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro', 'feso_smc_ro'}
        Type; ``eso_smc`` turns the tuner off.
    where : str
        Source description for error messages (e.g. the file path).

    Returns
    -------
    LoopGains
    """
    if controller_type not in BUILTIN_TYPES:
        raise ValueError(f'{where}: controller_type must be one of {BUILTIN_TYPES}, '
                         f'got {controller_type!r}')
    g = lambda key, default=None: _list3(params, f'{loop}.{key}', where, default)  # noqa: E731
    opt = lambda key: (_list3(params, f'{loop}.{key}', where)  # noqa: E731
                       if f'{loop}.{key}' in params else [None] * 3)
    c, eps, k, b0 = g('c'), g('epsilon'), g('k'), g('b0')
    dl, du = opt('d_lower'), opt('d_upper')
    b1, b2, b3, zeta = opt('beta1'), opt('beta2'), opt('beta3'), opt('zeta')
    l1, l2 = g('lambda1', 0.5), g('lambda2', 0.25)
    umin, umax = g('u_min', -INF), g('u_max', INF)
    urate, bl = g('u_rate_max', INF), g('boundary_layer', 0.0)
    has_fuzzy = f'{loop}.fuzzy.e_scale' in params
    if has_fuzzy:
        fe, fde = g('fuzzy.e_scale'), g('fuzzy.de_scale')
        fd = [g(f'fuzzy.delta_beta{j}_scale') for j in (1, 2, 3)]
        flo, fhi = g('fuzzy.beta_lo_ratio', 0.7), g('fuzzy.beta_hi_ratio', 1.5)
        ferr = params.get(f'{loop}.fuzzy.error', 'innovation')
    channels = []
    for i, chn in enumerate(_CHANNEL_NAMES[loop]):
        name = f'{loop}.{chn}'
        fz = None
        if has_fuzzy:
            fz = FuzzyConfig(fe[i], fde[i], (fd[0][i], fd[1][i], fd[2][i]), flo[i], fhi[i],
                             enabled=(controller_type in FUZZY_TYPES), name=name, error=ferr)
        channels.append(ChannelGains(
            name=name, c=c[i], epsilon=eps[i], k=k[i], b0=b0[i], d_lower=dl[i], d_upper=du[i],
            beta1=b1[i], beta2=b2[i], beta3=b3[i], zeta=zeta[i], lambda1=l1[i], lambda2=l2[i],
            u_min=umin[i], u_max=umax[i], u_rate_max=urate[i], boundary_layer=bl[i], fuzzy=fz))
    try:
        return LoopGains(loop, controller_type, tuple(channels),
                         params.get(f'{loop}.observer_order'))
    except ValueError as exc:
        if str(exc).startswith(f'{loop}.observer_order'):
            raise ValueError(f'{where}: {exc}') from None
        raise


def load_gains(path, node_name, controller_type=None):
    """Load and validate a gain file.

    Parameters
    ----------
    path : str or os.PathLike
        ROS 2 parameter YAML file.
    node_name : {'attitude_controller', 'position_controller'}
        Top-level key to read.
    controller_type : {'smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro', 'feso_smc_ro'}, optional
        Override of the file's ``controller_type`` (e.g. ``eso_smc`` or ``feso_smc_gyro`` on a
        ``feso_smc`` file runs the same gains with the tuner off / with the gyro law).

    Returns
    -------
    AttitudeConfig or PositionConfig (a plugin type: plugins.gainfile.PluginConfig)

    Raises
    ------
    ValueError
        Missing node or parameter, wrong list length, invalid value.
    """
    return gains_from_doc(read_gain_doc(path), path, node_name, controller_type)


def read_gain_doc(path):
    """Parse a gain YAML file (libyaml's CSafeLoader when available, else SafeLoader)."""
    import yaml  # lazy: the core imports without PyYAML

    loader = getattr(yaml, 'CSafeLoader', yaml.SafeLoader)
    with open(path, 'r', encoding='utf-8') as fh:
        return yaml.load(fh, Loader=loader)  # noqa: S506 - a safe loader


def gains_from_doc(doc, path, node_name, controller_type=None):
    """:func:`load_gains` on an already parsed document (``path`` names it in errors)."""
    if not isinstance(doc, dict) or node_name not in doc:
        raise ValueError(f'{path}: no top-level node {node_name!r}')
    section = doc[node_name]
    if not isinstance(section, dict) or 'ros__parameters' not in section:
        raise ValueError(f'{path}: {node_name} has no ros__parameters')
    return config_from_params(flatten_params(section['ros__parameters']), node_name, controller_type,
                              f'{path} ({node_name})')


def config_from_params(params, node_name, controller_type=None, where='params'):
    """Build the validated config of ``node_name`` from flat parameters (``{'attitude.c': [...]}``).

    The ROS nodes use this with their declared parameters (so ``--params-file`` and ``-p``
    overrides apply); :func:`load_gains` with a file's. ``where`` names the source in errors.
    """
    ctype = controller_type or params.get('controller_type')
    if ctype is None:
        raise ValueError(f'{where}: missing parameter controller_type')
    if ctype not in BUILTIN_TYPES:
        # a plugin type: its own declaration validates the file (plugins.gainfile)
        from ..plugins.gainfile import plugin_config
        from ..plugins.registry import get, require
        try:
            require(ctype)
        except ValueError as exc:
            raise ValueError(f'{where}: {exc}') from None
        return plugin_config(get(ctype), params, node_name, where)
    if node_name == 'attitude_controller':
        loop = loop_from_params(params, 'attitude', ctype, where)
        try:
            return AttitudeConfig(
                loop, tuple(_list3(params, 'attitude.output_to_blade_pitch', where)),
                tuple(_list3(params, 'attitude.trim_rad', where)),
                params.get('attitude.input_lag_s', (0.0, 0.0, 0.0)))
        except ValueError as exc:
            if str(exc).startswith(where):
                raise
            raise ValueError(f'{where}: {exc}') from None
    if node_name == 'position_controller':
        opts = {}
        for key, pkey in (('position_output', 'position.output'),
                          ('velocity_output', 'velocity.output')):
            if pkey in params:
                opts[key] = params[pkey]
        for key, pkey in (('position_command_limit', 'position.command_limit'),
                          ('velocity_command_limit', 'velocity.command_limit')):
            if pkey in params:
                opts[key] = tuple(_list3(params, pkey, where))
        if 'velocity.acceleration_filter_s' in params:
            opts['acceleration_filter_s'] = params['velocity.acceleration_filter_s']
        if 'position.feed_forward' in params:
            opts['feed_forward'] = params['position.feed_forward']
        if 'velocity.input_lag_s' in params:
            opts['input_lag_s'] = params['velocity.input_lag_s']
        if 'velocity.jerk_feed_forward' in params:
            opts['jerk_feed_forward'] = params['velocity.jerk_feed_forward']
        if 'velocity.acceleration_source' in params:
            opts['acceleration_source'] = params['velocity.acceleration_source']
        try:
            return PositionConfig(
                loop_from_params(params, 'position', ctype, where),
                loop_from_params(params, 'velocity', ctype, where),
                params.get('collective.trim_rad', 0.0),
                params.get('collective.output_to_blade_pitch', 1.0), **opts)
        except ValueError as exc:
            if str(exc).startswith(where):
                raise
            raise ValueError(f'{where}: {exc}') from None
    raise ValueError(f'{where}: node_name must be attitude_controller or position_controller, '
                     f'got {node_name!r}')
