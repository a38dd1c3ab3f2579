"""Fixtures for the graph-level tests: an isolated ROS domain per test and process management.

Every test that starts ROS nodes takes ``ros_env`` (an environment with a ``ROS_DOMAIN_ID`` of
its own and discovery limited to localhost) and starts its nodes with ``procs.start(...)``.
``procs`` stops every process it started when the test ends, passed or failed: SIGINT first (the
nodes shut down cleanly), SIGKILL to the whole process group after a grace period.
"""
import os
import pathlib
import signal
import subprocess
import sys
import time

import pytest
from heli_graph import claim_domain_id

WS = pathlib.Path(__file__).resolve().parents[1]


@pytest.fixture
def ros_env():
    """Environment for node processes: own ROS_DOMAIN_ID, localhost discovery, unbuffered output."""
    domain, lock = claim_domain_id()
    env = dict(os.environ)
    env['ROS_DOMAIN_ID'] = str(domain)
    env['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
    env['PYTHONUNBUFFERED'] = '1'
    try:
        yield env
    finally:
        lock.close()


class ProcessGroup:
    """Processes started by one test; each in its own session so its children die with it."""

    def __init__(self, log_dir):
        self.log_dir = pathlib.Path(log_dir)
        self.procs = []

    def start(self, name, args, env, cwd=None):
        """Start ``args`` (list) as process ``name``; stdout+stderr go to ``<log_dir>/<name>.log``."""
        log = open(self.log_dir / f'{name}.log', 'wb')
        proc = subprocess.Popen(
            [str(a) for a in args], env=env, cwd=cwd or WS, stdout=log, stderr=subprocess.STDOUT,
            stdin=subprocess.DEVNULL, start_new_session=True)
        proc.name = name
        proc.log_path = self.log_dir / f'{name}.log'
        proc.log_file = log
        self.procs.append(proc)
        return proc

    def python(self, name, script_or_module_args, env):
        """Start the project's Python with the given arguments."""
        return self.start(name, [sys.executable, *script_or_module_args], env)

    @staticmethod
    def output(proc):
        proc.log_file.flush()
        return proc.log_path.read_text(errors='replace')

    def stop(self, proc, sig=signal.SIGINT, timeout=10.0):
        """Signal ``proc``'s process group and wait; SIGKILL the group if it does not exit."""
        if proc.poll() is None:
            try:
                os.killpg(proc.pid, sig)
            except ProcessLookupError:
                pass
            try:
                proc.wait(timeout)
            except subprocess.TimeoutExpired:
                pass
        try:  # the group may hold children even after the leader exited
            os.killpg(proc.pid, signal.SIGKILL)
        except (ProcessLookupError, PermissionError):
            pass
        if proc.poll() is None:
            proc.wait(5)
        proc.log_file.close()
        return proc.returncode

    def stop_all(self):
        for proc in reversed(self.procs):
            self.stop(proc)


@pytest.fixture
def procs(tmp_path):
    group = ProcessGroup(tmp_path)
    try:
        yield group
    finally:
        group.stop_all()
