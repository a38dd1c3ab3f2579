"""Every interfaces_pkg message crosses real DDS between two node processes with every field intact."""
import json
import pathlib
import sys

NODES = pathlib.Path(__file__).parent / 'nodes'
sys.path.insert(0, str(NODES))
from msg_fill import INTERFACE_MSGS  # noqa: E402


def test_every_message_type_survives_a_round_trip(ros_env, procs):
    echo = procs.python('echo', [NODES / 'echo_node.py'], ros_env)
    checker = procs.python('checker', [NODES / 'roundtrip_checker.py'], ros_env)
    checker.wait(timeout=60)
    out = procs.output(checker)
    assert echo.poll() is None, 'echo node died:\n' + procs.output(echo)
    lines = [ln for ln in out.splitlines() if ln.startswith('RESULT ')]
    assert lines, 'checker printed no result:\n' + out
    result = json.loads(lines[-1][len('RESULT '):])
    assert sorted(result) == sorted(INTERFACE_MSGS)
    assert result == {name: 'ok' for name in INTERFACE_MSGS}
    assert checker.returncode == 0


def test_random_fill_reaches_every_field():
    """The filler itself: no field of any message is left at its default value."""
    from msg_fill import make, to_data

    def leaves(data, path=''):
        if isinstance(data, dict):
            for k, v in data.items():
                yield from leaves(v, f'{path}.{k}')
        elif isinstance(data, list) and data and isinstance(data[0], dict):
            for i, v in enumerate(data):
                yield from leaves(v, f'{path}[{i}]')
        else:
            yield path, data

    for name in INTERFACE_MSGS:
        defaults = [p for p, v in leaves(to_data(make(name, seed=7))) if v in (0, 0.0, '', [], False)]
        # booleans may legitimately come out False; everything else must be non-default
        assert all(p.endswith(('mode', 'override_mass_properties')) for p in defaults), (name, defaults)
