"""heli_sim_pkg.analysis.html_report without a browser: decimation, the Markdown subset, inlining.

The page in a real browser (and from the demo's real runs): test/test_html_report.py.
"""
import base64
import json
import re

import numpy as np
import pytest

from heli_sim_pkg.analysis.html_report import (MAX_POINTS, decimate_minmax, markdown_to_html,
                                               read_series, write_html_report, write_series)

# a 1x1 PNG
PNG = base64.b64decode('iVBORw0KGgoAAAANSUhEUgAAAAEAAAABCAYAAAAfFcSJAAAADUlEQVR4nGNgYGD4DwAB'
                       'BAEAwS2OUAAAAABJRU5ErkJggg==')


def test_decimation_keeps_every_bucket_extreme_in_time_order():
    rng = np.random.default_rng(7)
    n = 12001
    t = np.arange(n) / 200.0
    v = rng.normal(size=n)
    v[5000] = 40.0        # a one-sample spike must survive
    v[7000:7100] = np.nan  # a gap of one bucket or more
    td, vd = decimate_minmax(t, v, 3000)
    assert td.size <= 3000 and np.all(np.diff(td) > 0)
    assert 40.0 in vd and np.nanmin(vd) == np.nanmin(v)
    size = -(-n // 1500)                      # ceil(n / 1500) samples per bucket
    edges = list(range(0, n, size)) + [n]
    assert len(edges) - 1 <= 1500
    for a, b in zip(edges[:-1], edges[1:]):   # each bucket's min and max are among the kept
        seg = v[a:b]
        if np.isfinite(seg).any():
            kept = vd[(td >= t[a]) & (td <= t[b - 1])]
            assert np.nanmax(seg) in kept and np.nanmin(seg) in kept
    assert np.isnan(vd).any()                 # the gap stays a gap
    short_t, short_v = decimate_minmax(t[:100], v[:100], 3000)
    assert np.array_equal(short_t, t[:100]) and short_v is not None and short_v.size == 100


def test_decimation_refuses_bad_input():
    with pytest.raises(ValueError, match='one length'):
        decimate_minmax([0, 1], [0, 1, 2])
    with pytest.raises(ValueError, match='max_points'):
        decimate_minmax([0, 1], [0, 1], 1)
    assert MAX_POINTS == 3000


MD = """# Report `x` | y

Text with **bold**, `a|b`, <tag> & a [link](sub/report.md) and [doc](../docs/x.md#s).

| a | b \\| c | d |
| --- | --- | --- |
| 1.5 | **2** | x<br>y |
| [r](sub/report.md) | `q` | - |

![fig one](fig.png)

![gone](missing.png)

- item one
  continued
- item two

    code <block>
"""


def test_markdown_subset_tables_links_and_images(tmp_path):
    (tmp_path / 'fig.png').write_bytes(PNG)
    (tmp_path / 'sub').mkdir()
    (tmp_path / 'sub' / 'report.html').write_text('<html></html>')
    out = markdown_to_html(MD, tmp_path)
    assert '<h1 id="report-x-y">Report <code>x</code> | y</h1>' in out
    assert '&lt;tag&gt; &amp;' in out and '<strong>bold</strong>' in out
    assert '<code>a|b</code>' in out
    # a link to a page that has its report.html goes there; the docs link stays as it is
    assert out.count('href="sub/report.html"') == 2 and 'href="../docs/x.md#s"' in out
    assert '<th>b | c</th>' in out and '<td>x<br>y</td>' in out
    assert f'src="data:image/png;base64,{base64.b64encode(PNG).decode()}"' in out
    assert 'class="missing"' in out and 'missing.png not found' in out
    assert '<ul><li>item one continued</li><li>item two</li></ul>' in out
    assert '<pre>code &lt;block&gt;</pre>' in out


def test_page_with_series_is_one_file_with_its_data(tmp_path):
    md = tmp_path / 'report.md'
    md.write_text('# R\n\n| k | v |\n| --- | --- |\n| a | 1 |\n\n## Figures\n\n![f](fig.png)\n')
    (tmp_path / 'fig.png').write_bytes(PNG)
    t = np.arange(10, dtype=float)
    tr = {'name': 'smc', 'color': '#1f77b4', 'n': 10,
          't': base64.b64encode(t.astype('<f4').tobytes()).decode(),
          'v': base64.b64encode((t ** 2).astype('<f4').tobytes()).decode()}
    group = {'title': 'g</script>', 'charts': [{'title': 'c', 'unit': 'm', 'traces': [tr],
                                                'marks': [['span', 1.0, 2.0, 'pulse']]}]}
    write_series(group, tmp_path)
    assert read_series([tmp_path, tmp_path / 'none']) == [group]
    page = write_html_report(md, series=read_series([tmp_path])).read_text()
    assert page.index('Time series (interactive)') < page.index('<h2 id="figures">')
    data = re.search(r'id="heli-series">(.*?)</script>', page, re.S).group(1)
    assert json.loads(data)['groups'][0]['charts'][0]['traces'][0] == tr
    assert '</script>' not in data              # the title cannot end the script block
    assert not re.search(r'(src|href)="(https?:)?//', page)   # nothing to fetch
    # without series: no script at all
    bare = write_html_report(md, html_path=tmp_path / 'bare.html').read_text()
    assert '<script' not in bare and '<td>1</td>' in bare
    with pytest.raises(FileNotFoundError):
        write_html_report(tmp_path / 'nope.md')
