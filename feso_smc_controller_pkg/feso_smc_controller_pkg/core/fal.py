"""Han's nonlinear gain function fal() (paper eq. 14)."""

import math

import numpy as np

__all__ = ['fal', 'fal_linear_gain', 'fal_zone_rule']


def _check(alpha, delta):
    if not (isinstance(alpha, (int, float)) and math.isfinite(alpha) and alpha > 0.0):
        raise ValueError(f'fal: alpha must be a finite number > 0, got {alpha!r}')
    if not (isinstance(delta, (int, float)) and math.isfinite(delta) and delta > 0.0):
        raise ValueError(f'fal: delta must be a finite number > 0, got {delta!r}')


def fal_linear_gain(alpha, delta):
    """Slope of fal() inside its linear zone, ``delta**(alpha - 1)``.

    Parameters
    ----------
    alpha : float
        Exponent λ (> 0).
    delta : float
        Half-width ζ of the linear zone (> 0).

    Returns
    -------
    float
        ``1 / delta**(1 - alpha)`` (eq. 14, first branch).
    """
    _check(alpha, delta)
    return delta ** (alpha - 1.0)


def fal(e, alpha, delta):
    """Han's fal function (eq. 14).

    ``fal(e, α, δ) = e / δ**(1-α)`` for ``|e| <= δ``, else ``|e|**α · sign(e)``.
    Continuous at ``|e| = δ`` (both branches give ``δ**α · sign(e)``).

    Parameters
    ----------
    e : float or numpy.ndarray
        Error (any unit).
    alpha : float
        Exponent λ (> 0); λ = 1 gives the linear function e.
    delta : float
        Half-width ζ (> 0) of the linear zone (the paper's ξ row).

    Returns
    -------
    float or numpy.ndarray
        Same shape as ``e``; a Python float for a scalar ``e``.

    Raises
    ------
    ValueError
        If ``alpha`` or ``delta`` is not a finite positive number.
    """
    _check(alpha, delta)
    if isinstance(e, (int, float)):
        a = abs(e)
        if a <= delta:
            return e * delta ** (alpha - 1.0)
        return math.copysign(a ** alpha, e)
    arr = np.asarray(e, dtype=float)
    a = np.abs(arr)
    lin = arr * delta ** (alpha - 1.0)
    nonlin = np.sign(arr) * np.power(np.maximum(a, delta), alpha)
    out = np.where(a <= delta, lin, nonlin)
    return out if out.ndim else float(out)


def fal_zone_rule(beta2, beta3, zeta, lambda1, lambda2, zeta_new=None):
    """fal's linear zone tied to the expected innovation, keeping the observer's linear poles.

    Inside fal's linear zone (|e| <= ζ) the ESO of eq. 13 is linear with the gains
    l1 = β1, l2 = β2·ζ^(λ1−1), l3 = β3·ζ^(λ2−1) (:func:`~.observer.eso_linear_matrix`); outside
    it the x̂2 / x̂3 corrections grow only as |e|^λ, i.e. the effective gains fall by
    (ζ/|e|)^(1−λ). A zone much smaller than the innovations a flight produces therefore cuts
    the observer's gains by that factor whenever it is needed (docs/control.md, "fal's ζ").

    The rule (docs/control.md): choose ζ' = the expected innovation |x̂1 − y| (measured: its
    95th percentile on a reference flight) and rescale β2, β3 so that l2, l3 are unchanged:
    β2' = β2·(ζ'/ζ)^(1−λ1), β3' = β3·(ζ'/ζ)^(1−λ2). ``zeta_new=None`` gives the limit ζ' → ∞, the
    linear ESO with the same poles: λ1 = λ2 = 1, β2' = l2, β3' = l3 (ζ is then irrelevant).

    Parameters
    ----------
    beta2, beta3, zeta, lambda1, lambda2 : float
        The channel's gains (> 0).
    zeta_new : float, optional
        The new zone half-width ζ' (> 0); None: the linear ESO.

    Returns
    -------
    (beta2', beta3', zeta', lambda1', lambda2') : tuple of float
    """
    for name, v in (('beta2', beta2), ('beta3', beta3), ('zeta', zeta), ('lambda1', lambda1),
                    ('lambda2', lambda2)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v)
                                                                        and v > 0.0):
            raise ValueError(f'fal_zone_rule: {name} must be a finite number > 0, got {v!r}')
    if zeta_new is None:
        return (beta2 * zeta ** (lambda1 - 1.0), beta3 * zeta ** (lambda2 - 1.0), float(zeta),
                1.0, 1.0)
    if isinstance(zeta_new, bool) or not isinstance(zeta_new, (int, float)) or not (
            math.isfinite(zeta_new) and zeta_new > 0.0):
        raise ValueError(f'fal_zone_rule: zeta_new must be a finite number > 0, got {zeta_new!r}')
    r = zeta_new / zeta
    return (beta2 * r ** (1.0 - lambda1), beta3 * r ** (1.0 - lambda2), float(zeta_new),
            float(lambda1), float(lambda2))
