"""The plant's compiled hot path: the state derivative and the RK4 sub-step loop (numba).

One source for every caller: :func:`heli_sim_pkg.plant.model.make_derivative` (trim,
effectiveness, the aircraft layer's accelerometer, tests) calls :func:`derivative_kernel`, and
:meth:`heli_sim_pkg.plant.model.HeliPlant.step` / ``advance`` (the ``heli_sim`` node and the
in-process runner through :class:`heli_sim_pkg.sim.simulator.Simulator`) call :func:`advance_kernel`,
which integrates all the sub-steps of one state period in one compiled call.

Bit-identical to the pure-Python plant it replaced (docs/plant.md, "Compiled kernel"): the same
``math`` scalar operations in the same order, IEEE double arithmetic, no ``fastmath`` (no
reassociation, no fused multiply-add), the constants computed in Python by
:func:`pack_constants` exactly as the former closure computed them. Tests:
``test/test_plant_kernel.py`` compares the compiled kernels with their own Python source
(``kernel.py_func``) bit for bit on random states and inputs; the pinned plant tests are
unchanged.

``@njit(cache=True)``: the machine code is cached in ``__pycache__`` beside this file (the
source tree: colcon's ``build/`` links to it), so a start-up after the first one loads it instead
of compiling. With ``NUMBA_DISABLE_JIT=1`` (mutation testing, ``scripts/mutation.sh plant``), or
when numba is not installed, the same functions run as plain Python: the same results, slower.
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

# Layout of the constants array (pack_constants) -------------------------------------------------
(K_G, K_M_INV, K_IXX_INV, K_IYY_INV, K_IZZ_INV, K_C_YZ, K_C_ZX, K_C_XY,
 K_K_MR, K_C_MR, K_BV_MR, K_K_TR, K_C_TR, K_BV_TR, K_Q_PROF,
 K_INV_OMEGA_R, K_INV_OMEGA_R2, K_INV_OMEGA, K_INV_TAU, K_A_LON, K_B_LAT, K_K_MU2,
 K_K_BETA, K_H_MR, K_L_TR, K_H_TR, K_CFX, K_CFY, K_CFZ, K_N_IT, K_ROTORS) = range(31)
N_CONSTANTS = 31

# Layout of the inputs array: blade pitch (4, clipped by the caller), wind NED (3), external
# body force (3) and moment (3).
N_INPUTS = 13

# Layout of the breakdown array (the ``out`` dict of make_derivative, in this order).
BREAKDOWN_FIELDS = (
    ('air_velocity_body_m_s', 3), ('main_rotor_thrust_n', 1), ('main_rotor_inflow_m_s', 1),
    ('main_rotor_torque_nm', 1), ('tail_rotor_thrust_n', 1), ('tail_rotor_inflow_m_s', 1),
    ('force_main_rotor_n', 3), ('force_tail_rotor_n', 3), ('force_fuselage_n', 3),
    ('force_external_n', 3), ('force_total_n', 3), ('moment_main_rotor_nm', 3),
    ('moment_tail_rotor_nm', 3), ('moment_external_nm', 3), ('moment_total_nm', 3))
N_BREAKDOWN = sum(n for _, n in BREAKDOWN_FIELDS)

# The default sanity envelope of model.check_envelope (its keyword defaults are these values).
ENVELOPE_MAX_TILT_RAD = math.radians(80.0)
ENVELOPE_MAX_SPEED_M_S = 60.0
ENVELOPE_MAX_RATE_RAD_S = 20.0
ENVELOPE_MAX_FLAP_RAD = math.radians(30.0)
# advance_kernel's envelope flag is conservative on the speed (check_envelope takes a square root
# of a sum of ** 2 terms; the flag compares the sum of x * x with 98 % of the limit squared): a
# state the flag does not clear is given to check_envelope itself, so the verdict is the same.
_SAFE_SPEED_SQ = 0.98 * ENVELOPE_MAX_SPEED_M_S * ENVELOPE_MAX_SPEED_M_S


def _rotor_constants(rho, radius_m, speed_rad_s, blades, chord_m, lift_slope):
    """Blade-element / momentum constants of a rotor (Gavrilets' thrust equation)."""
    k_thrust = rho * speed_rad_s * radius_m ** 2 * lift_slope * blades * chord_m / 4.0
    c_mom = 2.0 * rho * math.pi * radius_m ** 2      # 2 rho A
    blade_vel = 2.0 / 3.0 * speed_rad_s * radius_m     # w_b per rad of pitch
    return k_thrust, c_mom, blade_vel


def pack_constants(params, mass_kg, inertia_diag, rotors_on=True):
    """The derivative's constants for one mass configuration, as a float64 array (Python).

    Parameters
    ----------
    params : HeliParams
    mass_kg : float
    inertia_diag : sequence of 3 float
        (Ixx, Iyy, Izz), kg m^2.
    rotors_on : bool

    Returns
    -------
    ndarray (N_CONSTANTS,)
        Indexed by the ``K_*`` names of this module.
    """
    p = params
    rho = p.air_density_kg_m3
    ixx, iyy, izz = (float(v) for v in inertia_diag)
    omega = p.main_rotor_speed_rad_s
    omega_r = omega * p.main_rotor_radius_m
    k_mr, c_mr, bv_mr = _rotor_constants(rho, p.main_rotor_radius_m, omega, p.main_rotor_blades,
                                         p.main_rotor_chord_m, p.main_rotor_lift_slope_per_rad)
    k_tr, c_tr, bv_tr = _rotor_constants(rho, p.tail_rotor_radius_m, p.tail_rotor_speed_rad_s,
                                         p.tail_rotor_blades, p.tail_rotor_chord_m,
                                         p.tail_rotor_lift_slope_per_rad)
    q_prof = (p.main_rotor_profile_drag_coeff * p.main_rotor_blades * p.main_rotor_chord_m
              * rho * omega ** 2 * p.main_rotor_radius_m ** 4 / 8.0)
    inv_omega_r = 1.0 / omega_r
    k = np.empty(N_CONSTANTS, dtype=np.float64)
    k[K_G] = p.gravity_m_s2
    k[K_M_INV] = 1.0 / mass_kg
    k[K_IXX_INV], k[K_IYY_INV], k[K_IZZ_INV] = 1.0 / ixx, 1.0 / iyy, 1.0 / izz
    k[K_C_YZ], k[K_C_ZX], k[K_C_XY] = izz - iyy, ixx - izz, iyy - ixx
    k[K_K_MR], k[K_C_MR], k[K_BV_MR] = k_mr, c_mr, bv_mr
    k[K_K_TR], k[K_C_TR], k[K_BV_TR] = k_tr, c_tr, bv_tr
    k[K_Q_PROF] = q_prof
    k[K_INV_OMEGA_R] = inv_omega_r
    k[K_INV_OMEGA_R2] = inv_omega_r * inv_omega_r
    k[K_INV_OMEGA] = 1.0 / omega
    k[K_INV_TAU] = 1.0 / p.tau_flap_s
    k[K_A_LON] = p.lon_cyclic_to_flap_rad_rad
    k[K_B_LAT] = p.lat_cyclic_to_flap_rad_rad
    k[K_K_MU2] = 2.0 * p.flap_speed_derivative_scale
    k[K_K_BETA] = p.main_rotor_hub_stiffness_nm_rad
    k[K_H_MR] = p.main_rotor_hub_height_m
    k[K_L_TR] = p.tail_rotor_arm_m
    k[K_H_TR] = p.tail_rotor_height_m
    k[K_CFX] = 0.5 * rho * p.fuselage_area_x_m2
    k[K_CFY] = 0.5 * rho * p.fuselage_area_y_m2
    k[K_CFZ] = 0.5 * rho * p.fuselage_area_z_m2
    k[K_N_IT] = p.induced_inflow_iterations
    k[K_ROTORS] = 1.0 if rotors_on else 0.0
    return k


def _derivative(s, u, k, ds, bd):
    """State derivative (hot path; the equations of docs/plant.md).

    Compiled as :data:`derivative_kernel`.

    Parameters
    ----------
    s : float64 array (14,)
        State (layout ``model.STATE_NAMES``).
    u : float64 array (13,)
        d_col, d_lon, d_lat, d_tr (rad, not clipped here), wind N, E, D (m/s), external body
        force x, y, z (N) and moment x, y, z (N m).
    k : float64 array (N_CONSTANTS,)
        From :func:`pack_constants`.
    ds : float64 array (14,)
        Receives the derivative.
    bd : float64 array (N_BREAKDOWN,)
        Receives the force/moment breakdown (layout ``BREAKDOWN_FIELDS``).
    """
    u_ = float(s[3])
    v = float(s[4])
    w = float(s[5])
    phi = float(s[6])
    theta = float(s[7])
    psi = float(s[8])
    pr = float(s[9])
    qr = float(s[10])
    rr = float(s[11])
    a1 = float(s[12])
    b1 = float(s[13])
    d_col = float(u[0])
    d_lon = float(u[1])
    d_lat = float(u[2])
    d_tr = float(u[3])
    wn = float(u[4])
    we = float(u[5])
    wd = float(u[6])
    fx = float(u[7])
    fy = float(u[8])
    fz = float(u[9])
    mx = float(u[10])
    my = float(u[11])
    mz = float(u[12])
    g = float(k[K_G])
    n_it = int(k[K_N_IT])
    # constants as Python floats (the same values; plain-Python path: float, not numpy, arithmetic)
    c_a_lon = float(k[K_A_LON])
    c_bv_mr = float(k[K_BV_MR])
    c_bv_tr = float(k[K_BV_TR])
    c_b_lat = float(k[K_B_LAT])
    c_cfx = float(k[K_CFX])
    c_cfy = float(k[K_CFY])
    c_cfz = float(k[K_CFZ])
    c_mr = float(k[K_C_MR])
    c_tr = float(k[K_C_TR])
    c_c_xy = float(k[K_C_XY])
    c_c_yz = float(k[K_C_YZ])
    c_c_zx = float(k[K_C_ZX])
    h_mr = float(k[K_H_MR])
    h_tr = float(k[K_H_TR])
    c_inv_omega = float(k[K_INV_OMEGA])
    inv_omega_r = float(k[K_INV_OMEGA_R])
    c_inv_omega_r2 = float(k[K_INV_OMEGA_R2])
    inv_tau = float(k[K_INV_TAU])
    c_ixx_inv = float(k[K_IXX_INV])
    c_iyy_inv = float(k[K_IYY_INV])
    c_izz_inv = float(k[K_IZZ_INV])
    c_k_beta = float(k[K_K_BETA])
    k_mr = float(k[K_K_MR])
    c_k_mu2 = float(k[K_K_MU2])
    k_tr = float(k[K_K_TR])
    l_tr = float(k[K_L_TR])
    m_inv = float(k[K_M_INV])
    c_q_prof = float(k[K_Q_PROF])
    cf = math.cos(phi)
    sf = math.sin(phi)
    ct = math.cos(theta)
    st = math.sin(theta)
    cp = math.cos(psi)
    sp = math.sin(psi)
    # R_eb (eq. 28, corrected (1,2) element)
    r11 = ct * cp
    r12 = st * sf * cp - cf * sp
    r13 = st * cf * cp + sf * sp
    r21 = ct * sp
    r22 = st * sf * sp + cf * cp
    r23 = st * cf * sp - sf * cp
    r31 = -st
    r32 = sf * ct
    r33 = cf * ct
    # air-relative body velocity: L - R_eb^T wind
    ua = u_ - (r11 * wn + r21 * we + r31 * wd)
    va = v - (r12 * wn + r22 * we + r32 * wd)
    wa = w - (r13 * wn + r23 * we + r33 * wd)
    if k[K_ROTORS] != 0.0:
        # --- main rotor (hub at z = -h_mr) ---
        um = ua - qr * h_mr
        vm = va + pr * h_mr
        wr = wa + a1 * um - b1 * vm          # Gavrilets: w_r = w_a + a1s u_a - b1s v_a
        vin2 = um * um + vm * vm
        # induced inflow: model.inflow_thrust, inlined
        wb = wr + c_bv_mr * d_col
        kw = k_mr * abs(wb)
        vi = (-k_mr + math.sqrt(k_mr * k_mr + 4.0 * c_mr * kw)) / (2.0 * c_mr)
        if wb < 0.0:
            vi = -vi
        for _ in range(n_it):
            xx = vi - wr
            ss = vin2 + xx * xx + 1e-9
            rs = math.sqrt(ss)
            dg = c_mr * (ss + vi * xx) / rs + k_mr
            if dg < 0.2 * k_mr:
                dg = 0.2 * k_mr
            vi -= (c_mr * vi * rs - k_mr * (wb - vi)) / dg
        thrust = k_mr * (wb - vi)
        # flapping (Gavrilets): tau a1s_dot = -a1s - tau q + da1s/dmu mu + A_lon d_lon
        dadmu = c_k_mu2 * (4.0 / 3.0 * d_col - vi * inv_omega_r)
        a1_dot = -qr + (-a1 + dadmu * um * inv_omega_r + c_a_lon * d_lon) * inv_tau
        b1_dot = -pr + (-b1 - dadmu * vm * inv_omega_r + c_b_lat * d_lat) * inv_tau
        x_mr = -thrust * a1
        y_mr = thrust * b1
        z_mr = -thrust
        k_hub = c_k_beta + thrust * h_mr       # hub stiffness + thrust offset
        l_mr = k_hub * b1
        m_mr = k_hub * a1
        q_mr = (thrust * (vi - wr) * c_inv_omega
                + c_q_prof * (1.0 + 7.0 / 3.0 * vin2 * c_inv_omega_r2))
        n_mr = -q_mr                         # clockwise rotor: torque yaws nose-left
        # --- tail rotor at (-l_tr, 0, -h_tr), thrust along -y ---
        ut = ua - qr * h_tr
        vt = va - rr * l_tr + pr * h_tr
        wt = wa + qr * l_tr
        vin2t = ut * ut + wt * wt
        wbt = vt + c_bv_tr * d_tr
        kw = k_tr * abs(wbt)
        vit = (-k_tr + math.sqrt(k_tr * k_tr + 4.0 * c_tr * kw)) / (2.0 * c_tr)
        if wbt < 0.0:
            vit = -vit
        for _ in range(n_it):
            xx = vit - vt
            ss = vin2t + xx * xx + 1e-9
            rs = math.sqrt(ss)
            dg = c_tr * (ss + vit * xx) / rs + k_tr
            if dg < 0.2 * k_tr:
                dg = 0.2 * k_tr
            vit -= (c_tr * vit * rs - k_tr * (wbt - vit)) / dg
        thrust_tr = k_tr * (wbt - vit)
        y_tr = -thrust_tr
        l_tr_m = h_tr * y_tr
        n_tr = -l_tr * y_tr
    else:
        vi = 0.0
        thrust = 0.0
        thrust_tr = 0.0
        vit = 0.0
        a1_dot = 0.0
        b1_dot = 0.0
        x_mr = 0.0
        y_mr = 0.0
        z_mr = 0.0
        l_mr = 0.0
        m_mr = 0.0
        n_mr = 0.0
        q_mr = 0.0
        y_tr = 0.0
        l_tr_m = 0.0
        n_tr = 0.0
    # --- fuselage drag in the main rotor downwash ---
    wf = wa - vi
    vf = math.sqrt(ua * ua + va * va + wf * wf)
    x_f = -c_cfx * ua * vf
    y_f = -c_cfy * va * vf
    z_f = -c_cfz * wf * vf
    fx_t = x_mr + x_f + fx
    fy_t = y_mr + y_tr + y_f + fy
    fz_t = z_mr + z_f + fz
    l_t = l_mr + l_tr_m + mx
    m_t = m_mr + my
    n_t = n_mr + n_tr + mz
    # eq. 24: L_dot = F/m + g_body - Omega x L ; J_dot = I^-1 (M - Omega x I J)
    ds[3] = fx_t * m_inv - g * st + rr * v - qr * w
    ds[4] = fy_t * m_inv + g * sf * ct + pr * w - rr * u_
    ds[5] = fz_t * m_inv + g * cf * ct + qr * u_ - pr * v
    ds[9] = (l_t - c_c_yz * qr * rr) * c_ixx_inv
    ds[10] = (m_t - c_c_zx * rr * pr) * c_iyy_inv
    ds[11] = (n_t - c_c_xy * pr * qr) * c_izz_inv
    # eq. 25/29: alpha_dot = E J
    tt = st / ct
    qs_rc = qr * sf + rr * cf
    ds[6] = pr + qs_rc * tt
    ds[7] = qr * cf - rr * sf
    ds[8] = qs_rc / ct
    # eq. 23/28: P_dot = R_eb L
    ds[0] = r11 * u_ + r12 * v + r13 * w
    ds[1] = r21 * u_ + r22 * v + r23 * w
    ds[2] = r31 * u_ + r32 * v + r33 * w
    ds[12] = a1_dot
    ds[13] = b1_dot
    # breakdown (layout BREAKDOWN_FIELDS)
    bd[0] = ua
    bd[1] = va
    bd[2] = wa
    bd[3] = thrust
    bd[4] = vi
    bd[5] = q_mr
    bd[6] = thrust_tr
    bd[7] = vit
    bd[8] = x_mr
    bd[9] = y_mr
    bd[10] = z_mr
    bd[11] = 0.0
    bd[12] = y_tr
    bd[13] = 0.0
    bd[14] = x_f
    bd[15] = y_f
    bd[16] = z_f
    bd[17] = fx
    bd[18] = fy
    bd[19] = fz
    bd[20] = fx_t
    bd[21] = fy_t
    bd[22] = fz_t
    bd[23] = l_mr
    bd[24] = m_mr
    bd[25] = n_mr
    bd[26] = l_tr_m
    bd[27] = 0.0
    bd[28] = n_tr
    bd[29] = mx
    bd[30] = my
    bd[31] = mz
    bd[32] = l_t
    bd[33] = m_t
    bd[34] = n_t


def _body_to_ned(s, x, y, z, out, i):
    """``out[i:i + 3]`` = R_eb (x, y, z): the body vector (x, y, z) in NED, R_eb the
    body-to-NED rotation of the state's Euler angles ``s[6:9]`` (the rows of
    :func:`heli_sim_pkg.plant.rotation.rotation_body_to_ned`, the same operations); compiled as
    :data:`body_to_ned_kernel`, called by :func:`_advance` (ground velocity) and
    :func:`_ground_acceleration`."""
    cf = math.cos(s[6])
    sf = math.sin(s[6])
    ct = math.cos(s[7])
    st = math.sin(s[7])
    cp = math.cos(s[8])
    sp = math.sin(s[8])
    out[i] = ct * cp * x + (st * sf * cp - cf * sp) * y + (st * cf * cp + sf * sp) * z
    out[i + 1] = ct * sp * x + (st * sf * sp + cf * cp) * y + (st * cf * sp - sf * cp) * z
    out[i + 2] = -st * x + sf * ct * y + cf * ct * z


def _advance(s, u, k, dt, n, work):
    """``n`` classical RK4 steps of ``dt`` in place on ``s``; compiled as :data:`advance_kernel`.

    The stages are those of :func:`heli_sim_pkg.plant.model.rk4_step`, element by element in the
    same order: ``s + (dt/2) k1``, ``s + (dt/2) k2``, ``s + dt k3``, then
    ``s + (dt/6) (k1 + 2 (k2 + k3) + k4)``.

    Parameters
    ----------
    s : float64 array (14,)
        State, updated in place.
    u : float64 array (1, 13) or (n, 13)
        Rows as the ``u`` of :func:`derivative_kernel`: one row held over the ``n`` sub-steps, or
        one row per sub-step (servo positions that move within a state period).
    k
        As in :func:`derivative_kernel`.
    dt : float
        Sub-step, s.
    n : int
        Number of sub-steps.
    work : float64 array (5, 14 + N_BREAKDOWN)
        Scratch (k1..k4, stage state; the breakdown columns are overwritten). On return
        ``work[4, 14:17]`` holds the ground velocity (NED) of the new state, computed as
        ``model.plant_outputs`` does (R_eb of :func:`heli_sim_pkg.plant.rotation.rotation_body_to_ned`
        times (u, v, w), the same operations).

    Returns
    -------
    bool
        True when the new state is inside ``model.check_envelope``'s default envelope with margin
        (finite, tilt, rates, flapping as there; speed below sqrt(0.98) = 99 % of the limit): then
        ``check_envelope`` returns None for it. False: ask ``check_envelope``.
    """
    h2 = 0.5 * dt
    h6 = dt / 6.0
    k1 = work[0, :14]
    k2 = work[1, :14]
    k3 = work[2, :14]
    k4 = work[3, :14]
    y = work[4, :14]
    bd = work[0, 14:]
    per_step = u.shape[0] > 1
    for j in range(n):
        uj = u[j] if per_step else u[0]
        derivative_kernel(s, uj, k, k1, bd)
        for i in range(14):
            y[i] = s[i] + h2 * k1[i]
        derivative_kernel(y, uj, k, k2, bd)
        for i in range(14):
            y[i] = s[i] + h2 * k2[i]
        derivative_kernel(y, uj, k, k3, bd)
        for i in range(14):
            y[i] = s[i] + dt * k3[i]
        derivative_kernel(y, uj, k, k4, bd)
        for i in range(14):
            s[i] = s[i] + h6 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i])
    # ground velocity of the new state (plant_outputs' rotation_body_to_ned rows times L)
    u_ = s[3]
    v = s[4]
    w = s[5]
    body_to_ned_kernel(s, u_, v, w, work[4], 14)
    # the default sanity envelope (check_envelope), conservative on the speed
    for i in range(14):
        if not math.isfinite(s[i]):
            return False
    if abs(s[6]) > ENVELOPE_MAX_TILT_RAD or abs(s[7]) > ENVELOPE_MAX_TILT_RAD:
        return False
    if u_ * u_ + v * v + w * w > _SAFE_SPEED_SQ:
        return False
    for i in range(9, 12):
        if abs(s[i]) > ENVELOPE_MAX_RATE_RAD_S:
            return False
    if abs(s[12]) > ENVELOPE_MAX_FLAP_RAD or abs(s[13]) > ENVELOPE_MAX_FLAP_RAD:
        return False
    return True


def _ground_acceleration(s, ds, out):
    """The ground-frame (NED) acceleration at state ``s`` from its derivative ``ds`` into
    ``out[0:3]``, m/s^2: d/dt (R v_b) = R (v_b' + omega x v_b) (R = rotation_body_to_ned of the
    state's Euler angles; the same as R f_b + (0, 0, g) with f_b the specific force,
    aircraft.sensors.specific_force_body). HeliState.acceleration_ground of the truth."""
    u_ = s[3]
    v = s[4]
    w = s[5]
    p = s[9]
    q = s[10]
    r = s[11]
    ax = ds[3] + q * w - r * v
    ay = ds[4] + r * u_ - p * w
    az = ds[5] + p * v - q * u_
    body_to_ned_kernel(s, ax, ay, az, out, 0)


def _compile(py_func):
    """njit(cache=True), or njit without a cache when no cache directory is writable.

    numba caches in ``__pycache__`` beside this file, else in ``NUMBA_CACHE_DIR`` / the user's
    cache directory (``~/.cache/numba``); when none is writable it refuses ``cache=True`` with a
    RuntimeError: then the kernel is compiled at each start (a few seconds, same code).
    Not mutated (``pragma: no mutate``): mutation testing runs with the JIT disabled, where this
    function cannot act; test_plant_kernel checks it with the JIT on.
    """
    # pragma: no mutate block
    try:
        return njit(cache=True)(py_func)
    except RuntimeError as exc:
        warnings.warn(f'heli_sim_pkg.plant.kernel: numba cannot cache {py_func.__name__} ({exc}); '
                      'it is compiled at each start', RuntimeWarning, stacklevel=2)
        return njit(py_func)


# Compiled here, not with a decorator: mutmut (scripts/mutation.sh plant) does not mutate decorated
# functions, and with NUMBA_DISABLE_JIT=1 (set there) njit returns the Python function itself.
derivative_kernel = _compile(_derivative)
body_to_ned_kernel = _compile(_body_to_ned)
advance_kernel = _compile(_advance)
ground_acceleration_kernel = _compile(_ground_acceleration)


def new_work():
    """Scratch array of :func:`advance_kernel`."""
    return np.zeros((5, 14 + N_BREAKDOWN), dtype=np.float64)
