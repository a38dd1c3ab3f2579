"""The column layout of a run's records, defined once (issue 24).

The in-process runner's two loops (:mod:`heli_sim_pkg.run.inprocess`, Python;
:mod:`heli_sim_pkg.run.closed_loop`, compiled), its result (``RunResult``), the bag reader
(:mod:`heli_sim_pkg.analysis.run`) and the metrics read their rows and columns by these names.
Plain integers and tuples (the compiled loop reads them as compile-time constants).

- A **state row** (12): the truth or the flight computer's estimate: position NED (m), velocity
  NED (m/s), Euler roll/pitch/yaw (rad), body rates p/q/r (rad/s) at ``S_POS``, ``S_VEL``,
  ``S_EULER``, ``S_RATES`` (3 columns each); ``STATE_FIELDS`` names the four blocks as the
  simulator's outputs and ``RunResult`` do.
- A **setpoint + command row** (8): the attitude setpoint's roll, pitch, yaw, collective (rad) at
  ``C_SETPOINT`` and the rotor command's collective, lon, lat, tail (rad) at ``C_COMMAND``.
- A **reference record row** (6): the position reference NED (m) at ``R_POS`` (NaN in attitude
  mode) and the attitude reference (rad) at ``R_ATT`` (position mode: NaN, NaN, yaw reference).
- A **telemetry row** (10): one channel of a loop, ``TEL_FIELDS`` (the ObserverChannel
  message's numeric fields, ``loops.ChannelTelemetry`` without its name and fault, in that order;
  ``test_layout.py`` holds all three together). Channels: ``ATT_CHANNELS`` (the attitude loop)
  and ``POS_CHANNELS`` (the position loop: x, y, z then vx, vy, vz, z up).
- The compiled loop's reference table is trajectory_pkg's own (``reference.ROW_FIELDS``, 21
  columns; :mod:`heli_sim_pkg.run.closed_loop` names its blocks ``RT_*`` from it): this module
  imports nothing, so that the bag analysis needs no trajectory package.
- The compiled loop's **held setpoint and command** (14): the attitude setpoint as the position
  loop hands it on (``HOLD_SP``: roll, pitch, yaw, their rates and accelerations, collective at
  ``HOLD_COLLECTIVE``), then the command (``HOLD_CMD``, 4).
"""
__all__ = [
    'STATE_FIELDS', 'N_STATE', 'S_POS', 'S_VEL', 'S_EULER', 'S_RATES', 'state_block',
    'SETPOINT_FIELDS', 'COMMAND_FIELDS', 'N_SETPOINT_COMMAND', 'C_SETPOINT', 'C_COMMAND',
    'N_REFERENCE', 'R_POS', 'R_ATT',
    'TEL_FIELDS', 'N_TEL', 'TEL_REFERENCE', 'TEL_MEASUREMENT', 'TEL_X1_HAT', 'TEL_BETA1',
    'ATT_CHANNELS', 'POS_AXES', 'VEL_AXES', 'POS_CHANNELS', 'N_ATT_CHANNELS', 'N_POS_CHANNELS',
    'N_HOLD', 'HOLD_SP', 'HOLD_YAW', 'HOLD_COLLECTIVE', 'HOLD_CMD',
]

# state rows (truth, estimate): four blocks of 3
STATE_FIELDS = ('position_ned_m', 'velocity_ned_m_s', 'euler_rad', 'body_rates_rad_s')
S_POS, S_VEL, S_EULER, S_RATES = 0, 3, 6, 9
N_STATE = 12


def state_block(name):
    """The columns (a slice) of block ``name`` (one of STATE_FIELDS) in a state row."""
    i = STATE_FIELDS.index(name)
    return slice(3 * i, 3 * i + 3)


# setpoint + command rows
SETPOINT_FIELDS = ('roll', 'pitch', 'yaw', 'collective_rad')
COMMAND_FIELDS = ('collective_rad', 'lon_cyclic_rad', 'lat_cyclic_rad', 'tail_collective_rad')
C_SETPOINT, C_COMMAND = 0, 4
N_SETPOINT_COMMAND = 8

# reference record rows
R_POS, R_ATT = 0, 3
N_REFERENCE = 6

# telemetry rows
TEL_FIELDS = ('reference', 'measurement', 'x1_hat', 'x2_hat', 'x3_hat', 'beta1', 'beta2', 'beta3',
              's', 'u')
N_TEL = len(TEL_FIELDS)
TEL_REFERENCE = TEL_FIELDS.index('reference')
TEL_MEASUREMENT = TEL_FIELDS.index('measurement')
TEL_X1_HAT = TEL_FIELDS.index('x1_hat')      # x1_hat .. beta3, s, u: the core's telemetry row
TEL_BETA1 = TEL_FIELDS.index('beta1')
ATT_CHANNELS = ('roll', 'pitch', 'yaw')     # also the attitude error's axes
POS_AXES = ('x', 'y', 'z')                  # the position error's axes (NED in the errors)
VEL_AXES = ('vx', 'vy', 'vz')
POS_CHANNELS = POS_AXES + VEL_AXES
N_ATT_CHANNELS, N_POS_CHANNELS = len(ATT_CHANNELS), len(POS_CHANNELS)

# the compiled loop's held setpoint (10) and command (4)
HOLD_SP = 0
HOLD_YAW = 2
HOLD_COLLECTIVE = 9
HOLD_CMD = 10
N_HOLD = 14
