"""Aircraft profiles: what flies around the plant (rotor lag, delays, servos, sensors, estimator).

Pure core: PyYAML and the standard library; no rclpy. ``ament_index_python`` is used only if
importable, to find the installed ``share/heli_sim_pkg/config`` directory.

A profile is a YAML file beside the aircraft file (``heli_sim_pkg/config/profile_<name>.yaml``)
or any path a user gives. Its format (every field, unit, meaning and bound) is in
docs/aircraft.md; in short::

    name: realistic
    description: "one line"
    rotor:   {flapping_time_constant_s: 0.05}          # null/absent: the aircraft file's value
    timing:  {command_delay_s: 0.005}
    servos:                                            # absent/null: ideal actuators
      swashplate: {speed_s_per_60deg: 0.08, blade_pitch_per_servo_arm: 0.30, bandwidth_hz: 12.0,
                   deadband_rad: 0.0005, resolution_rad: 0.0002}
      tail: {...}
    sensors:                                           # absent/null: controllers see the truth
      imu: {rate_hz: 200, gyro: {...}, accel: {...}}
      gnss: {rate_hz: 10, latency_s: 0.05, ...}
      altimeter: {rate_hz: 50, latency_s: 0.02, sigma_m: 0.05}
    estimator: {}                                      # required with sensors (aircraft/estimator.py)

Any problem raises :class:`ProfileError` (a ValueError) whose message is
``<file>: <field path>: <reason>``, before anything runs.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import re
import types
from dataclasses import dataclass
from pathlib import Path
from typing import Any, List, Mapping, NamedTuple, Optional, Tuple, Union

import yaml

from ..common.errors import ValidationError
from ..common.memo import FileMemo

__all__ = ['ProfileError', 'ServoSpec', 'NoiseSpec', 'ImuSpec', 'GnssSpec', 'AltimeterSpec',
           'Profile', 'load_profile', 'list_profiles', 'profile_from_dict', 'profile_dirs',
           'MAX_PROFILE_BYTES', 'SERVO_GROUPS']

MAX_PROFILE_BYTES = 1_000_000
"""A profile file larger than this (bytes) is refused before it is parsed."""

SERVO_GROUPS = ('swashplate', 'swashplate', 'swashplate', 'tail')
"""Servo group driving each command channel (collective, lon, lat, tail)."""

_NAME_RE = re.compile(r'^[a-z0-9][a-z0-9_]*$')
_MS = 'probably milliseconds given as seconds'


class ProfileError(ValidationError):
    """A profile is invalid (``file``, ``field``, ``reason``: :class:`ValidationError`; ``file``
    is the file or ``<dict>`` source, ``field`` e.g. ``servos.tail.speed_s_per_60deg``)."""


# --------------------------------------------------------------------------------------
# records
# --------------------------------------------------------------------------------------

@dataclass(frozen=True)
class ServoSpec:
    """One servo group (the three swashplate servos, or the tail servo), in blade pitch.

    Attributes
    ----------
    rate_limit_rad_s : float
        Blade-pitch rate limit, rad/s: ``(pi/3) / speed_s_per_60deg * blade_pitch_per_servo_arm``.
    time_constant_s : float
        First-order lag of the position loop, s: ``1 / (2 pi bandwidth_hz)`` (0 = no lag).
    deadband_rad : float
        Blade pitch, rad: the target moves only when the demand leaves it by more than this.
    resolution_rad : float
        Blade-pitch quantum of the target, rad (0 = continuous).
    speed_s_per_60deg : float
        Datasheet no-load speed, s per 60 deg of output-arm travel.
    blade_pitch_per_servo_arm : float
        Linkage ratio, rad of blade pitch per rad of servo arm.
    bandwidth_hz : float
        First-order position-loop bandwidth, Hz.
    """

    rate_limit_rad_s: float
    time_constant_s: float
    deadband_rad: float
    resolution_rad: float
    speed_s_per_60deg: float
    blade_pitch_per_servo_arm: float
    bandwidth_hz: float

    @classmethod
    def from_datasheet(cls, speed_s_per_60deg, blade_pitch_per_servo_arm, bandwidth_hz,
                       deadband_rad=0.0, resolution_rad=0.0):
        """Build from datasheet figures (no validation: :func:`profile_from_dict` validates).

        Parameters
        ----------
        speed_s_per_60deg : float
            s per 60 deg of arm travel (> 0).
        blade_pitch_per_servo_arm : float
            rad of blade pitch per rad of arm (> 0).
        bandwidth_hz : float
            Position-loop bandwidth, Hz (> 0).
        deadband_rad, resolution_rad : float
            Blade pitch, rad (>= 0).
        """
        speed = float(speed_s_per_60deg)
        ratio = float(blade_pitch_per_servo_arm)
        bw = float(bandwidth_hz)
        return cls(rate_limit_rad_s=(math.pi / 3.0) / speed * ratio,
                   time_constant_s=1.0 / (2.0 * math.pi * bw),
                   deadband_rad=float(deadband_rad), resolution_rad=float(resolution_rad),
                   speed_s_per_60deg=speed, blade_pitch_per_servo_arm=ratio, bandwidth_hz=bw)

    def to_dict(self) -> dict:
        """The profile-file fields of this servo group (derived fields left out)."""
        return {k: getattr(self, k) for k in _SERVO_KEYS}


@dataclass(frozen=True)
class NoiseSpec:
    """Noise of one inertial sensor triad, in its datasheet (continuous-time) units.

    Attributes
    ----------
    noise_density : float
        White-noise density: gyro rad/s/sqrt(Hz), accel m/s^2/sqrt(Hz).
    bias_random_walk : float
        Bias random walk: gyro rad/s^2/sqrt(Hz), accel m/s^3/sqrt(Hz).
    bias_correlation_time_s : float
        Correlation time of the first-order Gauss-Markov bias, s.
    turn_on_bias_sigma : float
        Standard deviation of the bias drawn once at start: gyro rad/s, accel m/s^2.
    """

    noise_density: float
    bias_random_walk: float
    bias_correlation_time_s: float
    turn_on_bias_sigma: float


@dataclass(frozen=True)
class ImuSpec:
    """IMU: sample rate (Hz, must equal the run's state rate) and the two triads."""

    rate_hz: float
    gyro: NoiseSpec
    accel: NoiseSpec


@dataclass(frozen=True)
class GnssSpec:
    """RTK GNSS: position, velocity and dual-antenna heading (1-sigma, per axis)."""

    rate_hz: float
    latency_s: float
    horizontal_sigma_m: float
    vertical_sigma_m: float
    velocity_sigma_m_s: float
    vertical_velocity_sigma_m_s: float
    heading_sigma_rad: float


@dataclass(frozen=True)
class AltimeterSpec:
    """Radar/laser altimeter: height above the start datum (1-sigma ``sigma_m``)."""

    rate_hz: float
    latency_s: float
    sigma_m: float


@dataclass(frozen=True)
class Profile:
    """A validated aircraft profile (immutable).

    Attributes
    ----------
    name, description, source_path : str
    flapping_time_constant_s : float or None
        Rotor flapping lag, s; None keeps the aircraft file's value. Precedence:
        aircraft file < this < scenario ``plant.flapping_time_constant_s``.
    command_delay_s : float
        State -> command at the servos, s (a whole number of state steps, checked by the run).
    servos : Mapping[str, ServoSpec] or None
        Keys among ``swashplate``, ``tail`` (an absent key is an ideal group); None = ideal.
    imu, gnss, altimeter : ImuSpec, GnssSpec, AltimeterSpec or None
    estimator : EstimatorSpec or Mapping or None
        From :mod:`heli_sim_pkg.aircraft.estimator` (the raw, frozen mapping if that module is
        not there); None when there are no sensors.
    """

    name: str
    description: str
    source_path: str
    flapping_time_constant_s: Optional[float]
    command_delay_s: float
    servos: Optional[Mapping[str, ServoSpec]]
    imu: Optional[ImuSpec]
    gnss: Optional[GnssSpec]
    altimeter: Optional[AltimeterSpec]
    estimator: Any

    @property
    def ideal_sensing(self) -> bool:
        """True when there are no sensors: the estimate is the truth, bit for bit."""
        return self.imu is None and self.gnss is None and self.altimeter is None

    @property
    def ideal_actuation(self) -> bool:
        """True when there is neither a command delay nor a servo model."""
        return self.command_delay_s == 0.0 and not self.servos

    def servo_for_channel(self, i: int) -> Optional[ServoSpec]:
        """Servo of command channel ``i`` (0..2 swashplate, 3 tail), None if ideal."""
        if isinstance(i, bool) or not isinstance(i, int) or not 0 <= i < 4:
            raise ValueError(f'channel must be 0..3 (collective, lon, lat, tail), got {i!r}')
        if not self.servos:
            return None
        return self.servos.get(SERVO_GROUPS[i])

    def to_dict(self, derived: bool = False) -> dict:
        """Plain, JSON-serialisable dict in the profile-file schema.

        ``profile_from_dict(p.to_dict(), p.source_path) == p``.

        Parameters
        ----------
        derived : bool
            Also give ``source_path`` and each servo group's ``rate_limit_rad_s`` and
            ``time_constant_s`` (for reports; such a dict no longer loads).
        """
        out = {'name': self.name, 'description': self.description,
               'rotor': {'flapping_time_constant_s': self.flapping_time_constant_s},
               'timing': {'command_delay_s': self.command_delay_s},
               'servos': None, 'sensors': None, 'estimator': None}
        if self.servos is not None:
            out['servos'] = {}
            for group, spec in self.servos.items():
                d = spec.to_dict()
                if derived:
                    d['rate_limit_rad_s'] = spec.rate_limit_rad_s
                    d['time_constant_s'] = spec.time_constant_s
                out['servos'][group] = d
        if not self.ideal_sensing:
            sensors = {}
            if self.imu is not None:
                sensors['imu'] = {'rate_hz': self.imu.rate_hz,
                                  'gyro': _noise_to_dict(self.imu.gyro, _GYRO_FIELDS),
                                  'accel': _noise_to_dict(self.imu.accel, _ACCEL_FIELDS)}
            for key, spec in (('gnss', self.gnss), ('altimeter', self.altimeter)):
                if spec is not None:
                    sensors[key] = dataclasses.asdict(spec)
            out['sensors'] = sensors
        if self.estimator is not None:
            out['estimator'] = _estimator_to_dict(self.estimator)
        if derived:
            out['source_path'] = self.source_path
        return out


# --------------------------------------------------------------------------------------
# schema: field name, unit suffix, unit text, bounds
# --------------------------------------------------------------------------------------

class _Field(NamedTuple):
    name: str
    unit: str            # the unit suffix of the name ('' = dimensionless)
    unit_text: str       # the unit as a reader writes it
    minimum: float
    strict: bool         # minimum excluded
    maximum: float       # implausible above (documented physical bound)
    why_max: str
    why_min: str = ''
    required: bool = True
    default: Any = None
    nullable: bool = False

    @property
    def stem(self) -> str:
        return self.name[:-len(self.unit)] if self.unit else self.name


_ROTOR_FIELDS = (
    _Field('flapping_time_constant_s', '_s', 's', 0.0, True, 1.0,
           f'identified small helicopters flap with 0.02-0.1 s; {_MS}',
           why_min='the plant needs a lag > 0 (the ideal profile uses 0.005 s); null keeps the '
                   "aircraft file's value",
           required=False, nullable=True),
)
_TIMING_FIELDS = (
    _Field('command_delay_s', '_s', 's', 0.0, False, 1.0, _MS, required=False, default=0.0),
)
_SERVO_FIELDS = (
    _Field('speed_s_per_60deg', '_s_per_60deg', 's per 60 deg of servo-arm travel', 0.0, True,
           2.0, 'servo datasheets give 0.03-0.3 s/60 deg; milliseconds given as seconds?',
           why_min='a speed of 0 s/60 deg is an infinitely fast servo (leave the group out for '
                   'an ideal actuator)'),
    _Field('blade_pitch_per_servo_arm', '', 'rad of blade pitch per rad of servo arm', 0.0, True,
           5.0, 'a swashplate linkage gives a few degrees of pitch per 10 deg of arm (0.1-1)',
           why_min='rate limit 0: the servo could never move the blades'),
    _Field('bandwidth_hz', '_hz', 'Hz', 0.0, True, 1000.0,
           'servo position loops have 5-50 Hz of bandwidth',
           why_min='bandwidth 0: the servo would never move'),
    _Field('deadband_rad', '_rad', 'rad of blade pitch', 0.0, False, 0.1,
           'a deadband of more than 5.7 deg of blade pitch; degrees given as radians?',
           required=False, default=0.0),
    _Field('resolution_rad', '_rad', 'rad of blade pitch', 0.0, False, 0.1,
           'a quantum of more than 5.7 deg of blade pitch; degrees given as radians?',
           required=False, default=0.0),
)
_SERVO_KEYS = tuple(f.name for f in _SERVO_FIELDS)
_SERVO_DERIVED = {
    'rate_limit_rad_s': 'derived (rate_limit = (pi/3)/speed_s_per_60deg * '
                        'blade_pitch_per_servo_arm): give speed_s_per_60deg and '
                        'blade_pitch_per_servo_arm',
    'time_constant_s': 'derived (tau = 1/(2 pi bandwidth_hz)): give bandwidth_hz',
}
_RATE_IMU = _Field('rate_hz', '_hz', 'Hz', 0.0, True, 10000.0, 'MEMS IMUs sample at <= 10 kHz')
_GYRO_FIELDS = (
    _Field('noise_density_rad_s_sqrt_hz', '_rad_s_sqrt_hz', 'rad/s/sqrt(Hz)', 0.0, False, 0.1,
           'MEMS gyros are 1e-4-1e-2 rad/s/sqrt(Hz); deg given as rad?',
           why_min='a noise density is a standard deviation: it cannot be negative'),
    _Field('bias_random_walk_rad_s2_sqrt_hz', '_rad_s2_sqrt_hz', 'rad/s^2/sqrt(Hz)', 0.0, False,
           0.1, 'MEMS gyro bias walks are ~1e-5-1e-3 rad/s^2/sqrt(Hz); deg given as rad?',
           why_min='a random-walk density cannot be negative'),
    _Field('bias_correlation_time_s', '_s', 's', 0.0, True, 1.0e6,
           'more than 11 days; a pure random walk is a long correlation time, e.g. 1e4 s'),
    _Field('turn_on_bias_sigma_rad_s', '_rad_s', 'rad/s', 0.0, False, 0.5,
           'a turn-on bias above 29 deg/s; deg/s given as rad/s?',
           why_min='a standard deviation cannot be negative'),
)
_ACCEL_FIELDS = (
    _Field('noise_density_m_s2_sqrt_hz', '_m_s2_sqrt_hz', 'm/s^2/sqrt(Hz)', 0.0, False, 1.0,
           'MEMS accelerometers are 1e-4-1e-2 m/s^2/sqrt(Hz); mg given as m/s^2?',
           why_min='a noise density is a standard deviation: it cannot be negative'),
    _Field('bias_random_walk_m_s3_sqrt_hz', '_m_s3_sqrt_hz', 'm/s^3/sqrt(Hz)', 0.0, False, 1.0,
           'MEMS accelerometer bias walks are ~1e-4-1e-2 m/s^3/sqrt(Hz)',
           why_min='a random-walk density cannot be negative'),
    _Field('bias_correlation_time_s', '_s', 's', 0.0, True, 1.0e6,
           'more than 11 days; a pure random walk is a long correlation time, e.g. 1e4 s'),
    _Field('turn_on_bias_sigma_m_s2', '_m_s2', 'm/s^2', 0.0, False, 5.0,
           'a turn-on bias of half a g; mg given as m/s^2?',
           why_min='a standard deviation cannot be negative'),
)
_GNSS_FIELDS = (
    _Field('rate_hz', '_hz', 'Hz', 0.0, True, 100.0, 'GNSS receivers update at 1-100 Hz'),
    _Field('latency_s', '_s', 's', 0.0, False, 1.0, _MS),
    _Field('horizontal_sigma_m', '_m', 'm', 0.0, False, 100.0,
           'stand-alone GNSS is 1-3 m, RTK 0.01 m; centimetres given as metres?'),
    _Field('vertical_sigma_m', '_m', 'm', 0.0, False, 100.0,
           'stand-alone GNSS is 2-5 m vertically, RTK 0.02 m; centimetres given as metres?'),
    _Field('velocity_sigma_m_s', '_m_s', 'm/s', 0.0, False, 10.0,
           'GNSS Doppler velocity is 0.01-0.5 m/s; cm/s given as m/s?'),
    _Field('vertical_velocity_sigma_m_s', '_m_s', 'm/s', 0.0, False, 10.0,
           'GNSS Doppler velocity is 0.01-0.5 m/s; cm/s given as m/s?'),
    _Field('heading_sigma_rad', '_rad', 'rad', 0.0, False, math.pi,
           'more than 180 deg; degrees given as radians?'),
)
_ALT_FIELDS = (
    _Field('rate_hz', '_hz', 'Hz', 0.0, True, 1000.0, 'altimeters update at 1-1000 Hz'),
    _Field('latency_s', '_s', 's', 0.0, False, 1.0, _MS),
    _Field('sigma_m', '_m', 'm', 0.0, False, 100.0, 'centimetres given as metres?'),
)
_TOP_KEYS = ('name', 'description', 'rotor', 'timing', 'servos', 'sensors', 'estimator')
_SERVO_GROUP_KEYS = ('swashplate', 'tail')
_SENSOR_KEYS = ('imu', 'gnss', 'altimeter')
_IMU_KEYS = ('rate_hz', 'gyro', 'accel')


def _noise_to_dict(spec: NoiseSpec, fields) -> dict:
    values = (spec.noise_density, spec.bias_random_walk, spec.bias_correlation_time_s,
              spec.turn_on_bias_sigma)
    return {f.name: v for f, v in zip(fields, values)}


def _thaw(obj):
    if isinstance(obj, Mapping):
        return {k: _thaw(v) for k, v in obj.items()}
    if isinstance(obj, (tuple, list)):
        return [_thaw(v) for v in obj]
    return obj


def _freeze(obj):
    if isinstance(obj, Mapping):
        return types.MappingProxyType({k: _freeze(v) for k, v in obj.items()})
    if isinstance(obj, (list, tuple)):
        return tuple(_freeze(v) for v in obj)
    return obj


def _estimator_to_dict(est) -> dict:
    if isinstance(est, Mapping):
        return _thaw(est)
    to_dict = getattr(est, 'to_dict', None)
    if callable(to_dict):
        return _thaw(to_dict())
    if dataclasses.is_dataclass(est):
        return _thaw(dataclasses.asdict(est))
    raise TypeError(f'cannot serialise estimator spec {est!r}')


# --------------------------------------------------------------------------------------
# validation
# --------------------------------------------------------------------------------------

class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that refuses duplicate keys (a silent override is a classic YAML trap)."""


def _construct_mapping(loader, node, deep=False):
    seen = set()
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        try:
            dup = key in seen
        except TypeError:  # unhashable key: let the base constructor report it
            break
        if dup:
            raise yaml.constructor.ConstructorError(
                None, None, f'duplicate key {key!r}', key_node.start_mark)
        seen.add(key)
    return yaml.SafeLoader.construct_mapping(loader, node, deep)


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def _unknown_reason(key, allowed, fields=(), derived=None) -> str:
    """Reason for an unknown key: a wrong/missing unit names the expected field; else a hint."""
    key = str(key)
    if derived and key in derived:
        return f'not a profile field: {derived[key]}'
    for f in sorted(fields, key=lambda f: -len(f.stem)):
        if key == f.stem or key.startswith(f.stem + '_'):
            return (f'unknown field: wrong or missing unit; the field is {f.name!r} '
                    f'({f.unit_text})')
    close = difflib.get_close_matches(key, list(allowed), n=1, cutoff=0.6)
    extra = f'; did you mean {close[0]!r}?' if close else ''
    return f'unknown field (allowed: {", ".join(allowed)}){extra}'


class _Ctx:
    def __init__(self, file: str):
        self.file = file

    def err(self, field: str, reason: str) -> ProfileError:
        return ProfileError(self.file, field, reason)

    def mapping(self, obj, field: str, allowed, fields=(), derived=None) -> Mapping:
        if not isinstance(obj, Mapping):
            raise self.err(field, f'expected a mapping, got {obj!r}')
        for key in obj:
            if key not in allowed:
                raise self.err(f'{field}.{key}' if field else str(key),
                               _unknown_reason(key, allowed, fields, derived))
        return obj

    def number(self, v, field: str, spec: _Field) -> float:
        if isinstance(v, str) and _looks_numeric(v):
            raise self.err(field, f'{v!r} is read by YAML as text: write it with a decimal point '
                                  f'and a signed exponent, e.g. 1.0e-3 ({spec.unit_text})')
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise self.err(field, f'expected a number in {spec.unit_text}, got {v!r}')
        v = float(v)
        if not math.isfinite(v):
            raise self.err(field, f'must be finite, got {v!r}')
        low = v <= spec.minimum if spec.strict else v < spec.minimum
        if low:
            why = f' ({spec.why_min})' if spec.why_min else ''
            raise self.err(field, f'must be {">" if spec.strict else ">="} {spec.minimum:g} '
                                  f'{spec.unit_text}, got {v!r}{why}')
        if v > spec.maximum:
            raise self.err(field, f'{v!r} {spec.unit_text} is implausible (bound {spec.maximum:g}):'
                                  f' {spec.why_max}')
        return v

    def fields(self, obj, field: str, specs) -> dict:
        """Validate a flat section against its field specs; returns name -> float or None."""
        names = tuple(f.name for f in specs)
        self.mapping(obj, field, names, specs)
        out = {}
        for spec in specs:
            path = f'{field}.{spec.name}'
            if spec.name not in obj or obj[spec.name] is None:
                if spec.name in obj and spec.nullable:
                    out[spec.name] = None
                    continue
                if spec.required and not spec.nullable:
                    raise self.err(path, f'required field is missing ({spec.unit_text})')
                out[spec.name] = spec.default
                continue
            out[spec.name] = self.number(obj[spec.name], path, spec)
        return out


_NUMERIC_TEXT = re.compile(r'^[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$')


def _looks_numeric(text: str) -> bool:
    return bool(_NUMERIC_TEXT.match(text.strip()))


def _parse_servos(c: _Ctx, raw) -> Optional[Mapping[str, ServoSpec]]:
    if raw is None:
        return None
    c.mapping(raw, 'servos', _SERVO_GROUP_KEYS)
    groups = {}
    for group in _SERVO_GROUP_KEYS:
        sec = raw.get(group)
        if sec is None:
            continue
        field = f'servos.{group}'
        if not isinstance(sec, Mapping):
            raise c.err(field, f'expected a mapping of servo fields, got {sec!r}')
        c.mapping(sec, field, _SERVO_KEYS, _SERVO_FIELDS, _SERVO_DERIVED)
        vals = c.fields(sec, field, _SERVO_FIELDS)
        groups[group] = ServoSpec.from_datasheet(**vals)
    return types.MappingProxyType(groups)


def _parse_noise(c: _Ctx, raw, field: str, specs) -> NoiseSpec:
    if raw is None:
        raise c.err(field, 'required section is missing')
    vals = c.fields(raw, field, specs)
    return NoiseSpec(*(vals[f.name] for f in specs))


def _parse_sensors(c: _Ctx, raw):
    if raw is None:
        return None, None, None
    c.mapping(raw, 'sensors', _SENSOR_KEYS)
    imu = gnss = alt = None
    if raw.get('imu') is not None:
        sec = c.mapping(raw['imu'], 'sensors.imu', _IMU_KEYS, (_RATE_IMU,))
        if sec.get('rate_hz') is None:
            raise c.err('sensors.imu.rate_hz', 'required field is missing (Hz)')
        rate = c.number(sec['rate_hz'], 'sensors.imu.rate_hz', _RATE_IMU)
        imu = ImuSpec(rate, _parse_noise(c, sec.get('gyro'), 'sensors.imu.gyro', _GYRO_FIELDS),
                      _parse_noise(c, sec.get('accel'), 'sensors.imu.accel', _ACCEL_FIELDS))
    if raw.get('gnss') is not None:
        vals = c.fields(raw['gnss'], 'sensors.gnss', _GNSS_FIELDS)
        gnss = GnssSpec(**vals)
    if raw.get('altimeter') is not None:
        vals = c.fields(raw['altimeter'], 'sensors.altimeter', _ALT_FIELDS)
        alt = AltimeterSpec(**vals)
    for key, spec in (('gnss', gnss), ('altimeter', alt)):
        if spec is not None and imu is None:
            raise c.err(f'sensors.{key}', 'given without sensors.imu: the estimator propagates '
                                          'the IMU between fixes; add an imu section')
    return imu, gnss, alt


def _parse_estimator(c: _Ctx, raw):
    if not isinstance(raw, Mapping):
        raise c.err('estimator', f'expected a mapping of estimator fields ({{}} for the '
                                 f'defaults), got {raw!r}')
    try:
        from heli_sim_pkg.aircraft.estimator import EstimatorSpec
    except ModuleNotFoundError as exc:  # estimator not there yet: keep the raw section
        if exc.name not in ('heli_sim_pkg.aircraft.estimator', 'heli_sim_pkg.aircraft'):
            raise
        return _freeze(dict(raw))
    try:
        return EstimatorSpec.from_mapping(raw, 'estimator')
    except ProfileError:
        raise
    except ValueError as exc:  # EstimatorSpec raises ValueError(f'{field}: {reason}')
        field, sep, reason = str(exc).partition(': ')
        if not sep or ' ' in field:
            field, reason = 'estimator', str(exc)
        raise c.err(field, reason) from None


def _parse(raw: Any, file: str, stem: Optional[str]) -> Profile:
    c = _Ctx(file)
    if not isinstance(raw, Mapping):
        what = 'an empty file' if raw is None else type(raw).__name__
        raise c.err('', f'a profile must hold a mapping of sections, got {what}')
    c.mapping(raw, '', _TOP_KEYS)
    for key in ('name', 'description'):
        if raw.get(key) is None:
            raise c.err(key, 'required field is missing')
    name = raw['name']
    if not isinstance(name, str) or not _NAME_RE.match(name):
        raise c.err('name', f'expected a lower-case identifier (a-z, 0-9, _), got {name!r}')
    if stem is not None and stem.startswith('profile_') and name != stem[len('profile_'):]:
        raise c.err('name', f'{name!r} must equal the file name without profile_ and .yaml '
                            f'({stem[len("profile_"):]!r})')
    desc = raw['description']
    if not isinstance(desc, str) or not desc.strip() or '\n' in desc.strip():
        raise c.err('description', f'expected a non-empty one-line string, got {desc!r}')

    rotor = c.fields(raw.get('rotor') or {}, 'rotor', _ROTOR_FIELDS)
    timing = c.fields(raw.get('timing') or {}, 'timing', _TIMING_FIELDS)
    servos = _parse_servos(c, raw.get('servos'))
    imu, gnss, alt = _parse_sensors(c, raw.get('sensors'))
    has_sensors = not (imu is None and gnss is None and alt is None)
    est_raw = raw.get('estimator')
    if has_sensors and est_raw is None:
        raise c.err('estimator', 'required when sensors are given (write `estimator: {}` for '
                                 'the defaults)')
    if not has_sensors and est_raw is not None:
        raise c.err('estimator', 'given without sensors: with no sensors the controllers see '
                                 'the truth; add sensors or remove the estimator section')
    estimator = _parse_estimator(c, est_raw) if has_sensors else None

    return Profile(name=name, description=desc.strip(), source_path=file,
                   flapping_time_constant_s=rotor['flapping_time_constant_s'],
                   command_delay_s=timing['command_delay_s'], servos=servos,
                   imu=imu, gnss=gnss, altimeter=alt, estimator=estimator)


# --------------------------------------------------------------------------------------
# public API
# --------------------------------------------------------------------------------------

def profile_dirs() -> List[Path]:
    """Directories holding the named profiles, in search order (those that exist).

    The source checkout's ``heli_sim_pkg/config`` first, then the installed
    ``share/heli_sim_pkg/config`` through ``ament_index_python`` (if importable).
    """
    dirs = []
    src = Path(__file__).resolve().parent.parent.parent / 'config'
    if src.is_dir():
        dirs.append(src)
    try:
        from ament_index_python.packages import get_package_share_directory
        share = Path(get_package_share_directory('heli_sim_pkg')) / 'config'
        if share.is_dir() and share.resolve() not in [d.resolve() for d in dirs]:
            dirs.append(share)
    except Exception:  # ImportError, PackageNotFoundError: the source dir only
        pass
    return dirs


def _named_files() -> dict:
    found = {}
    for d in profile_dirs():
        for path in sorted(d.glob('profile_*.yaml')):
            found.setdefault(path.stem[len('profile_'):], path)
    return found


def _resolve(name_or_path: Union[str, Path]) -> Path:
    s = str(name_or_path)
    p = Path(s)
    if isinstance(name_or_path, Path) or p.suffix in ('.yaml', '.yml') or '/' in s:
        return p
    named = _named_files()
    if s in named:
        return named[s]
    raise ProfileError(s, '', f'no profile named {s!r} (named profiles: '
                              f'{", ".join(sorted(named)) or "none found"}; '
                              'a path must end in .yaml)')


def load_profile(name_or_path: Union[str, Path]) -> Profile:
    """Load and validate a profile.

    Parameters
    ----------
    name_or_path : str or Path
        A name (``realistic`` -> ``config/profile_realistic.yaml``, source checkout first, then
        the installed share directory) or a file path (ends in .yaml/.yml or contains a '/').

    Returns
    -------
    Profile

    Raises
    ------
    ProfileError
        (a ValueError) ``<file>: <field path>: <reason>``: unknown name, missing, binary,
        over-large (> :data:`MAX_PROFILE_BYTES`) or non-YAML file, duplicate key, unknown field
        (with a hint, naming the expected field when only the unit differs), non-finite or
        out-of-bound value, sensors without an estimator, a GNSS/altimeter without an IMU.
    """
    return _PROFILES.get(_resolve(name_or_path), _load_file)


# loaded profiles, kept while their file is unchanged (a campaign's runs share a few files)
_PROFILES = FileMemo()


def _load_file(path: Path) -> Profile:
    file = str(path)
    try:
        size = path.stat().st_size
    except OSError as exc:
        raise ProfileError(file, '', f'cannot read profile file ({exc.strerror or exc})') from None
    if not path.is_file():
        raise ProfileError(file, '', 'not a regular file')
    if size > MAX_PROFILE_BYTES:
        raise ProfileError(file, '', f'{size} bytes is larger than a profile can be '
                                     f'({MAX_PROFILE_BYTES} bytes); not a profile file?')
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise ProfileError(file, '', f'cannot read profile file ({exc.strerror or exc})') from None
    if b'\x00' in data:
        raise ProfileError(file, '', 'binary file (NUL bytes): a profile is YAML text')
    try:
        text = data.decode('utf-8')
    except UnicodeDecodeError as exc:
        raise ProfileError(file, '', f'not UTF-8 text ({exc.reason} at byte {exc.start}): a '
                                     'profile is YAML text') from None
    try:
        raw = yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 (safe loader subclass)
    except yaml.YAMLError as exc:
        raise ProfileError(file, '', f'YAML error: {exc}') from None
    return _parse(raw, file, path.stem)


def profile_from_dict(raw: Mapping, source: str = '<dict>') -> Profile:
    """Validate a mapping in the profile-file schema (e.g. ``Profile.to_dict()``).

    Parameters
    ----------
    raw : Mapping
    source : str
        Used as ``source_path`` and in error messages.

    Raises
    ------
    ProfileError
        As :func:`load_profile`.
    """
    return _parse(raw, str(source), None)


def list_profiles() -> List[Tuple[str, str]]:
    """(name, description) of every named profile, sorted by name.

    Files that do not load are listed with the description ``INVALID: <error>``.
    """
    out = []
    for name, path in sorted(_named_files().items()):
        try:
            out.append((name, load_profile(path).description))
        except ProfileError as exc:
            out.append((name, f'INVALID: {exc}'))
    return out
