"""The compiled lockstep loop (heli_sim_pkg.run.closed_loop) against the Python loop, bit for bit.

The compiled loop is a second implementation of the runner's per-step bookkeeping (loops'
decimation and hold, setpoint and telemetry rows, the simulator's command intake and counters)
around the same compiled plant and law. It may only be used where it gives the Python loop's
numbers exactly: these tests compare every field of the RunResult (arrays by their bytes, so
-0.0 against 0.0 or a NaN payload would show) over every controller type, both scenario modes,
every disturbance kind, decimated loops and a divergence; and they check that what it does not
cover runs in Python and says so.
"""
import dataclasses
import math
import os

import numpy as np
import pytest

from heli_sim_pkg.common.layout import TEL_BETA1
from heli_sim_pkg.run import closed_loop as CL
from heli_sim_pkg.run.inprocess import run_scenario
from heli_sim_pkg.world.scenario import load_scenario

from heli_sim_pkg.campaign.spec import spec_dir

CAMPAIGN_SCENARIOS = os.path.join(spec_dir(), 'scenarios')
# fields that depend on the machine or name the implementation, not on the run
NOT_COMPARED = ('wall_time_s', 'real_time_factor', 'loop')


def _assert_bits(a, b, where):
    """Recursive equality; arrays compared as bytes (dtype and shape too)."""
    if isinstance(a, np.ndarray) or isinstance(b, np.ndarray):
        a, b = np.asarray(a), np.asarray(b)
        assert a.dtype == b.dtype and a.shape == b.shape, (where, a.dtype, b.dtype, a.shape, b.shape)
        if a.tobytes() != b.tobytes():
            bad = np.argwhere(~((a == b) | (np.isnan(a) & np.isnan(b))))
            raise AssertionError(f'{where}: {len(bad)} elements differ, first at {bad[:1].tolist()}')
    elif isinstance(a, dict):
        assert isinstance(b, dict) and a.keys() == b.keys(), (where, set(a) ^ set(b))
        for k in a:
            _assert_bits(a[k], b[k], f'{where}.{k}')
    elif isinstance(a, (list, tuple)):
        assert type(a) is type(b) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            _assert_bits(x, y, f'{where}[{i}]')
    elif isinstance(a, float) and math.isnan(a):
        assert isinstance(b, float) and math.isnan(b), where
    else:
        assert type(a) is type(b) and a == b, (where, a, b)


def _assert_same_run(py, co):
    assert py.loop == 'python' and co.loop == 'compiled'
    names = [f.name for f in dataclasses.fields(py) if f.name not in NOT_COMPARED]
    assert {'t_s', 'command', 'telemetry', 'metrics', 'sim_counters', 'estimate'} <= set(names)
    for name in names:
        _assert_bits(getattr(py, name), getattr(co, name), name)
    assert py.cpu_time_s > 0 and co.cpu_time_s > 0


CASES = [
    # every controller type on the cascade (trajectory mode: pulse, then the payload step at 20 s)
    *[pytest.param('tuned_figure8', t, dict(duration_s=6.0), id=f'tuned_figure8-{t}')
      for t in ('smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro', 'feso_smc_ro')],
    pytest.param('tuned_figure8', 'feso_smc', dict(duration_s=20.5), id='tuned_figure8-payload'),
    # attitude mode, an attitude-only gain set (no position rows), a payload step
    pytest.param('paper_attitude_payload', 'feso_smc', {}, id='attitude-payload-table5'),
    pytest.param('tuned_attitude_gust', 'smc_bl', {}, id='attitude-pulse-smc_bl'),
    # 1-cos wind gust (wind changes every step)
    pytest.param(os.path.join(CAMPAIGN_SCENARIOS, 'attitude_wind_gust.yaml'), 'feso_smc_gyro', {},
                 id='gust_1cos-gyro'),
    # steady wind + Dryden turbulence + a payload ramp (new mass properties every step)
    pytest.param('spray_dryden_hover', 'eso_smc', dict(duration_s=10.6), id='dryden-ramp'),
    # decimated loops (position at 50 Hz, attitude at 100 Hz) and a divergence (pitch at 7.5 s)
    pytest.param('paper_figure8', 'feso_smc',
                 dict(duration_s=10.0, rates={'position_rate_hz': 50.0, 'attitude_rate_hz': 100.0}),
                 id='decimated-diverging'),
    # the realistic aircraft: delay line and servos compiled, sensors and estimator in Python
    *[pytest.param('tuned_figure8', t, dict(duration_s=6.0, profile='realistic'),
                   id=f'realistic-figure8-{t}') for t in ('smc', 'feso_smc_gyro')],
    pytest.param('realistic_figure8', 'eso_smc', dict(duration_s=20.5, gains='optuna6r'),
                 id='realistic-payload-optuna6r'),
    pytest.param('realistic_attitude_gust', 'smc_bl', dict(duration_s=4.0), id='realistic-attitude'),
    # issue 22: the reduced-order outer loops on the realistic aircraft (estimate-fed), through
    # the payload step, with the shipped optuna6r file of the type
    pytest.param('realistic_figure8', 'feso_smc_ro', dict(duration_s=20.5, gains='optuna6r'),
                 id='realistic-payload-feso_smc_ro'),
]


def _scenario(name, trajectory, disturbances, duration_s=8.0, **extra):
    from heli_sim_pkg.world.scenario import scenario_from_dict
    doc = {'name': name, 'description': name, 'duration_s': duration_s, 'mode': 'trajectory',
           'trajectory': trajectory, 'disturbances': disturbances,
           'initial_state': {'position_ned': [0.0, 0.0, -10.0], 'yaw_deg': 30.0},
           'gains': 'tuned6', 'seed': 5, 'windows': {'all': [0.0, 'end']}}
    doc.update(extra)
    return scenario_from_dict(doc)


# shapes no shipped scenario has (the verdicts are also checked on unseen ones): yaw steps
# across ±180 deg (the reported yaw wraps), waypoints, a wind that ends, a ramped gust on the cascade,
# a 500 Hz state rate
UNSEEN = [
    pytest.param(lambda: _scenario(
        'yaw_steps', {'type': 'step_sequence', 'smoothing_s': 0.5, 'steps': [
            {'t_s': 1.0, 'position_ned': [2.0, -1.0, -11.0], 'yaw_deg': 170.0},
            {'t_s': 4.0, 'position_ned': [0.0, 0.0, -10.0], 'yaw_deg': 190.0}]},
        [{'type': 'steady_wind', 'wind_ned_m_s': [0.0, -3.0, 0.5], 'start_s': 2.0, 'end_s': 5.0}]),
        'feso_smc', id='step_sequence-yaw-wrap-wind-end'),
    pytest.param(lambda: _scenario(
        'waypoints', {'type': 'waypoints', 'waypoints': [
            {'t_s': 0.0, 'position_ned': [0.0, 0.0, -10.0]},
            {'t_s': 3.0, 'position_ned': [6.0, 2.0, -12.0], 'yaw_deg': 45.0},
            {'t_s': 7.0, 'position_ned': [6.0, 8.0, -12.0], 'yaw_deg': 90.0}]},
        [{'type': 'gust_1cos', 'amplitude_ned_m_s': [-5.0, 3.0, 0.0], 'start_s': 2.0,
          'duration_s': 1.5, 'shape': 'ramp'},
         {'type': 'pulse', 'start_s': 3.0, 'width_s': 0.5, 'force_n': [20.0, 0.0, -10.0]}]),
        'smc_bl', id='waypoints-ramp-gust-force'),
    pytest.param(lambda: _scenario(
        'fast_state', {'type': 'hover_hold'},
        [{'type': 'payload_ramp', 'start_s': 1.0, 'flow_rate_kg_s': 2.0}], duration_s=4.0,
        rates={'state_rate_hz': 500.0, 'attitude_rate_hz': 500.0, 'position_rate_hz': 100.0}),
        'eso_smc', id='500Hz-decimation-5'),
]


@pytest.mark.parametrize('make, controller', UNSEEN)
def test_compiled_loop_matches_on_unseen_shapes(make, controller):
    sc = make()
    py = run_scenario(sc, controller, loop='python')
    co = run_scenario(sc, controller, loop='compiled')
    _assert_same_run(py, co)
    assert py.diverged is None and py.fault_counts == {'position': 0, 'attitude': 0}
    if sc.name == 'yaw_steps':          # the reported yaw reference wrapped through ±180 deg
        assert np.max(np.abs(np.diff(co.reference_attitude_rad[:, 2]))) > 6.0


def _structure_file(tmp_path, base, edit):
    """A copy of the shipped optuna6r file of ``base`` with ``edit(position_params)`` applied."""
    import yaml
    from feso_smc_controller_pkg.loops import gain_file
    doc = yaml.safe_load(open(gain_file('optuna6r', base)))
    edit(doc)
    path = tmp_path / f'gains_{base}_edited.yaml'
    path.write_text(yaml.safe_dump(doc))
    return str(path)


def _orders(att, pos, vel, **vel_extra):
    def edit(doc):
        for node, loop, order in (('attitude_controller', 'attitude', att),
                                  ('position_controller', 'position', pos),
                                  ('position_controller', 'velocity', vel)):
            doc[node]['ros__parameters'][loop]['observer_order'] = order
        doc['position_controller']['ros__parameters']['velocity'].update(vel_extra)
    return edit


@pytest.mark.parametrize('base, edit, controller, vel_reduced', [
    # eso_smc with the reduced observer in the outer loops only (the tuner off in every loop)
    pytest.param('feso_smc', _orders('full', 'reduced', 'reduced'), 'eso_smc', True,
                 id='eso-reduced'),
    # a mixed structure: reduced position loop, full velocity loop, the filtered acceleration
    pytest.param('feso_smc_gyro', _orders('reduced', 'reduced', 'full', acceleration_filter_s=0.03),
                 'feso_smc_gyro', False, id='gyro-mixed-filtered'),
    # feso_smc_ro with the filtered acceleration and no feed-forward
    pytest.param('feso_smc_ro', lambda d: (
        d['position_controller']['ros__parameters']['velocity'].update(acceleration_filter_s=0.05),
        d['position_controller']['ros__parameters']['position'].update(feed_forward=False)),
        'feso_smc_ro', True, id='ro-filtered-no-ff'),
    # issue 22 F: the velocity loop on the estimate's measured acceleration, filtered
    pytest.param('feso_smc_ro', lambda d: d['position_controller']['ros__parameters']['velocity']
                 .update(acceleration_filter_s=0.01, acceleration_source='measured'),
                 'feso_smc_ro', True, id='ro-measured'),
])
def test_compiled_loop_matches_on_the_outer_loop_structures(tmp_path, base, edit, controller,
                                                            vel_reduced):
    gains = _structure_file(tmp_path, base, edit)
    kw = dict(duration_s=6.0, gains=gains, profile='realistic')
    py = run_scenario('tuned_figure8', controller, loop='python', **kw)
    co = run_scenario('tuned_figure8', controller, loop='compiled', **kw)
    _assert_same_run(py, co)
    assert py.diverged is None and py.fault_counts == {'position': 0, 'attitude': 0}
    # the structure reached the loops: reduced channels report x̂2 = the measured rate and β1 = 0
    z = py.telemetry['vz']
    assert np.all(z[:, TEL_BETA1] == 0.0) == vel_reduced


@pytest.mark.parametrize('controller', ['smc', 'feso_smc_ro'])
def test_the_truths_measured_acceleration_compiled_equals_python(tmp_path, controller):
    """Ideal profile, acceleration_source: measured (issue 22 F): the compiled loop computes the
    plant's ground acceleration after each step itself (the Simulator's rule) and flies the
    Python loop's run bit for bit; the measured source did act (another run than differenced)."""
    def edit(d):
        d['position_controller']['ros__parameters']['velocity']['acceleration_source'] = 'measured'
    gains = _structure_file(tmp_path, controller, edit)
    kw = dict(duration_s=4.0, gains=gains)
    py = run_scenario('tuned_figure8', controller, loop='python', **kw)
    co = run_scenario('tuned_figure8', controller, loop='compiled', **kw)
    _assert_same_run(py, co)
    assert py.diverged is None and py.fault_counts == {'position': 0, 'attitude': 0}
    (tmp_path / 'plain').mkdir()
    plain = run_scenario('tuned_figure8', controller, loop='compiled', duration_s=4.0,
                         gains=_structure_file(tmp_path / 'plain', controller, lambda d: None))
    assert not np.array_equal(plain.command, co.command)


# The last command and the sum of |command| of 1-s runs, from commit 4435e36 (before issue 22 F
# added the acceleration source and the state's acceleration): files without the field fly as
# before (on this machine bit for bit; the tolerance is for another CPU's last ulp). The realistic
# rows on the profile of that commit: the estimator's gyro-bias estimate starting at 0 (the
# profile's converged start came with the eighth session).
BEFORE_22F = [
    ('realistic_figure8', 'feso_smc_ro', 'tracklag8r',
     (0.12122782538129798, -0.014968868864266946, 0.025445574926412064, 0.1622821647118243),
     69.77545819069277),
    ('realistic_figure8', 'smc', 'tracklag8r',
     (0.12229848242187495, -0.02561309193559742, 0.020999597884734475, 0.17302505182070932),
     67.88207211083565),
    ('tuned_figure8', 'smc', 'tuned6',
     (0.11818954242222147, -0.15000247290000002, -0.150000916944, -0.017098950114903783),
     126.63581701778321),
]


@pytest.mark.parametrize('scenario, controller, gains, last, total', BEFORE_22F)
def test_old_gain_files_fly_as_before_the_acceleration_source(scenario, controller, gains, last,
                                                               total):
    from heli_sim_pkg.aircraft.profile import load_profile
    profile = None
    if scenario.startswith('realistic'):
        p = load_profile('realistic')
        profile = dataclasses.replace(p, estimator=dataclasses.replace(p.estimator,
                                                                       initial_gyro_bias='zero'))
    for loop in ('compiled', 'python'):
        r = run_scenario(scenario, controller, gains=gains, duration_s=1.0, loop=loop,
                         profile=profile)
        assert tuple(r.command[-1]) == pytest.approx(last, rel=1e-9, abs=1e-12), loop
        assert float(np.abs(r.command).sum()) == pytest.approx(total, rel=1e-9), loop


@pytest.mark.parametrize('scenario, controller, kw', CASES)
def test_compiled_loop_gives_the_python_loops_result_bit_for_bit(scenario, controller, kw):
    py = run_scenario(scenario, controller, loop='python', **kw)
    co = run_scenario(scenario, controller, loop='compiled', **kw)
    _assert_same_run(py, co)
    assert py.fault_counts == {'position': 0, 'attitude': 0}
    assert py.sim_counters['commands'] == len(py.t_s)


def test_the_divergence_case_really_diverges_and_the_payload_cases_change_the_mass():
    """The cases above cover what they claim (else a bit-for-bit match would prove less)."""
    r = run_scenario('paper_figure8', 'feso_smc', duration_s=10.0, loop='compiled',
                     rates={'position_rate_hz': 50.0, 'attitude_rate_hz': 100.0})
    assert r.diverged and r.diverged.startswith('t = ') and 'beyond' in r.diverged
    assert len(r.t_s) < 2001
    sc = load_scenario('spray_dryden_hover')
    sched = sc.make_disturbance_schedule()
    masses = {sched.sample(t).mass_override_kg for t in np.arange(10.0, 10.6, 0.005)}
    assert len(masses) > 100
    wind = [tuple(sched.sample(t).wind_ned_m_s) for t in (1.0, 1.005)]
    assert wind[0] != wind[1]


# profiles that exercise each branch of the compiled actuation: a delay line alone (the command
# clipped, no servos), servos without sensors (the controllers read the truth), sensors without
# servos; each against the Python loop
_PROFILES = {
    'delay_only': {'timing': {'command_delay_s': 0.02}},
    'servos_only': {'servos': {'swashplate': {'speed_s_per_60deg': 0.08,
                                              'blade_pitch_per_servo_arm': 0.30,
                                              'bandwidth_hz': 12.0, 'deadband_rad': 0.00047,
                                              'resolution_rad': 0.00047},
                               'tail': {'speed_s_per_60deg': 0.04, 'blade_pitch_per_servo_arm': 0.5,
                                        'bandwidth_hz': 20.0, 'deadband_rad': 0.0,
                                        'resolution_rad': 0.0}}},
    'sensors_no_servos': 'realistic-without-servos',
}


@pytest.mark.parametrize('name', sorted(_PROFILES))
def test_every_layer_branch_matches_the_python_loop(name, tmp_path):
    import yaml
    from heli_sim_pkg.aircraft.profile import load_profile
    spec = _PROFILES[name]
    if spec == 'realistic-without-servos':
        doc = load_profile('realistic').to_dict()
        doc.pop('servos')
        doc['timing'] = {'command_delay_s': 0.015}
    else:
        doc = dict(spec)
    doc.update(name=name, description=name)
    path = tmp_path / f'{name}.yaml'
    path.write_text(yaml.safe_dump(doc))
    py = run_scenario('tuned_figure8', 'feso_smc', duration_s=3.0, profile=str(path), loop='python')
    co = run_scenario('tuned_figure8', 'feso_smc', duration_s=3.0, profile=str(path),
                      loop='compiled')
    _assert_same_run(py, co)
    ideal = run_scenario('tuned_figure8', 'feso_smc', duration_s=3.0)
    assert not np.array_equal(ideal.command, co.command)          # the layer did act


def test_auto_takes_the_compiled_loop_where_it_can_and_python_for_a_recorder():
    assert run_scenario('short_gust_test', 'feso_smc', duration_s=0.5).loop == 'compiled'
    assert run_scenario('realistic_attitude_gust', 'feso_smc', duration_s=0.5).loop == 'compiled'
    seen = []
    rec = run_scenario('short_gust_test', 'feso_smc', duration_s=0.5,
                       recorder=lambda k, *a: seen.append(k))
    assert rec.loop == 'python' and seen == list(range(len(rec.t_s))) and len(seen) > 100
    with pytest.raises(ValueError, match='loop: compiled loop not usable.*recorder'):
        run_scenario('short_gust_test', 'feso_smc', duration_s=0.5, loop='compiled',
                     recorder=lambda *a: None)
    with pytest.raises(ValueError, match=r"loop: must be one of \('auto', 'compiled', "
                                         r"'python'\), got 'fast'"):
        run_scenario('short_gust_test', 'feso_smc', duration_s=0.5, loop='fast')


def test_the_environment_chooses_the_default_loop(monkeypatch):
    monkeypatch.setenv('HELI_INPROCESS_LOOP', 'python')
    assert run_scenario('short_gust_test', 'smc', duration_s=0.2).loop == 'python'
    assert run_scenario('short_gust_test', 'smc', duration_s=0.2, loop='auto').loop == 'compiled'


class _NaNAfter:
    """A trajectory that turns non-finite at ``t_bad`` (a corrupted reference stream)."""

    def __init__(self, inner, t_bad):
        self.inner, self.t_bad = inner, t_bad

    def sample_floats(self, t):
        pos, vel, acc, yaw, yr, ya = self.inner.sample_floats(t)
        if t >= self.t_bad:
            pos = (math.nan, pos[1], pos[2])
        return pos, vel, acc, yaw, yr, ya


def test_a_bad_reference_makes_the_run_fall_back_to_python_with_the_same_result():
    sc = load_scenario('tuned_figure8')
    make = sc.make_trajectory
    object.__setattr__(sc, 'make_trajectory', lambda: _NaNAfter(make(), 1.0))
    auto = run_scenario(sc, 'feso_smc', duration_s=2.0)
    py = run_scenario(sc, 'feso_smc', duration_s=2.0, loop='python')
    assert auto.loop == 'python'
    assert py.fault_counts['position'] == 101    # every position period of 1 s .. 2 s (both ends)
    names = [f.name for f in dataclasses.fields(py) if f.name not in NOT_COMPARED]
    for name in names:
        _assert_bits(getattr(py, name), getattr(auto, name), name)
    with pytest.raises(ValueError, match='compiled loop not usable for this run: the run met a '
                                         'case the compiled loop leaves to Python'):
        run_scenario(sc, 'feso_smc', duration_s=2.0, loop='compiled')


def _inputs(run, N, R, attitude_mode, fill=-1.0):
    """LoopInputs of a run's own plant and loops over N steps of the reference table R, the
    plant alone, records filled with ``fill`` (to see what the loop wrote)."""
    pc, ac, sim = run.pos_loop.core, run.att_loop.core, run.sim
    pl, al = run.pos_loop, run.att_loop
    plant = CL.PlantIn(np.array(sim.plant.state), np.zeros((sim.substeps, 13)),
                       np.array([sim.plant._k]), np.zeros(N, dtype=np.int64), np.zeros((N, 9)),
                       sim.dt_s / sim.substeps, sim.substeps, np.zeros(3),
                       np.array(sim._limits + (sim.reject_limit_rad,)))
    if pc is None or attitude_mode:
        position = CL.unused_position(pl.decimation, pl.dt_s, pl.collective_trim_rad)
    else:
        position = CL.PositionIn(pc._P, pc._S, pc._C, pc._Q, pc._QS, pl.decimation, pl.dt_s,
                                 True, pl.collective_trim_rad)
    attitude = CL.AttitudeIn(ac._P, ac._S, ac._C, ac._A, ac._AS, al.decimation, al.dt_s, True)
    return CL.LoopInputs(N, attitude_mode, R, plant, CL.plant_alone(N), position, attitude,
                         CL.new_records(N, fill=fill))


def test_the_kernel_returns_fallback_at_the_step_of_a_non_finite_reference():
    """closed_loop itself: the step it stops at, and that it records nothing beyond it."""
    from heli_sim_pkg.run.inprocess import _setup
    sc = load_scenario('tuned_figure8')
    run = _setup(sc, 'feso_smc', None, 1.0, None, None, None, None, None)
    N = 50
    R = np.zeros((N, CL.N_REF))
    R[:, 2] = -10.0
    R[7, 0] = math.inf                  # odd step: the position loop (every 2nd) does not read it
    R[12, 4] = math.nan                 # read at step 12
    X = _inputs(run, N, R, False)
    assert run.pos_loop.decimation == 2
    k, status = CL.closed_loop(0, N, X)
    S, C, counters = X.records.S, X.records.C, X.records.counters
    assert (k, status) == (12, CL.FALLBACK)
    assert counters[0] == 12 and np.all(C[12:] == -1.0) and np.all(C[:12] != -1.0)
    assert np.all(np.isfinite(S[:13]))


@pytest.mark.parametrize('column', range(12, 21))
def test_a_non_finite_attitude_reference_falls_back_at_its_step(column):
    """Attitude mode reads the reference's attitude, rate and acceleration (columns 12..20)."""
    from heli_sim_pkg.run.inprocess import _setup
    run = _setup(load_scenario('tuned_attitude_gust'), 'feso_smc', None, 1.0, None, None, None,
                 None, None)
    N = 12
    R = np.zeros((N, CL.N_REF))
    R[6, column] = math.nan
    X = _inputs(run, N, R, True, fill=0.0)
    k, status = CL.closed_loop(0, N, X)
    assert (k, status) == (6, CL.FALLBACK) and X.records.counters[0] == 6


def test_stale_compiled_code_is_dropped_when_a_kernel_source_changes(tmp_path):
    cache = tmp_path / '__pycache__'
    cache.mkdir()
    files = [cache / 'closed_loop._closed_loop-85.py311.nbi',
             cache / 'closed_loop._closed_loop-85.py311.1.nbc']
    other = cache / 'kernel._advance-371.py311.nbi'
    for f in files + [other]:
        f.write_text('x')
    assert CL.fresh_cache(str(cache), 'aaa') == sorted(str(f) for f in files)
    assert not any(f.exists() for f in files) and other.exists()
    assert (cache / 'closed_loop.sources.sha256').read_text() == 'aaa\n'
    files[0].write_text('x')
    assert CL.fresh_cache(str(cache), 'aaa') == [] and files[0].exists()
    assert CL.fresh_cache(str(cache), 'bbb') == [str(files[0])]
    assert len(CL.sources_digest()) == 64


def test_the_compiled_servo_update_is_servobank_update_bit_for_bit():
    """Random demands through both, over lags (tau 0 and > 0), deadbands, resolutions, rate
    limits and travel limits, with repeated and out-of-travel demands (ties at the edges)."""
    from types import SimpleNamespace as NS

    from heli_sim_pkg.aircraft.servos import ServoBank
    rng = np.random.default_rng(7)
    specs = (NS(rate_limit_rad_s=2.0, time_constant_s=0.0, deadband_rad=0.0, resolution_rad=0.0),
             NS(rate_limit_rad_s=5.0, time_constant_s=0.013, deadband_rad=0.001,
                resolution_rad=0.0005),
             None,
             NS(rate_limit_rad_s=0.7, time_constant_s=0.004, deadband_rad=0.0,
                resolution_rad=0.002))
    lo, hi = (-0.1, -0.2, -0.2, -0.3), (0.3, 0.2, 0.2, 0.3)
    bank = ServoBank(specs, lo, hi, (0.05, 0.0, -0.01, 0.1), 0.001)
    SV, SS = np.zeros((4, 7)), np.zeros((3, 4))
    for i, low, h, ideal, db, res, alpha, m in bank._chan:
        SV[i] = (low, h, 1.0 if ideal else 0.0, db, res, alpha, m)
    SS[0], SS[1] = bank._pos, bank._target
    row = np.zeros(13)
    limited = 0
    demand = np.array([0.05, 0.0, -0.01, 0.1])
    held_by_deadband = 0
    for k in range(6000):
        if k < 3000 and k % 37 == 0:
            demand = rng.uniform(-0.5, 0.5, 4)
            if k % 111 == 0:
                demand[:] = (hi[0], lo[1], 0.2, -0.3)        # exactly at the travel limits
        elif k >= 3000:
            # small moves, of the order of the deadband and the resolution: which of them
            # holds the target decides the position
            demand = np.clip(demand + rng.normal(0.0, 0.0006, 4), -0.15, 0.15)
        before = list(bank.targets)
        expected = bank.update(tuple(demand.tolist()))
        assert CL.servo_update(SV, SS, demand, row)
        assert row[:4].tobytes() == np.array(expected).tobytes(), k
        assert SS[1].tolist() == list(bank.targets), k
        assert SS[2].tolist() == [1.0 if b else 0.0 for b in bank.at_rate_limit], k
        limited += sum(bank.at_rate_limit)
        held_by_deadband += (k >= 3000 and bank.targets[1] == before[1]
                             and abs(demand[1] - before[1]) > 0.0005)
    assert limited > 100 and held_by_deadband > 50
    for nan_channel in (2, 1):          # ideal and servoed: ServoBank raises, we say False
        d = np.zeros(4)
        d[nan_channel] = np.nan
        assert not CL.servo_update(SV, SS, d, row)


def test_tables_kept_between_runs_give_a_fresh_runs_bytes_and_no_run_changes_another():
    """The per-step tables (reference, disturbance, mass constants) are kept per scenario
    (inprocess._TABLES): a run that takes them from another run's must give the bytes of a run
    that computes them, and writing into one run's result must not reach the next run."""
    from heli_sim_pkg.run import inprocess
    memo = inprocess._TABLES
    sc = load_scenario('spray_dryden_hover')        # Dryden, steady wind, a payload ramp
    kw = dict(loop='compiled', duration_s=12.0)     # the ramp starts at 10 s
    memo.clear()
    n0 = memo.computes
    a = run_scenario(sc, 'feso_smc', **kw)
    assert memo.computes == n0 + 3                  # reference, disturbance, mass constants
    a.reference_position_ned_m[:] = 1e3             # a caller writing into its result
    a.command[:] = 0.0
    b = run_scenario(sc, 'smc', **kw)
    assert memo.computes == n0 + 3                  # all three taken from run a's
    memo.clear()
    fresh = run_scenario(sc, 'smc', **kw)
    assert memo.computes == n0 + 6
    for f in dataclasses.fields(b):
        if f.name not in NOT_COMPARED + ('cpu_time_s',):
            _assert_bits(getattr(fresh, f.name), getattr(b, f.name), f.name)
    assert len(b.t_s) == 2401 and b.diverged is None
    # another draw: a new disturbance (seed) keeps the reference, computes the other two
    other = run_scenario(dataclasses.replace(sc, seed=sc.seed + 1), 'smc', **kw)
    assert memo.computes == n0 + 8
    assert other.position_ned_m.tobytes() != b.position_ned_m.tobytes()


def test_kept_gain_configs_follow_the_file_content(tmp_path):
    """The runner keeps a gain file's parsed configs per content: an edit (even one of the same
    size within the same mtime tick) is read, and the run flies the new gains."""
    from feso_smc_controller_pkg.loops import gain_file
    src = gain_file('tuned6', 'feso_smc')
    path = tmp_path / 'g.yaml'
    text = open(src, encoding='utf-8').read()
    path.write_text(text)
    st = os.stat(path)
    a = run_scenario('tuned_attitude_gust', 'feso_smc', gains=str(path), duration_s=1.0)
    # the same gains again: the same bytes; one attitude gain changed in a digit: same size
    i = text.index('attitude:')
    j = text.index('.', text.index('[', i)) + 1          # first decimal of a list in attitude
    new = text[:j] + ('1' if text[j] != '1' else '2') + text[j + 1:]
    assert len(new) == len(text) and new != text
    path.write_text(new)
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))   # the same stat as before
    b = run_scenario('tuned_attitude_gust', 'feso_smc', gains=str(path), duration_s=1.0)
    assert b.command.tobytes() != a.command.tobytes()
    path.write_text(text)
    c = run_scenario('tuned_attitude_gust', 'feso_smc', gains=str(path), duration_s=1.0)
    assert c.command.tobytes() == a.command.tobytes()
