"""Which rigid-body mode goes unstable first as the number of flagella grows (Section 4D).

For rod-like active flagella (Section 3A: :math:`k_C = C_nL`, :math:`k_T = C_nL^2/2`,
:math:`k_F = C_nL^3/3`, :math:`C_n = -4\\pi c`, :math:`K_F = k_D = 0`) the first
instability of a cell with :math:`N \\ge 3` flagella is the normal translation
(threshold :math:`\\omega_{0T3}`) or the pure rotation about the normal
(:math:`\\omega_{0R}`), by eq:153c.  Their ratio :math:`r = \\omega_{0T3}/\\omega_{0R}` is the
:math:`N = 2` ratio at :math:`c \\mapsto (N/2)c` (Section 4D), so with the closed-form
contour of :func:`nflag.polygon.closed_form.unity_contour`, :math:`r > 1` (rotation first)
exactly when

.. math:: \\frac N2\\,c < c_2^*(L) = \\frac{3(2L-1)}{4L^2(L+1)} .

Two readings of "increasing N removes the r > 1 region":

* at a fixed prefactor :math:`c` (Fig. 4a): some :math:`L` gives :math:`r > 1` iff
  :math:`N < 2c_2^*(L^*)/c` with :math:`L^*` the peak of the contour
  (:data:`nflag.polygon.closed_form.UNITY_CONTOUR_PEAK`);
* at a fixed filament radius :math:`d` (Fig. 4b), with the slender-rod prefactor
  :math:`c(L) = [\\ln(2L/d) + 1/2]^{-1}` of Section 3A: iff
  :math:`N < \\sup_L 2c_2^*(L)/c(L)`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from scipy.optimize import minimize_scalar

from nflag.polygon.closed_form import UNITY_CONTOUR_PEAK, unity_contour
from nflag.validation import require_positive

__all__ = [
    "rotation_bound",
    "rotation_bound_fixed_radius",
    "slender_rod_prefactor",
    "window_closing_N",
]


def slender_rod_prefactor(L: Any, d: Any) -> np.ndarray:
    """:math:`c = [\\ln(2L/d) + 1/2]^{-1}`, the prefactor of :math:`C_n = -4\\pi\\mu c` (3A).

    ``L`` and ``d`` (the filament radius) in cell radii; needs :math:`2L/d > e^{-1/2}`.
    """
    L = np.asarray(require_positive("L", L), dtype=float)
    d = np.asarray(require_positive("d", d), dtype=float)
    return 1.0 / (np.log(2.0 * L / d) + 0.5)


def rotation_bound(c: float) -> float:
    """:math:`2c_2^*(L^*)/c`: rotation can go unstable first, for some L, iff N is below it."""
    require_positive("c", c)
    return 2.0 * UNITY_CONTOUR_PEAK["c"] / float(c)


def rotation_bound_fixed_radius(d: float) -> tuple[float, float]:
    """:math:`\\sup_L 2c_2^*(L)/c(L)` at a fixed filament radius, and the L where it is reached.

    Rotation goes unstable first for some flagellar length iff N is below the bound.
    The supremum is a single smooth maximum (c* vanishes at L = 1/2 and decays as
    :math:`L^{-2}`, while :math:`1/c` grows only logarithmically); it is found by a
    bounded scalar search in :math:`\\ln L`.
    """
    require_positive("d", d)

    def minus_bound(logL: float) -> float:
        L = math.exp(logL)
        return -float(2.0 * unity_contour(L, 2) / slender_rod_prefactor(L, d))

    res = minimize_scalar(minus_bound, bounds=(math.log(0.5), math.log(50.0)), method="bounded",
                          options={"xatol": 1e-12})
    return -float(res.fun), math.exp(float(res.x))


def window_closing_N(bound: float) -> int:
    """The smallest N >= 2 for which translation always goes unstable first.

    ``bound`` is :func:`rotation_bound` or the first value of
    :func:`rotation_bound_fixed_radius`; :math:`r > 1` somewhere iff ``N < bound``.
    """
    require_positive("bound", bound)
    return max(2, math.ceil(bound))
