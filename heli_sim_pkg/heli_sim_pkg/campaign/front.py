"""The position-activity front of a tuning study (issue 22 H; ``scripts/tune_study.py front``).

A study of ``scripts/tune.sh`` stores with every finished trial its training figures
(``user_attrs['raw']``: pos_rms, pos_max in m, activity in rad/s, att_rms, att_max in deg,
limit, diverged_runs, each the weighted mean over the training runs) and its weighted cost terms
(``user_attrs['terms']``). This module reads them back as (position, activity) points, with

- **position** = the trial's position cost, ``terms['pos_rms'] + terms['pos_max']``: the
  position part of the cost the study minimised, weighted as the training set judges it
  (``track_lag_judged_active_realistic``: 10 x RMS + 20 x max |error| in m, averaged over the
  runs, the attitude run adding 0). Not raw pos_max alone: the cost's own position measure is
  the one the studies traded against activity, and the RMS keeps a point that holds the max
  but drifts between peaks from looking as good as one that tracks (decision of issue 22 H,
  docs/results.md "The position-activity front");
- **activity** = ``raw['activity']``, the training runs' summed total variation per second of
  the four commands (rad/s, the cost's activity term before its weight);

and gives the Pareto-efficient set (both minimised), the front point under an activity bound
(the least position cost among the trials at or below it), and exports chosen trials as gain
files through ``tune(..., export_only=True, export_trial=N)``: the code path of ``tune.sh
--export-best`` (apply_multipliers of the trial's parameters on the study's base gains, the
study's definition checked against the training file), with a header naming the study, the
trial, its raw figures and why it was chosen ("a front point, not the study's best").

Only finished (COMPLETE), non-diverged trials (``raw['diverged_runs'] == 0``) with finite
figures count. Pure: optuna, no rclpy.
"""

import math
from dataclasses import dataclass, field

__all__ = ['FrontError', 'FrontPoint', 'StudyFront', 'attitude_bounded', 'export_levels',
           'export_point',
           'front_point_at', 'level_set_name', 'plot_fronts',
           'front_table', 'load_front', 'pareto', 'reference_activity', 'study_points']

POSITION_TERMS = ('pos_rms', 'pos_max')
ATTITUDE_TERMS = ('att_rms', 'att_max')


class FrontError(ValueError):
    """Bad input to a front: names the storage, study, trial or level and the reason."""


@dataclass(frozen=True)
class FrontPoint:
    """One finished, non-diverged trial on the (position, activity) plane."""
    trial: int
    position: float          # terms pos_rms + pos_max (cost units)
    activity: float          # raw activity, rad/s
    cost: float              # the trial's training cost
    attitude: float          # terms att_rms + att_max (cost units): shown, not part of the front
    raw: dict = field(default_factory=dict, compare=False, hash=False)


@dataclass
class StudyFront:
    """A study read back: where it is, what it is, its points and its best trial."""
    storage: str
    study_name: str
    definition: dict
    points: list
    best_trial: int
    best_cost: float
    n_trials: int            # every trial of the study (any state)

    @property
    def controller(self):
        return self.definition.get('controller')

    @property
    def label(self):
        return f'study {self.study_name!r} in {self.storage}'

    def trial(self, number):
        for p in self.points:
            if p.trial == number:
                return p
        raise FrontError(f'{self.label}: trial {number} is not a finished, non-diverged trial '
                         f'with training figures')


def _finite(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def study_points(trials):
    """[FrontPoint] of the finished, non-diverged trials with finite position, activity and
    cost (``trials``: optuna FrozenTrials), in trial-number order."""
    import optuna
    out = []
    for t in trials:
        if t.state != optuna.trial.TrialState.COMPLETE:
            continue
        raw, terms = t.user_attrs.get('raw'), t.user_attrs.get('terms')
        if not isinstance(raw, dict) or not isinstance(terms, dict):
            continue
        if raw.get('diverged_runs', 0) or terms.get('divergence', 0.0):
            continue
        if not raw.get('activity_available', True):
            continue
        pos = sum(float(terms.get(k, 0.0)) for k in POSITION_TERMS)
        att = sum(float(terms.get(k, 0.0)) for k in ATTITUDE_TERMS)
        act = raw.get('activity')
        if not (_finite(pos) and _finite(act) and _finite(t.value)):
            continue
        out.append(FrontPoint(trial=t.number, position=pos, activity=float(act),
                              cost=float(t.value), attitude=att, raw=dict(raw)))
    return sorted(out, key=lambda p: p.trial)


def pareto(points):
    """The Pareto-efficient points (position and activity both minimised), by rising activity.

    A point is efficient when no other point has position <= and activity <= with one of them
    strictly less. Of exact duplicates (the same figures) the lowest trial number is kept."""
    front, best = [], math.inf
    for p in sorted(points, key=lambda p: (p.activity, p.position, p.trial)):
        if p.position < best:
            front.append(p)
            best = p.position
    return front


def attitude_bounded(points, max_attitude):
    """The points whose attitude terms (``terms att_rms + att_max``) are <= ``max_attitude``
    (None: all): a third objective held as a bound, so that a front point cannot buy position
    with attitude (issue 22 H)."""
    if max_attitude is None:
        return list(points)
    if not (_finite(max_attitude) and max_attitude > 0):
        raise FrontError(f'--max-attitude: must be a number > 0, got {max_attitude!r}')
    return [p for p in points if p.attitude <= max_attitude]


def front_point_at(points, activity_max, where='the study'):
    """The front point at activity <= ``activity_max``: the least position cost among those
    points (ties: lower activity, then lower trial number). Always a Pareto-efficient point.
    Raises FrontError naming ``where`` and the bound when no point is at or below it."""
    if not _finite(activity_max):
        raise FrontError(f'{where}: activity bound must be a finite number, got {activity_max!r}')
    cand = [p for p in points if p.activity <= activity_max]
    if not cand:
        lo = min((p.activity for p in points), default=math.nan)
        raise FrontError(f'{where}: no finished, non-diverged trial at activity <= '
                         f'{activity_max:.4g} rad/s (its least: {lo:.4g} rad/s)')
    return min(cand, key=lambda p: (p.position, p.activity, p.trial))


def _storage_url(storage):
    """The Optuna URL of ``storage`` (an URL as it is, a .db path as a sqlite URL)."""
    return storage if '://' in storage else f'sqlite:///{storage}'


def load_front(storage, study_name=None):
    """Read a study (``storage`` an Optuna URL or a path to a .db file, never written): a
    :class:`StudyFront`. ``study_name`` may be omitted when the storage holds one study."""
    import os

    import optuna

    from .tuning import _storage
    optuna.logging.set_verbosity(optuna.logging.WARNING)
    url = _storage_url(storage)
    if '://' not in storage:
        if not os.path.isfile(storage):
            raise FrontError(f'{storage}: no such storage (an Optuna URL or a .db file)')
    elif url.startswith('sqlite:///'):
        path = url[len('sqlite:///'):]
        if path and path != ':memory:' and not os.path.isfile(path):
            # optuna would create an empty database: refuse instead (nothing is written)
            raise FrontError(f'{storage}: no such storage file {path}')
    try:
        st = _storage(url)
        names = [s.study_name for s in optuna.get_all_study_summaries(storage=st)]
    except Exception as exc:  # noqa: BLE001 - sqlalchemy errors: name the storage
        raise FrontError(f'{storage}: cannot open the storage: {type(exc).__name__}: '
                         f'{str(exc).splitlines()[0] if str(exc) else ""}') from None
    if study_name is None:
        if len(names) != 1:
            raise FrontError(f'{storage}: holds {len(names)} studies ({", ".join(names) or "none"}):'
                             f' name one')
        study_name = names[0]
    elif study_name not in names:
        raise FrontError(f'{storage}: no study {study_name!r} (it holds: '
                         f'{", ".join(names) or "none"})')
    study = optuna.load_study(study_name=study_name, storage=st)
    trials = study.get_trials(deepcopy=False)
    pts = study_points(trials)
    if not pts:
        raise FrontError(f'study {study_name!r} in {storage}: no finished, non-diverged trial '
                         f'with training figures (user_attrs raw/terms)')
    best = min(pts, key=lambda p: (p.cost, p.trial))
    return StudyFront(storage=storage, study_name=study_name,
                      definition=dict(study.user_attrs.get('definition') or {}), points=pts,
                      best_trial=best.trial, best_cost=best.cost, n_trials=len(trials))


def reference_activity(spec, fronts, want_point=False):
    """(activity in rad/s, description) of ``--relative-to``: ``CONTROLLER-best`` (that study's
    best trial), ``CONTROLLER:N`` (its trial N) or a number (rad/s). ``fronts``: StudyFront
    list; the controller is read from each study's definition. ``want_point``: the reference
    trial's FrontPoint instead (a study's trial only)."""
    spec = str(spec).strip()
    try:
        v = float(spec)
    except ValueError:
        v = None
    if v is not None:
        if want_point:
            raise FrontError(f'--max-attitude ref: needs --relative-to a trial, got {spec!r}')
        if not (_finite(v) and v > 0):
            raise FrontError(f'--relative-to: a reference activity must be > 0, got {spec!r}')
        return v, f'{v:g} rad/s'
    if spec.endswith('-best'):
        ctrl, number = spec[:-len('-best')], None
    elif ':' in spec:
        ctrl, _, n = spec.partition(':')
        try:
            number = int(n)
        except ValueError:
            raise FrontError(f'--relative-to: bad trial number in {spec!r} (expected '
                             f'CONTROLLER:N)') from None
    else:
        raise FrontError(f'--relative-to: expected CONTROLLER-best, CONTROLLER:N or a number '
                         f'(rad/s), got {spec!r}')
    mine = [f for f in fronts if f.controller == ctrl]
    if len(mine) != 1:
        raise FrontError(f'--relative-to {spec}: {len(mine)} of the given studies are of '
                         f'controller {ctrl!r} (their controllers: '
                         f'{", ".join(str(f.controller) for f in fronts)}): need exactly one')
    f = mine[0]
    p = f.trial(f.best_trial if number is None else number)
    if want_point:
        return p
    what = 'best trial' if number is None else 'trial'
    return p.activity, (f'the training activity of {ctrl}\'s {what} {p.trial} ({p.activity:.4g} '
                        f'rad/s, {f.label})')


def front_table(front, title=None, max_attitude=None):
    """Markdown lines: the Pareto set of one study (trial, position cost, position max and RMS
    in cm, activity, attitude terms, training cost; the study's best marked); with
    ``max_attitude`` of the points whose attitude terms are at or below it."""
    pts = attitude_bounded(front.points, max_attitude)
    bound = '' if max_attitude is None else f', attitude terms <= {max_attitude:.4g} ({len(pts)})'
    md = [f'### {title or front.label}', '',
          f'{len(front.points)} finished, non-diverged trials of {front.n_trials}; best trial '
          f'{front.best_trial} (cost {front.best_cost:.4g}); Pareto set of (position cost, '
          f'activity){bound}:', '',
          '| trial | position cost | pos max (cm) | pos RMS (cm) | activity (rad/s) | '
          'attitude terms | cost |', '| --- | --- | --- | --- | --- | --- | --- |']
    for p in pareto(pts):
        mark = ' (best)' if p.trial == front.best_trial else ''
        md.append(f'| {p.trial}{mark} | {p.position:.4g} | {100 * p.raw.get("pos_max", math.nan):.3g}'
                  f' | {100 * p.raw.get("pos_rms", math.nan):.3g} | {p.activity:.4g} | '
                  f'{p.attitude:.3g} | {p.cost:.4g} |')
    md.append('')
    return md


def export_point(front, point, train, out, note=None):
    """Write ``point`` (a trial of ``front``) as a gain file at ``out`` through ``tune(...,
    export_only=True, export_trial=N)`` (``tune.sh --export-best``'s code path: the study's
    definition checked against the training file ``train``, the trial's multipliers applied
    to the base gains the training file names). ``note``: header lines ({key: text}). Returns
    the TuneResult (nothing is written to the study)."""
    from .tuning import load_training_set, tune
    d = front.definition
    missing = [k for k in ('controller', 'profile', 'seed', 'batch') if k not in d]
    if missing:
        raise FrontError(f'{front.label}: its definition (user_attrs) lacks {", ".join(missing)}:'
                         f' not a study of scripts/tune.sh')
    ts = train if not isinstance(train, str) and hasattr(train, 'sha1') else load_training_set(train)
    if d.get('train_sha1') not in (None, ts.sha1):
        raise FrontError(f'{front.label}: was made with another training file (sha1 '
                         f'{str(d.get("train_sha1"))[:12]}) than {ts.source_path} (sha1 '
                         f'{ts.sha1[:12]})')
    url = _storage_url(front.storage)
    why = {'front_point': f'a front point, not the study\'s best (issue 22 H): trial {point.trial}, '
                          f'position cost {point.position:.6g} (terms pos_rms + pos_max), activity '
                          f'{point.activity:.6g} rad/s, training cost {point.cost:.6g}'}
    why.update(note or {})
    return tune(d['controller'], d['profile'], front.n_trials, ts, out, storage=url,
                study_name=front.study_name, workers=0, seed=d['seed'], batch=d['batch'],
                progress=False, export_only=True, export_trial=point.trial, export_note=why)


def level_set_name(prefix, level, relative):
    """The gain-set name of an export level: ``<prefix>_a060`` for 0.6 of the reference,
    ``<prefix>_r1p25`` for 1.25 rad/s (no reference)."""
    if relative:
        return f'{prefix}_a{int(round(100 * level)):03d}'
    return f'{prefix}_r{level:g}'.replace('.', 'p')


def export_levels(fronts, levels, train, export_dir, prefix='front', reference=None,
                  max_attitude=None):
    """Export, per level and study, the front point at activity <= level (x the reference
    activity when ``reference`` = (rad/s, description) is given, else rad/s) as
    ``export_dir/gains_<set>_<controller>.yaml`` (set = :func:`level_set_name`). Returns
    (markdown lines, [(set, controller, path)]). Every point is chosen before anything is
    written, so a level without a point writes nothing. ``max_attitude``: only the points
    whose attitude terms are at or below it (:func:`attitude_bounded`)."""
    import os
    rel = reference is not None
    if not levels:
        raise FrontError('--export-at: no level given')
    for lv in levels:
        if not (_finite(lv) and lv > 0):
            raise FrontError(f'--export-at: levels must be numbers > 0, got {lv!r}')
    ctrls = [f.controller for f in fronts]
    if len(set(ctrls)) != len(ctrls):
        raise FrontError(f'--study: two studies of one controller ({", ".join(map(str, ctrls))}):'
                         f' a gain set has one file per controller')
    chosen = []
    for lv in levels:
        bound = lv * reference[0] if rel else lv
        for f in fronts:
            where = (f'--export-at {lv:g}' + (f' (x {reference[1]} = {bound:.4g} rad/s)' if rel
                                              else ' rad/s')
                     + (f', attitude terms <= {max_attitude:.4g}' if max_attitude is not None
                        else '') + f': {f.label}')
            pts = attitude_bounded(f.points, max_attitude)
            chosen.append((lv, bound, f, front_point_at(pts, bound, where)))
    md = ['| level | activity bound (rad/s) | set | controller | trial | position cost | '
          'pos max (cm) | activity (rad/s) | attitude terms | cost |',
          '| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |']
    out = []
    for lv, bound, f, p in chosen:
        name = level_set_name(prefix, lv, rel)
        path = os.path.join(export_dir, f'gains_{name}_{f.controller}.yaml')
        note = {'front_level': (f'activity <= {lv:g} x {reference[1]} = {bound:.6g} rad/s' if rel
                                else f'activity <= {bound:.6g} rad/s')
                + (f' and attitude terms <= {max_attitude:.6g}' if max_attitude is not None
                   else '')
                + f'; the least position cost of the {len(f.points)} finished, non-diverged '
                  f'trials of the {f.n_trials} there'}
        export_point(f, p, train, path, note)
        out.append((name, f.controller, path))
        md.append(f'| {lv:g} | {bound:.4g} | {name} | {f.controller} | {p.trial}'
                  f'{" (best)" if p.trial == f.best_trial else ""} | {p.position:.4g} | '
                  f'{100 * p.raw.get("pos_max", math.nan):.3g} | {p.activity:.4g} | '
                  f'{p.attitude:.3g} | {p.cost:.4g} |')
    return md, out


def plot_fronts(fronts, path, reference=None):
    """A figure of every study's points (dots) and Pareto set (steps), activity on x and the
    position cost on y (within 2x the least), the reference activity as a vertical line;
    written to ``path``."""
    import os

    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7.5, 4.8))
    for f in fronts:
        xs = [p.activity for p in f.points]
        ys = [p.position for p in f.points]
        sc = ax.scatter(xs, ys, s=5, alpha=0.25)
        fr = pareto(f.points)
        ax.step([p.activity for p in fr], [p.position for p in fr], where='post',
                color=sc.get_facecolor()[0][:3], lw=1.6, label=f'{f.controller} ({f.study_name})')
        b = f.trial(f.best_trial)
        ax.plot([b.activity], [b.position], marker='*', ms=11, color=sc.get_facecolor()[0][:3])
    if reference is not None:
        ax.axvline(reference[0], color='k', lw=0.8, ls='--')
    # the region where the fronts differ: position within 2x the least, activity up to twice
    # the reference (or the studies' best trials)
    lo = min(p.position for f in fronts for p in f.points)
    ref_x = reference[0] if reference is not None else max(f.trial(f.best_trial).activity
                                                           for f in fronts)
    ax.set_ylim(0.95 * lo, 2.0 * lo)
    ax.set_xlim(0.0, 2.0 * ref_x)
    ax.set_xlabel('training command activity (rad/s)')
    ax.set_ylabel('training position cost (terms pos_rms + pos_max)')
    ax.set_title('position-activity fronts (star: the study\'s best trial)')
    ax.legend(fontsize=7)
    ax.grid(True, which='both', alpha=0.3)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
    return path
