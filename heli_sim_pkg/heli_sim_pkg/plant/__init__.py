"""heli_sim_pkg.plant: 6-DOF single-main-rotor helicopter plant (pure Python, no rclpy).

Public API
----------
load_params, HeliParams, DEFAULT_PARAMS_PATH,
aircraft_names, aircraft_file                     parameters, shipped aircraft (params.py)
rotation_body_to_ned, euler_rate_matrix            Z-Y-X kinematics (rotation.py)
HeliPlant, make_derivative, rk4_step, clip_inputs,
plant_outputs, check_envelope, inflow_thrust,
STATE_NAMES, INPUT_NAMES, STATE_SIZE               model and integrator (model.py)
trim_hover, TrimResult                             hover trim (trim.py)
control_effectiveness, ControlEffectiveness        real b per channel (effectiveness.py)

See docs/plant.md.
"""

from .effectiveness import CHANNELS, ControlEffectiveness, control_effectiveness
from .model import (INPUT_NAMES, STATE_NAMES, STATE_SIZE, HeliPlant, check_envelope, clip_inputs,
                    inflow_thrust, make_derivative, plant_outputs, rk4_step)
from .params import DEFAULT_PARAMS_PATH, HeliParams, aircraft_file, aircraft_names, load_params
from .rotation import euler_rate_matrix, rotation_body_to_ned
from .trim import TrimResult, trim_hover

__all__ = ['CHANNELS', 'ControlEffectiveness', 'control_effectiveness', 'INPUT_NAMES',
           'STATE_NAMES', 'STATE_SIZE', 'HeliPlant', 'check_envelope', 'clip_inputs',
           'inflow_thrust', 'make_derivative', 'plant_outputs', 'rk4_step',
           'DEFAULT_PARAMS_PATH', 'HeliParams', 'aircraft_file', 'aircraft_names', 'load_params', 'euler_rate_matrix',
           'rotation_body_to_ned', 'TrimResult', 'trim_hover']
