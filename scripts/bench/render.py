#!/usr/bin/env python3
"""Render the recorded benchmark results (``docs/bench/<bench>/*.json``) into ``docs/bench/README.md``.

    scripts/bench/render.py            # write docs/bench/README.md from the JSON files beside it
    scripts/bench/render.py --check    # exit 1 if README.md is not what the JSON files give
    scripts/bench/render.py --dir D    # another folder of results (D/README.md)

One section per benchmark: the newest file's figures as a table, with its date, commit, command
line and host probe (load average at start and end), and the earlier files listed. The docs cite
these sections instead of copying figures (docs/testing.md, "Benchmarks"); the test suite checks
that the committed README.md is what this renders.
"""
import argparse
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import harness  # noqa: E402

HEADER = """# Benchmark results (rendered: do not edit)

Rendered by `scripts/bench/render.py` from the JSON files in this folder, which the benchmarks
under `scripts/bench/` write (`HELI_BENCH_DIR=docs/bench python scripts/bench/bench_X.py ...`;
the harness: `scripts/bench/harness.py`). Each section shows the newest result of one benchmark.
The figures depend on the machine and on its load when they were taken: both are given.
"""


def _fmt(value):
    if value is None:
        return '—'
    if isinstance(value, bool):
        return str(value).lower()
    if isinstance(value, float):
        a = abs(value)
        if a == 0 or 0.01 <= a < 1e6:
            return f'{value:.4g}' if a < 100 else f'{value:.1f}'
        return f'{value:.3g}'
    if isinstance(value, (list, tuple)):
        return ', '.join(_fmt(v) for v in value)
    if isinstance(value, dict):
        return ', '.join(f'{k} {_fmt(v)}' for k, v in value.items())
    return str(value)


def collect(folder):
    """``{bench: [doc, ...]}`` of every result under ``folder`` (``<bench>/*.json``), oldest first."""
    out = {}
    for path in sorted(pathlib.Path(folder).glob('*/*.json')):
        doc = harness.load_result(path)
        doc['_file'] = path.relative_to(folder).as_posix()
        out.setdefault(doc['bench'], []).append(doc)
    for docs in out.values():
        docs.sort(key=lambda d: (d['date_utc'], d['_file']))
    return out


def render(folder):
    """The README.md text for the results under ``folder``."""
    lines = [HEADER]
    results = collect(folder)
    if not results:
        lines.append('No results recorded yet.\n')
    for bench in sorted(results):
        docs = results[bench]
        d = docs[-1]
        h = d['host']
        la0, la1 = h.get('load_avg_start') or [None] * 3, h.get('load_avg_end') or [None] * 3
        commit = (d['commit'] or 'no git')[:10] + (' (uncommitted changes)' if d.get('dirty') else '')
        lines.append(f'## {bench}\n')
        lines.append(f"`scripts/bench/{bench}.py {' '.join(d.get('argv') or [])}`".replace(' `', '`') + '\n')
        lines.append(f"- taken {d['date_utc']} at commit {commit}, {_fmt(d.get('wall_s'))} s; "
                     f"file [{d['_file']}]({d['_file']})")
        lines.append(f"- host: {h.get('cpu_model')}, {h.get('cores')} cores, Python {h.get('python')}; "
                     f"load average {_fmt(la0)} at the start, {_fmt(la1)} at the end; a busy loop got "
                     f"{_fmt(100 * h['busy_loop_core_share'] if h.get('busy_loop_core_share') is not None else None)} "
                     f"% of a core; 1-ms sleep overshoot p99 {_fmt(h.get('sleep_1ms_overshoot_p99_ms'))} ms\n")
        lines.append('| figure | value | unit | what |')
        lines.append('| --- | --- | --- | --- |')
        for key, f in d['figures'].items():
            lines.append(f"| `{key}` | {_fmt(f['value'])} | {f.get('unit', '')} | {f.get('what', '')} |")
        lines.append('')
        if len(docs) > 1:
            lines.append('Earlier results: ' + ', '.join(f"[{x['date_utc']}]({x['_file']})" for x in docs[:-1])
                         + '.\n')
    return '\n'.join(lines).rstrip('\n') + '\n'


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--dir', default=str(harness.RECORD_DIR), help='folder of results (default docs/bench)')
    ap.add_argument('--check', action='store_true', help='exit 1 if README.md differs from the rendering')
    a = ap.parse_args(argv)
    folder = pathlib.Path(a.dir)
    try:
        text = render(folder)
    except ValueError as exc:
        print(f'render.py: {exc}', file=sys.stderr)
        return 2
    target = folder / 'README.md'
    if a.check:
        have = target.read_text() if target.exists() else None
        if have != text:
            print(f'render.py: {target} is not what the JSON files beside it give: run '
                  f'scripts/bench/render.py (never edit it by hand)', file=sys.stderr)
            return 1
        return 0
    folder.mkdir(parents=True, exist_ok=True)
    target.write_text(text)
    print(f'render.py: wrote {target}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
