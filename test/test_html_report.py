"""report.html of the demo, of its scenario and of its campaign, opened in headless Chromium.

One short demo (the 1-s scenario of test_demo_driver with SMC and FESO-SMC through the real
graph, and its 2-run campaign) writes three pages: DIR/report.html, DIR/demo_short/report.html
and DIR/campaign/demo_tiny/report.html. Each is opened from disk in headless Chromium with
every host name unresolvable (so nothing can come from the network): no script error on the
console or in the page, every chart drawn; parsed in Python: its tables are the Markdown
report's, its images the PNG files byte for byte, its time series the bag's values.
"""
import base64
import html
import html.parser
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from test_demo_driver import CAMPAIGN, SCENARIO

WS = Path(__file__).resolve().parents[1]
MAX_PAGE_BYTES = 5 * 1024 * 1024   # "a few MB at most" (docs/report.md, "report.html")


def browser():
    for name in ('chromium-headless-shell', 'chromium', 'chromium-browser'):
        path = shutil.which(name)
        if path:
            return path
    pytest.fail('no headless Chromium on PATH (chromium-headless-shell or chromium): '
                'scripts/setup.sh installs Debian\'s chromium-headless-shell; or apt-get '
                'install chromium-headless-shell')


def open_page(page: Path, profile: Path, screenshot: Path = None):
    """``(dom, console_errors)`` of ``page`` in headless Chromium, offline."""
    cmd = [browser(), '--headless', '--no-sandbox', '--disable-gpu', '--no-first-run',
           f'--user-data-dir={profile}', '--host-resolver-rules=MAP * ~NOTFOUND',
           '--enable-logging=stderr', '--v=0', '--window-size=1280,4000']
    cmd += [f'--screenshot={screenshot}'] if screenshot else ['--dump-dom']
    proc = subprocess.run(cmd + [page.resolve().as_uri()], capture_output=True, text=True,
                          timeout=120)
    assert proc.returncode == 0, proc.stderr[-3000:]
    errors = [ln for ln in proc.stderr.splitlines()
              if 'CONSOLE' in ln and ('Uncaught' in ln or ':ERROR:CONSOLE' in ln)]
    return proc.stdout, errors


class Tables(html.parser.HTMLParser):
    """Every table of a page as rows of cell texts; the img sources; the canvases' attributes."""

    def __init__(self):
        super().__init__()
        self.tables, self.images, self.canvases = [], [], []
        self._cell = None

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == 'table':
            self.tables.append([])
        elif tag == 'tr':
            self.tables[-1].append([])
        elif tag in ('td', 'th'):
            self._cell = []
        elif tag == 'br' and self._cell is not None:
            self._cell.append(' ')
        elif tag == 'img':
            self.images.append(a.get('src', ''))
        elif tag == 'canvas':
            self.canvases.append(a)

    def handle_endtag(self, tag):
        if tag in ('td', 'th') and self._cell is not None:
            self.tables[-1][-1].append(' '.join(''.join(self._cell).split()))
            self._cell = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell.append(data)


def md_tables(md: str):
    """The Markdown's tables as rows of cell texts (markup removed), written independently of
    the converter: split on unescaped pipes, drop the separator row."""
    tables, cur = [], None
    for ln in md.splitlines():
        if not ln.startswith('|'):
            cur = None
            continue
        if re.match(r'^\|(\s*-{3,}\s*\|)+\s*$', ln):
            continue
        if cur is None:
            cur = []
            tables.append(cur)
        cells = re.split(r'(?<!\\)\|', ln.strip()[1:-1])
        row = []
        for c in cells:
            c = re.sub(r'!?\[([^\]]*)\]\([^)]*\)', r'\1', c)
            c = c.replace('**', '').replace('`', '').replace('\\|', '|')
            c = re.sub(r'<br\s*/?>', ' ', c)
            row.append(' '.join(c.split()))
        cur.append(row)
    return tables


@pytest.fixture
def demo(tmp_path, ros_env):
    scenario = tmp_path / 'demo_short.yaml'
    scenario.write_text(SCENARIO)
    spec = tmp_path / 'demo_tiny.yaml'
    spec.write_text(CAMPAIGN.format(scenario=scenario))
    out = tmp_path / 'demo'
    proc = subprocess.run([sys.executable, '-m', 'heli_sim_pkg.campaign.demo', '--out', str(out),
                           '--scenarios', str(scenario), '--controllers', 'smc', 'feso_smc',
                           '--campaigns', str(spec)], env=dict(ros_env, MPLBACKEND='Agg'),
                          cwd=WS, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    return out


def root_attrs(dom: str) -> dict:
    """The attributes of the dumped DOM's <html> element (where the viewer reports)."""
    tag = re.search(r'<html\b[^>]*>', dom).group(0)
    return dict(re.findall(r'([\w-]+)="([^"]*)"', tag))


def check_page(page: Path, profile: Path):
    """The checks every page passes; returns (parsed page, series spec or None)."""
    text = page.read_text(encoding='utf-8')
    assert page.stat().st_size < MAX_PAGE_BYTES
    # self-contained: nothing to fetch (no external src, stylesheet or script)
    assert not re.search(r'(src|href)="(https?:)?//', text)
    assert '<link' not in text
    md = page.with_suffix('.md').read_text(encoding='utf-8')
    parsed = Tables()
    parsed.feed(text)
    # the tables are the Markdown report's, cell by cell (the numbers included)
    want = md_tables(md)
    assert want and parsed.tables == want
    # every figure of the Markdown inlined, byte for byte
    figs = re.findall(r'^!\[[^\]]*\]\(([^)]+)\)$', md, re.M)
    assert len(parsed.images) == len(figs)
    for src, f in zip(parsed.images, figs):
        head, b64 = src.split(',', 1)
        assert head == 'data:image/png;base64'
        assert base64.b64decode(b64) == (page.parent / f).read_bytes()
    m = re.search(r'id="heli-series">(.*?)</script>', text, re.S)
    spec = json.loads(m.group(1)) if m else None
    # rendered: no script error, every chart drawn
    dom, errors = open_page(page, profile)
    assert errors == [], errors
    attrs = root_attrs(dom)
    assert 'data-heli-errors' not in attrs, attrs
    if spec is not None:
        n = sum(len(g['charts']) for g in spec['groups'])
        assert attrs.get('data-heli-charts') == str(n), attrs
        drawn = Tables()
        drawn.feed(dom)
        assert len(drawn.canvases) == n
        assert all(int(c['data-drawn']) > 10 for c in drawn.canvases), drawn.canvases
    return parsed, spec


def test_demo_and_campaign_reports_open_in_a_headless_browser(demo, tmp_path):
    from heli_sim_pkg.analysis import attitude_errors_deg, load_run
    profile = tmp_path / 'chromium-profile'
    top, scen, camp = (demo / 'report.html', demo / 'demo_short' / 'report.html',
                       demo / 'campaign' / 'demo_tiny' / 'report.html')
    # the scenario page: its tables and figures, and ten charts (3 attitude errors + 4
    # commands per controller; an attitude scenario has no position error)
    _, spec = check_page(scen, profile)
    charts = spec['groups'][0]['charts']
    assert [c['title'].split(' ')[0] for c in charts] == ['roll', 'pitch', 'yaw', 'collective',
                                                          'lon', 'lat', 'tail']
    assert [t['name'] for t in charts[0]['traces']] == ['smc', 'feso_smc']
    # the roll error trace is the bag's state minus setpoint (201 states: not decimated)
    run = load_run(demo / 'runs' / 'demo_short_smc' / 'bag')
    err = attitude_errors_deg(run)
    tr = charts[0]['traces'][0]
    t = np.frombuffer(base64.b64decode(tr['t']), '<f4')
    v = np.frombuffer(base64.b64decode(tr['v']), '<f4')
    assert tr['n'] == len(err['t_s']) == 201     # states 0 .. 1 s
    np.testing.assert_array_equal(t, err['t_s'].astype('<f4'))
    np.testing.assert_array_equal(v, err['roll'].astype('<f4'))
    # the campaign page: its tables (the campaign's numbers) and its box plot
    parsed, spec = check_page(camp, profile)
    assert spec is None and len(parsed.images) == 1
    assert any(row[:2] == ['gust', 'feso_smc'] for t in parsed.tables for row in t)
    # ... and they are the table's: per controller one run, its error median = its headline
    # error (an attitude family: the largest attitude max |error|), as results.parquet has it
    from heli_sim_pkg.campaign.report import headline_error
    from heli_sim_pkg.campaign.runner import read_table
    rows = read_table(camp.parent).to_pylist()
    family = next(t for t in parsed.tables if t[0][:4] == ['controller', 'gains', 'profile',
                                                           'runs'])
    col = family[0].index('error median [5 %, 95 %]')
    assert sorted(r[0] for r in family[1:]) == sorted(r['controller'] for r in rows)
    for r in family[1:]:
        row = next(x for x in rows if x['controller'] == r[0])
        assert r[3] == '1' and row['status'] == 'ok'
        assert float(r[col].split(' ')[0]) == pytest.approx(headline_error(row, False), rel=2e-3)
    # the top page: its tables, the scenario's charts again, links to the other two pages
    _, spec = check_page(top, profile)
    assert [g['title'] for g in spec['groups']] == ['demo_short']
    text = top.read_text()
    assert 'href="demo_short/report.html"' in text
    assert 'href="campaign/demo_tiny/report.html"' in text
    # one screenshot (looked at by hand once: docs/testing.md)
    shot = tmp_path / 'scenario.png'
    open_page(scen, profile, screenshot=shot)
    assert shot.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n' and shot.stat().st_size > 20000


def test_a_script_error_is_caught(tmp_path):
    """The checks above can fail: a page with an uncaught error, and a report whose series
    do not decode, are both reported."""
    from heli_sim_pkg.analysis.html_report import write_html_report
    bad = tmp_path / 'bad.html'
    bad.write_text('<!DOCTYPE html><html><body><script>notDefined();</script></body></html>')
    _, errors = open_page(bad, tmp_path / 'p')
    assert errors and 'Uncaught ReferenceError' in errors[0]
    md = tmp_path / 'report.md'
    md.write_text('# R\n')
    tr = {'name': 'smc', 'color': '#000', 'n': 5, 't': 'AAAAAA==', 'v': 'AAAAAA=='}
    page = write_html_report(md, series=[{'title': 'g', 'charts': [
        {'title': 'c', 'unit': 'm', 'traces': [tr], 'marks': []}]}])
    dom, errors = open_page(page, tmp_path / 'p')
    attrs = root_attrs(dom)
    assert attrs.get('data-heli-errors') == '1' and '5 expected' in dom
    assert 'data-heli-charts' not in attrs


INTERACT = """<script>
(function () {
  var c = document.querySelectorAll('canvas');
  var r = c[0].getBoundingClientRect();
  function ev(type, el, x, extra) {
    var e = new MouseEvent(type, Object.assign({bubbles: true, clientX: r.left + x,
                                                clientY: r.top + 50}, extra || {}));
    el.dispatchEvent(e);
  }
  var out = {};
  ev('mousedown', c[0], 200); ev('mousemove', c[0], 400); ev('mouseup', window, 400);
  out.drag = Array.prototype.map.call(c, function (x) { return x.getAttribute('data-range'); });
  c[1].dispatchEvent(new WheelEvent('wheel', {bubbles: true, cancelable: true, deltaY: 100,
                                              clientX: r.left + 300, clientY: r.top + 50}));
  out.wheel = c[1].getAttribute('data-range');
  ev('dblclick', c[2], 300);
  out.reset = c[0].getAttribute('data-range');
  var before = c[0].getAttribute('data-drawn');
  document.querySelector('.heli-legend span').click();
  out.hidden = [before, c[0].getAttribute('data-drawn')];
  document.documentElement.setAttribute('data-test', JSON.stringify(out));
})();
</script>"""


def test_drag_wheel_reset_and_legend_act_on_every_chart_of_a_scenario(tmp_path):
    """The viewer's interactions, driven by synthetic events in the real browser: a drag zooms
    every chart of the group to the same narrower span, the wheel zooms out around the cursor,
    a double-click restores the whole run, a legend click hides a controller's points."""
    from heli_sim_pkg.analysis.html_report import run_series, write_html_report
    from heli_sim_pkg.analysis.run import Run
    n = 2001
    t = np.arange(n) * 0.005
    runs = []
    for k, name in enumerate(('smc', 'feso_smc')):
        state = {'step': np.arange(n, dtype=float), 't_s': t,
                 **{a: np.full(n, 0.0) for a in ('x', 'y', 'z', 'vx', 'vy', 'vz', 'p', 'q', 'r')},
                 'roll': 0.01 * (k + 1) * np.sin(t), 'pitch': 0.02 * np.cos(t),
                 'yaw': np.zeros(n), 'mass': np.full(n, 30.0)}
        sp = {'step': state['step'], **{a: np.zeros(n) for a in ('roll', 'pitch', 'yaw',
                                                                 'collective')}}
        runs.append(Run(path=f'/bags/{name}', controller=name, mode='lockstep',
                        scenario={'name': 'synthetic', 'duration_s': 10.0, 'windows': {},
                                  'evaluation': [0.0, 10.0], 'disturbances': [
                                      {'type': 'pulse', 'start_s': 4.0, 'width_s': 1.0}]},
                        run_info=None, sim_status=None, state=state, setpoint=sp))
    md = tmp_path / 'report.md'
    md.write_text('# synthetic\n')
    page = write_html_report(md, series=[run_series(runs)])
    page.write_text(page.read_text().replace('</body>', INTERACT + '</body>'))
    dom, errors = open_page(page, tmp_path / 'p')
    assert errors == [], errors
    attrs = root_attrs(dom)
    assert attrs.get('data-heli-charts') == '3' and 'data-heli-errors' not in attrs
    out = json.loads(html.unescape(attrs['data-test']))
    spans = [tuple(map(float, r.split(','))) for r in out['drag']]
    assert len(set(spans)) == 1                              # one time axis per scenario
    a, b = spans[0]
    assert 0.0 < a < b < 10.0 and b - a < 5.0                # narrower than the run
    wa, wb = map(float, out['wheel'].split(','))
    assert wa <= a and wb >= b and (wb - wa) > (b - a)       # wheel down: zoom out
    assert tuple(map(float, out['reset'].split(','))) == (0.0, 10.0)
    before, after = map(int, out['hidden'])
    assert 0 < after < before                                # smc hidden, feso_smc drawn
