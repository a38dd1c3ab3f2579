"""Figures (PNG, like the paper's Figs. 6-11) and report.md for one or several runs.

Pure: numpy + matplotlib with the Agg backend; no rclpy. Several runs are overlaid (legend =
controller); event times from the scenario (disturbances) are shaded (spans) or drawn (lines).
"""

from __future__ import annotations

from pathlib import Path
from typing import Dict, List, Sequence

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from heli_sim_pkg.analysis.metrics import (ERROR_KEYS, attitude_errors_deg,  # noqa: E402
                                           position_errors_m)
from heli_sim_pkg.analysis.run import Run, align  # noqa: E402

__all__ = ['event_marks', 'plot_runs', 'write_report', 'run_labels', 'euler_rates']

_ATT = ('roll', 'pitch', 'yaw')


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


def plot_runs(runs: Sequence[Run], out_dir) -> List[Path]:
    """Write every figure that the runs' topics allow; return the PNG paths.

    ``attitude.png`` (3 panels, state vs setpoint), ``attitude_error.png``,
    ``observer_<roll|pitch|yaw>.png`` (x1_hat vs x1 = measurement, x2_hat vs the measured
    Euler rate, x3_hat), ``beta.png`` (beta1..3 per attitude channel), ``trajectory_3d.png``
    and ``position_error.png`` (only with a position reference).
    """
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
    lines += ['', '## Figures', '']
    for f in figures:
        lines += [f'![{Path(f).stem}]({Path(f).name})', '']
    path = out / 'report.md'
    path.write_text('\n'.join(lines) + '\n', encoding='utf8')
    return path
