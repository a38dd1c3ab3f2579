"""FESO-SMC control core (pure Python: numpy only; PyYAML lazily for gain files).

See docs/control.md for the control law, discretisation and decisions.
"""

from .fal import fal, fal_linear_gain
from .fuzzy import LEVELS, LEVEL_VALUES, RULE_TABLES, FuzzyGainTuner
from .observer import ESO, FESO, eso_linear_matrix, euler_spectral_radius, euler_step_limit
from .gains import (CONTROLLER_TYPES, AttitudeConfig, ChannelGains, FuzzyConfig, LoopGains,
                    PositionConfig, flatten_params, load_gains, loop_from_params)
from .smc import ChannelController, ChannelTelemetry, OutputLimiter, switching
from .cascade import (AttitudeController, AttitudeResult, AttitudeSetpoint, Cascade,
                      CascadeResult, PositionResult, PositionVelocityController, Reference,
                      RotorCommand, VehicleState, euler_rates, wrap_pi)

__all__ = [
    'fal', 'fal_linear_gain', 'LEVELS', 'LEVEL_VALUES', 'RULE_TABLES', 'FuzzyGainTuner',
    'ESO', 'FESO', 'eso_linear_matrix', 'euler_spectral_radius', 'euler_step_limit',
    'CONTROLLER_TYPES', 'AttitudeConfig', 'ChannelGains', 'FuzzyConfig', 'LoopGains',
    'PositionConfig', 'flatten_params', 'load_gains', 'loop_from_params',
    'ChannelController', 'ChannelTelemetry', 'OutputLimiter', 'switching',
    'AttitudeController', 'AttitudeResult', 'AttitudeSetpoint', 'Cascade', 'CascadeResult',
    'PositionResult', 'PositionVelocityController', 'Reference', 'RotorCommand',
    'VehicleState', 'euler_rates', 'wrap_pi',
]
