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

Compiled with ``njit(cache=True)``. numba's cache checks only this file's own time stamp, not
the kernels it calls, so :func:`fresh_cache` drops this module's cache files whenever the
sources of either kernel change (a hash of the three files kept beside the cache).
"""

import glob
import hashlib
import os
import warnings

import numpy as np

from feso_smc_controller_pkg.core import kernel as CK
from feso_smc_controller_pkg.core.kernel import (QS_COLLECTIVE, QS_OUT_VCMD0, QS_PITCH,
                                                 QS_PITCH_RATE, QS_ROLL, QS_ROLL_RATE,
                                                 AS_LAT, AS_LON, AS_TAIL, AS_YAW_CONT, S_T_X1)
from trajectory_pkg.reference import ROW_FIELDS

from ..plant import kernel as PK

__all__ = ['closed_loop', 'FINISHED', 'ENVELOPE', 'FALLBACK', 'STEPPED', 'N_REF']

FINISHED, ENVELOPE, FALLBACK, STEPPED = 0, 1, 2, 3

N_REF = len(ROW_FIELDS)     # the reference table's columns (trajectory_pkg.reference_rows)
_PI = np.pi

advance_kernel = PK.advance_kernel
derivative_kernel = PK.derivative_kernel
position_step = CK.position_step
attitude_step = CK.attitude_step
pmin = CK.pmin
pmax = CK.pmax
all_finite = CK.all_finite


def _tel_row(T, row, reference, measurement, S, observer):
    """One ChannelTelemetry row (TEL_FIELDS order) from a channel's state row, as loops._tel."""
    T[row, 0] = reference
    T[row, 1] = measurement
    for j in range(8):
        if observer or j >= 6:
            T[row, 2 + j] = S[S_T_X1 + j]
        else:
            T[row, 2 + j] = np.nan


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


def _closed_loop(k0, k_end, n_steps, s, U, kt, kidx, D, dt_sub, nsub, vel0, R, attitude_mode,
                 E, sensing, ds, layer_mode, DB, dstate, SV, SS,
                 pP, pS, pC, pQ, pQS, pos_dec, pos_dt, pos_observer, collective_trim,
                 aP, aS, aC, aA, aAS, att_dec, att_dt, att_observer, L,
                 Srec, Crec, Tatt, Tpos, hold, hA, hP, counters):
    """Steps ``k0 .. k_end - 1`` of a lockstep run of ``n_steps`` states; returns (next step,
    status): FINISHED after the last state, STEPPED at ``k_end`` (advanced to it), ENVELOPE or
    FALLBACK as the module docstring says.

    s, U, kt[kidx[k]]: the plant kernel's state (14), input rows (nsub x 13) and the constants
    of step k; D (n x 9): wind NED, force, moment of step k (the U columns 4..12);
    E (n x 12): the estimate of step k (position, NED velocity, Euler, body rates), read by the
    controllers when ``sensing`` (else they read the truth), and then ``ds`` (14) holds the
    plant derivative at the new state after each advance; layer_mode 0: the plant alone
    (the command clipped, held over the period), 1: the aircraft layer without servos (the
    delayed command clipped), 2: with servos (SV, SS as _servo_update, one row per sub-step);
    DB (d x 4) and dstate (d, index): the command delay line (d = 0: none);
    R (n x N_REF): reference_rows (reference_at(t_k) flattened); L: collective min/max, lon max, lat max, tail min/max,
    reject limit. Records: Srec (n x 12) truth, Crec (n x 8) setpoint and command, Tatt/Tpos
    (n x 3/6 x 10) telemetry. hold (14): the held setpoint (10) and command (4); hA, hP the held
    telemetry; counters: commands, saturated commands. work is kt-independent scratch (vel0
    holds the step-k0 ground velocity; afterwards the kernel's own).
    """
    work = np.zeros((5, 14 + PK.N_BREAKDOWN))
    vel = np.empty(3)
    vel[:] = vel0
    demand = np.empty(4)
    clipped = np.empty(4)
    for k in range(k0, k_end):
        if k > k0:
            vel[:] = work[4, 14:17]
        for j in range(3):          # the truth: position, NED velocity, Euler, body rates
            Srec[k, j] = s[j]
            Srec[k, 3 + j] = vel[j]
            Srec[k, 6 + j] = s[6 + j]
            Srec[k, 9 + j] = s[9 + j]
        # what the controllers read: the flight computer's estimate, or the truth
        x = E[k] if sensing else Srec[k]
        pn, pe, pd = x[0], x[1], x[2]
        vn, ve, vd = x[3], x[4], x[5]
        phi, theta, psi = x[6], x[7], x[8]
        p, q, r = x[9], x[10], x[11]
        # position loop (PositionLoop.answer: a new period every pos_dec-th step, else held)
        if k % pos_dec == 0:
            if attitude_mode:
                if not all_finite((R[k, 12], R[k, 13], R[k, 14], R[k, 15], R[k, 16], R[k, 17],
                                   R[k, 18], R[k, 19], R[k, 20])):
                    return k, FALLBACK
                for j in range(9):
                    hold[j] = R[k, 12 + j]
                hold[9] = collective_trim
            else:
                rpn, rpe, rpd = R[k, 0], R[k, 1], R[k, 2]
                rvn, rve, rvd = R[k, 3], R[k, 4], R[k, 5]
                ran, rae, rad = R[k, 6], R[k, 7], R[k, 8]
                yaw, yr, yacc = R[k, 9], R[k, 10], R[k, 11]
                if not all_finite((pn, pe, pd, vn, ve, vd, phi, theta, psi, p, q, r, rpn, rpe,
                                   rpd, rvn, rve, rvd, ran, rae, rad, yaw, yr, yacc)):
                    return k, FALLBACK
                if not position_step(pP, pS, pC, pQ, pQS, pn, pe, pd, vn, ve, vd, phi, theta,
                                     psi, rpn, rpe, rpd, rvn, rve, rvd, ran, rae, rad, yaw, yr,
                                     pos_dt):
                    return k, FALLBACK
                hold[0] = pQS[QS_ROLL]
                hold[1] = pQS[QS_PITCH]
                hold[2] = yaw
                hold[3] = pQS[QS_ROLL_RATE]
                hold[4] = pQS[QS_PITCH_RATE]
                hold[5] = yr
                hold[6] = 0.0
                hold[7] = 0.0
                hold[8] = yacc
                hold[9] = pQS[QS_COLLECTIVE]
                # telemetry x, y, z (z up): reference and measurement as loops._tel
                tel_row(hP, 0, 1.0 * rpn, 1.0 * pn, pS[0], pos_observer)
                tel_row(hP, 1, 1.0 * rpe, 1.0 * pe, pS[1], pos_observer)
                tel_row(hP, 2, -1.0 * rpd, -1.0 * pd, pS[2], pos_observer)
                tel_row(hP, 3, pQS[QS_OUT_VCMD0], 1.0 * vn, pS[3], pos_observer)
                tel_row(hP, 4, pQS[QS_OUT_VCMD0 + 1], 1.0 * ve, pS[4], pos_observer)
                tel_row(hP, 5, pQS[QS_OUT_VCMD0 + 2], -1.0 * vd, pS[5], pos_observer)
        # attitude loop (AttitudeLoop.answer)
        if k % att_dec == 0:
            if not all_finite((phi, theta, psi, p, q, r, hold[0], hold[1], hold[2], hold[3],
                               hold[4], hold[5], hold[6], hold[7], hold[8], hold[9])):
                return k, FALLBACK
            if not attitude_step(aP, aS, aC, aA, aAS, phi, theta, psi, p, q, r, hold[0],
                                 hold[1], hold[2], hold[3], hold[4], hold[5], hold[6], hold[7],
                                 hold[8], hold[9], att_dt):
                return k, FALLBACK
            hold[10] = hold[9]
            hold[11] = aAS[AS_LON]
            hold[12] = aAS[AS_LAT]
            hold[13] = aAS[AS_TAIL]
            yaw_meas = aAS[AS_YAW_CONT]
            yaw_ref = yaw_meas + ((hold[2] - yaw_meas + _PI) % (2.0 * _PI) - _PI)
            tel_row(hA, 0, hold[0], phi, aS[0], att_observer)
            tel_row(hA, 1, hold[1], theta, aS[1], att_observer)
            tel_row(hA, 2, yaw_ref, yaw_meas, aS[2], att_observer)
        # records of step k
        Crec[k, 0] = hold[0]
        Crec[k, 1] = hold[1]
        Crec[k, 2] = hold[2]
        Crec[k, 3] = hold[9]
        for j in range(4):
            Crec[k, 4 + j] = hold[10 + j]
        Tatt[k] = hA
        if not attitude_mode:
            Tpos[k] = hP
        # command intake (Simulator.apply_command): a command it would reject is not ours
        a, b, c, d = hold[10], hold[11], hold[12], hold[13]
        if not (all_finite((a, b, c, d))
                and pmax(pmax(pmax(abs(a), abs(b)), abs(c)), abs(d)) <= L[6]):
            return k, FALLBACK
        for j in range(4):
            clipped[j] = hold[10 + j]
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
                    DB[i, j] = hold[10 + j]
                dstate[1] = i + 1 if i + 1 < dstate[0] else 0
            else:
                for j in range(4):
                    demand[j] = hold[10 + j]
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
            for i in range(9):
                U[j, 4 + i] = D[k, i]
        inside = advance_kernel(s, U[0:rows], kt[kidx[k]], dt_sub, nsub, work)
        if sensing:
            # the accelerometer's derivative at the new state (Simulator._sense): the inputs of
            # the last sub-step, the disturbance of this step
            derivative_kernel(s, U[rows - 1], kt[kidx[k]], ds, work[1, 14:])
        if not inside:
            vel0[:] = work[4, 14:17]
            return k + 1, ENVELOPE
    vel0[:] = work[4, 14:17]
    return k_end, STEPPED


def sources_digest():
    """sha256 of this module's source and of both kernels' sources (hex)."""
    h = hashlib.sha256()
    for path in (__file__, PK.__file__, CK.__file__):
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
