"""Load one bag of the graph into numpy arrays keyed by simulator step (:func:`load_run`).

Pure: rosbags + numpy; no rclpy. Reads any rosbag2 bag of the graph (our recorder's split bag,
``ros2 bag record``, MCAP or sqlite3) with rosbags' AnyReader.

Damaged bags (docs/recording.md): what is readable is analysed. A listed storage file that
rosbags cannot open is recovered in memory (its complete MCAP chunks / committed sqlite3 rows)
or left out; an unfinished split of a killed recorder (``.<name>_<i>.tmp/``) is recovered the
same way; each such file is named in a :class:`DamagedBagWarning` and in ``Run.coverage``,
which also says which sim-time span the bag covers against the scenario's duration.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Dict, List, Mapping, Optional, Union

import numpy as np
import yaml
from rosbags.highlevel import AnyReader

from heli_sim_pkg.common.layout import TEL_FIELDS
from heli_sim_pkg.recording.bag import (GRAPH_TOPICS, build_metadata, file_entry_and_topics,
                                        make_typestore, recover_storage_file, unfinished_splits,
                                        write_metadata)

__all__ = ['BagError', 'DamagedBagWarning', 'Run', 'load_run', 'resolve_scenario', 'align',
           'ANALYSED_TOPICS', 'bag_coverage']

ANALYSED_TOPICS: Dict[str, str] = {'/heli/state_estimate': 'interfaces_pkg/msg/HeliState',
                                   **GRAPH_TOPICS}
"""The topics the analysis knows and their types: bag.GRAPH_TOPICS, plus /heli/state_estimate
should it not list it; a known topic with another type is a BagError."""
_SKIPPED = ('/clock', '/heli/odom', '/heli/imu', '/heli/gnss')  # not used by the analysis


class BagError(ValueError):
    """A bag cannot be analysed: the message names the bag, the topic (if any) and the problem."""

    def __init__(self, bag, problem: str, topic: Optional[str] = None):
        self.bag = str(bag)
        self.topic = topic
        self.problem = problem
        where = f'{bag}: {topic}: ' if topic else f'{bag}: '
        super().__init__(where + problem)


class DamagedBagWarning(UserWarning):
    """A bag was analysed without some of its data (an unreadable or recovered file)."""


Table = Dict[str, np.ndarray]


@dataclass
class Run:
    """One recorded run, as arrays.

    Attributes
    ----------
    path : str
        The bag directory.
    controller : str
        ``smc``, ``eso_smc``, ``feso_smc`` (run_info, else the observers' ``controller_type``,
        else ``unknown``).
    mode : str or None
        ``lockstep``/``realtime`` from run_info.
    scenario : dict
        ``name``, ``duration_s``, ``windows`` {name: [start_s, end_s]}, ``evaluation``
        [start_s, end_s], ``disturbances`` (event specs) -- from run_info, the ``scenario``
        argument, or the whole run.
    run_info, sim_status : dict or None
        The JSON of /heli/run_info and of the LAST /heli/sim_status.
    state : Table
        /heli/state by ``step`` (sorted, one row per step, the last message of a repeated
        step): ``step``, ``t_s``, ``x``, ``y``, ``z`` (NED, m), ``vx``, ``vy``, ``vz`` (NED, m/s),
        ``roll``, ``pitch``, ``yaw`` (rad), ``p``, ``q``, ``r`` (rad/s), ``mass`` (kg).
    state_estimate : Table or None
        /heli/state_estimate (what the controllers used; absent in older bags), same columns
        and de-duplication as ``state``; NaN where the estimator does not know a field.
    setpoint, reference, disturbance, rotor_cmd : Table or None
        Keyed by ``step`` (= the ``state_step`` they answer), same de-duplication.
        setpoint: ``roll``, ``pitch``, ``yaw``, ``collective``; reference: ``x``, ``y``, ``z``,
        ``yaw``, ``attitude_mode`` (0/1), ``att_roll``, ``att_pitch``, ``att_yaw``;
        disturbance: ``fx`` .. ``fz`` (N), ``mx`` .. ``mz`` (N*m), ``wind_x`` .. ``wind_z``,
        ``mass``; rotor_cmd: ``collective``, ``lon_cyclic``, ``lat_cyclic``,
        ``tail_collective`` (rad).
    observers : dict
        ``{'attitude'|'position': {'step': array, 'controller_type': str,
        'channels': {name: Table of ObserverChannel fields}}}``.
    counts : dict
        Messages per topic in the bag (as read).
    coverage : dict
        What the bag covers (:func:`bag_coverage`): ``first_s``, ``last_s`` (first/last state
        time), ``scenario_duration_s`` (None when the scenario is unknown), ``complete``,
        ``unreadable_files``, ``recovered_files``, ``gaps_s``, ``missing_s``,
        ``sim_finished``, ``problems`` (sentences).
    """

    path: str
    controller: str
    mode: Optional[str]
    scenario: Dict[str, Any]
    run_info: Optional[dict]
    sim_status: Optional[dict]
    state: Table
    state_estimate: Optional[Table] = None
    setpoint: Optional[Table] = None
    reference: Optional[Table] = None
    disturbance: Optional[Table] = None
    rotor_cmd: Optional[Table] = None
    observers: Dict[str, dict] = field(default_factory=dict)
    counts: Dict[str, int] = field(default_factory=dict)
    coverage: Dict[str, Any] = field(default_factory=dict)

    @property
    def dt_s(self) -> float:
        """Median state period, s (0 with fewer than two states)."""
        t = self.state['t_s']
        return float(np.median(np.diff(t))) if len(t) > 1 else 0.0


def align(table: Table, steps: np.ndarray) -> Table:
    """``table`` (keyed by ``step``) re-indexed onto ``steps``; NaN where a step is missing."""
    idx = np.searchsorted(table['step'], steps)
    idx_c = np.clip(idx, 0, max(len(table['step']) - 1, 0))
    found = (len(table['step']) > 0) & (table['step'][idx_c] == steps) if len(table['step']) \
        else np.zeros(len(steps), bool)
    out = {}
    for key, arr in table.items():
        if key == 'step':
            out[key] = np.asarray(steps)
            continue
        col = np.full(len(steps), np.nan)
        if len(arr):
            col[found] = arr[idx_c[found]]
        out[key] = col
    return out


def _stamp_s(t) -> float:
    return (t.sec * 1_000_000_000 + t.nanosec) * 1e-9   # integer ns, as the runner's k * step_ns * 1e-9


def _dedupe(rows: list, key='step') -> Table:
    """List of dicts -> Table sorted by ``key``; a repeated key keeps its last row."""
    if not rows:
        return {}
    last = {}
    for row in rows:
        last[int(row[key])] = row
    steps = sorted(last)
    cols = {k: np.array([last[s][k] for s in steps], dtype=float) for k in rows[0] if k != key}
    cols[key] = np.array(steps, dtype=np.int64)
    return cols


def _row_state(m):
    # acceleration_ground (issue 22 F): a bag recorded before it has no such field (its own
    # message definition, read from the bag): NaN
    a = getattr(m, 'acceleration_ground', None)
    return {'step': m.step, 't_s': _stamp_s(m.header.stamp),
            'x': m.position.x, 'y': m.position.y, 'z': m.position.z,
            'vx': m.velocity_ground.x, 'vy': m.velocity_ground.y, 'vz': m.velocity_ground.z,
            'roll': m.roll, 'pitch': m.pitch, 'yaw': m.yaw,
            'p': m.angular_velocity.x, 'q': m.angular_velocity.y, 'r': m.angular_velocity.z,
            'mass': m.mass,
            'ax': math.nan if a is None else a.x, 'ay': math.nan if a is None else a.y,
            'az': math.nan if a is None else a.z}


def _row_setpoint(m):
    return {'step': m.state_step, 'roll': m.roll, 'pitch': m.pitch, 'yaw': m.yaw,
            'collective': m.collective}


def _row_reference(m):
    return {'step': m.state_step, 'x': m.position.x, 'y': m.position.y, 'z': m.position.z,
            'yaw': m.yaw, 'attitude_mode': float(bool(m.attitude_mode)),
            'att_roll': m.attitude.x, 'att_pitch': m.attitude.y, 'att_yaw': m.attitude.z}


def _row_disturbance(m):
    return {'step': m.state_step, 'fx': m.force.x, 'fy': m.force.y, 'fz': m.force.z,
            'mx': m.moment.x, 'my': m.moment.y, 'mz': m.moment.z,
            'wind_x': m.wind.x, 'wind_y': m.wind.y, 'wind_z': m.wind.z,
            'mass': m.mass if m.override_mass_properties else math.nan}


def _row_rotor(m):
    i = m.inputs
    return {'step': m.state_step, 'collective': i.collective, 'lon_cyclic': i.lon_cyclic,
            'lat_cyclic': i.lat_cyclic, 'tail_collective': i.tail_collective}


_CHANNEL_FIELDS = TEL_FIELDS       # ObserverChannel's numeric fields, the runs' telemetry rows

_ROWS = {'/heli/state': _row_state, '/heli/state_estimate': _row_state,
         '/heli/attitude_setpoint': _row_setpoint,
         '/heli/reference': _row_reference, '/heli/disturbance': _row_disturbance,
         '/heli/rotor_cmd': _row_rotor}


def _observer_table(msgs: list) -> dict:
    last = {}
    for m in msgs:
        last[int(m.state_step)] = m
    steps = sorted(last)
    names = []
    for s in steps:
        for ch in last[s].channels:
            if ch.name not in names:
                names.append(ch.name)
    channels = {}
    for name in names:
        cols = {f: np.full(len(steps), np.nan) for f in _CHANNEL_FIELDS}
        for i, s in enumerate(steps):
            for ch in last[s].channels:
                if ch.name == name:
                    for f in _CHANNEL_FIELDS:
                        cols[f][i] = getattr(ch, f)
        cols['step'] = np.array(steps, dtype=np.int64)
        channels[name] = cols
    ctype = last[steps[-1]].controller_type if steps else ''
    return {'step': np.array(steps, dtype=np.int64), 'controller_type': ctype,
            'channels': channels}


def _window_end(value, duration_s: float) -> float:
    if value is None or value == 'end':
        return float(duration_s)
    return float(value)


def resolve_scenario(scenario: Union[None, str, Path, Mapping], bag, t_end_s: float) -> dict:
    """The scenario dict used for windows/events: given dict, a name/file, or the whole run.

    A name or a file is loaded with :func:`heli_sim_pkg.world.scenario.load_scenario`. Adds
    ``evaluation`` ([0, duration_s] unless given) and turns ``end`` in windows into duration_s.
    """
    if scenario is None:
        sc = {'name': Path(str(bag)).name, 'duration_s': t_end_s, 'windows': {},
              'disturbances': []}
    elif isinstance(scenario, Mapping):
        sc = dict(scenario)
    else:
        from heli_sim_pkg.world.scenario import load_scenario  # lazy: needs trajectory_pkg
        try:
            sc = load_scenario(scenario).to_dict()
        except (ValueError, OSError) as exc:
            raise BagError(bag, f'--scenario {scenario}: {exc}') from None
    duration = float(sc.get('duration_s') or t_end_s)
    sc['duration_s'] = duration
    windows = {str(k): [float(v[0]), _window_end(v[1], duration)]
               for k, v in (sc.get('windows') or {}).items()}
    evaluation = sc.get('evaluation') or windows.get('evaluation') or [0.0, duration]
    sc['evaluation'] = [float(evaluation[0]), _window_end(evaluation[1], duration)]
    windows.pop('evaluation', None)
    sc['windows'] = windows
    sc.setdefault('disturbances', sc.get('events') or [])
    return sc


class _ReadFailure(BagError):
    """rosbags failed on the bag as a whole (a damaged file): retry file by file."""


def _bag_view(bag: Path, tmp: Path, check: bool = True) -> tuple:
    """A readable rosbag2 directory for ``bag``: ``(dir, unreadable, recovered)``.

    The bag itself when no split is unfinished and (``check``) rosbags opens every listed
    file; else a
    directory under ``tmp`` holding links to the readable files, the recovered ones and a
    metadata.yaml rebuilt from them. ``unreadable``: [{'file', 'reason'}]; ``recovered``:
    [{'file', 'messages', 'note'}].
    """
    meta_path = bag / 'metadata.yaml'
    unfinished = unfinished_splits(bag)
    meta = None
    if meta_path.is_file():
        try:
            meta = yaml.safe_load(meta_path.read_text(encoding='utf8'))
            info = meta['rosbag2_bagfile_information']
            listed = [Path(x).name for x in info['relative_file_paths']]
            storage = str(info['storage_identifier'])
        except Exception as exc:  # noqa: BLE001 - any malformed metadata
            raise BagError(bag, f'cannot read the bag (metadata.yaml: {type(exc).__name__}: '
                                f'{exc})') from None
        old_topics = {e['topic_metadata']['name']: e['topic_metadata']
                      for e in info.get('topics_with_message_count') or []
                      if isinstance(e, dict) and 'topic_metadata' in e}
    elif unfinished:
        listed, old_topics = [], {}
        storage = 'mcap' if unfinished[0].suffix == '.mcap' else 'sqlite3'
    else:
        raise BagError(bag, 'no metadata.yaml: not a rosbag2 bag (or its recorder crashed '
                            'before writing anything out)')
    if not check and not unfinished:
        return bag, [], []   # the fast path: load_run retries with check=True on a failure
    unreadable, recovered, usable = [], [], []
    for name in listed:
        path = bag / name
        if not path.is_file():
            unreadable.append({'file': name, 'reason': 'listed in metadata.yaml but missing'})
            continue
        try:
            file_entry_and_topics(path)
            usable.append(path)
            continue
        except Exception as exc:  # noqa: BLE001 - rosbags raises many kinds on damage
            why = f'{type(exc).__name__}: {exc}'
        try:
            res = recover_storage_file(path, tmp / 'recovered' / path.stem)
        except Exception as exc:  # noqa: BLE001
            res = {'path': None, 'messages': 0, 'note': f'recovery failed: {exc}'}
        if res['path'] is None or not res['messages']:
            unreadable.append({'file': name, 'reason': f"{why}; {res['note']}"})
            continue
        usable.append(res['path'])
        recovered.append({'file': name, 'messages': res['messages'],
                          'note': f"damaged ({why}); {res['note']}"})
    for src in unfinished:
        rel = str(src.relative_to(bag))
        try:
            res = recover_storage_file(src, tmp / 'unfinished' / src.stem)
        except Exception as exc:  # noqa: BLE001
            unreadable.append({'file': rel, 'reason': f'unfinished split, not recoverable: '
                                                      f'{exc}'})
            continue
        if res['path'] is None or not res['messages']:
            continue   # nothing of it was written out: no data lost that could be read
        usable.append(res['path'])
        recovered.append({'file': rel, 'messages': res['messages'],
                          'note': 'unfinished split (recorder killed or crashed; '
                                  f"scripts/recover_bag.py makes it permanent): {res['note']}"})
    if not unreadable and not recovered:
        return bag, [], []
    if not usable:
        names = ', '.join(u['file'] for u in unreadable) or 'none'
        raise BagError(bag, f'cannot read the bag: no readable storage file (unreadable: '
                            f'{names}; ' + '; '.join(f"{u['file']}: {u['reason']}"
                                                     for u in unreadable) + ')')
    view = tmp / 'view'
    view.mkdir()
    for i, path in enumerate(usable):   # one name per file, in the bag's order
        os.symlink(path.resolve(), view / f'view_{i}{path.suffix}')
    files, topics, bad = build_metadata(view, storage, sorted(view.iterdir()), old_topics)
    for name, reason in bad:
        unreadable.append({'file': name, 'reason': reason})
    write_metadata(view, storage, files, topics)
    return view, unreadable, recovered


def bag_coverage(state: Table, scenario: Optional[Mapping], sim_status: Optional[Mapping],
                 unreadable: List[dict], recovered: List[dict]) -> dict:
    """What sim-time span a bag covers, and what is missing.

    Parameters
    ----------
    state : Table
        The /heli/state table (``t_s`` sorted).
    scenario : Mapping or None
        The run's scenario when it is known (run_info or the caller's), for ``duration_s``.
    sim_status : Mapping or None
        The last /heli/sim_status (for ``finished``).
    unreadable, recovered : list of dict
        From the loader.

    Returns
    -------
    dict
        ``first_s``, ``last_s`` (first and last state time), ``dt_s`` (median state period),
        ``scenario_duration_s`` (None: unknown), ``gaps_s`` ([start, end] spans without a
        state longer than 1.5 periods, including the start and, with a known duration, the
        end), ``missing_s`` (their total), ``unreadable_files`` and ``recovered_files`` (names),
        ``recovered`` (details), ``sim_finished`` (sim_status ``finished``, None without it),
        ``complete`` (every file read as it is, no gap, the scenario's duration covered; with
        an unknown scenario: no gap and nothing unreadable or recovered), ``problems``
        (sentences for the report).
    """
    t = np.asarray(state['t_s'], dtype=float)
    dt = float(np.median(np.diff(t))) if len(t) > 1 else 0.0
    first, last = float(t[0]), float(t[-1])
    duration = None
    if scenario is not None and scenario.get('duration_s') is not None:
        duration = float(scenario['duration_s'])
    gaps = []
    tol = 1.5 * dt if dt > 0 else 0.0
    if dt > 0 and first > tol:
        gaps.append([0.0, first])
    if dt > 0:
        jumps = np.flatnonzero(np.diff(t) > tol)
        gaps += [[float(t[i]), float(t[i + 1])] for i in jumps]
    if duration is not None and dt > 0 and last + tol < duration:
        gaps.append([last, duration])
    missing = float(sum(b - a - dt for a, b in gaps)) if gaps else 0.0
    problems = []
    for u in unreadable:
        problems.append(f"unreadable, left out: {u['file']} ({u['reason']})")
    for r in recovered:
        problems.append(f"recovered {r['messages']} messages of {r['file']} ({r['note']})")
    for a, b in gaps:
        problems.append(f'no state from {a:.3f} s to {b:.3f} s of sim time')
    if duration is None:
        problems.append('scenario duration unknown (no /heli/run_info and no scenario given): '
                        'coverage judged on the states alone')
    finished = None if sim_status is None else sim_status.get('finished')
    complete = not unreadable and not recovered and not gaps
    return {'first_s': first, 'last_s': last, 'dt_s': dt, 'scenario_duration_s': duration,
            'complete': bool(complete), 'gaps_s': gaps, 'missing_s': max(missing, 0.0),
            'unreadable_files': [u['file'] for u in unreadable],
            'recovered_files': [r['file'] for r in recovered], 'recovered': recovered,
            'sim_finished': finished, 'problems': problems}


def load_run(bag_path, scenario: Union[None, str, Path, Mapping] = None) -> Run:
    """Read a bag of the graph into a :class:`Run`; a damaged bag gives what is readable.

    Parameters
    ----------
    bag_path : str or Path
        A rosbag2 directory (metadata.yaml + storage files; any number of split files).
    scenario : dict, str or Path, optional
        Used only when the bag has no /heli/run_info: a resolved scenario dict, or a scenario
        name/file. Without either, the whole run is the evaluation span and there are no windows.

    Warns
    -----
    DamagedBagWarning
        A storage file was unreadable (left out) or recovered (an unfinished split, a damaged
        file's complete chunks/rows), naming each; ``Run.coverage`` says the same.

    Raises
    ------
    BagError
        Missing directory or metadata.yaml (and no unfinished split), malformed metadata, no
        readable storage file, no /heli/state ("not a bag of this graph", listing its topics)
        or no message on it, a known topic with the wrong type or another definition, bad
        JSON on run_info.
    """
    bag = Path(bag_path)
    if not bag.exists():
        raise BagError(bag, 'the bag directory does not exist')
    if not bag.is_dir():
        raise BagError(bag, 'not a directory (give the rosbag2 directory, not a file)')
    with tempfile.TemporaryDirectory(prefix='heli_bag_') as tmp:
        view, unreadable, recovered = _bag_view(bag, Path(tmp), check=False)
        try:
            msgs, counts = _read_messages(bag, view)
        except _ReadFailure as failure:
            view, unreadable, recovered = _bag_view(bag, Path(tmp), check=True)
            if view == bag:
                raise BagError(bag, failure.problem) from None   # no file to blame
            msgs = None
        if unreadable or recovered:
            warnings.warn(DamagedBagWarning(
                f'{bag}: analysing what is readable: '
                + '; '.join([f"unreadable, left out: {u['file']} ({u['reason']})"
                             for u in unreadable]
                            + [f"recovered {r['messages']} messages of {r['file']}"
                               for r in recovered])), stacklevel=2)
        if msgs is None:
            msgs, counts = _read_messages(bag, view)
    if not msgs['/heli/state']:
        raise BagError(bag, 'required topic is missing or has no message', '/heli/state')

    def _json(topic, m):
        try:
            return json.loads(m.data)
        except json.JSONDecodeError as exc:
            raise BagError(bag, f'invalid JSON ({exc})', topic) from None

    run_info = _json('/heli/run_info', msgs['/heli/run_info'][-1]) \
        if msgs['/heli/run_info'] else None
    sim_status = _json('/heli/sim_status', msgs['/heli/sim_status'][-1]) \
        if msgs['/heli/sim_status'] else None
    tables = {}
    for t, row in _ROWS.items():
        try:
            tables[t] = _dedupe([row(m) for m in msgs[t]]) or None
        except AttributeError as exc:
            raise BagError(bag, f'the message definition differs from interfaces_pkg\'s '
                                f'({exc}): a bag of another version of the graph?', t) from None
    state = tables['/heli/state']
    observers = {}
    for name, topic in (('attitude', '/heli/observer/attitude'),
                        ('position', '/heli/observer/position')):
        if msgs[topic]:
            try:
                observers[name] = _observer_table(msgs[topic])
            except AttributeError as exc:
                raise BagError(bag, f'the message definition differs from interfaces_pkg\'s '
                                    f'({exc})', topic) from None
    t_end = float(state['t_s'][-1])
    if len(state['t_s']) > 1:
        t_end += float(np.median(np.diff(state['t_s'])))
    known = None
    if run_info is not None and isinstance(run_info.get('scenario'), Mapping):
        sc = resolve_scenario(run_info['scenario'], bag, t_end)
        known = sc
    else:
        sc = resolve_scenario(scenario, bag, t_end)
        known = sc if scenario is not None else None
    controller = (run_info or {}).get('controller') or next(
        (o['controller_type'] for o in observers.values() if o['controller_type']), 'unknown')
    coverage = bag_coverage(state, known, sim_status, unreadable, recovered)
    return Run(path=str(bag), controller=str(controller), mode=(run_info or {}).get('mode'),
               scenario=sc, run_info=run_info, sim_status=sim_status, state=state,
               state_estimate=tables['/heli/state_estimate'],
               setpoint=tables['/heli/attitude_setpoint'], reference=tables['/heli/reference'],
               disturbance=tables['/heli/disturbance'], rotor_cmd=tables['/heli/rotor_cmd'],
               observers=observers, counts=counts, coverage=coverage)


def _read_messages(bag: Path, view: Path) -> tuple:
    """Decode the analysed topics of the readable bag directory ``view``: (msgs, counts)."""
    msgs = {t: [] for t in ANALYSED_TOPICS}
    counts = {}
    try:
        with AnyReader([view], default_typestore=make_typestore()) as reader:
            topics = {c.topic: c.msgtype for c in reader.connections}
            if not set(topics) & set(ANALYSED_TOPICS):
                listed = ', '.join(f'{t} ({typ})' for t, typ in sorted(topics.items()))
                raise BagError(bag, f'no /heli/state topic: not a bag of this graph (topics: '
                                    f'{listed or "none"})')
            for conn in reader.connections:
                want = ANALYSED_TOPICS.get(conn.topic)
                if want is not None and conn.msgtype != want:
                    raise BagError(bag, f'has type {conn.msgtype}, expected {want}', conn.topic)
            conns = [c for c in reader.connections if c.topic in ANALYSED_TOPICS
                     and c.topic not in _SKIPPED]
            # conns is never empty here (/heli/state); an empty list would mean "every topic"
            for conn, _t, raw in reader.messages(connections=conns):
                try:
                    msgs[conn.topic].append(reader.deserialize(raw, conn.msgtype))
                except Exception as exc:  # noqa: BLE001 - any decoder failure is a bad bag
                    raise BagError(bag, f'cannot decode a message ({type(exc).__name__}: '
                                        f'{exc})', conn.topic) from None
            counts = {t: i.msgcount for t, i in reader.topics.items()}
    except BagError:
        raise
    except Exception as exc:  # noqa: BLE001 - rosbags raises many kinds on a corrupt file
        raise _ReadFailure(bag, f'cannot read the bag ({type(exc).__name__}: {exc}); '
                                'truncated or corrupt storage file?') from None
    return msgs, counts
