"""Validation of the plant against a published helicopter model (pure: numpy, no rclpy).

The plant is trimmed in hover and linearised (central differences of its own derivative, the
compiled kernel); the linear model's eigenvalues, hover derivatives and frequency responses are
compared with a published reference model given as stability derivatives. The reference shipped
here is ArduPilot SITL's conventional helicopter (``ardupilot_sitl_reference``; numbers and
source in docs/plant.md, "Validation against published models"), flown by this plant with
``config/ardupilot_sitl_heli.yaml``.

Linear state (both models, this order): ``LIN_STATES`` = u, v, w (m/s, body), phi, theta (rad),
p, q, r (rad/s), a1s, b1s (rad). Position and heading do not feed back at hover and are left out.
Inputs: ``LIN_INPUTS`` = collective (rad of blade pitch), longitudinal and lateral cyclic
expressed as the commanded *steady tip-path-plane tilt* (rad; for this plant the blade pitch
times ``lon/lat_cyclic_to_flap_rad_rad``, for the reference its normalised stick times its
on-axis rotor gain), tail (this plant: rad of tail blade pitch; the reference: its normalised
pedal, so yaw-channel gains are compared only after normalising by the steady-state gain).
"""

import dataclasses
import math

import numpy as np

from .kernel import _rotor_constants
from .model import inflow_thrust, make_derivative
from .trim import trim_hover

LIN_STATES = ('u', 'v', 'w', 'phi', 'theta', 'p', 'q', 'r', 'a1s', 'b1s')
LIN_INPUTS = ('collective', 'lon_tpp', 'lat_tpp', 'tail')
# plant state index of each linear state
_PLANT_IDX = (3, 4, 5, 6, 7, 9, 10, 11, 12, 13)
_S = {n: i for i, n in enumerate(LIN_STATES)}
_U = {n: i for i, n in enumerate(LIN_INPUTS)}

#: (output, input) pairs of the frequency-response comparison.
RESPONSES = (('p', 'lat_tpp'), ('q', 'lon_tpp'), ('r', 'tail'))


@dataclasses.dataclass(frozen=True)
class LinearModel:
    """A linear hover model x' = A x + B u in the ``LIN_STATES`` / ``LIN_INPUTS`` layout."""

    name: str
    a: np.ndarray
    b: np.ndarray
    source: str = ''

    def eigenvalues(self):
        """Eigenvalues of A, sorted by real part then imaginary part."""
        ev = np.linalg.eigvals(self.a)
        return np.array(sorted(ev, key=lambda z: (round(z.real, 9), round(z.imag, 9))))

    def frequency_response(self, output, inp, omega_rad_s):
        """Complex H(jw) of one state per one input at the given frequencies (rad/s)."""
        c = np.zeros(len(LIN_STATES))
        c[_S[output]] = 1.0
        bcol = self.b[:, _U[inp]]
        eye = np.eye(len(LIN_STATES))
        return np.array([c @ np.linalg.solve(1j * w * eye - self.a, bcol) for w in omega_rad_s])

    def derivatives(self):
        """The hover derivatives compared in the validation table (dict name -> float).

        tau_flap_s = -1/(d a1s_dot / d a1s); Lb = d p_dot / d b1s; Ma = d q_dot / d a1s (1/s^2,
        per rad of TPP tilt); Xu, Yv, Zw (1/s); Mu, Lv (rad/(m s)); Nr (1/s); Zcol = d w_dot /
        d collective (m/s^2 per rad of blade pitch).
        """
        a, b = self.a, self.b
        return {
            'tau_flap_s': -1.0 / a[_S['a1s'], _S['a1s']],
            'Lb_1_s2': a[_S['p'], _S['b1s']],
            'Ma_1_s2': a[_S['q'], _S['a1s']],
            'Xu_1_s': a[_S['u'], _S['u']],
            'Yv_1_s': a[_S['v'], _S['v']],
            'Zw_1_s': a[_S['w'], _S['w']],
            'Mu_rad_m_s': a[_S['q'], _S['u']],
            'Lv_rad_m_s': a[_S['p'], _S['v']],
            'Nr_1_s': a[_S['r'], _S['r']],
            'Zcol_m_s2_rad': b[_S['w'], _U['collective']],
            # speed stability through the flapping: Ma x steady d a1s / d u
            'Mu_quasi_steady_rad_m_s': a[_S['q'], _S['a1s']]
            * (-a[_S['a1s'], _S['u']] / a[_S['a1s'], _S['a1s']]),
        }


def linearise_hover(params, trim=None, step=1e-6, name='plant'):
    """Trim the plant in hover (unless ``trim`` is given) and linearise it there.

    Returns
    -------
    (LinearModel, TrimResult)
        A and B by central differences of the plant's derivative (step ``step`` in every state
        and input); the cyclic columns of B are divided by ``lon/lat_cyclic_to_flap_rad_rad`` so
        that they are per rad of commanded steady TPP tilt.
    """
    if trim is None:
        trim = trim_hover(params)
    f = make_derivative(params, trim.mass_kg, trim.inertia_diag_kg_m2, True)
    wind = trim.wind_ned_m_s
    s0 = list(trim.state)
    u0 = list(trim.inputs)
    n, m = len(LIN_STATES), len(LIN_INPUTS)

    def rows(s, u):
        d = f(s, *u, *wind, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
        return np.array([d[i] for i in _PLANT_IDX])

    a = np.empty((n, n))
    for j, k in enumerate(_PLANT_IDX):
        sp, sm = list(s0), list(s0)
        sp[k] += step
        sm[k] -= step
        a[:, j] = (rows(sp, u0) - rows(sm, u0)) / (2.0 * step)
    b = np.empty((n, m))
    for j in range(m):
        up, um = list(u0), list(u0)
        up[j] += step
        um[j] -= step
        b[:, j] = (rows(s0, up) - rows(s0, um)) / (2.0 * step)
    b[:, _U['lon_tpp']] /= params.lon_cyclic_to_flap_rad_rad
    b[:, _U['lat_tpp']] /= params.lat_cyclic_to_flap_rad_rad
    return LinearModel(name=name, a=a, b=b, source='linearised plant'), trim


# ArduPilot SITL conventional helicopter (libraries/SITL/SIM_Helicopter.cpp / .h,
# ArduPilot/ardupilot at commits 01756036261c / 062dade1895d): the numbers of its model.
ARDUPILOT_SITL_CONVENTIONAL = {
    'mass_kg': 4.54, 'izz_kg_m2': 0.2, 'tr_dist_m': 0.85, 'nominal_rpm': 1500.0,
    'hover_coll_deg': 5.0, 'hover_lean_deg': 3.2,
    'Ma1s': 617.5, 'Lb1s': 3588.6, 'Mu': 0.003, 'Lv': -0.006,
    'Xu': -0.125, 'Yv': -0.375, 'Zw': -2.25,
    'tau_f_s': 0.068232, 'Lfa1s': 1.2963, 'Mfb1s': -1.3402,
    'Lflt': 1.7635, 'Lflg': -0.61171, 'Mflt': 0.52454, 'Mflg': 1.9432,
    'tail_gain': 21.6, 'Nr': -2.96,
}


def ardupilot_sitl_reference(gravity=9.80665, with_cross_coupling=True):
    """The linear hover model of ArduPilot SITL's conventional helicopter (``LinearModel``).

    From its equations: p' = Lb1s b1s + Lv v; q' = Ma1s a1s + Mu u; r' = Nr (tail_gain pedal - r);
    u' = -g a1s - g theta + Xu u; v' = g b1s + g phi + Yv v + (tail thrust)/m;
    w' = Zw w - (g / hover_coll) collective; b1s' = -p + (-b1s + Lfa1s a1s + Lflt x + Lflg y)/tau;
    a1s' = -q + (-a1s + Mfb1s b1s + Mflt x + Mflg y)/tau, with x, y its normalised lateral and
    longitudinal cyclic. Here the cyclic inputs are the on-axis TPP commands Lflt x and Mflg y
    (rad), so the off-axis input gains become Lflg/Mflg and Mflt/Lflt. ``with_cross_coupling``
    False drops Lfa1s, Mfb1s, Lflg, Mflt (an on-axis-only variant, for the documentation).
    """
    k = ARDUPILOT_SITL_CONVENTIONAL
    g = float(gravity)
    tau = k['tau_f_s']
    cc = 1.0 if with_cross_coupling else 0.0
    n, m = len(LIN_STATES), len(LIN_INPUTS)
    a = np.zeros((n, n))
    b = np.zeros((n, m))
    S, U = _S, _U
    a[S['u'], S['u']] = k['Xu']
    a[S['u'], S['a1s']] = -g
    a[S['u'], S['theta']] = -g
    a[S['v'], S['v']] = k['Yv']
    a[S['v'], S['b1s']] = g
    a[S['v'], S['phi']] = g
    a[S['w'], S['w']] = k['Zw']
    a[S['phi'], S['p']] = 1.0
    a[S['theta'], S['q']] = 1.0
    a[S['p'], S['b1s']] = k['Lb1s']
    a[S['p'], S['v']] = k['Lv']
    a[S['q'], S['a1s']] = k['Ma1s']
    a[S['q'], S['u']] = k['Mu']
    a[S['r'], S['r']] = k['Nr']
    # tail thrust = -(tail torque) izz / tr_dist, into v'
    tail_to_v = -k['izz_kg_m2'] / (k['tr_dist_m'] * k['mass_kg'])
    a[S['v'], S['r']] += tail_to_v * k['Nr']
    a[S['b1s'], S['p']] = -1.0
    a[S['b1s'], S['b1s']] = -1.0 / tau
    a[S['b1s'], S['a1s']] = cc * k['Lfa1s'] / tau
    a[S['a1s'], S['q']] = -1.0
    a[S['a1s'], S['a1s']] = -1.0 / tau
    a[S['a1s'], S['b1s']] = cc * k['Mfb1s'] / tau
    b[S['w'], U['collective']] = -g / math.radians(k['hover_coll_deg'])
    b[S['b1s'], U['lat_tpp']] = 1.0 / tau
    b[S['b1s'], U['lon_tpp']] = cc * (k['Lflg'] / k['Mflg']) / tau
    b[S['a1s'], U['lon_tpp']] = 1.0 / tau
    b[S['a1s'], U['lat_tpp']] = cc * (k['Mflt'] / k['Lflt']) / tau
    tail = -k['Nr'] * k['tail_gain']        # r' per unit of normalised pedal
    b[S['r'], U['tail']] = tail
    b[S['v'], U['tail']] = tail_to_v * tail
    name = 'ArduPilot SITL heli' + ('' if with_cross_coupling else ' (on-axis only)')
    return LinearModel(name=name, a=a, b=b,
                       source='ArduPilot/ardupilot libraries/SITL/SIM_Helicopter.cpp')


def _wrap_deg(x):
    return (np.asarray(x) + 180.0) % 360.0 - 180.0


def response_mismatch(ours, ref, output, inp, omega_rad_s, normalise_dc=False):
    """Gain (dB) and phase (deg) of ``ours`` minus ``ref`` for one response at ``omega_rad_s``.

    ``normalise_dc``: divide each response by its own gain at the lowest frequency given (for
    inputs in different units, the yaw channel).
    """
    h1 = ours.frequency_response(output, inp, omega_rad_s)
    h2 = ref.frequency_response(output, inp, omega_rad_s)
    if normalise_dc:
        h1 = h1 / abs(h1[0])
        h2 = h2 / abs(h2[0])
    db = 20.0 * np.log10(np.abs(h1) / np.abs(h2))
    deg = _wrap_deg(np.degrees(np.angle(h1) - np.angle(h2)))
    return db, deg, h1, h2



def hover_collective_breakdown(params, trim=None, reference_deg=None):
    """Where this plant's hover collective comes from (its thrust equation, docs/plant.md).

    The main rotor's thrust is Gavrilets' blade-element / momentum form for an untwisted blade
    with uniform inflow, T = K ((2/3) Omega R theta - v_i) at hover (no axial or in-plane air
    speed), so theta = 3 / (2 Omega R) (T / K + v_i): a blade term and an induced-inflow term.
    Returns a dict: ``collective_deg`` (the trim's), ``thrust_n`` and ``induced_velocity_m_s``
    (the thrust equation at the trim's collective), ``weight_n``, ``download_n`` (the fuselage's
    vertical drag in the downwash), ``blade_term_deg`` and ``inflow_term_deg`` (their sum is
    the trim's collective), ``weight_only_deg`` (the collective for T = m g: no download, no
    lean), ``no_inflow_deg`` (T = m g with v_i left out: thrust linear in collective through
    zero, the form of ArduPilot's model), ``lambda_i`` (v_i / Omega R), ``ct_over_sigma``, and
    ``chord_for_reference_m`` (the main-rotor chord at which this plant would hover at
    ``reference_deg``, default ArduPilot's hover_coll; everything else unchanged).
    """
    if trim is None:
        trim = trim_hover(params)
    if reference_deg is None:
        reference_deg = ARDUPILOT_SITL_CONVENTIONAL['hover_coll_deg']
    rho, r_m, om = params.air_density_kg_m3, params.main_rotor_radius_m, params.main_rotor_speed_rad_s
    n_it = params.induced_inflow_iterations

    def consts(chord):
        return _rotor_constants(rho, r_m, om, params.main_rotor_blades, chord,
                                params.main_rotor_lift_slope_per_rad)

    k_t, c_m, b_v = consts(params.main_rotor_chord_m)
    col = trim.inputs[0]
    thrust, vi = inflow_thrust(k_t, c_m, b_v, col, 0.0, 0.0, n_it)
    weight = trim.mass_kg * params.gravity_m_s2
    omr = om * r_m

    def theta_deg(t_n, chord=params.main_rotor_chord_m, inflow=True):
        k, c, _ = consts(chord)
        return math.degrees(1.5 * (t_n / k + (math.sqrt(t_n / c) if inflow else 0.0)) / omr)

    lo, hi = 0.1 * params.main_rotor_chord_m, 10.0 * params.main_rotor_chord_m
    for _ in range(80):                      # theta falls as the chord grows
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if theta_deg(thrust, mid) > reference_deg else (lo, mid)
    area = math.pi * r_m * r_m
    sigma = params.main_rotor_blades * params.main_rotor_chord_m / (math.pi * r_m)
    return {
        'collective_deg': math.degrees(col), 'thrust_n': thrust, 'induced_velocity_m_s': vi,
        'weight_n': weight, 'download_n': 0.5 * rho * params.fuselage_area_z_m2 * vi * vi,
        'blade_term_deg': math.degrees(1.5 * thrust / k_t / omr),
        'inflow_term_deg': math.degrees(1.5 * vi / omr),
        'weight_only_deg': theta_deg(weight), 'no_inflow_deg': theta_deg(weight, inflow=False),
        'lambda_i': vi / omr, 'ct_over_sigma': thrust / (rho * area * omr * omr) / sigma,
        'chord_for_reference_m': 0.5 * (lo + hi), 'reference_deg': reference_deg,
    }

#: Frequency bands (rad/s): the whole range asked for, and the attitude-loop crossover band.
FULL_BAND = (0.1, 30.0)
CROSSOVER_BAND = (2.0, 12.0)


def validate(params, reference=None, n_freq=121):
    """Run the whole comparison; returns a dict (the numbers of the validation table).

    Keys: 'trim' (ours and the reference's hover collective and lean, deg), 'derivatives'
    (name -> (ours, reference, relative error)), 'eigenvalues' (ours, reference arrays),
    'responses' ((output, input) -> dict with max |dB| and |deg| over the full and crossover
    bands, and the arrays), 'omega_rad_s'.
    """
    ref = ardupilot_sitl_reference(params.gravity_m_s2) if reference is None else reference
    lin, trim = linearise_hover(params)
    k = ARDUPILOT_SITL_CONVENTIONAL
    out = {'trim': {
        'collective_deg': (math.degrees(trim.inputs[0]), k['hover_coll_deg']),
        'roll_lean_deg': (abs(math.degrees(trim.state[6])), k['hover_lean_deg']),
    }, 'trim_result': trim, 'linear': lin, 'reference': ref}
    d1, d2 = lin.derivatives(), ref.derivatives()
    out['derivatives'] = {n: (d1[n], d2[n], (d1[n] - d2[n]) / abs(d2[n]) if d2[n] else math.nan)
                          for n in d1}
    out['eigenvalues'] = (lin.eigenvalues(), ref.eigenvalues())
    w = np.logspace(math.log10(FULL_BAND[0]), math.log10(FULL_BAND[1]), n_freq)
    out['omega_rad_s'] = w
    cross = (w >= CROSSOVER_BAND[0]) & (w <= CROSSOVER_BAND[1])
    resp = {}
    for o, i in RESPONSES:
        db, deg, h1, h2 = response_mismatch(lin, ref, o, i, w, normalise_dc=(i == 'tail'))
        resp[(o, i)] = {'max_db_full': float(np.max(np.abs(db))),
                        'max_deg_full': float(np.max(np.abs(deg))),
                        'max_db_cross': float(np.max(np.abs(db[cross]))),
                        'max_deg_cross': float(np.max(np.abs(deg[cross]))),
                        'db': db, 'deg': deg, 'ours': h1, 'ref': h2}
    out['responses'] = resp
    out['collective_breakdown'] = hover_collective_breakdown(params, trim)
    return out
