#!/usr/bin/env python3
"""Validate the plant against a published model: print the table, write the figures.

The plant (heli_sim_pkg.plant) flies config/ardupilot_sitl_heli.yaml (a 600-size helicopter
matched to ArduPilot SITL's conventional helicopter) and is compared with that model's linear
hover dynamics: hover trim, hover derivatives, eigenvalues, frequency responses (roll rate per
lateral TPP command, pitch rate per longitudinal, yaw rate per pedal, 0.1-30 rad/s). The pure
core is heli_sim_pkg.plant.validation; docs/plant.md says what each row means and why the rows
that disagree do.

    scripts/validate_plant.py [--params FILE] [--out DIR]      (figures: DIR/validation_*.png)
"""

import argparse
import math
import os
import sys

import numpy as np


def _fmt(x):
    return f'{x:.4g}'


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.join(here, '..', 'heli_sim_pkg', 'config', 'ardupilot_sitl_heli.yaml')
    ap.add_argument('--params', default=os.path.normpath(default), help='plant parameter YAML')
    ap.add_argument('--out', default='results/validation', help='folder for the figures')
    ap.add_argument('--no-figures', action='store_true')
    args = ap.parse_args(argv)

    from heli_sim_pkg.plant import load_params
    from heli_sim_pkg.plant.validation import (CROSSOVER_BAND, FULL_BAND, LIN_STATES,
                                               validate)
    params = load_params(args.params)
    r = validate(params)
    ref = r['reference']
    print(f'plant: {args.params}')
    print(f'reference: {ref.name} ({ref.source})')
    print()
    print('| quantity | this plant | reference | difference |')
    print('| --- | --- | --- | --- |')
    for name, (ours, theirs) in r['trim'].items():
        print(f'| trim {name} | {ours:.3f} | {theirs:.3f} | {100 * (ours - theirs) / theirs:+.1f} % |')
    for name, (ours, theirs, rel) in r['derivatives'].items():
        diff = 'n/a (reference 0)' if math.isnan(rel) else f'{100 * rel:+.1f} %'
        print(f'| {name} | {_fmt(ours)} | {_fmt(theirs)} | {diff} |')
    print()
    e1, e2 = r['eigenvalues']
    print('| eigenvalues, this plant | reference |')
    print('| --- | --- |')
    for a, b in zip(e1, e2):
        print(f'| {a.real:.4g} {a.imag:+.4g}j | {b.real:.4g} {b.imag:+.4g}j |')
    print()
    print(f'| response | max dB {FULL_BAND[0]}-{FULL_BAND[1]} rad/s | max deg | '
          f'max dB {CROSSOVER_BAND[0]}-{CROSSOVER_BAND[1]} rad/s | max deg |')
    print('| --- | --- | --- | --- | --- |')
    for (o, i), v in r['responses'].items():
        note = ' (normalised by its 0.1 rad/s gain)' if i == 'tail' else ''
        print(f"| {o}/{i}{note} | {v['max_db_full']:.2f} | {v['max_deg_full']:.1f} | "
              f"{v['max_db_cross']:.2f} | {v['max_deg_cross']:.1f} |")
    assert LIN_STATES  # the state layout is documented in the module
    cb = r['collective_breakdown']
    print()
    print('| hover collective, where it comes from | deg |')
    print('| --- | --- |')
    print(f"| trim (thrust {cb['thrust_n']:.2f} N = {cb['thrust_n'] / cb['weight_n']:.4f} x weight; "
          f"fuselage download {cb['download_n']:.2f} N) | {cb['collective_deg']:.3f} |")
    print(f"| blade term 3/2 T/(K Omega R) | {cb['blade_term_deg']:.3f} |")
    print(f"| induced-inflow term 3/2 v_i/(Omega R) (v_i {cb['induced_velocity_m_s']:.2f} m/s, "
          f"lambda {cb['lambda_i']:.4f}) | {cb['inflow_term_deg']:.3f} |")
    print(f"| for T = m g (no download, no lean) | {cb['weight_only_deg']:.3f} |")
    print(f"| for T = m g without the inflow term (thrust linear through zero) | "
          f"{cb['no_inflow_deg']:.3f} |")
    print(f"| chord for {cb['reference_deg']:.1f} deg (this file: {params.main_rotor_chord_m} m) | "
          f"{cb['chord_for_reference_m']:.4f} m |")

    if args.no_figures:
        return 0
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    os.makedirs(args.out, exist_ok=True)
    w = r['omega_rad_s']
    fig, axes = plt.subplots(2, 3, figsize=(13, 7), sharex=True)
    for col, ((o, i), v) in enumerate(r['responses'].items()):
        for h, label, style in ((v['ours'], 'this plant', '-'), (v['ref'], ref.name, '--')):
            axes[0, col].semilogx(w, 20 * np.log10(np.abs(h)), style, label=label)
            axes[1, col].semilogx(w, np.degrees(np.unwrap(np.angle(h))), style, label=label)
        for ax in axes[:, col]:
            ax.axvspan(*CROSSOVER_BAND, color='0.9')
            ax.grid(True, which='both', alpha=0.3)
        unit = ' (normalised)' if i == 'tail' else ' (rad/s per rad TPP)'
        axes[0, col].set_title(f'{o} / {i}{unit}')
        axes[0, col].set_ylabel('gain, dB')
        axes[1, col].set_ylabel('phase, deg')
        axes[1, col].set_xlabel('frequency, rad/s')
    axes[0, 0].legend()
    fig.suptitle('Hover frequency responses (grey: crossover band)')
    fig.tight_layout()
    path = os.path.join(args.out, 'validation_frequency_responses.png')
    fig.savefig(path, dpi=110)
    plt.close(fig)
    fig, ax = plt.subplots(figsize=(6, 5))
    ax.plot(e1.real, e1.imag, 'o', label='this plant')
    ax.plot(e2.real, e2.imag, 'x', label=ref.name)
    ax.set_xlabel('real, 1/s')
    ax.set_ylabel('imag, rad/s')
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title('Hover eigenvalues')
    fig.tight_layout()
    path2 = os.path.join(args.out, 'validation_eigenvalues.png')
    fig.savefig(path2, dpi=110)
    plt.close(fig)
    print(f'\nfigures: {path}, {path2}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
