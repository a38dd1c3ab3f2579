"""The campaign's statistics (campaign/report.py): bootstrap interval, pairing, win rate, headline
error. Plain numbers, no campaign run: the target of ``scripts/mutation.sh stats``."""
import math

import pytest

from heli_sim_pkg.campaign.report import bootstrap_median_ci, headline_error, paired_comparison


def test_paired_statistics():
    e = paired_comparison([1.0, 2.0, math.inf, 3.0], [2.0, 2.0, 1.0, math.inf])
    assert e['pairs'] == 4 and e['win_rate'] == pytest.approx((1 + 0.5 + 0 + 1) / 4)
    assert e['median_ratio'] == pytest.approx(0.75)          # ratios 0.5, 1, inf, 0
    both = paired_comparison([math.inf], [math.inf])
    assert both['pairs'] == 1 and both['win_rate'] == 0.5 and math.isnan(both['median_ratio'])
    med, lo, hi = bootstrap_median_ci([1.0, 2.0, 3.0, 4.0, 5.0])
    assert med == 3.0 and 1.0 <= lo <= 3.0 <= hi <= 5.0
    assert bootstrap_median_ci([1.0, 2.0, 3.0]) == bootstrap_median_ci([1.0, 2.0, 3.0])


def _boot_by_hand(x, n_boot, seed, level):
    """The percentile bootstrap of the median written out: the same generator and draws."""
    import numpy as np
    rng = np.random.default_rng(seed)
    meds = sorted(float(np.median([x[i] for i in row]))
                  for row in rng.integers(0, len(x), size=(n_boot, len(x))))
    a = (1.0 - level) / 2.0
    return meds[math.floor(a * (n_boot - 1))], meds[math.ceil((1 - a) * (n_boot - 1))]


@pytest.mark.parametrize('n_boot, seed, level', [(2000, 20261215, 0.95), (101, 7, 0.9),
                                                 (40, 3, 0.5), (5, 11, 0.5), (7, 1, 0.5),
                                                 (13, 2, 0.5)])
def test_bootstrap_interval_is_the_percentile_interval_of_the_resampled_medians(n_boot, seed,
                                                                               level):
    x = [0.3, 1.7, 0.9, 2.4, 1.1, 0.2, 5.0, 1.3]
    med, lo, hi = bootstrap_median_ci(x, n_boot=n_boot, seed=seed, level=level)
    assert med == pytest.approx((1.1 + 1.3) / 2, rel=1e-15)
    assert (lo, hi) == _boot_by_hand(x, n_boot, seed, level)
    assert all(type(v) is float for v in (med, lo, hi))
    if n_boot >= 40:
        assert lo < med < hi
    # 31 distinct values: the few resampled medians differ, so the rank the interval's ends
    # are read at shows (floor / ceil of the level's share of n_boot - 1)
    y = [0.11 + 0.41 * i for i in range(31)]
    assert bootstrap_median_ci(y, n_boot=n_boot, seed=seed, level=level)[1:] == _boot_by_hand(
        y, n_boot, seed, level)


def test_bootstrap_defaults_are_the_documented_ones():
    from heli_sim_pkg.campaign import report
    assert report.N_BOOT == 2000 and report.BOOT_SEED == 20261215
    x = [0.3, 1.7, 0.9, 2.4, 1.1, 0.2, 5.0, 1.3]
    assert bootstrap_median_ci(x) == bootstrap_median_ci(x, n_boot=2000, seed=20261215,
                                                         level=0.95)
    assert bootstrap_median_ci(x)[1:] == _boot_by_hand(x, 2000, 20261215, 0.95)


def test_bootstrap_drops_nan_keeps_inf_and_is_nan_when_empty():
    med, lo, hi = bootstrap_median_ci([2.0, math.nan, 2.0, 2.0])
    assert (med, lo, hi) == (2.0, 2.0, 2.0)
    assert all(math.isnan(v) for v in bootstrap_median_ci([]))
    assert all(math.isnan(v) for v in bootstrap_median_ci([math.nan, math.nan]))
    med, lo, hi = bootstrap_median_ci([1.0, math.inf, math.inf])
    assert med == math.inf and hi == math.inf and lo in (1.0, math.inf)
    one = bootstrap_median_ci([0.5])
    assert one == (0.5, 0.5, 0.5)


def test_pairing_ratios_wins_and_ties_by_hand():
    # c better, tie, worse, c diverged against a finite ref, ref diverged, ref zero
    e = paired_comparison([1.0, 2.0, 3.0, math.inf, 4.0, 1.0], [4.0, 2.0, 1.5, 1.0, math.inf, 0.0])
    assert e['pairs'] == 6
    assert e['win_rate'] == (1.0 + 0.5 + 0.0 + 0.0 + 1.0 + 0.0) / 6
    # ratios 0.25, 1, 2, inf, 0, inf: the median of six = (1 + 2) / 2
    assert e['median_ratio'] == 1.5
    med, lo, hi = bootstrap_median_ci([0.25, 1.0, 2.0, math.inf, 0.0, math.inf])
    assert (e['median_ratio'], e['ci_low'], e['ci_high']) == (med, lo, hi)
    assert set(e) == {'pairs', 'median_ratio', 'ci_low', 'ci_high', 'win_rate'}


def test_pairing_skips_nan_and_two_failures_tie_without_a_ratio():
    e = paired_comparison([math.nan, 1.0, math.inf, 2.0], [1.0, math.nan, math.inf, 4.0])
    assert e['pairs'] == 2 and e['win_rate'] == (0.5 + 1.0) / 2
    assert e['median_ratio'] == 0.5 and e['ci_low'] == 0.5 and e['ci_high'] == 0.5
    none = paired_comparison([math.nan], [1.0])
    assert none['pairs'] == 0 and math.isnan(none['win_rate']) and math.isnan(none['median_ratio'])
    assert paired_comparison([], [])['pairs'] == 0
    # only the aligned prefix is paired (zip)
    assert paired_comparison([1.0, 2.0, 3.0], [2.0])['pairs'] == 1
    # a worse c against a zero reference: an infinite ratio, a loss
    z = paired_comparison([0.5], [0.0])
    assert z['median_ratio'] == math.inf and z['win_rate'] == 0.0
    # both zero: a tie, and no finite ratio either
    zz = paired_comparison([0.0], [0.0])
    assert zz['win_rate'] == 0.5 and zz['median_ratio'] == math.inf


def _row(status='ok', **kw):
    from heli_sim_pkg.campaign.runner import AXES_ATT, AXES_POS
    row = {'status': status}
    row.update({f'position_max_abs_error_m_{a}': v for a, v in zip(AXES_POS, kw.get('pos', (
        None, None, None)))})
    row.update({f'attitude_max_abs_error_deg_{a}': v for a, v in zip(AXES_ATT, kw.get('att', (
        None, None, None)))})
    return row


def test_headline_error_is_the_largest_axis_of_its_kind():
    row = _row(pos=(0.5, -3.0, 2.0), att=(10.0, 1.0, 30.0))
    assert headline_error(row, position=True) == 2.0       # the largest value, as stored (>= 0)
    assert headline_error(row, position=False) == 30.0
    assert headline_error(_row(pos=(0.5, 4.0, 2.0)), True) == 4.0
    assert headline_error(_row(pos=(7.0, 4.0, 2.0)), True) == 7.0
    assert headline_error(_row(att=(1.0, 9.0, 2.0)), False) == 9.0
    # a missing or NaN axis is left out; none at all: NaN
    assert headline_error(_row(pos=(None, math.nan, 1.5)), True) == 1.5
    assert math.isnan(headline_error(_row(), True))
    assert math.isnan(headline_error(_row(att=(math.nan, None, math.nan)), False))


@pytest.mark.parametrize('status', ['diverged', 'crashed', 'failed'])
def test_headline_error_of_a_run_that_did_not_finish_is_infinite(status):
    assert headline_error(_row(status, pos=(0.1, 0.1, 0.1), att=(1.0, 1.0, 1.0)), True) == math.inf
    assert headline_error(_row(status), False) == math.inf
