"""Parameter file loading and validation (heli_sim_pkg.plant.params)."""

import os

import pytest
import yaml

from heli_sim_pkg.plant import DEFAULT_PARAMS_PATH, HeliParams, load_params


def _write(tmp_path, data, name='p.yaml'):
    path = os.path.join(str(tmp_path), name)
    with open(path, 'w', encoding='utf-8') as stream:
        yaml.safe_dump(data, stream)
    return path


def _raw():
    with open(DEFAULT_PARAMS_PATH, 'r', encoding='utf-8') as stream:
        return yaml.safe_load(stream)


def test_default_file_loads_with_table4_values():
    p = load_params()
    assert isinstance(p, HeliParams)
    assert p.mass_kg == 30.0
    assert p.main_rotor_radius_m == 0.923
    assert p.tail_rotor_radius_m == 0.157
    assert p.main_rotor_speed_rad_s == 195.0
    assert p.tail_rotor_speed_rad_s == 1146.0
    assert p.inertia_diag_kg_m2 == (0.51, 0.69, 1.26)


def test_flapping_tau_override_and_lock_number_default():
    p = load_params()
    assert p.tau_flap_s == pytest.approx(p.flapping_time_constant_s)
    q = p.replace(flapping_time_constant_s=None)
    assert q.tau_flap_s == pytest.approx(16.0 / (p.main_rotor_lock_number * 195.0))


@pytest.mark.parametrize('field, value, words', [
    ('mass_kg', -1.0, '> 0'),
    ('mass_kg', 0.0, '> 0'),
    ('inertia_xx_kg_m2', 'heavy', 'number'),
    ('main_rotor_blades', 2.5, 'positive integer'),
    ('flapping_time_constant_s', 0.0, '> 0'),
    ('air_density_kg_m3', float('nan'), 'finite'),
    ('collective_min_rad', 0.5, 'below'),
])
def test_invalid_field_names_file_and_field(tmp_path, field, value, words):
    data = _raw()
    data[field] = value
    path = _write(tmp_path, data)
    with pytest.raises(ValueError) as info:
        load_params(path)
    msg = str(info.value)
    assert path in msg
    assert (field in msg) or (field == 'collective_min_rad' and 'collective_min_rad' in msg)
    assert words in msg


def test_unknown_and_missing_fields(tmp_path):
    data = _raw()
    data['rotor_colour'] = 'red'
    path = _write(tmp_path, data, 'unknown.yaml')
    with pytest.raises(ValueError, match='unknown field.*rotor_colour'):
        load_params(path)
    data = _raw()
    del data['tail_rotor_arm_m']
    path = _write(tmp_path, data, 'missing.yaml')
    with pytest.raises(ValueError, match='missing field.*tail_rotor_arm_m') as info:
        load_params(path)
    assert 'missing.yaml' in str(info.value)


def test_unreadable_and_non_mapping_files(tmp_path):
    with pytest.raises(ValueError, match='cannot read'):
        load_params(os.path.join(str(tmp_path), 'nope.yaml'))
    path = _write(tmp_path, [1, 2, 3], 'list.yaml')
    with pytest.raises(ValueError, match='mapping'):
        load_params(path)


def test_replace_rejects_unknown_field():
    with pytest.raises(ValueError, match='unknown field'):
        load_params().replace(mass=3.0)
