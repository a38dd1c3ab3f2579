"""scripts/setup.sh: a rerun is a no-op; missing tools and a half-sourced ROS get clear errors.

The error cases run the real script with a PATH that lacks one tool; they fail in the checks that
come before anything is created or removed, so they never touch the real workspace.
"""
import os
import pathlib
import shutil
import subprocess

WS = pathlib.Path(__file__).resolve().parents[1]
SETUP = WS / 'scripts' / 'setup.sh'


def run_setup(env=None, args=()):
    return subprocess.run(['bash', str(SETUP), *args], env=env, cwd='/', capture_output=True,
                          text=True, timeout=600)


def snapshot(root):
    """mtime of every file under install/ and build/ (what a rebuild would touch)."""
    out = {}
    for sub in ('install', 'build'):
        for dirpath, _dirs, files in os.walk(root / sub):
            for f in files:
                p = pathlib.Path(dirpath, f)
                if not p.is_symlink():
                    out[str(p)] = p.stat().st_mtime_ns
    return out


def test_rerun_is_a_noop():
    first = run_setup()
    assert first.returncode == 0, first.stderr
    before = snapshot(WS)
    again = run_setup()
    assert again.returncode == 0, again.stderr
    assert 'python environment up to date' in again.stdout
    assert 'workspace build up to date' in again.stdout
    assert snapshot(WS) == before, 'a rerun with nothing changed rebuilt something'


def shim_path(tmp_path, drop):
    """A PATH holding only the tools setup.sh needs, minus those in ``drop``."""
    bin_dir = tmp_path / 'bin'
    bin_dir.mkdir()
    for tool in ('bash', 'cmake', 'cc', 'gcc', 'c++', 'g++', 'python3', 'python3.11', 'sha256sum',
                 'cut', 'cat', 'find', 'sort', 'xargs', 'rm', 'dirname', 'sed', 'grep'):
        if tool in drop:
            continue
        found = shutil.which(tool)
        if found:
            (bin_dir / tool).symlink_to(found)
    env = {k: v for k, v in os.environ.items()
           if k not in ('ROS_DISTRO', 'AMENT_PREFIX_PATH', 'VIRTUAL_ENV', 'PYTHON')}
    env['PATH'] = str(bin_dir)
    return env, bin_dir


def test_missing_cmake_is_named(tmp_path):
    env, _ = shim_path(tmp_path, drop={'cmake'})
    res = run_setup(env)
    assert res.returncode != 0
    assert 'cmake not found' in res.stderr


def test_missing_c_compiler_is_named(tmp_path):
    env, _ = shim_path(tmp_path, drop={'cc', 'gcc'})
    res = run_setup(env)
    assert res.returncode != 0
    assert 'no C compiler' in res.stderr


def test_unsupported_python_is_named(tmp_path):
    env, bin_dir = shim_path(tmp_path, drop={'python3', 'python3.11'})
    fake = bin_dir / 'python3'
    fake.write_text('#!/bin/sh\necho "Python 3.9.2"\nexit 1\n')
    fake.chmod(0o755)
    res = run_setup(env)
    assert res.returncode != 0
    assert 'Python 3.11 not found' in res.stderr


def test_half_sourced_ros_is_named(tmp_path):
    env, _ = shim_path(tmp_path, drop=set())
    env['ROS_DISTRO'] = 'jazzy'  # claims a system ROS, but rclpy is not importable
    res = run_setup(env)
    assert res.returncode != 0
    assert 'half-sourced' in res.stderr


def test_unknown_argument_is_refused():
    res = run_setup(args=('--frobnicate',))
    assert res.returncode == 2
    assert "unknown argument '--frobnicate'" in res.stderr


def test_no_browser_and_no_apt_is_named(tmp_path):
    """After everything else is up to date, a machine with no Chromium and no apt-get stops with
    a message that says what is missing and how to go on; HELI_NO_BROWSER=1 sets up without."""
    assert run_setup().returncode == 0          # the workspace is set up (a no-op here)
    env, _ = shim_path(tmp_path, drop=set())    # the shim has neither chromium nor apt-get
    res = run_setup(env)
    assert res.returncode != 0, res.stdout
    assert 'no Chromium on PATH' in res.stderr and 'no apt-get' in res.stderr
    assert 'HELI_NO_BROWSER=1' in res.stderr
    env['HELI_NO_BROWSER'] = '1'
    res = run_setup(env)
    assert res.returncode == 0, res.stderr
    assert 'HELI_NO_BROWSER=1: no headless Chromium installed' in res.stdout
