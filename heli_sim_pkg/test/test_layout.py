"""The one record layout (heli_sim_pkg.common.layout) against what it describes: the controller's
telemetry tuple, the ObserverChannel message, the simulator's outputs and a run's result."""
import re
from pathlib import Path

import numpy as np

from feso_smc_controller_pkg.loops import ChannelTelemetry
from heli_sim_pkg.common import layout as LY
from heli_sim_pkg.run import closed_loop as CL
from heli_sim_pkg.run.inprocess import TEL_FIELDS, run_scenario
from trajectory_pkg.reference import ROW_FIELDS

MSG = Path(__file__).resolve().parents[2] / 'interfaces_pkg' / 'msg' / 'ObserverChannel.msg'


def test_telemetry_fields_are_the_controllers_tuple_and_the_message():
    assert ChannelTelemetry._fields == ('name',) + LY.TEL_FIELDS + ('fault',)
    fields = [m.group(2) for m in (re.match(r'\s*(\w+)\s+(\w+)', ln) for ln in
                                   MSG.read_text().splitlines() if not ln.lstrip().startswith('#'))
              if m]
    assert tuple(fields) == ('name',) + LY.TEL_FIELDS
    assert TEL_FIELDS is LY.TEL_FIELDS and LY.N_TEL == 10
    assert LY.TEL_FIELDS[LY.TEL_BETA1] == 'beta1' and LY.TEL_FIELDS[LY.TEL_X1_HAT] == 'x1_hat'


def test_blocks_tile_their_rows():
    cols = np.concatenate([np.arange(LY.N_STATE)[LY.state_block(n)] for n in LY.STATE_FIELDS])
    assert cols.tolist() == list(range(LY.N_STATE))
    assert [LY.state_block(n).start for n in LY.STATE_FIELDS] == [LY.S_POS, LY.S_VEL, LY.S_EULER,
                                                                  LY.S_RATES]
    assert LY.C_COMMAND - LY.C_SETPOINT == len(LY.SETPOINT_FIELDS) == 4
    assert LY.N_SETPOINT_COMMAND == len(LY.SETPOINT_FIELDS) + len(LY.COMMAND_FIELDS)
    assert LY.N_HOLD == LY.HOLD_CMD + len(LY.COMMAND_FIELDS) and LY.HOLD_COLLECTIVE == 9
    # the compiled loop's reference-table blocks are trajectory_pkg's columns
    assert ROW_FIELDS[CL.RT_ATT:CL.RT_ATT_END] == ('roll_a', 'pitch_a', 'yaw_a', 'roll_rate_a',
                                                   'pitch_rate_a', 'yaw_rate_a', 'roll_acc_a',
                                                   'pitch_acc_a', 'yaw_acc_a')
    assert ROW_FIELDS[CL.RT_POS:CL.RT_POS + 9] == ('pn', 'pe', 'pd', 'vn', 've', 'vd', 'an', 'ae',
                                                   'ad')
    assert CL.N_REF == len(ROW_FIELDS)


def test_a_run_is_recorded_in_the_layout():
    """A short run's result: every block of the layout is the quantity it names."""
    res = run_scenario('tuned_figure8', 'feso_smc', duration_s=0.2, loop='compiled')
    assert set(res.telemetry) == set(LY.ATT_CHANNELS + LY.POS_CHANNELS)
    assert all(v.shape == (len(res.t_s), LY.N_TEL) for v in res.telemetry.values())
    assert set(res.estimate) == set(LY.STATE_FIELDS)
    # the telemetry's measurement column is the state the loops read (ideal profile: the truth)
    for i, ax in enumerate(LY.ATT_CHANNELS[:2]):
        assert np.array_equal(res.telemetry[ax][:, LY.TEL_MEASUREMENT], res.euler_rad[:, i])
    # the position loop runs every 2nd state step (100 Hz of 200) and holds its rows between
    tel, pos, vel = res.telemetry, res.position_ned_m[::2], res.velocity_ned_m_s[::2]
    assert np.array_equal(tel['x'][::2, LY.TEL_MEASUREMENT], pos[:, 0])
    assert np.array_equal(tel['y'][1::2, LY.TEL_MEASUREMENT], pos[:len(tel['y'][1::2]), 1])
    assert np.array_equal(tel['z'][::2, LY.TEL_MEASUREMENT], -pos[:, 2])
    assert np.array_equal(tel['vx'][::2, LY.TEL_MEASUREMENT], vel[:, 0])
    assert np.array_equal(res.telemetry['roll'][:, LY.TEL_REFERENCE], res.setpoint[:, 0])
