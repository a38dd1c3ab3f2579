"""Issue 22's verdict tables from campaign tables (``scripts/tune_study.py verdict DIR ...``),
and issue 26's verdicts across airframes (:func:`airframe_verdicts`).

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

__all__ = ['verdict', 'airframe_verdicts', 'direction']


def _tables(dirs):
    """[(dir, rows)] of each directory's results.parquet; a directory without one is refused."""
    import pyarrow.parquet as pq
    for d in dirs:
        if not os.path.isfile(os.path.join(d, 'results.parquet')):
            raise ValueError(f'{d}: no results.parquet (not a campaign directory, or its '
                             f'campaign has not written its table yet)')
    return [(d, pq.read_table(os.path.join(d, 'results.parquet')).to_pylist()) for d in dirs]


def _check_draws(d, rows):
    """Refuse a table whose runs of one (label, replicate) were drawn differently (pooled tables
    of different specs or seeds); returns the drawn scenario per (label, replicate), without its
    gains."""
    draws = {}
    for r in rows:
        sc = json.loads(r['scenario_json'])
        sc.pop('gains', None)
        key = (r['label'], r['replicate'])
        if draws.setdefault(key, sc) != sc:
            raise ValueError(f'{d}: run {key} was drawn differently in two rows: pool only '
                             f'campaigns of one spec and seed')
    return draws


def _cells(rows, ref, ref_gains):
    """Per family (in table order) and (controller, gains): the paired comparison against the
    reference on the same draws. Dicts: family, controller, gains, position (bool), reference
    (bool; then ``ref_median``), e (:func:`paired_comparison`), effort, effort_ratio, not_ok,
    e_control (attitude families with control errors in the table, else None)."""
    import numpy as np

    from .report import control_error, headline_error, paired_comparison
    fams = list(dict.fromkeys(r['family'] for r in rows))
    out = []
    for fam in fams:
        fr = [r for r in rows if r['family'] == fam]
        position = any(r['status'] == 'ok' and r['position_max_abs_error_m_x'] is not None
                       and not math.isnan(r['position_max_abs_error_m_x']) for r in fr)
        for c, g in dict.fromkeys((r['controller'], r['gains']) for r in fr):
            mine = {(r['label'], r['replicate']): r for r in fr if (r['controller'], r['gains']) == (c, g)}
            refs = {(r['label'], r['replicate']): r for r in fr
                    if (r['controller'], r['gains']) == (ref, ref_gains or g)}
            eff = float(np.nanmedian([r['tv_per_s_sum'] if r['status'] == 'ok' else np.nan
                                      for r in mine.values()]))
            eff_ref = float(np.nanmedian([r['tv_per_s_sum'] if r['status'] == 'ok' else np.nan
                                          for r in refs.values()])) if refs else math.nan
            cell = {'family': fam, 'controller': c, 'gains': g, 'position': position,
                    'effort': eff, 'reference': c == ref and (ref_gains is None or g == ref_gains)}
            if cell['reference']:
                cell['ref_median'] = float(np.median([headline_error(r, position)
                                                      for r in mine.values()]))
                out.append(cell)
                continue
            common = sorted(set(mine) & set(refs))
            cell['e'] = paired_comparison([headline_error(mine[k], position) for k in common],
                                          [headline_error(refs[k], position) for k in common])
            cell['effort_ratio'] = eff / eff_ref if eff_ref else math.nan
            cell['not_ok'] = sum(r['status'] != 'ok' for r in mine.values())
            cell['e_control'] = None
            if not position:
                # the attitude *control* error (estimate minus setpoint, what the law acts on);
                # none when the table's rows have no control error (written before the eighth
                # session)
                mine_c = [control_error(mine[k]) for k in common]
                ref_c = [control_error(refs[k]) for k in common]
                if common and not all(math.isnan(x) for x in mine_c + ref_c):
                    cell['e_control'] = paired_comparison(mine_c, ref_c)
            out.append(cell)
    return out


def verdict(dirs, ref='smc', ref_gains=None, pool=False, recipes=None):
    """Markdown lines: per campaign table (``DIR/results.parquet``), family and controller the
    paired median headline-error ratio against ``ref`` [95 % CI], the win rate, the median effort
    and its ratio to the reference's median effort, and issue 22's targets (shipped: position families:
    ratio <= 1.0, CI upper end <= 1.2, effort <= 0.6x; attitude families: ratio <= 0.7).
    ``ref_gains``: pair against the reference with that gain set instead of the same set;
    ``pool``: one table of the rows of every directory (campaigns of one spec and seed: the same
    draws, checked). The targets are ``recipes.verdict_targets`` (heli_sim_pkg/config/
    gain_recipes.yaml, default :func:`~heli_sim_pkg.campaign.recipes.load_recipes`)."""
    from .recipes import load_recipes
    rc = recipes or load_recipes()
    pos_t, att_t = rc.position_targets, rc.attitude_target
    md = []
    tables = _tables(dirs)
    if pool:
        tables = [(' + '.join(dirs), [r for _, rows in tables for r in rows])]
    for d, rows in tables:
        _check_draws(d, rows)
        md += [f'### {d}', '', '| family | controller | gains | error / ref [95 % CI] | wins | '
               'effort | effort / ref | targets |', '| --- | --- | --- | --- | --- | --- | --- | --- |']
        for cell in _cells(rows, ref, ref_gains):
            fam, c, g = cell['family'], cell['controller'], cell['gains']
            if cell['reference']:
                md.append(f'| {fam} | {c} | {g} | (reference: {cell["ref_median"]:.3g} '
                          f'{"m" if cell["position"] else "deg"}) | | {cell["effort"]:.3g} | 1 | |')
                continue
            e, er, ndiv = cell['e'], cell['effort_ratio'], cell['not_ok']
            if cell['position']:
                ok = (e['median_ratio'] <= pos_t['ratio'] and e['ci_high'] <= pos_t['ci_high']
                      and er <= pos_t['effort_ratio'])
            else:
                ok = e['median_ratio'] <= att_t
            md.append(f'| {fam} | {c} | {g} | {_ratio_cells(e)} | {cell["effort"]:.3g} | {er:.2f} '
                      f'| {"met" if ok else "not met"}{f", {ndiv} not ok" if ndiv else ""} |')
            if cell['e_control'] is not None:
                ok = cell['e_control']['median_ratio'] <= att_t
                md.append(f'| {fam} (control error) | {c} | {g} | {_ratio_cells(cell["e_control"])} '
                          f'| | | {"met" if ok else "not met"} |')
        md.append('')
    return md


def direction(e):
    """'wins', 'loses' or 'level' of a paired comparison: the 95 % CI of the median error ratio
    entirely below 1, entirely above 1, or reaching over 1 (or no pairs)."""
    if e['ci_high'] < 1.0:
        return 'wins'
    if e['ci_low'] > 1.0:
        return 'loses'
    return 'level'


def _airframe(d, scenarios):
    """The one aircraft a campaign table's drawn scenarios flew (their ``plant.aircraft``; the
    default airframe when unset); a table of several is refused."""
    from ..plant.params import DEFAULT_PARAMS_PATH
    default = os.path.splitext(os.path.basename(DEFAULT_PARAMS_PATH))[0]
    names = set()
    for sc in scenarios:
        a = (sc.get('plant') or {}).get('aircraft') or default
        names.add(os.path.splitext(os.path.basename(a))[0])  # a name, or a file's stem
    if len(names) != 1:
        raise ValueError(f'{d}: its runs flew {len(names)} aircraft ({", ".join(sorted(names))}); '
                         f'compare airframes with one table per airframe')
    return names.pop()


def airframe_verdicts(dirs, ref='smc'):
    """Markdown lines: which verdicts hold on every airframe and which depend on it (issue 26).

    ``dirs``: one campaign table per airframe (the same spec flown on each, e.g.
    ``fair_comparison_realistic`` and ``fair_comparison_realistic_ap``), each with one gain set per
    controller type (the set tuned on that airframe). Per family and controller type present in
    every table: the paired median error ratio against ``ref`` of the same set [95 % CI] on each
    airframe, its direction (:func:`direction`: wins / level / loses), and "holds" when the
    direction is the same on every airframe, else "depends on the airframe". Families and types
    in only some tables are listed as not compared. Refused: fewer than two tables, two tables
    of one airframe, a table of several airframes or with two gain sets of one type."""
    if len(dirs) < 2:
        raise ValueError(f'airframe_verdicts: give one campaign table per airframe, at least '
                         f'two (got {len(dirs)})')
    per = []
    for d, rows in _tables(dirs):
        name = _airframe(d, _check_draws(d, rows).values())
        if any(name == p[0] for p in per):
            raise ValueError(f'{d}: flew {name}, as {next(p[1] for p in per if p[0] == name)} '
                             f'did: give one table per airframe')
        cells = {}
        for cell in _cells(rows, ref, None):
            key = (cell['family'], cell['controller'])
            if key in cells:
                raise ValueError(f'{d}: {cell["controller"]} flew two gain sets '
                                 f'({cells[key]["gains"]}, {cell["gains"]}) in {cell["family"]}: '
                                 f'give one set per type and airframe')
            cells[key] = cell
        per.append((name, d, cells))
    names = [p[0] for p in per]
    md = ['| family | type | ' + ' | '.join(f'{n}: ratio [95 % CI] (wins), effort / ref' for n in names)
          + ' | verdict |', '| --- | --- | ' + ' | '.join('---' for _ in names) + ' | --- |']
    keys = list(dict.fromkeys(k for p in per for k in p[2]))
    missing = []
    counts = {'holds': 0, 'depends': 0}
    for fam, c in keys:
        if c == ref:
            continue
        here = [p[2].get((fam, c)) for p in per]
        if any(x is None for x in here):
            missing.append(f'{c} in {fam} (only on '
                           f'{", ".join(n for n, x in zip(names, here) if x is not None)})')
            continue
        dirs_ = [direction(x['e']) for x in here]
        same = len(set(dirs_)) == 1
        counts['holds' if same else 'depends'] += 1
        text = (f'holds: {dirs_[0]} on both' if same and len(names) == 2 else
                f'holds: {dirs_[0]} on all' if same else
                'depends on the airframe: ' + ', '.join(f'{v} on {n}' for n, v in zip(names, dirs_)))
        ratios = ' | '.join(f'{x["e"]["median_ratio"]:.3g} [{x["e"]["ci_low"]:.3g}, '
                            f'{x["e"]["ci_high"]:.3g}] ({100 * x["e"]["win_rate"]:.0f} %) {v}, '
                            f'effort {x["effort_ratio"]:.2f}' for x, v in zip(here, dirs_))
        md.append(f'| {fam} | {c} | {ratios} | {text} |')
    sets = '; '.join(f'{n}: `{os.path.basename(os.path.normpath(d))}`, gains '
                     + ', '.join(sorted({x["gains"] for x in cells.values()}))
                     for n, d, cells in per)
    head = [f'Against `{ref}` of the same gain set on each airframe, on the same draws within an '
            f'airframe; a direction is "wins" / "loses" when the 95 % CI of the median error ratio '
            f'is entirely below / above 1, else "level". {counts["holds"]} verdicts hold on every '
            f'airframe, {counts["depends"]} depend on it. Tables: {sets}.', '']
    tail = ['', 'Not compared (not in every table): ' + '; '.join(missing) + '.'] if missing else []
    return head + md + tail


def _ratio_cells(e):
    """'median [ci_low, ci_high] | wins %' of a :func:`paired_comparison` result."""
    return (f'{e["median_ratio"]:.3g} [{e["ci_low"]:.3g}, {e["ci_high"]:.3g}] | '
            f'{100 * e["win_rate"]:.0f} %')
