"""Issue 22's verdict tables from campaign tables (``scripts/tune_study.py verdict DIR ...``).

Per campaign directory (``DIR/results.parquet``), family and controller/gain set: the paired
median headline-error ratio against the reference [bootstrap 95 % CI], the win rate, the median
effort and its ratio to the reference's, and whether the targets of
``heli_sim_pkg/config/gain_recipes.yaml`` (``verdict_targets``) are met; an attitude family has a
second row, the same comparison of the attitude *control* error (estimate minus setpoint: the
truth error less the attitude estimator's, which no law removes; docs/analysis.md). Pure (pyarrow, numpy,
the campaign report's statistics); no rclpy, no Dask.
"""

import json
import math
import os

__all__ = ['verdict']


def verdict(dirs, ref='smc', ref_gains=None, pool=False, recipes=None):
    """Markdown lines: per campaign table (``DIR/results.parquet``), family and controller the
    paired median headline-error ratio against ``ref`` [95 % CI], the win rate, the median effort
    and its ratio to the reference's median effort, and issue 22's targets (shipped: position families:
    ratio <= 1.0, CI upper end <= 1.2, effort <= 0.6x; attitude families: ratio <= 0.7).
    ``ref_gains``: pair against the reference with that gain set instead of the same set;
    ``pool``: one table of the rows of every directory (campaigns of one spec and seed: the same
    draws, checked). The targets are ``recipes.verdict_targets`` (heli_sim_pkg/config/
    gain_recipes.yaml, default :func:`~heli_sim_pkg.campaign.recipes.load_recipes`)."""
    import numpy as np
    import pyarrow.parquet as pq

    from .recipes import load_recipes
    from .report import control_error, headline_error, paired_comparison
    rc = recipes or load_recipes()
    pos_t, att_t = rc.position_targets, rc.attitude_target
    md = []
    for d in dirs:
        if not os.path.isfile(os.path.join(d, 'results.parquet')):
            raise ValueError(f'{d}: no results.parquet (not a campaign directory, or its '
                             f'campaign has not written its table yet)')
    tables = [(d, pq.read_table(os.path.join(d, 'results.parquet')).to_pylist()) for d in dirs]
    if pool:
        tables = [(' + '.join(dirs), [r for _, rows in tables for r in rows])]
    for d, rows in tables:
        draws = {}
        for r in rows:
            sc = json.loads(r['scenario_json'])
            sc.pop('gains', None)
            key = (r['label'], r['replicate'])
            if draws.setdefault(key, sc) != sc:
                raise ValueError(f'{d}: run {key} was drawn differently in two rows: pool only '
                                 f'campaigns of one spec and seed')
        md += [f'### {d}', '', '| family | controller | gains | error / ref [95 % CI] | wins | '
               'effort | effort / ref | targets |', '| --- | --- | --- | --- | --- | --- | --- | --- |']
        fams = []
        for r in rows:
            if r['family'] not in fams:
                fams.append(r['family'])
        for fam in fams:
            fr = [r for r in rows if r['family'] == fam]
            position = any(r['status'] == 'ok' and r['position_max_abs_error_m_x'] is not None
                           and not math.isnan(r['position_max_abs_error_m_x']) for r in fr)
            variants = []
            for r in fr:
                if (r['controller'], r['gains']) not in variants:
                    variants.append((r['controller'], r['gains']))
            for c, g in variants:
                mine = {(r['label'], r['replicate']): r for r in fr if (r['controller'], r['gains']) == (c, g)}
                refs = {(r['label'], r['replicate']): r for r in fr
                        if (r['controller'], r['gains']) == (ref, ref_gains or g)}
                eff = float(np.nanmedian([r['tv_per_s_sum'] if r['status'] == 'ok' else np.nan
                                          for r in mine.values()]))
                eff_ref = float(np.nanmedian([r['tv_per_s_sum'] if r['status'] == 'ok' else np.nan
                                              for r in refs.values()])) if refs else math.nan
                if c == ref and (ref_gains is None or g == ref_gains):
                    med = float(np.median([headline_error(r, position) for r in mine.values()]))
                    md.append(f'| {fam} | {c} | {g} | (reference: {med:.3g} '
                              f'{"m" if position else "deg"}) | | {eff:.3g} | 1 | |')
                    continue
                common = sorted(set(mine) & set(refs))
                e = paired_comparison([headline_error(mine[k], position) for k in common],
                                      [headline_error(refs[k], position) for k in common])
                er = eff / eff_ref if eff_ref else math.nan
                if position:
                    ok = (e['median_ratio'] <= pos_t['ratio']
                          and e['ci_high'] <= pos_t['ci_high']
                          and er <= pos_t['effort_ratio'])
                else:
                    ok = e['median_ratio'] <= att_t
                ndiv = sum(r['status'] != 'ok' for r in mine.values())
                md.append(f'| {fam} | {c} | {g} | {_ratio_cells(e)} | {eff:.3g} | {er:.2f} '
                          f'| {"met" if ok else "not met"}{f", {ndiv} not ok" if ndiv else ""} |')
                if not position:
                    # the second row: the paired ratio of the *control* error (estimate minus
                    # setpoint, what the law acts on) against the same target; none when the
                    # table's rows have no control error (written before the eighth session)
                    mine_c = [control_error(mine[k]) for k in common]
                    ref_c = [control_error(refs[k]) for k in common]
                    if common and not all(math.isnan(x) for x in mine_c + ref_c):
                        e = paired_comparison(mine_c, ref_c)
                        ok = e['median_ratio'] <= att_t
                        md.append(f'| {fam} (control error) | {c} | {g} | {_ratio_cells(e)} '
                                  f'| | | {"met" if ok else "not met"} |')
        md.append('')
    return md


def _ratio_cells(e):
    """'median [ci_low, ci_high] | wins %' of a :func:`paired_comparison` result."""
    return (f'{e["median_ratio"]:.3g} [{e["ci_low"]:.3g}, {e["ci_high"]:.3g}] | '
            f'{100 * e["win_rate"]:.0f} %')
