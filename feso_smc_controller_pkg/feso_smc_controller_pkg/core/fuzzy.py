"""Fuzzy gain tuner of the FESO (paper sec. 2.4.1-2.4.3, Tables 1-3, eq. 17).

Pure float math with precomputed tables: with the inputs clipped to [-1, 1] and
triangles of half-width 0.5 peaking at -1, -0.5, 0, 0.5, 1, at most two adjacent
input levels are active per input, so at most four rules fire. The tuner works on
*normalised* universes; the scaling from physical errors and to gain steps is the
FESO's job (see :class:`feso_smc_controller_pkg.core.observer.FESO`).
"""

import math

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
        i, t = _locate(float(e))
        j, u = _locate(float(de))
        t0 = 1.0 - t
        u0 = 1.0 - u
        w = (min(t0, u0), min(t0, u), min(t, u0), min(t, u))  # AND = min
        out = []
        for levels in self._cells[i][j]:
            s = [0.0] * 5
            for k in range(4):
                lv = levels[k]
                if w[k] > s[lv]:
                    s[lv] = w[k]
            out.append(s)
        return tuple(out)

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
        if self.method == 'centroid':
            return tuple(_centroid(s) for s in self.level_degrees(e, de))
        i, t = _locate(e)
        j, u = _locate(de)
        t0 = 1.0 - t
        u0 = 1.0 - u
        w0 = t0 if t0 < u0 else u0
        w1 = t0 if t0 < u else u
        w2 = t if t < u0 else u0
        w3 = t if t < u else u
        res = []
        for l0, l1, l2, l3 in self._cells[i][j]:
            s = [0.0, 0.0, 0.0, 0.0, 0.0]
            s[l0] = w0
            if w1 > s[l1]:
                s[l1] = w1
            if w2 > s[l2]:
                s[l2] = w2
            if w3 > s[l3]:
                s[l3] = w3
            # eq. 17 with g = (-1, -0.5, 0, 0.5, 1)
            res.append((-s[0] - 0.5 * s[1] + 0.5 * s[3] + s[4]) / (s[0] + s[1] + s[2] + s[3] + s[4]))
        return res[0], res[1], res[2]


def _centroid(s):
    """Exact area centroid of max_i min(S_i, tri_i(y)) on y in [-1, 1]."""
    area = 0.0
    moment = 0.0
    for m in range(4):
        sa = s[m]
        sb = s[m + 1]
        if sa == 0.0 and sb == 0.0:
            continue
        g = LEVEL_VALUES[m]
        cand = sorted({0.0, 1.0, 0.5, 1.0 - sa, sb, sa, 1.0 - sb})
        prev_y = prev_mu = None
        for tt in cand:
            if tt < 0.0 or tt > 1.0:
                continue
            a = sa if sa < 1.0 - tt else 1.0 - tt
            b = sb if sb < tt else tt
            mu = a if a > b else b
            y = g + 0.5 * tt
            if prev_y is not None:
                h = y - prev_y
                area += 0.5 * h * (prev_mu + mu)
                moment += h / 6.0 * (prev_mu * (2.0 * prev_y + y) + mu * (prev_y + 2.0 * y))
            prev_y, prev_mu = y, mu
    return moment / area
