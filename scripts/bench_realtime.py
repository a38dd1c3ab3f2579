#!/usr/bin/env python3
"""Realtime graph benchmark: the late-command rate at 200 Hz, idle and with one core kept busy.

    scripts/bench_realtime.py [--scenario tuned_figure8] [--controller feso_smc [smc ...]]
                              [--gains NAME] [--duration 20] [--cases idle busy]
                              [--command-timeout 0.05] [--out DIR]

Runs the real node graph (every node its own process, no recorder) in realtime twice for
``--duration`` s of sim time: once as it is, once beside a ``python -c 'while True: pass'``
process (bounded: it ends by itself after the run's time plus a margin, and is killed after
the run). Prints, per run: commands applied, late commands (answers to an older state than the
last published) and their rate, watchdog-missed steps, the failsafe state, the real-time factor
and whether the flight diverged, and once the priority every node got (docs/graph.md, "Realtime
protocol": SCHED_FIFO tiers where allowed; ``HELI_REALTIME_PRIORITY=nice|none`` asks for less).
Not a test: the figures depend on the machine and its load.
"""
import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

WS = pathlib.Path(__file__).resolve().parents[1]


def run_once(scenario, controller, duration_s, command_timeout_s, out_dir, busy):
    from heli_sim_pkg.experiment import final_status, prepare_graph

    out_dir = pathlib.Path(out_dir)
    burner = None
    if busy:
        code = f'import time\nend = time.monotonic() + {duration_s + 120.0}\nwhile time.monotonic() < end: pass'
        burner = subprocess.Popen([sys.executable, '-c', code])
    try:
        graph = prepare_graph(scenario, controller, 'realtime', out_dir, record=False,
                              duration_s=duration_s)
        graph.start_all(record=False)
        priorities = dict(graph.priorities)
        sim = graph.procs['heli_sim']
        deadline = time.monotonic() + duration_s * 5 + 180.0   # hang guard
        while sim.poll() is None and time.monotonic() < deadline and not graph.dead():
            time.sleep(0.2)
        graph.stop_all()
    finally:
        if burner is not None:
            burner.kill()
            burner.wait()
    log = (out_dir / 'logs' / 'heli_sim.log').read_text(errors='replace')
    status = final_status(out_dir)
    if status is None:   # stopped with an error: no finished line; take the last progress line
        import re
        status = {'error': next((ln.split('stopped: ', 1)[1] for ln in log.splitlines()
                                 if 'stopped:' in ln), 'no status')}
        prog = [ln for ln in log.splitlines() if 'progress:' in ln]
        if prog:
            # heli_sim's progress line: '... missed N, late N, rejected: commands N, ...'
            m = re.search(r'sim ([\d.]+) s, wall [\d.]+ s, real-time factor ([\d.]+), missed (\d+), '
                          r'late (\d+)', prog[-1])
            if m:
                status.update(sim_time_s=float(m.group(1)), realtime_factor=float(m.group(2)),
                              missed_commands=int(m.group(3)), late_commands=int(m.group(4)),
                              commands=round(float(m.group(1)) * 200))
    status['priorities'] = priorities
    return status


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--scenario', default='tuned_figure8')
    ap.add_argument('--controller', nargs='+', default=['feso_smc'],
                    help='controller type(s); each is run in every case')
    ap.add_argument('--cases', nargs='+', choices=('idle', 'busy'), default=['idle', 'busy'],
                    help="'idle' as the machine is, 'busy' beside a process that keeps one core busy")
    ap.add_argument('--gains', default=None,
                    help="gain set instead of the scenario's (e.g. optuna6r on realistic_figure8)")
    ap.add_argument('--duration', type=float, default=20.0, help='sim seconds per run')
    ap.add_argument('--command-timeout', type=float, default=None,
                    help='heli_sim command_timeout_s for the runs (default: the node\'s)')
    ap.add_argument('--out', default=None)
    opts = ap.parse_args(argv)

    from heli_graph import claim_domain_id
    from heli_sim_pkg.scenario import load_scenario

    if not os.environ.get('ROS_DOMAIN_ID'):
        domain, _lock = claim_domain_id()
        os.environ['ROS_DOMAIN_ID'] = str(domain)
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    scenario = load_scenario(opts.scenario)
    if opts.gains:
        import dataclasses

        from heli_sim_pkg.scenario import known_gain_sets
        if opts.gains not in known_gain_sets():
            ap.error(f'--gains: expected one of {", ".join(known_gain_sets())}, got {opts.gains!r}')
        scenario = dataclasses.replace(scenario, gains=opts.gains)
    base = pathlib.Path(opts.out or tempfile.mkdtemp(prefix='bench_realtime_'))
    print(f'bench_realtime: {scenario.name} (gains {scenario.gains}), {" ".join(opts.controller)}, '
          f'{opts.duration:g} s per run, '
          f'{os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}, '
          f'ROS_DOMAIN_ID={os.environ["ROS_DOMAIN_ID"]}, out {base}')
    if opts.command_timeout is not None:
        import heli_sim_pkg.experiment as experiment
        original = experiment.node_parameters

        def with_timeout(*a, **kw):
            params = original(*a, **kw)
            params['heli_sim']['command_timeout_s'] = float(opts.command_timeout)
            return params
        experiment.node_parameters = with_timeout
    rows = []
    runs = [(c, case) for c in opts.controller for case in opts.cases]
    for k, (controller, case) in enumerate(runs):
        busy = case == 'busy'
        # one directory per run (k): a controller or case given twice must not share one
        st = run_once(scenario, controller, opts.duration, opts.command_timeout,
                      base / f'{k:02d}_{controller}_{case}', busy)
        cmds = st.get('commands', 0) or 0   # after an error: ~ the steps flown (200 Hz)
        late = st.get('late_commands', 0) or 0
        rows.append((controller, busy, st))
        if k == 0:
            print('  realtime priorities: ' + ', '.join(f'{n} {p}' for n, p in
                                                       st['priorities'].items()), flush=True)
        print(f'  {controller:14s} {"one core busy" if busy else "idle         "}: commands '
              f'{cmds}, late {late} ({100.0 * late / max(cmds, 1):.2f} %), missed '
              f'{st.get("missed_commands")}, failsafe {st.get("failsafe")}, real-time factor '
              f'{st.get("realtime_factor", 0):.3f}, sim {st.get("sim_time_s", 0):.2f} s, '
              f'error {st.get("error")}, load {os.getloadavg()[0]:.1f}', flush=True)
    (base / 'bench_realtime.json').write_text(json.dumps(
        [{'controller': c, 'busy_core': b, 'status': s} for c, b, s in rows], indent=1,
        default=str))
    return 0


if __name__ == '__main__':
    sys.exit(main())
