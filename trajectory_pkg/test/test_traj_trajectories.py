"""Tests of trajectory_pkg.trajectories: analytic derivatives, shapes, ramp-in, factory."""

import math

import numpy as np
import pytest

from trajectory_pkg.trajectories import (AttitudeStep, Figure8Climb, Helix, HoverHold, StepSequence,
                                         TrajectorySpecError, Waypoints, make_trajectory,
                                         normalize_trajectory_spec, wrap_angle_rad)

H = 1e-5  # central-difference step (s)


def _fd_check(traj, times, pos_tol=1e-5, yaw_tol=1e-5):
    """Velocity and acceleration match central differences of position and velocity."""
    for t in times:
        s0, sp, sm = traj.sample(t), traj.sample(t + H), traj.sample(t - H)
        np.testing.assert_allclose(s0.velocity_ned, (sp.position_ned - sm.position_ned) / (2 * H),
                                   atol=pos_tol, rtol=1e-6, err_msg=f't={t}')
        np.testing.assert_allclose(s0.accel_ned, (sp.velocity_ned - sm.velocity_ned) / (2 * H),
                                   atol=pos_tol, rtol=1e-6, err_msg=f't={t}')
        dyaw = wrap_angle_rad(sp.yaw_rad - sm.yaw_rad) / (2 * H)
        assert s0.yaw_rate_rad_s == pytest.approx(dyaw, abs=yaw_tol), f't={t}'
        ddyaw = (sp.yaw_rate_rad_s - sm.yaw_rate_rad_s) / (2 * H)
        assert s0.yaw_acc_rad_s2 == pytest.approx(ddyaw, abs=yaw_tol * 10), f't={t}'


def test_figure8_derivatives_match_finite_differences_fixed_and_path_yaw():
    times = np.linspace(0.3, 59.7, 47)  # avoids the ramp end exactly (jerk jumps there)
    _fd_check(Figure8Climb(), times)
    _fd_check(Figure8Climb(yaw_mode='path', yaw_rad=0.2), times)


def test_helix_derivatives_shape_speed_and_ramp_in():
    times = np.linspace(0.3, 39.7, 31)
    _fd_check(Helix(radius_m=8.0, period_s=16.0, climb_rate_m_s=0.8, vertical_amplitude_m=2.0), times)
    _fd_check(Helix(direction='left', climb_rate_m_s=-0.5), times)
    h = Helix(radius_m=10.0, period_s=20.0, climb_rate_m_s=1.0, start_ned=(1.0, 2.0, -10.0),
              ramp_s=4.0)
    s0 = h.sample(0.0)
    np.testing.assert_allclose(s0.position_ned, [1, 2, -10])
    np.testing.assert_allclose(s0.velocity_ned, 0.0, atol=1e-12)
    w = 2 * math.pi / 20.0
    for t in np.linspace(5.0, 40.0, 15):    # after the ramp: on the circle, speed R w, climb 1 m/s
        s = h.sample(t)
        assert math.hypot(s.position_ned[0] - 1.0, s.position_ned[1] - 12.0) == pytest.approx(10.0)
        assert math.hypot(*s.velocity_ned[:2]) == pytest.approx(10.0 * w)
        assert math.hypot(*s.accel_ned[:2]) == pytest.approx(10.0 * w * w)
        assert s.velocity_ned[2] == pytest.approx(-1.0)
        assert s.position_ned[2] == pytest.approx(-10.0 - 1.0 * (t - 2.0))
    # left turn: centre on the left; the vertical wave adds +-A_z w to the climb rate
    left = Helix(direction='left', vertical_amplitude_m=3.0, ramp_s=0.0, period_s=20.0)
    assert left.sample(5.0).position_ned[1] == pytest.approx(-10.0)
    assert left.sample(0.0 + 1e-9).velocity_ned[2] == pytest.approx(-3.0 * w, rel=1e-6)


def test_figure8_shape_extent_crossing_and_climb_rate():
    f8 = Figure8Climb(size_x_m=40.0, size_y_m=20.0, period_s=40.0, climb_rate_m_s=0.3,
                      start_ned=(1.0, 2.0, -10.0), ramp_s=5.0)
    ts = np.arange(0.0, 5.0 + 40.0 + 0.001, 0.01)  # ramp plus more than one full loop
    p = np.array([f8.sample(t).position_ned for t in ts])
    assert p[:, 0].max() - p[:, 0].min() == pytest.approx(40.0, abs=1e-3)
    assert p[:, 1].max() - p[:, 1].min() == pytest.approx(20.0, abs=1e-3)
    # crossing: the path returns to the start point (x0, y0) every half period of phi
    tau_half = 20.0  # phi = pi
    t_cross = tau_half + 2.5  # tau = t - ramp/2 after the ramp
    s = f8.sample(t_cross)
    np.testing.assert_allclose(s.position_ned[:2], [1.0, 2.0], atol=1e-9)
    # the two branches cross there with different directions (a real crossing, not a touch)
    v_a, v_b = f8.sample(2.5 + 40.0).velocity_ned[:2], s.velocity_ned[:2]
    assert abs(v_a[0] * v_b[1] - v_a[1] * v_b[0]) > 1.0
    # climb: after the ramp z decreases at exactly climb_rate (NED, climb = negative z rate)
    for t in (6.0, 30.0, 55.0):
        assert f8.sample(t).velocity_ned[2] == pytest.approx(-0.3, abs=1e-12)
    assert f8.sample(25.0).position_ned[2] - f8.sample(15.0).position_ned[2] == pytest.approx(-3.0)
    # speed limit of the defaults (spraying, moderate speed)
    speeds = [np.linalg.norm(f8.sample(t).velocity_ned) for t in ts]
    assert max(speeds) == pytest.approx(f8.max_speed_m_s(), rel=1e-3)
    assert max(speeds) < 8.0


def test_figure8_ramp_in_starts_at_hover_and_is_continuous():
    f8 = Figure8Climb(yaw_mode='path')
    s0 = f8.sample(0.0)
    np.testing.assert_allclose(s0.position_ned, [0.0, 0.0, -10.0])
    np.testing.assert_allclose(s0.velocity_ned, 0.0, atol=1e-15)
    np.testing.assert_allclose(s0.accel_ned, 0.0, atol=1e-15)
    assert s0.yaw_rate_rad_s == 0.0 and s0.yaw_acc_rad_s2 == 0.0
    for t_edge in (0.0, f8.ramp_s):
        a, b = f8.sample(t_edge - 1e-9), f8.sample(t_edge + 1e-9)
        np.testing.assert_allclose(a.position_ned, b.position_ned, atol=1e-7)
        np.testing.assert_allclose(a.velocity_ned, b.velocity_ned, atol=1e-7)
        np.testing.assert_allclose(a.accel_ned, b.accel_ned, atol=1e-7)
    # before t = 0: hold the start
    np.testing.assert_allclose(f8.sample(-3.0).position_ned, s0.position_ned)


def test_hover_hold_is_constant():
    h = HoverHold([1.0, 2.0, -5.0], 0.5)
    s = h.sample(12.3)
    np.testing.assert_allclose(s.position_ned, [1.0, 2.0, -5.0])
    assert np.all(s.velocity_ned == 0) and np.all(s.accel_ned == 0) and s.yaw_rad == 0.5


def test_step_sequence_hard_steps_are_half_open_with_zero_derivatives():
    st = StepSequence([0, 0, -10], 0.0, [(2.0, [5, 0, -10], None), (4.0, None, 1.0)])
    assert st.sample(1.999999).position_ned[0] == 0.0
    assert st.sample(2.0).position_ned[0] == 5.0
    assert st.sample(3.9999).yaw_rad == 0.0 and st.sample(4.0).yaw_rad == 1.0
    assert st.sample(4.0).position_ned[0] == 5.0  # None keeps the previous position
    assert np.all(st.sample(2.0).velocity_ned == 0)


def test_step_sequence_smoothed_derivatives_and_endpoints():
    st = StepSequence([0, 0, -10], 0.0, [(2.0, [5, -3, -12], 0.8)], smoothing_s=1.5)
    _fd_check(st, np.linspace(2.05, 3.45, 15))
    np.testing.assert_allclose(st.sample(3.5).position_ned, [5, -3, -12])
    np.testing.assert_allclose(st.sample(2.0).position_ned, [0, 0, -10])
    with pytest.raises(ValueError, match='steps\\[1\\].t_s'):
        StepSequence([0, 0, -10], 0.0, [(2.0, [1, 0, 0], None), (3.0, [2, 0, 0], None)], 1.5)


def test_waypoints_min_jerk_derivatives_rest_at_waypoints():
    wp = Waypoints([(0.0, [0, 0, -10], 0.0), (4.0, [10, 5, -15], 1.0), (9.0, [0, 20, -15], -2.0)])
    _fd_check(wp, np.linspace(0.1, 8.9, 31))
    for t in (0.0, 4.0, 9.0):
        s = wp.sample(t)
        np.testing.assert_allclose(s.velocity_ned, 0.0, atol=1e-12)
        np.testing.assert_allclose(s.accel_ned, 0.0, atol=1e-12)
    np.testing.assert_allclose(wp.sample(4.0).position_ned, [10, 5, -15])
    np.testing.assert_allclose(wp.sample(100.0).position_ned, [0, 20, -15])
    with pytest.raises(ValueError, match='waypoints\\[1\\].t_s'):
        Waypoints([(1.0, [0, 0, 0], 0.0), (1.0, [1, 0, 0], 0.0)])


def test_attitude_step_paper_default_and_smooth_transition():
    a = AttitudeStep([math.radians(5)] * 3)
    s = a.sample_attitude(0.0)
    assert s.roll_rad == pytest.approx(math.radians(5)) and s.yaw_rad == pytest.approx(math.radians(5))
    assert a.sample_attitude(-0.001).pitch_rad == 0.0
    b = AttitudeStep([0.1, -0.2, 0.3], step_time_s=1.0, transition_s=0.5)
    for t in np.linspace(1.02, 1.48, 12):
        s0, sp, sm = b.sample_attitude(t), b.sample_attitude(t + H), b.sample_attitude(t - H)
        ang = lambda x: np.array([x.roll_rad, x.pitch_rad, x.yaw_rad])  # noqa: E731
        np.testing.assert_allclose(s0.rates_rad_s, (ang(sp) - ang(sm)) / (2 * H), atol=1e-6)
        np.testing.assert_allclose(s0.accels_rad_s2, (sp.rates_rad_s - sm.rates_rad_s) / (2 * H),
                                   atol=1e-4)
    assert b.sample_attitude(1.5).pitch_rad == pytest.approx(-0.2)


def test_make_trajectory_builds_every_type_and_fills_defaults():
    f8 = make_trajectory({'type': 'figure8_climb'}, initial_position_ned=[3, 4, -20])
    np.testing.assert_allclose(f8.sample(0.0).position_ned, [3, 4, -20])
    assert isinstance(make_trajectory({'type': 'hover_hold'}), HoverHold)
    att = make_trajectory({'type': 'attitude_step'})
    assert att.sample_attitude(0.0).roll_rad == pytest.approx(math.radians(5))
    wp = make_trajectory({'type': 'waypoints', 'waypoints': [{'t_s': 0, 'position_ned': [0, 0, -5]},
                                                             {'t_s': 3, 'position_ned': [1, 0, -5],
                                                              'yaw_deg': 90}]})
    assert wp.sample(3.0).yaw_rad == pytest.approx(math.pi / 2)
    st = make_trajectory({'type': 'step_sequence', 'steps': [{'t_s': 1.0, 'yaw_deg': 10}]})
    assert st.sample(1.0).yaw_rad == pytest.approx(math.radians(10))
    hx = make_trajectory({'type': 'helix', 'radius_m': 5, 'direction': 'left'},
                         initial_position_ned=[0, 0, -7])
    assert isinstance(hx, Helix) and hx.radius_m == 5.0
    np.testing.assert_allclose(hx.sample(0.0).position_ned, [0, 0, -7])
    full = normalize_trajectory_spec({'type': 'figure8_climb', 'period_s': 30})
    assert full['period_s'] == 30.0 and full['size_x_m'] == 40.0 and full['yaw_mode'] == 'fixed'


@pytest.mark.parametrize('spec, field', [
    ({'type': 'spiral'}, 'type'),
    ({}, 'type'),
    ({'type': 'figure8_climb', 'period_s': -1}, 'period_s'),
    ({'type': 'figure8_climb', 'ramp_s': -0.5}, 'ramp_s'),
    ({'type': 'figure8_climb', 'size_x': 10}, 'size_x'),
    ({'type': 'figure8_climb', 'period_s': '40 s'}, 'period_s'),
    ({'type': 'figure8_climb', 'yaw_mode': 'spin'}, 'yaw_mode'),
    ({'type': 'hover_hold', 'position_ned': [1, 2]}, 'position_ned'),
    ({'type': 'helix', 'radius_m': 0}, 'radius_m'),
    ({'type': 'helix', 'direction': 'up'}, 'direction'),
    ({'type': 'helix', 'vertical_amplitude_m': -1}, 'vertical_amplitude_m'),
    ({'type': 'step_sequence'}, 'steps'),
    ({'type': 'step_sequence', 'steps': [{'t_s': 1, 'yaw_rad': 1}]}, 'steps[0].yaw_rad'),
    ({'type': 'waypoints', 'waypoints': [{'t_s': 0}]}, 'waypoints[0].position_ned'),
    ({'type': 'attitude_step', 'transition_s': -1}, 'transition_s'),
])
def test_make_trajectory_errors_name_the_field(spec, field):
    with pytest.raises(TrajectorySpecError) as info:
        make_trajectory(spec)
    assert info.value.field == field
    assert field in str(info.value)


def test_reference_rows_are_reference_at_flattened_bit_for_bit():
    import numpy as np
    from trajectory_pkg.reference import ROW_FIELDS, reference_at, reference_rows
    from trajectory_pkg.trajectories import make_trajectory
    keys = ('position_ned', 'velocity_ned', 'accel_ned', 'yaw_rad', 'yaw_rate_rad_s',
            'yaw_acc_rad_s2', 'attitude_rad', 'attitude_rate_rad_s', 'attitude_acc_rad_s2')
    t = np.arange(0, 4001, 7, dtype=np.int64) * 5_000_000 * 1e-9
    for spec, mode in (({'type': 'figure8_climb', 'size_x_m': 40.0, 'size_y_m': 20.0,
                         'period_s': 40.0, 'climb_rate_m_s': 0.3, 'ramp_s': 5.0,
                         'yaw_mode': 'path'}, False),
                       ({'type': 'attitude_step', 'target_deg': [5.0, -5.0, 30.0]}, True),
                       ({'type': 'hover_hold'}, False)):
        traj = make_trajectory(spec, (0.0, 0.0, -10.0), 0.0)
        rows, modes = reference_rows(traj, t)
        assert rows.shape == (len(t), len(ROW_FIELDS)) and np.all(modes == mode)
        for k, tk in enumerate(t):
            ref = reference_at(traj, float(tk))
            flat = []
            for key in keys:
                v = ref[key]
                flat.extend(v if isinstance(v, tuple) else (v,))
            assert rows[k].tobytes() == np.array(flat).tobytes(), (spec['type'], tk)
            assert ref['attitude_mode'] is mode
