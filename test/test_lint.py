"""The lint step (scripts/lint.sh, run by scripts/test.sh before pytest): the tree is clean under
ruff.toml, a finding fails it naming the file, line and rule, and the ruff that runs is the pinned one."""
import pathlib
import re
import subprocess

WS = pathlib.Path(__file__).resolve().parents[1]
LINT = WS / 'scripts' / 'lint.sh'


def lint(*args):
    return subprocess.run(['bash', str(LINT), *map(str, args)], capture_output=True, text=True, timeout=120)


def test_the_tree_is_clean():
    r = lint()
    assert r.returncode == 0, r.stdout + r.stderr


def test_a_finding_fails_naming_file_line_and_rule(tmp_path):
    bad = tmp_path / 'bad.py'
    # an unused import (F401), a line of 121 characters (E501: the tree's limit is 120), a
    # comparison to None (E711), an undefined name (F821)
    bad.write_text('import os\n\nX = "' + 'a' * 115 + '"\nY = X == None\nZ = undefined_name\n')
    r = lint(bad)
    assert r.returncode == 1, r.stdout + r.stderr
    found = set(re.findall(rf'^{re.escape(str(bad))}:(\d+):\d+: ([A-Z]+\d+)', r.stdout, re.M))
    assert found == {('1', 'F401'), ('3', 'E501'), ('4', 'E711'), ('5', 'F821')}, r.stdout
    assert 'lint failed' in r.stderr and 'ruff.toml' in r.stderr, r.stderr


def test_a_line_of_120_characters_passes(tmp_path):
    ok = tmp_path / 'ok.py'
    ok.write_text('X = "' + 'a' * 114 + '"\n')
    assert len(ok.read_text().splitlines()[0]) == 120
    r = lint(ok)
    assert r.returncode == 0, r.stdout + r.stderr


def test_the_ruff_that_runs_is_the_pinned_one():
    pins = (WS / 'scripts' / 'requirements-jazzy.txt').read_text()
    pinned = re.search(r'^ruff==(\S+)$', pins, re.M)
    assert pinned, 'scripts/requirements-jazzy.txt pins no ruff'
    py = WS / '.venv' / 'bin' / 'python'
    out = subprocess.run([str(py), '-m', 'ruff', '--version'], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and out.stdout.split() == ['ruff', pinned.group(1)], out.stdout + out.stderr
