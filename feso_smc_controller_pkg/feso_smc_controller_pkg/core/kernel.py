"""The control law's compiled hot path (numba): the fuzzy tuner, the observers, one channel step.

One source for every caller. :class:`~.fuzzy.FuzzyGainTuner`, :class:`~.observer.ESO`,
:class:`~.observer.FESO`, :class:`~.observer.ReducedESO`, :class:`~.smc.OutputLimiter` and
:class:`~.smc.ChannelController` keep their state in float64 arrays laid out as below and call
these functions on them; the cascade (:mod:`~.cascade`) calls :func:`attitude_step` and
:func:`position_channels`, which call :func:`channel_step` inside compiled code. The controller
nodes and the in-process runner therefore run the same machine code.

Bit-identical to the pure-Python law it replaced (docs/control.md, "Compiled kernel"): the same
scalar operations in the same order, IEEE double arithmetic, no ``fastmath``; ``min``/``max``
are written out with Python's tie rule (the first argument wins a tie), so signed zeros come
out as CPython's did. Tests: ``test_core_kernel.py`` compares the compiled functions with their
own Python source (``.py_func``) bit for bit on random inputs, and the pinned tests of the law
are unchanged.

Compiled with ``njit(cache=True)`` (at the end of this file): the machine code is cached in
``__pycache__`` beside this file, so only the first start after a clone or an edit compiles.
With ``NUMBA_DISABLE_JIT=1`` (mutation testing, ``scripts/mutation.sh core``), or without numba,
the same functions run as Python.
"""

import math
import warnings

import numpy as np

try:
    from numba import njit
    HAVE_NUMBA = True
except ImportError:            # pragma: no cover - numba is pinned in requirements-jazzy.txt
    HAVE_NUMBA = False

    def njit(*args, **kwargs):
        """Stand-in for numba.njit: the function itself (plain Python, same results)."""
        if len(args) == 1 and callable(args[0]) and not kwargs:
            return args[0]
        return lambda f: f

# Law codes (P_LAW) ---------------------------------------------------------------------------------
LAW_SMC, LAW_ESO_SMC, LAW_FESO_SMC, LAW_SMC_BL, LAW_FESO_SMC_GYRO = range(5)
# LAW_FESO_SMC_GYRO is the reduced-order law of every observer type (x2 measured, x3 observed;
# the tuner on or off by P_ENABLED): feso_smc_gyro's attitude loop, every loop of feso_smc_ro,
# any loop whose gain file says observer_order: reduced
LAW_REDUCED = LAW_FESO_SMC_GYRO
LAW_CODES = {'smc': LAW_SMC, 'eso_smc': LAW_ESO_SMC, 'feso_smc': LAW_FESO_SMC,
             'smc_bl': LAW_SMC_BL, 'feso_smc_gyro': LAW_FESO_SMC_GYRO,
             'feso_smc_ro': LAW_REDUCED}
# Tuner error codes (P_ERROR), in observer.TUNER_ERRORS order; tuner methods (P_METHOD)
ERR_INNOVATION, ERR_NEGATIVE, ERR_TRACKING = range(3)
METHOD_WEIGHTED, METHOD_CENTROID = range(2)

# Layout of a channel's parameter row P (float64) ----------------------------------------------
(P_LAW, P_C, P_EPS, P_K, P_B0, P_PHI, P_DM, P_DR, P_UMIN, P_UMAX, P_RATE,
 P_ZETA, P_LIN1, P_LIN2, P_A1, P_A2, P_HMAX,
 P_BN1, P_BN2, P_BN3, P_LO1, P_HI1, P_LO2, P_HI2, P_LO3, P_HI3,
 P_ESC, P_DESC, P_DS1, P_DS2, P_DS3, P_ERROR, P_ENABLED, P_METHOD,
 P_L3B, P_RESC, P_RDESC, P_ULAG) = range(38)
N_PARAMS = 38
# P_ULAG: the reduced ESO's input-lag model (s, >= 0; 0 = none, the law as before): the observer's
# b0·u passes through a first-order lag of this design time constant (the "lagged-input ESO",
# docs/control.md "Input-lag model"); set for the velocity loop by velocity.input_lag_s

# Layout of a channel's state row S (float64; flags are 0.0 / 1.0) ------------------------------
(S_U, S_LAST, S_HAS_LAST,
 S_X1, S_X2, S_X3, S_B1, S_B2, S_B3, S_INIT, S_EPREV, S_HAS_EPREV,
 S_X2PREV, S_HAS_X2PREV, S_INNOV,
 S_T_X1, S_T_X2, S_T_X3, S_T_B1, S_T_B2, S_T_B3, S_T_S, S_T_U, S_T_BAD, S_FAULTS,
 S_UF) = range(26)
N_STATE = 26
# S_UF: the lagged input u_f of the reduced ESO's input-lag model (P_ULAG > 0)
# S_T_X1 .. S_T_U: the telemetry row (x̂1, x̂2, x̂3, β1, β2, β3, s, u); S_T_BAD the bad-input
# mask of the last step (0: healthy)

# Attitude loop: parameters A (output_to_blade_pitch K, trim) and state AS ------------------------
A_K0, A_K1, A_K2, A_TRIM0, A_TRIM1, A_TRIM2 = range(6)
N_ATT_PARAMS = 6
(AS_YAW_RAW, AS_HAS_YAW, AS_YAW_CONT, AS_LON, AS_LAT, AS_TAIL) = range(6)
N_ATT_STATE = 6

# Position/velocity loops: parameters Q and state QS -------------------------------------------
(Q_POS_RATE_MODE, Q_VEL_RATE_MODE, Q_PLIM0, Q_PLIM1, Q_PLIM2, Q_VLIM0, Q_VLIM1, Q_VLIM2,
 Q_KK0, Q_KK1, Q_COL_PER_U, Q_COL_TRIM, Q_ACC_TAU, Q_NO_FF, Q_JERK_FF, Q_ACC_MEASURED) = range(16)
N_POS_PARAMS = 16
# Q_ACC_MEASURED: 1 = the velocity channels' ẏ is the measured ground acceleration handed to
# position_step (an, ae, ad: HeliState.acceleration_ground; velocity.acceleration_source:
# measured); 0 (default) = the backward difference of the velocity (the paper's ẏ)
# Q_JERK_FF: 1 = the velocity channels get the reference's jerk as ẍ_g (the backward difference of
# the reference acceleration over the outer period; velocity.jerk_feed_forward); 0 (default) = 0
# Q_ACC_TAU: time constant (s) of the first-order filter on the velocity loop's measured
# acceleration (the backward difference of the velocity, or the measured acceleration with
# Q_ACC_MEASURED); 0 = unfiltered (the raw difference: the paper's ẏ).
# Q_NO_FF: 1 = the position channels get no feed-forward (ẋ_g = ẍ_g = 0: the ablation's
# "feed-forward off"); 0 (default) = the reference's velocity and acceleration
(QS_VPREV0, QS_VPREV1, QS_VPREV2, QS_HAS_VPREV, QS_VCMD0, QS_VCMD1, QS_VCMD2, QS_TILT0, QS_TILT1,
 QS_COL_OFFSET,
 QS_ROLL, QS_PITCH, QS_ROLL_RATE, QS_PITCH_RATE, QS_COLLECTIVE,
 QS_OUT_VCMD0, QS_OUT_VCMD1, QS_OUT_VCMD2, QS_OUT_TILT0, QS_OUT_TILT1,
 QS_ACC0, QS_ACC1, QS_ACC2, QS_AREF0, QS_AREF1, QS_AREF2, QS_HAS_AREF) = range(27)
N_POS_STATE = 27

# Bits of channel_step's bad-input mask, in the order the fault message names them
BAD_NAMES = ('x_g', 'xd_g', 'xdd_g', 'y', 'dt', 'ydot')


def _pmin(a, b):
    """Python's ``min(a, b)``: ``b`` only if ``b < a``."""
    return b if b < a else a


def _pmax(a, b):
    """Python's ``max(a, b)``: ``b`` only if ``b > a``."""
    return b if b > a else a


def _clip_unit(v):
    """``max(-1.0, min(1.0, v))`` as Python evaluates it (NaN gives 1.0)."""
    return pmax(-1.0, pmin(1.0, v))


# Fuzzy tuner (eq. 17 and the max-min centroid) --------------------------------------------------
def _locate(x):
    """Clip x to [-1, 1]; return (lower level index i in 0..3, weight t of level i+1)."""
    if x <= -1.0:
        return 0, 0.0
    if x >= 1.0:
        return 3, 1.0
    p = (x + 1.0) * 2.0
    i = int(p)
    if i > 3:
        i = 3
    return i, p - i


def __centroid5(s0, s1, s2, s3, s4):
    """Exact area centroid of max_i min(S_i, tri_i(y)) on y in [-1, 1] (fuzzy._centroid)."""
    s = (s0, s1, s2, s3, s4)
    area = 0.0
    moment = 0.0
    cand = np.empty(6)
    for m in range(4):
        sa = s[m]
        sb = s[m + 1]
        if sa == 0.0 and sb == 0.0:
            continue
        g = -1.0 + 0.5 * m
        # the break points of the two clipped triangles on t in [0, 1]: t = 0 first (every other
        # one is >= 0, as S_i is in [0, 1]), the other six sorted (insertion sort); a repeated
        # one makes a zero-width segment that adds exactly 0.0, so the set of the Python
        # version (sorted(set(...))) is not needed for the same bits
        cand[0] = 1.0
        cand[1] = 0.5
        cand[2] = 1.0 - sa
        cand[3] = sb
        cand[4] = sa
        cand[5] = 1.0 - sb
        for a in range(1, 6):
            v = cand[a]
            b = a - 1
            while b >= 0 and cand[b] > v:
                cand[b + 1] = cand[b]
                b -= 1
            cand[b + 1] = v
        prev_y = g               # t = 0: mu = max(min(sa, 1), min(sb, 0)) = sa
        prev_mu = sa
        for c in range(6):
            tt = cand[c]
            a1 = sa if sa < 1.0 - tt else 1.0 - tt
            b1 = sb if sb < tt else tt
            mu = a1 if a1 > b1 else b1
            y = g + 0.5 * tt
            h = y - prev_y
            area += 0.5 * h * (prev_mu + mu)
            moment += h / 6.0 * (prev_mu * (2.0 * prev_y + y) + mu * (prev_y + 2.0 * y))
            prev_y = y
            prev_mu = mu
    return moment / area


def _level_degrees(cells, e, de, table):
    """Output-level degrees S_0..S_4 of rule table ``table`` (0..2) for clipped inputs e, de.

    ``cells[i, j, table]`` holds the output levels of the rules (i, j), (i, j+1), (i+1, j),
    (i+1, j+1) of the cell the inputs fall in (FuzzyGainTuner._cells); AND = min, the rules of
    one output level aggregated by max.
    """
    i, t = locate(e)
    j, u = locate(de)
    t0 = 1.0 - t
    u0 = 1.0 - u
    w0 = t0 if t0 < u0 else u0
    w1 = t0 if t0 < u else u
    w2 = t if t < u0 else u0
    w3 = t if t < u else u
    s = np.zeros(5)
    s[cells[i, j, table, 0]] = w0
    l1 = cells[i, j, table, 1]
    if w1 > s[l1]:
        s[l1] = w1
    l2 = cells[i, j, table, 2]
    if w2 > s[l2]:
        s[l2] = w2
    l3 = cells[i, j, table, 3]
    if w3 > s[l3]:
        s[l3] = w3
    return s


def _fuzzy_output(cells, method, e, de, table):
    """Normalised gain change of rule table ``table`` (0..2): eq. 17 or the centroid."""
    s = level_degrees(cells, e, de, table)
    if method == METHOD_CENTROID:
        return _centroid5(s[0], s[1], s[2], s[3], s[4])
    # eq. 17 with g = (-1, -0.5, 0, 0.5, 1)
    return (-s[0] - 0.5 * s[1] + 0.5 * s[3] + s[4]) / (s[0] + s[1] + s[2] + s[3] + s[4])


def _fuzzy_evaluate(cells, method, e, de):
    """(Δβ1, Δβ2, Δβ3) for clipped, finite inputs (FuzzyGainTuner.evaluate)."""
    return (fuzzy_output(cells, method, e, de, 0), fuzzy_output(cells, method, e, de, 1),
            fuzzy_output(cells, method, e, de, 2))


# Observers ----------------------------------------------------------------------------------------
def _substeps(P, dt):
    """Euler sub-steps N for a period dt: ceil(dt / h_max), at least 1 (ESO.substeps_for)."""
    return max(1, int(math.ceil(dt / P[P_HMAX] - 1e-9)))


def _eso_reset(P, S, y, ydot):
    """x̂ = (y, ẏ, 0), gains nominal, initialised; the tuner's ė history cleared (FESO.reset)."""
    S[S_X1] = y
    S[S_X2] = ydot
    S[S_X3] = 0.0
    S[S_B1] = P[P_BN1]
    S[S_B2] = P[P_BN2]
    S[S_B3] = P[P_BN3]
    S[S_INIT] = 1.0
    S[S_EPREV] = 0.0
    S[S_HAS_EPREV] = 0.0


def _eso_integrate(P, S, y, u, dt):
    """Eq. 13 with fal (eq. 14), N forward-Euler sub-steps, y and u held (the ESO's period)."""
    x1 = S[S_X1]
    x2 = S[S_X2]
    x3 = S[S_X3]
    b1 = S[S_B1]
    b2 = S[S_B2]
    b3 = S[S_B3]
    z = P[P_ZETA]
    l1 = P[P_LIN1]
    l2 = P[P_LIN2]
    a1 = P[P_A1]
    a2 = P[P_A2]
    bu = P[P_B0] * u
    n = substeps(P, dt)
    h = dt / n
    for _ in range(n):
        e = x1 - y                                    # eq. 13
        ae = abs(e)
        if ae <= z:                                   # eq. 14
            f1 = e * l1
            f2 = e * l2
        else:
            f1 = math.copysign(ae ** a1, e)
            f2 = math.copysign(ae ** a2, e)
        d1 = x2 - b1 * e
        d2 = x3 - b2 * f1 + bu
        d3 = -b3 * f2
        x1 += h * d1
        x2 += h * d2
        x3 += h * d3
    S[S_X1] = x1
    S[S_X2] = x2
    S[S_X3] = x3


def _tuner_inputs(S, e, dt, e_scale, de_scale):
    """The tuner's clipped inputs (e/e_scale, ė/de_scale) for the error e of this period;
    ė is the backward difference of e (0 at the first tuned update), e is kept for the next."""
    de = 0.0 if S[S_HAS_EPREV] == 0.0 else (e - S[S_EPREV]) / dt
    S[S_EPREV] = e
    S[S_HAS_EPREV] = 1.0
    return clip_unit(e / e_scale), clip_unit(de / de_scale)


def _feso_update(P, S, cells, y, u, dt, x_g, tune):
    """One observer period: eq. 16 gain update (``tune``), then eq. 13 (FESO.update, ESO.update).

    The tuner's e: x̂1 − y, y − x̂1 or x_g − y (P_ERROR); ė the backward difference (0 first).
    """
    if S[S_INIT] == 0.0:
        eso_reset(P, S, y, 0.0)
    if tune:
        err = P[P_ERROR]
        if err == ERR_INNOVATION:
            e = S[S_X1] - y
        elif err == ERR_NEGATIVE:
            e = y - S[S_X1]
        else:
            e = x_g - y
        en, den = tuner_inputs(S, e, dt, P[P_ESC], P[P_DESC])
        method = int(P[P_METHOD])
        for j in range(3):
            d = fuzzy_output(cells, method, en, den, j)
            lo = P[P_LO1 + 2 * j]
            hi = P[P_HI1 + 2 * j]
            b = S[S_B1 + j] + P[P_DS1 + j] * d                 # eq. 16
            S[S_B1 + j] = lo if b < lo else (hi if b > hi else b)
    eso_integrate(P, S, y, u, dt)


def _reduced_reset(P, S, ydot, have_ydot):
    """x̂3 = 0, β3 nominal; the next update records ẏ (or this one, ``have_ydot``)."""
    S[S_X3] = 0.0
    S[S_INNOV] = 0.0
    S[S_B3] = P[P_BN3]
    S[S_X2PREV] = ydot if have_ydot else 0.0
    S[S_HAS_X2PREV] = 1.0 if have_ydot else 0.0
    S[S_EPREV] = 0.0
    S[S_HAS_EPREV] = 0.0
    S[S_INIT] = 1.0 if have_ydot else 0.0
    S[S_UF] = 0.0


def _reduced_bandwidth(P, beta3):
    """L = (β3·ζ^(λ2−1))^(1/3) (ReducedESO.bandwidth)."""
    return (beta3 * P[P_L3B]) ** (1.0 / 3.0)


def _reduced_update(P, S, cells, y, ydot, u, dt, x_g):
    """One period of the reduced-order ESO (ReducedESO.update); returns x̂3."""
    if S[S_INIT] == 0.0:
        reduced_reset(P, S, ydot, True)
        nu = 0.0
    else:
        u_in = u
        tau = P[P_ULAG]
        if tau > 0.0:
            # input-lag model: u_f' = (u − u_f)/τ, u held over dt; the prediction takes the mean
            # of u_f over the period, ū = u + (u_f0 − u)·(τ/dt)·(1 − e^(−dt/τ)) (exact)
            decay = math.exp(-dt / tau)
            uf0 = S[S_UF]
            u_in = u + (uf0 - u) * (tau / dt) * (1.0 - decay)
            S[S_UF] = u + (uf0 - u) * decay
        nu = S[S_X2PREV] + dt * (S[S_X3] + P[P_B0] * u_in) - ydot
    S[S_INNOV] = nu
    if P[P_ENABLED] != 0.0:
        err = P[P_ERROR]
        if err == ERR_INNOVATION:
            e = nu
        elif err == ERR_NEGATIVE:
            e = -nu
        else:
            e = x_g - y
        en, den = tuner_inputs(S, e, dt, P[P_RESC], P[P_RDESC])
        d3 = fuzzy_output(cells, int(P[P_METHOD]), en, den, 2)      # Table 3 (the x̂3 gain)
        lo = P[P_LO3]
        hi = P[P_HI3]
        b = S[S_B3] + P[P_DS3] * d3                                  # eq. 16
        S[S_B3] = lo if b < lo else (hi if b > hi else b)
    gain = (1.0 - math.exp(-reduced_bandwidth(P, S[S_B3]) * dt)) / dt
    S[S_X3] -= gain * nu
    S[S_X2PREV] = ydot
    S[S_HAS_X2PREV] = 1.0
    return S[S_X3]


# The channel law -------------------------------------------------------------------------------
def _limiter_apply(u, dt, last, has_last, u_min, u_max, rate_max):
    """Rate limit |du/dt| <= rate_max from ``last`` (if any), then clip (OutputLimiter.apply)."""
    if has_last and math.isfinite(rate_max):
        step = rate_max * dt
        u = pmin(pmax(u, last - step), last + step)
    return pmin(pmax(u, u_min), u_max)


def _switching(s, boundary_layer):
    """sgn(s) (0 at 0), or sat(s/φ) if φ > 0 (smc.switching)."""
    if boundary_layer > 0.0:
        v = s / boundary_layer
        return -1.0 if v < -1.0 else (1.0 if v > 1.0 else v)
    return 1.0 if s > 0.0 else (-1.0 if s < 0.0 else 0.0)


def _channel_step(P, S, cells, x_g, xd_g, xdd_g, y, ydot, dt):
    """One step of a channel's law (ChannelController.step); returns the bad-input mask.

    0: u is in S[S_U], the telemetry in S[S_T_X1:S_T_U + 1]. Otherwise bit k names
    BAD_NAMES[k]: nothing is integrated, the fault count goes up and the held u is reported.
    """
    law = P[P_LAW]
    uses_rate = law == LAW_SMC or law == LAW_SMC_BL or law == LAW_FESO_SMC_GYRO
    # a finite sum means every term is finite (NaN/inf propagate)
    ok = math.isfinite(x_g + xd_g + xdd_g + y + dt + (ydot if uses_rate else 0.0)) and dt > 0.0
    if not ok:
        bad = 0
        if not math.isfinite(x_g):
            bad |= 1
        if not math.isfinite(xd_g):
            bad |= 2
        if not math.isfinite(xdd_g):
            bad |= 4
        if not math.isfinite(y):
            bad |= 8
        if not math.isfinite(dt):
            bad |= 16
        if uses_rate and not math.isfinite(ydot):
            bad |= 32
        if bad == 0 and not dt > 0.0:
            bad = 16
        if bad != 0:
            S[S_FAULTS] += 1.0
            S[S_T_U] = S[S_U]
            S[S_T_BAD] = bad
            return bad
    c = P[P_C]
    if law == LAW_SMC or law == LAW_SMC_BL:
        x1 = y
        x2 = ydot
        s = c * (x_g - x1) + (xd_g - x2)                            # eq. 5
        sw = switching(s, P[P_PHI])
        x3 = P[P_DM] - P[P_DR] * sw                                  # d̂ from [dL, dU]
        b1 = 0.0
        b2 = 0.0
        b3 = 0.0
    elif law == LAW_FESO_SMC_GYRO:
        x3 = reduced_update(P, S, cells, y, ydot, S[S_U], dt, x_g)   # reduced-order ESO
        x1 = y
        x2 = ydot
        s = c * (x_g - x1) + (xd_g - x2)                            # eq. 19, x̂1 = y, x̂2 = ẏ
        sw = switching(s, P[P_PHI])
        b1 = 0.0
        b2 = 0.0
        b3 = S[S_B3]
    else:
        feso_update(P, S, cells, y, S[S_U], dt, x_g, law == LAW_FESO_SMC)   # eq. 13 / 16
        x1 = S[S_X1]
        x2 = S[S_X2]
        x3 = S[S_X3]
        s = c * (x_g - x1) + (xd_g - x2)                            # eq. 19
        sw = switching(s, P[P_PHI])
        b1 = S[S_B1]
        b2 = S[S_B2]
        b3 = S[S_B3]
    u_raw = (P[P_EPS] * sw + P[P_K] * s + xdd_g + c * (xd_g - x2) - x3) / P[P_B0]  # eq. 12/18
    u = limiter_apply(u_raw, dt, S[S_LAST], S[S_HAS_LAST] != 0.0, P[P_UMIN], P[P_UMAX],
                      P[P_RATE])
    S[S_LAST] = u
    S[S_HAS_LAST] = 1.0
    S[S_U] = u
    S[S_T_X1] = x1
    S[S_T_X2] = x2
    S[S_T_X3] = x3
    S[S_T_B1] = b1
    S[S_T_B2] = b2
    S[S_T_B3] = b3
    S[S_T_S] = s
    S[S_T_U] = u
    S[S_T_BAD] = 0.0
    return 0


# The cascade --------------------------------------------------------------------------------------
def _wrap_pi(a):
    """Wrap an angle to [−π, π) (Python's float %: the sign of the divisor)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


def _euler_rates(phi, theta, p, q, r):
    """Z-Y-X Euler rates (φ̇, θ̇, ψ̇) from body rates (p, q, r), α̇ = E(φ, θ)·ω (eq. 25/29)."""
    sp = math.sin(phi)
    cp = math.cos(phi)
    ct = math.cos(theta)
    tt = math.tan(theta)
    return (p + sp * tt * q + cp * tt * r, cp * q - sp * r, (sp * q + cp * r) / ct)


def _all_finite(values):
    """True if every value is finite."""
    for v in values:
        if not math.isfinite(v):
            return False
    return True


def _attitude_step(P, S, C, A, AS, phi, theta, psi, p, q, r, roll, pitch, yaw, roll_rate,
                  pitch_rate, yaw_rate, roll_acc, pitch_acc, yaw_acc, collective, dt):
    """One attitude step (AttitudeController.step): False (nothing done) on a non-finite input
    or dt <= 0; else the three channels stepped and the blade-pitch command in AS."""
    if not (all_finite((phi, theta, psi, p, q, r, roll, pitch, yaw, roll_rate, pitch_rate,
                        yaw_rate, roll_acc, pitch_acc, yaw_acc, collective, dt)) and dt > 0.0):
        return False
    rphi, rtheta, rpsi = euler_rates(phi, theta, p, q, r)
    # continuous yaw: unwrap the measurement, bring the reference next to it
    if AS[AS_HAS_YAW] == 0.0:
        AS[AS_YAW_CONT] = psi
    else:
        AS[AS_YAW_CONT] += wrap_pi(psi - AS[AS_YAW_RAW])
    AS[AS_YAW_RAW] = psi
    AS[AS_HAS_YAW] = 1.0
    yc = AS[AS_YAW_CONT]
    yaw_g = yc + wrap_pi(yaw - yc)
    channel_step(P[0], S[0], C[0], roll, roll_rate, roll_acc, phi, rphi, dt)
    channel_step(P[1], S[1], C[1], pitch, pitch_rate, pitch_acc, theta, rtheta, dt)
    channel_step(P[2], S[2], C[2], yaw_g, yaw_rate, yaw_acc, yc, rpsi, dt)
    AS[AS_LON] = A[A_TRIM1] + A[A_K1] * S[1, S_U]
    AS[AS_LAT] = A[A_TRIM0] + A[A_K0] * S[0, S_U]
    AS[AS_TAIL] = A[A_TRIM2] + A[A_K2] * S[2, S_U]
    return True


def _tilt_to_attitude(u_x, u_y, yaw_rad):
    """NED tilt demand (rad) -> (roll, pitch) commands (rad) at heading ψ."""
    c = math.cos(yaw_rad)
    s = math.sin(yaw_rad)
    u_f = c * u_x + s * u_y
    u_r = -s * u_x + c * u_y
    return u_r, -u_f


def __set_applied(S, u):
    S[S_U] = u
    S[S_LAST] = u
    S[S_HAS_LAST] = 1.0


def _position_step(P, S, C, Q, QS, pn, pe, pd, vn, ve, vd, an, ae, ad, phi, theta, psi, rpn,
                  rpe, rpd, rvn, rve, rvd, ran, rae, rad, ryaw, ryaw_rate, dt):
    """One position + velocity step (PositionVelocityController.step): False (nothing done) on
    a non-finite input or dt <= 0; else the six channels stepped and the setpoint in QS.

    (an, ae, ad): the measured ground acceleration (NED, m/s²), read only with Q_ACC_MEASURED
    (then it must be finite; otherwise it is not looked at: NaN is fine)."""
    measured = Q[Q_ACC_MEASURED] != 0.0
    if not (all_finite((pn, pe, pd, vn, ve, vd, phi, theta, psi, rpn, rpe, rpd, rvn, rve, rvd,
                        ran, rae, rad, ryaw, ryaw_rate, dt)) and dt > 0.0):
        return False
    if measured and not all_finite((an, ae, ad)):
        return False
    # NED -> (north, east, up)
    p = (1.0 * pn, 1.0 * pe, -1.0 * pd)
    v = (1.0 * vn, 1.0 * ve, -1.0 * vd)
    pr = (1.0 * rpn, 1.0 * rpe, -1.0 * rpd)
    vr = (1.0 * rvn, 1.0 * rve, -1.0 * rvd)
    ar = (1.0 * ran, 1.0 * rae, -1.0 * rad)
    if Q[Q_NO_FF] != 0.0:
        vr = (0.0, 0.0, 0.0)
        ar = (0.0, 0.0, 0.0)
    have_acc = True
    if measured:
        # the measured acceleration (NED -> north, east, up)
        acc = (1.0 * an, 1.0 * ae, -1.0 * ad)
    elif QS[QS_HAS_VPREV] == 0.0:
        acc = (0.0, 0.0, 0.0)
        have_acc = False
    else:
        acc = ((v[0] - QS[QS_VPREV0]) / dt, (v[1] - QS[QS_VPREV1]) / dt,
               (v[2] - QS[QS_VPREV2]) / dt)
    tau = Q[Q_ACC_TAU]
    if have_acc and tau > 0.0:
        # first-order low-pass of either source, exact for a held input over dt
        g = 1.0 - math.exp(-dt / tau)
        for i in range(3):
            QS[QS_ACC0 + i] += g * (acc[i] - QS[QS_ACC0 + i])
        acc = (QS[QS_ACC0], QS[QS_ACC1], QS[QS_ACC2])
    QS[QS_VPREV0] = v[0]
    QS[QS_VPREV1] = v[1]
    QS[QS_VPREV2] = v[2]
    QS[QS_HAS_VPREV] = 1.0
    jerk = (0.0, 0.0, 0.0)
    if Q[Q_JERK_FF] != 0.0:
        if QS[QS_HAS_AREF] != 0.0:
            jerk = ((ar[0] - QS[QS_AREF0]) / dt, (ar[1] - QS[QS_AREF1]) / dt,
                    (ar[2] - QS[QS_AREF2]) / dt)
        QS[QS_AREF0] = ar[0]
        QS[QS_AREF1] = ar[1]
        QS[QS_AREF2] = ar[2]
        QS[QS_HAS_AREF] = 1.0
    v_cmd = np.empty(3)
    vd_cmd = np.empty(3)
    for i in range(3):
        channel_step(P[i], S[i], C[i], pr[i], vr[i], ar[i], p[i], v[i], dt)
        u = S[i, S_U]
        if Q[Q_POS_RATE_MODE] != 0.0:
            # velocity_rate: v̇_cmd = b0·u, so p̈ = x3 + b0·u (eq. 2)
            b0 = P[i, P_B0]
            lim = Q[Q_PLIM0 + i]
            old = QS[QS_VCMD0 + i]
            new = pmin(pmax(old + b0 * u * dt, -lim), lim)
            QS[QS_VCMD0 + i] = new
            _set_applied(S[i], (new - old) / (b0 * dt))   # the observer sees the clipped rate
            v_cmd[i] = new
            vd_cmd[i] = (new - old) / dt
        else:
            v_cmd[i] = u
            vd_cmd[i] = ar[i]      # paper reading: a_ref as ẋ_g (true dv_cmd/dt unknown)
    for i in range(3):
        channel_step(P[3 + i], S[3 + i], C[3 + i], v_cmd[i], vd_cmd[i], jerk[i], v[i], acc[i], dt)
    uv0 = S[3, S_U]
    uv1 = S[4, S_U]
    uv2 = S[5, S_U]
    if Q[Q_VEL_RATE_MODE] != 0.0:
        # tilt_rate: tilt rate = (b0/g)·u; collective rate = K_col·u_z (eq. 2)
        rates = np.empty(2)
        uvs = (uv0, uv1)
        for i in range(2):
            kk = Q[Q_KK0 + i]
            lim = Q[Q_VLIM0 + i]
            old = QS[QS_TILT0 + i]
            new = pmin(pmax(old + kk * uvs[i] * dt, -lim), lim)
            QS[QS_TILT0 + i] = new
            _set_applied(S[3 + i], (new - old) / (kk * dt))
            rates[i] = (new - old) / dt
        kc = Q[Q_COL_PER_U]
        lim = Q[Q_VLIM2]
        old = QS[QS_COL_OFFSET]
        new = pmin(pmax(old + kc * uv2 * dt, -lim), lim)
        QS[QS_COL_OFFSET] = new
        _set_applied(S[5], (new - old) / (kc * dt))
        roll, pitch = tilt_to_attitude(QS[QS_TILT0], QS[QS_TILT1], psi)
        roll_rate, pitch_rate = tilt_to_attitude(rates[0], rates[1], psi)
        tilt0 = QS[QS_TILT0]
        tilt1 = QS[QS_TILT1]
        collective = Q[Q_COL_TRIM] + new
    else:
        roll, pitch = tilt_to_attitude(uv0, uv1, psi)
        roll_rate = 0.0
        pitch_rate = 0.0
        tilt0 = uv0
        tilt1 = uv1
        collective = Q[Q_COL_TRIM] + Q[Q_COL_PER_U] * uv2
    QS[QS_ROLL] = roll
    QS[QS_PITCH] = pitch
    QS[QS_ROLL_RATE] = roll_rate
    QS[QS_PITCH_RATE] = pitch_rate
    QS[QS_COLLECTIVE] = collective
    QS[QS_OUT_VCMD0] = v_cmd[0]
    QS[QS_OUT_VCMD1] = v_cmd[1]
    QS[QS_OUT_VCMD2] = v_cmd[2]
    QS[QS_OUT_TILT0] = tilt0
    QS[QS_OUT_TILT1] = tilt1
    return True


def _compile(py_func):
    """njit(cache=True), or njit without a cache when no cache directory is writable.

    numba caches in ``__pycache__`` beside this file, else in ``NUMBA_CACHE_DIR`` / the user's
    cache directory; when none is writable it refuses ``cache=True`` with a RuntimeError: then
    the kernel is compiled at each start (a few seconds, same code). Not mutated: mutation
    testing runs with the JIT disabled, where this function cannot act.
    """
    # pragma: no mutate block
    try:
        return njit(cache=True)(py_func)
    except RuntimeError as exc:
        warnings.warn(f'feso_smc_controller_pkg.core.kernel: numba cannot cache '
                      f'{py_func.__name__} ({exc}); it is compiled at each start',
                      RuntimeWarning, stacklevel=2)
        return njit(py_func)


# Compiled here, not with a decorator: mutmut (scripts/mutation.sh core) does not mutate
# decorated functions, and with NUMBA_DISABLE_JIT=1 (set there) njit returns the Python function
# itself. The functions call each other through these names (compiled calls inside numba).
pmin = _compile(_pmin)
pmax = _compile(_pmax)
clip_unit = _compile(_clip_unit)
locate = _compile(_locate)
_centroid5 = _compile(__centroid5)
level_degrees = _compile(_level_degrees)
fuzzy_output = _compile(_fuzzy_output)
fuzzy_evaluate = _compile(_fuzzy_evaluate)
substeps = _compile(_substeps)
eso_reset = _compile(_eso_reset)
eso_integrate = _compile(_eso_integrate)
tuner_inputs = _compile(_tuner_inputs)
feso_update = _compile(_feso_update)
reduced_reset = _compile(_reduced_reset)
reduced_bandwidth = _compile(_reduced_bandwidth)
reduced_update = _compile(_reduced_update)
limiter_apply = _compile(_limiter_apply)
switching = _compile(_switching)
channel_step = _compile(_channel_step)
wrap_pi = _compile(_wrap_pi)
euler_rates = _compile(_euler_rates)
all_finite = _compile(_all_finite)
attitude_step = _compile(_attitude_step)
tilt_to_attitude = _compile(_tilt_to_attitude)
_set_applied = _compile(__set_applied)
position_step = _compile(_position_step)
