"""Loaded files kept while they are unchanged: a campaign's runs parse each shared file once.

A campaign or a tuning study builds hundreds of runs from the same few files (aircraft
parameters, profiles); parsing and validating them (pure-Python YAML) took ~90 ms of each run,
more than a short run's simulation. :class:`FileMemo` keeps a loader's result per file and gives
it back while the file is the same one: same path as given, same real path, inode, modification
time (ns) and size. Any change of these loads it again; a load that fails is not kept (the
next call fails with the same error). Only for loaders whose results are immutable (frozen
dataclasses): every caller gets the same object.
"""
import os
import threading
from collections import OrderedDict

__all__ = ['FileMemo']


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
