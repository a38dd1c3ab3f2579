"""Fill any ROS 2 message with random values in every field, and turn one into plain data.

Used by the interface round-trip test: generic over rosidl's Python introspection
(``get_fields_and_field_types``), so a field added to a .msg is covered without editing the test.
"""
import importlib
import random

INTERFACE_MSGS = ['RotorInputs', 'HeliState', 'RotorCommand', 'AttitudeSetpoint',
                  'TrajectoryReference', 'Disturbance', 'ObserverChannel', 'ObserverState']

_INT_RANGES = {
    'int8': (-2**7, 2**7 - 1), 'uint8': (0, 2**8 - 1), 'int16': (-2**15, 2**15 - 1),
    'uint16': (0, 2**16 - 1), 'int32': (-2**31, 2**31 - 1), 'uint32': (0, 2**32 - 1),
    'int64': (-2**63, 2**63 - 1), 'uint64': (0, 2**64 - 1),
}


def msg_class(type_name):
    """'geometry_msgs/Vector3' -> the Python class."""
    pkg, name = type_name.split('/')
    return getattr(importlib.import_module(f'{pkg}.msg'), name)


def _value(type_str, rng, field):
    if type_str.startswith('sequence<'):
        inner = type_str[len('sequence<'):-1]
        return [_value(inner, rng, field) for _ in range(rng.randint(1, 4))]
    if type_str in ('double', 'float'):
        return rng.uniform(-1e6, 1e6) if type_str == 'double' else float(rng.randint(-1000, 1000)) / 8
    if type_str in _INT_RANGES:
        if field == 'nanosec':
            return rng.randint(0, 999_999_999)
        lo, hi = _INT_RANGES[type_str]
        return rng.randint(lo, hi)
    if type_str == 'boolean':
        return rng.random() < 0.5
    if type_str == 'string':
        return ''.join(rng.choice('abcxyz_φθψ0123') for _ in range(rng.randint(1, 12)))
    if '/' in type_str:
        return fill(msg_class(type_str)(), rng)
    raise TypeError(f'msg_fill: field {field!r} has unsupported type {type_str!r}')


def fill(msg, rng):
    """Set every field of ``msg`` (recursively) to a random value; return ``msg``."""
    for field, type_str in msg.get_fields_and_field_types().items():
        setattr(msg, field, _value(type_str, rng, field))
    return msg


def to_data(msg):
    """Plain nested dicts/lists of a message, for exact comparison."""
    if hasattr(msg, 'get_fields_and_field_types'):
        return {f: to_data(getattr(msg, f)) for f in msg.get_fields_and_field_types()}
    if isinstance(msg, (list, tuple)):
        return [to_data(v) for v in msg]
    if hasattr(msg, 'tolist'):
        return msg.tolist()
    return msg


def make(name, seed):
    return fill(msg_class(f'interfaces_pkg/{name}')(), random.Random(seed))
