"""heli_graph.parameters: declaring a graph node's parameters with descriptors and checking each
value where it enters (docs/graph.md, "Parameters"); the read-only ``mode`` parameter; JSON-object
parameters; parameters settable at run time.
"""
import json

from rclpy.parameter import Parameter
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, SetParametersResult

MODES = ('lockstep', 'realtime')


def declare_mode(node):
    """The read-only ``mode`` parameter of a graph node: 'lockstep' (default) or 'realtime'."""
    return declare(node, 'mode', 'lockstep', 'lockstep: the simulator waits for every answer, '
                   'inputs reliable and joined step by step; realtime: inputs best effort, newest '
                   'only (docs/graph.md). Set by run_experiment.sh to the simulator\'s mode.',
                   read_only=True, choices=MODES)


def descriptor(description, read_only=False, float_range=None, int_range=None, choices=None):
    """A ParameterDescriptor; ``float_range``/``int_range`` = (lo, hi); ``choices`` listed in text."""
    text = description
    if choices:
        text += ' One of: ' + ', '.join(choices) + '.'
    d = ParameterDescriptor(description=text, read_only=read_only)
    if float_range is not None:
        d.floating_point_range = [FloatingPointRange(from_value=float(float_range[0]),
                                                     to_value=float(float_range[1]), step=0.0)]
    if int_range is not None:
        d.integer_range = [IntegerRange(from_value=int(int_range[0]), to_value=int(int_range[1]), step=1)]
    return d


class ParameterError(ValueError):
    """A parameter value refused where it enters (run_node prints it as one line, exit 2)."""


def _type_name(value):
    return {bool: 'a bool', int: 'an integer', float: 'a number', str: 'a string'}.get(
        type(value), 'a list' if isinstance(value, (list, tuple)) else type(value).__name__)


def _coerce_override(node, name, default):
    """Let an integer stand for a float (``-p duration_s:=60``), also in float arrays.

    rclpy types a parameter by its default: an INTEGER override of a DOUBLE parameter would be
    refused with a traceback. The override is rewritten to the parameter's own type before the
    declaration; anything else is left to the checks of :func:`declare`.
    """
    overrides = getattr(node, '_parameter_overrides', None)
    if not overrides or name not in overrides:
        return
    value = overrides[name].value
    new = None
    if isinstance(default, float) and isinstance(value, int) and not isinstance(value, bool):
        new = Parameter(name, Parameter.Type.DOUBLE, float(value))
    elif (isinstance(default, list) and default and all(isinstance(x, float) for x in default)
          and isinstance(value, (list, tuple)) and value
          and all(isinstance(x, (int, float)) and not isinstance(x, bool) for x in value)
          and not all(isinstance(x, float) for x in value)):
        new = Parameter(name, Parameter.Type.DOUBLE_ARRAY, [float(x) for x in value])
    elif (isinstance(default, int) and not isinstance(default, bool) and isinstance(value, float)
          and value.is_integer()):
        new = Parameter(name, Parameter.Type.INTEGER, int(value))
    if new is not None:
        overrides[name] = new


def _override_value(node, name):
    overrides = getattr(node, '_parameter_overrides', None) or {}
    return overrides[name].value if name in overrides else None


def declare(node, name, default, description, read_only=False, float_range=None, int_range=None,
            choices=None):
    """Declare one parameter with a descriptor and check its value where it enters; returns it.

    Integers are accepted for float parameters (also in float arrays). A value of the wrong
    type, outside ``float_range``/``int_range`` or not one of ``choices`` raises
    :class:`ParameterError` naming the parameter, the value and what is allowed (no traceback
    under :func:`run_node`: one line, exit 2). ``choices`` are enforced at the declaration and
    on every later set (:func:`choice_validator`).
    """
    _coerce_override(node, name, default)
    given = _override_value(node, name)
    if given is not None:
        if isinstance(default, bool) != isinstance(given, bool) or (
                type(default) is not type(given) and not (isinstance(default, list)
                                                          and isinstance(given, (list, tuple)))):
            raise ParameterError(f"parameter '{name}' = {given!r} has the wrong type: expected "
                                 f"{_type_name(default)} like the default {default!r}")
    desc = descriptor(description, read_only=read_only, float_range=float_range,
                      int_range=int_range, choices=choices)
    value = given if given is not None else default
    rng = float_range if float_range is not None else int_range
    if rng is not None and isinstance(value, (int, float)) and not isinstance(value, bool):
        if not (rng[0] <= value <= rng[1]):   # also refuses NaN
            raise ParameterError(f"parameter '{name}' = {value!r} is out of range "
                                 f"[{rng[0]!r}, {rng[1]!r}]: {description}")
    if choices and value not in choices:
        raise ParameterError(f"parameter '{name}' = {value!r} is not one of {', '.join(choices)}")
    from rclpy.exceptions import ParameterException
    try:
        result = node.declare_parameter(name, default, desc).value
    except ParameterException as exc:
        raise ParameterError(f"parameter '{name}': {exc}") from None
    if choices:
        _register_choices(node, name, tuple(choices))
    return result


def _register_choices(node, name, choices):
    table = getattr(node, '_heli_choices', None)
    if table is None:
        table = node._heli_choices = {}
        node.add_on_set_parameters_callback(choice_validator(table))
    table[name] = choices


JSON_PARAMETER_NOTE = ('Stored as a one-element JSON list when given as a JSON object, so that '
                       '`ros2 param dump` / `ros2 param load` round-trip (rclpy guesses the type of '
                       'each dumped string: a JSON object would read back as a YAML mapping).')


def declare_json_object(node, name, default_obj, description, read_only=True):
    """Declare a parameter holding a JSON object; returns the parsed object (a dict).

    The value may be given as a JSON object (``'{"type": "hover_hold"}'``) or as a JSON list
    holding one object; it is stored as the list form, which ``ros2 param load`` of a dump reads
    back as a string (a JSON object string reads back as a YAML mapping, and rclpy's
    ``get_parameter_value`` then fails on it). Raises :class:`ParameterError` for anything else.
    """
    overrides = getattr(node, '_parameter_overrides', None)
    text = None
    if overrides is not None and name in overrides:
        text = overrides[name].value
        if not isinstance(text, str):
            raise ParameterError(f"parameter '{name}' = {text!r}: expected a JSON object as a string")
        obj = parse_json_object(name, text)
        overrides[name] = Parameter(name, Parameter.Type.STRING, json.dumps([obj], sort_keys=False))
    default_text = json.dumps([default_obj]) if default_obj is not None else ''
    stored = declare(node, name, default_text, description + ' ' + JSON_PARAMETER_NOTE,
                     read_only=read_only)
    return parse_json_object(name, stored) if stored else None


def parse_json_object(name, text):
    """A JSON object, or a JSON list holding exactly one object -> the dict; else ParameterError."""
    if text == '':
        return None
    try:
        obj = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ParameterError(f"parameter '{name}': not valid JSON ({exc}): {text[:200]!r}") from None
    if isinstance(obj, list) and len(obj) == 1:
        obj = obj[0]
    if not isinstance(obj, dict):
        raise ParameterError(f"parameter '{name}': expected a JSON object, got {text[:200]!r}")
    return obj


def settable(node, names_to_attrs, check=None):
    """Make parameters settable at run time: a successful set updates ``node.<attr>`` at once.

    ``names_to_attrs``: ``{parameter name: attribute name}``. ``check(name, value)`` may return
    a reason to refuse. The range of the descriptor is checked by rclpy before this runs.
    """
    def on_set(params):
        for p in params:
            if p.name in names_to_attrs and check is not None:
                reason = check(p.name, p.value)
                if reason:
                    return SetParametersResult(successful=False, reason=reason)
        for p in params:
            attr = names_to_attrs.get(p.name)
            if attr is not None:
                setattr(node, attr, p.value)
                node.get_logger().info(f'parameter {p.name} set to {p.value!r}: in effect now')
        return SetParametersResult(successful=True)
    node.add_on_set_parameters_callback(on_set)


def choice_validator(choices_by_name):
    """on_set_parameters callback refusing values outside ``{name: (choice, ...)}`` with a reason."""
    def validate(params):
        for p in params:
            allowed = choices_by_name.get(p.name)
            if allowed is not None and p.value not in allowed:
                return SetParametersResult(
                    successful=False,
                    reason=f"parameter '{p.name}' = {p.value!r} is not one of {', '.join(allowed)}")
        return SetParametersResult(successful=True)
    return validate
