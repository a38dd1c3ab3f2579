"""Figures (PNG, like the paper's Figs. 6-11) and report.md for one or several runs.

Pure: numpy + matplotlib with the Agg backend; no rclpy. Several runs are overlaid (legend =
controller); event times from the scenario (disturbances) are shaded (spans) or drawn (lines).
"""

from __future__ import annotations

from pathlib import Path
from typing import Dict, List, Optional, Sequence

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from heli_sim_pkg.analysis.coverage import coverage_report_lines  # noqa: E402
from heli_sim_pkg.analysis.activity import CHANNELS  # noqa: E402
from heli_sim_pkg.analysis.metrics import (ERROR_KEYS, ESTIMATION_GROUPS,  # noqa: E402
                                           attitude_errors_deg, commands_of,
                                           estimate_is_truth, estimation_errors,
                                           position_errors_m,
                                           run_command_activity)
from heli_sim_pkg.analysis.run import Run, align  # noqa: E402
from heli_sim_pkg.common.layout import ATT_CHANNELS  # noqa: E402

__all__ = ['event_marks', 'plot_runs', 'write_report', 'run_labels', 'euler_rates']
_CH_LABEL = {'collective': 'collective', 'lon': 'lon cyclic', 'lat': 'lat cyclic',
             'tail': 'tail collective'}

_ATT = ATT_CHANNELS


def run_labels(runs: Sequence[Run]) -> List[str]:
    """Legend labels: the controller, with the bag name appended when two runs share it."""
    names = [r.controller for r in runs]
    return [f'{n} ({Path(r.path).name})' if names.count(n) > 1 else n
            for n, r in zip(names, runs)]


def event_marks(scenario: dict) -> List[tuple]:
    """``[(kind, start_s, end_s_or_None, label)]`` from the scenario's disturbance events.

    pulse: span start..start+width; gust_1cos: span of duration_s; steady_wind/dryden: span to
    end_s (or duration); payload_step/payload_ramp: a line at start_s.
    """
    marks = []
    duration = float(scenario.get('duration_s') or 0.0)
    for ev in scenario.get('disturbances') or []:
        typ, start = ev.get('type'), ev.get('start_s')
        if start is None:
            continue
        start = float(start)
        if typ == 'pulse':
            marks.append(('span', start, start + float(ev['width_s']), 'pulse'))
        elif typ == 'gust_1cos' and ev.get('duration_s'):
            marks.append(('span', start, start + float(ev['duration_s']), 'gust'))
        elif typ in ('steady_wind', 'dryden'):
            marks.append(('span', start, float(ev.get('end_s') or duration), typ))
        elif typ in ('payload_step', 'payload_ramp'):
            marks.append(('line', start, None, typ))
    return marks


def _mark(ax, marks):
    for kind, start, end, _label in marks:
        if kind == 'span':
            ax.axvspan(start, end, color='tab:orange', alpha=0.15, lw=0)
        else:
            ax.axvline(start, color='tab:red', ls=':', lw=1.2)


def euler_rates(state: dict) -> Dict[str, np.ndarray]:
    """Euler-angle rates (rad/s) from body rates: alpha_dot = E(phi, theta) * omega (eq. 25)."""
    phi, th = state['roll'], state['pitch']
    p, q, r = state['p'], state['q'], state['r']
    sp, cp, tt, ct = np.sin(phi), np.cos(phi), np.tan(th), np.cos(th)
    return {'roll': p + (q * sp + r * cp) * tt, 'pitch': q * cp - r * sp,
            'yaw': (q * sp + r * cp) / ct}


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return Path(path)


def plot_runs(runs: Sequence[Run], out_dir, metrics: Optional[Sequence[dict]] = None
              ) -> List[Path]:
    """Write every figure that the runs' topics allow; return the PNG paths.

    ``attitude.png`` (3 panels, state vs setpoint), ``attitude_error.png``,
    ``observer_<roll|pitch|yaw>.png`` (x1_hat vs x1 = measurement, x2_hat vs the measured
    Euler rate, x3_hat), ``beta.png`` (beta1..3 per attitude channel), ``trajectory_3d.png``
    and ``position_error.png`` (only with a position reference), ``commands.png`` (the four
    commands against their travel limits, effort in the legend) and ``effort_vs_error.png``
    (with /heli/rotor_cmd), ``estimate_vs_truth.png`` and ``estimation_error.png`` (with
    /heli/state_estimate).

    Parameters
    ----------
    runs : sequence of Run
    out_dir : str or Path
    metrics : sequence of dict, optional
        The runs' :func:`compute_metrics` (their ``command_activity`` and errors are used by
        the effort figures); computed when not given.
    """
    if metrics is None:
        from heli_sim_pkg.analysis.metrics import compute_metrics
        metrics = []
        for r in runs:
            try:
                metrics.append(compute_metrics(r))
            except ValueError:  # a run the error metrics refuse: effort only
                metrics.append({'command_activity': run_command_activity(r)})
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    labels = run_labels(runs)
    marks = event_marks(runs[0].scenario)
    files = []
    # attitude responses against the setpoint (paper Figs. 6, 8)
    fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
    for ax, name in zip(axes, _ATT):
        for run, lab in zip(runs, labels):
            t = run.state['t_s']
            ax.plot(t, np.degrees(run.state[name]), label=lab)
            if run.setpoint is not None:
                sp = align(run.setpoint, run.state['step'])
                ax.plot(t, np.degrees(sp[name]), ls='--', lw=1, label=f'{lab} setpoint')
        _mark(ax, marks)
        ax.set_ylabel(f'{name} (deg)')
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, ncol=2)
    axes[-1].set_xlabel('sim time (s)')
    files.append(_save(fig, out / 'attitude.png'))
    # attitude errors
    if any(r.setpoint is not None for r in runs):
        fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
        for run, lab in zip(runs, labels):
            err = attitude_errors_deg(run)
            if err is None:
                continue
            for ax, name in zip(axes, _ATT):
                ax.plot(err['t_s'], err[name], label=lab)
        for ax, name in zip(axes, _ATT):
            _mark(ax, marks)
            ax.set_ylabel(f'{name} error (deg)')
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=7)
        axes[-1].set_xlabel('sim time (s)')
        files.append(_save(fig, out / 'attitude_error.png'))
    # observer estimates against the truth, per attitude channel (paper Figs. 7, 10)
    obs_runs = [(r, lab) for r, lab in zip(runs, labels) if 'attitude' in r.observers]
    for name in _ATT:
        have = [(r, lab) for r, lab in obs_runs if name in r.observers['attitude']['channels']]
        if not have:
            continue
        fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
        for run, lab in have:
            ch = run.observers['attitude']['channels'][name]
            st = align(run.state, ch['step'])
            t = st['t_s']
            rate = euler_rates(st)[name]
            axes[0].plot(t, ch['measurement'], lw=1.5, label=f'{lab} x1 (measured)')
            axes[1].plot(t, rate, lw=1.5, label=f'{lab} x2 (measured rate)')
            if np.isfinite(ch['x1_hat']).any():
                axes[0].plot(t, ch['x1_hat'], ls='--', label=f'{lab} x1_hat')
                axes[1].plot(t, ch['x2_hat'], ls='--', label=f'{lab} x2_hat')
                axes[2].plot(t, ch['x3_hat'], label=f'{lab} x3_hat')
        for ax, yl in zip(axes, (f'{name} x1 (rad)', f'{name} x2 (rad/s)',
                                 f'{name} x3 (rad/s^2)')):
            _mark(ax, marks)
            ax.set_ylabel(yl)
            ax.grid(alpha=0.3)
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=7)
        axes[-1].set_xlabel('sim time (s)')
        files.append(_save(fig, out / f'observer_{name}.png'))
    # beta adaptation (eq. 16)
    if obs_runs:
        fig, axes = plt.subplots(3, 3, figsize=(11, 7), sharex=True)
        for j, name in enumerate(_ATT):
            for run, lab in obs_runs:
                ch = run.observers['attitude']['channels'].get(name)
                if ch is None:
                    continue
                t = align(run.state, ch['step'])['t_s']
                for i in range(3):
                    b = ch[f'beta{i + 1}']
                    if np.isfinite(b).any():
                        axes[i, j].plot(t, b, label=lab)
            for i in range(3):
                _mark(axes[i, j], marks)
                axes[i, j].set_ylabel(f'{name} beta{i + 1} (-)')
                axes[i, j].grid(alpha=0.3)
            axes[2, j].set_xlabel('sim time (s)')
        if axes[0, 0].get_legend_handles_labels()[0]:
            axes[0, 0].legend(fontsize=7)
        files.append(_save(fig, out / 'beta.png'))
    # 3-D trajectory and position errors (paper Figs. 9, 11)
    pos_runs = [(r, lab, position_errors_m(r)) for r, lab in zip(runs, labels)]
    pos_runs = [x for x in pos_runs if x[2] is not None]
    if pos_runs:
        fig = plt.figure(figsize=(8, 7))
        ax = fig.add_subplot(projection='3d')
        r0 = pos_runs[0][0]
        ref = align(r0.reference, r0.state['step'])
        ax.plot(ref['x'], ref['y'], -ref['z'], 'k--', lw=1, label='reference')
        for run, lab, _ in pos_runs:
            ax.plot(run.state['x'], run.state['y'], -run.state['z'], label=lab)
        ax.set_xlabel('x north (m)')
        ax.set_ylabel('y east (m)')
        ax.set_zlabel('altitude -z (m)')
        ax.legend(fontsize=7)
        files.append(_save(fig, out / 'trajectory_3d.png'))
        fig, axes = plt.subplots(3, 1, figsize=(8, 7), sharex=True)
        for run, lab, err in pos_runs:
            for ax, name in zip(axes, ('x', 'y', 'z')):
                ax.plot(err['t_s'], err[name], label=lab)
        for ax, name in zip(axes, ('x', 'y', 'z')):
            _mark(ax, marks)
            ax.set_ylabel(f'{name} error (m)')
            ax.grid(alpha=0.3)
        axes[0].legend(fontsize=7)
        axes[-1].set_xlabel('sim time (s)')
        files.append(_save(fig, out / 'position_error.png'))
    files += _plot_effort(runs, labels, metrics, marks, out)
    files += _plot_estimation(runs, labels, marks, out)
    return files


def _plot_effort(runs, labels, metrics, marks, out) -> List[Path]:
    """``commands.png`` and ``effort_vs_error.png`` (runs with /heli/rotor_cmd)."""
    have = [(r, lab, m, commands_of(r)) for r, lab, m in zip(runs, labels, metrics)
            if (m or {}).get('command_activity')]
    have = [h for h in have if h[3] is not None]
    if not have:
        return []
    files = []
    fig, axes = plt.subplots(4, 1, figsize=(8, 9), sharex=True)
    for run, lab, m, (t, cmd) in have:
        for i, (ax, ch) in enumerate(zip(axes, CHANNELS)):
            tv = (m['command_activity']['run'].get(ch) or {}).get('tv_per_s')
            ax.plot(t, np.degrees(cmd[:, i]), lw=1,
                    label=f'{lab} (TV {tv:.3g} rad/s)' if tv is not None else lab)
    act0 = have[0][2]['command_activity']
    for ax, ch in zip(axes, CHANNELS):
        lo, up = act0['travel_limits_rad'][ch]
        for v in (lo, up):
            ax.axhline(np.degrees(v), color='k', ls='--', lw=0.8)
        _mark(ax, marks)
        ax.set_ylabel(f'{_CH_LABEL[ch]} (deg)')
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc='upper right')
    rates = act0['rate_limit_rad_s']
    axes[0].set_title('commands (/heli/rotor_cmd) against the travel limits (dashed); servo rate '
                      'limit ' + ' / '.join('-' if rates[c] is None else f'{rates[c]:.3g}'
                                            for c in CHANNELS) + ' rad/s', fontsize=8)
    axes[-1].set_xlabel('sim time (s)')
    files.append(_save(fig, out / 'commands.png'))
    # error beside effort, evaluation span, one group of bars per run
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    width = 0.8 / len(have)
    panels = (
        (axes[0, 0], 'attitude RMS error (deg)', ('roll', 'pitch', 'yaw'),
         lambda m, a: (m.get('attitude_rms_error_deg') or {}).get(a)),
        (axes[0, 1], 'position RMS error (m)', ('x', 'y', 'z'),
         lambda m, a: (m.get('position_rms_error_m') or {}).get(a)),
        (axes[1, 0], 'command TV per second (rad/s)', CHANNELS,
         lambda m, c: _act_value(m, c, 'tv_per_s')),
        (axes[1, 1], 'steps at a travel limit (%) [bars] / power > 10 Hz (%) [dots]', CHANNELS,
         lambda m, c: _pct(_act_value(m, c, 'at_limit_fraction'))),
    )
    for ax, title, keys, get in panels:
        x = np.arange(len(keys))
        for j, (_run, lab, m, _tc) in enumerate(have):
            vals = [get(m, k) for k in keys]
            ax.bar(x + (j - (len(have) - 1) / 2) * width,
                   [np.nan if v is None else v for v in vals], width, label=lab)
            if ax is axes[1, 1]:
                hf = [_pct(_act_value(m, c, 'hf_power_fraction')) for c in keys]
                ax.plot(x + (j - (len(have) - 1) / 2) * width,
                        [np.nan if v is None else v for v in hf], 'ko', ms=4)
        ax.set_xticks(x, keys)
        if not ax.containers or all(np.isnan(b.get_height()) for c in ax.containers for b in c):
            ax.text(0.5, 0.5, 'no samples (e.g. no position reference)', ha='center',
                    va='center', transform=ax.transAxes, fontsize=8, color='0.4')
        ax.set_title(title, fontsize=9)
        ax.grid(alpha=0.3, axis='y')
    axes[0, 0].legend(fontsize=7)
    fig.suptitle('error beside effort (evaluation span)', fontsize=10)
    files.append(_save(fig, out / 'effort_vs_error.png'))
    return files


def _act_value(m, ch, key, span='evaluation'):
    act = (m or {}).get('command_activity') or {}
    vals = (act.get('windows') or {}).get(span) or act.get('run') or {}
    return (vals.get(ch) or {}).get(key)


def _pct(v):
    return None if v is None else 100.0 * v


_EST_LABELS = {'position_m': ('position', 'm'), 'velocity_m_s': ('velocity', 'm/s'),
               'attitude_deg': ('attitude', 'deg'), 'rates_deg_s': ('body rate', 'deg/s')}


def _plot_estimation(runs, labels, marks, out) -> List[Path]:
    """``estimate_vs_truth.png`` (truth solid, estimate dashed) and ``estimation_error.png``."""
    have = [(r, lab) for r, lab in zip(runs, labels) if r.state_estimate is not None]
    if not have or all(estimate_is_truth(r) for r, _lab in have):
        return []  # none, or the ideal profile's estimate = truth: nothing to see
    files = []
    for name, diff in (('estimate_vs_truth', False), ('estimation_error', True)):
        fig, axes = plt.subplots(4, 3, figsize=(12, 10), sharex=True)
        for run, lab in have:
            est = align(run.state_estimate, run.state['step'])
            err = estimation_errors(run)
            t = run.state['t_s']
            for i, (key, cols, axs, scale) in enumerate(ESTIMATION_GROUPS):
                for j, (col, axn) in enumerate(zip(cols, axs)):
                    ax = axes[i, j]
                    if diff:
                        ax.plot(t, err[key][axn], lw=1, label=lab)
                    else:
                        line, = ax.plot(t, scale * run.state[col], lw=1.2, label=f'{lab} truth')
                        ax.plot(t, scale * est[col], ls='--', lw=1, color=line.get_color(),
                                label=f'{lab} estimate')
        for i, (key, _cols, axs, _scale) in enumerate(ESTIMATION_GROUPS):
            for j, axn in enumerate(axs):
                ax = axes[i, j]
                _mark(ax, marks)
                what, unit = _EST_LABELS[key]
                ax.set_ylabel(f'{what} {axn}{" error" if diff else ""} ({unit})', fontsize=8)
                ax.grid(alpha=0.3)
        for j in range(3):
            axes[-1, j].set_xlabel('sim time (s)')
        axes[0, 0].legend(fontsize=7)
        fig.suptitle('/heli/state_estimate ' + ('- /heli/state' if diff else
                                                 '(dashed) against /heli/state (solid)'),
                     fontsize=10)
        files.append(_save(fig, out / f'{name}.png'))
    return files


def _fmt(v):
    if v is None:
        return '-'
    if isinstance(v, float):
        return f'{v:.4g}'
    return str(v)


def _rows(metrics: dict, prefix=''):
    for key in ERROR_KEYS:
        val = metrics.get(key)
        axes = ('roll', 'pitch', 'yaw') if key.startswith('attitude') else ('x', 'y', 'z')
        for ax in axes:
            yield f'{prefix}{key}.{ax}', (val or {}).get(ax)


def _triple(d, axes, spec='.3g', scale=1.0):
    if not d:
        return '-'
    return ' / '.join('-' if d.get(a) is None else format(scale * d[a], spec) for a in axes)


def _act_span(m, span):
    act = m.get('command_activity') or {}
    return act.get('run') if span is None else (act.get('windows') or {}).get(span)


def _effort_lines(labels, metrics) -> List[str]:
    """The "Effort beside error" section: one row per span and run."""
    acts = [m.get('command_activity') for m in metrics]
    if not any(acts):
        return ['', '## Effort beside error', '', 'No /heli/rotor_cmd in the bag(s): no command '
                'activity.']
    a0 = next(a for a in acts if a)
    rates = ' / '.join('-' if a0['rate_limit_rad_s'][c] is None else
                       f"{a0['rate_limit_rad_s'][c]:.3g}" for c in CHANNELS)
    lines = ['', '## Effort beside error', '',
             'Command activity of /heli/rotor_cmd per channel collective / lon / lat / tail '
             '(docs/analysis.md, "Command activity"): TV = total variation per second (rad/s); '
             'at limit = % of steps at a travel limit; at rate limit = % of steps faster than the '
             f'servo rate limit ({rates} rad/s, {a0["rate_limit_source"]}); > '
             f'{a0["hf_cutoff_hz"]:g} Hz = % of the command\'s power above {a0["hf_cutoff_hz"]:g} '
             'Hz. Errors are RMS over the same span.', '',
             '| span | run | attitude RMS r/p/y (deg) | position RMS x/y/z (m) | TV (rad/s) | '
             'at limit (%) | at rate limit (%) | > 10 Hz power (%) |',
             '| --- | --- | --- | --- | --- | --- | --- | --- |']
    if a0['hf_cutoff_hz'] != 10.0:
        lines[-2] = lines[-2].replace('> 10 Hz', f'> {a0["hf_cutoff_hz"]:g} Hz')
    spans = ['evaluation'] + [w for w in metrics[0].get('windows', {})] + [None]
    for span in spans:
        for lab, m in zip(labels, metrics):
            if span == 'evaluation':
                err, name = m, 'evaluation'
            elif span is None:
                err, name = {}, 'whole run'
            else:
                err, name = (m.get('windows') or {}).get(span) or {}, span
            act = _act_span(m, span) or {}

            def col(key, scale=1.0, spec='.3g'):
                return ' / '.join('-' if (act.get(c) or {}).get(key) is None
                                  else format(scale * act[c][key], spec) for c in CHANNELS)
            lines.append(f'| {name} | {lab} | '
                         f'{_triple(err.get("attitude_rms_error_deg"), _ATT)} | '
                         f'{_triple(err.get("position_rms_error_m"), ("x", "y", "z"))} | '
                         f'{col("tv_per_s")} | {col("at_limit_fraction", 100, ".1f")} | '
                         f'{col("at_rate_limit_fraction", 100, ".1f")} | '
                         f'{col("hf_power_fraction", 100, ".1f")} |')
    return lines


def _estimation_lines(labels, metrics) -> List[str]:
    """The "Estimation error" section (runs with /heli/state_estimate)."""
    have = [(lab, m['estimation_error']) for lab, m in zip(labels, metrics)
            if m.get('estimation_error')]
    if not have:
        return []
    same = [lab for lab, est in have if est.get('identical_to_truth')]
    differ = [(lab, est) for lab, est in have if not est.get('identical_to_truth')]
    lines = ['', '## Estimation error (/heli/state_estimate − /heli/state)', '']
    if same:
        lines += [f'Estimate = truth bit for bit on every step (ideal sensing; no table row, no '
                  f'figure): {", ".join(same)}.', '']
    if not differ:
        return lines
    lines += ['What the controllers used against the truth, per axis: RMS and max abs of '
              'estimate − truth over the span; definitions in docs/analysis.md.', '',
              '| span | run | statistic | position x/y/z (m) | velocity x/y/z (m/s) | '
              'attitude r/p/y (deg) | body rate p/q/r (deg/s) |',
              '| --- | --- | --- | --- | --- | --- | --- |']
    spans = ['evaluation'] + list(differ[0][1].get('windows') or {})
    for span in spans:
        for lab, est in differ:
            e = est if span == 'evaluation' else (est.get('windows') or {}).get(span) or {}
            for stat in ('rms', 'max_abs'):
                cells = [_triple((e.get(key) or {}).get(stat), axes)
                         for key, _c, axes, _s in ESTIMATION_GROUPS]
                lines.append(f'| {span} | {lab} | {stat} | ' + ' | '.join(cells) + ' |')
    return lines


def write_report(runs: Sequence[Run], metrics: Sequence[dict], figures: Sequence[Path],
                 out_dir) -> Path:
    """``report.md``: per metric, per controller, and FESO/SMC ratio (when both are present).

    The ratio column is ``feso_smc / smc`` of the first run of each controller (< 1: FESO-SMC
    better).
    """
    out = Path(out_dir)
    labels = run_labels(runs)
    ctrl = [r.controller for r in runs]
    i_feso = ctrl.index('feso_smc') if 'feso_smc' in ctrl else None
    i_smc = ctrl.index('smc') if 'smc' in ctrl else None
    ratio = i_feso is not None and i_smc is not None
    sc = runs[0].scenario
    lines = [f'# Run report: {sc.get("name")}', '',
             f'Evaluation span: {metrics[0]["evaluation"][0]:g}-{metrics[0]["evaluation"][1]:g} s '
             f'of sim time. Errors = state - setpoint (attitude, deg) and state - reference '
             f'(position, m); definitions in docs/analysis.md.', '',
             '| run | bag | sim time (s) | wall time (s) | realtime factor | missed | late | '
             'rejected |', '| --- | --- | --- | --- | --- | --- | --- | --- |']
    for lab, run, m in zip(labels, runs, metrics):
        lines.append(f'| {lab} | `{run.path}` | {_fmt(m["sim_time_s"])} | '
                     f'{_fmt(m["wall_time_s"])} | {_fmt(m["realtime_factor"])} | '
                     f'{_fmt(m["missed_commands"])} | {_fmt(m["late_commands"])} | '
                     f'{_fmt(m["rejected_commands"])} |')
    crashes = [(lab, m['crashed']) for lab, m in zip(labels, metrics) if m.get('crashed')]
    if crashes:
        from heli_sim_pkg.plant.ground import crash_reason
        lines += [''] + [f'- **{lab}: {crash_reason(c)}** (the run ends there; its errors cover '
                         'the flown part)' for lab, c in crashes]
    head = '| metric | ' + ' | '.join(labels) + (' | FESO/SMC |' if ratio else ' |')
    sep = '| --- ' * (len(labels) + 1 + ratio) + '|'
    spans = [('', None)] + [(f'{w}: ', w) for w in metrics[0].get('windows', {})]
    lines += ['', '## Errors', '', head, sep]
    for prefix, win in spans:
        per_run = [dict(_rows(m if win is None else m['windows'].get(win, {}), prefix))
                   for m in metrics]
        for key in per_run[0]:
            vals = [p.get(key) for p in per_run]
            row = f'| {key} | ' + ' | '.join(_fmt(v) for v in vals)
            if ratio:
                a, b = vals[i_feso], vals[i_smc]
                row += ' | ' + (_fmt(a / b) if a is not None and b not in (None, 0.0) else '-')
            lines.append(row + ' |')
    lines += _effort_lines(labels, metrics)
    lines += _estimation_lines(labels, metrics)
    lines += coverage_report_lines(labels, metrics)
    lines += ['', '## Figures', '']
    for f in figures:
        lines += [f'![{Path(f).stem}]({Path(f).name})', '']
    path = out / 'report.md'
    path.write_text('\n'.join(lines) + '\n', encoding='utf8')
    return path
