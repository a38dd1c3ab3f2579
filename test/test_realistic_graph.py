"""The realistic aircraft over real DDS: sensors, servos, delays and the estimator in the graph.

A short climbing figure-8 on the ``realistic`` profile through ``run_experiment.sh`` (every node
its own process, trajectory mode: the trajectory node, both controllers reading
``/heli/state_estimate``, the disturbance node with a wind event and a payload change) equals the
in-process run of the same scenario sample for sample, on every topic the simulator publishes;
the analysis of that bag reports the same command activity as the in-process run; a bad
profile is refused before any node starts.
"""
import json
import pathlib
import subprocess
import sys

import pytest
import yaml
from rclpy.serialization import deserialize_message, serialize_message

from test_graph_run import RUN, RUN_ID, finish, graph_processes, start_run

WS = pathlib.Path(__file__).resolve().parents[1]


def realistic_scenario(tmp_path, name='realistic_graph', duration_s=1.5, profile='realistic'):
    doc = {
        'name': name, 'description': 'graph test: figure-8 start on the realistic aircraft',
        'duration_s': duration_s, 'mode': 'trajectory',
        'trajectory': {'type': 'figure8_climb'},
        'disturbances': [
            {'type': 'steady_wind', 'start_s': 0.2, 'wind_ned_m_s': [2.0, -1.0, 0.0]},
            {'type': 'payload_step', 'start_s': 0.6, 'mass_kg': 28.0,
             'inertia_kg_m2': [0.49, 0.67, 1.22]},
        ],
        'initial_state': {'position_ned': [0.0, 0.0, -10.0], 'yaw_deg': 0.0},
        'gains': 'tuned6', 'plant': {'profile': profile}, 'seed': 3,
    }
    path = tmp_path / f'{name}.yaml'
    path.write_text(yaml.safe_dump(doc))
    return path


def read_messages(bag_dir):
    from interfaces_pkg.msg import (AttitudeSetpoint, Disturbance, GnssFix, HeliState, RotorCommand,
                                    TrajectoryReference)
    from rosbags.highlevel import AnyReader
    from sensor_msgs.msg import Imu

    from heli_sim_pkg.recording.bag import make_typestore
    types = {'/heli/state': HeliState, '/heli/state_estimate': HeliState, '/heli/imu': Imu,
             '/heli/gnss': GnssFix, '/heli/rotor_cmd': RotorCommand,
             '/heli/attitude_setpoint': AttitudeSetpoint, '/heli/reference': TrajectoryReference,
             '/heli/disturbance': Disturbance}
    out = {t: [] for t in types}
    with AnyReader([pathlib.Path(bag_dir)], default_typestore=make_typestore()) as reader:
        for conn, _t, raw in reader.messages():
            if conn.topic in types:
                out[conn.topic].append(deserialize_message(bytes(raw), types[conn.topic]))
    return out


def test_realistic_figure8_graph_equals_in_process_on_every_sim_topic(ros_env, tmp_path):
    from heli_sim_pkg.run.inprocess_bag import run_to_bag
    scenario = realistic_scenario(tmp_path)
    code, out = finish(start_run(ros_env, scenario, tmp_path / 'g', controller='feso_smc'))
    assert code == 0, out
    assert not graph_processes(tmp_path / 'g')
    graph = read_messages(tmp_path / 'g' / 'bag')
    result = run_to_bag(str(scenario), 'feso_smc', tmp_path / 'ip', run_id=RUN_ID)
    assert result.diverged is None and result.profile == 'realistic'
    local = read_messages(tmp_path / 'ip')
    n = len(result.t_s)
    assert n == 301
    for topic in ('/heli/state', '/heli/state_estimate', '/heli/imu', '/heli/rotor_cmd',
                  '/heli/attitude_setpoint', '/heli/reference', '/heli/disturbance'):
        assert len(graph[topic]) == len(local[topic]) == n, (topic, len(graph[topic]), len(local[topic]))
        for k, (a, b) in enumerate(zip(graph[topic], local[topic])):
            # values compared through one serializer: NaN fields (not estimated) compare equal
            assert serialize_message(a) == serialize_message(b), f'{topic} differs at message {k}'
    # GNSS: 10 Hz with a 50 ms latency: measured at steps 0, 20, ..., delivered 10 steps later
    fixes = graph['/heli/gnss']
    assert fixes == local['/heli/gnss']
    assert [(f.measured_step, f.delivered_step) for f in fixes] == [(k, k + 10) for k in range(0, 291, 20)]
    # the estimate is not the truth on this profile, and the controllers flew on the estimate
    est, truth = graph['/heli/state_estimate'], graph['/heli/state']
    assert sum(e.roll != s.roll for e, s in zip(est, truth)) > n - 5
    assert abs(est[-1].position.x - truth[-1].position.x) < 0.05   # RTK-grade: centimetres
    # the payload change reached the plant through DDS (the estimate does not know the mass)
    assert truth[-1].mass == 28.0 and truth[0].mass == 30.0
    assert all(m.mass != m.mass for m in est)  # NaN: not estimated

    # effort: the analysis of the graph bag reports what the in-process run computed
    res = subprocess.run([sys.executable, str(WS / 'scripts' / 'analyze_bag.py'), str(tmp_path / 'g' / 'bag'),
                          '--out', str(tmp_path / 'an')], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    metrics = json.loads((tmp_path / 'an' / 'metrics.json').read_text())
    got = metrics['command_activity']['run']
    for ch, fields in result.command_activity['run'].items():
        for key, value in fields.items():
            assert got[ch][key] == pytest.approx(value, rel=1e-9, abs=1e-12), (ch, key)
    assert 'estimation_error' in metrics


def test_a_bad_profile_is_refused_before_any_node_starts(ros_env, tmp_path):
    bad = tmp_path / 'profile_bad.yaml'
    ideal = (WS / 'heli_sim_pkg' / 'config' / 'profile_realistic.yaml').read_text()
    bad.write_text(ideal.replace('name: realistic', 'name: bad').replace(
        'noise_density_rad_s_sqrt_hz: 3.3937e-4', 'noise_density_rad_s_sqrt_hz: -3.3937e-4'))
    scenario = realistic_scenario(tmp_path, 'realistic_bad', profile=str(bad))
    proc = subprocess.run(['bash', str(RUN), '--scenario', str(scenario), '--controller', 'smc',
                           '--out', str(tmp_path / 'o'), '--no-analysis'], env=ros_env,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 2, proc.stdout + proc.stderr
    text = proc.stdout + proc.stderr
    assert 'plant.profile' in text and str(bad) in text
    assert 'sensors.imu.gyro.noise_density_rad_s_sqrt_hz' in text, text
    assert 'Traceback' not in text
    assert not (tmp_path / 'o' / 'bag').exists()


@pytest.mark.parametrize('controller,compose', [('smc_bl', False), ('feso_smc_gyro', True)],
                         ids=['smc_bl', 'feso_smc_gyro-composed'])
def test_new_controller_types_fly_in_a_real_graph_as_in_process(ros_env, tmp_path, controller,
                                                                compose):
    """Each controller type beyond the paper's runs through the nodes, equal to the in-process run
    (one in lockstep's default layout, composed, one with --separate: the realistic profile's
    sensor topics and estimate reach the composed controllers as they reach separate ones)."""
    from heli_sim_pkg.run.inprocess import run_scenario
    doc = {
        'name': 'realistic_types', 'description': 'graph test: attitude hold with a pulse, realistic',
        'duration_s': 1.0, 'mode': 'attitude',
        'trajectory': {'type': 'attitude_step', 'target_deg': [2.0, 2.0, 2.0]},
        'disturbances': [{'type': 'pulse', 'start_s': 0.3, 'width_s': 0.3, 'moment_nm': 5.0,
                          'axes': ['x', 'y', 'z']}],
        'gains': 'tuned5', 'plant': {'profile': 'realistic'}, 'seed': 1,
    }
    scenario = tmp_path / 'realistic_types.yaml'
    scenario.write_text(yaml.safe_dump(doc))
    code, out = finish(start_run(ros_env, scenario, tmp_path / 'g', controller=controller,
                                 extra=() if compose else ('--separate',)))
    assert code == 0, out
    assert ('composed: environment' in out) == compose, out
    graph = read_messages(tmp_path / 'g' / 'bag')
    result = run_scenario(str(scenario), controller)
    assert result.diverged is None
    cmds = [(m.inputs.collective, m.inputs.lon_cyclic, m.inputs.lat_cyclic, m.inputs.tail_collective)
            for m in graph['/heli/rotor_cmd']]
    assert len(cmds) == len(result.t_s) == 201
    assert cmds == [tuple(c) for c in result.command], 'the graph commanded otherwise'
    assert [(m.roll, m.pitch, m.yaw) for m in graph['/heli/state']] == [tuple(e) for e in result.euler_rad]


def test_the_engineered_outer_loops_fly_the_realistic_figure8_over_dds_as_in_process(ros_env,
                                                                                    tmp_path):
    """feso_smc_ro (reduced-order observers in every loop, issue 22) with its shipped tracklag8rm
    file (the velocity loop on the measured acceleration, issue 22 F): the graph (every node its
    own process, the controllers on /heli/state_estimate) equals the in-process run on every
    topic the simulator publishes (acceleration_ground included) and on the position loop's
    observer telemetry, whose channels say reduced order (x̂2 = the measured velocity; in the
    velocity loop the estimate's acceleration_ground through the acceleration filter)."""
    from interfaces_pkg.msg import ObserverState
    from rosbags.highlevel import AnyReader

    from heli_sim_pkg.recording.bag import make_typestore
    from heli_sim_pkg.run.inprocess_bag import run_to_bag
    scenario = realistic_scenario(tmp_path, 'realistic_ro')
    doc = yaml.safe_load(scenario.read_text())
    doc['gains'] = 'tracklag8rm'
    scenario.write_text(yaml.safe_dump(doc))
    code, out = finish(start_run(ros_env, scenario, tmp_path / 'g', controller='feso_smc_ro',
                                 extra=('--separate',)))
    assert code == 0, out
    graph = read_messages(tmp_path / 'g' / 'bag')
    result = run_to_bag(str(scenario), 'feso_smc_ro', tmp_path / 'ip', run_id=RUN_ID)
    assert result.diverged is None and result.gains == 'tracklag8rm'
    local = read_messages(tmp_path / 'ip')
    n = len(result.t_s)
    for topic in ('/heli/state', '/heli/state_estimate', '/heli/rotor_cmd',
                  '/heli/attitude_setpoint', '/heli/reference'):
        assert len(graph[topic]) == len(local[topic]) == n, (topic, len(graph[topic]))
        for k, (a, b) in enumerate(zip(graph[topic], local[topic])):
            assert serialize_message(a) == serialize_message(b), f'{topic} differs at message {k}'

    def observer(bag):
        with AnyReader([pathlib.Path(bag)], default_typestore=make_typestore()) as reader:
            return [deserialize_message(bytes(raw), ObserverState)
                    for conn, _t, raw in reader.messages() if conn.topic == '/heli/observer/position']
    def rows(msgs):      # the fields (the CDR padding bytes are not the message's)
        return [(m.state_step, m.fault_count, m.controller_type,
                 [(c.name, c.reference, c.measurement, c.x1_hat, c.x2_hat, c.x3_hat, c.beta1,
                   c.beta2, c.beta3, c.s, c.u) for c in m.channels]) for m in msgs]
    og, ol = observer(tmp_path / 'g' / 'bag'), observer(tmp_path / 'ip')
    assert len(og) == len(ol) == n
    assert rows(og) == rows(ol)
    vx = [c for c in og[-1].channels if c.name == 'vx'][0]
    x = [c for c in og[-1].channels if c.name == 'x'][0]
    assert vx.beta1 == 0.0 and vx.beta3 > 0.0
    # reduced order: x̂2 of the position channel IS the estimate's velocity (last state, a loop step)
    assert x.x2_hat == graph['/heli/state_estimate'][-1].velocity_ground.x
    # measured: x̂2 of vx is the estimate's acceleration_ground.x through the first-order filter
    # of acceleration_filter_s (x̂2_k = x̂2_j + (1 − e^(−T/τ))·(a_k − x̂2_j), T = 0.01 s between
    # the last two loop steps j, k)
    import math

    from feso_smc_controller_pkg.loops import loop_configs
    tau = loop_configs('tracklag8rm', 'feso_smc_ro')[1].acceleration_filter_s
    vxs = [(m.state_step, c.x2_hat) for m in og for c in m.channels if c.name == 'vx']
    (j, xj), (k, xk) = vxs[-3], vxs[-1]
    assert (j, k) == (n - 3, n - 1)
    a_k = graph['/heli/state_estimate'][k].acceleration_ground.x
    assert a_k != 0.0 and math.isclose(xk, xj + (1.0 - math.exp(-0.01 / tau)) * (a_k - xj),
                                       rel_tol=1e-12, abs_tol=1e-12)
    logs = ''.join(p.read_text(errors='replace') for p in (tmp_path / 'g' / 'logs').glob('*.log'))
    assert 'gains_tracklag8rm_feso_smc_ro.yaml' in logs


def test_the_structure_fields_reach_the_controller_nodes(ros_env, tmp_path):
    """observer_order (string), acceleration_filter_s (float), feed_forward (bool),
    input_lag_s (float list) and jerk_feed_forward (bool, issue 22 D) of a gain file become the
    nodes' parameters and act there as in process: feso_smc with a reduced velocity loop on the
    filtered acceleration, its input-lag model and the jerk feed-forward, a full position loop
    without feed-forward,
    through the graph, equals the in-process run command for command and in the position loop's
    telemetry (vx: reduced, β1 = 0, x̂2 = the filtered acceleration; x: full, β1 > 0)."""
    from interfaces_pkg.msg import ObserverState
    from rosbags.highlevel import AnyReader

    from feso_smc_controller_pkg.loops import gain_file
    from heli_sim_pkg.recording.bag import make_typestore
    from heli_sim_pkg.run.inprocess import run_scenario
    doc = yaml.safe_load(open(gain_file('optuna6r', 'feso_smc')))
    pc = doc['position_controller']['ros__parameters']
    pc['position'].update(observer_order='full', feed_forward=False)
    pc['velocity'].update(observer_order='reduced', acceleration_filter_s=0.05)
    plain = tmp_path / 'gains_plain_feso_smc.yaml'
    plain.write_text(yaml.safe_dump(doc))
    pc['velocity'].update(input_lag_s=[0.1, 0.08, 0.0], jerk_feed_forward=True)
    gains = tmp_path / 'gains_mixed_feso_smc.yaml'
    gains.write_text(yaml.safe_dump(doc))
    scenario = realistic_scenario(tmp_path, 'realistic_mixed', duration_s=1.0)
    sdoc = yaml.safe_load(scenario.read_text())
    sdoc['gains'] = str(gains)
    scenario.write_text(yaml.safe_dump(sdoc))
    code, out = finish(start_run(ros_env, scenario, tmp_path / 'g', controller='feso_smc'))
    assert code == 0, out
    graph = read_messages(tmp_path / 'g' / 'bag')
    result = run_scenario(str(scenario), 'feso_smc')
    assert result.diverged is None
    cmds = [(m.inputs.collective, m.inputs.lon_cyclic, m.inputs.lat_cyclic, m.inputs.tail_collective)
            for m in graph['/heli/rotor_cmd']]
    assert len(cmds) == len(result.t_s) == 201
    assert cmds == [tuple(c) for c in result.command], 'the graph commanded otherwise'
    sdoc['gains'] = str(plain)          # the two issue-22-D fields act (in process, same draw)
    scenario.write_text(yaml.safe_dump(sdoc))
    assert run_scenario(str(scenario), 'feso_smc').command.tolist() != result.command.tolist()
    with AnyReader([tmp_path / 'g' / 'bag'], default_typestore=make_typestore()) as reader:
        obs = [deserialize_message(bytes(raw), ObserverState)
               for conn, _t, raw in reader.messages() if conn.topic == '/heli/observer/position']
    ch = {c.name: c for c in obs[-1].channels}
    assert ch['vx'].beta1 == 0.0 and ch['x'].beta1 > 0.0
    assert ch['vx'].x2_hat == result.telemetry['vx'][-1, 3]
    assert ch['x'].x3_hat == result.telemetry['x'][-1, 4]
    assert ch['vz'].u == result.telemetry['vz'][-1, 9]
    # the filter acted: x̂2 of vx is not the raw difference of the estimate's velocity
    est = graph['/heli/state_estimate']
    raw = (est[-1].velocity_ground.x - est[-3].velocity_ground.x) / 0.01
    assert abs(ch['vx'].x2_hat - raw) > 1e-6


def test_the_attitude_input_lag_reaches_the_attitude_node(ros_env, tmp_path):
    """attitude.input_lag_s (a float list, seventh session) of a shipped file (wind12ru's
    feso_smc_ro) becomes the attitude node's parameter and acts there as in process: the graph
    commands what the in-process run commands, and the same file without the field flies
    otherwise (in process, same draw)."""
    from feso_smc_controller_pkg.loops import gain_file
    from heli_sim_pkg.run.inprocess import run_scenario
    doc = yaml.safe_load(open(gain_file('wind12ru', 'feso_smc_ro')))
    assert doc['attitude_controller']['ros__parameters']['attitude']['input_lag_s'][0] > 0.0
    scenario = realistic_scenario(tmp_path, 'realistic_ulag', duration_s=1.0)
    sdoc = yaml.safe_load(scenario.read_text())
    sdoc['gains'] = 'wind12ru'
    scenario.write_text(yaml.safe_dump(sdoc))
    code, out = finish(start_run(ros_env, scenario, tmp_path / 'g', controller='feso_smc_ro'))
    assert code == 0, out
    graph = read_messages(tmp_path / 'g' / 'bag')
    result = run_scenario(str(scenario), 'feso_smc_ro')
    assert result.diverged is None and result.gains == 'wind12ru'
    cmds = [(m.inputs.collective, m.inputs.lon_cyclic, m.inputs.lat_cyclic, m.inputs.tail_collective)
            for m in graph['/heli/rotor_cmd']]
    assert len(cmds) == len(result.t_s) == 201
    assert cmds == [tuple(c) for c in result.command], 'the graph commanded otherwise'
    doc['attitude_controller']['ros__parameters']['attitude'].pop('input_lag_s')
    plain = tmp_path / 'gains_nolag_feso_smc_ro.yaml'
    plain.write_text(yaml.safe_dump(doc))
    sdoc['gains'] = str(plain)
    scenario.write_text(yaml.safe_dump(sdoc))
    assert run_scenario(str(scenario), 'feso_smc_ro').command.tolist() != result.command.tolist()
