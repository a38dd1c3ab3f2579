#!/usr/bin/env python3
"""Fly every shipped scenario with every controller type on one aircraft and print the table.

Each shipped scenario (heli_sim_pkg/scenarios/*.yaml) is flown in process with
``plant.aircraft`` set to AIRCRAFT, its gain set renamed SET+SUFFIX (the retargeted or tuned
sets of that airframe, e.g. tuned6 -> tuned6ap) unless --gains gives one set for all, and its
profile mapped by --profile-map (default realistic -> realistic_ap: the airframe's own
realistic profile). Payload events are scaled by the aircraft file's payload rule
(heli_sim_pkg.aircraft.payload). A cell: ``ok`` with the max |error| over the evaluation window
(attitude: the largest axis, deg; position: the largest of x, y, z, m), ``diverged t = ...`` or
``crashed t = ...``; the last line counts the runs by status (ok / crashed / diverged / error).
The default --types: every registered controller type (the built-ins, ``pid`` and any installed
plugin type, ``feso_smc_controller_pkg.plugins.names()``).
Exit status 1 if any run failed (diverged, crashed or refused). docs/plant.md, "The second
airframe". The table is Markdown (stdout); one line per run goes to stderr as it finishes.

    scripts/fly_airframe.py [--aircraft ardupilot_sitl_heli] [--suffix ap] [--gains SET]
        [--profile-map realistic=realistic_ap ...] [--types smc feso_smc ...]
        [--scenarios NAME ...] [--duration S]
"""

import argparse
import sys
import time


def default_types():
    """Every registered controller type: the built-ins, then ``pid`` and the plugins."""
    from feso_smc_controller_pkg.plugins import names
    return list(names())


def airframe_scenario(name, aircraft, gains, profile_map):
    """The shipped scenario ``name`` moved onto ``aircraft`` with ``gains`` (a set name or path)
    and its profile mapped by ``profile_map`` (name -> name); a validated Scenario."""
    from heli_sim_pkg.world.scenario import load_scenario, scenario_dir, scenario_from_dict
    sc = load_scenario(name)
    doc = sc.to_dict()
    prof = doc['plant'].get('profile') or 'ideal'
    for key, val in profile_map.items():
        if prof == key or prof.endswith(f'/profile_{key}.yaml'):
            prof = val
    doc['plant'] = dict(doc['plant'], aircraft=aircraft, profile=prof)
    doc['gains'] = gains
    return scenario_from_dict(doc, source=f'{name}@{aircraft}', base_dir=scenario_dir())


def fly(scenario, ctype, duration_s=None):
    """(status, text): 'ok' / 'diverged' / 'crashed' / 'error' and the cell text."""
    from heli_sim_pkg.run.inprocess import run_scenario
    try:
        res = run_scenario(scenario, ctype, duration_s=duration_s)
    except Exception as exc:  # noqa: BLE001 - a refused run is a cell of the table
        return 'error', f'error: {exc}'[:80]
    if res.crashed:
        return 'crashed', f"crashed t = {res.crashed['t_s']:.1f} s"
    if res.diverged:
        t = res.t_s[-1] if len(res.t_s) else 0.0
        return 'diverged', f'diverged t = {t:.1f} s'
    ev = res.metrics.get('evaluation', {})
    if scenario.mode == 'attitude':
        err = max(v['max_abs'] for v in ev['attitude_deg'].values())
        return 'ok', f'ok, att {err:.2f} deg'
    err = max(v['max_abs'] for v in ev['position_m'].values())
    att = max(v['max_abs'] for v in ev['attitude_deg'].values())
    return 'ok', f'ok, pos {err:.2f} m (att {att:.0f} deg)'


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--aircraft', default='ardupilot_sitl_heli')
    ap.add_argument('--suffix', default='ap', help='appended to each scenario\'s gain set')
    ap.add_argument('--gains', default=None, help='one gain set (or path with {controller}) for '
                    'every run instead of SET+SUFFIX')
    ap.add_argument('--profile-map', nargs='*', default=['realistic=realistic_ap'],
                    help='FROM=TO profile renames (default realistic=realistic_ap)')
    ap.add_argument('--types', nargs='+', default=None,
                    help='controller types (default: every registered type, pid included)')
    ap.add_argument('--scenarios', nargs='+', default=None)
    ap.add_argument('--duration', type=float, default=None, help='cut every run to S seconds')
    a = ap.parse_args(argv)
    a.types = a.types or default_types()
    from heli_sim_pkg.world.scenario import list_scenarios
    pmap = dict(kv.split('=', 1) for kv in a.profile_map)
    names = a.scenarios or [n for n, _ in list_scenarios()]
    t0 = time.time()
    rows, failed, counts = [], 0, {k: 0 for k in ('ok', 'crashed', 'diverged', 'error')}
    for name in names:
        from heli_sim_pkg.world.scenario import load_scenario
        base = load_scenario(name)
        gset = a.gains or f'{base.gains}{a.suffix}'
        cells, prof = [], '?'
        for ctype in a.types:
            g = gset.replace('{controller}', ctype)
            try:
                sc = airframe_scenario(name, a.aircraft, g, pmap)
                prof = sc.plant.profile.rsplit('/', 1)[-1]
                status, text = fly(sc, ctype, a.duration)
            except Exception as exc:  # noqa: BLE001
                status, text = 'error', f'error: {exc}'[:80]
            failed += status != 'ok'
            counts[status] += 1
            cells.append(text)
            print(f'# {name} {ctype} {g}: {text}', file=sys.stderr, flush=True)
        rows.append([name, gset, prof] + cells)
    print(f'| scenario | gains | profile | {" | ".join(a.types)} |')
    print('| --- ' * (3 + len(a.types)) + '|')
    for r in rows:
        print('| ' + ' | '.join(r) + ' |')
    print(f'\n{len(rows) * len(a.types)} runs on {a.aircraft}, {failed} failed '
          f'(diverged, crashed or refused), {time.time() - t0:.0f} s wall; '
          + ', '.join(f'{k} {v}' for k, v in counts.items()))
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
