"""The ground (issue 26 item 0): contact from the skid height, a crash ends the run as ``crashed``
with its time, impact speed and attitude, in the simulator, the in-process runner (both loops),
the bag written in process, the campaign table and its report; the scenario's ``ground`` section
and a start below the ground are refused naming the field.
"""

import math

import pytest
import yaml

from heli_sim_pkg.campaign import read_table, run_campaign, spec_from_dict, write_report
from heli_sim_pkg.run.inprocess import run_scenario
from heli_sim_pkg.plant import load_params
from heli_sim_pkg.plant.ground import crash_reason, ground_contact, skid_clearance_m
from heli_sim_pkg.world.scenario import ScenarioError, load_scenario, scenario_from_dict
from heli_sim_pkg.sim.simulator import SimulationCrashed, SimulationDiverged, Simulator

DESCENT = {
    'name': 'ground_descent',
    'description': 'descends from 1.5 m onto a reference 1 m below the ground: ends as crashed',
    'duration_s': 3.0, 'mode': 'trajectory',
    'trajectory': {'type': 'hover_hold', 'position_ned': [0.0, 0.0, 1.0]},
    'initial_state': {'position_ned': [0.0, 0.0, -1.5]},
    'gains': 'tuned6',
}


@pytest.fixture
def descent_file(tmp_path):
    p = tmp_path / 'ground_descent.yaml'
    p.write_text(yaml.safe_dump(DESCENT))
    return p


def test_clearance_and_contact_record():
    state = [1.0, 2.0, -0.5, 0, 0, 0, math.radians(10), math.radians(-5), 0, 0, 0, 0, 0, 0]
    c = skid_clearance_m(state, 0.0, 0.4)
    assert c == pytest.approx(0.5 - 0.4 * math.cos(math.radians(10)) * math.cos(math.radians(5)))
    assert ground_contact(state, (0, 0, 1.0), 2.0, 0.0, 0.4) is None
    assert skid_clearance_m(state, 0.2, 0.4) < 0                  # ground raised by 0.2 m
    rec = ground_contact(state, (3.0, 0.0, 4.0), 2.5, 0.2, 0.4)
    assert rec['t_s'] == 2.5 and rec['impact_speed_m_s'] == pytest.approx(5.0)
    assert rec['descent_rate_m_s'] == 4.0
    assert rec['roll_deg'] == pytest.approx(10.0) and rec['pitch_deg'] == pytest.approx(-5.0)
    assert rec['clearance_m'] < 0 and 'crashed: ground contact at t = 2.500 s' in crash_reason(rec)


def test_simulator_free_fall_onto_the_ground_is_a_crash_at_the_expected_time():
    params = load_params()
    sim = Simulator(params, 200.0, 1000.0, position_ned=(0.0, 0.0, -2.0), ground_height_m=0.0)
    sim.apply_command((params.collective_min_rad, 0.0, sim.trim_inputs[2], sim.trim_inputs[3]))
    with pytest.raises(SimulationCrashed) as ei:
        for _ in range(400):
            sim.advance()
    crash = ei.value.crash
    assert isinstance(ei.value, SimulationDiverged)           # every divergence handler stops it
    assert 'simulation crashed at step' in str(ei.value)
    # 1.6 m of fall (2 m minus the 0.4 m skids); the minimum collective (-0.1 rad) pushes down,
    # so sooner than a free fall's sqrt(2 h / g) = 0.57 s, but not instantly
    assert 0.3 < crash['t_s'] < math.sqrt(2 * 1.6 / 9.81)
    assert crash['descent_rate_m_s'] > 3.0 and crash['impact_speed_m_s'] >= crash['descent_rate_m_s']
    assert crash['clearance_m'] <= 0.0 and crash['t_s'] == ei.value.step * 0.005
    # the simulator kept the last state above the ground
    assert skid_clearance_m(sim.plant.state, 0.0, params.skid_height_m) > 0.0
    # no ground: the same fall goes on
    sim2 = Simulator(params, 200.0, 1000.0, position_ned=(0.0, 0.0, -2.0))
    sim2.apply_command((params.collective_min_rad, 0.0, sim2.trim_inputs[2], sim2.trim_inputs[3]))
    for _ in range(ei.value.step + 5):
        sim2.advance()


def test_simulator_refuses_a_start_below_the_ground():
    with pytest.raises(ValueError, match='below the ground'):
        Simulator(load_params(), position_ned=(0.0, 0.0, -0.3), ground_height_m=0.0)
    with pytest.raises(ValueError, match='below the ground'):
        Simulator(load_params(), position_ned=(0.0, 0.0, -10.0), ground_height_m=9.8)


@pytest.mark.parametrize('change, field, reason', [
    ({'ground': {'height_m': 'low'}}, 'ground.height_m', ''),
    ({'ground': {'enabled': 'yes'}}, 'ground.enabled', 'true or false'),
    ({'ground': {'height': 0.0}}, 'ground.height', ''),
    ({'initial_state': {'position_ned': [0.0, 0.0, -0.2]}}, 'initial_state.position_ned',
     'below the ground'),
    ({'ground': {'height_m': 2.0}}, 'initial_state.position_ned', 'below the ground'),
    ({'plant': {'aircraft': 'no_such_heli'}}, 'plant.aircraft', 'unknown aircraft'),
])
def test_scenario_ground_and_aircraft_errors_name_the_field(change, field, reason):
    with pytest.raises(ScenarioError) as ei:
        scenario_from_dict(dict(DESCENT, **change), 'bad')
    assert ei.value.field == field and reason in ei.value.reason


def test_scenario_ground_defaults_disable_and_aircraft_by_name():
    sc = load_scenario('short_gust_test')
    assert (sc.ground.height_m, sc.ground.enabled) == (0.0, True)
    assert sc.to_dict()['ground'] == {'height_m': 0.0, 'enabled': True}
    off = scenario_from_dict(dict(DESCENT, ground={'enabled': False},
                                  initial_state={'position_ned': [0.0, 0.0, 5.0]}), 'off')
    assert off.ground.height_or_none is None
    ap = scenario_from_dict(dict(DESCENT, plant={'aircraft': 'ardupilot_sitl_heli'}), 'ap')
    assert ap.plant.aircraft.endswith('config/ardupilot_sitl_heli.yaml')


def test_descent_crashes_in_process_the_same_in_both_loops(descent_file, tmp_path):
    auto = run_scenario(str(descent_file), 'feso_smc')
    py = run_scenario(str(descent_file), 'feso_smc', loop='python')
    assert auto.crashed is not None and auto.diverged is None
    c = auto.crashed
    assert 0.5 < c['t_s'] < 2.0 and c['impact_speed_m_s'] > 0.5 and c['descent_rate_m_s'] > 0.5
    assert abs(c['roll_deg']) < 20 and abs(c['pitch_deg']) < 20
    # the arrays stop at the last step above the ground: the contact is the next step
    assert auto.t_s[-1] == pytest.approx(c['t_s'] - 0.005)
    assert py.crashed == auto.crashed and (py.position_ned_m == auto.position_ned_m).all()
    # with the ground off the same run flies on to its end
    off = dict(DESCENT, ground={'enabled': False})
    res = run_scenario(scenario_from_dict(off, 'off'), 'feso_smc', duration_s=1.5)
    assert res.crashed is None and res.t_s[-1] == pytest.approx(1.5)


def test_crash_in_an_inprocess_bag(descent_file, tmp_path):
    from heli_sim_pkg.analysis import compute_metrics, load_run
    from heli_sim_pkg.run.inprocess_bag import run_to_bag
    res = run_to_bag(str(descent_file), 'smc', tmp_path / 'bag')
    run = load_run(tmp_path / 'bag')
    assert run.sim_status['crashed'] == res.crashed          # JSON keeps floats exactly
    assert not run.sim_status['finished'] and 'crashed' in run.sim_status['error']
    assert compute_metrics(run)['crashed']['t_s'] == res.crashed['t_s']


def test_a_crash_is_a_failure_in_the_campaign_table_and_report(descent_file, tmp_path):
    spec = {
        'name': 'ground_test', 'description': 'test: crash rows', 'seed': 3, 'replicates': 1,
        'duration_s': 2.0, 'controllers': ['smc', 'feso_smc'], 'gains': ['scenario'],
        'profiles': ['ideal'], 'worst_runs': 1,
        'scenarios': [{'scenario': str(descent_file), 'family': 'ground'}],
        'randomize': [{'name': 'start_x', 'target': 'initial_state.position_ned[0]',
                       'distribution': 'uniform', 'low': 0.0, 'high': 0.1}],
    }
    sp = spec_from_dict(spec, 'ground_test', base_dir=tmp_path)
    run_campaign(sp, tmp_path / 'out', scheduler='serial', progress=False)
    rows = read_table(tmp_path / 'out').to_pylist()
    assert [r['status'] for r in rows] == ['crashed', 'crashed']
    for r in rows:
        assert r['crashed'] and not r['diverged'] and 0.5 < r['crash_time_s'] < 2.0
        assert r['impact_speed_m_s'] > 0.5 and math.isfinite(r['crash_roll_deg'])
    text = write_report(tmp_path / 'out').read_text()
    assert '| diverged | crashed |' in text and '1 (100 %)' in text and 'crashed: t = ' in text
