"""Extended state observer (eq. 13) and the fuzzy ESO (eq. 16-17).

Discretisation: forward Euler with ``N`` equal sub-steps per call, holding the
measurement ``y`` (the newest sample) and the input ``u`` (the one applied over the
elapsed period). ``N = ceil(dt / h_max)`` where ``h_max`` is a safety fraction of the
largest Euler step for which the observer, linearised in fal's linear zone (the
zone with the largest effective gains), is stable for every corner of the β box.
"""

import itertools
import math

import numpy as np

from . import kernel as K
from .fuzzy import FuzzyGainTuner

_NO_CELLS = np.zeros((4, 4, 3, 4), dtype=np.int64)    # the plain ESO has no tuner


def _rows(rows):
    """(P, S) rows of the compiled law: the given pair (views of a controller's arrays) or new."""
    if rows is None:
        return np.zeros(K.N_PARAMS), np.zeros(K.N_STATE)
    return rows


def _optional_slot(value, has, doc):
    """A property over the state row for a float that may be None: the value at S[value], set
    when S[has] is non-zero (assigning None clears it)."""
    def get(self):
        return float(self._s[value]) if self._s[has] else None

    def set_(self, v):
        self._s[value] = 0.0 if v is None else float(v)
        self._s[has] = 0.0 if v is None else 1.0
    return property(get, set_, doc=doc)

__all__ = ['eso_linear_matrix', 'euler_step_limit', 'euler_spectral_radius', 'ESO', 'FESO',
           'TUNER_ERRORS', 'ReducedESO', 'reduced_eso_bandwidth', 'acceleration_filter_rule',
           'ACCELERATION_FILTER_RATIO']

# Which error feeds the fuzzy tuner (paper sec. 2.4.1 says only "e(t)"; docs/control.md):
# 'innovation' = x̂1 − y (default), 'negative_innovation' = y − x̂1, 'tracking' = x_g − y (eq. 3).
TUNER_ERRORS = ('innovation', 'negative_innovation', 'tracking')


def eso_linear_matrix(beta1, beta2, beta3, zeta, lambda1=0.5, lambda2=0.25):
    """Error-dynamics matrix of eq. 13 inside fal's linear zone.

    With fal(e, λ, ζ) = e·ζ^(λ−1) for |e| <= ζ the estimate error obeys
    ``ė = A·e``, ``A = [[-β1, 1, 0], [-β2·ζ^(λ1−1), 0, 1], [-β3·ζ^(λ2−1), 0, 0]]``.

    Parameters
    ----------
    beta1, beta2, beta3 : float
        Observer gains.
    zeta : float
        fal linear-zone half-width.
    lambda1, lambda2 : float
        fal exponents.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
    """
    l2 = beta2 * zeta ** (lambda1 - 1.0)
    l3 = beta3 * zeta ** (lambda2 - 1.0)
    return np.array([[-beta1, 1.0, 0.0], [-l2, 0.0, 1.0], [-l3, 0.0, 0.0]])


def euler_step_limit(A):
    """Largest forward-Euler step h with ρ(I + h·A) < 1 (open bound).

    For an eigenvalue λ with Re λ < 0, |1 + hλ| < 1 iff h < −2·Re λ / |λ|².

    Parameters
    ----------
    A : array_like, shape (n, n)
        Continuous-time matrix, Hurwitz.

    Returns
    -------
    float
        The bound in seconds (0 if A is not Hurwitz).
    """
    lam = np.linalg.eigvals(np.asarray(A, dtype=float))
    if np.any(lam.real >= 0.0):
        return 0.0
    return float(np.min(-2.0 * lam.real / np.abs(lam) ** 2))


def euler_spectral_radius(A, dt, n_substeps=1):
    """Spectral radius of the Euler sub-step map ``I + (dt/N)·A``.

    The map over one control period is its N-th power, whose radius is this
    value to the power N; both are < 1 together.

    Parameters
    ----------
    A : array_like, shape (n, n)
    dt : float
        Control period (s).
    n_substeps : int
        Sub-steps N per period.

    Returns
    -------
    float
    """
    h = dt / n_substeps
    M = np.eye(len(A)) + h * np.asarray(A, dtype=float)
    return float(np.max(np.abs(np.linalg.eigvals(M))))


class ESO:
    """Third-order extended state observer (eq. 13) with Han's fal (eq. 14).

    Parameters
    ----------
    b0 : float
        Nominal control gain (> 0).
    beta1, beta2, beta3 : float
        Observer gains (> 0).
    zeta : float
        fal linear-zone half-width ζ (> 0).
    lambda1, lambda2 : float
        fal exponents (Han: 0.5, 0.25).
    substep_safety : float
        h_max = substep_safety · (stability limit of the Euler step); in (0, 1).
    beta_box : sequence of 3 (lo, hi) pairs, optional
        Range the gains may take (FESO); h_max covers all corners. Default: nominal.

    Notes
    -----
    State starts at (y, 0, 0) on the first :meth:`update` (or at :meth:`reset`).
    """

    def __init__(self, b0, beta1, beta2, beta3, zeta, lambda1=0.5, lambda2=0.25,
                 substep_safety=0.5, beta_box=None, rows=None):
        for name, v in (('b0', b0), ('beta1', beta1), ('beta2', beta2), ('beta3', beta3),
                        ('zeta', zeta), ('lambda1', lambda1), ('lambda2', lambda2)):
            if not (math.isfinite(v) and v > 0.0):
                raise ValueError(f'ESO: {name} must be finite and > 0, got {v!r}')
        if not 0.0 < substep_safety < 1.0:
            raise ValueError(f'ESO: substep_safety must be in (0, 1), got {substep_safety!r}')
        # parameter and state rows of the compiled law (core/kernel.py); a ChannelController
        # passes its own rows, so the observer and the channel share one state
        self._p, self._s = _rows(rows)
        self.b0 = float(b0)
        self.beta_nominal = (float(beta1), float(beta2), float(beta3))
        self.zeta = float(zeta)
        self.lambda1 = float(lambda1)
        self.lambda2 = float(lambda2)
        self._lin1 = self.zeta ** (self.lambda1 - 1.0)
        self._lin2 = self.zeta ** (self.lambda2 - 1.0)
        if beta_box is None:
            beta_box = [(b, b) for b in self.beta_nominal]
        self.beta_box = tuple((float(lo), float(hi)) for lo, hi in beta_box)
        self.beta = list(self.beta_nominal)
        limits = [(euler_step_limit(self.linear_matrix(c)), c) for c in self.corners()]
        limit, worst = min(limits)
        if limit <= 0.0:
            raise ValueError(f'ESO: linearised observer (fal linear zone) is not Hurwitz at '
                             f'beta = {tuple(round(b, 6) for b in worst)} (zeta={zeta!r}); '
                             'narrow the beta bounds (beta_lo_ratio/beta_hi_ratio)')
        self.euler_limit_s = limit
        P = self._p
        self.max_substep_s = substep_safety * limit
        P[K.P_B0] = self.b0
        P[K.P_ZETA] = self.zeta
        P[K.P_LIN1], P[K.P_LIN2] = self._lin1, self._lin2
        P[K.P_A1], P[K.P_A2] = self.lambda1, self.lambda2
        P[K.P_BN1], P[K.P_BN2], P[K.P_BN3] = self.beta_nominal
        for j, (lo, hi) in enumerate(self.beta_box):
            P[K.P_LO1 + 2 * j], P[K.P_HI1 + 2 * j] = lo, hi
        self._s[K.S_X1:K.S_X3 + 1] = 0.0
        self._s[K.S_INIT] = 0.0

    # the state lives in the kernel's row; these give it the Python view it always had
    @property
    def x_hat(self):
        """[x̂1, x̂2, x̂3] (a new list; assign a sequence of 3 to set)."""
        s = self._s
        return [float(s[K.S_X1]), float(s[K.S_X2]), float(s[K.S_X3])]

    @x_hat.setter
    def x_hat(self, v):
        self._s[K.S_X1], self._s[K.S_X2], self._s[K.S_X3] = (float(x) for x in v)

    @property
    def beta(self):
        """[β1, β2, β3], the current gains (a new list; assign a sequence of 3 to set)."""
        s = self._s
        return [float(s[K.S_B1]), float(s[K.S_B2]), float(s[K.S_B3])]

    @beta.setter
    def beta(self, v):
        self._s[K.S_B1], self._s[K.S_B2], self._s[K.S_B3] = (float(x) for x in v)

    @property
    def max_substep_s(self):
        """h_max (s): the longest Euler sub-step (substep_safety · the stability limit)."""
        return float(self._p[K.P_HMAX])

    @max_substep_s.setter
    def max_substep_s(self, v):
        self._p[K.P_HMAX] = float(v)

    @property
    def initialised(self):
        """False until the first update (or reset)."""
        return bool(self._s[K.S_INIT])

    @initialised.setter
    def initialised(self, v):
        self._s[K.S_INIT] = 1.0 if v else 0.0

    def corners(self):
        """All corners of the β box (tuples of β1, β2, β3)."""
        return list(itertools.product(*[sorted(set(b)) for b in self.beta_box]))

    def linear_matrix(self, betas=None):
        """:func:`eso_linear_matrix` at ``betas`` (default: current gains)."""
        b = self.beta if betas is None else betas
        return eso_linear_matrix(b[0], b[1], b[2], self.zeta, self.lambda1, self.lambda2)

    def substeps_for(self, dt):
        """Number of Euler sub-steps used for a period ``dt`` (s)."""
        return K.substeps(self._p, float(dt))

    def spectral_radius(self, dt, betas=None):
        """Spectral radius of the linearised sub-step map at period ``dt``."""
        return euler_spectral_radius(self.linear_matrix(betas), dt, self.substeps_for(dt))

    def reset(self, y=0.0, ydot=0.0):
        """Set the estimates to (y, ydot, 0) and the gains to nominal."""
        K.eso_reset(self._p, self._s, float(y), float(ydot))

    def update(self, y, u, dt):
        """Advance the observer over one period.

        Parameters
        ----------
        y : float
            Newest measurement of x1.
        u : float
            Control applied over the elapsed period (channel unit).
        dt : float
            Period (s), > 0.

        Returns
        -------
        tuple of float
            (x̂1, x̂2, x̂3).
        """
        K.feso_update(self._p, self._s, _NO_CELLS, float(y), float(u), float(dt), 0.0, False)
        return tuple(self.x_hat)


class FESO(ESO):
    """ESO with fuzzy-tuned gains (eq. 16-17).

    Parameters
    ----------
    b0, beta1, beta2, beta3, zeta, lambda1, lambda2, substep_safety
        As :class:`ESO` (the β are the nominal values).
    e_scale : float
        |e| mapped to the universe edge (e = x̂1 − y, channel unit).
    de_scale : float
        |ė| mapped to the universe edge (channel unit / s).
    delta_scale : sequence of 3 float
        Gain step per update for a normalised Δβ_j = 1.
    beta_lo_ratio, beta_hi_ratio : float
        β_j stays in [lo·β_j,nom, hi·β_j,nom].
    tuner : FuzzyGainTuner, optional
        Default ``FuzzyGainTuner()`` (eq. 17 weighted average).
    enabled : bool
        False freezes the gains at nominal (plain ESO).
    error : {'innovation', 'negative_innovation', 'tracking'}
        The tuner's e(t): x̂1 − y, y − x̂1, or x_g − y (needs ``x_g`` in :meth:`update`).

    Notes
    -----
    At each update, before integrating: e = x̂1 − y (the innovation of the
    prediction against the new sample), ė = (e − e_prev)/dt (0 on the first update),
    Δβ = delta_scale · tuner(e/e_scale, ė/de_scale), β ← clip(β + Δβ) (eq. 16).
    """

    def __init__(self, b0, beta1, beta2, beta3, zeta, e_scale, de_scale, delta_scale,
                 lambda1=0.5, lambda2=0.25, beta_lo_ratio=0.7, beta_hi_ratio=1.5,
                 tuner=None, enabled=True, substep_safety=0.5, error='innovation', rows=None):
        if error not in TUNER_ERRORS:
            raise ValueError(f'FESO: error must be one of {TUNER_ERRORS}, got {error!r}')
        self.error = error
        box = [(beta_lo_ratio * b, beta_hi_ratio * b) for b in (beta1, beta2, beta3)]
        super().__init__(b0, beta1, beta2, beta3, zeta, lambda1, lambda2, substep_safety,
                         beta_box=box if enabled else None, rows=rows)
        for name, v in (('e_scale', e_scale), ('de_scale', de_scale)):
            if not (math.isfinite(v) and v > 0.0):
                raise ValueError(f'FESO: {name} must be finite and > 0, got {v!r}')
        if len(delta_scale) != 3 or any(not (math.isfinite(d) and d >= 0) for d in delta_scale):
            raise ValueError(f'FESO: delta_scale must be 3 finite values >= 0, got {delta_scale!r}')
        self.e_scale = float(e_scale)
        self.de_scale = float(de_scale)
        self.delta_scale = tuple(float(d) for d in delta_scale)
        self.tuner = tuner or FuzzyGainTuner()
        self.enabled = bool(enabled)
        P = self._p
        P[K.P_ESC], P[K.P_DESC] = self.e_scale, self.de_scale
        P[K.P_DS1], P[K.P_DS2], P[K.P_DS3] = self.delta_scale
        P[K.P_ERROR] = TUNER_ERRORS.index(error)
        P[K.P_METHOD] = self.tuner.method_code      # (enabled is an argument of feso_update)
        self._e_prev = None

    _e_prev = _optional_slot(K.S_EPREV, K.S_HAS_EPREV,
                             "The tuner's previous e (None before the first tuned update).")

    def update(self, y, u, dt, x_g=None):
        """As :meth:`ESO.update`; ``x_g`` (the reference) is used by ``error='tracking'``."""
        if x_g is None:
            if self.enabled and self.error == 'tracking':
                raise ValueError("FESO.update: x_g is required with error='tracking'")
            x_g = 0.0
        P = self._p
        P[K.P_METHOD] = self.tuner.method_code
        K.feso_update(P, self._s, self.tuner.cells, float(y), float(u), float(dt), float(x_g),
                      self.enabled)
        return tuple(self.x_hat)


def reduced_eso_bandwidth(beta3, zeta, lambda2=0.25):
    """Bandwidth ω_o (rad/s) of the full ESO, the reduced-order observer's gain L (docs/control.md).

    In fal's linear zone the full observer's characteristic polynomial is
    s³ + l1·s² + l2·s + l3 with l3 = β3·ζ^(λ2−1) (:func:`eso_linear_matrix`), and l3 is the
    product of its three pole magnitudes. Gao's bandwidth parameterisation (ACC 2003) puts all
    three at −ω_o, so l3 = ω_o³; for any gain set ``l3**(1/3)`` is the geometric mean of the pole
    magnitudes, which equals ω_o exactly for a bandwidth-parameterised set (tuned5/6: 100 rad/s).

    Parameters
    ----------
    beta3, zeta, lambda2 : float
        The full observer's β3, ζ and λ2 (> 0).

    Returns
    -------
    float
        ω_o = (β3·ζ^(λ2−1))^(1/3), rad/s.
    """
    for name, v in (('beta3', beta3), ('zeta', zeta), ('lambda2', lambda2)):
        if not (math.isfinite(v) and v > 0.0):
            raise ValueError(f'reduced_eso_bandwidth: {name} must be finite and > 0, got {v!r}')
    return (beta3 * zeta ** (lambda2 - 1.0)) ** (1.0 / 3.0)


ACCELERATION_FILTER_RATIO = 10.0     # the filter's corner 1/τ at this multiple of the observer's L


def acceleration_filter_rule(velocity_channels):
    """τ (s) of ``velocity.acceleration_filter_s`` by the rule of docs/control.md ("Observer
    order per loop"): the low-pass corner 1/τ at ten times the fastest reduced velocity observer,
    τ = 1 / (10·max_i L_i), L_i = :func:`reduced_eso_bandwidth` of channel i's β3, ζ, λ2.

    Parameters
    ----------
    velocity_channels : sequence of ChannelGains
        The velocity loop's channels (with observer gains).

    Returns
    -------
    float
        τ in s (optuna6r's velocity loop: L = 5.08 rad/s, τ = 0.0197 s).
    """
    chans = list(velocity_channels)
    if not chans or any(getattr(g, 'beta3', None) is None for g in chans):
        raise ValueError('acceleration_filter_rule: needs velocity channels with observer gains '
                         '(beta3, zeta)')
    return 1.0 / (ACCELERATION_FILTER_RATIO
                  * max(reduced_eso_bandwidth(g.beta3, g.zeta, g.lambda2) for g in chans))


class ReducedESO:
    """Reduced-order ESO for the total disturbance x3 of ẍ = x3 + b0·u, x and ẋ measured.

    Continuous form (LAAR doi 10.52292/j.laar.2015.404: no derivative of the measured rate):
    x̂3 = z + L·x2, ż = −L·z − L·(L·x2 + b0·u)  ⇒  x̂3' = L·(x3 − x̂3) (one pole at −L).
    Discrete (exact for x3 and u held over the period T):
    ν = x2,k−1 + T·(x̂3 + b0·u) − x2,k (the rate prediction's innovation),
    x̂3 ← x̂3 − (1 − e^(−L·T))/T · ν   (⇔ x̂3 ← x̂3 + (1 − e^(−LT))·((x2,k − x2,k−1)/T − b0·u − x̂3)).

    The gain comes from the full observer's gains (:func:`reduced_eso_bandwidth`): the fuzzy tuner
    adapts β3 exactly as :class:`FESO` does (Table 3, eq. 16, same step and box) and
    L = (β3·ζ^(λ2−1))^(1/3) follows it.

    Parameters
    ----------
    b0 : float
        Nominal control gain (> 0).
    beta3, zeta, lambda2 : float
        The full observer's β3 (nominal), ζ, λ2 (they set L).
    e_scale, de_scale : float
        The FESO scaling of the channel (angle unit, angle unit/s). With ``error`` =
        'innovation'/'negative_innovation' the tuner sees the rate innovation ν normalised by
        ``de_scale`` and its backward difference by ``de_scale**2 / e_scale`` (the same
        e-to-ė ratio as the FESO's); with 'tracking' it sees x_g − y as the FESO does.
    delta_scale3 : float
        β3 step per update for a normalised Δβ3 = 1 (>= 0).
    beta_lo_ratio, beta_hi_ratio : float
        β3 stays in [lo·β3,nom, hi·β3,nom].
    tuner : FuzzyGainTuner, optional
    enabled : bool
        False: L fixed at nominal.
    error : {'innovation', 'negative_innovation', 'tracking'}

    Notes
    -----
    The first update only records x2 (no innovation yet: ν = 0, x̂3 stays 0).
    """

    def __init__(self, b0, beta3, zeta, lambda2=0.25, e_scale=1.0, de_scale=1.0,
                 delta_scale3=0.0, beta_lo_ratio=0.7, beta_hi_ratio=1.5, tuner=None,
                 enabled=True, error='innovation', rows=None):
        for name, v in (('b0', b0), ('e_scale', e_scale), ('de_scale', de_scale),
                        ('beta_lo_ratio', beta_lo_ratio), ('beta_hi_ratio', beta_hi_ratio)):
            if not (math.isfinite(v) and v > 0.0):
                raise ValueError(f'ReducedESO: {name} must be finite and > 0, got {v!r}')
        if not (math.isfinite(delta_scale3) and delta_scale3 >= 0.0):
            raise ValueError(f'ReducedESO: delta_scale3 must be finite and >= 0, got {delta_scale3!r}')
        if not beta_lo_ratio <= 1.0 <= beta_hi_ratio:
            raise ValueError(f'ReducedESO: need beta_lo_ratio <= 1 <= beta_hi_ratio, got '
                             f'{beta_lo_ratio!r}, {beta_hi_ratio!r}')
        if error not in TUNER_ERRORS:
            raise ValueError(f'ReducedESO: error must be one of {TUNER_ERRORS}, got {error!r}')
        self.bandwidth_nominal = reduced_eso_bandwidth(beta3, zeta, lambda2)
        self._p, self._s = _rows(rows)       # the compiled law's rows (core/kernel.py)
        self.b0 = float(b0)
        self.beta3_nominal = float(beta3)
        self._l3_per_beta3 = float(zeta) ** (float(lambda2) - 1.0)
        self.beta_box = (beta_lo_ratio * self.beta3_nominal, beta_hi_ratio * self.beta3_nominal)
        self.e_scale = float(e_scale)
        self.de_scale = float(de_scale)
        if error == 'tracking':
            self._en_scale, self._den_scale = self.e_scale, self.de_scale
        else:   # rate innovation: rad/s and rad/s², same e-to-ė ratio as the FESO's scaling
            self._en_scale, self._den_scale = self.de_scale, self.de_scale ** 2 / self.e_scale
        self.delta_scale3 = float(delta_scale3)
        self.tuner = tuner or FuzzyGainTuner()
        self.enabled = bool(enabled)
        self.error = error
        P = self._p
        P[K.P_B0] = self.b0
        P[K.P_BN3] = self.beta3_nominal
        P[K.P_L3B] = self._l3_per_beta3
        P[K.P_LO3], P[K.P_HI3] = self.beta_box
        P[K.P_RESC], P[K.P_RDESC] = self._en_scale, self._den_scale
        P[K.P_DS3] = self.delta_scale3
        P[K.P_ERROR] = TUNER_ERRORS.index(error)
        P[K.P_ENABLED] = 1.0 if self.enabled else 0.0
        P[K.P_METHOD] = self.tuner.method_code
        K.reduced_reset(P, self._s, 0.0, False)

    x3_hat = property(lambda self: float(self._s[K.S_X3]),
                      lambda self, v: self._s.__setitem__(K.S_X3, float(v)),
                      doc='x̂3, the disturbance estimate.')
    innovation = property(lambda self: float(self._s[K.S_INNOV]),
                          lambda self, v: self._s.__setitem__(K.S_INNOV, float(v)),
                          doc='ν of the last update (the rate prediction\'s innovation).')
    beta3 = property(lambda self: float(self._s[K.S_B3]),
                     lambda self, v: self._s.__setitem__(K.S_B3, float(v)),
                     doc='The current (tuned) β3.')
    initialised = property(lambda self: bool(self._s[K.S_INIT]),
                           doc='False until the first update (or a reset with ẏ).')

    @property
    def input_lag_s(self):
        """τ_u (s) of the input-lag model (0 = none): the prediction's b0·u is b0·ū_f, with
        u_f' = (u − u_f)/τ_u and ū_f its mean over the period (docs/control.md, "Input-lag model")."""
        return float(self._p[K.P_ULAG])

    @input_lag_s.setter
    def input_lag_s(self, v):
        v = float(v)
        if not (math.isfinite(v) and v >= 0.0):
            raise ValueError(f'ReducedESO: input_lag_s must be finite and >= 0, got {v!r}')
        self._p[K.P_ULAG] = v

    lagged_input = property(lambda self: float(self._s[K.S_UF]),
                            doc='u_f, the modelled (lagged) input of the input-lag model.')
    _x2_prev = _optional_slot(K.S_X2PREV, K.S_HAS_X2PREV,
                              'ẏ of the previous update (None before the first).')
    _e_prev = _optional_slot(K.S_EPREV, K.S_HAS_EPREV,
                             "The tuner's previous e (None before the first tuned update).")

    @property
    def bandwidth(self):
        """Current gain L (rad/s) = (β3·ζ^(λ2−1))^(1/3)."""
        return K.reduced_bandwidth(self._p, self.beta3)

    @property
    def beta(self):
        """(0, 0, β3): the FESO telemetry layout (β1, β2 unused)."""
        return (0.0, 0.0, self.beta3)

    def reset(self, ydot=None):
        """x̂3 = 0, gain nominal; the next update records ``ydot`` (or uses this one)."""
        K.reduced_reset(self._p, self._s, 0.0 if ydot is None else float(ydot), ydot is not None)

    def update(self, y, ydot, u, dt, x_g=None):
        """Advance over one period.

        Parameters
        ----------
        y : float
            Measured x1 (used by ``error='tracking'`` only).
        ydot : float
            Measured x2 at this step (the Euler rate from the gyro).
        u : float
            Control applied over the elapsed period.
        dt : float
            Period (s), > 0.
        x_g : float, optional
            Reference (``error='tracking'``).

        Returns
        -------
        float
            x̂3.
        """
        if x_g is None:
            if self.enabled and self.error == 'tracking':
                raise ValueError("ReducedESO.update: x_g is required with error='tracking'")
            x_g = 0.0
        P = self._p
        P[K.P_METHOD] = self.tuner.method_code
        return K.reduced_update(P, self._s, self.tuner.cells, float(y), float(ydot), float(u),
                                float(dt), float(x_g))
