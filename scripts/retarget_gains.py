#!/usr/bin/env python3
"""Write gain sets retargeted to another shipped aircraft (heli_sim_pkg.aircraft.retarget).

For each gain set SET and each of its files gains_SET_TYPE.yaml, writes gains_SETSUFFIX_TYPE.yaml
with the same gains and the plant-dependent values (output_to_blade_pitch, trims, attitude u
limits, collective map) recomputed for the aircraft: docs/plant.md, "The second airframe".

    scripts/retarget_gains.py --aircraft ardupilot_sitl_heli --suffix ap \
        --sets table5 table6 tuned5 tuned6 tuned5r tuned6r track6r [--config-dir DIR]
"""

import argparse
import glob
import os
import sys

import yaml

HEADER = ('# Gain set {tag} ({ctype}): {base} retargeted to the aircraft {aircraft} by\n'
          '# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The gains are\n'
          '# {base}\'s; output_to_blade_pitch, trim_rad, the attitude u limits and the collective\n'
          '# map are recomputed from {aircraft}\'s hover trim and quasi-steady b_real. Do not edit:\n'
          '# regenerate.\n')
PID_HEADER = ('# Gain set {tag} (pid): {base} retargeted to the aircraft {aircraft} by\n'
              '# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The file was made\n'
              '# for {reference}; its values in blade-pitch units (rate_p, rate_i, rate_d, rate_ff,\n'
              '# rate_imax, i_leak_min per axis; collective per_accel) are multiplied by b_real of\n'
              '# {reference} / b_real of {aircraft} of their channel (quasi-steady, at the hover\n'
              '# trim), its trims are {aircraft}\'s; angle_p, rate_max and the outer loops are\n'
              '# {base}\'s. Do not edit: regenerate.\n')


def main(argv=None):
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--aircraft', required=True, help='a shipped aircraft name')
    ap.add_argument('--suffix', required=True, help='appended to each set name (e.g. ap)')
    ap.add_argument('--sets', nargs='+', required=True)
    ap.add_argument('--reference', default='align_e1_plus',
                    help='the aircraft the pid files were made for (default align_e1_plus)')
    ap.add_argument('--config-dir', default=os.path.normpath(
        os.path.join(here, '..', 'feso_smc_controller_pkg', 'config')))
    a = ap.parse_args(argv)
    from heli_sim_pkg.aircraft.retarget import retarget_gains
    from heli_sim_pkg.plant import aircraft_file, load_params
    params = load_params(aircraft_file(a.aircraft))
    reference = load_params(aircraft_file(a.reference))
    for base in a.sets:
        files = sorted(glob.glob(os.path.join(a.config_dir, f'gains_{base}_*.yaml')))
        files = [f for f in files if os.path.basename(f)[len(f'gains_{base}_'):-5]
                 in ('smc', 'smc_bl', 'eso_smc', 'feso_smc', 'feso_smc_gyro', 'feso_smc_ro', 'pid')]
        if not files:
            print(f'retarget_gains: no gains_{base}_*.yaml in {a.config_dir}', file=sys.stderr)
            return 2
        tag = f'{base}{a.suffix}'
        for src in files:
            ctype = os.path.basename(src)[len(f'gains_{base}_'):-5]
            with open(src, encoding='utf-8') as fh:
                doc = yaml.safe_load(fh)
            new = retarget_gains(doc, params, tag=tag, reference=reference)
            dst = os.path.join(a.config_dir, f'gains_{tag}_{ctype}.yaml')
            with open(dst, 'w', encoding='utf-8') as fh:
                head = PID_HEADER if ctype == 'pid' else HEADER
                fh.write(head.format(tag=tag, ctype=ctype, base=base, aircraft=a.aircraft,
                                     reference=a.reference))
                yaml.safe_dump(new, fh, default_flow_style=None, sort_keys=False)
            print(f'retarget_gains: {dst}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
