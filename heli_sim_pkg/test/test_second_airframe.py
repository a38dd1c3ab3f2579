"""The second airframe (issue 26 item 2): config/ardupilot_sitl_heli.yaml validated like the first,
its retargeted gain sets (``*ap``) mapped onto it exactly, every controller type flying shipped
scenarios on it in process, and a short campaign on it.
"""

import math
import os

import pytest
import yaml

from heli_sim_pkg.aircraft.retarget import plant_mapping, retarget_gains
from heli_sim_pkg.campaign import read_table, run_campaign, spec_from_dict
from heli_sim_pkg.run.inprocess import run_scenario
from heli_sim_pkg.plant import aircraft_file, aircraft_names, load_params
from heli_sim_pkg.world.scenario import known_gain_sets, load_scenario, scenario_from_dict

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CFG = os.path.join(ROOT, 'feso_smc_controller_pkg', 'config')
TYPES = ('smc', 'smc_bl', 'eso_smc', 'feso_smc', 'feso_smc_gyro')
AP_SETS = ('table5ap', 'table6ap', 'tuned5ap', 'tuned6ap', 'tuned5rap', 'tuned6rap', 'track6rap')


def _doc(name):
    with open(os.path.join(CFG, name), encoding='utf-8') as fh:
        return yaml.safe_load(fh)


def test_the_second_aircraft_is_shipped_and_a_bad_field_is_named(tmp_path):
    assert {'align_e1_plus', 'ardupilot_sitl_heli'} <= set(aircraft_names())
    with open(aircraft_file('ardupilot_sitl_heli'), encoding='utf-8') as fh:
        data = yaml.safe_load(fh)
    p = load_params(aircraft_file('ardupilot_sitl_heli'))
    assert p.mass_kg == 4.54 and p.flapping_time_constant_s == 0.068232
    for change, field, reason in ((('skid_height_m', -0.1), 'skid_height_m', '>= 0'),
                                  (('main_rotor_speed_rad_s', 'fast'), 'main_rotor_speed_rad_s',
                                   'must be a number'),
                                  (('tail_rotor_blades', 2.5), 'tail_rotor_blades', 'integer')):
        bad = dict(data)
        bad[change[0]] = change[1]
        path = tmp_path / f'bad_{field}.yaml'
        path.write_text(yaml.safe_dump(bad))
        with pytest.raises(ValueError) as ei:
            load_params(str(path))
        assert str(path) in str(ei.value) and f"'{field}'" in str(ei.value) and reason in str(ei.value)
    missing = {k: v for k, v in data.items() if k != 'skid_height_m'}
    path = tmp_path / 'missing.yaml'
    path.write_text(yaml.safe_dump(missing))
    with pytest.raises(ValueError, match=r"missing field\(s\) \['skid_height_m'\]"):
        load_params(str(path))


def test_retargeting_onto_the_align_reproduces_its_shipped_files():
    """The mapping is the one test_closed_loop_mapping checks: onto the ALIGN it gives the
    shipped tuned6 values (within the files' 7 significant digits)."""
    align = load_params()
    for ctype in ('smc', 'feso_smc'):
        doc = _doc(f'gains_tuned6_{ctype}.yaml')
        new = retarget_gains(doc, align)
        a0 = doc['attitude_controller']['ros__parameters']['attitude']
        a1 = new['attitude_controller']['ros__parameters']['attitude']
        for key in ('output_to_blade_pitch', 'u_min', 'u_max'):
            assert a1[key] == pytest.approx(a0[key], rel=1e-4), key
        assert a1['trim_rad'] == pytest.approx(a0['trim_rad'], abs=1e-6)
        c0 = doc['position_controller']['ros__parameters']['collective']
        c1 = new['position_controller']['ros__parameters']['collective']
        assert c1 == pytest.approx(c0, rel=1e-5)
        assert a1['c'] == a0['c'] and a1['b0'] == a0['b0']          # the gains are untouched


@pytest.mark.parametrize('gain_set', AP_SETS)
def test_shipped_ap_sets_are_the_retargeted_base_sets(gain_set):
    assert gain_set in known_gain_sets()
    ap = load_params(aircraft_file('ardupilot_sitl_heli'))
    base = gain_set[:-2]
    trim, qs = plant_mapping(ap)
    for ctype in ('smc', 'feso_smc', 'smc_bl'):
        shipped = _doc(f'gains_{gain_set}_{ctype}.yaml')
        want = retarget_gains(_doc(f'gains_{base}_{ctype}.yaml'), ap, tag=gain_set)
        assert shipped == want, f'gains_{gain_set}_{ctype}.yaml: regenerate with scripts/retarget_gains.py'
        att = shipped['attitude_controller']['ros__parameters']['attitude']
        assert att['output_to_blade_pitch'][0] == pytest.approx(att['b0'][0] / qs['roll'], rel=1e-12)
    assert trim.inputs[0] == pytest.approx(0.0964560, abs=1e-6)   # docs/plant.md: 5.53 deg



def test_the_pid_file_is_retargeted_by_b_real_and_its_reference_checked():
    """track6rap's pid file (scripts/retarget_gains.py): a pid file has no b0, so its values in
    blade-pitch units (rate P/I/D/FF, integrator limit, leak floor; per_accel) are scaled by
    b_real of the aircraft it was made for over the new one's, channel by channel, the trims are
    the new aircraft's and every other gain is the file's. Without a reference, or with a file
    whose trims are not the reference's, it is refused with the reason."""
    from heli_sim_pkg.aircraft.retarget import PID_OUTPUT_GAINS, retarget_pid_gains
    ap, al = load_params(aircraft_file('ardupilot_sitl_heli')), load_params()
    base = _doc('gains_track6r_pid.yaml')
    shipped = _doc('gains_track6rap_pid.yaml')
    assert shipped == retarget_gains(base, ap, tag='track6rap', reference=al), \
        'gains_track6rap_pid.yaml: regenerate with scripts/retarget_gains.py'
    (ap_trim, ap_qs), (_, al_qs) = plant_mapping(ap), plant_mapping(al)
    a0 = base['attitude_controller']['ros__parameters']['attitude']
    a1 = shipped['attitude_controller']['ros__parameters']['attitude']
    assert set(PID_OUTPUT_GAINS) == {'rate_p', 'rate_i', 'rate_d', 'rate_ff', 'rate_imax', 'i_leak_min'}
    for key in PID_OUTPUT_GAINS:
        assert a1[key] == pytest.approx([v * al_qs[ch] / ap_qs[ch] for v, ch in
                                         zip(a0[key], ('roll', 'pitch', 'yaw'))], rel=1e-12), key
    assert a1['rate_p'][0] == pytest.approx(a0['rate_p'][0] * 417.29 / 3590.3, rel=1e-4)
    for key in ('angle_p', 'rate_max', 'i_leak_per_s', 'filt_d_hz'):
        assert a1[key] == a0[key], key
    col, lon, lat, tail = ap_trim.inputs
    assert a1['trim_rad'] == [lat, lon, tail]
    c1 = shipped['position_controller']['ros__parameters']
    c0 = base['position_controller']['ros__parameters']
    assert c1['collective']['trim_rad'] == col
    assert c1['collective']['per_accel'] == pytest.approx(
        0.0092 * al_qs['vertical'] / ap_qs['vertical'], rel=1e-12)
    assert c1['position'] == c0['position'] and c1['velocity'] == c0['velocity']
    onto_itself = retarget_pid_gains(base, al, al)            # ratio 1, the ALIGN's own trims
    assert onto_itself['attitude_controller']['ros__parameters']['attitude']['rate_p'] == \
        pytest.approx(a0['rate_p'], rel=1e-12)
    with pytest.raises(ValueError, match='needs reference='):
        retarget_gains(base, ap)
    with pytest.raises(ValueError, match=r"attitude.trim_rad\[0\] \(lat\) .* not the reference "
                                         r"aircraft's hover trim"):
        retarget_pid_gains(shipped, ap, al)                   # made for the AP, not the ALIGN
    broken = _doc('gains_track6r_pid.yaml')
    del broken['position_controller']['ros__parameters']['collective']
    with pytest.raises(ValueError, match="not a pid gain file: missing .*'collective'"):
        retarget_pid_gains(broken, ap, al)

def _on_ap(name, gains, **extra):
    d = load_scenario(name).to_dict()
    d.pop('source_path')
    d['plant']['aircraft'] = 'ardupilot_sitl_heli'
    d['gains'] = gains
    d.update(extra)
    return scenario_from_dict(d, f'{name}_ap')


@pytest.mark.parametrize('ctype', TYPES + ('pid',))
def test_every_controller_type_flies_on_the_second_airframe(ctype):
    # pid: its only *ap files are track6rap's (the sets before track6r have no pid file)
    att = run_scenario(_on_ap('short_gust_test', 'track6rap' if ctype == 'pid' else 'tuned5ap'),
                       ctype, duration_s=2.0)
    assert att.diverged is None and att.crashed is None and att.t_s[-1] == pytest.approx(2.0)
    assert att.metrics['evaluation']['attitude_deg']['roll']['max_abs'] < 10.0
    fig = run_scenario(_on_ap('tuned_figure8', 'track6rap' if ctype == 'pid' else 'tuned6ap'),
                       ctype, duration_s=8.0)
    assert fig.diverged is None and fig.crashed is None and fig.t_s[-1] == pytest.approx(8.0)
    # flown, not tuned for this airframe: metres of error (docs/plant.md, "The second airframe")
    assert max(fig.metrics['evaluation']['position_m'][a]['max_abs'] for a in 'xyz') < 8.0


def test_a_short_campaign_on_the_second_airframe(tmp_path):
    d = load_scenario('short_gust_test').to_dict()
    d.pop('source_path')
    d.update(name='short_gust_test_ap', gains='tuned5ap')
    d['plant']['aircraft'] = 'ardupilot_sitl_heli'
    sc_file = tmp_path / 'short_gust_test_ap.yaml'
    sc_file.write_text(yaml.safe_dump(d))
    spec = {
        'name': 'ap_test', 'description': 'test: the 600-size airframe', 'seed': 2,
        'replicates': 1, 'duration_s': 1.5, 'window': 'disturbance',
        'controllers': ['smc', 'feso_smc'], 'gains': ['scenario'], 'profiles': ['ideal'],
        'worst_runs': 0, 'scenarios': [{'scenario': str(sc_file), 'family': 'gust'}],
        'randomize': [{'name': 'moment_nm', 'target': 'disturbances[0].moment_nm',
                       'distribution': 'uniform', 'low': 1.0, 'high': 2.0}],
    }
    run_campaign(spec_from_dict(spec, 'ap_test', base_dir=tmp_path), tmp_path / 'out',
                 scheduler='serial', progress=False)
    rows = read_table(tmp_path / 'out').to_pylist()
    assert [r['status'] for r in rows] == ['ok', 'ok']
    assert all(r['gains_file'].endswith(f"gains_tuned5ap_{r['controller']}.yaml") for r in rows)
    assert all(math.isfinite(r['attitude_max_abs_error_deg_roll']) for r in rows)


# --- payload events and the realistic profile on the second airframe (issue 26, what is left) ---

def test_payload_events_are_the_same_fraction_of_the_second_airframe():
    """The aircraft file's payload rule: each payload mass (and flow rate) the same fraction of
    the airframe's nominal mass as of the ALIGN's 30 kg, each inertia the same fraction of its
    own; to_dict keeps the events as written, so a round trip scales them once."""
    from heli_sim_pkg.aircraft.payload import payload_scale
    ap, al = load_params(aircraft_file('ardupilot_sitl_heli')), load_params()
    scale = payload_scale(aircraft_file('ardupilot_sitl_heli'))
    assert scale.mass == pytest.approx(4.54 / 30.0, rel=1e-15)
    assert payload_scale(aircraft_file('align_e1_plus')) is None and payload_scale(None) is None
    sc = _on_ap('paper_attitude_payload', 'table5ap')
    ev = sc.disturbances[0]
    assert ev['mass_kg'] == pytest.approx(2.27, rel=1e-12)            # 4.54 -> half, as 30 -> 15
    want = [ap.inertia_diag_kg_m2[i] * m / al.inertia_diag_kg_m2[i]
            for i, m in enumerate((0.42, 0.57, 0.91))]
    assert list(ev['inertia_kg_m2']) == pytest.approx(want, rel=1e-12)
    written = sc.to_dict()
    assert written['disturbances'][0]['mass_kg'] == 15.0               # as written in the file
    again = scenario_from_dict(written, 'again')
    assert again.disturbances == sc.disturbances                       # scaled once, not twice
    m = sc.make_disturbance_schedule().sample(6.0).mass_override_kg
    assert m == pytest.approx(2.27, rel=1e-12)
    ramp = _on_ap('spray_dryden_hover', 'tuned6ap').disturbances[2]
    assert ramp['type'] == 'payload_ramp'
    assert ramp['flow_rate_kg_s'] == pytest.approx(0.25 * 4.54 / 30.0, rel=1e-12)
    assert (ramp['initial_mass_kg'], ramp['floor_mass_kg']) == pytest.approx((4.54, 2.27), rel=1e-12)
    assert list(ramp['full_inertia_kg_m2']) == pytest.approx(ap.inertia_diag_kg_m2, rel=1e-12)
    align = load_scenario('paper_attitude_payload')                    # the ALIGN: as written
    assert align.disturbances[0]['mass_kg'] == 15.0 and align.disturbances_as_written is None
    # the graph gets the events as flown (run_experiment.sh's node parameters)
    import json
    from heli_sim_pkg.run.experiment import node_parameters
    evs = json.loads(node_parameters(sc, 'smc')['disturbance']['disturbances'])
    assert evs[0]['mass_kg'] == pytest.approx(2.27, rel=1e-12)


@pytest.mark.parametrize('section', ['payload', 'disturbance_loads'])
def test_a_bad_payload_or_load_section_is_named(tmp_path, section):
    from heli_sim_pkg.world.scenario import ScenarioError
    with open(aircraft_file('ardupilot_sitl_heli'), encoding='utf-8') as fh:
        data = yaml.safe_load(fh)
    for payload, match in (({'reference_aircraft': 'nope'}, f"{section}.reference_aircraft': .*nope"),
                           ({'reference_aircraft': 'ardupilot_sitl_heli.yaml'}, 'names this aircraft itself'),
                           ({'reference_aircraft': 'ardupilot_sitl_heli'}, 'a chain of references'),
                           ({'reference_aircraft': 3}, f"{section}.reference_aircraft' = 3"),
                           ({'reference_aircraft': 'align_e1_plus', 'scale': 2},
                            rf"unknown field\(s\) \['{section}.scale'\]"),
                           ('align_e1_plus', f"field '{section}' = 'align_e1_plus' must be a mapping")):
        path = tmp_path / 'ardupilot_sitl_heli.yaml'
        path.write_text(yaml.safe_dump(dict(data, **{section: payload})))
        d = load_scenario('paper_attitude_payload').to_dict()
        d['plant']['aircraft'] = str(path)
        d['gains'] = 'table5ap'
        with pytest.raises(ScenarioError) as ei:
            scenario_from_dict(d, 'bad')
        msg = str(ei.value)
        assert 'plant.aircraft' in msg and str(path) in msg, msg
        assert __import__('re').search(match, msg), msg


def test_pulse_loads_give_the_second_airframe_the_references_accelerations():
    """The aircraft file's disturbance_loads rule: a pulse's force scaled by the mass ratio, its
    moment axis by axis by the inertia ratio, so force/m and moment/I are the ALIGN's; winds
    (steady, Dryden, 1-cosine gusts) as written; the ALIGN's events untouched; a round trip
    scales once; the graph's disturbance node gets the flown values."""
    import json

    from heli_sim_pkg.aircraft.payload import load_scale
    from heli_sim_pkg.run.experiment import node_parameters
    ap, al = load_params(aircraft_file('ardupilot_sitl_heli')), load_params()
    scale = load_scale(aircraft_file('ardupilot_sitl_heli'))
    assert scale.mass == pytest.approx(4.54 / 30.0, rel=1e-15)
    assert load_scale(aircraft_file('align_e1_plus')) is None and load_scale(None) is None
    sc = _on_ap('paper_attitude_gust', 'table5ap')            # 10 N m about x, y, z
    ev = sc.disturbances[0]
    acc = [m / i for m, i in zip(ev['moment_nm'], ap.inertia_diag_kg_m2)]
    assert acc == pytest.approx([10.0 / i for i in al.inertia_diag_kg_m2], rel=1e-12)
    assert sc.to_dict()['disturbances'][0]['moment_nm'] == 10.0          # as written
    assert scenario_from_dict(sc.to_dict(), 'again').disturbances == sc.disturbances
    sample = sc.make_disturbance_schedule().sample(5.5)
    assert list(sample.moment_body_nm) == list(ev['moment_nm'])
    evs = json.loads(node_parameters(sc, 'smc')['disturbance']['disturbances'])
    assert evs[0]['moment_nm'] == list(ev['moment_nm'])                  # the graph: flown values
    one_axis = _on_ap('paper_attitude_gust', 'table5ap', disturbances=[
        {'type': 'pulse', 'start_s': 1.0, 'width_s': 1.0, 'moment_nm': 4.0, 'force_n': 30.0,
         'axes': ['z']}]).disturbances[0]
    assert list(one_axis['moment_nm']) == [0.0, 0.0, pytest.approx(4.0 * scale.inertia[2], rel=1e-15)]
    assert list(one_axis['force_n']) == [0.0, 0.0, pytest.approx(30.0 * scale.mass, rel=1e-15)]
    spray = load_scenario('spray_dryden_hover')
    winds = [e for e in spray.disturbances if e['type'] in ('steady_wind', 'dryden', 'gust_1cos')]
    assert winds and [e for e in _on_ap('spray_dryden_hover', 'tuned6ap').disturbances
                      if e['type'] in ('steady_wind', 'dryden', 'gust_1cos')] == winds
    align = load_scenario('paper_attitude_gust')                         # the ALIGN: as written
    assert align.disturbances[0]['moment_nm'] == 10.0 and align.disturbances_as_written is None


def test_the_scaled_pulse_is_what_the_in_process_run_applies():
    """In process: the disturbance the simulator gets during the pulse is the scaled moment, and
    the body's angular acceleration at the pulse's onset is the ALIGN's 10 N m / I (rate change
    over the first state step; hover rates ~0 before it)."""
    ap = load_params(aircraft_file('ardupilot_sitl_heli'))
    sc = _on_ap('short_gust_test', 'tuned5ap')                          # pulse at 1.0-2.0 s
    applied = {}
    run_scenario(sc, 'smc', duration_s=1.2,
                 recorder=lambda k, out, ref, d, *rest: applied.__setitem__(k, d.moment_body_nm))
    on = [m for m in applied.values() if any(m)]
    assert on and all(list(m) == list(sc.disturbances[0]['moment_nm']) for m in on)
    assert [m / i for m, i in zip(on[0], ap.inertia_diag_kg_m2)] == pytest.approx(
        [10.0 / i for i in load_params().inertia_diag_kg_m2], rel=1e-12)


def test_feso_smc_gyro_and_ro_share_the_attitude_loop_without_files_of_their_own():
    """Why the attitude-mode rows of feso_smc_gyro and feso_smc_ro were equal with the *ap sets:
    both laws are reduced-order in the attitude loop (docs/control.md), the sets have no file of
    either type (both read the feso_smc file), and in attitude mode the outer loops, where the two
    differ, do not run. So the runs are the same bit for bit; with files of their own
    (trackap6r) they differ."""
    import numpy as np
    from feso_smc_controller_pkg.loops import gain_file
    assert gain_file('tuned5ap', 'feso_smc_gyro') == gain_file('tuned5ap', 'feso_smc_ro')
    sc = _on_ap('short_gust_test', 'tuned5ap')
    g, r = (run_scenario(sc, t, duration_s=1.5) for t in ('feso_smc_gyro', 'feso_smc_ro'))
    assert np.array_equal(g.euler_rad, r.euler_rad) and np.array_equal(g.command, r.command)
    sc = _on_ap('short_gust_test', 'trackap6r')
    g, r = (run_scenario(sc, t, duration_s=1.5) for t in ('feso_smc_gyro', 'feso_smc_ro'))
    assert not np.array_equal(g.euler_rad, r.euler_rad)


def test_a_payload_scenario_flies_on_the_second_airframe():
    """Before the payload rule the ALIGN's 15 kg made the 4.54 kg airframe 3x heavier and it
    crashed at 7.2-7.4 s; now the mass halves, as on the ALIGN, and it flies."""
    masses = []
    res = run_scenario(_on_ap('paper_attitude_payload', 'table5ap'), 'feso_smc', duration_s=6.0,
                       recorder=lambda step, out, *rest: masses.append(out['mass_kg']))
    assert res.crashed is None and res.diverged is None and res.t_s[-1] == pytest.approx(6.0)
    assert masses[0] == 4.54 and masses[-1] == pytest.approx(2.27, rel=1e-12)


def test_the_second_airframes_realistic_profile():
    from heli_sim_pkg.aircraft.profile import load_profile
    p = load_profile('realistic_ap')
    r = load_profile('realistic')
    assert p.name == 'realistic_ap'
    assert p.flapping_time_constant_s == load_params(aircraft_file('ardupilot_sitl_heli')).flapping_time_constant_s
    for key in ('servos', 'imu', 'gnss', 'altimeter', 'estimator', 'command_delay_s'):
        assert getattr(p, key) == getattr(r, key), key
    sc = _on_ap('realistic_attitude_gust', 'tuned5rap')
    d = sc.to_dict()
    d['plant']['profile'] = 'realistic_ap'
    res = run_scenario(scenario_from_dict(d, 'rap'), 'smc', duration_s=1.0)
    assert res.profile == 'realistic_ap' and res.diverged is None and res.crashed is None


def test_the_fly_everything_table_on_a_subset(capsys):
    """scripts/fly_airframe.py (the table of docs/plant.md) on two payload scenarios, one ideal and
    one on the realistic_ap profile, cut after the payload change: every cell ``ok``."""
    import importlib.util
    spec = importlib.util.spec_from_file_location('fly_airframe',
                                                  os.path.join(ROOT, 'scripts', 'fly_airframe.py'))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    rc = mod.main(['--scenarios', 'paper_attitude_payload', 'realistic_attitude_payload',
                   '--types', 'smc', 'feso_smc_ro', '--duration', '6'])
    out = capsys.readouterr().out
    rows = [ln for ln in out.splitlines() if ln.startswith('| paper_') or ln.startswith('| realistic_')]
    assert rc == 0 and len(rows) == 2, out
    assert '| table5ap | ideal |' in rows[0] and '| tuned5rap | realistic_ap |' in rows[1]
    assert all(r.count('| ok, att ') == 2 for r in rows), out
    assert '4 runs on ardupilot_sitl_heli, 0 failed' in out


def test_the_fly_everything_table_flies_every_registered_type_by_default(capsys):
    """scripts/fly_airframe.py without --types: one column per registered type, pid included
    (the docs' "every built-in type and pid"), each flown (1 s of one scenario)."""
    import importlib.util
    from feso_smc_controller_pkg.plugins import names
    spec = importlib.util.spec_from_file_location('fly_airframe',
                                                  os.path.join(ROOT, 'scripts', 'fly_airframe.py'))
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    rc = mod.main(['--scenarios', 'paper_attitude_payload', '--duration', '1'])
    out = capsys.readouterr().out
    types = list(names())
    assert 'pid' in types and set(types) >= {'smc', 'eso_smc', 'feso_smc', 'smc_bl',
                                              'feso_smc_gyro', 'feso_smc_ro'}
    assert f'| scenario | gains | profile | {" | ".join(types)} |' in out, out
    row = next(ln for ln in out.splitlines() if ln.startswith('| paper_attitude_payload |'))
    assert rc == 0 and row.count('| ok, att ') == len(types), out
    assert f'{len(types)} runs on ardupilot_sitl_heli, 0 failed' in out


def _ap_spec_draws_the_align_specs_runs(ap_name, align_name, n):
    """The AP spec ``ap_name`` draws ``align_name``'s runs (every parameter its own stream) with
    the aircraft set on every run, on profile realistic_ap; returns the two specs."""
    from heli_sim_pkg.campaign import load_spec
    ap, al = load_spec(ap_name), load_spec(align_name)
    assert len(ap.runs) == len(al.runs) == n and {r.profile for r in ap.runs} == {'realistic_ap'}
    align = {(r.label, r.replicate): r.params for r in al.runs}
    for r in ap.runs:
        params = dict(r.params)
        assert params.pop('param_aircraft') == 'ardupilot_sitl_heli'
        assert params == align[(r.label, r.replicate)]
        assert r.scenario['plant']['aircraft'].endswith('ardupilot_sitl_heli.yaml')
    return ap, al


def test_the_fair_comparison_on_the_second_airframe_draws_the_align_specs_runs():
    """fair_comparison_realistic_ap: the ALIGN spec's draws (every parameter its own stream), the
    aircraft set on every run, payload draws in the ALIGN's kg and flown scaled."""
    ap, _ = _ap_spec_draws_the_align_specs_runs('fair_comparison_realistic_ap',
                                                'fair_comparison_realistic', 714)
    assert {r.gains for r in ap.runs} == {'trackap7r'}
    fig = next(r for r in ap.runs if r.family == 'figure8_variants')
    drawn = fig.params['param_payload_mass_kg']
    assert 12.0 <= drawn <= 28.0 and fig.scenario['disturbances'][1]['mass_kg'] == drawn
    flown = scenario_from_dict(fig.scenario, 'fig').disturbances
    assert flown[1]['mass_kg'] == pytest.approx(drawn * 4.54 / 30.0, rel=1e-12)
    pulse = fig.params['param_pulse_moment_nm']                          # drawn in the ALIGN's N m
    assert 3.0 <= pulse <= 12.0 and fig.scenario['disturbances'][0]['moment_nm'] == pulse
    ratio = [a / b for a, b in zip(load_params(aircraft_file('ardupilot_sitl_heli')).inertia_diag_kg_m2,
                                   load_params().inertia_diag_kg_m2)]
    axes = fig.scenario['disturbances'][0]['axes']
    assert list(flown[0]['moment_nm']) == pytest.approx(
        [pulse * r if a in axes else 0.0 for a, r in zip('xyz', ratio)], rel=1e-12)



def test_the_unseen_families_on_the_second_airframe_draw_the_align_specs_runs():
    """fair_comparison_realistic_unseen_ap (tenth session): the ALIGN unseen spec's draws at its
    seed, the aircraft set on every run, profile realistic_ap, the AP's tuned set."""
    ap, al = _ap_spec_draws_the_align_specs_runs('fair_comparison_realistic_unseen_ap',
                                                 'fair_comparison_realistic_unseen', 420)
    assert {r.gains for r in ap.runs} == {'trackap7r'} and set(ap.controllers) == set(al.controllers)


def test_the_ideal_fair_comparison_on_the_second_airframe_draws_the_align_specs_runs():
    """fair_comparison_ap: fair_comparison's draws at the same seed on the AP, ideal profile,
    except the rotor-lag draw (the AP flies its own 0.068 s rotor: the spec's decision)."""
    from heli_sim_pkg.campaign import load_spec
    ap, al = load_spec('fair_comparison_ap'), load_spec('fair_comparison')
    assert len(ap.runs) == 714 and {r.profile for r in ap.runs} == {'ideal'}
    assert set(ap.controllers) == set(al.controllers) | {'feso_smc_ro'}
    align = {(r.label, r.replicate): r.params for r in al.runs}
    for r in ap.runs:
        params = dict(r.params)
        assert params.pop('param_aircraft') == 'ardupilot_sitl_heli'
        want = dict(align[(r.label, r.replicate)])
        lag = want.pop('param_flapping_lag_s', None)
        assert params == want
        assert (lag is not None) == (r.family == 'figure8_variants')
        assert r.scenario['plant'].get('flapping_time_constant_s') is None   # the file's 0.068 s

TRACKAP_TYPES = ['smc', 'smc_bl', 'eso_smc', 'feso_smc', 'feso_smc_gyro', 'feso_smc_ro', 'pid']


@pytest.mark.parametrize('gset', ['trackap6r', 'trackap7r'])
@pytest.mark.parametrize('ctype', TRACKAP_TYPES)
def test_shipped_ap_sets_are_their_study_best_trial_on_track6rap(ctype, gset):
    """gains_trackap6r_<type>.yaml and gains_trackap7r_<type>.yaml (the studies on the second
    airframe: on the cold and on the converged estimator start) are what their headers say: the
    header's multipliers applied to the type's track6rap file in the study's order give its
    gains exactly; the header names the training set on that airframe, its profile and the stop
    rule's verdict."""

    from feso_smc_controller_pkg.loops import gain_file, load_loops, read_gain_doc
    from test_tuning import study_gains, study_header
    shipped = gain_file(gset, ctype)
    header = study_header(shipped)
    assert header['controller'] == ctype and header['profile'] == 'realistic_ap'
    assert 'train/track_realistic_ap.yaml' in header['training_set']
    assert header['converged'].split(':')[0] in ('True', 'False')
    base = read_gain_doc(gain_file('track6rap', ctype))
    if ctype == 'pid':          # a plugin type's groups are its own: each names its own fields
        import json
        from heli_sim_pkg.campaign.tuning import apply_multipliers
        want = apply_multipliers(base, json.loads(header['multipliers']), ctype, gset)
    else:
        want = study_gains(header, base, ctype, gset)
    assert read_gain_doc(shipped) == want
    load_loops(shipped, ctype)
