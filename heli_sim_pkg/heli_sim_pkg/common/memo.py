"""Results kept for reuse: a campaign's runs parse each shared file, and compute each shared
table, once.

**Files** (:class:`FileMemo`).

A campaign or a tuning study builds hundreds of runs from the same few files (aircraft
parameters, profiles); parsing and validating them (pure-Python YAML) took ~90 ms of each run,
more than a short run's simulation. :class:`FileMemo` keeps a loader's result per file and gives
it back while the file is the same one: same path as given, same real path, inode, modification
time (ns) and size. Any change of these loads it again; a load that fails is not kept (the
next call fails with the same error). Only for loaders whose results are immutable (frozen
dataclasses): every caller gets the same object.

**Values** (:class:`ValueMemo`). The runs of a campaign share their draws (every controller
flies the same randomised scenario), and a tuning study flies the same training scenarios in
every trial: the reference, disturbance and mass-property tables of a run (the trajectory's and
the schedule's numbers at every step, pure functions of the scenario and the plant parameters)
are the same for all of them. :class:`ValueMemo` keeps a computed value under a key of the
values it was computed from, bounded by a byte budget.
"""
import os
import threading
from collections import OrderedDict

__all__ = ['FileMemo', 'ValueMemo']


class FileMemo:
    """``get(path, load)``: ``load(path)``, or its kept result while the file is unchanged.

    Parameters
    ----------
    maxsize : int
        Results kept (least recently used dropped first).
    """

    def __init__(self, maxsize=64):
        self.maxsize = int(maxsize)
        self._kept = OrderedDict()
        self._lock = threading.Lock()
        self.loads = 0            # calls of a loader (a test's and a benchmark's view)

    @staticmethod
    def key(path):
        """The identity of the file at ``path`` (None when it cannot be stat'ed)."""
        try:
            st = os.stat(path)
        except (OSError, ValueError):
            return None
        return (str(path), os.path.realpath(path), st.st_ino, st.st_mtime_ns, st.st_size)

    def get(self, path, load):
        key = self.key(path)
        if key is not None:
            with self._lock:
                if key in self._kept:
                    self._kept.move_to_end(key)
                    return self._kept[key]
        self.loads += 1
        value = load(path)              # raises for a bad file: nothing kept
        if key is not None and self.key(path) == key:     # unchanged while it was read
            with self._lock:
                self._kept[key] = value
                while len(self._kept) > self.maxsize:
                    self._kept.popitem(last=False)
        return value

    def clear(self):
        with self._lock:
            self._kept.clear()


class ValueMemo:
    """``get(key, compute)``: ``compute()``, or its kept result for an equal, hashable ``key``.

    The key must hold every input of ``compute`` (by value: floats compared exactly). A value
    is kept only if its ``nbytes`` (the sum over a tuple's numpy arrays) is within the budget;
    the least recently used values are dropped to stay within ``max_bytes``. Callers must not
    change a kept value: hand out copies of arrays that a consumer may write.

    Parameters
    ----------
    max_bytes : int
    """

    def __init__(self, max_bytes=64 << 20):
        self.max_bytes = int(max_bytes)
        self._kept = OrderedDict()
        self._bytes = 0
        self._lock = threading.Lock()
        self.computes = 0          # calls of compute (a test's and a benchmark's view)

    @staticmethod
    def nbytes(value):
        if isinstance(value, tuple):
            return sum(ValueMemo.nbytes(v) for v in value)
        return int(getattr(value, 'nbytes', 64))

    def get(self, key, compute):
        with self._lock:
            if key in self._kept:
                self._kept.move_to_end(key)
                return self._kept[key][0]
        self.computes += 1
        value = compute()               # raises: nothing kept
        size = self.nbytes(value)
        if size <= self.max_bytes:
            with self._lock:
                if key not in self._kept:
                    self._kept[key] = (value, size)
                    self._bytes += size
                while self._bytes > self.max_bytes:
                    _, (_, old) = self._kept.popitem(last=False)
                    self._bytes -= old
        return value

    def clear(self):
        with self._lock:
            self._kept.clear()
            self._bytes = 0
