"""Campaign specs: base scenarios x controllers x gain sets x profiles x N seeds, randomised.

Pure core (PyYAML, numpy, the scenario loader); no rclpy, no Dask. A spec is validated and
expanded into its full list of runs *before* any run starts: every drawn scenario is built and
validated with :func:`heli_sim_pkg.world.scenario.scenario_from_dict`, so a bad spec (unknown field,
empty range, unknown controller, a target field a scenario lacks, a draw that makes an invalid
scenario) is refused with ``<file>: <field>: <reason>`` and nothing runs.

Schema (docs/campaigns.md)::

    name: smoke
    description: one line
    seed: 0                      # master seed of every draw
    replicates: 2                # N seeds per (scenario, controller, gains, profile) cell
    duration_s: 3.0              # optional cap of every run (the scenario's length otherwise)
    window: evaluation           # the window of the metric columns (per scenario too)
    controllers: [smc, feso_smc]
    gains: [scenario]            # 'scenario' = each scenario's own; a shipped set; or
                                 # {name: opt, file: 'dir/gains_{controller}_{profile}.yaml'}
    profiles: [ideal]            # 'scenario' = each scenario's plant.profile; names or paths
    reference_controller: smc    # paired comparisons are against it (default: the first)
    worst_runs: 3                # per family and controller, written as scenario files
    scenarios:
      - short_gust_test
      - {scenario: tuned_attitude_gust, family: gust, duration_s: 4.0, window: disturbance,
         randomize: [...]}       # applied to this scenario only
    randomize:                   # applied to every scenario
      - {name: flap_lag_s, target: plant.flapping_time_constant_s,
         distribution: loguniform, low: 0.005, high: 0.05}

Draws are a pure function of (seed, scenario label, replicate, parameter name): every
controller, gain set and profile of a cell flies the same drawn scenario (paired comparison),
and adding a parameter or a controller does not change the other draws.
"""

from __future__ import annotations

import copy
import difflib
import hashlib
import json
import math
import re
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Tuple

import numpy as np
import yaml

from ..common.errors import ValidationError

__all__ = ['SpecError', 'CampaignSpec', 'Run', 'Randomization', 'load_spec', 'spec_from_dict',
           'list_specs', 'spec_dir', 'DISTRIBUTIONS', 'apply_target', 'resolve_target']

DISTRIBUTIONS = ('uniform', 'loguniform', 'normal', 'integer', 'choice')
"""``uniform(low, high)``, ``loguniform(low, high)`` (log-uniform, low > 0), ``normal(mean,
sigma[, low, high])`` (clipped), ``integer(low, high)`` (inclusive), ``choice(values[,
weights])``. ``low``/``high``/``mean`` may be lists (one draw per component, e.g. a wind
vector)."""
OPS = ('set', 'scale', 'add')
_TOP = ('name', 'description', 'seed', 'replicates', 'duration_s', 'window', 'controllers', 'gains',
        'profiles', 'scenarios', 'randomize', 'reference_controller', 'worst_runs')
_REQUIRED = ('name', 'description', 'controllers', 'scenarios')
_SCEN_FIELDS = ('scenario', 'family', 'duration_s', 'randomize', 'label', 'window')
_RAND_FIELDS = ('name', 'target', 'distribution', 'low', 'high', 'mean', 'sigma', 'values',
                'weights', 'op')
_GAIN_FIELDS = ('name', 'file', 'files')
_NAME_RE = re.compile(r'^[a-z0-9][a-z0-9_]*$')
_TARGET_RE = re.compile(r'^[A-Za-z_][A-Za-z0-9_]*$|^\[(\d+|type=[a-z0-9_]+)\]$')


class SpecError(ValidationError):
    """A campaign (or training-set) spec is invalid: ``<file>: <field>: <reason>``
    (:class:`ValidationError`)."""


@dataclass(frozen=True)
class Randomization:
    """One randomised parameter: a distribution drawn into a scenario field."""

    name: str
    target: Any                  # a field path, or a tuple of them (the same draw into each)
    distribution: str
    op: str = 'set'
    low: Any = None
    high: Any = None
    mean: Any = None
    sigma: Any = None
    values: Any = None
    weights: Any = None

    @property
    def targets(self) -> Tuple[str, ...]:
        """The field paths this parameter is set into (one draw, every field)."""
        return self.target if isinstance(self.target, tuple) else (self.target,)

    def draw(self, rng: np.random.Generator):
        """One draw (float, int, list of float, or one of ``values``)."""
        d = self.distribution
        if d == 'choice':
            p = None if self.weights is None else np.asarray(self.weights, float) / np.sum(self.weights)
            return copy.deepcopy(self.values[int(rng.choice(len(self.values), p=p))])
        if d == 'integer':
            return int(rng.integers(int(self.low), int(self.high) + 1))
        if d == 'uniform':
            v = rng.uniform(np.asarray(self.low, float), np.asarray(self.high, float))
        elif d == 'loguniform':
            v = np.exp(rng.uniform(np.log(np.asarray(self.low, float)),
                                   np.log(np.asarray(self.high, float))))
        else:  # normal, clipped to [low, high] when given
            v = rng.normal(np.asarray(self.mean, float), np.asarray(self.sigma, float))
            if self.low is not None or self.high is not None:
                v = np.clip(v, -np.inf if self.low is None else np.asarray(self.low, float),
                            np.inf if self.high is None else np.asarray(self.high, float))
        return [float(x) for x in v] if np.ndim(v) else float(v)


@dataclass(frozen=True)
class Run:
    """One run of a campaign: a pure function of these fields gives its row.

    Attributes
    ----------
    index : int
        Position in the expansion (the table is sorted by it).
    run_id : str
        ``family/label/controller/gains/profile/rNNN``: the row's key (resume skips it).
    run_hash : str
        sha1 of everything that defines the run (a resumed table must match it).
    family, label, base_scenario, controller, gains, gains_file, profile : str
    replicate, seed : int
    duration_s : float or None
        None: the scenario is flown whole (a ``duration_s`` cap of the spec is applied by
        :func:`truncate_scenario`, so the scenario file reproduces the run as is); a number only
        for a waypoint trajectory that a cut would change (then the run stops early).
    scenario : dict
        The drawn scenario (``Scenario.to_dict()`` form, validated), its ``seed`` included.
    params : dict
        Column name -> drawn value (``param_<name>``; vectors as ``param_<name>_<i>``).
    base_dir : str
        Directory relative paths in ``scenario`` are resolved against.
    window : str
        The scenario window whose metrics fill the metric columns (all windows are in
        ``metrics_json``).
    gains_text : str
        The gain file's content (a worker on another machine writes it to a temporary file if
        ``gains_file`` is not there with this content; the run's hash uses the content).
    """

    index: int
    run_id: str
    run_hash: str
    family: str
    label: str
    base_scenario: str
    controller: str
    gains: str
    gains_file: str
    profile: str
    replicate: int
    seed: int
    duration_s: Optional[float]
    scenario: dict
    params: dict
    base_dir: str
    gains_text: str = ''
    window: str = 'evaluation'


@dataclass(frozen=True)
class CampaignSpec:
    """A validated campaign spec and its expanded runs."""

    name: str
    description: str
    seed: int
    replicates: int
    controllers: Tuple[str, ...]
    gains: Tuple[str, ...]
    profiles: Tuple[str, ...]
    reference_controller: str
    worst_runs: int
    runs: Tuple[Run, ...]
    param_columns: Tuple[str, ...]
    families: Tuple[str, ...]
    source_path: str
    raw: dict = field(default_factory=dict, compare=False)


# --------------------------------------------------------------------------------------
# shipped specs
# --------------------------------------------------------------------------------------

def spec_dir() -> Path:
    """``heli_sim_pkg/campaigns`` of the source checkout, else the installed share directory."""
    src = Path(__file__).resolve().parent.parent.parent / 'campaigns'
    if src.is_dir():
        return src
    try:
        from ament_index_python.packages import get_package_share_directory
        share = Path(get_package_share_directory('heli_sim_pkg')) / 'campaigns'
        if share.is_dir():
            return share
    except Exception:  # noqa: BLE001 - not installed: the source path only
        pass
    return src


def _resolve_spec(name_or_path) -> Path:
    s = str(name_or_path)
    p = Path(s)
    if p.suffix in ('.yaml', '.yml') or '/' in s or p.is_file():
        return p
    return spec_dir() / f'{s}.yaml'


def list_specs() -> List[Tuple[str, str, int]]:
    """(name, description, number of runs) of every shipped spec; invalid ones say INVALID."""
    out = []
    for path in sorted(spec_dir().glob('*.yaml')):
        try:
            sp = load_spec(path)
            out.append((sp.name, sp.description, len(sp.runs)))
        except (SpecError, ValueError) as exc:
            out.append((path.stem, f'INVALID: {exc}', 0))
    return out


def _read_yaml(path: Path, file: str):
    from heli_sim_pkg.world.scenario import _UniqueKeyLoader   # duplicate keys refused, as scenarios
    if not path.is_file():
        names = ', '.join(p.stem for p in sorted(spec_dir().glob('*.yaml')))
        raise SpecError(file, '', f'no such spec file (shipped specs: {names})')
    try:
        with open(path, encoding='utf-8') as fh:
            return yaml.load(fh, Loader=_UniqueKeyLoader)  # noqa: S506 - a safe loader
    except yaml.YAMLError as exc:
        raise SpecError(file, '', f'YAML error: {exc}') from None


def load_spec(name_or_path, **overrides) -> CampaignSpec:
    """Load, validate and expand a campaign spec (a shipped name or a path).

    ``overrides`` replace top-level fields before validation, e.g. the demo's
    ``load_spec('fair_comparison', replicates=2, gains=[{'name': 'tuned', 'file':
    '/abs/gains_{controller}_{profile}.yaml'}])`` (relative paths stay relative to the spec's
    directory).

    Raises
    ------
    SpecError
        ``<file>: <field>: <reason>`` for any problem, before any run.
    """
    path = _resolve_spec(name_or_path)
    raw = _read_yaml(path, str(path))
    if overrides and isinstance(raw, dict):
        raw = dict(raw, **overrides)
    return spec_from_dict(raw, str(path), base_dir=path.resolve().parent)


# --------------------------------------------------------------------------------------
# validation helpers
# --------------------------------------------------------------------------------------

def _hint(key, allowed):
    close = difflib.get_close_matches(str(key), list(allowed), n=1, cutoff=0.6)
    return (f'unknown field (allowed: {", ".join(allowed)})'
            + (f'; did you mean {close[0]!r}?' if close else ''))


def _mapping(c, obj, fld, allowed):
    if not isinstance(obj, Mapping):
        raise c(fld, f'expected a mapping, got {obj!r}')
    for key in obj:
        if key not in allowed:
            raise c(f'{fld}.{key}' if fld else str(key), _hint(key, allowed))
    return obj


def _isnum(v):
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(float(v))


def _num_or_vec(c, v, fld):
    if _isnum(v):
        return float(v)
    if isinstance(v, (list, tuple)) and v and all(_isnum(x) for x in v):
        return [float(x) for x in v]
    raise c(fld, f'expected a finite number or a list of finite numbers, got {v!r}')


def _controller_types():
    from feso_smc_controller_pkg.core.gains import CONTROLLER_TYPES
    return tuple(CONTROLLER_TYPES)


def parse_randomization(c, item, fld) -> Randomization:
    """Validate one ``randomize`` item (``c(field, reason)`` builds the error)."""
    _mapping(c, item, fld, _RAND_FIELDS)
    for key in ('name', 'target', 'distribution'):
        if item.get(key) is None:
            raise c(f'{fld}.{key}', 'required field is missing')
    name = item['name']
    if not isinstance(name, str) or not _NAME_RE.match(name):
        raise c(f'{fld}.name', f'expected a lower-case identifier, got {name!r}')
    target = item['target']
    paths = target if isinstance(target, list) else [target]
    if not paths or not all(isinstance(t, str) and t for t in paths):
        raise c(f'{fld}.target', f'expected a field path such as disturbances[0].moment_nm (or a '
                                 f'list of them: one draw set into every field), got {target!r}')
    for t in paths:
        try:
            _split_target(t)
        except ValueError as exc:
            raise c(f'{fld}.target', str(exc)) from None
    if isinstance(target, list):
        target = tuple(target)
    dist = item['distribution']
    if dist not in DISTRIBUTIONS:
        raise c(f'{fld}.distribution', f'expected one of {", ".join(DISTRIBUTIONS)}, got {dist!r}'
                + (f'; did you mean {m[0]!r}?'
                   if (m := difflib.get_close_matches(str(dist), DISTRIBUTIONS, 1, 0.6)) else ''))
    op = item.get('op', 'set')
    if op not in OPS:
        raise c(f'{fld}.op', f'expected one of {", ".join(OPS)}, got {op!r}')
    need = {'uniform': ('low', 'high'), 'loguniform': ('low', 'high'), 'integer': ('low', 'high'),
            'normal': ('mean', 'sigma'), 'choice': ('values',)}[dist]
    allowed = set(need) | ({'low', 'high'} if dist == 'normal' else set()) \
        | ({'weights'} if dist == 'choice' else set())
    for key in ('low', 'high', 'mean', 'sigma', 'values', 'weights'):
        if item.get(key) is not None and key not in allowed:
            raise c(f'{fld}.{key}', f'not a parameter of distribution {dist} '
                                    f'(it takes {", ".join(sorted(allowed))})')
    for key in need:
        if item.get(key) is None:
            raise c(f'{fld}.{key}', f'required by distribution {dist}')
    kw = {}
    if dist == 'choice':
        vals = item['values']
        if not isinstance(vals, list) or not vals:
            raise c(f'{fld}.values', f'expected a non-empty list of values, got {vals!r}')
        kw['values'] = vals
        w = item.get('weights')
        if w is not None:
            if (not isinstance(w, list) or len(w) != len(vals) or not all(_isnum(x) and x >= 0 for x in w)
                    or not sum(w) > 0):
                raise c(f'{fld}.weights', f'expected {len(vals)} numbers >= 0 with a positive '
                                          f'sum, got {w!r}')
            kw['weights'] = [float(x) for x in w]
        if op != 'set':
            raise c(f'{fld}.op', 'a choice can only be set')
    elif dist == 'integer':
        lo, hi = item['low'], item['high']
        for key, v in (('low', lo), ('high', hi)):
            if isinstance(v, bool) or not isinstance(v, int):
                raise c(f'{fld}.{key}', f'expected an integer, got {v!r}')
        if lo > hi:
            raise c(f'{fld}.high', f'empty range: high {hi} < low {lo}')
        kw.update(low=lo, high=hi)
    elif dist in ('uniform', 'loguniform'):
        lo = _num_or_vec(c, item['low'], f'{fld}.low')
        hi = _num_or_vec(c, item['high'], f'{fld}.high')
        lo_a, hi_a = np.atleast_1d(lo), np.atleast_1d(hi)
        if isinstance(lo, list) != isinstance(hi, list) or lo_a.shape != hi_a.shape:
            raise c(f'{fld}.high', f'low and high must have the same shape, got {lo!r} and {hi!r}')
        if np.any(hi_a <= lo_a):
            raise c(f'{fld}.high', f'empty range: high {hi!r} must be > low {lo!r}')
        if dist == 'loguniform' and np.any(lo_a <= 0):
            raise c(f'{fld}.low', f'loguniform needs low > 0, got {lo!r}')
        kw.update(low=lo, high=hi)
    else:
        mean = _num_or_vec(c, item['mean'], f'{fld}.mean')
        sigma = _num_or_vec(c, item['sigma'], f'{fld}.sigma')
        if np.any(np.atleast_1d(sigma) <= 0):
            raise c(f'{fld}.sigma', f'must be > 0, got {sigma!r}')
        lo = None if item.get('low') is None else _num_or_vec(c, item['low'], f'{fld}.low')
        hi = None if item.get('high') is None else _num_or_vec(c, item['high'], f'{fld}.high')
        if lo is not None and hi is not None and np.any(np.atleast_1d(hi) <= np.atleast_1d(lo)):
            raise c(f'{fld}.high', f'empty range: high {hi!r} must be > low {lo!r}')
        kw.update(mean=mean, sigma=sigma, low=lo, high=hi)
    return Randomization(name=name, target=target, distribution=dist, op=op, **kw)


# --------------------------------------------------------------------------------------
# targets: a field path into a scenario dict
# --------------------------------------------------------------------------------------

def _split_target(target: str):
    parts = []
    for tok in re.findall(r'[^.\[\]]+|\[[^\]]*\]', target):
        if not _TARGET_RE.match(tok):
            raise ValueError(f'bad path element {tok!r} in {target!r} (use names, [i] or '
                             f'[type=<event type>])')
        parts.append(tok)
    if not parts or ''.join(p if p.startswith('[') else '.' + p for p in parts).lstrip('.') \
            != target:
        raise ValueError(f'cannot parse field path {target!r} (e.g. disturbances[0].moment_nm, '
                         f'disturbances[type=dryden].intensity_m_s, plant.flapping_time_constant_s)')
    return parts


def resolve_target(doc: dict, target: str) -> List[Tuple[Any, Any]]:
    """(container, key) pairs a target path names in a scenario dict.

    ``[type=X]`` selects every event of that type (at least one must exist). The last key must
    exist in its container (after ``to_dict`` every optional field is present, possibly None).

    Raises
    ------
    ValueError
        The path does not exist in ``doc``.
    """
    nodes = [doc]
    parts = _split_target(target)
    for j, tok in enumerate(parts):
        last = j == len(parts) - 1
        nxt = []
        for node in nodes:
            if tok.startswith('[type='):
                etype = tok[6:-1]
                if not isinstance(node, list):
                    raise ValueError(f'{tok} needs a list (e.g. disturbances)')
                hits = [i for i, ev in enumerate(node) if isinstance(ev, dict) and ev.get('type') == etype]
                if not hits:
                    raise ValueError(f'no {etype} event in this scenario')
                nxt.extend((node, i) for i in hits)
            elif tok.startswith('['):
                i = int(tok[1:-1])
                if not isinstance(node, list) or i >= len(node):
                    raise ValueError(f'{tok}: index out of range (the list has '
                                     f'{len(node) if isinstance(node, list) else 0} items)')
                nxt.append((node, i))
            else:
                if not isinstance(node, dict) or tok not in node:
                    have = ', '.join(map(str, node)) if isinstance(node, dict) else type(node).__name__
                    raise ValueError(f'no field {tok!r} here (fields: {have})')
                nxt.append((node, tok))
        if last:
            return nxt
        nodes = [cont[key] for cont, key in nxt]
    return []


def apply_target(doc: dict, target: str, value, op: str = 'set') -> None:
    """Set (or scale, or add to) the field(s) ``target`` of ``doc`` in place.

    ``scale``/``add`` act on the base value: a number, or each component of a list (a scalar
    draw scales every component; a list draw acts component-wise).
    """
    for cont, key in resolve_target(doc, target):
        if op == 'set':
            cont[key] = copy.deepcopy(value)
            continue
        base = cont[key]
        if base is None or isinstance(base, (str, bool)):
            raise ValueError(f'cannot {op} a field holding {base!r}')
        f = (lambda a, b: a * b) if op == 'scale' else (lambda a, b: a + b)
        if isinstance(base, list):
            if not all(isinstance(a, (int, float)) and not isinstance(a, bool) for a in base):
                raise ValueError(f'cannot {op} a field holding {base!r}')
            vals = value if isinstance(value, list) else [value] * len(base)
            if len(vals) != len(base):
                raise ValueError(f'{len(vals)} values for a field of {len(base)}')
            cont[key] = [float(f(a, b)) for a, b in zip(base, vals)]
        else:
            if isinstance(value, list):
                raise ValueError('a list draw cannot act on a scalar field')
            cont[key] = float(f(base, value))


def truncate_scenario(doc: dict, dur: float) -> dict:
    """The first ``dur`` seconds of a scenario dict as a scenario of its own.

    Events starting at or after ``dur`` are dropped (they never act), ``end_s`` fields and
    windows are clipped to ``dur`` (windows starting after it dropped), trajectory steps after
    it dropped (a step after the end never acts). The run is the same as the first ``dur``
    seconds of the full scenario, and the file reproduces it as is.
    """
    d = copy.deepcopy(doc)
    if dur >= d['duration_s']:
        return d
    d['duration_s'] = float(dur)
    evs = []
    for ev in d.get('disturbances') or []:
        if ev.get('start_s', 0.0) >= dur:
            continue
        if ev.get('end_s') is not None and ev['end_s'] > dur:
            ev['end_s'] = float(dur)
        evs.append(ev)
    d['disturbances'] = evs
    d['windows'] = {k: [a, min(b, dur)] for k, (a, b) in (d.get('windows') or {}).items()
                    if a < dur}
    tr = d.get('trajectory') or {}
    if 'steps' in tr:
        tr['steps'] = [st for st in tr['steps'] if st.get('t_s', 0.0) <= dur]
    return d


def _param_columns(rz: Randomization, value) -> Dict[str, Any]:
    col = f'param_{rz.name}'
    if rz.distribution == 'choice':
        if isinstance(value, (bool, int, float, str)) or value is None:
            return {col: json.dumps(value) if not isinstance(value, str) else value}
        return {col: json.dumps(value)}
    if isinstance(value, list):
        return {f'{col}_{i}': float(v) for i, v in enumerate(value)}
    return {col: float(value)}


def _stream(seed: int, *keys) -> np.random.Generator:
    ints = [int(seed)] + [zlib.crc32(str(k).encode()) if not isinstance(k, int) else k for k in keys]
    return np.random.default_rng(np.random.SeedSequence(ints))


_GAIN_TEXT = {}


def _gain_text(path):
    if path not in _GAIN_TEXT:
        with open(path, encoding='utf-8') as fh:
            _GAIN_TEXT[path] = fh.read()
    return _GAIN_TEXT[path]


def _json_default(o):
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    if isinstance(o, tuple):
        return list(o)
    raise TypeError(type(o))


# --------------------------------------------------------------------------------------
# gains and profiles
# --------------------------------------------------------------------------------------

def _gain_entries(c, raw, base_dir: Path):
    """[(label, resolver(controller, profile, scenario_gains) -> (gain file, scenario gains))]."""
    from feso_smc_controller_pkg.loops import gain_file
    items = raw if raw is not None else ['scenario']
    if not isinstance(items, list) or not items:
        raise c('gains', f'expected a non-empty list of gain sets, got {items!r}')
    out, seen = [], set()
    for i, it in enumerate(items):
        fld = f'gains[{i}]'
        if isinstance(it, str):
            label = it if not (it.endswith(('.yaml', '.yml')) or '/' in it) else Path(it).stem
            if it == 'scenario':
                out.append((label, ('scenario', None)))
            elif it.endswith(('.yaml', '.yml')) or '/' in it:
                p = (base_dir / it).resolve() if not Path(it).is_absolute() else Path(it)
                if not p.is_file():
                    raise c(fld, f'gain file not found: {p}')
                out.append((label, ('file', {'*': str(p)})))
            else:
                out.append((label, ('set', it)))
        elif isinstance(it, Mapping):
            _mapping(c, it, fld, _GAIN_FIELDS)
            label = it.get('name')
            if not isinstance(label, str) or not _NAME_RE.match(label):
                raise c(f'{fld}.name', f'expected a lower-case identifier, got {label!r}')
            if (it.get('file') is None) == (it.get('files') is None):
                raise c(fld, 'give exactly one of file (a template with {controller} and '
                             '{profile}) and files (controller -> file)')
            if it.get('file') is not None:
                if not isinstance(it['file'], str):
                    raise c(f'{fld}.file', f'expected a path template, got {it["file"]!r}')
                tmpl = {'*': it['file']}
            else:
                files = it['files']
                if not isinstance(files, Mapping) or not files:
                    raise c(f'{fld}.files', f'expected a mapping controller -> file, got {files!r}')
                known = _controller_types()
                for k, v in files.items():
                    if k not in known:
                        raise c(f'{fld}.files.{k}', f'unknown controller {k!r} (known: '
                                                    f'{", ".join(known)})')
                    if not isinstance(v, str) or not v:
                        raise c(f'{fld}.files.{k}', f'expected a path template, got {v!r}')
                tmpl = dict(files)
            out.append((label, ('file', {k: v if Path(v).is_absolute() else str(base_dir / v)
                                         for k, v in tmpl.items()})))
        else:
            raise c(fld, f'expected a gain-set name, a file or a mapping, got {it!r}')
        if label in seen:
            raise c(fld, f'gain set {label!r} given twice')
        seen.add(label)

    def make(kind, val, fld):
        def resolve(ctype, profile, scenario_gains):
            if kind == 'scenario':
                g = scenario_gains
            elif kind == 'set':
                g = val
            else:
                t = val.get(ctype, val.get('*'))
                if t is None:
                    raise c(f'{fld}.files', f'no gain file for controller {ctype!r}')
                pname = Path(profile).stem.replace('profile_', '') if profile.endswith('.yaml') else profile
                g = str(Path(t.format(controller=ctype, profile=pname)).resolve())
                if not Path(g).is_file():
                    raise c(fld, f'gain file not found for {ctype}/{pname}: {g}')
                return g, g
            if g.endswith(('.yaml', '.yml')) or '/' in g:
                if not Path(g).is_file():
                    raise c(fld, f'gain file not found: {g}')
                return g, g
            try:
                return gain_file(g, ctype), g
            except ValueError as exc:
                raise c(fld, f'gain set {g!r} has no file for controller {ctype!r} ({exc})') from None
        return resolve
    return [(label, make(kind, val, f'gains[{i}]')) for i, (label, (kind, val)) in enumerate(out)]


def _profiles(c, raw, base_dir):
    items = raw if raw is not None else ['scenario']
    if not isinstance(items, list) or not items:
        raise c('profiles', f'expected a non-empty list of profile names, got {items!r}')
    out = []
    for i, p in enumerate(items):
        if not isinstance(p, str) or not p:
            raise c(f'profiles[{i}]', f'expected a profile name or path, got {p!r}')
        if p.endswith(('.yaml', '.yml')) or '/' in p:
            p = str((base_dir / p).resolve())
        if p in out:
            raise c(f'profiles[{i}]', f'profile {p!r} given twice')
        if p != 'scenario':
            try:
                from heli_sim_pkg.aircraft.profile import load_profile
            except ImportError:
                load_profile = None
            if load_profile is not None:
                try:
                    load_profile(p)
                except (ValueError, OSError) as exc:
                    raise c(f'profiles[{i}]', str(exc)) from None
            elif p != 'ideal':
                raise c(f'profiles[{i}]', f'profile {p!r}: no aircraft profiles in this build')
        out.append(p)
    return out


def profile_label(p: str) -> str:
    """Short name of a profile (a path's stem without ``profile_``)."""
    if p.endswith(('.yaml', '.yml')) or '/' in p:
        s = Path(p).stem
        return s[len('profile_'):] if s.startswith('profile_') else s
    return p


# --------------------------------------------------------------------------------------
# the spec
# --------------------------------------------------------------------------------------

def spec_from_dict(raw: Any, source: str = '<dict>', base_dir=None) -> CampaignSpec:
    """Validate and expand a spec given as a mapping (see the module docstring).

    Parameters
    ----------
    raw : mapping
    source : str
        Names the spec in errors.
    base_dir : path, optional
        Relative paths (scenarios, gain files, profiles) are resolved against it (default cwd).
    """
    from heli_sim_pkg.world.scenario import ScenarioError, load_scenario, scenario_from_dict

    file = str(source)
    base_dir = Path(base_dir) if base_dir is not None else Path.cwd()

    def c(fld, reason):
        return SpecError(file, fld, reason)

    if not isinstance(raw, Mapping):
        raise c('', f'the file must hold a mapping of fields, got {type(raw).__name__}')
    _mapping(c, raw, '', _TOP)
    for key in _REQUIRED:
        if raw.get(key) is None:
            raise c(key, 'required field is missing')
    name = raw['name']
    if not isinstance(name, str) or not _NAME_RE.match(name):
        raise c('name', f'expected a lower-case identifier, got {name!r}')
    desc = raw['description']
    if not isinstance(desc, str) or not desc.strip() or '\n' in desc.strip():
        raise c('description', f'expected a non-empty one-line string, got {desc!r}')
    seed = raw.get('seed', 0)
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise c('seed', f'expected an integer >= 0, got {seed!r}')
    reps = raw.get('replicates', 1)
    if isinstance(reps, bool) or not isinstance(reps, int) or reps < 1:
        raise c('replicates', f'expected an integer >= 1, got {reps!r}')
    worst = raw.get('worst_runs', 3)
    if isinstance(worst, bool) or not isinstance(worst, int) or worst < 0:
        raise c('worst_runs', f'expected an integer >= 0, got {worst!r}')
    dur_cap = raw.get('duration_s')
    if dur_cap is not None and not (_isnum(dur_cap) and dur_cap > 0):
        raise c('duration_s', f'expected a duration > 0 (s), got {dur_cap!r}')

    known = _controller_types()
    ctrls = raw['controllers']
    if not isinstance(ctrls, list) or not ctrls:
        raise c('controllers', f'expected a non-empty list of controller types, got {ctrls!r}')
    for i, ct in enumerate(ctrls):
        if ct not in known:
            m = difflib.get_close_matches(str(ct), known, 1, 0.6)
            raise c(f'controllers[{i}]', f'unknown controller {ct!r} (known: {", ".join(known)})'
                    + (f'; did you mean {m[0]!r}?' if m else ''))
        if ctrls.index(ct) != i:
            raise c(f'controllers[{i}]', f'controller {ct!r} given twice')
    ref = raw.get('reference_controller', ctrls[0])
    if ref not in ctrls:
        raise c('reference_controller', f'{ref!r} is not one of the campaign\'s controllers '
                                        f'({", ".join(ctrls)})')
    gains = _gain_entries(c, raw.get('gains'), base_dir)
    profiles = _profiles(c, raw.get('profiles'), base_dir)

    glob_rz = raw.get('randomize') or []
    if not isinstance(glob_rz, list):
        raise c('randomize', f'expected a list of randomised parameters, got {glob_rz!r}')
    glob_rz = [parse_randomization(c, it, f'randomize[{i}]') for i, it in enumerate(glob_rz)]

    scen_raw = raw['scenarios']
    if not isinstance(scen_raw, list) or not scen_raw:
        raise c('scenarios', f'expected a non-empty list of scenarios, got {scen_raw!r}')
    entries = []
    labels = set()
    for i, it in enumerate(scen_raw):
        fld = f'scenarios[{i}]'
        if isinstance(it, str):
            it = {'scenario': it}
        _mapping(c, it, fld, _SCEN_FIELDS)
        if it.get('scenario') is None:
            raise c(f'{fld}.scenario', 'required field is missing')
        sname = it['scenario']
        spath = sname
        if isinstance(sname, str) and (sname.endswith(('.yaml', '.yml')) or '/' in sname) \
                and not Path(sname).is_absolute():
            spath = str((base_dir / sname).resolve())
        try:
            sc = load_scenario(spath)
        except ScenarioError as exc:
            raise c(f'{fld}.scenario', str(exc)) from None
        label = it.get('label', sc.name)
        if not isinstance(label, str) or not _NAME_RE.match(label):
            raise c(f'{fld}.label', f'expected a lower-case identifier, got {label!r}')
        if label in labels:
            raise c(f'{fld}.label', f'scenario label {label!r} used twice (give each entry its '
                                    f'own label)')
        labels.add(label)
        family = it.get('family', label)
        if not isinstance(family, str) or not _NAME_RE.match(family):
            raise c(f'{fld}.family', f'expected a lower-case identifier, got {family!r}')
        dur = it.get('duration_s', dur_cap)
        if dur is not None:
            if not (_isnum(dur) and dur > 0):
                raise c(f'{fld}.duration_s', f'expected a duration > 0 (s), got {dur!r}')
            dur = min(float(dur), float(dur_cap)) if dur_cap is not None else float(dur)
            if dur >= sc.duration_s:
                dur = None
        window = it.get('window', raw.get('window', 'evaluation'))
        wins = dict(sc.windows)
        if dur is not None:
            wins = {k: v for k, v in wins.items() if v[0] < dur}
        if window not in wins:
            raise c(f'{fld}.window' if 'window' in it else 'window',
                    f'scenario {sc.name} has no window {window!r} (within the run: '
                    f'{", ".join(wins)})')
        loc = it.get('randomize') or []
        if not isinstance(loc, list):
            raise c(f'{fld}.randomize', f'expected a list, got {loc!r}')
        loc = [parse_randomization(c, r, f'{fld}.randomize[{j}]') for j, r in enumerate(loc)]
        rz = glob_rz + loc
        names = [r.name for r in rz]
        for j, n in enumerate(names):
            if names.index(n) != j:
                raise c(f'{fld}.randomize', f'parameter name {n!r} used twice for this scenario')
        base = sc.to_dict()
        base.pop('source_path', None)
        for j, r in enumerate(rz):
            where = (f'randomize[{j}]' if j < len(glob_rz)
                     else f'{fld}.randomize[{j - len(glob_rz)}]')
            for t in r.targets:
                try:
                    resolve_target(base, t)
                except ValueError as exc:
                    raise c(f'{where}.target', f'{t}: {exc} (scenario {sc.name})') from None
        entries.append((label, family, sc, base, dur, window, rz,
                        [f'randomize[{j}]' if j < len(glob_rz)
                         else f'{fld}.randomize[{j - len(glob_rz)}]' for j in range(len(rz))]))

    # expansion: draws per (label, replicate), then the cells
    runs = []
    param_cols: List[str] = []
    sc_base_dir = str(base_dir)
    for label, family, sc, base, dur, window, rz, where in entries:
        for rep in range(reps):
            doc = copy.deepcopy(base)
            params = {}
            rng_seed = _stream(seed, 'seed', label, rep)
            doc['seed'] = int(rng_seed.integers(0, 2 ** 31 - 1))
            for r, wh in zip(rz, where):
                val = r.draw(_stream(seed, label, rep, r.name))
                for t in r.targets:
                    try:
                        apply_target(doc, t, val, r.op)
                    except ValueError as exc:
                        raise c(f'{wh}', f'{t}: {exc} (scenario {sc.name})') from None
                params.update(_param_columns(r, val))
            for k in params:
                if k not in param_cols:
                    param_cols.append(k)
            doc['name'] = sc.name
            run_dur = None
            if dur is not None:
                if any(w.get('t_s', 0.0) > dur for w in doc['trajectory'].get('waypoints', ())):
                    run_dur = dur       # cutting waypoints would change the path: run shorter
                else:
                    doc = truncate_scenario(doc, dur)
            try:
                sc_obj = scenario_from_dict(doc, f'{file} ({label} r{rep})', base_dir=sc_base_dir)
            except ScenarioError as exc:
                raise c(f'scenarios ({label}, replicate {rep})',
                        f'the drawn scenario is invalid: {exc.field}: {exc.reason} '
                        f'(drawn {params})') from None
            doc = sc_obj.to_dict()
            doc.pop('source_path', None)
            for ct in ctrls:
                for glabel, resolve in gains:
                    for prof in profiles:
                        prof_eff = ((doc['plant'].get('profile') or 'ideal') if prof == 'scenario'
                                    else prof)
                        run_doc = copy.deepcopy(doc)
                        run_doc['plant']['profile'] = prof_eff
                        gfile, run_doc['gains'] = resolve(ct, prof_eff, doc['gains'])
                        plabel = profile_label(prof_eff)
                        run_id = f'{family}/{label}/{ct}/{glabel}/{plabel}/r{rep:03d}'
                        gtext = _gain_text(gfile)
                        ident = {'scenario': run_doc, 'controller': ct, 'gains': gtext,
                                 'window': window,
                                 'profile': prof_eff, 'duration_s': dur}
                        h = hashlib.sha1(json.dumps(ident, sort_keys=True,
                                                    default=_json_default).encode()).hexdigest()
                        runs.append(Run(index=len(runs), run_id=run_id, run_hash=h, family=family,
                                        label=label, base_scenario=sc.name, controller=ct,
                                        gains=glabel, gains_file=gfile, profile=plabel,
                                        replicate=rep, seed=int(doc['seed']), duration_s=run_dur,
                                        scenario=run_doc, params=dict(params),
                                        base_dir=sc_base_dir, gains_text=gtext,
                                        window=window))
    fams = []
    for e in entries:
        if e[1] not in fams:
            fams.append(e[1])
    return CampaignSpec(name=name, description=desc.strip(), seed=seed, replicates=reps,
                        controllers=tuple(ctrls), gains=tuple(g for g, _ in gains),
                        profiles=tuple(profile_label(p) for p in profiles),
                        reference_controller=ref, worst_runs=worst, runs=tuple(runs),
                        param_columns=tuple(param_cols), families=tuple(fams),
                        source_path=file, raw=dict(raw))
