#!/usr/bin/env python3
"""Realtime graph benchmark: late commands and bag coverage at 200 Hz, idle, with one core kept
busy, and with processes joining and leaving the domain.

    scripts/bench/bench_realtime.py [--scenario tuned_figure8] [--controller feso_smc [smc ...]]
                              [--gains NAME] [--duration 20] [--cases idle busy join]
                              [--no-record] [--command-timeout 0.05] [--out DIR]

Runs the real node graph (the default layout of ``run_experiment.sh --mode realtime``: composed,
recorded unless ``--no-record``) in realtime for ``--duration`` s of sim time per case: ``idle``
as the machine is; ``busy`` beside a ``python -c 'while True: pass'`` process (bounded: it ends by
itself after the run's time plus a margin, and is killed after the run); ``join``: every 2 s a new
process joins the domain with the readers ``ros2 topic echo`` makes (reliable, transient-local,
matching the publishers, on /heli/state and /heli/odom) and leaves 1.5 s later (SIGINT). Prints first a host probe (CPU,
cores, load average, how much of a core a busy loop gets, the 99th percentile of a 1-ms sleep's
overshoot), then per run: commands applied, late commands (answers to an older state than the
last published) and their rate, watchdog-missed steps, the simulator's longest step of
publishes (``publish_max_ms``) and its steps over 2 ms, the simulator's own stalls (``sim_stalls``,
the longest), the failsafe state, the real-time factor,
whether the flight diverged, and the bag's coverage (experiment.check_coverage: the states
recorded of the steps flown), and once the priority every node got (docs/graph.md, "Realtime
protocol"; ``HELI_REALTIME_PRIORITY=nice|none`` asks for less). Not a test: the figures depend
on the machine and its load. The figures also go to a JSON file (scripts/bench/harness.py,
which also makes the host probe).
"""
import argparse
import json
import os
import pathlib
import signal
import subprocess
import sys
import tempfile
import time

import harness  # beside this script

WS = pathlib.Path(__file__).resolve().parents[2]


_JOINER = r'''
import rclpy
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from interfaces_pkg.msg import HeliState
from nav_msgs.msg import Odometry
rclpy.init()
node = rclpy.create_node('bench_joiner')
qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=10, reliability=ReliabilityPolicy.RELIABLE,
                 durability=DurabilityPolicy.%s)
subs = [node.create_subscription(t, n, lambda m: None, qos) for t, n in
        ((HeliState, '/heli/state'), (Odometry, '/heli/odom'))]
try:
    rclpy.spin(node)
except KeyboardInterrupt:
    pass
'''


def run_once(scenario, controller, duration_s, command_timeout_s, out_dir, busy, join=False,
             record=True, join_durability='TRANSIENT_LOCAL'):
    from heli_sim_pkg.run.experiment import check_coverage, final_status, prepare_graph

    out_dir = pathlib.Path(out_dir)
    burner = None
    joiners = []
    coverage = None
    if busy:
        code = f'import time\nend = time.monotonic() + {duration_s + 120.0}\nwhile time.monotonic() < end: pass'
        burner = subprocess.Popen([sys.executable, '-c', code])
    try:
        graph = prepare_graph(scenario, controller, 'realtime', out_dir, record=record,
                              duration_s=duration_s)
        graph.start_all(record=record)
        priorities = dict(graph.priorities)
        sim = graph.procs['heli_sim']
        deadline = time.monotonic() + duration_s * 5 + 180.0   # hang guard
        next_join = None
        while sim.poll() is None and time.monotonic() < deadline and not graph.dead():
            if join and 'progress:' in graph.log_text('heli_sim'):
                now = time.monotonic()
                for p in joiners:
                    if p.poll() is None and now - p.t0 >= 1.5:
                        p.send_signal(signal.SIGINT)
                if next_join is None or now >= next_join:
                    p = subprocess.Popen([sys.executable, '-c', _JOINER % join_durability],
                                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                    p.t0 = now
                    joiners.append(p)
                    next_join = now + 2.0
            time.sleep(0.1)
        graph.stop_all()
        if record:
            lines = []
            ok = check_coverage(out_dir, echo=lines.append, prog='bench_realtime')
            coverage = {'complete': ok, 'lines': lines}
            try:
                cov = json.loads((out_dir / 'coverage.json').read_text())
                st = cov['topics']['/heli/state']
                coverage['states'] = f'{cov["steps"] - st["missing_steps"]}/{cov["steps"]}'
                coverage['every_topic'] = cov['complete']
            except (OSError, KeyError, ValueError):
                coverage['states'] = '?'
    finally:
        if burner is not None:
            burner.kill()
            burner.wait()
        for p in joiners:
            if p.poll() is None:
                p.kill()
            p.wait()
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
    status['coverage'] = coverage
    status['joiners'] = len(joiners)
    return status


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--scenario', default='tuned_figure8')
    ap.add_argument('--controller', nargs='+', default=['feso_smc'],
                    help='controller type(s); each is run in every case')
    ap.add_argument('--cases', nargs='+', choices=('idle', 'busy', 'join'),
                    default=['idle', 'busy', 'join'],
                    help="'idle' as the machine is, 'busy' beside a process that keeps one core "
                         "busy, 'join' with a process joining the domain every 2 s")
    ap.add_argument('--no-record', action='store_true', help='run without the recorder')
    ap.add_argument('--join-durability', choices=('transient_local', 'volatile'),
                    default='transient_local',
                    help="the joining processes' readers: as ros2 topic echo (transient_local, "
                         "the default: the publishers replay their history to each) or volatile "
                         "(echo --qos-durability volatile)")
    ap.add_argument('--gains', default=None,
                    help="gain set instead of the scenario's (e.g. optuna6r on realistic_figure8)")
    ap.add_argument('--duration', type=float, default=20.0, help='sim seconds per run')
    ap.add_argument('--command-timeout', type=float, default=None,
                    help='heli_sim command_timeout_s for the runs (default: the node\'s)')
    ap.add_argument('--out', default=None)
    opts = ap.parse_args(argv)
    bench = harness.Bench('bench_realtime', argv)   # prints the host probe

    from heli_graph import claim_domain_id
    from heli_sim_pkg.world.scenario import load_scenario

    if not os.environ.get('ROS_DOMAIN_ID'):
        domain, _lock = claim_domain_id()
        os.environ['ROS_DOMAIN_ID'] = str(domain)
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    scenario = load_scenario(opts.scenario)
    if opts.gains:
        import dataclasses

        from heli_sim_pkg.world.scenario import known_gain_sets
        if opts.gains not in known_gain_sets():
            ap.error(f'--gains: expected one of {", ".join(known_gain_sets())}, got {opts.gains!r}')
        scenario = dataclasses.replace(scenario, gains=opts.gains)
    base = pathlib.Path(opts.out or tempfile.mkdtemp(prefix='bench_realtime_'))
    print(f'bench_realtime: {scenario.name} (gains {scenario.gains}), {" ".join(opts.controller)}, '
          f'{opts.duration:g} s per run, '
          f'{os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}, '
          f'ROS_DOMAIN_ID={os.environ["ROS_DOMAIN_ID"]}, out {base}')
    if opts.command_timeout is not None:
        import heli_sim_pkg.run.experiment as experiment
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
                      base / f'{k:02d}_{controller}_{case}', busy, join=case == 'join',
                      record=not opts.no_record,
                      join_durability=opts.join_durability.upper())
        cmds = st.get('commands', 0) or 0   # after an error: ~ the steps flown (200 Hz)
        late = st.get('late_commands', 0) or 0
        rows.append((controller, case, st))
        if k == 0:
            print('  realtime priorities: ' + ', '.join(f'{n} {p}' for n, p in
                                                       st['priorities'].items()), flush=True)
        label = {'idle': 'idle', 'busy': 'one core busy', 'join': f'{st["joiners"]} joined'}[case]
        cov = st.get('coverage')
        cov_text = 'not recorded' if cov is None else (
            f'bag states {cov.get("states")} ' + (
                'INCOMPLETE' if cov['complete'] is False else 'not checked'
                if cov['complete'] is None else 'complete' if cov.get('every_topic')
                else 'complete, a node\'s topic silent (warning)'))
        print(f'  {controller:14s} {label:13s}: commands '
              f'{cmds}, late {late} ({100.0 * late / max(cmds, 1):.2f} %), missed '
              f'{st.get("missed_commands")}, publish max {st.get("publish_max_ms", 0):.2f} ms '
              f'({st.get("slow_publishes")} > 2 ms), simulator stalls {st.get("sim_stalls")} '
              f'(longest {st.get("sim_stall_max_ms", 0):.1f} ms), failsafe {st.get("failsafe")}, real-time '
              f'factor {st.get("realtime_factor", 0):.3f}, sim {st.get("sim_time_s", 0):.2f} s, '
              f'error {st.get("error")}, {cov_text}, load {os.getloadavg()[0]:.1f}', flush=True)
        key = f'{k:02d}.{controller}.{case}'
        what = f'{scenario.name} {opts.duration:g} s, {controller}, {label}'
        bench.figure(f'late_pct.{key}', 100.0 * late / max(cmds, 1), '%', what + f': late of {cmds} commands')
        bench.figure(f'missed.{key}', st.get('missed_commands'), '', what + ': watchdog-missed steps')
        bench.figure(f'publish_max_ms.{key}', st.get('publish_max_ms'), 'ms', what + ': longest step of publishes')
        bench.figure(f'rtf.{key}', st.get('realtime_factor'), 'x', what + ': real-time factor')
        bench.figure(f'sim_stalls.{key}', st.get('sim_stalls'), '', what + ': the simulator\'s own '
                     'stalls (its clock slipped; docs/graph.md, "Simulator stalls")')
        bench.figure(f'bag_complete.{key}', None if cov is None else cov.get('complete'), '', what + ': bag coverage')
        if cov is not None and cov['complete'] is not None and not cov.get('every_topic'):
            print('\n'.join('      ' + ln for ln in cov['lines'][1:6]), flush=True)
    (base / 'bench_realtime.json').write_text(json.dumps(
        [{'controller': c, 'case': b, 'status': s} for c, b, s in rows], indent=1,
        default=str))
    bench.finish()
    return 0


if __name__ == '__main__':
    sys.exit(main())
