"""The one harness every benchmark under scripts/bench/ uses: a host probe, the figures, a JSON file.

A benchmark makes a :class:`Bench` when it starts (that prints the host probe: CPU, cores, load
average, the share of a core a busy loop gets, the 99th percentile of a 1-ms sleep's overshoot),
prints its figures as before and files each with :meth:`Bench.figure`, and calls
:meth:`Bench.finish` at the end, which writes one JSON file::

    {"schema": 1, "bench": "bench_plant", "argv": [...], "date_utc": "2026-12-24T16:05:00Z",
     "wall_s": 41.2, "commit": "<40 hex>", "dirty": false,
     "host": {"node", "cpu_model", "cores", "python", "platform", "load_avg_start",
              "load_avg_end", "busy_loop_core_share", "sleep_1ms_overshoot_p99_ms"},
     "figures": {"rk4_step_us": {"value": 24.2, "unit": "us", "what": "RK4 step (HeliPlant.step)"}}}

to ``$HELI_BENCH_DIR/<bench>/<date>-<commit>.json`` (default ``results/bench/``, not committed).
The figures the docs cite are recorded with ``HELI_BENCH_DIR=docs/bench`` and committed;
``scripts/bench/render.py`` turns the newest file of each benchmark into ``docs/bench/README.md``,
so no figure is copied by hand (docs/testing.md, "Benchmarks").

Plain Python (no rclpy, no project import): a benchmark imports it before anything heavy.
"""
import datetime
import json
import math
import os
import pathlib
import platform
import subprocess
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
ENV_DIR = 'HELI_BENCH_DIR'
DEFAULT_DIR = ROOT / 'results' / 'bench'
RECORD_DIR = ROOT / 'docs' / 'bench'
SCHEMA = 1


def cpu_model():
    """The CPU's model name from /proc/cpuinfo (else platform.processor() or the machine)."""
    try:
        with open('/proc/cpuinfo') as fh:
            for ln in fh:
                if ln.startswith('model name'):
                    return ln.split(':', 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def git_commit(root=ROOT):
    """``(commit, dirty)`` of the checkout: the HEAD's hash and whether tracked files other than
    the docs (``docs/``, ``*.md``) differ from it (untracked files and edits of the docs do not
    change what is measured); ``(None, None)`` outside a git checkout."""
    try:
        head = subprocess.run(['git', '-C', str(root), 'rev-parse', 'HEAD'], capture_output=True,
                              text=True, timeout=30)
        if head.returncode != 0:
            return None, None
        status = subprocess.run(['git', '-C', str(root), 'status', '--porcelain', '--untracked-files=no',
                                 '--', '.', ':!docs', ':!*.md'], capture_output=True, text=True, timeout=30)
        return head.stdout.strip(), bool(status.stdout.strip())
    except (OSError, subprocess.SubprocessError):
        return None, None


def host_probe(busy_s=0.5, sleeps=200):
    """What the host gives a benchmark now: CPU, cores, load average, the share of a core a busy
    loop gets over ``busy_s``, and the 99th percentile of a 1-ms sleep's overshoot (``sleeps``)."""
    w0, c0 = time.monotonic(), time.process_time()
    while time.monotonic() - w0 < busy_s:
        pass
    share = (time.process_time() - c0) / (time.monotonic() - w0)
    over = []
    for _ in range(sleeps):
        t = time.monotonic()
        time.sleep(0.001)
        over.append(time.monotonic() - t - 0.001)
    over.sort()
    return {'node': platform.node(), 'cpu_model': cpu_model(), 'cores': os.cpu_count(),
            'python': platform.python_version(), 'platform': platform.platform(),
            'load_avg_start': [round(x, 2) for x in os.getloadavg()],
            'busy_loop_core_share': round(share, 3),
            'sleep_1ms_overshoot_p99_ms': round(over[max(0, int(0.99 * len(over)) - 1)] * 1e3, 3)}


def probe_line(host):
    """The host probe as the one line a benchmark prints first."""
    la = host['load_avg_start']
    return (f"host: {host['cpu_model']}, {host['cores']} cores, load average {la[0]:.1f} {la[1]:.1f} "
            f"{la[2]:.1f}, a busy loop got {100 * host['busy_loop_core_share']:.0f} % of a core, "
            f"1-ms sleep overshoot p99 {host['sleep_1ms_overshoot_p99_ms']:.2f} ms")


def _plain(value):
    """A JSON-safe copy: numpy scalars and arrays to Python, NaN and infinities to None."""
    if hasattr(value, 'tolist'):
        value = value.tolist()
    if isinstance(value, bool) or value is None or isinstance(value, str):
        return value
    if isinstance(value, int):
        return value
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    raise TypeError(f'a benchmark figure must be a number, a string, a bool, None or a list/dict '
                    f'of them; got {type(value).__name__}: {value!r}')


class Bench:
    """One run of one benchmark: the host probe (printed at once), the figures, the JSON file.

    ``name``: the benchmark (its script's name, ``bench_plant``); ``argv``: its command line
    (default ``sys.argv[1:]``); ``out_dir``: where the file goes (default ``$HELI_BENCH_DIR``,
    else ``results/bench``); ``probe``: False skips the probe's busy loop and sleeps (a worker
    process of a benchmark, a test).
    """

    def __init__(self, name, argv=None, out_dir=None, probe=True, echo=print):
        if not name or not all(c.isalnum() or c in '_-' for c in name):
            raise ValueError(f'Bench name {name!r}: expected letters, digits, _ or -')
        self.name = name
        self.argv = list(sys.argv[1:] if argv is None else argv)
        self.out_dir = pathlib.Path(out_dir or os.environ.get(ENV_DIR) or DEFAULT_DIR)
        self.echo = echo
        self.started = time.time()
        self._t0 = time.monotonic()
        self.host = host_probe() if probe else host_probe(busy_s=0.0, sleeps=1)
        self.figures = {}
        self.path = None
        if echo is not None:
            echo(probe_line(self.host), flush=True)

    def figure(self, key, value, unit='', what=''):
        """File a figure under ``key`` (``rk4_step_us``, ``rtf.feso_smc.ideal``); returns ``value``.
        A key filed twice keeps the last value."""
        if not isinstance(key, str) or not key:
            raise ValueError(f'{self.name}: a figure key must be a non-empty string, got {key!r}')
        self.figures[key] = {'value': _plain(value), 'unit': str(unit), 'what': str(what)}
        return value

    def result(self):
        """The JSON document of this run as it stands (:meth:`finish` writes it)."""
        commit, dirty = git_commit()
        host = dict(self.host, load_avg_end=[round(x, 2) for x in os.getloadavg()])
        date = datetime.datetime.fromtimestamp(self.started, datetime.timezone.utc)
        return {'schema': SCHEMA, 'bench': self.name, 'argv': self.argv,
                'date_utc': date.strftime('%Y-%m-%dT%H:%M:%SZ'),
                'wall_s': round(time.monotonic() - self._t0, 3), 'commit': commit, 'dirty': dirty,
                'host': host, 'figures': self.figures}

    def finish(self):
        """Write the JSON file (``<out_dir>/<bench>/<date>-<commit>.json``), say where; returns its path."""
        doc = self.result()
        stamp = doc['date_utc'].replace('-', '').replace(':', '')
        folder = self.out_dir / self.name
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / f"{stamp}-{(doc['commit'] or 'nogit')[:10]}.json"
        path.write_text(json.dumps(doc, indent=1) + '\n')
        self.path = path
        if self.echo is not None:
            self.echo(f'{self.name}: {len(self.figures)} figures written to {path}', flush=True)
        return path


def own_domain(prog):
    """Give a graph benchmark a ROS domain of its own, locked (``run.experiment.choose_domain``:
    a fixed unlocked one could meet a test's or another run's), discovery on localhost.
    Returns False, with the reason on stderr, when the domain set is held by another run."""
    from heli_sim_pkg.run.experiment import DomainInUse, choose_domain
    try:
        choose_domain(prog=prog)
    except DomainInUse as exc:
        print(f'{prog}: {exc}', file=sys.stderr)
        return False
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    return True


def load_result(path):
    """A benchmark's JSON file, checked: a ValueError names the file and what is wrong."""
    path = pathlib.Path(path)
    try:
        doc = json.loads(path.read_text())
    except (OSError, json.JSONDecodeError) as exc:
        raise ValueError(f'{path}: not a readable benchmark result ({exc})') from None
    if not isinstance(doc, dict) or doc.get('schema') != SCHEMA:
        got = doc.get('schema') if isinstance(doc, dict) else doc
        raise ValueError(f'{path}: schema: expected {SCHEMA}, got {got!r}')
    for field in ('bench', 'date_utc', 'commit', 'host', 'figures'):
        if field not in doc:
            raise ValueError(f'{path}: {field}: missing')
    if not isinstance(doc['figures'], dict) or not all(
            isinstance(f, dict) and 'value' in f for f in doc['figures'].values()):
        raise ValueError(f'{path}: figures: expected {{key: {{value, unit, what}}}}')
    return doc
