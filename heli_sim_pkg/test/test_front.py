"""The position-activity front of a tuning study (issue 22 H: heli_sim_pkg.campaign.front,
``scripts/tune_study.py front``).

The Pareto set and the front point under a bound are checked against an independent brute-force
dominance test on real Optuna studies built here (trials added with ``create_trial``); the export
of a front point is checked on a real 4-trial study of ``tune`` (1 s of a trajectory run) to
equal apply_multipliers of that trial on the base, read back through the gain-file loader.
"""

import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import optuna
import pytest

from feso_smc_controller_pkg.loops import gain_file, load_loops, read_gain_doc
from heli_sim_pkg.campaign.front import (FrontError, attitude_bounded, export_point,
                                         front_point_at, load_front, pareto, reference_activity,
                                         study_points)
from heli_sim_pkg.campaign.tuning import apply_multipliers, search_space, tune

ROOT = Path(__file__).resolve().parents[2]
DIST = optuna.distributions.FloatDistribution(0.25, 4.0, log=True)


def _trial(pos_max, pos_rms, activity, value=None, diverged=0, state=None, att=0.3):
    """A finished trial as tune() stores it: raw figures and weighted terms (weights 20/10)."""
    terms = {'pos_max': 20.0 * pos_max, 'pos_rms': 10.0 * pos_rms, 'att_rms': att,
             'att_max': att, 'activity': 0.2 * activity, 'limit': 0.0,
             'divergence': 1000.0 if diverged else 0.0}
    raw = {'pos_max': pos_max, 'pos_rms': pos_rms, 'activity': activity, 'att_rms': 1.0,
           'att_max': 2.0, 'limit': 0.0, 'diverged_runs': diverged, 'activity_available': True}
    st = state or optuna.trial.TrialState.COMPLETE
    return optuna.trial.create_trial(
        params={'attitude.c': 1.0}, distributions={'attitude.c': DIST},
        value=(sum(terms.values()) if value is None else value)
        if st == optuna.trial.TrialState.COMPLETE else None,
        state=st, user_attrs={'raw': raw, 'terms': terms})


def _brute_efficient(pts):
    """Indices of the points no other point dominates (<= both, < one): O(n^2), independent."""
    out = []
    for i, (p, a) in enumerate(pts):
        if not any((q <= p and b <= a and (q < p or b < a)) for j, (q, b) in enumerate(pts) if j != i):
            out.append(i)
    return out


def test_pareto_set_of_a_real_study_matches_a_brute_force_dominance_check():
    """Random trials (an in-memory study) plus a diverged, a failed and a duplicate one: the
    front is exactly the set no point dominates (duplicates: the lower trial number), by
    rising activity; the position is terms pos_rms + pos_max; diverged and failed trials are
    not points."""
    rng = np.random.default_rng(7)
    study = optuna.create_study()
    figs = [(float(rng.uniform(0.02, 0.2)), float(rng.uniform(0.005, 0.05)),
             float(rng.uniform(0.5, 4.0))) for _ in range(60)]
    for f in figs:
        study.add_trial(_trial(*f))
    study.add_trial(_trial(0.001, 0.001, 0.1, diverged=1))                     # 60: diverged
    study.add_trial(_trial(0.001, 0.001, 0.1, state=optuna.trial.TrialState.FAIL))  # 61
    study.add_trial(_trial(*figs[0]))                                          # 62: a duplicate of 0
    pts = study_points(study.get_trials())
    assert [p.trial for p in pts] == list(range(60)) + [62]
    for p, (pm, pr, act) in zip(pts, figs + [figs[0]]):
        assert p.position == pytest.approx(20 * pm + 10 * pr, rel=1e-12)
        assert p.activity == act
    want = _brute_efficient([(20 * pm + 10 * pr, a) for pm, pr, a in figs])
    front = pareto(pts)
    assert sorted(p.trial for p in front) == sorted(want)
    assert [p.activity for p in front] == sorted(p.activity for p in front)
    assert [p.position for p in front] == sorted((p.position for p in front), reverse=True)
    # the front point under a bound: the least position among the points at or below it
    for bound in (0.6, 1.0, 1.7, 2.5, 4.0):
        got = front_point_at(pts, bound)
        cand = [i for i, (pm, pr, a) in enumerate(figs) if a <= bound]
        if not cand:
            continue
        best = min(cand, key=lambda i: 20 * figs[i][0] + 10 * figs[i][1])
        assert got.trial == best and got.trial in want


def test_a_small_front_by_hand():
    """Four points: (pos 2, act 1) and (1, 2) are efficient, (2, 2) and (3, 1.5) are
    dominated; at activity <= 1.9 the front point is the first, at <= 2 the second."""
    study = optuna.create_study()
    for pm, act in ((0.1, 1.0), (0.05, 2.0), (0.1, 2.0), (0.15, 1.5)):
        study.add_trial(_trial(pm, 0.0, act))
    pts = study_points(study.get_trials())
    assert [(p.trial, p.position) for p in pareto(pts)] == [(0, 2.0), (1, 1.0)]
    assert front_point_at(pts, 1.9).trial == 0
    assert front_point_at(pts, 2.0).trial == 1
    with pytest.raises(FrontError, match=r'^here: no finished, non-diverged trial at activity '
                                         r'<= 0\.5 rad/s \(its least: 1 rad/s\)$'):
        front_point_at(pts, 0.5, 'here')


def test_an_attitude_bound_keeps_a_front_point_from_buying_position_with_attitude():
    """With the attitude terms bounded, the point that is best in position only because its
    attitude is worse drops out, and the front point under the activity bound is the next one;
    a bad bound is refused naming the flag."""
    study = optuna.create_study()
    for pm, act, att in ((0.05, 2.0, 1.5), (0.06, 1.9, 0.4), (0.07, 1.5, 0.5), (0.2, 1.0, 0.3)):
        study.add_trial(_trial(pm, 0.0, act, att=att / 2))
    pts = study_points(study.get_trials())
    assert [p.attitude for p in pts] == pytest.approx([1.5, 0.4, 0.5, 0.3])
    assert front_point_at(pts, 2.0).trial == 0
    assert front_point_at(attitude_bounded(pts, 0.5), 2.0).trial == 1
    assert [p.trial for p in pareto(attitude_bounded(pts, 0.45))] == [3, 1]
    assert attitude_bounded(pts, None) == pts
    with pytest.raises(FrontError, match=r"^--max-attitude: must be a number > 0, got -1$"):
        attitude_bounded(pts, -1)


def test_load_front_names_the_storage_and_the_study(tmp_path):
    """A missing storage file is refused (and not created), an unknown study named with the ones
    there, a storage of two studies needs a name; --relative-to names what it could not find."""
    missing = tmp_path / 'nope.db'
    with pytest.raises(FrontError, match=f'^{missing}: no such storage'):
        load_front(str(missing))
    with pytest.raises(FrontError, match=f'no such storage file {missing}'):
        load_front(f'sqlite:///{missing}')
    assert not missing.exists()
    url = f'sqlite:///{tmp_path / "two.db"}'
    for name in ('a', 'b'):
        st = optuna.create_study(study_name=name, storage=url)
        st.set_user_attr('definition', {'controller': 'smc' if name == 'a' else 'feso_smc_ro'})
        st.add_trial(_trial(0.1, 0.01, 2.0 if name == 'a' else 1.0))
    with pytest.raises(FrontError, match=r'holds 2 studies \(a, b\): name one'):
        load_front(url)
    with pytest.raises(FrontError, match=rf"^{url}: no study 'c' \(it holds: a, b\)$"):
        load_front(url, 'c')
    fa, fb = load_front(url, 'a'), load_front(url, 'b')
    assert fa.controller == 'smc' and fa.best_trial == 0
    assert reference_activity('smc-best', [fa, fb])[0] == 2.0
    assert reference_activity('feso_smc_ro:0', [fa, fb])[0] == 1.0
    assert reference_activity('1.5', [fa, fb])[0] == 1.5
    with pytest.raises(FrontError, match=r"--relative-to pid-best: 0 of the given studies are of "
                                         r"controller 'pid'"):
        reference_activity('pid-best', [fa, fb])
    with pytest.raises(FrontError, match=r"study 'a' in .*two\.db: trial 5 is not a finished"):
        reference_activity('smc:5', [fa, fb])


TRAIN = """name: tinyfront
description: "test: 1 s of the payload-and-gust hold (a trajectory run: position figures)"
base_gains: tuned6
seeds: [0]
scenarios:
  - {scenario: SCENARIOS/train_hover_payload_gust.yaml, duration_s: 1.0}
"""


@pytest.fixture(scope='module')
def tiny_study(tmp_path_factory):
    d = tmp_path_factory.mktemp('front')
    train = d / 'tiny.yaml'
    train.write_text(_train_text())
    res = tune('smc', 'ideal', 4, train, d / 'gains.yaml', workers=0, seed=5, batch=2,
               progress=False)
    return res, train, d


def test_an_exported_front_point_is_its_trial_on_the_base_through_the_export_path(tiny_study,
                                                                                   tmp_path):
    """A trial that is not the study's best, exported: the file equals apply_multipliers of
    that trial's parameters on the base gains (read back by the gain-file loader, and it
    loads); the header names the study, the trial, its raw figures, "not the study's best";
    the study is unchanged. A training file of another sha1 is refused naming both."""
    res, train, _ = tiny_study
    before = [(t.number, t.state, t.value) for t in
              optuna.load_study(study_name=res.study_name, storage=res.storage).trials]
    fr = load_front(res.storage)
    other = next(p for p in fr.points if p.trial != fr.best_trial)
    out = tmp_path / 'g.yaml'
    export_point(fr, other, str(train), str(out), {'front_level': 'by hand'})
    base = read_gain_doc(gain_file('tuned6', 'smc'))
    tr = optuna.load_study(study_name=res.study_name, storage=res.storage).trials[other.trial]
    space = search_space(base, 'smc', ('attitude', 'velocity', 'position'))
    assert sorted(space) == sorted(tr.params) and 'position.c' in space
    want = apply_multipliers(base, {n: tr.params[n] for n in space}, 'smc', 'tuned_smc_ideal')
    assert read_gain_doc(str(out)) == want
    load_loops(str(out), 'smc')
    head = dict(ln[2:].split(': ', 1) for ln in out.read_text().splitlines()
                if ln.startswith('# ') and ': ' in ln)
    assert head['study'] == res.study_name and head['trial'] == str(other.trial)
    assert head['exported'].startswith(f"trial {other.trial} (not the study's best: trial "
                                       f"{fr.best_trial}")
    assert head['front_point'].startswith(f"a front point, not the study's best (issue 22 H): "
                                          f"trial {other.trial}")
    assert head['front_level'] == 'by hand'
    assert f'"activity": {other.raw["activity"]!r}' in head['raw_terms']
    after = [(t.number, t.state, t.value) for t in
             optuna.load_study(study_name=res.study_name, storage=res.storage).trials]
    assert after == before
    bad = tmp_path / 'other.yaml'
    bad.write_text(_train_text('tinyfront2'))
    with pytest.raises(FrontError, match=r'was made with another training file .* than .*other'
                                         r'\.yaml'):
        export_point(fr, other, str(bad), str(tmp_path / 'x.yaml'))
    assert not (tmp_path / 'x.yaml').exists()
    # tune's own export of a trial (tune.sh --export-best --export-trial N) refuses a trial
    # the study has not finished, naming the study, the storage and the trial
    with pytest.raises(ValueError, match=rf"^--export-trial: study '{res.study_name}' in "
                                         rf"{res.storage} has no finished trial 99$"):
        tune('smc', 'ideal', 4, train, tmp_path / 'y.yaml', storage=res.storage, workers=0,
             seed=5, batch=2, progress=False, export_only=True, export_trial=99)
    with pytest.raises(ValueError, match='only with export_only'):
        tune('smc', 'ideal', 4, train, tmp_path / 'y.yaml', storage=res.storage, workers=0,
             seed=5, batch=2, progress=False, export_trial=1)
    assert not (tmp_path / 'y.yaml').exists()


def _train_text(name='tinyfront'):
    from heli_sim_pkg.campaign.spec import spec_dir
    return TRAIN.replace('SCENARIOS', str(spec_dir() / 'scenarios')).replace('tinyfront', name)


def _cli(*args):
    return subprocess.run([sys.executable, str(ROOT / 'scripts' / 'tune_study.py'), 'front',
                           *args], capture_output=True, text=True, timeout=300)


def test_the_cli_prints_the_front_exports_ships_and_plots(tiny_study, tmp_path):
    """One run on the tiny study: the front table, the export at 1.0 x its best trial's activity
    (the least position cost among the trials at or below it, found here by a direct search),
    shipped as a gain set in the given config dir, and the figure; then the CLI's errors, exit
    status 2, naming the storage, the study and the level."""
    res, train, _ = tiny_study
    fr = load_front(res.storage)
    cfg = tmp_path / 'cfg'
    cfg.mkdir()
    png = tmp_path / 'f.png'
    p = _cli('--study', res.storage, '--train', str(train), '--export-at', '1.0',
             '--relative-to', 'smc-best', '--set-prefix', 'tf', '--export-dir',
             str(tmp_path / 'exp'), '--ship', '--config-dir', str(cfg), '--plot', str(png))
    assert p.returncode == 0, p.stderr
    rows = [ln.split(' | ')[0].lstrip('| ').split(' ')[0] for ln in p.stdout.splitlines()
            if ln.startswith('| ') and ln.split(' | ')[0].lstrip('| ').split(' ')[0].isdigit()]
    eff = _brute_efficient([(q.position, q.activity) for q in fr.points])
    assert sorted(int(r) for r in rows[:len(eff)]) == sorted(fr.points[i].trial for i in eff)
    shipped = cfg / 'gains_tf_a100_smc.yaml'
    assert shipped.exists() and png.stat().st_size > 1000
    doc = read_gain_doc(str(shipped))
    assert doc['attitude_controller']['ros__parameters']['gain_table'] == 'tf_a100'
    assert 'shipped as gain set tf_a100' in shipped.read_text()
    trials = optuna.load_study(study_name=res.study_name, storage=res.storage).trials
    best = min((t for t in trials if t.value is not None), key=lambda t: (t.value, t.number))
    a_best = best.user_attrs['raw']['activity']
    pick = min((t for t in trials if t.value is not None
                and t.user_attrs['raw']['activity'] <= a_best),
               key=lambda t: (t.user_attrs['terms']['pos_rms'] + t.user_attrs['terms']['pos_max'],
                              t.user_attrs['raw']['activity'], t.number))
    assert f'| 1 | {a_best:.4g} | tf_a100 | smc | {pick.number}' in p.stdout
    base = read_gain_doc(gain_file('tuned6', 'smc'))
    space = search_space(base, 'smc', ('attitude', 'velocity', 'position'))
    want = apply_multipliers(base, {n: pick.params[n] for n in space}, 'smc', 'tf_a100')
    assert doc == want
    # errors: exit 2, one line naming what is wrong
    least = min(pt.activity for pt in fr.points)
    p = _cli('--study', res.storage, '--train', str(train), '--export-at', '0.5',
             '--relative-to', f'{least:.6g}', '--export-dir', str(tmp_path / 'none'))
    assert p.returncode == 2
    assert (f"tune_study: --export-at 0.5 (x {least:.6g} rad/s = " in p.stderr
            and f"study '{res.study_name}' in {res.storage}: no finished, non-diverged trial at "
                f"activity <= " in p.stderr), p.stderr
    assert not (tmp_path / 'none').exists()
    p = _cli('--study', res.storage, '--max-attitude', 'ref')
    assert p.returncode == 2 and 'tune_study: --max-attitude ref: needs --relative-to a trial' \
        in p.stderr
    p = _cli('--study', f'{res.storage}::nope')
    assert p.returncode == 2 and f"tune_study: {res.storage}: no study 'nope'" in p.stderr
    missing = tmp_path / 'missing.db'
    p = _cli('--study', str(missing))
    assert p.returncode == 2 and f'tune_study: {missing}: no such storage' in p.stderr
    assert not missing.exists()
    assert not math.isnan(fr.best_cost) and os.path.exists(res.out_path)
