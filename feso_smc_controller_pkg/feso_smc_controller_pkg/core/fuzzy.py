"""Fuzzy gain tuner of the FESO (paper sec. 2.4.1-2.4.3, Tables 1-3, eq. 17).

Pure float math with precomputed tables: with the inputs clipped to [-1, 1] and
triangles of half-width 0.5 peaking at -1, -0.5, 0, 0.5, 1, at most two adjacent
input levels are active per input, so at most four rules fire. The tuner works on
*normalised* universes; the scaling from physical errors and to gain steps is the
FESO's job (see :class:`feso_smc_controller_pkg.core.observer.FESO`).
"""

import math

import numpy as np

from .kernel import (METHOD_CENTROID, METHOD_WEIGHTED, _centroid5, fuzzy_evaluate,
                     level_degrees, locate)

__all__ = ['LEVELS', 'LEVEL_VALUES', 'RULE_TABLES', 'FuzzyGainTuner']

#: Linguistic levels, in order.
LEVELS = ('NB', 'NS', 'ZO', 'PS', 'PB')
#: Peak positions of the input memberships and the g_i of eq. 17.
LEVEL_VALUES = (-1.0, -0.5, 0.0, 0.5, 1.0)

# Tables 1-3 of the paper: rows e(t) = NB..PB, columns de(t) = NB..PB.
# Table 3 row ZO column NS reads "Z0" in the paper: ZO.
RULE_TABLES = (
    (  # Table 1: delta beta1
        ('NB', 'NB', 'NS', 'NS', 'ZO'),
        ('NS', 'NS', 'NS', 'ZO', 'ZO'),
        ('NS', 'ZO', 'ZO', 'ZO', 'PS'),
        ('NS', 'ZO', 'PS', 'PS', 'PS'),
        ('ZO', 'ZO', 'PS', 'PS', 'PB'),
    ),
    (  # Table 2: delta beta2
        ('NB', 'NS', 'ZO', 'ZO', 'PS'),
        ('NB', 'NS', 'ZO', 'PS', 'ZO'),
        ('NS', 'NS', 'ZO', 'PS', 'PB'),
        ('ZO', 'ZO', 'ZO', 'PS', 'PB'),
        ('PS', 'PS', 'PS', 'PB', 'PB'),
    ),
    (  # Table 3: delta beta3
        ('NB', 'NB', 'NS', 'NS', 'ZO'),
        ('NS', 'NS', 'ZO', 'ZO', 'PS'),
        ('NS', 'ZO', 'ZO', 'PS', 'PB'),
        ('ZO', 'ZO', 'PS', 'PS', 'PB'),
        ('PS', 'PS', 'PS', 'PS', 'PB'),
    ),
)

_METHODS = ('weighted_average', 'centroid')


_locate = locate     # clip to [-1, 1]; (lower level index 0..3, weight of the next level)


class FuzzyGainTuner:
    """Two-input, three-output Mamdani tuner for Δβ1, Δβ2, Δβ3.

    Parameters
    ----------
    rule_tables : sequence of three 5x5 tables of level names, optional
        Rows e(t), columns ė(t), levels ``NB NS ZO PS PB``. Default: Tables 1-3.
    method : {'weighted_average', 'centroid'}
        ``'weighted_average'`` (default) is eq. 17, Δβ = Σ g_i·S_i / Σ S_i with
        g = (-1, -0.5, 0, 0.5, 1) and S_i the max of the firing strengths (AND = min)
        of the rules that give level i. ``'centroid'`` is Mamdani max-min with the
        exact area centroid of the aggregated clipped output triangles on [-1, 1].

    Notes
    -----
    Memberships: triangles peaking at -1, -0.5, 0, 0.5, 1 with half-width 0.5;
    inputs are clipped to [-1, 1] first, so no shoulders are needed. Each input's
    memberships sum to 1, hence Σ S_i >= 1/4 and eq. 17 is always defined.
    """

    def __init__(self, rule_tables=None, method='weighted_average'):
        if method not in _METHODS:
            raise ValueError(f'FuzzyGainTuner: method must be one of {_METHODS}, got {method!r}')
        self.method = method
        tables = RULE_TABLES if rule_tables is None else rule_tables
        self.rule_tables = self._validate_tables(tables)
        # cell (i, j) of the 4x4 grid of active pairs -> per table the output levels of
        # the rules (i, j), (i, j+1), (i+1, j), (i+1, j+1).
        self._cells = [[tuple((tab[i][j], tab[i][j + 1], tab[i + 1][j], tab[i + 1][j + 1])
                              for tab in self.rule_tables)
                        for j in range(4)] for i in range(4)]
        # the same as an int64 array (4, 4, 3, 4) for the compiled tuner (core/kernel.py)
        self.cells = np.array(self._cells, dtype=np.int64)
        self.method_code = METHOD_CENTROID if method == 'centroid' else METHOD_WEIGHTED

    @staticmethod
    def _validate_tables(tables):
        if len(tables) != 3:
            raise ValueError(f'FuzzyGainTuner: rule_tables must hold 3 tables, got {len(tables)}')
        out = []
        for n, tab in enumerate(tables):
            if len(tab) != 5 or any(len(row) != 5 for row in tab):
                raise ValueError(f'FuzzyGainTuner: rule_tables[{n}] must be 5x5')
            rows = []
            for row in tab:
                idx = []
                for name in row:
                    key = 'ZO' if name in ('Z0', 'Zo') else name
                    if key not in LEVELS:
                        raise ValueError(
                            f'FuzzyGainTuner: rule_tables[{n}] has unknown level {name!r}; '
                            f'allowed {LEVELS}')
                    idx.append(LEVELS.index(key))
                rows.append(tuple(idx))
            out.append(tuple(rows))
        return tuple(out)

    @staticmethod
    def memberships(x):
        """Membership degrees of the five levels for one input.

        Parameters
        ----------
        x : float
            Normalised input; clipped to [-1, 1].

        Returns
        -------
        list of float
            Degrees of NB, NS, ZO, PS, PB.
        """
        i, t = _locate(float(x))
        mu = [0.0] * 5
        mu[i] = 1.0 - t
        mu[i + 1] = t
        return mu

    def level_degrees(self, e, de):
        """Output-level degrees S_i (eq. 17) of the three tables.

        Parameters
        ----------
        e, de : float
            Normalised e(t) and ė(t); clipped to [-1, 1].

        Returns
        -------
        tuple of three lists of 5 floats
            S for Δβ1, Δβ2, Δβ3.
        """
        e, de = float(e), float(de)
        return tuple([float(v) for v in level_degrees(self.cells, e, de, k)] for k in range(3))

    def evaluate(self, e, de):
        """Normalised gain changes (Δβ1, Δβ2, Δβ3), each in [-1, 1].

        Parameters
        ----------
        e : float
            Normalised observer error e(t); clipped to [-1, 1].
        de : float
            Normalised ė(t); clipped to [-1, 1].

        Returns
        -------
        tuple of float
            (Δβ1, Δβ2, Δβ3) on the normalised output universe.
        """
        if not (math.isfinite(e) and math.isfinite(de)):
            raise ValueError(f'FuzzyGainTuner.evaluate: inputs must be finite, got e={e!r}, de={de!r}')
        d1, d2, d3 = fuzzy_evaluate(self.cells, self.method_code, float(e), float(de))
        return float(d1), float(d2), float(d3)


def _centroid(s):
    """Exact area centroid of max_i min(S_i, tri_i(y)) on y in [-1, 1] (the compiled one)."""
    return _centroid5(float(s[0]), float(s[1]), float(s[2]), float(s[3]), float(s[4]))
