"""FileMemo: a loaded parameter or profile file is parsed once while it is unchanged.
ValueMemo: a computed value is kept under its key, within a byte budget."""
import os
import shutil

import numpy as np
import pytest

from heli_sim_pkg.aircraft.profile import ProfileError, load_profile, profile_dirs
from heli_sim_pkg.common.memo import FileMemo, ValueMemo
from heli_sim_pkg.plant import load_params
from heli_sim_pkg.plant.params import DEFAULT_PARAMS_PATH


def test_a_kept_result_is_given_back_until_the_file_changes(tmp_path):
    memo = FileMemo()
    path = tmp_path / 'a.txt'
    path.write_text('one')
    first = memo.get(str(path), lambda p: [open(p).read()])
    assert memo.get(str(path), lambda p: ['reloaded']) is first and memo.loads == 1
    path.write_text('two!')                                   # new size (and mtime)
    assert memo.get(str(path), lambda p: [open(p).read()]) == ['two!'] and memo.loads == 2
    st = os.stat(path)
    path.write_text('thr!')                                   # same size, older mtime
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns - 10**9))
    assert memo.get(str(path), lambda p: [open(p).read()]) == ['thr!'] and memo.loads == 3


def test_a_failing_load_is_not_kept_and_a_missing_file_is_loaded_to_fail(tmp_path):
    memo = FileMemo()
    calls = []

    def bad(p):
        calls.append(p)
        raise ValueError(f'{p}: bad')

    path = tmp_path / 'bad.yaml'
    path.write_text('x')
    for _ in range(2):
        with pytest.raises(ValueError, match='bad.yaml: bad'):
            memo.get(str(path), bad)
    assert len(calls) == 2
    with pytest.raises(ValueError, match='missing'):
        memo.get(str(tmp_path / 'missing'), bad)


def test_the_memo_keeps_at_most_maxsize_results(tmp_path):
    memo = FileMemo(maxsize=2)
    paths = []
    for i in range(3):
        p = tmp_path / f'{i}.txt'
        p.write_text(str(i))
        paths.append(str(p))
        memo.get(str(p), lambda q: object())
    memo.get(paths[0], lambda q: object())            # the oldest was dropped: loaded again
    assert memo.loads == 4


def test_parameter_and_profile_files_are_parsed_once_and_again_after_an_edit(tmp_path):
    assert load_params() is load_params(DEFAULT_PARAMS_PATH)
    assert load_profile('realistic') is load_profile('realistic')
    src = os.path.join(profile_dirs()[0], 'profile_realistic.yaml')
    copy = tmp_path / 'mine.yaml'
    shutil.copy(src, copy)
    a = load_profile(str(copy))
    assert load_profile(str(copy)) is a and a.source_path == str(copy)
    copy.write_text(copy.read_text() + '\nbogus_field: 1\n')
    with pytest.raises(ProfileError, match='bogus_field'):
        load_profile(str(copy))
    p = tmp_path / 'params.yaml'
    shutil.copy(DEFAULT_PARAMS_PATH, p)
    q = load_params(str(p))
    assert load_params(str(p)) is q and q == load_params()
    p.write_text('not: [valid')
    with pytest.raises(ValueError, match='not valid YAML'):
        load_params(str(p))


def test_a_value_is_computed_once_per_key_and_a_failure_is_not_kept():
    memo = ValueMemo()
    a = memo.get(('k', 1.0), lambda: np.arange(3.0))
    assert memo.get(('k', 1.0), lambda: np.zeros(3)) is a and memo.computes == 1
    assert memo.get(('k', 1.0 + 2 ** -52), lambda: np.zeros(3)).sum() == 0 and memo.computes == 2

    def bad():
        raise ValueError('no')
    for _ in range(2):
        with pytest.raises(ValueError, match='no'):
            memo.get('bad', bad)
    assert memo.computes == 4


def test_values_are_kept_within_the_byte_budget_least_recently_used_first():
    memo = ValueMemo(max_bytes=3 * 800)
    for i in range(3):
        memo.get(i, lambda: (np.zeros(50), np.zeros(50)))        # 800 bytes each
    memo.get(0, lambda: None)                                     # 0 is now the newest
    memo.get(3, lambda: np.zeros(100))                            # drops 1, the oldest
    n = memo.computes
    memo.get(0, lambda: None), memo.get(2, lambda: None), memo.get(3, lambda: None)
    assert memo.computes == n
    memo.get(1, lambda: np.zeros(100))
    assert memo.computes == n + 1
    memo.get('huge', lambda: np.zeros(1000))                      # over the budget: not kept
    memo.get('huge', lambda: np.zeros(1000))
    assert memo.computes == n + 3 and memo._bytes <= memo.max_bytes
