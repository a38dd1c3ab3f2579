#!/usr/bin/env python3
"""Realtime graph CPU benchmark: each process's CPU seconds per simulated second, and the total.

    scripts/bench/bench_realtime_cpu.py [--scenario tuned_figure8] [--controller feso_smc]
                                  [--duration 20] [--cases idle busy] [--no-record]
                                  [--layouts composed separate] [--gc freeze nofreeze]
                                  [--telemetry-rate 50 0] [--before-after] [--pairs 1]
                                  [--py-spy PATH] [--out DIR]

Runs the real node graph in realtime (``experiment.prepare_graph`` / ``start_all``: the layout,
priorities and environment of ``run_experiment.sh --mode realtime``, recorded unless
``--no-record``) for ``--duration`` s of sim time per case: ``idle`` as the machine is, ``busy``
beside a ``while True: pass`` process at the default priority (one core kept busy). Each case
runs once per ``--layouts`` entry, interleaved (``world``: the realtime default, the simulator's
process hosting trajectory and disturbance, the controllers in a second; ``composed``: the
answering nodes in two processes beside the simulator's, ``--compose``; ``separate``: a process
per node, ``--separate``) and once per ``--gc`` entry
(``freeze``: the default, every node freezes its start-up objects out of the garbage collector;
``nofreeze``: ``HELI_GC_FREEZE=0``, as before) and once per ``--telemetry-rate`` (Hz of sim time
of the observers' telemetry in realtime, ``experiment.REALTIME_TELEMETRY_RATE_HZ``; 0: with every
answer, as before); ``--before-after`` instead runs two variants, ``before`` (``separate``,
``nofreeze``, telemetry with every answer: issue 29 A's graph) and ``after`` (the defaults),
``--pairs`` times over, so a before/after shares the machine's load of the
same minutes. ``--env-variant LABEL:NAME=VALUE`` adds every variant again with those environment
variables set for the graph (e.g. ``sync:RMW_FASTRTPS_PUBLICATION_MODE=SYNCHRONOUS``).
Per process, the CPU of each kind of thread too (``/proc/PID/task/*/stat`` by thread name:
``main`` the Python interpreter's, ``dds.udp`` Fast DDS's UDP receive threads, ``dds.asyn`` its
asynchronous sending thread, ``dds.ev`` its event thread).

The CPU of every process (``/proc/<pid>/stat``: user + system, every thread) is read when the
simulator's first progress line appears after ``--skip`` s of sim time and again at its last
progress line, so start-up (imports, numba's cache, discovery) and shutdown are not counted; the
sim time between the two lines is the divisor. Printed beside a host probe: the time of a
1e7-step pure-Python loop (``x += i``; issue 29's target, <= 0.2 CPU-s per sim-s for the whole
graph, is for a host where it takes about 0.7 s: the ``scaled`` figure is total x 0.7 / probe,
with the probe's CPU time measured while the graph runs (:class:`ConcurrentProbe`); the probe
before and after the run, with its wall time, is printed too) and the load average. Also
printed: late commands (answers to an older state than the last published), watchdog-missed
steps and the bag's coverage.

``--py-spy PATH``: also sample every process with py-spy (``PATH``: the py-spy executable, e.g.
from a scratch venv: it is not one of the project's requirements) over the measured interval and
write ``OUT/<case>/profile/<process>.txt`` (collapsed stacks with their sample counts, native
frames of the C extensions kept out) and print each process's top functions by their own and
their cumulative share. Not a test: the figures depend on the machine and its load.
"""
import argparse
import collections
import json
import os
import pathlib
import re
import signal
import subprocess
import sys
import tempfile
import time

WS = pathlib.Path(__file__).resolve().parents[1]
PROBE_REFERENCE_S = 0.7
"""The host of issue 29's target: a 1e7-step Python loop in about this long."""
TARGET_CPU_PER_SIM_S = 0.2


def probe_loop_s():
    """(wall s, CPU s) of one 1e7-step pure-Python loop (``x += i``), the host speed probe.

    The CPU time is the host's speed; the wall time is that and the share of a core the probe
    got: on a loaded machine (other processes runnable) the wall time grows and the CPU time
    does not, so the figures are scaled by the CPU time."""
    t, c = time.perf_counter(), time.process_time()
    x = 0
    for i in range(10_000_000):
        x += i
    return time.perf_counter() - t, time.process_time() - c


class ConcurrentProbe:
    """The probe while the graph runs: a thread of this process times a 1e6-step loop (its own
    CPU time, x 10 for the 1e7 figure) every 0.5 s, ~4 % of a core. On a shared machine the CPU
    time of a fixed piece of Python work changes by 2x within minutes (other work on the
    sibling hyperthreads and caches); the median of these samples is the host speed during the
    run itself, which the figures are scaled by."""

    def __init__(self):
        import threading
        self.samples = []
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def _run(self):
        while not self._stop.wait(0.5):
            c = time.thread_time()
            x = 0
            for i in range(1_000_000):
                x += i
            self.samples.append(10.0 * (time.thread_time() - c))

    def stop(self):
        self._stop.set()
        self._thread.join()
        s = sorted(self.samples)
        return s[len(s) // 2] if s else None


def host_line():
    wall, cpu = probe_loop_s()
    la = os.getloadavg()
    return cpu, (f'1e7-step loop {cpu:.2f} s CPU ({wall:.2f} s wall), load average '
                 f'{la[0]:.2f} {la[1]:.2f} {la[2]:.2f}, {os.cpu_count()} cores')


def cpu_s(pid):
    """User + system CPU of process ``pid`` (every thread) so far, s; None if it is gone
    (the graph driver's reader, ``experiment.process_cpu_s``)."""
    from heli_sim_pkg.run.experiment import process_cpu_s
    return process_cpu_s(pid)


def main_thread_cpu_s(pid):
    """User + system CPU of the main thread of ``pid`` (the Python interpreter's; the others are
    the DDS threads), s; None if it is gone."""
    return cpu_s(f'{pid}/task/{pid}')


def threads_cpu_s(pid):
    """``{thread kind: CPU s}`` of process ``pid``, its threads (``/proc/PID/task/*/stat``) grouped
    by their name with the digits dropped (``main`` for the Python interpreter's own thread;
    Fast DDS names its threads ``dds.udp.7412``, ``dds.ev.3``, ``dds.asyn.3`` ...); {} if gone."""
    out = collections.Counter()
    try:
        tids = os.listdir(f'/proc/{pid}/task')
    except OSError:
        return {}
    tck = os.sysconf('SC_CLK_TCK')
    for tid in tids:
        try:
            text = pathlib.Path(f'/proc/{pid}/task/{tid}/stat').read_text()
        except OSError:
            continue
        name = 'main' if tid == str(pid) else re.sub(r'\d+', '', text[text.index('(') + 1:
                                                                        text.rindex(')')])
        fields = text.rsplit(')', 1)[1].split()
        out[name] += (int(fields[11]) + int(fields[12])) / tck
    return dict(out)


PROGRESS = re.compile(r'progress: sim ([\d.]+) s')


def _frame(frame):
    """py-spy's 'function (path/file.py:123)' -> ('function', 'path/file.py', 123)."""
    m = re.fullmatch(r'\s*(.*?) \((.*?)(?::(\d+))?\)\s*', frame)
    if not m:
        return frame.strip(), '', 0
    return m.group(1), m.group(2), int(m.group(3) or 0)


_IDLE = re.compile(r'\.wait\(|sleep\(|sigwait\(')
_lines = {}


def _source_line(path, line):
    """The text of ``line`` of ``path`` (as py-spy names it: relative to an import root)."""
    if (path, line) not in _lines:
        text = ''
        for root in [''] + sys.path:
            f = pathlib.Path(root) / path
            if f.is_file():
                try:
                    text = f.read_text(errors='replace').splitlines()[line - 1]
                except (OSError, IndexError):
                    pass
                break
        _lines[(path, line)] = text
    return _lines[(path, line)]


def summarise_profile(path, top=12):
    """Lines about a py-spy raw profile (``--idle``: every sample of the Python threads): the
    share of samples waiting (the leaf frame on a ``.wait(`` / ``sleep(`` line: the wait set,
    the recorder's batch sleep) and, of the busy samples, each function's own and cumulative
    share."""
    own = collections.Counter()
    cum = collections.Counter()
    total = busy = 0
    for line in pathlib.Path(path).read_text().splitlines():
        stack, _, n = line.rpartition(' ')
        if not stack or not n.isdigit():
            continue
        n = int(n)
        total += n
        frames = [_frame(f) for f in stack.split(';')]
        func, file, lineno = frames[-1]
        if _IDLE.search(_source_line(file, lineno)):
            continue
        busy += n
        names = [f'{fn} ({fl.rsplit("/", 1)[-1]})' for fn, fl, _ in frames]
        own[names[-1]] += n
        for f in set(names):
            cum[f] += n
    if not total:
        return ['    (no samples)']
    lines = [f'    {total} samples, {100 * busy / total:.1f} % busy; of the busy ones, own time:']
    lines += [f'      {100 * c / busy:5.1f} %  {f}' for f, c in own.most_common(top)]
    lines.append('    cumulative:')
    lines += [f'      {100 * c / busy:5.1f} %  {f}' for f, c in cum.most_common(top + 8)]
    return lines


def run_case(scenario, controller, duration_s, out_dir, busy, record, skip_s, py_spy=None,
             compose=None):
    from heli_sim_pkg.run.experiment import check_coverage, final_status, prepare_graph

    out_dir = pathlib.Path(out_dir)
    burner = None
    if busy:
        code = (f'import time\nend = time.monotonic() + {duration_s + 120.0}\n'
                'while time.monotonic() < end: pass')
        burner = subprocess.Popen([sys.executable, '-c', code])
    spies = {}
    first = last = last_threads = None       # (sim s, {process: cpu s}, {process: threads})
    coverage = None
    try:
        graph = prepare_graph(scenario, controller, 'realtime', out_dir, record=record,
                              duration_s=duration_s, compose=compose)
        graph.start_all(record=record)
        sim = graph.procs['heli_sim']
        deadline = time.monotonic() + duration_s * 5 + 180.0   # hang guard
        seen = 0
        while sim.poll() is None and time.monotonic() < deadline and not graph.dead():
            lines = PROGRESS.findall(graph.log_text('heli_sim'))
            if len(lines) > seen:
                seen = len(lines)
                snap = {n: cpu_s(p.pid) for n, p in graph.procs.items()}
                snap.update({f'{n}:main': main_thread_cpu_s(p.pid) for n, p in graph.procs.items()})
                threads = {n: threads_cpu_s(p.pid) for n, p in graph.procs.items()}
                t_sim = float(lines[-1])
                if None not in snap.values():
                    if first is None and t_sim >= skip_s:
                        first = (t_sim, snap, threads)
                        if py_spy:
                            prof = out_dir / 'profile'
                            prof.mkdir(exist_ok=True)
                            for n, p in graph.procs.items():
                                # above the graph's SCHED_FIFO levels: at the default priority
                                # it samples only while the graph's threads sleep
                                spies[n] = subprocess.Popen(
                                    ['chrt', '-f', '90', py_spy, 'record', '--nonblocking',
                                     '--idle', '-p', str(p.pid), '-r', '200', '-f', 'raw',
                                     '-o', str(prof / f'{n}.txt'), '-d',
                                     str(max(1, int(duration_s - t_sim - 2)))],
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                    elif first is not None:
                        last = (t_sim, snap, threads)
                        # the threads' figures from the last snapshot that still had every thread
                        # kind of the first (at the simulator's last line its DDS threads may be
                        # gone already: their CPU is then in the process's figure only)
                        if all(k in threads.get(n, {}) for n in first[2] for k in first[2][n]):
                            last_threads = (t_sim, threads)
            time.sleep(0.02)
        for p in spies.values():
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.send_signal(signal.SIGINT)
                p.wait()
        graph.stop_all()
        if record:
            ok = check_coverage(out_dir, echo=lambda *_: None, prog='bench_realtime_cpu')
            try:
                cov = json.loads((out_dir / 'coverage.json').read_text())
                st = cov['topics']['/heli/state']
                coverage = (f'bag states {cov["steps"] - st["missing_steps"]}/{cov["steps"]} '
                            + ('complete' if ok else 'INCOMPLETE'))
            except (OSError, KeyError, ValueError):
                coverage = f'bag {"complete" if ok else "INCOMPLETE"}'
    finally:
        if burner is not None:
            burner.kill()
            burner.wait()
    status = final_status(out_dir) or {}
    if status.get('error') is None and not status:
        log = (out_dir / 'logs' / 'heli_sim.log').read_text(errors='replace')
        status = {'error': next((ln.split('stopped: ', 1)[1] for ln in log.splitlines()
                                 if 'stopped:' in ln), 'no final status')}
    per = None
    if first is not None and last is not None and last[0] > first[0]:
        span = last[0] - first[0]
        per = {n: (last[1][n] - first[1][n]) / span for n in first[1]}
        per['_span_s'] = span
        t_span = last_threads[0] - first[0] if last_threads else 0.0
        per['_threads'] = {n: {k: (c - first[2][n].get(k, 0.0)) / t_span
                               for k, c in sorted(last_threads[1][n].items())}
                           for n in last_threads[1]} if t_span > 0 else {}
    return status, per, coverage, priorities_of(graph)


def priorities_of(graph):
    return dict(graph.priorities)


def _summary(row):
    """One run in the summary: its total (scaled), late of commands, missed; or how it stopped."""
    st = row['status']
    if st.get('error'):
        return f'STOPPED ({str(st["error"])[:60]}...)'
    if row.get('total') is None:
        return 'no figures'
    return (f'{row["total"]:.3f} ({row["total"] * PROBE_REFERENCE_S / row["probe_s"]:.2f}), late '
            f'{st.get("late_commands")} of {st.get("commands")}, missed {st.get("missed_commands")}')


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--scenario', default='tuned_figure8')
    ap.add_argument('--controller', default='feso_smc')
    ap.add_argument('--cases', nargs='+', choices=('idle', 'busy'), default=['idle', 'busy'])
    ap.add_argument('--duration', type=float, default=20.0, help='sim seconds per run')
    ap.add_argument('--skip', type=float, default=2.0,
                    help='sim seconds at the start not counted (the loop settling)')
    ap.add_argument('--no-record', action='store_true', help='run without the recorder')
    ap.add_argument('--layouts', nargs='+', choices=('composed', 'separate', 'world'),
                    default=['world'],
                    help='the graph layouts, each case run once per layout, interleaved')
    ap.add_argument('--gc', nargs='+', choices=('freeze', 'nofreeze'), default=['freeze'],
                    help='the garbage-collector variants (HELI_GC_FREEZE), interleaved')
    ap.add_argument('--telemetry-rate', nargs='+', type=float, default=None, metavar='HZ',
                    help='realtime observer telemetry rates to run (default: the shipped one)')
    ap.add_argument('--before-after', action='store_true',
                    help="two variants: issue 29 A's graph (separate, nofreeze, telemetry 0) and "
                         'the defaults (composed, freeze, the shipped telemetry rate)')
    ap.add_argument('--env-variant', action='append', default=[], metavar='LABEL:NAME=VALUE[,...]',
                    help='also run every variant with these environment variables set (for the '
                         'graph\'s processes), labelled LABEL; repeatable, interleaved with the '
                         'runs without (e.g. sync:RMW_FASTRTPS_PUBLICATION_MODE=SYNCHRONOUS)')
    ap.add_argument('--pairs', type=int, default=1, help='how many times the cases x layouts repeat')
    ap.add_argument('--py-spy', default=None, metavar='PATH',
                    help='py-spy executable: also profile every process (collapsed stacks)')
    ap.add_argument('--out', default=None)
    argv = sys.argv[1:] if argv is None else argv
    opts = ap.parse_args(argv)
    # the harness's JSON result (commit, machine, load; scripts/bench/harness.py) beside this
    # script's own bench_realtime_cpu.json in --out (the per-process rows and run statuses)
    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import harness
    bench = harness.Bench('bench_realtime_cpu', argv, probe=False)

    from heli_graph import claim_domain_id
    from heli_sim_pkg.world.scenario import load_scenario

    if not os.environ.get('ROS_DOMAIN_ID'):
        domain, _lock = claim_domain_id()
        os.environ['ROS_DOMAIN_ID'] = str(domain)
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    scenario = load_scenario(opts.scenario)
    base = pathlib.Path(opts.out or tempfile.mkdtemp(prefix='bench_realtime_cpu_'))
    print(f'bench_realtime_cpu: {scenario.name}, {opts.controller}, realtime, '
          f'{opts.duration:g} s per run ({opts.skip:g} s skipped), '
          f'{"no recorder" if opts.no_record else "recorded"}, out {base}', flush=True)
    rows = []
    from heli_sim_pkg.run import experiment
    rates = opts.telemetry_rate or [experiment.REALTIME_TELEMETRY_RATE_HZ]
    variants = [(layout, gc, hz) for layout in opts.layouts for gc in opts.gc for hz in rates]
    if opts.before_after:
        variants = [('separate', 'nofreeze', 0.0), ('world', 'freeze', rates[0])]
    envs = [('', {})]
    for text in opts.env_variant:
        label, _, assigns = text.partition(':')
        try:
            envs.append((label, dict(a.split('=', 1) for a in assigns.split(','))))
        except ValueError:
            ap.error(f'--env-variant {text!r}: expected LABEL:NAME=VALUE[,NAME=VALUE...]')
        if not label or not envs[-1][1]:
            ap.error(f'--env-variant {text!r}: expected LABEL:NAME=VALUE[,NAME=VALUE...]')
    runs = [(pair, case) + v + (e,) for pair in range(max(1, opts.pairs)) for case in opts.cases
            for v in variants for e in envs]
    seen_layouts = set()
    saved_env = {name: os.environ.get(name) for _l, e in envs for name in e}
    for k, (pair, case, layout, gc, hz, (env_label, env_set)) in enumerate(runs):
        for name, value in saved_env.items():
            if value is None:
                os.environ.pop(name, None)
            else:
                os.environ[name] = value
        os.environ.update(env_set)
        os.environ['HELI_GC_FREEZE'] = '0' if gc == 'nofreeze' else '1'
        experiment.REALTIME_TELEMETRY_RATE_HZ = hz       # read by node_parameters at each run
        layout_name = layout
        if opts.before_after:
            layout = 'before' if gc == 'nofreeze' else 'after'
        elif len(opts.gc) > 1:
            layout = f'{layout}+{gc}'
        if len(rates) > 1 and not opts.before_after:
            layout = f'{layout}+telemetry{hz:g}'
        if env_label:
            layout = f'{layout}+{env_label}'
        probe0, before = host_line()
        during = ConcurrentProbe()
        run_dir = base / f'{k:02d}_{case}_{layout}'
        status, per, coverage, prio = run_case(
            scenario, opts.controller, opts.duration, run_dir, case == 'busy',
            not opts.no_record, opts.skip, opts.py_spy,
            compose={'composed': True, 'separate': False, 'world': 'world'}[layout_name])
        probe_during = during.stop()
        probe1, after = host_line()
        probe = probe_during or 0.5 * (probe0 + probe1)
        if layout not in seen_layouts:
            seen_layouts.add(layout)
            print(f'  realtime priorities ({layout}): '
                  + ', '.join(f'{n} {p}' for n, p in prio.items()))
        label = ('one core busy' if case == 'busy' else 'idle') + f', {layout}'
        key = f'{case}.{layout}' + (f'.{pair + 1}' if opts.pairs > 1 else '')
        main = None
        print(f'  {label}: host before: {before}; after: {after}; during the run: 1e7-step '
              f'loop {probe:.2f} s CPU (median of {len(during.samples)} samples)', flush=True)
        if per is None:
            print(f'    no CPU figures (the run did not step long enough): error '
                  f'{status.get("error")}', flush=True)
        else:
            span = per.pop('_span_s')
            threads = per.pop('_threads')
            main = {n.split(':')[0]: per.pop(n) for n in list(per) if n.endswith(':main')}
            total = sum(per.values())
            scaled = total * PROBE_REFERENCE_S / probe
            print(f'    CPU-s per sim-s over {span:.1f} s of sim time (the Python main thread\'s '
                  'part in brackets, the rest is DDS threads): ' + ', '.join(
                      f'{n} {c:.3f} ({main[n]:.3f})' for n, c in per.items())
                  + f'; total {total:.3f}', flush=True)
            for n, th in threads.items():
                print(f'      {n} per thread kind: ' + ', '.join(
                    f'{k} {c:.3f}' for k, c in sorted(th.items(), key=lambda kv: -kv[1])
                    if c >= 0.0005), flush=True)
            bench.figure(f'cpu_per_sim_s.{key}.total', total, 'CPU-s/sim-s', f'{label}: the whole graph')
            bench.figure(f'cpu_per_sim_s.{key}.total_scaled', scaled, 'CPU-s/sim-s',
                         f'{label}: the whole graph scaled to a {PROBE_REFERENCE_S:g}-s probe')
            for n, c in per.items():
                bench.figure(f'cpu_per_sim_s.{key}.{n}', c, 'CPU-s/sim-s', f'{label}: {n}')
            print(f'    total scaled to a {PROBE_REFERENCE_S:g}-s probe: {scaled:.3f} '
                  f'(target <= {TARGET_CPU_PER_SIM_S:g}: '
                  f'{"met" if scaled <= TARGET_CPU_PER_SIM_S else "not met"})', flush=True)
        cmds = status.get('commands', 0) or 0
        late = status.get('late_commands', 0) or 0
        bench.figure(f'late_commands.{key}', late, '', f'{label}: late commands of {cmds}')
        bench.figure(f'probe_s.{key}', probe, 's', f'{label}: 1e7-step loop CPU s during the run')
        print(f'    commands {cmds}, late {late} ({100.0 * late / max(cmds, 1):.2f} %), missed '
              f'{status.get("missed_commands")}, failsafe {status.get("failsafe")}, sim '
              f'{status.get("sim_time_s", 0):.2f} s, real-time factor '
              f'{status.get("realtime_factor", 0):.3f}, error {status.get("error")}, '
              f'{coverage or "not recorded"}', flush=True)
        if opts.py_spy:
            for f in sorted((run_dir / 'profile').glob('*.txt')):
                print(f'    profile {f.stem}:')
                print('\n'.join(summarise_profile(f)), flush=True)
        rows.append({'case': case, 'layout': layout, 'probe_s': probe,
                     'total': None if per is None else sum(per.values()), 'cpu_per_sim_s': per,
                     'main_thread_cpu_per_sim_s': main,
                     'threads_cpu_per_sim_s': None if per is None else threads,
                     'status': status, 'coverage': coverage,
                     'priorities': prio})
    print('  summary (total CPU-s per sim-s, scaled to a '
          f'{PROBE_REFERENCE_S:g}-s probe in brackets; late commands of commands):')
    for case in opts.cases:
        for layout in dict.fromkeys(r['layout'] for r in rows):
            got = [r for r in rows if r['case'] == case and r['layout'] == layout]
            print(f'    {case}, {layout}: ' + '; '.join(_summary(r) for r in got))
    (base / 'bench_realtime_cpu.json').write_text(json.dumps(rows, indent=1, default=str))
    bench.finish()
    return 0


if __name__ == '__main__':
    sys.exit(main())
