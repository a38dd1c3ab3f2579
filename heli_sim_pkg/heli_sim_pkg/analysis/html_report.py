"""A self-contained ``report.html`` beside a ``report.md`` (issue 27 item 6; docs/report.md).

Pure: numpy and the standard library; no rclpy, no network. The HTML is made FROM the Markdown
report (one source of truth: the same tables and the same figures), with:

- every image of the Markdown inlined as a base64 data URI (PNG/SVG/JPEG), so the page opens
  from disk alone;
- a link to a sibling ``report.md`` rewritten to its ``report.html`` when that file exists (the
  demo writes the per-scenario and campaign pages before the top one);
- optionally, interactive time series (:func:`run_series`): attitude and position errors and
  the four commands over sim time, one chart per axis with every controller overlaid, the
  charts of one scenario sharing their time axis. The viewer is a small hand-written canvas
  script (:data:`VIEWER_JS`, ~11 kB) inlined in the page: drag to zoom in time, wheel to zoom
  around the cursor, shift-drag to pan, double-click to reset, the legend toggles a controller,
  the cursor reads every trace's value.

Why a hand-written viewer rather than plotly's offline bundle: ``plotly.min.js`` is ~4.6 MB
and would be inlined into EVERY page (a demo writes one per scenario, one per campaign and the
top one), more than the data it shows; the charts here need lines, shaded event spans, zoom
and a readout, which fit in a few kB of plain JavaScript with no dependency to pin.

Decimation (what a screen shows): a trace of n > :data:`MAX_POINTS` samples is cut into buckets
of ``ceil(n / 1500)`` consecutive samples and each bucket keeps its minimum and maximum, in
time order (:func:`decimate_minmax`): at most 1500 buckets, about the pixel columns of the
widest chart (the page is at most 1500 px wide), so the zoomed-out picture is the full-rate one
with every peak; zoomed in further than a bucket (a 60-s figure-8 at 200 Hz: 12001 states, 1334
buckets of 9 samples, 45 ms) it shows the bucket's envelope. Values are float32, little-endian,
base64 in a JSON block.
"""

from __future__ import annotations

import base64
import html
import json
import re
from pathlib import Path
from typing import Dict, List, Mapping, Optional, Sequence

import numpy as np

__all__ = ['MAX_POINTS', 'decimate_minmax', 'markdown_to_html', 'run_series',
           'write_html_report', 'write_series', 'read_series', 'size_summary', 'SERIES_FILE',
           'VIEWER_JS']

MAX_POINTS = 3000
"""Most points per trace in a page: 1500 (min, max) buckets."""
SERIES_FILE = 'timeseries.json'
"""The charts of one analysis, beside its report (:func:`write_series`)."""

# matplotlib's default colour cycle (tab10), so that a controller has the colour it has in the
# PNG figures of the same report (figures.py plots the runs in the same order)
_COLOURS = ('#1f77b4', '#ff7f0e', '#2ca02c', '#d62728', '#9467bd', '#8c564b', '#e377c2',
            '#7f7f7f', '#bcbd22', '#17becf')
_MIME = {'.png': 'image/png', '.svg': 'image/svg+xml', '.jpg': 'image/jpeg',
         '.jpeg': 'image/jpeg', '.gif': 'image/gif'}


# ----------------------------------------------------------------------------- decimation
def decimate_minmax(t, v, max_points: int = MAX_POINTS):
    """``(t, v)`` with at most ``max_points`` points: the samples are cut into buckets of
    ``ceil(n / (max_points // 2))`` consecutive samples (the last one shorter), each keeping its
    min and max (finite values) in time order; a bucket of NaN only keeps one NaN (a gap in the
    line). Shorter inputs are returned as they are.

    Parameters
    ----------
    t, v : array_like
        Sample times and values, same length.
    max_points : int
        >= 2.

    Raises
    ------
    ValueError
        Different lengths, or ``max_points`` < 2.
    """
    t = np.asarray(t, float)
    v = np.asarray(v, float)
    if t.shape != v.shape or t.ndim != 1:
        raise ValueError(f'decimate_minmax: t and v must be 1-D of one length, got {t.shape} '
                         f'and {v.shape}')
    if max_points < 2:
        raise ValueError(f'decimate_minmax: max_points must be >= 2, got {max_points}')
    n = t.size
    if n <= max_points:
        return t, v
    b = -(-n // (max_points // 2))         # samples per bucket: ceil(n / buckets)
    nb = -(-n // b)                         # buckets (<= max_points // 2)
    vb = np.concatenate([v, np.full(nb * b - n, np.nan)]).reshape(nb, b)
    fin = np.isfinite(vb)
    i_min = np.where(fin, vb, np.inf).argmin(axis=1)
    i_max = np.where(fin, vb, -np.inf).argmax(axis=1)
    base = np.arange(nb) * b
    none = ~fin.any(axis=1)                 # a bucket of NaN only: its first sample (a gap)
    first = np.where(none, 0, np.minimum(i_min, i_max)) + base
    second = np.where(none, 0, np.maximum(i_min, i_max)) + base
    idx = np.column_stack([first, second]).ravel()
    idx = idx[np.r_[True, np.diff(idx) != 0]]
    return t[idx], v[idx]


def _b64_f32(x) -> str:
    return base64.b64encode(np.asarray(x, '<f4').tobytes()).decode('ascii')


# ----------------------------------------------------------------------------- series of runs
def _trace(name, colour, t, v, max_points):
    t, v = decimate_minmax(t, v, max_points)
    return {'name': name, 'color': colour, 'n': int(t.size), 't': _b64_f32(t), 'v': _b64_f32(v)}


def run_series(runs, labels: Optional[Sequence[str]] = None, title: Optional[str] = None,
               max_points: int = MAX_POINTS) -> dict:
    """The interactive charts of one scenario's runs (one *group*, sharing its time axis).

    Charts: roll / pitch / yaw error (state - setpoint, deg), x / y / z position error (state -
    reference, m; only when a run tracks positions), and the four commands of /heli/rotor_cmd
    (rad); one trace per run (controller) in each, decimated by :func:`decimate_minmax`. The
    scenario's disturbance events are shaded (spans) or drawn (lines) as in the PNG figures.

    Parameters
    ----------
    runs : sequence of heli_sim_pkg.analysis.Run
    labels : sequence of str, optional
        Trace names (default :func:`~heli_sim_pkg.analysis.figures.run_labels`).
    title : str, optional
        The group's title (default: the scenario's name).
    max_points : int
        Most points per trace.

    Returns
    -------
    dict
        ``{'title', 'charts': [{'title', 'unit', 'traces': [...], 'marks': [...]}]}``.
    """
    from heli_sim_pkg.analysis.figures import event_marks, run_labels
    from heli_sim_pkg.analysis.metrics import (attitude_errors_deg, commands_of,
                                               position_errors_m)
    runs = list(runs)
    if not runs:
        raise ValueError('run_series: give at least one run')
    labels = list(labels) if labels is not None else run_labels(runs)
    marks = [[k, float(s), None if e is None else float(e), lab]
             for k, s, e, lab in event_marks(runs[0].scenario)
             if np.isfinite(s) and (e is None or np.isfinite(e))]   # JSON has no NaN
    charts = []

    def add(chart_title, unit, per_run):
        traces = [_trace(lab, _COLOURS[i % len(_COLOURS)], tv[0], tv[1], max_points)
                  for i, (lab, tv) in enumerate(zip(labels, per_run)) if tv is not None]
        if traces:
            charts.append({'title': chart_title, 'unit': unit, 'traces': traces,
                           'marks': marks})

    att = [attitude_errors_deg(r) for r in runs]
    for ax in ('roll', 'pitch', 'yaw'):
        add(f'{ax} error (state - setpoint)', 'deg',
            [None if e is None else (e['t_s'], e[ax]) for e in att])
    pos = [position_errors_m(r) for r in runs]
    for ax in ('x', 'y', 'z'):
        add(f'{ax} position error (state - reference, NED)', 'm',
            [None if e is None else (e['t_s'], e[ax]) for e in pos])
    cmds = [commands_of(r) for r in runs]
    for j, ch in enumerate(('collective', 'lon cyclic', 'lat cyclic', 'tail collective')):
        add(f'{ch} command (/heli/rotor_cmd)', 'rad',
            [None if c is None else (c[0], c[1][:, j]) for c in cmds])
    return {'title': title or str(runs[0].scenario.get('name') or 'runs'), 'charts': charts}


# ----------------------------------------------------------------------------- Markdown
_TABLE_SEP = re.compile(r'^\|?\s*:?-{3,}:?\s*(\|\s*:?-{3,}:?\s*)*\|?\s*$')
_IMAGE_LINE = re.compile(r'^!\[([^\]]*)\]\(([^)\s]+)\)\s*$')
_HEADING = re.compile(r'^(#{1,6})\s+(.*?)\s*#*\s*$')
_LIST = re.compile(r'^(\s*)([-*]|\d+\.)\s+(.*)$')


def _slug(text) -> str:
    s = re.sub(r'<[^>]+>', '', text)
    s = re.sub(r'[^\w\- ]+', '', html.unescape(s)).strip().lower()
    return re.sub(r'\s+', '-', s) or 'section'


class _Converter:
    """Markdown (the subset the project's reports use) -> HTML, images inlined."""

    def __init__(self, base_dir: Path, inline_images=True):
        self.base = Path(base_dir)
        self.inline_images = inline_images
        self.ids = {}
        self.images = []          # (src, bytes) inlined
        self.missing = []         # images that could not be read

    # --- inline
    def _url(self, url: str) -> str:
        """A local link to X.md becomes X.html when that page exists beside it."""
        if re.match(r'^[a-z][a-z0-9+.-]*:', url, re.I) or url.startswith('#'):
            return url
        path, _, frag = url.partition('#')
        if path.endswith('.md'):
            cand = self.base / (path[:-3] + '.html')
            if cand.is_file():
                return path[:-3] + '.html' + (f'#{frag}' if frag else '')
        return url

    def _img(self, alt: str, src: str) -> str:
        """``<img>`` with the file inlined (a missing file: its alt text and path, marked)."""
        if not self.inline_images or re.match(r'^[a-z][a-z0-9+.-]*:', src, re.I):
            return f'<img alt="{alt}" src="{html.escape(src)}">'
        f = self.base / html.unescape(src)
        mime = _MIME.get(f.suffix.lower())
        try:
            data = f.read_bytes() if mime else None
        except OSError:
            data = None
        if data is None:
            self.missing.append(src)
            return (f'<span class="missing">[figure {alt}: {html.escape(src)} not found or not '
                    f'an image]</span>')
        self.images.append((src, len(data)))
        b64 = base64.b64encode(data).decode('ascii')
        return f'<img alt="{alt}" title="{html.escape(src)}" src="data:{mime};base64,{b64}">'

    def inline(self, text: str) -> str:
        codes = []

        def keep_code(m):
            codes.append(f'<code>{html.escape(m.group(1))}</code>')
            return f'\x00{len(codes) - 1}\x00'
        text = re.sub(r'`([^`]+)`', keep_code, text.replace('\\|', '|'))
        text = html.escape(text, quote=False)
        text = re.sub(r'&lt;br\s*/?&gt;', '<br>', text)
        text = re.sub(r'!\[([^\]]*)\]\(([^)\s]+)\)',
                      lambda m: self._img(m.group(1).replace('"', '&quot;'), m.group(2)), text)
        text = re.sub(r'\[([^\]]+)\]\(([^)\s]+)\)',
                      lambda m: f'<a href="{html.escape(self._url(html.unescape(m.group(2))))}">'
                                f'{m.group(1)}</a>', text)
        text = re.sub(r'\*\*(.+?)\*\*', r'<strong>\1</strong>', text)
        return re.sub('\x00(\\d+)\x00', lambda m: codes[int(m.group(1))], text)

    # --- blocks
    @staticmethod
    def _cells(line: str) -> List[str]:
        s = line.strip()
        if s.startswith('|'):
            s = s[1:]
        if s.endswith('|') and not s.endswith('\\|'):
            s = s[:-1]
        return [c.strip() for c in re.split(r'(?<!\\)\|', s)]

    def _heading(self, level, text):
        body = self.inline(text)
        slug = _slug(body)
        n = self.ids.get(slug, 0)
        self.ids[slug] = n + 1
        hid = slug if n == 0 else f'{slug}-{n}'
        return f'<h{level} id="{hid}">{body}</h{level}>'

    def convert(self, md: str) -> str:
        lines = md.splitlines()
        out, para = [], []
        i = 0

        def flush():
            if para:
                out.append('<p>' + self.inline(' '.join(p.strip() for p in para)) + '</p>')
                para.clear()
        while i < len(lines):
            ln = lines[i]
            if not ln.strip():
                flush()
                i += 1
                continue
            if ln.startswith('```'):
                flush()
                j = i + 1
                while j < len(lines) and not lines[j].startswith('```'):
                    j += 1
                out.append('<pre>' + html.escape('\n'.join(lines[i + 1:j])) + '</pre>')
                i = j + 1
                continue
            if ln.startswith('    ') and not para:
                j = i
                while j < len(lines) and (lines[j].startswith('    ') or not lines[j].strip()):
                    j += 1
                block = [x[4:] for x in lines[i:j]]
                while block and not block[-1].strip():
                    block.pop()
                out.append('<pre>' + html.escape('\n'.join(block)) + '</pre>')
                i = j
                continue
            m = _HEADING.match(ln)
            if m:
                flush()
                out.append(self._heading(len(m.group(1)), m.group(2)))
                i += 1
                continue
            if ln.lstrip().startswith('|') and i + 1 < len(lines) and \
                    _TABLE_SEP.match(lines[i + 1].strip()):
                flush()
                head = self._cells(ln)
                rows = []
                j = i + 2
                while j < len(lines) and lines[j].lstrip().startswith('|'):
                    rows.append(self._cells(lines[j]))
                    j += 1
                t = ['<div class="table"><table>', '<thead><tr>'
                     + ''.join(f'<th>{self.inline(c)}</th>' for c in head) + '</tr></thead>',
                     '<tbody>']
                for r in rows:
                    t.append('<tr>' + ''.join(f'<td>{self.inline(c)}</td>' for c in r) + '</tr>')
                out += t + ['</tbody></table></div>']
                i = j
                continue
            m = _IMAGE_LINE.match(ln)
            if m and not para:
                out.append(f'<figure>{self.inline(ln.strip())}<figcaption>'
                           f'{html.escape(m.group(1))}</figcaption></figure>')
                i += 1
                continue
            m = _LIST.match(ln)
            if m and not para:
                ordered = m.group(2)[0].isdigit()
                items = []
                j = i
                while j < len(lines):
                    mm = _LIST.match(lines[j])
                    if mm and len(mm.group(1)) <= len(m.group(1)):
                        items.append([mm.group(3)])
                    elif lines[j].strip() and lines[j].startswith(' ') and items:
                        items[-1].append(lines[j].strip())   # a continuation line
                    else:
                        break
                    j += 1
                tag = 'ol' if ordered else 'ul'
                out.append(f'<{tag}>' + ''.join(f'<li>{self.inline(" ".join(it))}</li>'
                                                for it in items) + f'</{tag}>')
                i = j
                continue
            para.append(ln)
            i += 1
        flush()
        return '\n'.join(out)


def markdown_to_html(md: str, base_dir, inline_images=True) -> str:
    """The HTML body of the Markdown ``md`` (headings, paragraphs, pipe tables, lists, code
    blocks, images, links, ``**bold**``, ``code``, ``<br>``), images read from ``base_dir``
    and inlined (a missing image is shown as such, not an error)."""
    return _Converter(Path(base_dir), inline_images).convert(md)


# ----------------------------------------------------------------------------- the page
_CSS = """
body{font:14px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,sans-serif;margin:0;color:#222;
background:#fff}
main{max-width:1500px;margin:0 auto;padding:16px 24px}
h1{font-size:24px}h2{font-size:19px;border-bottom:1px solid #ddd;padding-bottom:3px;
margin-top:28px}h3{font-size:16px}
div.table{overflow-x:auto;margin:8px 0}
table{border-collapse:collapse;font-size:12.5px}
th,td{border:1px solid #ccc;padding:3px 6px;vertical-align:top;text-align:left}
th{background:#f3f3f3;position:sticky;top:0}
tbody tr:nth-child(even){background:#fafafa}
code{background:#f3f3f3;padding:0 3px;border-radius:3px;font-size:90%}
pre{background:#f6f6f6;padding:8px;overflow-x:auto}
figure{margin:12px 0}figure img{max-width:100%;height:auto;border:1px solid #eee}
figcaption{font-size:12px;color:#666}
.missing{color:#b00}
.heli-group{margin:14px 0 24px}
.heli-help{font-size:12px;color:#555;margin:4px 0 8px}
.heli-legend{font-size:12.5px;margin:2px 0 4px}
.heli-legend span{cursor:pointer;margin-right:14px;user-select:none}
.heli-legend span.off{opacity:.35;text-decoration:line-through}
.heli-legend i{display:inline-block;width:18px;height:3px;vertical-align:middle;margin-right:4px}
.heli-chart{position:relative;margin:0 0 6px}
.heli-chart canvas{display:block;width:100%;height:190px;cursor:crosshair}
.heli-readout{font:12px ui-monospace,Menlo,Consolas,monospace;color:#333;min-height:16px;
white-space:pre}
#heli-errors{color:#b00;white-space:pre-wrap}
"""

VIEWER_JS = r"""
(function () {
  'use strict';
  var root = document.documentElement;
  var errors = [];
  function fail(msg) {
    errors.push(String(msg));
    root.setAttribute('data-heli-errors', String(errors.length));
    var box = document.getElementById('heli-errors');
    if (box) { box.textContent = 'chart error: ' + errors.join('\n'); }
  }
  window.addEventListener('error', function (e) { fail(e.message); });
  function decode(b64) {
    var s = atob(b64), u = new Uint8Array(s.length);
    for (var i = 0; i < s.length; i++) { u[i] = s.charCodeAt(i); }
    return new Float32Array(u.buffer);
  }
  function niceStep(span, n) {
    var raw = span / Math.max(n, 1), p = Math.pow(10, Math.floor(Math.log10(raw))), f = raw / p;
    return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * p;
  }
  function fmt(v, step) {
    if (!isFinite(v)) { return '-'; }
    var d = Math.max(0, Math.min(8, -Math.floor(Math.log10(step) + 1e-9)));
    return Math.abs(v) >= 1e5 || (Math.abs(v) < 1e-4 && v !== 0) ? v.toExponential(2)
      : v.toFixed(d);
  }
  function lower(t, x) {  // first index with t[i] >= x
    var lo = 0, hi = t.length;
    while (lo < hi) { var mid = (lo + hi) >> 1; if (t[mid] < x) { lo = mid + 1; } else { hi = mid; } }
    return lo;
  }
  function Chart(group, spec, host) {
    this.group = group; this.spec = spec;
    this.traces = spec.traces.map(function (tr) {
      var t = decode(tr.t), v = decode(tr.v);
      if (t.length !== tr.n || v.length !== tr.n) {
        throw new Error('trace ' + tr.name + ': ' + t.length + '/' + v.length + ' values, ' +
                        tr.n + ' expected');
      }
      return {name: tr.name, color: tr.color, t: t, v: v};
    });
    var box = document.createElement('div'); box.className = 'heli-chart';
    var h = document.createElement('div'); h.className = 'heli-readout';
    h.textContent = spec.title + ' (' + spec.unit + ')';
    this.title = h.textContent; this.readout = h;
    this.canvas = document.createElement('canvas');
    box.appendChild(h); box.appendChild(this.canvas); host.appendChild(box);
    this.drawn = 0; this.hoverX = null; this.drag = null;
    var self = this, c = this.canvas;
    c.addEventListener('mousedown', function (e) {
      self.drag = {x0: e.offsetX, x1: e.offsetX, pan: e.shiftKey, r: group.range.slice()};
    });
    c.addEventListener('mousemove', function (e) {
      self.hoverX = e.offsetX;
      if (self.drag) {
        self.drag.x1 = e.offsetX;
        if (self.drag.pan) {
          var d = (self.drag.x0 - e.offsetX) / self.plotW() * (self.drag.r[1] - self.drag.r[0]);
          group.setRange([self.drag.r[0] + d, self.drag.r[1] + d]); return;
        }
      }
      self.draw(); self.read();
    });
    c.addEventListener('mouseleave', function () { self.hoverX = null; self.drag = null; self.draw(); self.read(); });
    window.addEventListener('mouseup', function () {
      if (!self.drag) { return; }
      var d = self.drag; self.drag = null;
      if (!d.pan && Math.abs(d.x1 - d.x0) > 4) {
        group.setRange([self.xOf(Math.min(d.x0, d.x1)), self.xOf(Math.max(d.x0, d.x1))]);
      } else { self.draw(); }
    });
    c.addEventListener('dblclick', function () { group.setRange(group.full.slice()); });
    c.addEventListener('wheel', function (e) {
      e.preventDefault();
      var x = self.xOf(e.offsetX), k = e.deltaY > 0 ? 1.25 : 0.8, r = group.range;
      group.setRange([x - (x - r[0]) * k, x + (r[1] - x) * k]);
    }, {passive: false});
  }
  Chart.prototype.pad = {l: 62, r: 12, t: 8, b: 22};
  Chart.prototype.plotW = function () { return Math.max(10, this.w - this.pad.l - this.pad.r); };
  Chart.prototype.xOf = function (px) {
    var r = this.group.range; return r[0] + (px - this.pad.l) / this.plotW() * (r[1] - r[0]);
  };
  Chart.prototype.draw = function () {
    var c = this.canvas, dpr = window.devicePixelRatio || 1;
    this.w = c.clientWidth || 800; this.h = c.clientHeight || 190;
    if (c.width !== Math.round(this.w * dpr)) { c.width = Math.round(this.w * dpr); }
    if (c.height !== Math.round(this.h * dpr)) { c.height = Math.round(this.h * dpr); }
    var g = c.getContext('2d'); g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.clearRect(0, 0, this.w, this.h);
    var P = this.pad, W = this.plotW(), H = this.h - P.t - P.b, r = this.group.range;
    var x0 = r[0], x1 = r[1], lo = Infinity, hi = -Infinity, hidden = this.group.hidden;
    this.traces.forEach(function (tr) {
      if (hidden[tr.name]) { return; }
      for (var i = Math.max(0, lower(tr.t, x0) - 1), n = Math.min(tr.t.length, lower(tr.t, x1) + 1); i < n; i++) {
        var v = tr.v[i]; if (isFinite(v)) { if (v < lo) { lo = v; } if (v > hi) { hi = v; } }
      }
    });
    if (!isFinite(lo)) { lo = -1; hi = 1; }
    if (hi - lo < 1e-12) { lo -= 0.5 * (Math.abs(lo) || 1); hi += 0.5 * (Math.abs(hi) || 1); }
    var m = 0.06 * (hi - lo); lo -= m; hi += m; this.y = [lo, hi];
    function X(t) { return P.l + (t - x0) / (x1 - x0) * W; }
    function Y(v) { return P.t + (hi - v) / (hi - lo) * H; }
    this.spec.marks.forEach(function (mk) {
      if (mk[0] === 'span') {
        g.fillStyle = 'rgba(255,127,14,0.15)';
        var a = Math.max(P.l, X(mk[1])), b = Math.min(P.l + W, X(mk[2]));
        if (b > a) { g.fillRect(a, P.t, b - a, H); }
      } else if (mk[1] >= x0 && mk[1] <= x1) {
        g.strokeStyle = '#d62728'; g.setLineDash([2, 3]); g.beginPath();
        g.moveTo(X(mk[1]), P.t); g.lineTo(X(mk[1]), P.t + H); g.stroke(); g.setLineDash([]);
      }
    });
    g.strokeStyle = '#e4e4e4'; g.fillStyle = '#444'; g.lineWidth = 1; g.font = '11px sans-serif';
    var sx = niceStep(x1 - x0, W / 90), sy = niceStep(hi - lo, H / 40), v;
    g.textAlign = 'center'; g.textBaseline = 'top';
    for (v = Math.ceil(x0 / sx) * sx; v <= x1; v += sx) {
      g.beginPath(); g.moveTo(X(v), P.t); g.lineTo(X(v), P.t + H); g.stroke();
      g.fillText(fmt(v, sx), X(v), P.t + H + 4);
    }
    g.textAlign = 'right'; g.textBaseline = 'middle';
    for (v = Math.ceil(lo / sy) * sy; v <= hi; v += sy) {
      g.beginPath(); g.moveTo(P.l, Y(v)); g.lineTo(P.l + W, Y(v)); g.stroke();
      g.fillText(fmt(v, sy), P.l - 5, Y(v));
    }
    g.strokeStyle = '#999'; g.strokeRect(P.l, P.t, W, H);
    g.save(); g.beginPath(); g.rect(P.l, P.t, W, H); g.clip();
    var drawn = 0;
    this.traces.forEach(function (tr) {
      if (hidden[tr.name]) { return; }
      g.strokeStyle = tr.color; g.lineWidth = 1.3; g.beginPath();
      var pen = false;
      for (var i = Math.max(0, lower(tr.t, x0) - 1), n = Math.min(tr.t.length, lower(tr.t, x1) + 1); i < n; i++) {
        var y = tr.v[i];
        if (!isFinite(y)) { pen = false; continue; }
        if (pen) { g.lineTo(X(tr.t[i]), Y(y)); } else { g.moveTo(X(tr.t[i]), Y(y)); pen = true; }
        drawn++;
      }
      g.stroke();
    });
    if (this.hoverX !== null && this.hoverX >= P.l && this.hoverX <= P.l + W) {
      g.strokeStyle = '#555'; g.beginPath(); g.moveTo(this.hoverX, P.t); g.lineTo(this.hoverX, P.t + H); g.stroke();
    }
    if (this.drag && !this.drag.pan) {
      g.fillStyle = 'rgba(31,119,180,0.15)';
      g.fillRect(Math.min(this.drag.x0, this.drag.x1), P.t, Math.abs(this.drag.x1 - this.drag.x0), H);
    }
    g.restore();
    this.drawn = drawn; this.canvas.setAttribute('data-drawn', String(drawn));
    this.canvas.setAttribute('data-range', x0 + ',' + x1);
  };
  Chart.prototype.read = function () {
    if (this.hoverX === null) { this.readout.textContent = this.title; return; }
    var x = this.xOf(this.hoverX), hidden = this.group.hidden, parts = [];
    var r = this.group.range, step = niceStep(r[1] - r[0], 100);
    this.traces.forEach(function (tr) {
      if (hidden[tr.name] || !tr.t.length) { return; }
      var i = Math.min(tr.t.length - 1, lower(tr.t, x));
      if (i > 0 && Math.abs(tr.t[i - 1] - x) < Math.abs(tr.t[i] - x)) { i--; }
      parts.push(tr.name + ' ' + fmt(tr.v[i], Math.abs(tr.v[i]) / 1000 || 1e-6));
    });
    this.readout.textContent = this.title + '   t = ' + fmt(x, step) + ' s   ' + parts.join('   ');
  };
  function Group(spec, host) {
    var self = this; this.charts = []; this.hidden = {};
    var t0 = Infinity, t1 = -Infinity, names = [];
    spec.charts.forEach(function (ch) {
      ch.traces.forEach(function (tr) { if (names.indexOf(tr.name) < 0) { names.push(tr.name); } });
    });
    var legend = document.createElement('div'); legend.className = 'heli-legend';
    host.appendChild(legend);
    spec.charts.forEach(function (ch) {
      var c = new Chart(self, ch, host); self.charts.push(c);
      c.traces.forEach(function (tr) {
        if (tr.t.length) { t0 = Math.min(t0, tr.t[0]); t1 = Math.max(t1, tr.t[tr.t.length - 1]); }
      });
    });
    if (!(t1 > t0)) { t0 = 0; t1 = 1; }
    this.full = [t0, t1]; this.range = [t0, t1];
    names.forEach(function (name) {
      var colour = '#000';
      spec.charts.forEach(function (ch) {
        ch.traces.forEach(function (tr) { if (tr.name === name) { colour = tr.color; } });
      });
      var s = document.createElement('span'), i = document.createElement('i');
      i.style.background = colour; s.appendChild(i); s.appendChild(document.createTextNode(name));
      s.title = 'show / hide ' + name;
      s.addEventListener('click', function () {
        self.hidden[name] = !self.hidden[name]; s.className = self.hidden[name] ? 'off' : '';
        self.drawAll();
      });
      legend.appendChild(s);
    });
  }
  Group.prototype.setRange = function (r) {
    var span = this.full[1] - this.full[0], w = Math.max(r[1] - r[0], span * 1e-5);
    var a = Math.max(this.full[0], Math.min(r[0], this.full[1] - w));
    this.range = [a, Math.min(this.full[1], a + w)]; this.drawAll();
  };
  Group.prototype.drawAll = function () { this.charts.forEach(function (c) { c.draw(); }); };
  var groups = [];
  try {
    var spec = JSON.parse(document.getElementById('heli-series').textContent);
    spec.groups.forEach(function (gs, k) {
      var host = document.getElementById('heli-group-' + k);
      if (!host) { throw new Error('no element heli-group-' + k); }
      var g = new Group(gs, host); groups.push(g); g.drawAll();
    });
    window.addEventListener('resize', function () { groups.forEach(function (g) { g.drawAll(); }); });
    Array.prototype.forEach.call(document.querySelectorAll('details.heli-details'), function (d, k) {
      d.addEventListener('toggle', function () { if (d.open) { groups.forEach(function (g) { g.drawAll(); }); } });
    });
    var n = 0, points = 0;
    groups.forEach(function (g) { g.charts.forEach(function (c) { n++; points += c.drawn; }); });
    root.setAttribute('data-heli-charts', String(n));
    root.setAttribute('data-heli-points', String(points));
  } catch (e) { fail(e && e.stack ? e.stack : e); }
})();
"""


def write_series(group: Mapping, out_dir) -> Path:
    """``out_dir/timeseries.json``: one :func:`run_series` group, for a page that collects the
    groups of several analyses (the demo's top report.html, :func:`read_series`)."""
    path = Path(out_dir) / SERIES_FILE
    path.write_text(json.dumps(group, separators=(',', ':')) + '\n', encoding='utf-8')
    return path


def read_series(dirs) -> List[dict]:
    """The :data:`SERIES_FILE` groups of ``dirs`` (in order; a folder without one, or with one
    that does not parse, is left out)."""
    groups = []
    for d in dirs:
        f = Path(d) / SERIES_FILE
        try:
            g = json.loads(f.read_text(encoding='utf-8'))
        except (OSError, ValueError):
            continue
        if isinstance(g, dict) and g.get('charts'):
            groups.append(g)
    return groups


def _series_html(groups: Sequence[Mapping], collapsed=False) -> str:
    parts = ['<section class="heli-series">',
             '<p class="heli-help">Interactive: drag across a chart to zoom in time, wheel to '
             'zoom around the cursor, shift-drag to pan, double-click to reset; click a name '
             'in the legend to hide it. Shaded: the disturbance events. Each trace keeps the '
             f'min and max of each of at most {MAX_POINTS // 2} buckets of samples '
             '(docs/report.md, "report.html").</p>', '<div id="heli-errors"></div>']
    for k, g in enumerate(groups):
        name = html.escape(g['title'])
        div = f'<div class="heli-group" id="heli-group-{k}"></div>'
        if collapsed:
            parts.append(f'<details class="heli-details"><summary><strong>{name}</strong> '
                         f'({len(g["charts"])} charts)</summary>{div}</details>')
        else:
            parts.append(f'<h3>{name}</h3>{div}')
    parts.append('</section>')
    return '\n'.join(parts)


def write_html_report(md_path, series: Optional[Sequence[Mapping]] = None, html_path=None,
                      series_title='Time series (interactive)', collapsed=False) -> Path:
    """Write ``report.html`` beside the Markdown report ``md_path``; return its path.

    Parameters
    ----------
    md_path : str or Path
        The Markdown report (its images are read relative to its folder).
    series : sequence of dict, optional
        Chart groups (:func:`run_series`); shown under a heading ``series_title`` placed
        before the report's ``## Figures`` section (or at the end).
    html_path : str or Path, optional
        Default: ``md_path`` with the suffix ``.html``.
    series_title : str
        The heading of the charts.
    collapsed : bool
        Each group in a closed ``<details>`` (a page with many scenarios).

    Raises
    ------
    FileNotFoundError
        ``md_path`` does not exist.
    """
    md_path = Path(md_path)
    md = md_path.read_text(encoding='utf-8')
    out = Path(html_path) if html_path else md_path.with_suffix('.html')
    conv = _Converter(md_path.parent)
    m = re.search(r'^# (.+)$', md, re.M)
    title = m.group(1).strip() if m else md_path.stem
    groups = [g for g in (series or []) if g.get('charts')]
    if groups:
        lines = md.splitlines()
        at = next((i for i, ln in enumerate(lines) if ln.strip() == '## Figures'), len(lines))
        body = (conv.convert('\n'.join(lines[:at])) + '\n'
                + conv._heading(2, series_title) + '\n'
                + _series_html(groups, collapsed)
                + '\n' + conv.convert('\n'.join(lines[at:])))
    else:
        body = conv.convert(md)
    data = json.dumps({'groups': list(groups)}, separators=(',', ':'),
                      allow_nan=False).replace('</', '<\\/')
    page = ['<!DOCTYPE html>', '<html lang="en">', '<head>', '<meta charset="utf-8">',
            '<meta name="viewport" content="width=device-width, initial-scale=1">',
            f'<title>{html.escape(re.sub(r"[`*]", "", title))}</title>',
            f'<style>{_CSS}</style>', '</head>', '<body>', '<main>', body, '</main>']
    if groups:
        page += [f'<script type="application/json" id="heli-series">{data}</script>',
                 f'<script>{VIEWER_JS}</script>']
    page += ['</body>', '</html>']
    tmp = out.with_name(out.name + '.tmp')
    tmp.write_text('\n'.join(page) + '\n', encoding='utf-8')
    tmp.replace(out)
    return out


def size_summary(path) -> Dict[str, float]:
    """``{'bytes', 'images_bytes', 'series_bytes'}`` of a written report.html (for the docs'
    size figures and the benchmark)."""
    text = Path(path).read_text(encoding='utf-8')
    img = sum(len(m) for m in re.findall(r'src="data:[^"]+"', text))
    ser = re.search(r'<script type="application/json" id="heli-series">(.*?)</script>', text,
                    re.S)
    return {'bytes': len(text.encode('utf-8')), 'images_bytes': img,
            'series_bytes': len(ser.group(1)) if ser else 0}

