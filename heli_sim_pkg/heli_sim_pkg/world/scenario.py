"""Scenario files: one YAML file per experiment, validated before any node starts.

Pure core: PyYAML, numpy (through the disturbance and trajectory modules) and the standard
library; no rclpy. ``ament_index_python`` is used only if importable, to find the installed
scenario directory.

The schema (every field, unit and default) is in docs/scenarios.md. In short::

    name: paper_attitude_gust          # must equal the file's stem
    description: one line
    duration_s: 10.0
    mode: attitude                     # or: trajectory
    trajectory: {type: attitude_step, target_deg: [5, 5, 5]}
    disturbances:
      - {type: pulse, start_s: 5.0, width_s: 1.0, moment_nm: 10.0, axes: [x, y, z]}
    initial_state: {position_ned: [0, 0, -10], yaw_deg: 0}
    gains: table5
    plant: {flapping_time_constant_s: 0.0}
    rates: {physics_rate_hz: 1000}
    seed: 0
    windows: {disturbance: [5.0, 8.0]}   # plus 'evaluation', default [0, duration_s]

Any error raises :class:`ScenarioError` whose message is ``<file>: <field path>: <reason>``.
"""

from __future__ import annotations

import difflib
import math
import re
import types
from dataclasses import dataclass
from pathlib import Path
from typing import Any, List, Mapping, Optional, Tuple, Union

import yaml

from trajectory_pkg.trajectories import (TrajectorySpecError, make_trajectory,
                                         normalize_trajectory_spec)

from heli_sim_pkg.aircraft.payload import load_scale, payload_scale, scale_payload_events
from heli_sim_pkg.aircraft.profile import ProfileError, load_profile
from heli_sim_pkg.common.errors import ValidationError
from heli_sim_pkg.world.disturbances import (DisturbanceSchedule, DisturbanceSpecError, make_event,
                                             normalize_event_spec, scale_load_events)

__all__ = ['Scenario', 'InitialState', 'PlantOverrides', 'Ground', 'Rates', 'ScenarioError',
           'load_scenario', 'scenario_from_dict', 'list_scenarios', 'scenario_dir',
           'known_gain_sets', 'MODES']



def known_gain_sets():
    """Gain-set names a scenario may name: the shipped built-in sets, those with an ``smc``
    file and a ``feso_smc`` file, ``config/gains_<name>_{smc,feso_smc}.yaml`` (e.g. table5,
    table6, tuned6), or an ``smc`` file and a file of another observer type (issue 22 C:
    ``tracklag6r`` has smc, smc_bl, feso_smc_gyro, feso_smc_ro and pid); and every set a
    registered plugin type has a file of, ``gains_<name>_<type>.yaml`` in the type's
    ``gain_dirs`` or in feso_smc_controller_pkg's config/ (issue 25: ``hand`` of ``pid``,
    ``default`` of the example plugin; docs/plugins.md). A type without a file of the set is
    refused by ``loops.gain_file`` when the run starts, naming the files it looked for (a
    plugin type falls back to its ``default_gains``)."""
    import glob
    import os

    from feso_smc_controller_pkg.loops import _config_dirs, gain_file
    from feso_smc_controller_pkg.plugins.registry import get, plugin_names

    names = set()
    try:
        here = os.path.dirname(gain_file('table5', 'smc'))
    except ValueError:
        return ()
    for path in glob.glob(os.path.join(here, 'gains_*_smc.yaml')):
        name = os.path.basename(path)[len('gains_'):-len('_smc.yaml')]
        if name.endswith('_feso'):
            continue
        if any(os.path.exists(os.path.join(here, f'gains_{name}_{t}.yaml'))
               for t in ('feso_smc', 'feso_smc_ro', 'feso_smc_gyro', 'eso_smc')):
            names.add(name)
    for ctype in plugin_names():
        dirs = tuple(get(ctype).gain_dirs or ()) + tuple(_config_dirs())
        tail = f'_{ctype}.yaml'
        for d in dirs:
            for path in glob.glob(os.path.join(glob.escape(str(d)), f'gains_*{tail}')):
                name = os.path.basename(path)[len('gains_'):-len(tail)]
                if name:
                    names.add(name)
    return tuple(sorted(names))
"""Gain-set names a scenario may ask for (paper Table 5: attitude tests; Table 6: cascade)."""

MODES = ('trajectory', 'attitude')
"""``trajectory``: full cascade; ``attitude``: attitude loop only, reference an attitude_step."""

_TOP_FIELDS = ('name', 'description', 'duration_s', 'mode', 'trajectory', 'disturbances',
               'initial_state', 'gains', 'plant', 'rates', 'seed', 'windows', 'ground')
_REQUIRED_TOP = ('name', 'description', 'duration_s', 'mode', 'trajectory', 'gains')
_INITIAL_FIELDS = ('position_ned', 'yaw_deg')
_PLANT_FIELDS = ('flapping_time_constant_s', 'aircraft', 'profile')
_GROUND_FIELDS = ('height_m', 'enabled')
_RATE_FIELDS = ('state_rate_hz', 'attitude_rate_hz', 'position_rate_hz', 'physics_rate_hz')
_NAME_RE = re.compile(r'^[a-z0-9][a-z0-9_]*$')


class ScenarioError(ValidationError):
    """A scenario file is invalid (``file``, ``field``, ``reason``: :class:`ValidationError`;
    ``file`` is the file or name being loaded, ``field`` e.g. ``disturbances[1].width_s``)."""


@dataclass(frozen=True)
class InitialState:
    """Start state: hover trim at ``position_ned`` (m, NED) with yaw ``yaw_deg`` (deg)."""

    position_ned: Tuple[float, float, float]
    yaw_deg: float

    @property
    def yaw_rad(self) -> float:
        """Initial yaw in rad."""
        return math.radians(self.yaw_deg)


@dataclass(frozen=True)
class PlantOverrides:
    """Optional plant overrides; None keeps the plant's default.

    ``aircraft`` is an absolute path (a relative path in the file is resolved against the
    scenario file's directory, and must exist). ``profile`` is the aircraft profile
    (docs/aircraft.md): a shipped name (``ideal``, ``realistic``) or an absolute path; it was
    loaded and validated with the scenario. The flapping lag's precedence: the aircraft file <
    the profile's ``rotor.flapping_time_constant_s`` < this ``flapping_time_constant_s``.
    """

    flapping_time_constant_s: Optional[float] = None
    aircraft: Optional[str] = None
    profile: str = 'ideal'


@dataclass(frozen=True)
class Ground:
    """The ground plane: ``height_m`` above the world's z = 0 (NED down = -height_m); a run whose
    skids touch it ends as ``crashed`` (docs/plant.md, "The ground"). ``enabled`` False: no
    ground (the run may fly through z = 0, as before issue 26)."""

    height_m: float = 0.0
    enabled: bool = True

    @property
    def height_or_none(self):
        """The height for :class:`~heli_sim_pkg.sim.simulator.Simulator` (None: no ground)."""
        return float(self.height_m) if self.enabled else None


@dataclass(frozen=True)
class Rates:
    """Optional loop rates (Hz); None keeps the node's default."""

    state_rate_hz: Optional[float] = None
    attitude_rate_hz: Optional[float] = None
    position_rate_hz: Optional[float] = None
    physics_rate_hz: Optional[float] = None


@dataclass(frozen=True)
class Scenario:
    """A validated scenario (immutable: mappings are read-only, lists are tuples).

    Attributes
    ----------
    name, description : str
    duration_s : float
    mode : str
        ``trajectory`` or ``attitude``.
    trajectory : Mapping
        The normalised trajectory spec (all defaults filled; angles in ``_deg`` fields).
    disturbances : tuple of Mapping
        Normalised event specs (all defaults filled), as flown: payload events scaled to the
        aircraft when its file has a ``payload`` rule, pulse forces and moments when it has a
        ``disturbance_loads`` rule (heli_sim_pkg.aircraft.payload).
    disturbances_as_written : tuple of Mapping or None
        The same before that scaling (what ``to_dict`` writes); None: equal to ``disturbances``.
    initial_state : InitialState
    gains : str
        Gain-set name (``table5``, ``tuned6``, ...; the controller type is chosen at run time)
        or the absolute path of one gain file (for the one controller type it was written for,
        e.g. by ``scripts/tune.sh``).
    plant : PlantOverrides
    rates : Rates
    seed : int
    windows : Mapping[str, tuple(float, float)]
        Named evaluation windows [start_s, end_s) including ``evaluation``.
    source_path : str
        The file it was loaded from.
    ground : Ground
        The ground plane (default: z = 0, enabled).
    """

    name: str
    description: str
    duration_s: float
    mode: str
    trajectory: Mapping[str, Any]
    disturbances: Tuple[Mapping[str, Any], ...]
    initial_state: InitialState
    gains: str
    plant: PlantOverrides
    rates: Rates
    seed: int
    windows: Mapping[str, Tuple[float, float]]
    source_path: str
    ground: Ground = Ground()
    disturbances_as_written: Optional[Tuple[Mapping[str, Any], ...]] = None

    def make_trajectory(self):
        """Build the reference object (``sample`` or, in attitude mode, ``sample_attitude``)."""
        return make_trajectory(_thaw(self.trajectory), self.initial_state.position_ned,
                               self.initial_state.yaw_deg)

    def make_disturbance_schedule(self) -> DisturbanceSchedule:
        """Build the :class:`DisturbanceSchedule` (seeded, horizon = duration_s)."""
        events = [make_event(_thaw(ev), i) for i, ev in enumerate(self.disturbances)]
        return DisturbanceSchedule(events, seed=self.seed, horizon_s=self.duration_s)

    def flown_disturbances(self) -> list:
        """The event specs as flown (plain dicts): ``disturbances``, i.e. with the payload events
        and pulse loads scaled to the aircraft (``plant.aircraft``'s payload and
        disturbance_loads rules, aircraft/payload.py)."""
        return [_thaw(d) for d in self.disturbances]

    def to_dict(self) -> dict:
        """Plain, JSON-serialisable dict of the resolved scenario. Its ``disturbances`` are the
        events as written (``disturbances_as_written``: payload masses and pulse loads for the
        reference airframe), so that ``scenario_from_dict(to_dict())`` scales them once, as the file was;
        :meth:`flown_disturbances` gives what flies."""
        return {
            'name': self.name, 'description': self.description, 'duration_s': self.duration_s,
            'mode': self.mode, 'trajectory': _thaw(self.trajectory),
            'disturbances': [_thaw(d) for d in (self.disturbances if self.disturbances_as_written
                                                is None else self.disturbances_as_written)],
            'initial_state': {'position_ned': list(self.initial_state.position_ned),
                              'yaw_deg': self.initial_state.yaw_deg},
            'gains': self.gains,
            'plant': {k: getattr(self.plant, k) for k in _PLANT_FIELDS},
            'rates': {k: getattr(self.rates, k) for k in _RATE_FIELDS},
            'seed': self.seed,
            'windows': {k: list(v) for k, v in self.windows.items()},
            'ground': {'height_m': self.ground.height_m, 'enabled': self.ground.enabled},
            'source_path': self.source_path,
        }


# --------------------------------------------------------------------------------------
# helpers
# --------------------------------------------------------------------------------------

def _freeze(obj):
    if isinstance(obj, Mapping):
        return types.MappingProxyType({k: _freeze(v) for k, v in obj.items()})
    if isinstance(obj, (list, tuple)):
        return tuple(_freeze(v) for v in obj)
    return obj


def _thaw(obj):
    if isinstance(obj, Mapping):
        return {k: _thaw(v) for k, v in obj.items()}
    if isinstance(obj, tuple):
        return [_thaw(v) for v in obj]
    return obj


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that refuses duplicate keys (a silent override is a classic YAML trap)."""


def _construct_mapping(loader, node, deep=False):
    seen = set()
    for key_node, _ in node.value:
        key = loader.construct_object(key_node, deep=deep)
        if key in seen:
            raise yaml.constructor.ConstructorError(
                None, None, f'duplicate key {key!r}', key_node.start_mark)
        seen.add(key)
    return yaml.SafeLoader.construct_mapping(loader, node, deep)


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def _is_num(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(float(v))


def _hint(key: str, allowed) -> str:
    close = difflib.get_close_matches(str(key), list(allowed), n=1, cutoff=0.6)
    extra = f'; did you mean {close[0]!r}?' if close else ''
    if str(key).endswith('_rad'):
        extra += ' (angles in scenario files are in degrees: use a *_deg field)'
    return f'unknown field (allowed: {", ".join(allowed)}){extra}'


class _Ctx:
    def __init__(self, file: str):
        self.file = file

    def err(self, field: str, reason: str) -> ScenarioError:
        return ScenarioError(self.file, field, reason)

    def mapping(self, obj, field: str, allowed) -> Mapping:
        if not isinstance(obj, Mapping):
            raise self.err(field, f'expected a mapping, got {obj!r}')
        for key in obj:
            if key not in allowed:
                raise self.err(f'{field}.{key}' if field else str(key), _hint(key, allowed))
        return obj

    def number(self, v, field: str, minimum=None, strict=False) -> float:
        if not _is_num(v):
            raise self.err(field, f'expected a finite number (SI unit as in the field name), got {v!r}')
        v = float(v)
        if minimum is not None and (v <= minimum if strict else v < minimum):
            raise self.err(field, f'must be {">" if strict else ">="} {minimum}, got {v!r}')
        return v


# --------------------------------------------------------------------------------------
# public API
# --------------------------------------------------------------------------------------

def scenario_dir() -> Path:
    """Directory of the named scenarios.

    A source checkout's ``heli_sim_pkg/scenarios`` (next to the package directory) if it
    exists, else the colcon install's ``share/heli_sim_pkg/scenarios`` found through
    ``ament_index_python`` (if importable).

    Raises
    ------
    FileNotFoundError
        If neither exists.
    """
    src = Path(__file__).resolve().parents[2] / 'scenarios'
    if src.is_dir():
        return src
    try:
        from ament_index_python.packages import get_package_share_directory
        share = Path(get_package_share_directory('heli_sim_pkg')) / 'scenarios'
        if share.is_dir():
            return share
    except Exception:  # ImportError, PackageNotFoundError: fall through to the error
        pass
    raise FileNotFoundError(f'no scenario directory: neither {src} exists nor an installed '
                            'share/heli_sim_pkg/scenarios (via ament_index_python)')


def _resolve(name_or_path: Union[str, Path]) -> Path:
    s = str(name_or_path)
    p = Path(s)
    if p.suffix in ('.yaml', '.yml') or p.is_file() or '/' in s:
        return p
    return scenario_dir() / f'{s}.yaml'


def list_scenarios() -> List[Tuple[str, str]]:
    """(name, description) of every named scenario, sorted by name.

    Files that do not load are listed with the description ``INVALID: <error>``.
    """
    out = []
    for path in sorted(scenario_dir().glob('*.yaml')):
        try:
            sc = load_scenario(path)
            out.append((sc.name, sc.description))
        except ScenarioError as exc:
            out.append((path.stem, f'INVALID: {exc}'))
    return out


#: Longest run a scenario may ask for, s: the nodes' own bound (one day of sim time, 17 M states
#: at 200 Hz); beyond it a value is a unit mistake, and the nodes would refuse it anyway.
MAX_DURATION_S = 86400.0
#: Largest scenario file read, bytes: the shipped ones are ~1-3 kB; a bigger file is not a
#: scenario (a log or binary given by mistake) and is refused before it is parsed.
MAX_SCENARIO_BYTES = 1 << 20
#: The nodes' seed range (a ROS integer parameter, 0..2^31-1).
MAX_SEED = 2**31 - 1


def _read_text(path: Path, file: str) -> str:
    """The file's text, refused quickly when it is too big, binary or not UTF-8."""
    size = path.stat().st_size
    if size > MAX_SCENARIO_BYTES:
        raise ScenarioError(file, '', f'{size} bytes: larger than {MAX_SCENARIO_BYTES} bytes, not a '
                            'scenario file')
    data = path.read_bytes()
    if b'\0' in data:
        raise ScenarioError(file, '', 'binary file (NUL bytes): not a scenario YAML')
    try:
        return data.decode('utf-8')
    except UnicodeDecodeError as exc:
        raise ScenarioError(file, '', f'not UTF-8 text ({exc.reason} at byte {exc.start})') from None


def load_scenario(name_or_path: Union[str, Path]) -> Scenario:
    """Load and validate a scenario.

    Parameters
    ----------
    name_or_path : str or Path
        A name (``paper_figure8`` -> ``scenario_dir()/paper_figure8.yaml``) or a file path.

    Returns
    -------
    Scenario

    Raises
    ------
    ScenarioError
        (a ValueError) ``<file>: <field path>: <reason>`` for any problem: missing file, YAML
        syntax, unknown field, wrong type, negative duration/width, bad window, contradicting
        events, events after the end, unknown trajectory/event type.
    """
    path = _resolve(name_or_path)
    file = str(path)
    if not path.is_file():
        raise ScenarioError(file, '', 'no such scenario file' + (
            f' (named scenarios: {", ".join(n for n, _ in _safe_names())})'
            if '/' not in str(name_or_path) else ''))
    text = _read_text(path, file)
    try:
        raw = yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 (safe loader subclass)
    except yaml.YAMLError as exc:
        raise ScenarioError(file, '', f'YAML error: {exc}') from None
    return _parse(raw, file, path, path.parent)


def scenario_from_dict(raw: Mapping, source: str = '<dict>', base_dir=None) -> Scenario:
    """Validate a scenario given as a mapping (as :meth:`Scenario.to_dict` returns it).

    The same rules as :func:`load_scenario`, except that the name need not match a file name.
    Relative paths (``plant.aircraft``, ``plant.profile``, ``gains``) are resolved against
    ``base_dir`` (default: the current directory). Used by campaigns to build randomised runs.
    A ``source_path`` key (written by ``to_dict``) is ignored.
    """
    if isinstance(raw, Mapping) and 'source_path' in raw:
        raw = {k: v for k, v in raw.items() if k != 'source_path'}
    return _parse(raw, str(source), None, Path(base_dir) if base_dir is not None else Path.cwd())


def _safe_names():
    try:
        return [(p.stem, '') for p in sorted(scenario_dir().glob('*.yaml'))]
    except FileNotFoundError:
        return []


def _resolve_file(value, base_dir: Path) -> Path:
    p = Path(value)
    return p if p.is_absolute() else (base_dir / p).resolve()


def _parse(raw: Any, file: str, path: Optional[Path], base_dir: Path) -> Scenario:
    # imported here: heli_sim_pkg.plant pulls in numba, which the nodes that only read a
    # scenario's sections need not load
    from heli_sim_pkg.plant.params import aircraft_file, aircraft_names, load_params
    c = _Ctx(file)
    if not isinstance(raw, Mapping):
        raise c.err('', f'the file must hold a mapping of fields, got {type(raw).__name__}')
    c.mapping(raw, '', _TOP_FIELDS)
    for key in _REQUIRED_TOP:
        if key not in raw or raw[key] is None:
            raise c.err(key, 'required field is missing')

    name = raw['name']
    if not isinstance(name, str) or not _NAME_RE.match(name):
        raise c.err('name', f'expected a lower-case identifier (a-z, 0-9, _), got {name!r}')
    if path is not None and name != path.stem:
        raise c.err('name', f'{name!r} must equal the file name without .yaml ({path.stem!r})')
    desc = raw['description']
    if not isinstance(desc, str) or not desc.strip() or '\n' in desc.strip():
        raise c.err('description', f'expected a non-empty one-line string, got {desc!r}')
    duration = c.number(raw['duration_s'], 'duration_s', 0.0, strict=True)
    if duration > MAX_DURATION_S:
        raise c.err('duration_s', f'{duration!r} s is longer than {MAX_DURATION_S:g} s (one day of '
                    'sim time; the nodes refuse more): a unit mistake?')
    mode = raw['mode']
    if mode not in MODES:
        raise c.err('mode', f'expected one of {", ".join(MODES)}, got {mode!r}')
    gains = raw['gains']
    available = known_gain_sets()
    if isinstance(gains, str) and (gains.endswith(('.yaml', '.yml')) or '/' in gains):
        gp = _resolve_file(gains, base_dir)
        if not gp.is_file():
            raise c.err('gains', f'gain file not found: {gp}')
        gains = str(gp)
    elif gains not in available:
        raise c.err('gains', f'expected a gain-set name from {", ".join(available)} or the path '
                             f'of a gain file, got {gains!r}')
    seed = raw.get('seed', 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0 or seed > MAX_SEED:
        raise c.err('seed', f'expected an integer in [0, {MAX_SEED}], got {seed!r}')

    # initial_state
    ini = c.mapping(raw.get('initial_state') or {}, 'initial_state', _INITIAL_FIELDS)
    pos = ini.get('position_ned', [0.0, 0.0, -10.0])
    if not isinstance(pos, (list, tuple)) or len(pos) != 3 or not all(_is_num(v) for v in pos):
        raise c.err('initial_state.position_ned', f'expected 3 finite numbers (m, NED), got {pos!r}')
    pos = tuple(float(v) for v in pos)
    yaw_deg = c.number(ini.get('yaw_deg', 0.0), 'initial_state.yaw_deg')
    initial = InitialState(pos, yaw_deg)

    # trajectory
    traj_raw = raw['trajectory']
    if not isinstance(traj_raw, Mapping):
        raise c.err('trajectory', f'expected a mapping with a type, got {traj_raw!r}')
    try:
        traj = normalize_trajectory_spec(traj_raw, pos, yaw_deg)
    except TrajectorySpecError as exc:
        raise c.err(f'trajectory.{exc.field}' if exc.field else 'trajectory', exc.reason) from None
    if mode == 'attitude' and traj['type'] != 'attitude_step':
        raise c.err('trajectory.type', f"mode 'attitude' needs an attitude_step reference, "
                                       f"got {traj['type']!r}")
    if mode == 'trajectory' and traj['type'] == 'attitude_step':
        raise c.err('trajectory.type', "attitude_step is only valid with mode 'attitude'")
    for key, tkey in (('steps', 't_s'), ('waypoints', 't_s')):
        for i, item in enumerate(traj.get(key, ())):
            if item[tkey] > duration:
                raise c.err(f'trajectory.{key}[{i}].{tkey}', f'{item[tkey]} s is after the end of '
                                                            f'the run ({duration} s)')
    if traj['type'] == 'attitude_step' and traj['step_time_s'] >= duration:
        raise c.err('trajectory.step_time_s', f'{traj["step_time_s"]} s is not before the end of '
                                              f'the run ({duration} s)')

    # disturbances
    dist_raw = raw.get('disturbances') or []
    if not isinstance(dist_raw, list):
        raise c.err('disturbances', f'expected a list of events, got {dist_raw!r}')
    events_spec = []
    try:
        for i, ev in enumerate(dist_raw):
            events_spec.append(normalize_event_spec(ev, i))
        for i, ev in enumerate(events_spec):
            end = ev.get('end_s')
            if end is not None and end > duration:
                raise DisturbanceSpecError('end_s', f'{end} s is after the end of the run '
                                           f'({duration} s)', i)
        DisturbanceSchedule([make_event(ev, i) for i, ev in enumerate(events_spec)],
                            seed=seed, horizon_s=duration)
    except DisturbanceSpecError as exc:
        raise c.err(exc.path, exc.reason) from None

    # plant
    pl = c.mapping(raw.get('plant') or {}, 'plant', _PLANT_FIELDS)
    tau = pl.get('flapping_time_constant_s')
    if tau is not None:
        tau = c.number(tau, 'plant.flapping_time_constant_s', 0.0)
    aircraft = pl.get('aircraft')
    if aircraft is not None:
        if not isinstance(aircraft, str) or not aircraft:
            raise c.err('plant.aircraft', f'expected an aircraft name ({", ".join(aircraft_names())}) '
                                          f'or the path of an aircraft YAML, got {aircraft!r}')
        if aircraft.endswith(('.yaml', '.yml')) or '/' in aircraft:
            ap = _resolve_file(aircraft, base_dir)
            if not ap.is_file():
                raise c.err('plant.aircraft', f'file not found: {ap}')
        else:
            if aircraft not in aircraft_names():
                raise c.err('plant.aircraft', f'unknown aircraft {aircraft!r}: expected one of '
                                              f'{", ".join(aircraft_names())} or the path of an '
                                              'aircraft YAML')
            ap = Path(aircraft_file(aircraft))
        aircraft = str(ap)
        try:
            load_params(aircraft)
        except ValueError as exc:
            raise c.err('plant.aircraft', str(exc)) from None
    profile = pl.get('profile', 'ideal')
    if profile is None:
        profile = 'ideal'
    if not isinstance(profile, str) or not profile:
        raise c.err('plant.profile', f'expected a profile name (ideal, realistic) or the path of a '
                                     f'profile YAML, got {profile!r}')
    if profile.endswith(('.yaml', '.yml')) or '/' in profile:
        profile = str(_resolve_file(profile, base_dir))
    try:
        load_profile(profile)
    except ProfileError as exc:
        raise c.err('plant.profile', str(exc)) from None
    plant = PlantOverrides(tau, aircraft, profile)
    # payload events and pulse loads written for a reference airframe, scaled to this one (the
    # aircraft file's payload and disturbance_loads rules, aircraft/payload.py): once, here
    try:
        pscale = payload_scale(aircraft)
        lscale = load_scale(aircraft)
    except ValueError as exc:
        raise c.err('plant.aircraft', str(exc)) from None
    flown_events = scale_payload_events(events_spec, pscale)
    if lscale is not None and not lscale.is_identity:
        flown_events = scale_load_events(flown_events, lscale.mass, lscale.inertia)
    scaled = any(r is not None and not r.is_identity for r in (pscale, lscale))

    # ground
    gr = c.mapping(raw.get('ground') or {}, 'ground', _GROUND_FIELDS)
    g_height = c.number(gr.get('height_m', 0.0), 'ground.height_m')
    g_enabled = gr.get('enabled', True)
    if not isinstance(g_enabled, bool):
        raise c.err('ground.enabled', f'expected true or false, got {g_enabled!r}')
    ground = Ground(g_height, g_enabled)
    if g_enabled:
        skid = load_params(aircraft).skid_height_m     # None: the default aircraft
        clearance = -g_height - pos[2] - skid
        if not clearance > 0.0:
            raise c.err('initial_state.position_ned',
                        f'{list(pos)}: the skids ({skid} m below the CG) would start '
                        f'{-clearance:.3f} m below the ground at ground.height_m = {g_height} m '
                        '(NED: down is positive; start above the ground, or set ground.enabled: '
                        'false)')

    # rates
    rt = c.mapping(raw.get('rates') or {}, 'rates', _RATE_FIELDS)
    rates = Rates(**{k: (None if rt.get(k) is None else c.number(rt[k], f'rates.{k}', 0.0, True))
                     for k in _RATE_FIELDS})
    if rates.physics_rate_hz is not None:
        for k in ('state_rate_hz', 'attitude_rate_hz', 'position_rate_hz'):
            v = getattr(rates, k)
            if v is not None and v > rates.physics_rate_hz:
                raise c.err(f'rates.{k}', f'{v} Hz is faster than physics_rate_hz='
                                          f'{rates.physics_rate_hz} Hz')

    # windows
    win_raw = raw.get('windows') or {}
    if not isinstance(win_raw, Mapping):
        raise c.err('windows', f'expected a mapping name: [start_s, end_s], got {win_raw!r}')
    windows = {}
    for wname, span in win_raw.items():
        field = f'windows.{wname}'
        if not isinstance(wname, str) or not _NAME_RE.match(wname):
            raise c.err(field, 'window names must be lower-case identifiers')
        if not isinstance(span, (list, tuple)) or len(span) != 2:
            raise c.err(field, f'expected [start_s, end_s], got {span!r}')
        vals = []
        for j, v in enumerate(span):
            if v == 'end':
                v = duration
            vals.append(c.number(v, f'{field}[{j}]'))
        s, e = vals
        if s < 0.0 or e > duration:
            raise c.err(field, f'[{s}, {e}] lies outside the run [0, {duration}]')
        if s >= e:
            raise c.err(field, f'start {s} must be < end {e}')
        windows[wname] = (s, e)
    windows.setdefault('evaluation', (0.0, duration))

    return Scenario(name=name, description=desc.strip(), duration_s=duration, mode=mode,
                    trajectory=_freeze(traj), disturbances=tuple(_freeze(e) for e in flown_events),
                    disturbances_as_written=(tuple(_freeze(e) for e in events_spec) if scaled
                                             else None),
                    initial_state=initial, gains=gains, plant=plant, rates=rates, seed=seed,
                    windows=types.MappingProxyType(windows), source_path=file, ground=ground)
