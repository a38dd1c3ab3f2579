"""6-DOF single-main-rotor helicopter plant (paper eq. 23-29) with Gavrilets-type rotor forces.

Rigid body (paper eq. 23-29, FRD body, NED ground)::

    L_dot     = F/m - Omega x L              (eq. 24; L = [u v w])
    J_dot     = I^-1 (M - Omega x I J)       (eq. 24; J = [p q r], I diagonal)
    alpha_dot = E J                          (eq. 25/29; alpha = [phi theta psi])
    P_dot     = R_eb L                       (eq. 23/28; Z-Y-X, (1,2) typo corrected)

Forces and moments after Gavrilets, Mettler & Feron (AIAA 2001-4333; MIT 2003), see
docs/plant.md for the equations, simplifications and parameter origins:
main rotor thrust with the induced inflow solved by a fixed number of Newton
iterations from a deterministic start; first-order tip-path-plane flapping a1s, b1s;
hub-stiffness and thrust-offset moments; main rotor torque; tail rotor thrust,
yaw moment and its roll moment from the tail rotor's height; fuselage drag in the
rotor downwash; gravity. Wind (NED) enters through the air-relative velocity.

State vector layout (14 floats; :data:`STATE_NAMES`)::

    0 north_m   1 east_m   2 down_m        position P, NED, m
    3 u_m_s     4 v_m_s    5 w_m_s         body (FRD) velocity L w.r.t. ground, m/s
    6 phi_rad   7 theta_rad 8 psi_rad      Z-Y-X Euler angles alpha, rad
    9 p_rad_s  10 q_rad_s  11 r_rad_s      body rates J, rad/s
   12 a1s_rad  13 b1s_rad                  TPP flapping: a1s>0 tilts back, b1s>0 tilts right

Inputs (rad of blade pitch, :data:`INPUT_NAMES`), signs of docs/conventions.md:
collective (more thrust, w_dot<0), lon. cyclic (q_dot>0), lat. cyclic (p_dot>0),
tail collective (r_dot>0). The ALIGN main rotor turns clockwise seen from above, so
its torque yaws the fuselage nose-left and the tail rotor pushes the tail left.

The hot path (the closure built by :func:`make_derivative` and :meth:`HeliPlant.step`)
uses plain floats and ``math`` only: no numpy, no array allocation.
"""

import math

from .params import HeliParams
from .rotation import rotation_body_to_ned

STATE_NAMES = ('north_m', 'east_m', 'down_m', 'u_m_s', 'v_m_s', 'w_m_s',
               'phi_rad', 'theta_rad', 'psi_rad', 'p_rad_s', 'q_rad_s', 'r_rad_s',
               'a1s_rad', 'b1s_rad')
STATE_SIZE = 14
INPUT_NAMES = ('collective_rad', 'lon_cyclic_rad', 'lat_cyclic_rad', 'tail_collective_rad')

IDX_POS, IDX_VEL, IDX_EULER, IDX_RATES, IDX_FLAP = 0, 3, 6, 9, 12

_ZERO3 = (0.0, 0.0, 0.0)


def _rotor_constants(rho, radius_m, speed_rad_s, blades, chord_m, lift_slope):
    """Blade-element / momentum constants of a rotor (Gavrilets' thrust equation)."""
    k_thrust = rho * speed_rad_s * radius_m ** 2 * lift_slope * blades * chord_m / 4.0
    c_mom = 2.0 * rho * math.pi * radius_m ** 2      # 2 rho A
    blade_vel = 2.0 / 3.0 * speed_rad_s * radius_m     # w_b per rad of pitch
    return k_thrust, c_mom, blade_vel


def inflow_thrust(k_thrust, c_mom, blade_vel, theta_rad, w_axial_m_s, v_inplane_sq, iterations):
    """Rotor thrust and induced velocity, momentum + blade element theory (Gavrilets).

    Solves ``T = K (w_b - v_i)`` with ``w_b = w_axial + (2/3) Omega R theta`` and
    Glauert's ``T = 2 rho A v_i sqrt(V_inplane^2 + (v_i - w_axial)^2)`` for v_i by
    ``iterations`` Newton steps from the closed-form hover solution (deterministic).

    Parameters
    ----------
    k_thrust : float
        K = rho Omega R^2 a b c / 4, N s/m.
    c_mom : float
        2 rho A, kg/m.
    blade_vel : float
        (2/3) Omega R, m/s per rad.
    theta_rad : float
        Blade collective pitch, rad.
    w_axial_m_s : float
        Air-relative velocity of the hub along the direction opposite to the thrust
        (for the main rotor: body z, down), m/s.
    v_inplane_sq : float
        Square of the in-plane air-relative speed, m^2/s^2.
    iterations : int
        Newton iterations (fixed, for bit-reproducibility).

    Returns
    -------
    tuple of float
        (thrust_n, induced_velocity_m_s); both negative for negative thrust.
    """
    wb = w_axial_m_s + blade_vel * theta_rad
    kw = k_thrust * abs(wb)
    vi = (-k_thrust + math.sqrt(k_thrust * k_thrust + 4.0 * c_mom * kw)) / (2.0 * c_mom)
    if wb < 0.0:
        vi = -vi
    dmin = 0.2 * k_thrust
    for _ in range(iterations):
        x = vi - w_axial_m_s
        s = v_inplane_sq + x * x + 1e-9
        rs = math.sqrt(s)
        g = c_mom * vi * rs - k_thrust * (wb - vi)
        dg = c_mom * (s + vi * x) / rs + k_thrust
        if dg < dmin:
            dg = dmin
        vi -= g / dg
    return k_thrust * (wb - vi), vi


def make_derivative(params, mass_kg, inertia_diag, rotors_on=True):
    """Build the state-derivative function of the plant (hot path, floats only).

    Parameters
    ----------
    params : HeliParams
    mass_kg : float
        Current mass, kg.
    inertia_diag : sequence of 3 float
        Current (Ixx, Iyy, Izz), kg m^2.
    rotors_on : bool
        False: main and tail rotor produce nothing and the flapping is frozen
        (rotor "off"); gravity and fuselage drag remain.

    Returns
    -------
    callable
        ``f(s, d_col, d_lon, d_lat, d_tr, wn, we, wd, fx, fy, fz, mx, my, mz, out=None)``
        -> tuple of 14 floats (derivative of the state layout of this module).
        ``s``: state sequence; ``d_*``: blade pitch, rad (not clipped here);
        ``wn, we, wd``: wind, NED, m/s; ``fx..mz``: external body force, N, and moment,
        N m. If ``out`` is a dict it receives the force/moment breakdown (slow path).
    """
    p = params
    g = p.gravity_m_s2
    rho = p.air_density_kg_m3
    m_inv = 1.0 / mass_kg
    ixx, iyy, izz = (float(v) for v in inertia_diag)
    ixx_inv, iyy_inv, izz_inv = 1.0 / ixx, 1.0 / iyy, 1.0 / izz
    c_yz, c_zx, c_xy = izz - iyy, ixx - izz, iyy - ixx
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
    inv_omega_r2 = inv_omega_r * inv_omega_r
    inv_omega = 1.0 / omega
    tau = p.tau_flap_s
    inv_tau = 1.0 / tau
    a_lon = p.lon_cyclic_to_flap_rad_rad
    b_lat = p.lat_cyclic_to_flap_rad_rad
    k_mu2 = 2.0 * p.flap_speed_derivative_scale
    k_beta = p.main_rotor_hub_stiffness_nm_rad
    h_mr = p.main_rotor_hub_height_m
    l_tr = p.tail_rotor_arm_m
    h_tr = p.tail_rotor_height_m
    cfx = 0.5 * rho * p.fuselage_area_x_m2
    cfy = 0.5 * rho * p.fuselage_area_y_m2
    cfz = 0.5 * rho * p.fuselage_area_z_m2
    n_it = p.induced_inflow_iterations
    rotors = bool(rotors_on)
    sqrt, sin, cos = math.sqrt, math.sin, math.cos

    def derivative(s, d_col, d_lon, d_lat, d_tr, wn, we, wd, fx, fy, fz, mx, my, mz, out=None):
        (_x, _y, _z, u, v, w, phi, theta, psi, pr, qr, rr, a1, b1) = s
        cf, sf = cos(phi), sin(phi)
        ct, st = cos(theta), sin(theta)
        cp, sp = cos(psi), sin(psi)
        # R_eb (eq. 28, corrected (1,2) element)
        r11, r12, r13 = ct * cp, st * sf * cp - cf * sp, st * cf * cp + sf * sp
        r21, r22, r23 = ct * sp, st * sf * sp + cf * cp, st * cf * sp - sf * cp
        r31, r32, r33 = -st, sf * ct, cf * ct
        # air-relative body velocity: L - R_eb^T wind
        ua = u - (r11 * wn + r21 * we + r31 * wd)
        va = v - (r12 * wn + r22 * we + r32 * wd)
        wa = w - (r13 * wn + r23 * we + r33 * wd)
        if rotors:
            # --- main rotor (hub at z = -h_mr) ---
            um = ua - qr * h_mr
            vm = va + pr * h_mr
            wr = wa + a1 * um - b1 * vm          # Gavrilets: w_r = w_a + a1s u_a - b1s v_a
            vin2 = um * um + vm * vm
            # inflow_thrust inlined (hot path)
            wb = wr + bv_mr * d_col
            kw = k_mr * abs(wb)
            vi = (-k_mr + sqrt(k_mr * k_mr + 4.0 * c_mr * kw)) / (2.0 * c_mr)
            if wb < 0.0:
                vi = -vi
            for _ in range(n_it):
                xx = vi - wr
                ss = vin2 + xx * xx + 1e-9
                rs = sqrt(ss)
                dg = c_mr * (ss + vi * xx) / rs + k_mr
                if dg < 0.2 * k_mr:
                    dg = 0.2 * k_mr
                vi -= (c_mr * vi * rs - k_mr * (wb - vi)) / dg
            thrust = k_mr * (wb - vi)
            # flapping (Gavrilets): tau a1s_dot = -a1s - tau q + da1s/dmu mu + A_lon d_lon
            dadmu = k_mu2 * (4.0 / 3.0 * d_col - vi * inv_omega_r)
            a1_dot = -qr + (-a1 + dadmu * um * inv_omega_r + a_lon * d_lon) * inv_tau
            b1_dot = -pr + (-b1 - dadmu * vm * inv_omega_r + b_lat * d_lat) * inv_tau
            x_mr = -thrust * a1
            y_mr = thrust * b1
            z_mr = -thrust
            k_hub = k_beta + thrust * h_mr       # hub stiffness + thrust offset
            l_mr = k_hub * b1
            m_mr = k_hub * a1
            q_mr = thrust * (vi - wr) * inv_omega + q_prof * (1.0 + 7.0 / 3.0 * vin2 * inv_omega_r2)
            n_mr = -q_mr                         # clockwise rotor: torque yaws nose-left
            # --- tail rotor at (-l_tr, 0, -h_tr), thrust along -y ---
            ut = ua - qr * h_tr
            vt = va - rr * l_tr + pr * h_tr
            wt = wa + qr * l_tr
            vin2t = ut * ut + wt * wt
            wbt = vt + bv_tr * d_tr
            kw = k_tr * abs(wbt)
            vit = (-k_tr + sqrt(k_tr * k_tr + 4.0 * c_tr * kw)) / (2.0 * c_tr)
            if wbt < 0.0:
                vit = -vit
            for _ in range(n_it):
                xx = vit - vt
                ss = vin2t + xx * xx + 1e-9
                rs = sqrt(ss)
                dg = c_tr * (ss + vit * xx) / rs + k_tr
                if dg < 0.2 * k_tr:
                    dg = 0.2 * k_tr
                vit -= (c_tr * vit * rs - k_tr * (wbt - vit)) / dg
            thrust_tr = k_tr * (wbt - vit)
            y_tr = -thrust_tr
            l_tr_m = h_tr * y_tr
            n_tr = -l_tr * y_tr
        else:
            vi = thrust = thrust_tr = vit = 0.0
            a1_dot = b1_dot = 0.0
            x_mr = y_mr = z_mr = l_mr = m_mr = n_mr = q_mr = 0.0
            y_tr = l_tr_m = n_tr = 0.0
        # --- fuselage drag in the main rotor downwash ---
        wf = wa - vi
        vf = sqrt(ua * ua + va * va + wf * wf)
        x_f = -cfx * ua * vf
        y_f = -cfy * va * vf
        z_f = -cfz * wf * vf
        fx_t = x_mr + x_f + fx
        fy_t = y_mr + y_tr + y_f + fy
        fz_t = z_mr + z_f + fz
        l_t = l_mr + l_tr_m + mx
        m_t = m_mr + my
        n_t = n_mr + n_tr + mz
        # eq. 24: L_dot = F/m + g_body - Omega x L ; J_dot = I^-1 (M - Omega x I J)
        u_dot = fx_t * m_inv - g * st + rr * v - qr * w
        v_dot = fy_t * m_inv + g * sf * ct + pr * w - rr * u
        w_dot = fz_t * m_inv + g * cf * ct + qr * u - pr * v
        p_dot = (l_t - c_yz * qr * rr) * ixx_inv
        q_dot = (m_t - c_zx * rr * pr) * iyy_inv
        r_dot = (n_t - c_xy * pr * qr) * izz_inv
        # eq. 25/29: alpha_dot = E J
        tt = st / ct
        qs_rc = qr * sf + rr * cf
        phi_dot = pr + qs_rc * tt
        theta_dot = qr * cf - rr * sf
        psi_dot = qs_rc / ct
        # eq. 23/28: P_dot = R_eb L
        n_dot = r11 * u + r12 * v + r13 * w
        e_dot = r21 * u + r22 * v + r23 * w
        d_dot = r31 * u + r32 * v + r33 * w
        if out is not None:
            out.update(
                air_velocity_body_m_s=(ua, va, wa),
                main_rotor_thrust_n=thrust, main_rotor_inflow_m_s=vi,
                main_rotor_torque_nm=q_mr,
                tail_rotor_thrust_n=thrust_tr, tail_rotor_inflow_m_s=vit,
                force_main_rotor_n=(x_mr, y_mr, z_mr), force_tail_rotor_n=(0.0, y_tr, 0.0),
                force_fuselage_n=(x_f, y_f, z_f), force_external_n=(fx, fy, fz),
                force_total_n=(fx_t, fy_t, fz_t),
                moment_main_rotor_nm=(l_mr, m_mr, n_mr), moment_tail_rotor_nm=(l_tr_m, 0.0, n_tr),
                moment_external_nm=(mx, my, mz), moment_total_nm=(l_t, m_t, n_t))
        return (n_dot, e_dot, d_dot, u_dot, v_dot, w_dot, phi_dot, theta_dot, psi_dot,
                p_dot, q_dot, r_dot, a1_dot, b1_dot)

    return derivative


def clip_inputs(params, inputs):
    """Saturate blade-pitch inputs at the limits of ``params``.

    Parameters
    ----------
    params : HeliParams
    inputs : sequence of 4 float
        (collective_rad, lon_cyclic_rad, lat_cyclic_rad, tail_collective_rad).

    Returns
    -------
    tuple of 4 float
        Clipped inputs.

    Raises
    ------
    ValueError
        If there are not 4 finite inputs.
    """
    if len(inputs) != 4:
        raise ValueError(f"inputs: expected 4 values {INPUT_NAMES}, got {len(inputs)}")
    c, lo, la, t = (float(x) for x in inputs)
    for name, val in zip(INPUT_NAMES, (c, lo, la, t)):
        if not math.isfinite(val):
            raise ValueError(f"inputs: '{name}' = {val!r} is not finite")
    p = params
    c = min(max(c, p.collective_min_rad), p.collective_max_rad)
    lo = min(max(lo, -p.lon_cyclic_max_rad), p.lon_cyclic_max_rad)
    la = min(max(la, -p.lat_cyclic_max_rad), p.lat_cyclic_max_rad)
    t = min(max(t, p.tail_collective_min_rad), p.tail_collective_max_rad)
    return (c, lo, la, t)


def _vec3(name, value):
    if len(value) != 3:
        raise ValueError(f"{name}: expected 3 values, got {len(value)}")
    out = (float(value[0]), float(value[1]), float(value[2]))
    if not all(math.isfinite(x) for x in out):
        raise ValueError(f"{name}: {out} is not finite")
    return out


class HeliPlant:
    """Helicopter plant with a fixed-step RK4 integrator.

    Parameters
    ----------
    params : HeliParams
        Physical parameters (see :func:`heli_sim_pkg.plant.load_params`).
    physics_rate_hz : float
        RK4 step rate, Hz (default 500; 1000 recommended with short flapping lags).
    state : sequence of 14 float, optional
        Initial state (layout: :data:`STATE_NAMES`); default all zeros.
    rotors_on : bool
        False switches both rotors off (free fall / rigid-body tests).

    Notes
    -----
    Deterministic: the same initial state and input sequence give bit-identical
    states. Inputs are clipped to the limits of ``params`` at every step.
    """

    def __init__(self, params, physics_rate_hz=500.0, state=None, rotors_on=True):
        if not isinstance(params, HeliParams):
            raise ValueError(f"params: expected HeliParams, got {type(params).__name__}")
        rate = float(physics_rate_hz)
        if not (math.isfinite(rate) and rate > 0.0):
            raise ValueError(f"physics_rate_hz = {physics_rate_hz!r} must be a finite value > 0")
        self.params = params
        self.physics_rate_hz = rate
        self.dt_s = 1.0 / rate
        self.time_s = 0.0
        self._rotors_on = bool(rotors_on)
        self._mass_kg = params.mass_kg
        self._inertia = params.inertia_diag_kg_m2
        self._f = make_derivative(params, self._mass_kg, self._inertia, self._rotors_on)
        self.state = [0.0] * STATE_SIZE
        if state is not None:
            self.set_state(state)

    # ------------------------------------------------------------------ configuration
    @property
    def mass_kg(self):
        """Current mass, kg."""
        return self._mass_kg

    @property
    def inertia_diag_kg_m2(self):
        """Current (Ixx, Iyy, Izz), kg m^2."""
        return self._inertia

    @property
    def rotors_on(self):
        """True when the rotors produce forces."""
        return self._rotors_on

    @property
    def derivative_function(self):
        """The current hot-path derivative function (see :func:`make_derivative`)."""
        return self._f

    def set_rotors_on(self, on):
        """Switch the rotors on or off (takes effect at the next step)."""
        self._rotors_on = bool(on)
        self._f = make_derivative(self.params, self._mass_kg, self._inertia, self._rotors_on)

    def set_mass_properties(self, mass_kg, inertia_diag):
        """Change mass and inertia at any time (payload drop, spraying).

        Parameters
        ----------
        mass_kg : float
            New mass, kg (> 0).
        inertia_diag : sequence of 3 float
            New (Ixx, Iyy, Izz), kg m^2 (each > 0).

        Raises
        ------
        ValueError
            On a non-positive or non-finite value.
        """
        m = float(mass_kg)
        if not (math.isfinite(m) and m > 0.0):
            raise ValueError(f"mass_kg = {mass_kg!r} must be a finite value > 0")
        inertia = _vec3('inertia_diag', inertia_diag)
        for name, val in zip(('Ixx', 'Iyy', 'Izz'), inertia):
            if val <= 0.0:
                raise ValueError(f"inertia_diag: {name} = {val!r} must be > 0")
        self._mass_kg = m
        self._inertia = inertia
        self._f = make_derivative(self.params, m, inertia, self._rotors_on)

    def set_state(self, state, time_s=None):
        """Set the state (14 floats, layout :data:`STATE_NAMES`) and optionally the time."""
        if len(state) != STATE_SIZE:
            raise ValueError(f"state: expected {STATE_SIZE} values, got {len(state)}")
        new = [float(x) for x in state]
        if not all(math.isfinite(x) for x in new):
            raise ValueError(f"state: {new} is not finite")
        self.state = new
        if time_s is not None:
            self.time_s = float(time_s)

    # ------------------------------------------------------------------ evaluation
    def derivative(self, state, inputs, wind_ned=_ZERO3, force_body_n=_ZERO3,
                   moment_body_nm=_ZERO3, out=None):
        """State derivative at ``state`` (inputs are clipped).

        Parameters
        ----------
        state : sequence of 14 float
        inputs : sequence of 4 float
            Blade pitch, rad (:data:`INPUT_NAMES`).
        wind_ned : sequence of 3 float
            Wind velocity (air motion), NED, m/s.
        force_body_n, moment_body_nm : sequence of 3 float
            External disturbance force, N, and moment, N m, in body axes.
        out : dict, optional
            Receives the force/moment breakdown.

        Returns
        -------
        tuple of 14 float
        """
        c, lo, la, t = clip_inputs(self.params, inputs)
        wn, we, wd = wind_ned
        fx, fy, fz = force_body_n
        mx, my, mz = moment_body_nm
        return self._f(state, c, lo, la, t, wn, we, wd, fx, fy, fz, mx, my, mz, out)

    def step(self, inputs, wind_ned=_ZERO3, force_body_n=_ZERO3, moment_body_nm=_ZERO3):
        """Advance one RK4 step of ``dt_s`` with inputs and disturbances held constant.

        Parameters are those of :meth:`derivative`. Returns the new state (list).
        """
        c, lo, la, t = clip_inputs(self.params, inputs)
        args = (c, lo, la, t, float(wind_ned[0]), float(wind_ned[1]), float(wind_ned[2]),
                float(force_body_n[0]), float(force_body_n[1]), float(force_body_n[2]),
                float(moment_body_nm[0]), float(moment_body_nm[1]), float(moment_body_nm[2]))
        self.state = rk4_step(self._f, self.state, self.dt_s, args)
        self.time_s += self.dt_s
        return self.state

    def advance(self, interval_s, inputs, wind_ned=_ZERO3, force_body_n=_ZERO3,
                moment_body_nm=_ZERO3, n_substeps=None):
        """Advance ``interval_s`` in N equal RK4 sub-steps (inputs held constant).

        Parameters
        ----------
        interval_s : float
            Interval, s (> 0), e.g. 0.005 for a 200 Hz publication.
        inputs, wind_ned, force_body_n, moment_body_nm
            As in :meth:`derivative`.
        n_substeps : int, optional
            Number of sub-steps; default ``max(1, round(interval_s * physics_rate_hz))``
            (200 Hz publication with 1000 Hz physics -> 5; with 500 Hz physics
            ``round(2.5)`` -> 2 sub-steps of 2.5 ms: choose a physics rate that is a
            multiple of the publication rate).

        Returns
        -------
        list of float
            The new state.
        """
        h = float(interval_s)
        if not (math.isfinite(h) and h > 0.0):
            raise ValueError(f"interval_s = {interval_s!r} must be a finite value > 0")
        if n_substeps is None:
            n = max(1, int(round(h * self.physics_rate_hz)))
        else:
            n = int(n_substeps)
            if n < 1 or n != n_substeps:
                raise ValueError(f"n_substeps = {n_substeps!r} must be a positive integer")
        c, lo, la, t = clip_inputs(self.params, inputs)
        args = (c, lo, la, t, float(wind_ned[0]), float(wind_ned[1]), float(wind_ned[2]),
                float(force_body_n[0]), float(force_body_n[1]), float(force_body_n[2]),
                float(moment_body_nm[0]), float(moment_body_nm[1]), float(moment_body_nm[2]))
        dt = h / n
        f = self._f
        s = self.state
        for _ in range(n):
            s = rk4_step(f, s, dt, args)
        self.state = s
        self.time_s += h
        return s

    def outputs(self):
        """Output quantities for the ROS messages at the current state (see :func:`plant_outputs`)."""
        return plant_outputs(self.state, self._mass_kg, self._inertia)


def rk4_step(f, s, dt, args):
    """One classical RK4 step of ``s_dot = f(s, *args)`` (floats, lists).

    Parameters
    ----------
    f : callable
        Derivative function (see :func:`make_derivative`).
    s : sequence of float
        State.
    dt : float
        Step, s.
    args : tuple
        Extra positional arguments of ``f``, held constant over the step.

    Returns
    -------
    list of float
    """
    h2 = 0.5 * dt
    k1 = f(s, *args)
    k2 = f([a + h2 * b for a, b in zip(s, k1)], *args)
    k3 = f([a + h2 * b for a, b in zip(s, k2)], *args)
    k4 = f([a + dt * b for a, b in zip(s, k3)], *args)
    h6 = dt / 6.0
    return [a + h6 * (b1 + 2.0 * (b2 + b3) + b4) for a, b1, b2, b3, b4 in zip(s, k1, k2, k3, k4)]


def plant_outputs(state, mass_kg, inertia_diag):
    """Quantities the ROS messages need, from a state.

    Parameters
    ----------
    state : sequence of 14 float
    mass_kg : float
    inertia_diag : sequence of 3 float

    Returns
    -------
    dict
        ``position_ned_m`` (N, E, D), ``velocity_body_m_s`` (u, v, w),
        ``velocity_ned_m_s`` (ground velocity), ``euler_rad`` (phi, theta, psi),
        ``body_rates_rad_s`` (p, q, r), ``flapping_rad`` (a1s, b1s), ``mass_kg``,
        ``inertia_diag_kg_m2``; all tuples of floats.
    """
    s = [float(x) for x in state]
    rot = rotation_body_to_ned(s[6], s[7], s[8])
    u, v, w = s[3], s[4], s[5]
    vel_ned = tuple(row[0] * u + row[1] * v + row[2] * w for row in rot)
    return {
        'position_ned_m': (s[0], s[1], s[2]),
        'velocity_body_m_s': (u, v, w),
        'velocity_ned_m_s': vel_ned,
        'euler_rad': (s[6], s[7], s[8]),
        'body_rates_rad_s': (s[9], s[10], s[11]),
        'flapping_rad': (s[12], s[13]),
        'mass_kg': float(mass_kg),
        'inertia_diag_kg_m2': tuple(float(x) for x in inertia_diag),
    }


def check_envelope(state, max_tilt_rad=math.radians(80.0), max_speed_m_s=60.0,
                   max_rate_rad_s=20.0, max_flap_rad=math.radians(30.0)):
    """Sanity envelope: None if the state is plausible, else a reason string.

    Parameters
    ----------
    state : sequence of 14 float
    max_tilt_rad : float
        Limit on |phi| and |theta|, rad (default 80 deg; Euler kinematics are
        singular at 90 deg pitch).
    max_speed_m_s : float
        Limit on the body speed |(u, v, w)|, m/s.
    max_rate_rad_s : float
        Limit on each of |p|, |q|, |r|, rad/s.
    max_flap_rad : float
        Limit on |a1s|, |b1s|, rad.

    Returns
    -------
    str or None
    """
    for i, x in enumerate(state):
        if not math.isfinite(x):
            return f"non-finite state: {STATE_NAMES[i]} = {x!r}"
    phi, theta = state[6], state[7]
    if abs(phi) > max_tilt_rad:
        return f"roll |phi| = {math.degrees(abs(phi)):.1f} deg beyond {math.degrees(max_tilt_rad):.1f} deg"
    if abs(theta) > max_tilt_rad:
        return (f"pitch |theta| = {math.degrees(abs(theta)):.1f} deg beyond "
                f"{math.degrees(max_tilt_rad):.1f} deg")
    speed = math.sqrt(state[3] ** 2 + state[4] ** 2 + state[5] ** 2)
    if speed > max_speed_m_s:
        return f"speed {speed:.1f} m/s beyond {max_speed_m_s:.1f} m/s"
    for i in (9, 10, 11):
        if abs(state[i]) > max_rate_rad_s:
            return f"rate |{STATE_NAMES[i]}| = {abs(state[i]):.2f} rad/s beyond {max_rate_rad_s:.2f} rad/s"
    for i in (12, 13):
        if abs(state[i]) > max_flap_rad:
            return (f"flapping |{STATE_NAMES[i]}| = {math.degrees(abs(state[i])):.1f} deg beyond "
                    f"{math.degrees(max_flap_rad):.1f} deg")
    return None
