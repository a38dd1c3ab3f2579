"""Batches: scenarios x controllers on the campaign's runner, and their metrics tables.

A batch (``scripts/run_batch.sh``, docs/campaigns.md "Batches") flies each listed scenario as its
file says (its own seed, gains, profile and windows: no draw) with each controller, on the same
Dask runner as a campaign (:func:`heli_sim_pkg.campaign.runner.run_campaign`: one task per
scenario, rows into ``DIR/results.parquet``, resumable), and writes the long table of every
window's metrics (``DIR/metrics.csv``) and a headline per run (``DIR/metrics.md``), both read back
from the campaign table. A :class:`BatchJob` may also carry plant fields (``tau`` sweep) or a
generated gain document (``tuner`` study of scripts/tune_study.py).

No rclpy, no Dask import here (the runner imports distributed when a cluster is used).
"""

from __future__ import annotations

import csv
import hashlib
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional, Sequence

from .spec import CampaignSpec, Run, SpecError, apply_target, profile_label

__all__ = ['BatchJob', 'batch_spec', 'run_batch', 'batch_results', 'batch_tables', 'headline',
           'write_tables']


@dataclass(frozen=True)
class BatchJob:
    """One run of a batch.

    Attributes
    ----------
    scenario : str
        A shipped scenario name or a YAML path.
    controller : str
    gains : str, optional
        A gain set or a file (default: the scenario's ``gains``).
    plant : dict
        Scenario ``plant`` fields set for this run (e.g. ``flapping_time_constant_s``).
    name : str, optional
        The run's ``scenario`` column (default: the scenario's name).
    gains_text : str, optional
        A generated gain document (YAML text) flown instead of a file: ``gains`` then only labels
        it.
    """

    scenario: str
    controller: str
    gains: Optional[str] = None
    plant: dict = field(default_factory=dict)
    name: Optional[str] = None
    gains_text: Optional[str] = None


def _json_default(o):
    return str(o)


def batch_spec(jobs: Sequence[BatchJob], name: str = 'batch', gains_dir=None) -> CampaignSpec:
    """The in-memory campaign spec of ``jobs`` (one :class:`Run` per job, in order).

    Every scenario is loaded and validated, and every gain file resolved, before any run:
    a bad scenario raises its ScenarioError (``<file>: <field>: <reason>``), a bad gain set or
    plant field a SpecError naming the job. ``gains_dir`` holds the files of generated gain
    documents (default: a temporary directory).
    """
    import tempfile

    from feso_smc_controller_pkg.loops import gain_path

    from heli_sim_pkg.world.scenario import load_scenario, scenario_from_dict

    src = f'<{name}>'
    runs = []
    for i, j in enumerate(jobs):
        where = f'jobs[{i}]'
        sc = load_scenario(j.scenario)
        doc = sc.to_dict()
        doc.pop('source_path', None)
        for k, v in (j.plant or {}).items():
            try:
                apply_target(doc, f'plant.{k}', v)
            except ValueError as exc:
                raise SpecError(src, f'{where}.plant.{k}', f'{exc} (scenario {sc.name})') from None
        base_dir = str(Path(sc.source_path).resolve().parent) if sc.source_path else os.getcwd()
        if j.plant:
            sc = scenario_from_dict(doc, f'{src} {where}', base_dir=base_dir)
            doc = sc.to_dict()
            doc.pop('source_path', None)
        label = j.gains or doc['gains']
        if j.gains_text is not None:
            gdir = gains_dir or tempfile.mkdtemp(prefix='heli_batch_gains_')
            os.makedirs(gdir, exist_ok=True)
            gfile = os.path.join(gdir, f'gains_{i:04d}_{j.controller}.yaml')
            with open(gfile, 'w', encoding='utf-8') as fh:
                fh.write(j.gains_text)
            gtext = j.gains_text
        else:
            try:
                gfile = gain_path(label, j.controller)
                with open(gfile, encoding='utf-8') as fh:
                    gtext = fh.read()
            except (ValueError, OSError) as exc:
                raise SpecError(src, f'{where}.gains', f'gain set {label!r} for controller '
                                                       f'{j.controller!r}: {exc}') from None
        prof = doc['plant'].get('profile') or 'ideal'
        shown = j.name or sc.name
        ident = {'scenario': doc, 'controller': j.controller, 'gains': gtext, 'shown': shown}
        h = hashlib.sha1(json.dumps(ident, sort_keys=True, default=_json_default).encode()).hexdigest()
        runs.append(Run(index=i, run_id=f'{i:04d}/{shown}/{j.controller}/{label}', run_hash=h,
                        family=sc.name, label=sc.name, base_scenario=shown,
                        controller=j.controller, gains=label, gains_file=gfile,
                        profile=profile_label(prof), replicate=0, seed=int(doc['seed']),
                        duration_s=None, scenario=doc,
                        params={f'plant_{k}': v for k, v in (j.plant or {}).items()},
                        base_dir=base_dir, gains_text=gtext))
    ctrls = tuple(dict.fromkeys(r.controller for r in runs))
    return CampaignSpec(name=name, description=f'{len(runs)} batch runs', seed=0, replicates=1,
                        controllers=ctrls, gains=tuple(dict.fromkeys(r.gains for r in runs)),
                        profiles=tuple(dict.fromkeys(r.profile for r in runs)),
                        reference_controller=ctrls[0] if ctrls else '', worst_runs=0,
                        runs=tuple(runs),
                        param_columns=tuple(dict.fromkeys(k for r in runs for k in r.params)),
                        families=tuple(dict.fromkeys(r.family for r in runs)), source_path=src,
                        raw={'batch': [{'scenario': j.scenario, 'controller': j.controller,
                                        'gains': j.gains, 'plant': dict(j.plant or {}),
                                        'name': j.name, 'generated_gains': j.gains_text is not None}
                                       for j in jobs]})


def run_batch(jobs, out_dir, scheduler=None, workers=None, progress=True, name='batch'):
    """Run ``jobs`` (BatchJob list, or the :func:`batch_spec` of one) on the campaign runner into
    ``out_dir/results.parquet``; their rows, in job order (a resumed batch runs only the jobs not
    in the table).

    ``scheduler``/``workers`` as :func:`~heli_sim_pkg.campaign.runner.run_campaign` (``workers=0``:
    a plain loop in this process). A run that fails is a row (``status`` error), not an
    exception; no preflight (the batch's tables show the error per run, as before)."""
    from .runner import read_table, run_campaign
    spec = jobs if isinstance(jobs, CampaignSpec) else batch_spec(
        jobs, name=name, gains_dir=str(Path(out_dir) / 'gains'))
    run_campaign(spec, out_dir, scheduler=scheduler, workers=workers, progress=progress,
                 check=False)
    by_id = {r['run_id']: r for r in read_table(out_dir).to_pylist()}
    return [by_id[r.run_id] for r in spec.runs]


def _nan(o):
    """The metrics of a row's ``metrics_json`` with JSON's null back to NaN."""
    if isinstance(o, dict):
        return {k: _nan(v) for k, v in o.items()}
    if isinstance(o, list):
        return [_nan(v) for v in o]
    return math.nan if o is None else o


_AXES = ('roll', 'pitch', 'yaw', 'x', 'y', 'z')
_ERRORS = ('attitude_deg', 'position_m')


def _ordered(d, first):
    """``d`` with the keys of ``first`` first (in that order), then the others sorted."""
    keys = [k for k in first if k in d] + sorted(k for k in d if k not in first)
    return {k: d[k] for k in keys}


def _in_run_order(metrics, windows):
    """A run's metrics in the order the run computed them: the table's ``metrics_json`` is
    written with sorted keys; the run's order is its scenario's windows (as loaded), then the
    errors of tracking_errors (attitude, position), then the axes (roll, pitch, yaw / x, y, z)."""
    return {w: {e: _ordered(axes, _AXES) for e, axes in _ordered(m, _ERRORS).items()}
            for w, m in _ordered(metrics, windows).items()}


def batch_results(rows, runs):
    """Result dicts of campaign rows (``scenario``, ``controller``, ``gains``, ``diverged``,
    ``rtf``, ``metrics``; or ``error``), the input of :func:`write_tables`; ``runs`` are the
    rows' Runs (the spec's, in the same order: their scenarios give the windows' order)."""
    out = []
    for r, run in zip(rows, runs):
        if r['run_id'] != run.run_id:
            raise ValueError(f'batch_results: row {r["run_id"]!r} against run {run.run_id!r}')
        base = {'scenario': r['scenario'], 'controller': r['controller'], 'gains': r['gains']}
        if r['status'] in ('error', 'lost'):
            out.append(dict(base, error=r['error']))
            continue
        out.append(dict(base, diverged=r['diverged_reason'], rtf=r['real_time_factor'],
                        end_s=r['sim_time_s'],
                        metrics=_in_run_order(_nan(json.loads(r['metrics_json'])['metrics']),
                                              list(run.scenario.get('windows') or ()))))
    return out


def batch_tables(jobs, out_dir, scheduler=None, workers=None, progress=True, name='batch'):
    """:func:`run_batch` then :func:`write_tables`: ``out_dir/results.parquet``,
    ``metrics.csv`` and ``metrics.md``; returns the markdown lines."""
    spec = batch_spec(jobs, name=name, gains_dir=str(Path(out_dir) / 'gains'))
    rows = run_batch(spec, out_dir, scheduler=scheduler, workers=workers, progress=progress)
    return write_tables(batch_results(rows, spec.runs), out_dir)


def headline(metrics):
    """The (window, error, statistic) a run is judged by, from its own windows (any scenario):
    position max error over the run when it tracks positions, else attitude max error in the
    `disturbance` window, else attitude peak-to-peak in the `payload` window."""
    pos = metrics.get('evaluation', {}).get('position_m', {})
    if pos and all(math.isfinite(v['max_abs']) for v in pos.values()):
        return 'evaluation', 'position_m', 'max_abs'
    if 'disturbance' in metrics:
        return 'disturbance', 'attitude_deg', 'max_abs'
    if 'payload' in metrics:
        return 'payload', 'attitude_deg', 'ptp'
    return 'evaluation', 'attitude_deg', 'max_abs'


def _fmt(x):
    return 'nan' if x is None or (isinstance(x, float) and not math.isfinite(x)) else f'{x:.4g}'


def write_tables(results, out_dir):
    """metrics.csv (long form) and metrics.md (headline per run); returns the md lines."""
    os.makedirs(out_dir, exist_ok=True)
    rows = []
    for r in results:
        for w, m in (r.get('metrics') or {}).items():
            for e, axes in m.items():
                for a, v in axes.items():
                    rows.append([r['scenario'], r['controller'], r['gains'], r.get('diverged') or '',
                                 w, e, a, v['max_abs'], v['rms'], v['ptp'], v['drift']])
    with open(os.path.join(out_dir, 'metrics.csv'), 'w', newline='', encoding='utf-8') as fh:
        wr = csv.writer(fh)
        wr.writerow(['scenario', 'controller', 'gains', 'diverged', 'window', 'error', 'axis',
                     'max_abs', 'rms', 'ptp', 'drift'])
        wr.writerows(rows)
    md = ['| scenario | controller | gains | diverged | headline (window, error, stat) | '
          'axis 1 | axis 2 | axis 3 | RTF |', '| --- | --- | --- | --- | --- | --- | --- | --- | --- |']
    for r in results:
        if 'error' in r:
            md.append(f"| {r['scenario']} | {r['controller']} | {r['gains']} | ERROR {r['error']} |"
                      ' | | | | |')
            continue
        w, e, st = headline(r['metrics'])
        ax = r['metrics'].get(w, {}).get(e, {})
        vals = [f"{a} {_fmt(v[st])}" for a, v in ax.items()]
        vals += [''] * (3 - len(vals))
        md.append(f"| {r['scenario']} | {r['controller']} | {os.path.basename(r['gains'])} | "
                  f"{(r.get('diverged') or 'no').replace('|', chr(92) + '|')} | {w}, {e}, {st} | "
                  f"{' | '.join(vals)} | {r['rtf']:.1f} |")
    with open(os.path.join(out_dir, 'metrics.md'), 'w', encoding='utf-8') as fh:
        fh.write('\n'.join(md) + '\n')
    return md
