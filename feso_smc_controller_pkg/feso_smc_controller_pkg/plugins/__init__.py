"""Controller plugins: the contract a controller type meets, the registry of types (built-in
and from entry points), plugin gain files and loops, and ``pid`` (docs/plugins.md). Pure
Python, no rclpy."""

from .contract import (AttitudeOutput, ContractError, Estimate, Gain, Limits, PositionReference,
                       channel, check_type)
from .registry import (BUILTIN_TYPES, ENTRY_POINT_GROUP, get, is_builtin, names, plugin_names,
                       refused, register, require, unregister)

__all__ = ['AttitudeOutput', 'ContractError', 'Estimate', 'Gain', 'Limits', 'PositionReference',
           'channel', 'check_type', 'BUILTIN_TYPES', 'ENTRY_POINT_GROUP', 'get', 'is_builtin',
           'names', 'plugin_names', 'refused', 'register', 'require', 'unregister']
