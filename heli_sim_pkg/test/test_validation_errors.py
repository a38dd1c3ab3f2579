"""One validation error for every input file (issue 24): scenario, profile and campaign spec
errors are one ValidationError, ``<file>: <field>: <reason>``, raised by the real loaders."""
import pytest
import yaml

from heli_sim_pkg.aircraft.profile import ProfileError, load_profile, profile_from_dict
from heli_sim_pkg.campaign.spec import SpecError, load_spec
from heli_sim_pkg.common.errors import ValidationError
from heli_sim_pkg.world.scenario import ScenarioError, load_scenario, scenario_from_dict


def _bad_scenario():
    doc = load_scenario('short_gust_test').to_dict()
    doc.pop('source_path', None)
    doc['duration_s'] = -1.0
    scenario_from_dict(doc, 'bad_scenario.yaml')


def _bad_profile():
    doc = load_profile('realistic').to_dict()
    doc['rotor'] = {'flapping_time_constant_s': 'slow'}
    profile_from_dict(doc, 'bad_profile.yaml')


def _bad_spec(tmp_path):
    path = tmp_path / 'bad_spec.yaml'
    path.write_text(yaml.safe_dump({'name': 'bad_spec', 'description': 'x', 'seed': 1, 'replicates': 0,
                                    'controllers': ['smc'],
                                    'scenarios': [{'scenario': 'short_gust_test'}]}))
    load_spec(str(path))


@pytest.mark.parametrize('make, cls, file, field', [
    (lambda tmp: _bad_scenario(), ScenarioError, 'bad_scenario.yaml', 'duration_s'),
    (lambda tmp: _bad_profile(), ProfileError, 'bad_profile.yaml', 'rotor.flapping_time_constant_s'),
    (_bad_spec, SpecError, 'bad_spec.yaml', 'replicates'),
])
def test_every_input_error_is_one_validation_error_naming_file_field_reason(tmp_path, make, cls,
                                                                            file, field):
    with pytest.raises(ValidationError) as ei:
        make(tmp_path)
    exc = ei.value
    assert type(exc) is cls and isinstance(exc, ValueError)
    assert exc.file.endswith(file) and exc.field == field and exc.reason
    assert str(exc) == f'{exc.file}: {exc.field}: {exc.reason}'


def test_a_whole_file_error_has_no_field_part():
    exc = ValidationError('x.yaml', '', 'not UTF-8 text')
    assert str(exc) == 'x.yaml: not UTF-8 text' and exc.field == ''
    assert str(ValidationError('x.yaml', 'a.b', 7)) == 'x.yaml: a.b: 7'
