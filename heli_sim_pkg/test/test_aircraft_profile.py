"""Aircraft profiles (heli_sim_pkg.aircraft.profile): the shipped profiles load, round-trip, and
every bad input is refused naming file, field and reason. Pure Python, no ROS."""

import copy
import json
import math

import pytest
import yaml

from heli_sim_pkg.aircraft.profile import (MAX_PROFILE_BYTES, Profile, ProfileError, ServoSpec,
                                           list_profiles, load_profile, profile_dirs,
                                           profile_from_dict)


# --------------------------------------------------------------------------------------
# the shipped profiles
# --------------------------------------------------------------------------------------

def test_ideal_profile_is_todays_aircraft():
    p = load_profile('ideal')
    assert isinstance(p, Profile) and p.name == 'ideal'
    assert p.flapping_time_constant_s is None          # the aircraft file's 0.005 s
    assert p.command_delay_s == 0.0
    assert p.servos is None and p.ideal_actuation
    assert p.ideal_sensing and p.imu is None and p.gnss is None and p.altimeter is None
    assert p.estimator is None
    assert [p.servo_for_channel(i) for i in range(4)] == [None] * 4
    assert p.source_path.endswith('config/profile_ideal.yaml')


def test_realistic_profile_numbers_and_derived_servo_figures():
    p = load_profile('realistic')
    assert p.flapping_time_constant_s == 0.05
    assert p.command_delay_s == 0.005
    sw, tail = p.servos['swashplate'], p.servos['tail']
    # rate = (pi/3) / speed * linkage; tau = 1 / (2 pi bandwidth)
    assert sw.rate_limit_rad_s == pytest.approx(math.pi / 3 / 0.08 * 0.30)   # 3.93 rad/s
    assert sw.time_constant_s == pytest.approx(1 / (2 * math.pi * 12.0))    # 13.3 ms
    assert tail.rate_limit_rad_s == pytest.approx(math.pi / 3 / 0.04 * 0.50)  # 13.1 rad/s
    assert tail.speed_s_per_60deg < sw.speed_s_per_60deg
    assert [p.servo_for_channel(i) for i in range(4)] == [sw, sw, sw, tail]
    assert not p.ideal_sensing and not p.ideal_actuation
    assert p.imu.rate_hz == 200.0
    assert p.imu.gyro.noise_density == pytest.approx(2 * 35 / 3600 * math.pi / 180, rel=1e-4)
    assert p.imu.accel.turn_on_bias_sigma == pytest.approx(3e-3 * 9.80665, rel=1e-3)  # calibrated 3 mg
    assert (p.gnss.rate_hz, p.gnss.latency_s, p.gnss.horizontal_sigma_m) == (10.0, 0.05, 0.01)
    assert p.gnss.heading_sigma_rad == pytest.approx(math.radians(0.3), rel=1e-3)
    assert (p.altimeter.rate_hz, p.altimeter.latency_s, p.altimeter.sigma_m) == (50.0, 0.02, 0.05)
    assert p.estimator is not None
    with pytest.raises(ValueError, match='channel'):
        p.servo_for_channel(4)


@pytest.mark.parametrize('name', ['ideal', 'realistic'])
def test_to_dict_round_trips_through_the_loader_and_is_json(name):
    p = load_profile(name)
    d = p.to_dict()
    assert json.loads(json.dumps(d)) == d
    assert profile_from_dict(d, p.source_path) == p
    assert profile_from_dict(json.loads(json.dumps(d)), p.source_path) == p
    derived = p.to_dict(derived=True)
    assert derived['source_path'] == p.source_path
    json.dumps(derived)


def test_list_profiles_names_both_shipped_profiles():
    names = dict(list_profiles())
    assert {'ideal', 'realistic'} <= set(names)
    assert not any(v.startswith('INVALID') for v in names.values())
    assert profile_dirs()[0].name == 'config'


def test_unknown_name_lists_the_named_profiles():
    with pytest.raises(ProfileError, match='no profile named .*ideal, realistic'):
        load_profile('realstic')


def test_a_user_profile_from_a_path_works(tmp_path):
    raw = load_profile('realistic').to_dict()
    raw['name'] = 'my_heli'
    raw['servos']['tail'] = None                      # an ideal tail, real swashplate
    raw['sensors'].pop('altimeter')
    path = tmp_path / 'my_heli.yaml'
    path.write_text(yaml.safe_dump(raw))
    p = load_profile(str(path))
    assert p.name == 'my_heli' and p.source_path == str(path)
    assert p.servo_for_channel(3) is None and p.servo_for_channel(0) is not None
    assert p.altimeter is None and p.gnss is not None
    assert load_profile(path) == p                    # a Path works too


def test_servo_spec_from_datasheet():
    s = ServoSpec.from_datasheet(0.1, 0.5, 10.0, 0.001, 0.0)
    assert s.rate_limit_rad_s == pytest.approx(math.pi / 3 / 0.1 * 0.5)
    assert s.time_constant_s == pytest.approx(1 / (20 * math.pi))
    assert s.to_dict() == {'speed_s_per_60deg': 0.1, 'blade_pitch_per_servo_arm': 0.5,
                           'bandwidth_hz': 10.0, 'deadband_rad': 0.001, 'resolution_rad': 0.0}


# --------------------------------------------------------------------------------------
# bad input: file + field + reason
# --------------------------------------------------------------------------------------

def _base():
    return copy.deepcopy(load_profile('realistic').to_dict())


def _set(path, value):
    def edit(d):
        keys = path.split('.')
        node = d
        for k in keys[:-1]:
            node = node[k]
        node[keys[-1]] = value
        return d
    return edit


def _rename(path, new):
    def edit(d):
        keys = path.split('.')
        node = d
        for k in keys[:-1]:
            node = node[k]
        node[new] = node.pop(keys[-1])
        return d
    return edit


def _drop(path):
    def edit(d):
        keys = path.split('.')
        node = d
        for k in keys[:-1]:
            node = node[k]
        del node[keys[-1]]
        return d
    return edit


BAD = [
    # id, edit, field, reason (regex)
    ('unknown-section', _rename('sensors', 'sensor'), 'sensor', "did you mean 'sensors'"),
    ('unknown-sensor', _set('sensors.lidar', {'rate_hz': 10.0}), 'sensors.lidar',
     'unknown field'),
    ('latency-ms', _rename('sensors.gnss.latency_s', 'latency_ms'), 'sensors.gnss.latency_ms',
     r"wrong or missing unit; the field is 'latency_s' \(s\)"),
    ('speed-per-deg', _rename('servos.swashplate.speed_s_per_60deg', 'speed_s_per_deg'),
     'servos.swashplate.speed_s_per_deg', r"the field is 'speed_s_per_60deg' \(s per 60 deg"),
    ('deadband-deg', _rename('servos.tail.deadband_rad', 'deadband_deg'),
     'servos.tail.deadband_deg', "the field is 'deadband_rad'"),
    ('flap-ms', _rename('rotor.flapping_time_constant_s', 'flapping_time_constant_ms'),
     'rotor.flapping_time_constant_ms', "the field is 'flapping_time_constant_s'"),
    ('gyro-deg', _rename('sensors.imu.gyro.noise_density_rad_s_sqrt_hz',
                         'noise_density_deg_s_sqrt_hz'),
     'sensors.imu.gyro.noise_density_deg_s_sqrt_hz', "the field is 'noise_density_rad_s_sqrt_hz'"),
    ('unit-missing', _rename('sensors.altimeter.sigma_m', 'sigma'), 'sensors.altimeter.sigma',
     "the field is 'sigma_m'"),
    ('derived-rate', _set('servos.swashplate.rate_limit_rad_s', 4.0),
     'servos.swashplate.rate_limit_rad_s', 'derived'),
    ('negative-noise', _set('sensors.imu.gyro.noise_density_rad_s_sqrt_hz', -1e-4),
     'sensors.imu.gyro.noise_density_rad_s_sqrt_hz', 'cannot be negative'),
    ('negative-accel-noise', _set('sensors.imu.accel.noise_density_m_s2_sqrt_hz', -0.004),
     'sensors.imu.accel.noise_density_m_s2_sqrt_hz', 'cannot be negative'),
    ('speed-zero', _set('servos.swashplate.speed_s_per_60deg', 0.0),
     'servos.swashplate.speed_s_per_60deg', 'must be > 0'),
    ('linkage-zero', _set('servos.tail.blade_pitch_per_servo_arm', 0.0),
     'servos.tail.blade_pitch_per_servo_arm', 'rate limit 0'),
    ('bandwidth-zero', _set('servos.tail.bandwidth_hz', 0.0), 'servos.tail.bandwidth_hz',
     'must be > 0'),
    ('nan', _set('sensors.gnss.horizontal_sigma_m', math.nan), 'sensors.gnss.horizontal_sigma_m',
     'finite'),
    ('inf', _set('timing.command_delay_s', math.inf), 'timing.command_delay_s', 'finite'),
    ('latency-implausible', _set('sensors.gnss.latency_s', 50.0), 'sensors.gnss.latency_s',
     'implausible.*milliseconds'),
    ('bandwidth-implausible', _set('servos.swashplate.bandwidth_hz', 5000.0),
     'servos.swashplate.bandwidth_hz', 'implausible'),
    ('flapping-implausible', _set('rotor.flapping_time_constant_s', 2.0),
     'rotor.flapping_time_constant_s', 'implausible'),
    ('delay-implausible', _set('timing.command_delay_s', 5.0), 'timing.command_delay_s',
     'implausible'),
    ('heading-deg', _set('sensors.gnss.heading_sigma_rad', 30.0), 'sensors.gnss.heading_sigma_rad',
     'implausible.*degrees'),
    ('flapping-zero', _set('rotor.flapping_time_constant_s', 0.0),
     'rotor.flapping_time_constant_s', 'must be > 0'),
    ('negative-delay', _set('timing.command_delay_s', -0.005), 'timing.command_delay_s', '>= 0'),
    ('bool', _set('servos.tail.bandwidth_hz', True), 'servos.tail.bandwidth_hz',
     'expected a number'),
    ('text', _set('servos.tail.bandwidth_hz', 'fast'), 'servos.tail.bandwidth_hz',
     'expected a number in Hz'),
    ('numeric-text', _set('sensors.imu.gyro.noise_density_rad_s_sqrt_hz', '3e-4'),
     'sensors.imu.gyro.noise_density_rad_s_sqrt_hz', 'read by YAML as text'),
    ('missing-field', _drop('servos.swashplate.bandwidth_hz'), 'servos.swashplate.bandwidth_hz',
     'required'),
    ('missing-gyro', _drop('sensors.imu.gyro'), 'sensors.imu.gyro', 'required'),
    ('sensors-without-estimator', _drop('estimator'), 'estimator', 'required when sensors'),
    ('gnss-without-imu', _drop('sensors.imu'), 'sensors.gnss', 'without sensors.imu'),
    ('altimeter-without-imu',
     lambda d: _drop('sensors.gnss')(_drop('sensors.imu')(d)), 'sensors.altimeter',
     'without sensors.imu'),
    ('estimator-without-sensors', _set('sensors', None), 'estimator', 'given without sensors'),
    ('servo-group-unknown', _rename('servos.tail', 'tial'), 'servos.tial', "did you mean 'tail'"),
    ('servos-not-mapping', _set('servos', [1, 2]), 'servos', 'expected a mapping'),
    ('bad-name', _set('name', 'My Heli'), 'name', 'lower-case identifier'),
    ('no-description', _drop('description'), 'description', 'required'),
]


@pytest.mark.parametrize('edit, field, reason', [b[1:] for b in BAD], ids=[b[0] for b in BAD])
def test_bad_profile_is_refused_naming_file_field_reason(tmp_path, edit, field, reason):
    raw = edit(_base())
    path = tmp_path / 'user_profile.yaml'
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(ProfileError) as info:
        load_profile(str(path))
    err = info.value
    assert err.file == str(path) and err.field == field, str(err)
    assert str(err).startswith(f'{path}: {field}: ')
    assert __import__('re').search(reason, err.reason), str(err)
    # the same dict, not from a file, is refused the same way
    with pytest.raises(ProfileError) as info2:
        profile_from_dict(raw, 'campaign-row')
    assert info2.value.field == field and info2.value.file == 'campaign-row'


RAW_BAD = [
    ('list', b'- 1\n- 2\n', 'mapping of sections, got list'),
    ('scalar', b'42\n', 'mapping of sections, got int'),
    ('empty', b'', 'got an empty file'),
    ('duplicate', b'name: a\ndescription: x\nname: b\n', 'duplicate key'),
    ('syntax', b'name: [unclosed\n', 'YAML error'),
    ('binary', b'\x7fELF\x02\x01\x01\x00\x00\x00', 'binary file'),
    ('latin1', b'name: caf\xe9\n', 'not UTF-8'),
]


@pytest.mark.parametrize('data, reason', [b[1:] for b in RAW_BAD], ids=[b[0] for b in RAW_BAD])
def test_bad_file_is_refused_naming_the_file(tmp_path, data, reason):
    path = tmp_path / 'p.yaml'
    path.write_bytes(data)
    with pytest.raises(ProfileError, match=reason) as info:
        load_profile(str(path))
    assert info.value.file == str(path) and str(info.value).startswith(str(path))


def test_huge_file_is_refused_before_parsing(tmp_path, monkeypatch):
    path = tmp_path / 'big.yaml'
    path.write_bytes(b'#' * (MAX_PROFILE_BYTES + 1))
    monkeypatch.setattr(yaml, 'load', lambda *a, **k: pytest.fail('parsed a huge file'))
    with pytest.raises(ProfileError, match='larger than a profile can be'):
        load_profile(str(path))


def test_missing_file_and_name_mismatch(tmp_path):
    with pytest.raises(ProfileError, match='cannot read') as info:
        load_profile(str(tmp_path / 'nope.yaml'))
    assert info.value.file.endswith('nope.yaml')
    raw = _base()
    path = tmp_path / 'profile_windy.yaml'             # a profile_X file must be named X
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(ProfileError, match="must equal the file name .*'windy'"):
        load_profile(str(path))


def test_empty_sensors_section_means_ideal_sensing():
    raw = _base()
    raw['sensors'] = {}
    raw['estimator'] = None
    p = profile_from_dict(raw)
    assert p.ideal_sensing and p.estimator is None and p.servos is not None


def test_estimator_errors_are_wrapped_with_the_file(tmp_path):
    raw = _base()
    raw['estimator'] = {'no_such_estimator_field_s': 1.0}
    path = tmp_path / 'p.yaml'
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(ProfileError) as info:
        load_profile(str(path))
    assert info.value.file == str(path)
    assert info.value.field.startswith('estimator')
