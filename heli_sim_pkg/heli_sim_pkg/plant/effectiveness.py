"""Control effectiveness at hover: the plant's "real b" per channel (finite differences).

Channels (docs/conventions.md): roll  b = d p_dot / d lat_cyclic,
pitch b = d q_dot / d lon_cyclic, yaw b = d r_dot / d tail_collective,
vertical b = d(-w_dot) / d collective. At hover phi_ddot ~ p_dot etc., so these are
the b of the paper's x_ddot = x3 + b u (eq. 1) when u is the blade pitch.
"""

import dataclasses

import numpy as np

from .model import make_derivative

CHANNELS = ('roll', 'pitch', 'yaw', 'vertical')
# channel -> (input index, state-derivative index, sign)
_CHANNEL_MAP = {'roll': (2, 9, 1.0), 'pitch': (1, 10, 1.0), 'yaw': (3, 11, 1.0),
                'vertical': (0, 5, -1.0)}


@dataclasses.dataclass(frozen=True)
class ControlEffectiveness:
    """Identified control effectiveness at a trim.

    Attributes
    ----------
    instantaneous : dict
        channel -> b with the flapping state frozen (rigid body only), unit
        (rad/s^2)/rad or (m/s^2)/rad. Zero for the cyclic channels: the cyclic acts
        on the fuselage only through the flapping.
    quasi_steady : dict
        channel -> b with the flapping at its equilibrium for the perturbed input
        (after the rotor has settled, ~3 tau). This is the b_real of K = b0 / b_real.
    flapping_time_constant_s : float
        The tau of the model (the lag between the cyclic and its moment).
    step_rad : float
        Central-difference step used.
    """

    instantaneous: dict
    quasi_steady: dict
    flapping_time_constant_s: float
    step_rad: float

    def blade_pitch_gain(self, b0_by_channel):
        """K = b0 / b_real (quasi-steady) per channel: rad of blade pitch per unit of u.

        Parameters
        ----------
        b0_by_channel : dict
            channel name -> the controller's b0.

        Returns
        -------
        dict
            channel -> K.
        """
        out = {}
        for ch, b0 in b0_by_channel.items():
            if ch not in self.quasi_steady:
                raise ValueError(f"b0_by_channel: unknown channel '{ch}' (known {CHANNELS})")
            out[ch] = float(b0) / self.quasi_steady[ch]
        return out


def _flap_equilibrium(f, state, inputs, wind):
    """Solve a1s_dot = b1s_dot = 0 for (a1s, b1s), the rest of the state fixed (Newton)."""
    s = list(state)

    def fl(a1, b1):
        s[12], s[13] = a1, b1
        d = f(s, *inputs, *wind, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
        return np.array([d[12], d[13]])

    z = np.array([state[12], state[13]], dtype=float)
    for _ in range(8):
        r0 = fl(*z)
        jac = np.empty((2, 2))
        for j in range(2):
            dz = np.zeros(2)
            dz[j] = 1e-7
            jac[:, j] = (fl(*(z + dz)) - fl(*(z - dz))) / 2e-7
        z = z - np.linalg.solve(jac, r0)
    s[12], s[13] = float(z[0]), float(z[1])
    return s


def control_effectiveness(params, trim, step_rad=1e-4):
    """Identify each channel's d(acceleration)/d(input) at a hover trim.

    Parameters
    ----------
    params : HeliParams
    trim : TrimResult
        From :func:`heli_sim_pkg.plant.trim_hover` (its mass and inertia are used).
    step_rad : float
        Central-difference step on the blade pitch, rad.

    Returns
    -------
    ControlEffectiveness
    """
    if not step_rad > 0.0:
        raise ValueError(f"step_rad = {step_rad!r} must be > 0")
    f = make_derivative(params, trim.mass_kg, trim.inertia_diag_kg_m2, True)
    wind = trim.wind_ned_m_s
    inst, qs = {}, {}
    for ch in CHANNELS:
        i_in, i_out, sign = _CHANNEL_MAP[ch]
        vals_i, vals_q = [], []
        for h in (step_rad, -step_rad):
            u = list(trim.inputs)
            u[i_in] += h
            d = f(list(trim.state), *u, *wind, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
            vals_i.append(d[i_out])
            s_eq = _flap_equilibrium(f, trim.state, u, wind)
            d = f(s_eq, *u, *wind, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
            vals_q.append(d[i_out])
        inst[ch] = sign * (vals_i[0] - vals_i[1]) / (2.0 * step_rad)
        qs[ch] = sign * (vals_q[0] - vals_q[1]) / (2.0 * step_rad)
    return ControlEffectiveness(instantaneous=inst, quasi_steady=qs,
                                flapping_time_constant_s=params.tau_flap_s, step_rad=step_rad)
