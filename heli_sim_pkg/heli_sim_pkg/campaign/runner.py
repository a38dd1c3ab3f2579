"""Campaign runner: one row per run, on Dask (or a plain loop), resumable, into Parquet.

A run is a pure function of its :class:`~heli_sim_pkg.campaign.spec.Run` (drawn scenario,
controller, gain file, profile) returning one row (:func:`run_one`); the scheduler only
schedules (``client.map`` + ``as_completed``, one task per draw: :func:`draw_chunks`). Rows
land on disk as they arrive, one small Parquet file per task (per row in the plain loop) in
``DIR/parts/`` (written to a temporary name, then renamed: a killed driver leaves whole files
only), and are merged, sorted by ``run_index``, into
``DIR/results.parquet`` at the end (and when interrupted). A resumed campaign skips every
``run_id`` already in the table or the parts; a row of a run lost with its worker
(``status == 'lost'``) is run again.

No rclpy. Dask (``distributed``) is imported only when a cluster is used.
"""

from __future__ import annotations

import json
import logging
import math
import os
import sys
import tempfile
import time
import uuid
from pathlib import Path
from typing import Callable, Optional

import numpy as np

from .spec import CampaignSpec, Run, load_spec

__all__ = ['run_one', 'run_many', 'draw_chunks', 'run_campaign', 'preflight', 'read_table',
           'table_schema', 'METRIC_COLUMNS', 'IDENTITY_COLUMNS', 'VOLATILE_COLUMNS', 'CHANNELS', 'AXES_ATT', 'AXES_POS']

AXES_ATT = ('roll', 'pitch', 'yaw')
AXES_POS = ('x', 'y', 'z')
CHANNELS = ('collective', 'lon', 'lat', 'tail')
ACTIVITY_FIELDS = ('tv_per_s', 'at_limit_fraction', 'at_rate_limit_fraction', 'hf_power_fraction')
STATS = ('max_abs', 'rms', 'ptp')

IDENTITY_COLUMNS = (('run_index', 'int64'), ('run_id', 'string'), ('run_hash', 'string'),
                    ('campaign', 'string'), ('family', 'string'), ('scenario', 'string'),
                    ('label', 'string'), ('controller', 'string'), ('gains', 'string'),
                    ('gains_file', 'string'), ('profile', 'string'), ('replicate', 'int64'),
                    ('seed', 'int64'), ('duration_s', 'float64'), ('window', 'string'))
STATUS_COLUMNS = (('status', 'string'), ('diverged', 'bool'), ('diverged_reason', 'string'),
                  ('error', 'string'), ('sim_time_s', 'float64'), ('wall_time_s', 'float64'),
                  ('cpu_time_s', 'float64'), ('real_time_factor', 'float64'),
                  ('crashed', 'bool'), ('crash_time_s', 'float64'), ('impact_speed_m_s', 'float64'),
                  ('crash_descent_rate_m_s', 'float64'), ('crash_roll_deg', 'float64'),
                  ('crash_pitch_deg', 'float64'))
_NO_CRASH = {'crashed': False, 'crash_time_s': math.nan, 'impact_speed_m_s': math.nan,
             'crash_descent_rate_m_s': math.nan, 'crash_roll_deg': math.nan,
             'crash_pitch_deg': math.nan}


def _crash_columns(crash):
    """The crash columns of a row (a ground contact record or None)."""
    if not crash:
        return dict(_NO_CRASH)
    return {'crashed': True, 'crash_time_s': float(crash['t_s']),
            'impact_speed_m_s': float(crash['impact_speed_m_s']),
            'crash_descent_rate_m_s': float(crash['descent_rate_m_s']),
            'crash_roll_deg': float(crash['roll_deg']), 'crash_pitch_deg': float(crash['pitch_deg'])}
METRIC_COLUMNS = tuple(
    [(f'attitude_{s}_error_deg_{a}', 'float64') for s in STATS for a in AXES_ATT]
    + [(f'position_{s}_error_m_{a}', 'float64') for s in STATS for a in AXES_POS]
    + [(f'{f}_{ch}', 'float64') for f in ACTIVITY_FIELDS for ch in CHANNELS]
    + [('tv_per_s_sum', 'float64'), ('metrics_json', 'string'), ('scenario_json', 'string')])
VOLATILE_COLUMNS = ('wall_time_s', 'cpu_time_s', 'real_time_factor')
"""Columns that differ between two runs of the same spec (everything else is bit-identical)."""


def table_schema(param_columns=(), param_types=None):
    """The pyarrow schema of a campaign table (identity, drawn parameters, status, metrics)."""
    import pyarrow as pa
    types = {'int64': pa.int64(), 'string': pa.string(), 'float64': pa.float64(),
             'bool': pa.bool_()}
    param_types = param_types or {}
    fields = [pa.field(n, types[t]) for n, t in IDENTITY_COLUMNS]
    fields += [pa.field(n, types[param_types.get(n, 'float64')]) for n in param_columns]
    fields += [pa.field(n, types[t]) for n, t in STATUS_COLUMNS + METRIC_COLUMNS]
    return pa.schema(fields)


def _param_types(spec: CampaignSpec):
    out = {}
    for r in spec.runs:
        for k, v in r.params.items():
            out.setdefault(k, 'string' if isinstance(v, str) else 'float64')
    return out


def _f(v):
    return float('nan') if v is None else float(v)


def _base_row(run: Run, campaign: str):
    row = {'run_index': run.index, 'run_id': run.run_id, 'run_hash': run.run_hash,
           'campaign': campaign, 'family': run.family, 'scenario': run.base_scenario,
           'label': run.label, 'controller': run.controller, 'gains': run.gains,
           'gains_file': run.gains_file, 'profile': run.profile, 'replicate': run.replicate,
           'seed': run.seed,
           'duration_s': float(run.duration_s if run.duration_s is not None
                               else run.scenario['duration_s']),
           'window': run.window}
    row.update(run.params)
    for n, t in METRIC_COLUMNS:
        row[n] = float('nan') if t == 'float64' else None
    row['scenario_json'] = json.dumps(run.scenario, sort_keys=True)
    return row


def _json_clean(o):
    if isinstance(o, dict):
        return {str(k): _json_clean(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_json_clean(v) for v in o]
    if isinstance(o, (np.floating, float)):
        x = float(o)
        return x if math.isfinite(x) else None
    if isinstance(o, np.integer):
        return int(o)
    return o


def _same_file(path, text):
    try:
        with open(path, encoding='utf-8') as fh:
            return fh.read() == text
    except OSError:
        return False


def run_one(run: Run, campaign: str = '') -> dict:
    """Run one campaign run in process; its row (never raises: a failure is a row).

    Parameters
    ----------
    run : Run
    campaign : str
        The campaign's name (a column).

    Returns
    -------
    dict
        Column -> value (see :func:`table_schema`). ``status`` is ``ok``, ``diverged`` (the
        simulator left its envelope: metrics cover the flown part), ``crashed`` (the skids
        touched the ground: ``crash_*`` columns; metrics cover the flown part) or ``error``
        (``error`` holds the exception).
    """
    from heli_sim_pkg.run.inprocess import run_scenario
    from heli_sim_pkg.world.scenario import scenario_from_dict

    t0 = time.perf_counter()
    c0 = time.process_time()
    row = _base_row(run, campaign)
    tmp = None
    try:
        sc = scenario_from_dict(run.scenario, run.run_id, base_dir=run.base_dir)
        gains = run.gains_file
        if run.gains_text and not _same_file(gains, run.gains_text):
            fd, tmp = tempfile.mkstemp(prefix='heli_gains_', suffix='.yaml')
            with os.fdopen(fd, 'w', encoding='utf-8') as fh:
                fh.write(run.gains_text)
            gains = tmp
        res = run_scenario(sc, run.controller, gains=gains, duration_s=run.duration_s)
    except Exception as exc:  # noqa: BLE001 - a failed run is a row with its reason
        row.update(status='error', diverged=False, diverged_reason=None,
                   error=f'{type(exc).__name__}: {exc}', sim_time_s=0.0,
                   wall_time_s=time.perf_counter() - t0, cpu_time_s=time.process_time() - c0,
                   real_time_factor=0.0, **_NO_CRASH)
        return row
    finally:
        if tmp is not None:
            os.unlink(tmp)
    ev = res.metrics.get(run.window, {})
    for err, axes, unit in (('attitude', AXES_ATT, 'deg'), ('position', AXES_POS, 'm')):
        m = ev.get(f'{err}_{unit}', {})
        for s in STATS:
            for a in axes:
                row[f'{err}_{s}_error_{unit}_{a}'] = _f(m.get(a, {}).get(s))
    act = getattr(res, 'command_activity', None) or {}
    run_act = ((act.get('windows') or {}).get(run.window) if run.window != 'evaluation'
               else act.get('run')) or {}
    for f in ACTIVITY_FIELDS:
        for ch in CHANNELS:
            row[f'{f}_{ch}'] = _f((run_act.get(ch) or {}).get(f))
    row['tv_per_s_sum'] = float(sum(row[f'tv_per_s_{ch}'] for ch in CHANNELS))
    row['metrics_json'] = json.dumps(_json_clean({'metrics': res.metrics, 'command_activity': act,
                                                  'fault_counts': res.fault_counts,
                                                  'sim_counters': res.sim_counters}),
                                     sort_keys=True)
    sim_t = float(res.t_s[-1]) if len(res.t_s) else 0.0
    wall = time.perf_counter() - t0
    crash = getattr(res, 'crashed', None)
    row.update(status='crashed' if crash else 'diverged' if res.diverged else 'ok',
               diverged=bool(res.diverged),
               diverged_reason=res.diverged, error=None, sim_time_s=sim_t, wall_time_s=wall,
               cpu_time_s=time.process_time() - c0,
               real_time_factor=sim_t / wall if wall > 0 else 0.0, **_crash_columns(crash))
    return row


def preflight(spec: CampaignSpec, runs=None):
    """Build every distinct (scenario entry, controller, gain file, profile) once, flying zero
    seconds: a set-up error (a gain file that does not load, a profile that does not fit the
    scenario's rates) is refused before any run.

    Raises
    ------
    SpecError
        ``<spec>: <field>: <reason>`` naming the run.
    """
    from heli_sim_pkg.run.inprocess import run_scenario
    from heli_sim_pkg.world.scenario import scenario_from_dict

    from .spec import SpecError
    seen = set()
    for r in (spec.runs if runs is None else runs):
        key = (r.label, r.controller, r.gains_file, r.profile)
        if key in seen:
            continue
        seen.add(key)
        try:
            sc = scenario_from_dict(r.scenario, r.run_id, base_dir=r.base_dir)
            run_scenario(sc, r.controller, gains=r.gains_file, duration_s=0.0)
        except Exception as exc:  # noqa: BLE001 - any set-up error refuses the campaign
            fld = ('profiles' if 'profile' in str(exc) else 'gains' if 'gain' in str(exc).lower()
                   else 'scenarios')
            raise SpecError(spec.source_path, fld, f'run {r.run_id} cannot start: '
                                                   f'{type(exc).__name__}: {exc}') from None


def _lost_row(run: Run, campaign: str, exc) -> dict:
    row = _base_row(run, campaign)
    row.update(status='lost', diverged=False, diverged_reason=None,
               error=f'worker lost: {type(exc).__name__}: {exc}', sim_time_s=0.0,
               wall_time_s=0.0, cpu_time_s=0.0, real_time_factor=0.0, **_NO_CRASH)
    return row


# --------------------------------------------------------------------------------------
# the table on disk
# --------------------------------------------------------------------------------------

def read_table(out_dir):
    """The campaign table of ``out_dir``: results.parquet plus any unmerged parts (pyarrow
    Table, one row per run_id, sorted by run_index), or None if there is nothing yet."""
    import pyarrow as pa
    import pyarrow.parquet as pq
    out_dir = Path(out_dir)
    tabs = []
    res = out_dir / 'results.parquet'
    if res.is_file():
        tabs.append(pq.read_table(res))
    parts = sorted((out_dir / 'parts').glob('*.parquet')) if (out_dir / 'parts').is_dir() else []
    tabs += [pq.read_table(p) for p in parts]
    if not tabs:
        return None
    t = pa.concat_tables(tabs, promote_options='default')
    return _dedupe(t)


def _dedupe(t):
    """One row per run_id: a row that is not ``lost`` wins, then the last one."""
    import pyarrow as pa
    ids = t.column('run_id').to_pylist()
    status = t.column('status').to_pylist()
    keep = {}
    for i, (rid, st) in enumerate(zip(ids, status)):
        j = keep.get(rid)
        if j is None or status[j] == 'lost' or st != 'lost':
            keep[rid] = i
    idx = sorted(keep.values(), key=lambda i: t.column('run_index')[i].as_py())
    return t.take(pa.array(idx, type=pa.int64()))


def _write_atomic(table, path: Path):
    import pyarrow.parquet as pq
    tmp = path.with_name(f'.{path.name}.{os.getpid()}.tmp')
    pq.write_table(table, tmp)
    os.replace(tmp, path)


def _merge(out_dir: Path, schema):
    """Fold the parts into results.parquet (atomic), then delete the merged parts."""
    t = read_table(out_dir)
    if t is None:
        return None
    t = t.cast(schema) if t.schema.names == schema.names else t
    _write_atomic(t, out_dir / 'results.parquet')
    pdir = out_dir / 'parts'
    if pdir.is_dir():
        for p in pdir.glob('*.parquet'):
            p.unlink()
    return t


def _check_existing(spec: CampaignSpec, table):
    """Refuse a directory that holds rows of another spec (same run_id, other definition)."""
    if table is None:
        return set()
    by_id = {r.run_id: r for r in spec.runs}
    done = set()
    for rid, h, st in zip(table.column('run_id').to_pylist(), table.column('run_hash').to_pylist(),
                          table.column('status').to_pylist()):
        r = by_id.get(rid)
        if r is None:
            raise ValueError(f'results: the table holds run {rid!r}, which is not in spec '
                             f'{spec.source_path}: use another --out')
        if r.run_hash != h:
            raise ValueError(f'results: run {rid!r} in the table was made with another definition '
                             f'(the spec, a scenario or a gain file changed): use another --out')
        if st != 'lost':
            done.add(rid)
    return done


# --------------------------------------------------------------------------------------
# scheduling
# --------------------------------------------------------------------------------------

def _open_client(scheduler, workers):
    """(client, close) for ``scheduler``: a distributed.Client, an address, or None (a
    LocalCluster of ``workers`` processes, default all cores, one thread each)."""
    from distributed import Client, LocalCluster
    if scheduler is not None and not isinstance(scheduler, str):
        return scheduler, lambda: None
    if scheduler:
        client = Client(scheduler)
        return client, client.close
    n = int(workers) if workers else (os.cpu_count() or 1)
    cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                           dashboard_address=':0', silence_logs=logging.ERROR)
    client = Client(cluster)

    def close():
        client.close()
        cluster.close()
    return client, close


def run_campaign(spec, out_dir, scheduler=None, workers=None, progress=True,
                 on_row: Optional[Callable[[dict], None]] = None, check=True):
    """Run a campaign (or the runs of it not yet in ``out_dir``); the path of results.parquet.

    Parameters
    ----------
    spec : CampaignSpec or str
        A validated spec, or a shipped name / a path for :func:`load_spec`.
    out_dir : path
        Where ``results.parquet`` (and ``parts/``, ``campaign.json``) live; created.
    scheduler : None, 'serial', str or distributed.Client
        None: a ``distributed.LocalCluster`` of ``workers`` processes (default all cores);
        ``'serial'``: a plain loop in this process (no Dask); ``tcp://HOST:PORT``: an existing
        Dask scheduler (its workers must import heli_sim_pkg); a Client: used as is.
    workers : int, optional
        Size of the local cluster (``0`` = serial).
    progress : bool
        A tqdm progress bar on stderr.
    on_row : callable, optional
        Called with each row as it is written (monitoring, tests).
    check : bool
        :func:`preflight` first (every distinct set-up built once, zero seconds flown, in this
        process): a run that cannot start refuses the campaign before any run.

    Returns
    -------
    pathlib.Path
        ``out_dir/results.parquet``.

    Raises
    ------
    SpecError
        The spec is invalid, or a run cannot start (before any run).
    ValueError
        ``out_dir`` holds rows of a different spec.
    KeyboardInterrupt
        After the finished rows are merged into the table (resume with the same call).
    """
    import pyarrow as pa
    if not isinstance(spec, CampaignSpec):
        spec = load_spec(spec)
    out_dir = Path(out_dir)
    schema = table_schema(spec.param_columns, _param_types(spec))
    done = _check_existing(spec, read_table(out_dir))
    todo = [r for r in spec.runs if r.run_id not in done]
    if check:
        preflight(spec, todo)
    (out_dir / 'parts').mkdir(parents=True, exist_ok=True)
    with open(out_dir / 'campaign.json', 'w', encoding='utf-8') as fh:
        json.dump({'name': spec.name, 'description': spec.description,
                   'source_path': spec.source_path, 'runs': len(spec.runs),
                   'controllers': list(spec.controllers), 'gains': list(spec.gains),
                   'profiles': list(spec.profiles), 'families': list(spec.families),
                   'reference_controller': spec.reference_controller,
                   'worst_runs': spec.worst_runs, 'spec': spec.raw}, fh, indent=1, default=str)
    msg = (f'campaign {spec.name}: {len(spec.runs)} runs, {len(done)} already in the table, '
           f'{len(todo)} to run')
    print(msg, file=sys.stderr, flush=True)

    def write(rows):
        tab = pa.Table.from_pylist(rows, schema=schema)
        first = rows[0]
        _write_atomic(tab, out_dir / 'parts' / f'{first["run_index"]:06d}-{first["run_hash"][:10]}.parquet')
        if on_row is not None:
            for row in rows:
                on_row(row)

    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(spec.runs), initial=len(done), desc=spec.name, unit='run',
                   file=sys.stderr, dynamic_ncols=True)
    n_div = n_crash = n_err = 0

    def tick(row):
        nonlocal n_div, n_crash, n_err
        n_div += row['status'] == 'diverged'
        n_crash += row['status'] == 'crashed'
        n_err += row['status'] in ('error', 'lost')
        if bar is not None:
            bar.set_postfix(diverged=n_div, crashed=n_crash, failed=n_err, refresh=False)
            bar.update(1)

    serial = scheduler == 'serial' or (scheduler is None and workers is not None and int(workers) == 0)
    try:
        if not todo:
            pass
        elif serial:
            for r in todo:
                row = run_one(r, spec.name)
                write([row])
                tick(row)
        else:
            _run_dask(spec, todo, scheduler, workers, write, tick)
    finally:
        if bar is not None:
            bar.close()
        _merge(out_dir, schema)
    return out_dir / 'results.parquet'


def run_many(runs, campaign: str = '') -> list:
    """:func:`run_one` of each run, in order (one Dask task: a draw's runs together)."""
    return [run_one(r, campaign) for r in runs]


def draw_chunks(todo, n_workers):
    """``todo`` in chunks, one per draw: the runs of a (family, label, replicate) fly the same
    drawn scenario (every controller, gain set and profile: a profile changes the aircraft, not
    the reference or the disturbance tables), so one task on one worker computes its per-step
    tables once (heli_sim_pkg.run.inprocess keeps them) and writes one part file. The runs of a
    draw need not be consecutive (the spec's order puts the profiles innermost, so with two
    profiles a draw's runs alternate with another key); each chunk keeps them in ``todo``'s
    order, and the chunks come in the order of their first run. A chunk has at most
    ceil(len(todo) / (2 n_workers)) runs, so every worker gets at least two chunks."""
    cap = max(1, math.ceil(len(todo) / (2 * max(1, n_workers))))
    draws = {}
    for r in todo:
        draws.setdefault((r.family, r.label, r.replicate), []).append(r)
    return [runs[i:i + cap] for runs in draws.values() for i in range(0, len(runs), cap)]


def _run_dask(spec, todo, scheduler, workers, write, tick):
    from distributed import as_completed
    client, close = _open_client(scheduler, workers)
    token = uuid.uuid4().hex[:8]
    futures = []
    try:
        chunks = draw_chunks(todo, sum(client.nthreads().values()))
        keys = [f'heli-runs-{token}-{c[0].index}' for c in chunks]
        futures = client.map(run_many, chunks, campaign=spec.name, key=keys, pure=False)
        by_key = {f.key: c for f, c in zip(futures, chunks)}
        for fut in as_completed(futures):
            try:
                rows = fut.result()
            except Exception as exc:  # noqa: BLE001 - KilledWorker, lost scheduler: lost rows
                rows = [_lost_row(r, spec.name, exc) for r in by_key[fut.key]]
            write(rows)
            for row in rows:
                tick(row)
            fut.release()
    finally:
        for f in futures:
            if not f.done():
                f.cancel()
        close()
