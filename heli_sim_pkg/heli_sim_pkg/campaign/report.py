"""Campaign report: ``DIR/report.md`` and ``DIR/figures/*.png`` from ``DIR/results.parquet``.

Per scenario family (docs/campaigns.md, "Report"):

- the headline error of a run: the largest position max |error| over x, y, z (m) when the family
  tracks positions, else the largest attitude max |error| over roll, pitch, yaw (deg), in the
  window of the metric columns; the effort: ``tv_per_s_sum`` (rad/s, total variation per second of
  the four blade-pitch commands, summed);
- distributions per variant (controller, gain set, profile): box plots of error and effort;
- paired comparisons against the reference controller on the same draws (same scenario label,
  replicate, gain-set label and profile): median of the ratio error_c / error_ref with a
  bootstrap 95 % interval (percentile method, 2000 resamples, seeded), and the win rate (share of
  pairs where c has the smaller error; ties count half). A diverged or crashed run (the skids
  touched the ground) counts as an infinite error (it loses to any run that stayed up; two such
  runs tie and give no ratio);
- divergence and crash rates, failed runs with their reasons;
- the worst runs per family and controller, each written as a scenario file
  (``DIR/worst/*.yaml``) that reproduces it.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import yaml

from .runner import AXES_ATT, AXES_POS, CHANNELS, read_table

__all__ = ['write_report', 'paired_comparison', 'bootstrap_median_ci', 'headline_error',
           'control_error']

N_BOOT = 2000
BOOT_SEED = 20261215


def bootstrap_median_ci(x, n_boot=N_BOOT, seed=BOOT_SEED, level=0.95):
    """(median, low, high) of ``x`` with a percentile bootstrap interval; NaN if empty."""
    x = np.asarray([v for v in x if not np.isnan(v)], float)
    if x.size == 0:
        return math.nan, math.nan, math.nan
    rng = np.random.default_rng(seed)
    idx = rng.integers(0, x.size, size=(n_boot, x.size))
    with np.errstate(invalid='ignore'):       # infinite ratios (a diverged run) are ranks
        meds = np.sort(np.median(x[idx], axis=1))
        med = float(np.median(x))
    a = (1.0 - level) / 2.0
    lo = meds[int(math.floor(a * (n_boot - 1)))]
    hi = meds[int(math.ceil((1 - a) * (n_boot - 1)))]
    return med, float(lo), float(hi)


def headline_error(row, position: bool):
    """Headline error of a row (inf if it diverged or failed; see the module docstring)."""
    if row['status'] != 'ok':
        return math.inf
    keys = ([f'position_max_abs_error_m_{a}' for a in AXES_POS] if position
            else [f'attitude_max_abs_error_deg_{a}' for a in AXES_ATT])
    return _largest([row[k] for k in keys])


def _largest(vals):
    """The largest of the per-axis values that are there (not None, not NaN); NaN if none."""
    vals = [v for v in vals if v is not None and not math.isnan(v)]
    return max(vals) if vals else math.nan


def control_error(row):
    """The attitude *control* error of a row: the largest max |estimate - setpoint| over roll,
    pitch, yaw (deg) in the row's window (``metrics_json``'s ``attitude_control_deg``; docs/
    analysis.md, "Control error and estimation error"). inf if the run did not end ok, NaN when
    the row has none (a table written before the eighth session)."""
    if row['status'] != 'ok':
        return math.inf
    try:
        m = json.loads(row['metrics_json'])['metrics'][row['window']]['attitude_control_deg']
    except (KeyError, TypeError, ValueError):
        return math.nan
    return _largest([v.get('max_abs') for v in m.values()])


def _crash_text(row):
    """'crashed: t = .. s, impact .. m/s, roll .., pitch ..' of a crashed row."""
    return (f"crashed: t = {row.get('crash_time_s', math.nan):.2f} s, impact "
            f"{row.get('impact_speed_m_s', math.nan):.2f} m/s, roll "
            f"{row.get('crash_roll_deg', math.nan):.1f} deg, pitch "
            f"{row.get('crash_pitch_deg', math.nan):.1f} deg")


def paired_comparison(err_c, err_ref):
    """Ratios, median ratio with bootstrap CI, win rate, pair count of two aligned lists."""
    ratios, wins = [], []
    for a, b in zip(err_c, err_ref):
        if math.isnan(a) or math.isnan(b):
            continue
        if math.isinf(a) and math.isinf(b):
            wins.append(0.5)
            continue
        wins.append(1.0 if a < b else 0.5 if a == b else 0.0)
        ratios.append(math.inf if (math.isinf(a) or b == 0) else a / b if not math.isinf(b) else 0.0)
    med, lo, hi = bootstrap_median_ci(ratios)
    return {'pairs': len(wins), 'median_ratio': med, 'ci_low': lo, 'ci_high': hi,
            'win_rate': float(np.mean(wins)) if wins else math.nan}


def _fmt(x, nd=3):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return '—'
    if isinstance(x, float) and math.isinf(x):
        return '∞'
    return f'{x:.{nd}g}'


def _esc(s):
    return str(s).replace('|', '\\|').replace('\n', ' ')


def _write_worst(row, path: Path, campaign):
    """Scenario file reproducing ``row``; returns (path, note)."""
    doc = json.loads(row['scenario_json'])
    dur = row['duration_s']
    note = ''
    name = path.stem
    if dur is not None and not math.isnan(dur) and dur < doc['duration_s']:
        note = f' (the campaign flew the first {dur:g} s: add --duration {dur:g})'
    doc['name'] = name
    doc['description'] = (f"Worst run of campaign {campaign}: {row['run_id']} "
                          f"({row['controller']}, gains {row['gains']}, profile {row['profile']})")
    doc.pop('source_path', None)
    order = ('name', 'description', 'duration_s', 'mode', 'trajectory', 'disturbances',
             'initial_state', 'gains', 'plant', 'rates', 'seed', 'windows')
    doc = {k: doc[k] for k in order if k in doc} | {k: v for k, v in doc.items() if k not in order}
    head = (f"# Reproduces run {row['run_id']} of campaign {campaign}{note}.\n"
            f"# In process: python scripts/run_inprocess.py --scenario {path} "
            f"--controller {row['controller']}\n"
            f"# Node graph: scripts/run_experiment.sh --scenario {path} "
            f"--controller {row['controller']}\n")
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, 'w', encoding='utf-8') as fh:
        fh.write(head)
        yaml.safe_dump(doc, fh, sort_keys=False, default_flow_style=None, width=100)
    return path, note


def _box(ax, data, labels, title, ylabel):
    finite = [[v for v in d if np.isfinite(v)] for d in data]
    ax.boxplot([f if f else [np.nan] for f in finite], showfliers=True)
    ax.set_xticks(range(1, len(labels) + 1))
    ax.set_xticklabels(labels, rotation=20, ha='right', fontsize=8)
    allv = [v for f in finite for v in f if v > 0]
    if allv and max(allv) / max(min(allv), 1e-12) > 30:
        ax.set_yscale('log')
    ax.set_title(title, fontsize=9)
    ax.set_ylabel(ylabel)
    ax.grid(True, alpha=0.3)


def write_report(out_dir, spec=None, figures=True):
    """Write ``out_dir/report.md`` (+ figures, worst-run scenario files) and ``report.html``
    (the same page with the figures inlined, heli_sim_pkg.analysis.html_report); return the
    Markdown report's path.

    Parameters
    ----------
    out_dir : path
        A campaign directory (``results.parquet``, ``campaign.json``).
    spec : CampaignSpec, optional
        Only for the reference controller and the number of worst runs (default: campaign.json).
    figures : bool
        Draw the box plots (matplotlib, Agg).
    """
    out_dir = Path(out_dir)
    table = read_table(out_dir)
    if table is None:
        raise FileNotFoundError(f'{out_dir}: no results.parquet (run the campaign first)')
    meta = {}
    if (out_dir / 'campaign.json').is_file():
        meta = json.loads((out_dir / 'campaign.json').read_text(encoding='utf-8'))
    rows = table.to_pylist()
    name = spec.name if spec is not None else meta.get('name', rows[0]['campaign'])
    ctrls = list(spec.controllers) if spec is not None else meta.get('controllers') or \
        sorted({r['controller'] for r in rows})
    ref = spec.reference_controller if spec is not None else meta.get('reference_controller',
                                                                       ctrls[0])
    n_worst = spec.worst_runs if spec is not None else int(meta.get('worst_runs', 3))
    families = list(spec.families) if spec is not None else meta.get('families') or \
        sorted({r['family'] for r in rows})
    param_cols = [c for c in table.column_names if c.startswith('param_')]
    n_expected = meta.get('runs', len(rows))

    status = {}
    for r in rows:
        status[r['status']] = status.get(r['status'], 0) + 1
    sim_s = sum(r['sim_time_s'] or 0.0 for r in rows)
    wall_s = sum(r['wall_time_s'] or 0.0 for r in rows)
    md = [f'# Campaign {name}', '']
    if meta.get('description'):
        md += [meta['description'], '']
    md += [f'Spec: `{meta.get("source_path", "?")}`. Table: `results.parquet` '
           f'({len(rows)} of {n_expected} runs; '
           + ', '.join(f'{k} {v}' for k, v in sorted(status.items())) + ').',
           f'Simulated {sim_s:.0f} s in {wall_s:.0f} s of run time (sum over runs).', '',
           'How to read: the headline error of a run is its largest max |error| over the axes '
           '(position in m when the family tracks positions, else attitude in deg) in the '
           'window of the metric columns; the effort is `tv_per_s_sum` (rad/s: total variation '
           'per second of the four blade-pitch commands, summed). Paired comparisons use the '
           'same draws (scenario, replicate, gain set, profile) for both controllers: the ratio '
           f'is error(controller) / error({ref}) (< 1: better than {ref}), with a bootstrap 95 % '
           'interval of its median; a diverged or crashed (ground contact) run counts as an '
           'infinite error. '
           'See docs/campaigns.md.', '']
    fig_dir = out_dir / 'figures'
    worst_dir = out_dir / 'worst'
    if worst_dir.is_dir():
        for p in worst_dir.glob('*.yaml'):
            p.unlink()
    head_len = len(md)
    summary = []          # (family, controller, gains, profile, error cmp, divergence rate)
    for fam in families:
        frows = [r for r in rows if r['family'] == fam]
        if not frows:
            continue
        position = any(r['position_max_abs_error_m_x'] is not None
                       and not math.isnan(r['position_max_abs_error_m_x']) for r in frows
                       if r['status'] == 'ok')
        unit = 'm (position)' if position else 'deg (attitude)'
        for r in frows:
            r['_err'] = headline_error(r, position)
            r['_eff'] = r['tv_per_s_sum'] if r['status'] == 'ok' else math.nan
        variants = []
        for r in frows:
            v = (r['controller'], r['gains'], r['profile'])
            if v not in variants:
                variants.append(v)
        variants.sort(key=lambda v: (ctrls.index(v[0]) if v[0] in ctrls else 99, v[1], v[2]))
        scen = sorted({r['scenario'] for r in frows})
        win = sorted({r['window'] for r in frows})
        md += [f'## Family `{fam}`', '',
               f'Scenarios: {", ".join(scen)}; window {", ".join(win)}; headline error in {unit}.',
               '']
        md += ['| controller | gains | profile | runs | diverged | crashed | failed | error median '
               '[5 %, 95 %] | effort median (rad/s) | max at-limit fraction (median) |',
               '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |']
        for v in variants:
            vr = [r for r in frows if (r['controller'], r['gains'], r['profile']) == v]
            errs = np.array([r['_err'] for r in vr if r['status'] == 'ok'], float)
            effs = np.array([r['_eff'] for r in vr if r['status'] == 'ok'], float)
            lim = np.array([max((r[f'at_limit_fraction_{ch}'] for ch in CHANNELS), default=np.nan)
                            for r in vr if r['status'] == 'ok'], float)
            ndiv = sum(r['status'] == 'diverged' for r in vr)
            ncrash = sum(r['status'] == 'crashed' for r in vr)
            nfail = sum(r['status'] in ('error', 'lost') for r in vr)
            e_txt = '—' if errs.size == 0 else (
                f'{_fmt(float(np.median(errs)))} [{_fmt(float(np.quantile(errs, 0.05)))}, '
                f'{_fmt(float(np.quantile(errs, 0.95)))}]')
            md.append(f'| {v[0]} | {v[1]} | {v[2]} | {len(vr)} | {ndiv} ({100.0 * ndiv / len(vr):.0f} %) '
                      f'| {ncrash} ({100.0 * ncrash / len(vr):.0f} %) | {nfail} | {e_txt} '
                      f'| {_fmt(float(np.nanmedian(effs)) if np.isfinite(effs).any() else math.nan)} '
                      f'| {_fmt(float(np.nanmedian(lim)) if np.isfinite(lim).any() else math.nan)} |')
        md.append('')
        # paired comparisons against the reference controller
        comp = []
        for (c, g, p) in variants:
            if c == ref:
                continue
            key = lambda r: (r['label'], r['replicate'])  # noqa: E731
            mine = {key(r): r for r in frows if (r['controller'], r['gains'], r['profile']) == (c, g, p)}
            refs = {key(r): r for r in frows if (r['controller'], r['gains'], r['profile']) == (ref, g, p)}
            common = sorted(set(mine) & set(refs))
            if not common:
                continue
            e = paired_comparison([mine[k]['_err'] for k in common], [refs[k]['_err'] for k in common])
            f = paired_comparison([mine[k]['_eff'] if mine[k]['status'] == 'ok' else math.inf
                                   for k in common],
                                  [refs[k]['_eff'] if refs[k]['status'] == 'ok' else math.inf
                                   for k in common])
            comp.append((c, g, p, e, f))
        for (c, g, p) in variants:
            vr = [r for r in frows if (r['controller'], r['gains'], r['profile']) == (c, g, p)]
            cmpe = next((e for cc, gg, pp, e, _ in comp if (cc, gg, pp) == (c, g, p)), None)
            summary.append((fam, c, g, p, cmpe,
                            sum(r['status'] == 'diverged' for r in vr) / len(vr),
                            sum(r['status'] == 'crashed' for r in vr) / len(vr),
                            float(np.nanmedian([r['_eff'] for r in vr])) if any(
                                np.isfinite(r['_eff']) for r in vr) else math.nan))
        if comp:
            md += [f'Paired against `{ref}` (same draws):', '',
                   '| controller | gains | profile | pairs | error ratio median [95 % CI] | win rate '
                   '(error) | effort ratio median [95 % CI] |',
                   '| --- | --- | --- | --- | --- | --- | --- |']
            for c, g, p, e, f in comp:
                md.append(f'| {c} | {g} | {p} | {e["pairs"]} | {_fmt(e["median_ratio"])} '
                          f'[{_fmt(e["ci_low"])}, {_fmt(e["ci_high"])}] | '
                          f'{_fmt(100 * e["win_rate"], 3)} % | {_fmt(f["median_ratio"])} '
                          f'[{_fmt(f["ci_low"])}, {_fmt(f["ci_high"])}] |')
            md.append('')
        if figures:
            import matplotlib
            matplotlib.use('Agg')
            import matplotlib.pyplot as plt
            fig_dir.mkdir(parents=True, exist_ok=True)
            labels = [f'{c}\n{g}/{p}' for c, g, p in variants]
            fig, axs = plt.subplots(1, 2, figsize=(max(6.0, 1.6 * len(variants) * 2), 3.8))
            _box(axs[0], [[r['_err'] for r in frows if (r['controller'], r['gains'], r['profile']) == v
                           and r['status'] == 'ok'] for v in variants], labels,
                 f'{fam}: headline error', unit)
            _box(axs[1], [[r['_eff'] for r in frows if (r['controller'], r['gains'], r['profile']) == v
                           and r['status'] == 'ok'] for v in variants], labels,
                 f'{fam}: effort (tv_per_s_sum)', 'rad/s')
            fig.tight_layout()
            fpath = fig_dir / f'{fam}_error_effort.png'
            fig.savefig(fpath, dpi=90)
            plt.close(fig)
            md += [f'![{fam}: error and effort per controller](figures/{fpath.name})', '']
        # worst runs
        if n_worst:
            md += [f'Worst runs (per controller, up to {n_worst}; scenario files reproduce them):', '',
                   '| run | status | error | effort | drawn parameters | scenario file |',
                   '| --- | --- | --- | --- | --- | --- |']
            for c in ctrls:
                cr = [r for r in frows if r['controller'] == c
                      and r['status'] in ('ok', 'diverged', 'crashed')]
                cr.sort(key=lambda r: (-(r['_err'] if not math.isnan(r['_err']) else -1.0),
                                       r['run_index']))
                for k, r in enumerate(cr[:n_worst]):
                    slug = f'worst_{fam}_{c}_{k + 1}'
                    path, note = _write_worst(r, worst_dir / f'{slug}.yaml', name)
                    params = ', '.join(f'{p[6:]}={_fmt(r[p], 4) if isinstance(r[p], float) else r[p]}'
                                       for p in param_cols if r.get(p) is not None)
                    st = (r['status'] if r['status'] == 'ok' else _crash_text(r)
                          if r['status'] == 'crashed' else f"diverged: {r['diverged_reason']}")
                    md.append(f"| `{r['run_id']}` | {_esc(st)} | {_fmt(r['_err'])} | "
                              f"{_fmt(r['tv_per_s_sum'])} | {_esc(params) or '—'} | "
                              f"[worst/{path.name}](worst/{path.name}){_esc(note)} |")
            md.append('')
    if summary:
        sm = ['## Summary', '',
              f'Per family and variant: the median error ratio against `{ref}` on the same draws '
              '[bootstrap 95 % interval], the win rate, the divergence and crash (ground contact) '
              'rates and the median effort (rad/s). Details per family below.', '',
              '| family | controller | gains | profile | error / ref [95 % CI] | win rate | '
              'diverged | crashed | effort median |',
              '| --- | --- | --- | --- | --- | --- | --- | --- | --- |']
        for fam, c, g, p, e, div, crash, eff in summary:
            er = ('(reference)' if c == ref else '—' if e is None else
                  f'{_fmt(e["median_ratio"])} [{_fmt(e["ci_low"])}, {_fmt(e["ci_high"])}]')
            wr = '' if e is None else f'{_fmt(100 * e["win_rate"], 3)} %'
            sm.append(f'| {fam} | {c} | {g} | {p} | {er} | {wr} | {100 * div:.0f} % | '
                      f'{100 * crash:.0f} % | {_fmt(eff)} |')
        md[head_len:head_len] = sm + ['']
    failed = [r for r in rows if r['status'] in ('error', 'lost')]
    if failed:
        md += ['## Failed runs', '', '| run | status | reason |', '| --- | --- | --- |']
        md += [f"| `{r['run_id']}` | {r['status']} | {_esc(r['error'])} |" for r in failed]
        md.append('')
    path = out_dir / 'report.md'
    path.write_text('\n'.join(md) + '\n', encoding='utf-8')
    from heli_sim_pkg.analysis.html_report import write_html_report
    write_html_report(path)          # report.html beside it: the same, figures inlined
    return path
