"""Han's nonlinear gain function fal() (paper eq. 14)."""

import math

import numpy as np

__all__ = ['fal', 'fal_linear_gain']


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
