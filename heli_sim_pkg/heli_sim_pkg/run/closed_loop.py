"""The in-process runner's lockstep closed loop, compiled (numba): plant, both loops, records.

:func:`heli_sim_pkg.run.inprocess.run_scenario` runs a lockstep step in this order (its module
docstring): state k -> reference -> disturbance -> position loop -> attitude loop -> command
intake -> ``advance``. In Python that costs ~120 µs per state step, of which the compiled plant
and control law are ~20; the rest is glue (dicts, named tuples, per-step checks). This module
runs the same step sequence for a whole run in one compiled call, on the same compiled parts:

- the plant: :func:`heli_sim_pkg.plant.kernel.advance_kernel` on the plant's own state and
  constants (a payload change swaps in the constants :meth:`HeliPlant.set_mass_properties`
  built);
- the control law: :func:`feso_smc_controller_pkg.core.kernel.position_step` and
  ``attitude_step`` on the loops' own state rows (``PositionVelocityController._P/_S/...``);
- around them, written out here, the bookkeeping of :class:`~feso_smc_controller_pkg.loops.
  PositionLoop` / ``AttitudeLoop`` (decimation and hold, the setpoint, the telemetry rows), of
  :class:`~heli_sim_pkg.sim.simulator.Simulator` (command checks, clip, counters, the envelope
  flag) and of the aircraft layer's actuation (the command delay line, ``ServoBank.update``).
  The reference and the disturbance are sampled in Python beforehand (the trajectory and
  disturbance code itself) and handed over as tables; with sensors, the runner calls
  ``AircraftLayer.sense`` (Python) between compiled steps of one state each.

It is a second implementation of that bookkeeping, so it is held to the first one: it is used
only where it gives the Python loop's results bit for bit, and ``test_closed_loop_compiled.py``
compares every recorded array, metric and counter of both paths over every controller type,
both scenario modes, every disturbance kind, decimated loops, a divergence and every branch of
the aircraft layer. Anything the compiled loop does not cover returns ``FALLBACK`` before it is
used, and the runner then runs the Python loop from the start (runs are deterministic, so the
result is the same):

- a bad input (non-finite state, reference or setpoint; a command the simulator would reject);
- a change of scenario mode within a run, or a trajectory reference without position gains.

The runner itself keeps the Python loop for a recorder callback (it is handed the Python
objects of each step).

``ENVELOPE`` stops the loop after a step whose new state the plant kernel's conservative flag
did not clear; the runner makes the full :func:`~heli_sim_pkg.plant.check_envelope` (and its
reason string) in Python and resumes, or records the divergence.

Inputs: one :class:`LoopInputs` named tuple (its parts :class:`PlantIn`, :class:`LayerIn`,
:class:`PositionIn`, :class:`AttitudeIn`, :class:`Records`; numba types a named tuple field by
field), built by the runner in one place; the columns of what it reads and records are those of
:mod:`heli_sim_pkg.common.layout` (the Python loop, ``RunResult`` and the bag reader use the same
module), the reference table's those of ``trajectory_pkg.reference.ROW_FIELDS``.

Compiled with ``njit(cache=True)``. numba's cache checks only this file's own time stamp, not
the kernels it calls, so :func:`fresh_cache` drops this module's cache files whenever the
sources of either kernel or of the layout change (a hash of the four files kept beside the
cache).
"""

import glob
import hashlib
import os
import warnings
from typing import NamedTuple

import numpy as np

from feso_smc_controller_pkg.core import kernel as CK
from feso_smc_controller_pkg.core.kernel import (QS_COLLECTIVE, QS_OUT_VCMD0, QS_PITCH,
                                                 QS_PITCH_RATE, QS_ROLL, QS_ROLL_RATE,
                                                 AS_LAT, AS_LON, AS_TAIL, AS_YAW_CONT, S_T_X1)

from ..common import layout as LY
from trajectory_pkg.reference import ROW_FIELDS

from ..common.layout import (C_COMMAND, C_SETPOINT, HOLD_CMD, HOLD_COLLECTIVE, HOLD_SP,
                             HOLD_YAW, N_TEL, S_EULER, S_POS, S_RATES, S_VEL, TEL_MEASUREMENT,
                             TEL_REFERENCE, TEL_X1_HAT)
from ..plant import kernel as PK
from ..plant.model import STATE_NAMES, STATE_SIZE

__all__ = ['closed_loop', 'FINISHED', 'ENVELOPE', 'FALLBACK', 'STEPPED', 'N_REF', 'LoopInputs',
           'PlantIn', 'LayerIn', 'PositionIn', 'AttitudeIn', 'Records', 'new_records',
           'plant_alone', 'unused_position', 'specialised']

FINISHED, ENVELOPE, FALLBACK, STEPPED = 0, 1, 2, 3

# the reference table (trajectory_pkg.reference.reference_rows): columns ROW_FIELDS
N_REF = len(ROW_FIELDS)
RT_POS, RT_VEL, RT_ACC = ROW_FIELDS.index('pn'), ROW_FIELDS.index('vn'), ROW_FIELDS.index('an')
RT_YAW, RT_YAW_RATE = ROW_FIELDS.index('yaw'), ROW_FIELDS.index('yaw_rate')
RT_YAW_ACC = ROW_FIELDS.index('yaw_acc')
RT_ATT = ROW_FIELDS.index('roll_a')           # attitude, its rates, its accelerations: 9 columns
RT_ATT_END = ROW_FIELDS.index('yaw_acc_a') + 1
_PI = np.pi
# the plant kernel's state (plant.model.STATE_NAMES) and input row (plant.kernel.N_INPUTS:
# blade pitch 4, then wind NED 3, body force 3, moment 3: the disturbance table's 9 columns)
PK_POS = STATE_NAMES.index('north_m')
PK_EULER = STATE_NAMES.index('phi_rad')
PK_RATES = STATE_NAMES.index('p_rad_s')
U_DISTURBANCE = 4
N_DISTURBANCE = PK.N_INPUTS - U_DISTURBANCE
WORK_VEL = STATE_SIZE   # advance_kernel leaves the new state's NED velocity in work[4, 14:17]


class PlantIn(NamedTuple):
    """The plant side of the compiled loop.

    s (14): the plant kernel's state (advanced in place); U (nsub x 13): its input rows
    (scratch); kt (m x N_CONSTANTS), kidx (n): the constants in force over step k are
    ``kt[kidx[k]]`` (a payload change swaps in new ones); D (n x 9): wind NED, body force,
    moment of step k (the U columns from ``U_DISTURBANCE``); dt_sub, nsub: the physics sub-step
    and their count per state step; vel0 (3): the NED velocity of the first step (afterwards the
    kernel's own, the last step's); limits (7): collective min/max, lon max, lat max, tail
    min/max (the clip) and the reject limit of a command (rad)."""
    s: np.ndarray
    U: np.ndarray
    kt: np.ndarray
    kidx: np.ndarray
    D: np.ndarray
    dt_sub: float
    nsub: int
    vel0: np.ndarray
    limits: np.ndarray


class LayerIn(NamedTuple):
    """The aircraft layer's part (docs/aircraft.md).

    mode 0: the plant alone (the command clipped, held over the period), 1: the aircraft layer
    without servos (the delayed command clipped), 2: with servos (SV, SS as
    :func:`_servo_update`, one row per sub-step); DB (d x 4) and dstate (d, index): the command
    delay line (d = 0: none); sensing: the controllers read E (n x 12, a state row per step,
    filled by the caller between steps) instead of the truth, and then ``ds`` (14) holds the
    plant derivative at the new state after each advance. A (n x 3): the ground acceleration
    (NED, m/s^2, HeliState.acceleration_ground) the controllers read at step k: with sensing
    the estimate's (filled by the caller), else the truth's (row 0 by the caller, the others
    computed here after each advance, only for a velocity loop with ``acceleration_source:
    measured``; unread otherwise)."""
    mode: int
    DB: np.ndarray
    dstate: np.ndarray
    SV: np.ndarray
    SS: np.ndarray
    sensing: bool
    E: np.ndarray
    ds: np.ndarray
    A: np.ndarray


class PositionIn(NamedTuple):
    """The position loop: its compiled core's rows (``PositionVelocityController._P, _S, _C, _Q,
    _QS``), decimation (a new period every ``decimation``-th state step), period (s), whether
    its telemetry carries an observer, and the collective trim of attitude mode (rad)."""
    P: np.ndarray
    S: np.ndarray
    C: np.ndarray
    Q: np.ndarray
    QS: np.ndarray
    decimation: int
    dt_s: float
    observer: bool
    collective_trim_rad: float


class AttitudeIn(NamedTuple):
    """The attitude loop: its compiled core's rows (``AttitudeController._P, _S, _C, _A, _AS``),
    decimation, period (s) and whether its telemetry carries an observer."""
    P: np.ndarray
    S: np.ndarray
    C: np.ndarray
    A: np.ndarray
    AS: np.ndarray
    decimation: int
    dt_s: float
    observer: bool


class Records(NamedTuple):
    """What the loop writes (layout: :mod:`heli_sim_pkg.common.layout`): S (n x 12) the truth,
    C (n x 8) setpoint and command, Tatt / Tpos (n x 3 / 6 x 10) the telemetry of step k; hold
    (14) the held setpoint and command, hA / hP (3 / 6 x 10) the held telemetry; counters (2):
    commands, saturated commands."""
    S: np.ndarray
    C: np.ndarray
    Tatt: np.ndarray
    Tpos: np.ndarray
    hold: np.ndarray
    hA: np.ndarray
    hP: np.ndarray
    counters: np.ndarray


class LoopInputs(NamedTuple):
    """Everything :func:`closed_loop` reads and writes: ``n_steps`` states, the scenario mode,
    the reference table (n x N_REF, ``trajectory_pkg.reference.reference_rows``) and the parts."""
    n_steps: int
    attitude_mode: bool
    reference: np.ndarray
    plant: PlantIn
    layer: LayerIn
    position: PositionIn
    attitude: AttitudeIn
    records: Records


def new_records(n_steps, fill=np.nan):
    """Records for ``n_steps`` states (arrays filled with ``fill``; the holds and counters 0)."""
    return Records(np.full((n_steps, LY.N_STATE), fill),
                   np.full((n_steps, LY.N_SETPOINT_COMMAND), fill),
                   np.full((n_steps, LY.N_ATT_CHANNELS, LY.N_TEL), fill),
                   np.full((n_steps, LY.N_POS_CHANNELS, LY.N_TEL), fill),
                   np.zeros(LY.N_HOLD), np.zeros((LY.N_ATT_CHANNELS, LY.N_TEL)),
                   np.zeros((LY.N_POS_CHANNELS, LY.N_TEL)), np.zeros(2, dtype=np.int64))


def plant_alone(n_steps):
    """LayerIn of a run without an aircraft layer (the ideal profile): the plant alone, no
    delay line, no servos, no sensing (E unused)."""
    return LayerIn(0, np.zeros((1, 4)), np.zeros(2, dtype=np.int64), np.zeros((4, 7)),
                   np.zeros((3, 4)), False, np.zeros((n_steps, LY.N_STATE)),
                   np.zeros(STATE_SIZE), np.full((n_steps, 3), np.nan))


def unused_position(decimation, dt_s, collective_trim_rad):
    """PositionIn of an attitude-only gain set (attitude mode): the core's rows are not read."""
    return PositionIn(np.zeros((6, CK.N_PARAMS)), np.zeros((6, CK.N_STATE)),
                      np.zeros((6, 4, 4, 3, 4), dtype=np.int64), np.zeros(CK.N_POS_PARAMS),
                      np.zeros(CK.N_POS_STATE), decimation, dt_s, False, collective_trim_rad)


advance_kernel = PK.advance_kernel
derivative_kernel = PK.derivative_kernel
ground_acceleration_kernel = PK.ground_acceleration_kernel
position_step = CK.position_step
attitude_step = CK.attitude_step
pmin = CK.pmin
pmax = CK.pmax
all_finite = CK.all_finite


def _tel_row(T, row, reference, measurement, S, observer):
    """One ChannelTelemetry row (TEL_FIELDS order) from a channel's state row, as loops._tel."""
    T[row, TEL_REFERENCE] = reference
    T[row, TEL_MEASUREMENT] = measurement
    for j in range(N_TEL - TEL_X1_HAT):     # x1_hat .. beta3 (NaN without an observer), s, u
        if observer or j >= 6:
            T[row, TEL_X1_HAT + j] = S[S_T_X1 + j]
        else:
            T[row, TEL_X1_HAT + j] = np.nan


def _clip4(x, L):
    """Blade pitch ``x[0:4]`` clipped to the travel in place, as plant.clip_inputs does
    (``min(max(v, lo), hi)`` per channel; L: collective min/max, lon max, lat max, tail min/max)."""
    x[0] = pmin(pmax(x[0], L[0]), L[1])
    x[1] = pmin(pmax(x[1], -L[2]), L[2])
    x[2] = pmin(pmax(x[2], -L[3]), L[3])
    x[3] = pmin(pmax(x[3], L[4]), L[5])


def _servo_update(SV, SS, demand, row):
    """One physics sub-step of the servo bank (ServoBank.update, the same operations) towards
    ``demand`` (4); the positions go to ``row[0:4]``. False on a NaN demand (the bank raises).

    SV (4 x 7) per channel: lower, upper, ideal (1.0/0.0), deadband, resolution, alpha, max
    step; SS (3 x 4): positions, targets, rate-limited flags."""
    for i in range(4):
        lo = SV[i, 0]
        hi = SV[i, 1]
        d = demand[i]
        d = lo if lo > d else d
        d = hi if hi < d else d
        if SV[i, 2] != 0.0:
            if d != d:
                return False
            SS[0, i] = d
            row[i] = d
            continue
        db = SV[i, 3]
        res = SV[i, 4]
        alpha = SV[i, 5]
        m = SV[i, 6]
        t = SS[1, i]
        e = d - t
        if e > db or e < -db:
            if res > 0.0:
                d = round(d / res) * res
                d = lo if lo > d else d
                d = hi if hi < d else d
            SS[1, i] = d
            t = d
        elif d != d:
            return False
        x = SS[0, i]
        step = (t - x) * alpha
        if step > m:
            SS[0, i] = x + m
            SS[2, i] = 1.0
        elif step < -m:
            SS[0, i] = x - m
            SS[2, i] = 1.0
        else:
            SS[0, i] = t if alpha == 1.0 else x + step
            SS[2, i] = 0.0
        row[i] = SS[0, i]
    return True


def _closed_loop(k0, k_end, X):
    """Steps ``k0 .. k_end - 1`` of a lockstep run of ``X.n_steps`` states (X: :class:`LoopInputs`);
    returns (next step, status): FINISHED after the last state, STEPPED at ``k_end`` (advanced
    to it), ENVELOPE or FALLBACK as the module docstring says. The arrays of ``X`` are read and
    written in place (the plant's and the loops' state, the records); their fields are
    described by :class:`PlantIn`, :class:`LayerIn`, :class:`PositionIn`, :class:`AttitudeIn`
    and :class:`Records`, their columns by :mod:`heli_sim_pkg.common.layout`.
    """
    n_steps, attitude_mode, R = X.n_steps, X.attitude_mode, X.reference
    pl, ly, po, at, rc = X.plant, X.layer, X.position, X.attitude, X.records
    s, U, kt, kidx, D, L = pl.s, pl.U, pl.kt, pl.kidx, pl.D, pl.limits
    dt_sub, nsub, vel0 = pl.dt_sub, pl.nsub, pl.vel0
    layer_mode, DB, dstate, SV, SS = ly.mode, ly.DB, ly.dstate, ly.SV, ly.SS
    sensing, E, ds, A = ly.sensing, ly.E, ly.ds, ly.A
    pP, pS, pC, pQ, pQS = po.P, po.S, po.C, po.Q, po.QS
    # the truth's acceleration is computed only for a loop that reads it
    truth_accel = (not sensing) and (not attitude_mode) and pQ[CK.Q_ACC_MEASURED] != 0.0
    pos_dec, pos_dt, pos_observer, collective_trim = (po.decimation, po.dt_s, po.observer,
                                                      po.collective_trim_rad)
    aP, aS, aC, aA, aAS = at.P, at.S, at.C, at.A, at.AS
    att_dec, att_dt, att_observer = at.decimation, at.dt_s, at.observer
    Srec, Crec, Tatt, Tpos = rc.S, rc.C, rc.Tatt, rc.Tpos
    hold, hA, hP, counters = rc.hold, rc.hA, rc.hP, rc.counters
    work = np.zeros((5, STATE_SIZE + PK.N_BREAKDOWN))
    vel = np.empty(3)
    vel[:] = vel0
    demand = np.empty(4)
    clipped = np.empty(4)
    for k in range(k0, k_end):
        if k > k0:
            vel[:] = work[4, WORK_VEL:WORK_VEL + 3]
        for j in range(3):          # the truth: position, NED velocity, Euler, body rates
            Srec[k, S_POS + j] = s[PK_POS + j]
            Srec[k, S_VEL + j] = vel[j]
            Srec[k, S_EULER + j] = s[PK_EULER + j]
            Srec[k, S_RATES + j] = s[PK_RATES + j]
        # what the controllers read: the flight computer's estimate, or the truth
        x = E[k] if sensing else Srec[k]
        pn, pe, pd = x[S_POS], x[S_POS + 1], x[S_POS + 2]
        vn, ve, vd = x[S_VEL], x[S_VEL + 1], x[S_VEL + 2]
        phi, theta, psi = x[S_EULER], x[S_EULER + 1], x[S_EULER + 2]
        p, q, r = x[S_RATES], x[S_RATES + 1], x[S_RATES + 2]
        # position loop (PositionLoop.answer: a new period every pos_dec-th step, else held)
        if k % pos_dec == 0:
            if attitude_mode:
                # attitude, rates, accelerations: the setpoint's first 9 entries in that order
                a0 = RT_ATT
                if not all_finite((R[k, a0], R[k, a0 + 1], R[k, a0 + 2], R[k, a0 + 3],
                                   R[k, a0 + 4], R[k, a0 + 5], R[k, a0 + 6], R[k, a0 + 7],
                                   R[k, a0 + 8])):
                    return k, FALLBACK
                for j in range(RT_ATT_END - RT_ATT):
                    hold[HOLD_SP + j] = R[k, RT_ATT + j]
                hold[HOLD_COLLECTIVE] = collective_trim
            else:
                rpn, rpe, rpd = R[k, RT_POS], R[k, RT_POS + 1], R[k, RT_POS + 2]
                rvn, rve, rvd = R[k, RT_VEL], R[k, RT_VEL + 1], R[k, RT_VEL + 2]
                ran, rae, rad = R[k, RT_ACC], R[k, RT_ACC + 1], R[k, RT_ACC + 2]
                yaw, yr, yacc = R[k, RT_YAW], R[k, RT_YAW_RATE], R[k, RT_YAW_ACC]
                if not all_finite((pn, pe, pd, vn, ve, vd, phi, theta, psi, p, q, r, rpn, rpe,
                                   rpd, rvn, rve, rvd, ran, rae, rad, yaw, yr, yacc)):
                    return k, FALLBACK
                if not position_step(pP, pS, pC, pQ, pQS, pn, pe, pd, vn, ve, vd, A[k, 0],
                                     A[k, 1], A[k, 2], phi, theta, psi, rpn, rpe, rpd, rvn, rve,
                                     rvd, ran, rae, rad, yaw, yr, pos_dt):
                    return k, FALLBACK
                # the setpoint: roll, pitch, yaw, their rates, their accelerations, collective
                hold[HOLD_SP] = pQS[QS_ROLL]
                hold[HOLD_SP + 1] = pQS[QS_PITCH]
                hold[HOLD_SP + 2] = yaw
                hold[HOLD_SP + 3] = pQS[QS_ROLL_RATE]
                hold[HOLD_SP + 4] = pQS[QS_PITCH_RATE]
                hold[HOLD_SP + 5] = yr
                hold[HOLD_SP + 6] = 0.0
                hold[HOLD_SP + 7] = 0.0
                hold[HOLD_SP + 8] = yacc
                hold[HOLD_COLLECTIVE] = pQS[QS_COLLECTIVE]
                # telemetry x, y, z (z up): reference and measurement as loops._tel
                tel_row(hP, 0, 1.0 * rpn, 1.0 * pn, pS[0], pos_observer)
                tel_row(hP, 1, 1.0 * rpe, 1.0 * pe, pS[1], pos_observer)
                tel_row(hP, 2, -1.0 * rpd, -1.0 * pd, pS[2], pos_observer)
                tel_row(hP, 3, pQS[QS_OUT_VCMD0], 1.0 * vn, pS[3], pos_observer)
                tel_row(hP, 4, pQS[QS_OUT_VCMD0 + 1], 1.0 * ve, pS[4], pos_observer)
                tel_row(hP, 5, pQS[QS_OUT_VCMD0 + 2], -1.0 * vd, pS[5], pos_observer)
        # attitude loop (AttitudeLoop.answer)
        if k % att_dec == 0:
            h = HOLD_SP
            if not all_finite((phi, theta, psi, p, q, r, hold[h], hold[h + 1], hold[h + 2],
                               hold[h + 3], hold[h + 4], hold[h + 5], hold[h + 6], hold[h + 7],
                               hold[h + 8], hold[HOLD_COLLECTIVE])):
                return k, FALLBACK
            if not attitude_step(aP, aS, aC, aA, aAS, phi, theta, psi, p, q, r, hold[h],
                                 hold[h + 1], hold[h + 2], hold[h + 3], hold[h + 4], hold[h + 5],
                                 hold[h + 6], hold[h + 7], hold[h + 8], hold[HOLD_COLLECTIVE],
                                 att_dt):
                return k, FALLBACK
            # the command: collective (the setpoint's), lon, lat, tail
            hold[HOLD_CMD] = hold[HOLD_COLLECTIVE]
            hold[HOLD_CMD + 1] = aAS[AS_LON]
            hold[HOLD_CMD + 2] = aAS[AS_LAT]
            hold[HOLD_CMD + 3] = aAS[AS_TAIL]
            yaw_meas = aAS[AS_YAW_CONT]
            yaw_ref = yaw_meas + ((hold[HOLD_YAW] - yaw_meas + _PI) % (2.0 * _PI) - _PI)
            tel_row(hA, 0, hold[h], phi, aS[0], att_observer)
            tel_row(hA, 1, hold[h + 1], theta, aS[1], att_observer)
            tel_row(hA, 2, yaw_ref, yaw_meas, aS[2], att_observer)
        # records of step k
        Crec[k, C_SETPOINT] = hold[HOLD_SP]
        Crec[k, C_SETPOINT + 1] = hold[HOLD_SP + 1]
        Crec[k, C_SETPOINT + 2] = hold[HOLD_YAW]
        Crec[k, C_SETPOINT + 3] = hold[HOLD_COLLECTIVE]
        for j in range(4):
            Crec[k, C_COMMAND + j] = hold[HOLD_CMD + j]
        Tatt[k] = hA
        if not attitude_mode:
            Tpos[k] = hP
        # command intake (Simulator.apply_command): a command it would reject is not ours
        a, b, c, d = hold[HOLD_CMD], hold[HOLD_CMD + 1], hold[HOLD_CMD + 2], hold[HOLD_CMD + 3]
        if not (all_finite((a, b, c, d))
                and pmax(pmax(pmax(abs(a), abs(b)), abs(c)), abs(d)) <= L[6]):
            return k, FALLBACK
        for j in range(4):
            clipped[j] = hold[HOLD_CMD + j]
        clip4(clipped, L)
        if clipped[0] != a or clipped[1] != b or clipped[2] != c or clipped[3] != d:
            counters[1] += 1
        counters[0] += 1
        if k == n_steps - 1:
            return n_steps, FINISHED
        # advance (Simulator.advance; HeliPlant._set_inputs clips each row again: a no-op on
        # clipped values, written out so the rows hold exactly what the plant would put there)
        if layer_mode != 0:
            # AircraftLayer.begin_period: the held (valid, unclipped) command enters the delay
            # line; what leaves it is the demand of this period
            if dstate[0] > 0:
                i = dstate[1]
                for j in range(4):
                    demand[j] = DB[i, j]
                    DB[i, j] = hold[HOLD_CMD + j]
                dstate[1] = i + 1 if i + 1 < dstate[0] else 0
            else:
                for j in range(4):
                    demand[j] = hold[HOLD_CMD + j]
        rows = 1
        if layer_mode == 2:
            rows = nsub
            for j in range(nsub):
                if not servo_update(SV, SS, demand, U[j]):
                    return k, FALLBACK
        elif layer_mode == 1:
            # AircraftLayer.actuate without servos: clip_inputs of the demand
            U[0, 0:4] = demand
            clip4(U[0], L)
        else:
            U[0, 0:4] = clipped     # the command as Simulator.apply_command clipped it
        for j in range(rows):   # HeliPlant._set_inputs (a second clip: a no-op, written out)
            clip4(U[j], L)
            for i in range(N_DISTURBANCE):
                U[j, U_DISTURBANCE + i] = D[k, i]
        inside = advance_kernel(s, U[0:rows], kt[kidx[k]], dt_sub, nsub, work)
        if sensing:
            # the accelerometer's derivative at the new state (Simulator._sense): the inputs of
            # the last sub-step, the disturbance of this step
            derivative_kernel(s, U[rows - 1], kt[kidx[k]], ds, work[1, STATE_SIZE:])
        elif truth_accel:
            # Simulator._truth_acceleration: the same derivative, rotated to the ground frame
            derivative_kernel(s, U[rows - 1], kt[kidx[k]], ds, work[1, STATE_SIZE:])
            ground_acceleration_kernel(s, ds, A[k + 1])
        if not inside:
            vel0[:] = work[4, WORK_VEL:WORK_VEL + 3]
            return k + 1, ENVELOPE
    vel0[:] = work[4, WORK_VEL:WORK_VEL + 3]
    return k_end, STEPPED


def sources_digest():
    """sha256 of this module's source and of both kernels' sources (hex)."""
    h = hashlib.sha256()
    for path in (__file__, PK.__file__, CK.__file__, LY.__file__):
        with open(path, 'rb') as f:
            h.update(f.read())
    return h.hexdigest()


def fresh_cache(cache_dir, digest):
    """Drop this module's numba cache files in ``cache_dir`` unless they were written for the
    sources of ``digest``; returns the files removed.

    numba keys a cached function on its own file's stamp only: after an edit of the plant or
    control kernel it would load machine code built with the old kernels (they are compiled into
    the caller). The digest is kept in ``closed_loop.sources.sha256`` beside the cache.
    """
    stamp = os.path.join(cache_dir, 'closed_loop.sources.sha256')
    old = None
    if os.path.isfile(stamp):
        with open(stamp) as f:
            old = f.read().strip()
    if old == digest:
        return []
    removed = sorted(glob.glob(os.path.join(cache_dir, 'closed_loop.*.nb[ic]')))
    for path in removed:
        os.remove(path)
    os.makedirs(cache_dir, exist_ok=True)
    with open(stamp, 'w') as f:
        f.write(digest + '\n')
    return removed


def _compile(py_func):
    """njit(cache=True) (the plant kernel's rule), or njit without a cache when none is writable."""
    # pragma: no mutate block
    try:
        return PK.njit(cache=True)(py_func)
    except RuntimeError as exc:
        warnings.warn(f'heli_sim_pkg.run.closed_loop: numba cannot cache {py_func.__name__} ({exc}); '
                      'it is compiled at each start', RuntimeWarning, stacklevel=2)
        return PK.njit(py_func)


# Compiled here, not with a decorator (the kernels' rule: mutmut does not mutate decorated
# functions; with NUMBA_DISABLE_JIT=1 njit returns the Python function itself).
try:
    fresh_cache(os.path.join(os.path.dirname(os.path.abspath(__file__)), '__pycache__'),
                sources_digest())
except OSError:       # a read-only install: numba then caches elsewhere or not (see _compile)
    pass
tel_row = _compile(_tel_row)
clip4 = _compile(_clip4)
servo_update = _compile(_servo_update)
closed_loop = _compile(_closed_loop)


def specialised(X):
    """:func:`closed_loop` compiled for the types of ``X`` (a LoopInputs), called without numba's
    per-call type dispatch: working out the type of a named tuple of ~45 fields costs more than
    a state step, and a run with sensors calls the loop once per state step. The same machine
    code as ``closed_loop(k0, k_end, X)``; the plain function when numba is off."""
    # pragma: no mutate block
    if not hasattr(closed_loop, 'compile'):          # NUMBA_DISABLE_JIT=1: the Python function
        return closed_loop
    from numba import typeof, types
    return closed_loop.compile((types.int64, types.int64, typeof(X)))
