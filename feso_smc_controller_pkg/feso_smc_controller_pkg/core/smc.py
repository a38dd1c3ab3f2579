"""Sliding-mode channel controllers: SMC baseline (and with a boundary layer), ESO-SMC, FESO-SMC
(eq. 5-19) and FESO-SMC with the measured rate and a reduced-order ESO (docs/control.md)."""

import math
from typing import NamedTuple

from . import kernel as K
from .gains import (BOUND_TYPES, FUZZY_TYPES, OBSERVER_ORDERS, ChannelGains,
                    default_observer_order)
from .observer import _NO_CELLS, ESO, FESO, ReducedESO, _optional_slot, _rows

_new_tuple = tuple.__new__     # builds a NamedTuple from a sequence without its Python __new__
_NAN = float('nan')

__all__ = ['ChannelTelemetry', 'switching', 'OutputLimiter', 'ChannelController']


class ChannelTelemetry(NamedTuple):
    """One channel's internals for logging.

    For ``smc`` and ``smc_bl``: x1_hat, x2_hat are the measured y, ẏ, x3_hat is the switched
    disturbance compensation d̂, and beta1..3 are 0. For a reduced-order observer
    (``feso_smc_gyro``'s attitude loop, every loop of ``feso_smc_ro``): x1_hat, x2_hat are
    the measured y, ẏ, x3_hat the reduced-order observer's x̂3, beta1 = beta2 = 0 and beta3 the
    tuned β3 (L = (β3·ζ^(λ2−1))^(1/3)). ``fault`` is '' when healthy.
    """

    x1_hat: float
    x2_hat: float
    x3_hat: float
    beta1: float
    beta2: float
    beta3: float
    s: float
    u: float
    fault: str = ''


def switching(s, boundary_layer=0.0):
    """sgn(s) (0 at 0), or sat(s/φ) if ``boundary_layer`` φ > 0."""
    return K.switching(float(s), float(boundary_layer))


class OutputLimiter:
    """Saturation to [u_min, u_max] after a rate limit |du/dt| <= rate_max.

    Parameters
    ----------
    u_min, u_max : float
        Bounds (±inf allowed).
    rate_max : float
        Rate bound per second (inf allowed).
    rows : (P, S) arrays, optional
        The compiled law's rows to keep the bounds and the last output in (a channel's own).
    """

    def __init__(self, u_min=-math.inf, u_max=math.inf, rate_max=math.inf, rows=None):
        if not u_min < u_max:
            raise ValueError(f'OutputLimiter: u_min {u_min!r} must be below u_max {u_max!r}')
        if not rate_max > 0.0:
            raise ValueError(f'OutputLimiter: rate_max must be > 0, got {rate_max!r}')
        self.u_min, self.u_max, self.rate_max = float(u_min), float(u_max), float(rate_max)
        self._p, self._s = _rows(rows)
        self._p[K.P_UMIN], self._p[K.P_UMAX], self._p[K.P_RATE] = (self.u_min, self.u_max,
                                                                   self.rate_max)
        self.last = None

    last = _optional_slot(K.S_LAST, K.S_HAS_LAST, 'The last output (None before the first).')

    def reset(self, u=None):
        """Forget (or set) the last output."""
        self.last = u

    def apply(self, u, dt):
        """Limit ``u`` given the period ``dt`` (s); returns the limited value."""
        s = self._s
        u = K.limiter_apply(float(u), float(dt), s[K.S_LAST], s[K.S_HAS_LAST] != 0.0,
                            self.u_min, self.u_max, self.rate_max)
        self.last = u
        return u


class ChannelController:
    """One second-order channel ẍ = x3 + b0·u (eq. 2) under a sliding-mode law.

    Parameters
    ----------
    gains : ChannelGains
        Validated gains.
    controller_type : {'smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro', 'feso_smc_ro'}
        ``smc``: baseline, measured y and ẏ, disturbance bounds dL, dU (see
        docs/control.md for the law). ``smc_bl``: the same with sat(s/φ), φ =
        ``gains.boundary_layer`` > 0. ``eso_smc``: eq. 18-19 with the plain ESO.
        ``feso_smc``: eq. 18-19 with the fuzzy ESO. ``feso_smc_gyro``: eq. 18-19 with x̂1 = y,
        x̂2 = ẏ (measured) and x̂3 from the fuzzy-tuned :class:`~.observer.ReducedESO`.
    substep_safety : float
        Passed to the observer.
    order : {'full', 'reduced'}, optional
        The observer's order (observer types only): 'full' = the ESO / FESO of eq. 13/16,
        'reduced' = x̂1 = y, x̂2 = ẏ (measured) and x̂3 from :class:`~.observer.ReducedESO`
        (fuzzy-tuned for the fuzzy types, fixed gain for ``eso_smc``). Default: reduced for
        ``feso_smc_gyro`` and ``feso_smc_ro``, full otherwise (:func:`~.gains.default_observer_order`
        of the attitude loop).

    Notes
    -----
    s = c·(x_g − x̂1) + (ẋ_g − x̂2)                                          (19)
    u = (ε·sgn(s) + k·s + ẍ_g + c·(ẋ_g − x̂2) − x̂3) / b0                     (18)
    SMC baseline: x̂1 = y, x̂2 = ẏ, x̂3 = d̂ = (dU+dL)/2 − (dU−dL)/2·sgn(s).
    ``sgn`` is sat(s/φ) wherever φ = boundary_layer > 0 (always for smc_bl).
    The limited u is what the observer sees at the next step.
    """

    def __init__(self, gains, controller_type, substep_safety=0.5, rows=None, order=None):
        if not isinstance(gains, ChannelGains):
            raise ValueError(f'ChannelController: gains must be ChannelGains, got {type(gains)}')
        gains.require(controller_type)
        if order is None:
            order = default_observer_order(controller_type, 'attitude')
        elif controller_type in BOUND_TYPES:
            raise ValueError(f'{gains.name}: controller_type {controller_type} has no observer '
                             f'(order {order!r})')
        elif order not in OBSERVER_ORDERS:
            raise ValueError(f'{gains.name}: order must be one of {OBSERVER_ORDERS}, got {order!r}')
        self.gains = gains
        self.controller_type = controller_type
        self.order = order
        # the compiled law's rows (core/kernel.py): this channel's parameters and state, shared
        # with its observer and limiter (and views of a cascade's arrays when it passes them)
        self._p, self._s = rows = _rows(rows)
        self.limiter = OutputLimiter(gains.u_min, gains.u_max, gains.u_rate_max, rows=rows)
        g = gains
        # the measured ẏ is an input of the law (checked for finiteness) for these types
        # gyro: the reduced-order law (x2 measured: the gyro's Euler rate in the attitude loop,
        # the navigation filter's velocity / acceleration in the position / velocity loop)
        self.gyro = order == 'reduced'
        self.uses_rate = controller_type in BOUND_TYPES or self.gyro
        fuzzy_on = controller_type in FUZZY_TYPES
        P = self._p
        if controller_type in BOUND_TYPES:
            self.observer = None
            P[K.P_DM] = 0.5 * (g.d_upper + g.d_lower)        # d̂ = dM − dR·sgn(s)
            P[K.P_DR] = 0.5 * (g.d_upper - g.d_lower)
        elif self.gyro:
            f = g.fuzzy
            if f is None:        # eso_smc without a fuzzy section: the tuner is off anyway
                self.observer = ReducedESO(g.b0, g.beta3, g.zeta, g.lambda2, enabled=False,
                                           rows=rows)
            else:
                self.observer = ReducedESO(g.b0, g.beta3, g.zeta, g.lambda2, f.e_scale,
                                           f.de_scale, f.delta_scale[2], f.beta_lo_ratio,
                                           f.beta_hi_ratio, enabled=fuzzy_on, error=f.error,
                                           rows=rows)
        elif not fuzzy_on:
            self.observer = ESO(g.b0, g.beta1, g.beta2, g.beta3, g.zeta, g.lambda1, g.lambda2,
                                substep_safety, rows=rows)
        else:
            f = g.fuzzy
            self.observer = FESO(g.b0, g.beta1, g.beta2, g.beta3, g.zeta, f.e_scale, f.de_scale,
                                 f.delta_scale, g.lambda1, g.lambda2, f.beta_lo_ratio,
                                 f.beta_hi_ratio, enabled=True, substep_safety=substep_safety,
                                 error=f.error, rows=rows)
        if controller_type in BOUND_TYPES:
            P[K.P_LAW] = K.LAW_CODES[controller_type]
        elif self.gyro:
            P[K.P_LAW] = K.LAW_REDUCED
        else:
            P[K.P_LAW] = K.LAW_FESO_SMC if fuzzy_on else K.LAW_ESO_SMC
        P[K.P_C], P[K.P_EPS], P[K.P_K], P[K.P_B0] = g.c, g.epsilon, g.k, g.b0
        P[K.P_PHI] = g.boundary_layer
        self._cells = (self.observer.tuner.cells if getattr(self.observer, 'tuner', None)
                       is not None else _NO_CELLS)
        self.u = 0.0
        self.limiter.reset(0.0)  # the output starts at 0: the rate limit applies from step 1
        self.fault_count = 0

    u = property(lambda self: float(self._s[K.S_U]),
                 lambda self, v: self._s.__setitem__(K.S_U, float(v)),
                 doc='The last output (limited, channel unit).')
    fault_count = property(lambda self: int(self._s[K.S_FAULTS]),
                           lambda self, v: self._s.__setitem__(K.S_FAULTS, float(v)),
                           doc='Steps refused for a bad input.')

    def reset(self, y=None, ydot=0.0):
        """Zero the output; re-initialise the observer at y (or on the next step)."""
        self.u = 0.0
        self.limiter.reset(0.0)
        if self.gyro:
            self.observer.reset(None if y is None else ydot)
        elif self.observer is not None:
            if y is None:
                self.observer.initialised = False
            else:
                self.observer.reset(y, ydot)

    def set_applied(self, u):
        """Override the output the plant actually received (e.g. an integrator clipped it).

        The observer sees this value at the next step (as it sees the limited u), so a
        saturated downstream integrator does not wind x̂3 up. Telemetry keeps the computed u.
        """
        self.u = float(u)
        self.limiter.last = self.u

    def fault_text(self, bad):
        """The fault message of :func:`~.kernel.channel_step`'s bad-input mask ``bad``."""
        names = [n for i, n in enumerate(K.BAD_NAMES) if bad & (1 << i)]
        return f'{self.gains.name}: non-finite ' + ','.join(names)

    def telemetry_of(self, row):
        """ChannelTelemetry of a telemetry row ``S[S_T_X1:S_T_BAD + 1]`` as a list (reused)."""
        bad = int(row[8])
        row[8] = self.fault_text(bad) if bad else ''
        return _new_tuple(ChannelTelemetry, row)

    @property
    def telemetry(self):
        """ChannelTelemetry of the last step (from the state row; zeros before the first)."""
        return self.telemetry_of(self._s[K.S_T_X1:K.S_T_BAD + 1].tolist())

    def step(self, x_g, xd_g, xdd_g, y, ydot, dt):
        """Compute the channel output.

        Parameters
        ----------
        x_g, xd_g, xdd_g : float
            Reference x_g and its first and second derivatives.
        y : float
            Measured x1.
        ydot : float or None
            Measured x2 (needed by ``smc``, ``smc_bl``, ``feso_smc_gyro``; ignored by the
            full-observer types).
        dt : float
            Time since the previous step (s), > 0.

        Returns
        -------
        u : float
            Limited output (channel unit); on bad input the last valid output.
        telemetry : ChannelTelemetry
            ``fault`` names the bad input, if any.
        """
        # None is a bad input too, named like a NaN: the kernel's fault path takes both
        x = [_NAN if v is None else float(v)
             for v in (x_g, xd_g, xdd_g, y, ydot if self.uses_rate else 0.0, dt)]
        K.channel_step(self._p, self._s, self._cells, x[0], x[1], x[2], x[3], x[4], x[5])
        return self.u, self.telemetry
