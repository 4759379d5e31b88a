r"""Rod-like active flagella (Section 3A): the ratio r of Fig. 4, its r = 1 contour, and
how the number of flagella moves it (Section 4D).

For rods, :math:`k_C = C_nL`, :math:`k_T = C_nL^2/2`, :math:`k_F = C_nL^3/3` with
:math:`C_n = -4\pi c` and :math:`K_F = k_D = 0`, and the first instability of a cell with
:math:`N \ge 3` flagella is the normal translation (:math:`\omega_{0T3}`) or the pure
rotation about the normal (:math:`\omega_{0R}`), by eq. (76) (label eq:153c).  Their ratio
:math:`r = \omega_{0T3}/\omega_{0R}` is the :math:`N = 2` ratio at :math:`c \mapsto (N/2)c`
(Section 4D), so rotation goes first (:math:`r > 1`) exactly when

.. math:: \frac N2\,c < c_2^*(L) = \frac{3(2L-1)}{4L^2(L+1)} .

This module is Fig. 4 in one place: the grid constants (:func:`rod_arrays`), the ratio
(:func:`ratio_r`), the contour in :math:`c` (Fig. 4a, :func:`unity_contour`,
:func:`rotation_window`) and in the filament radius :math:`d` with the slender-rod
prefactor :math:`c(L) = [\ln(2L/d) + 1/2]^{-1}` (Fig. 4b, :func:`unity_contour_radius`,
:func:`radius_window`), and the two readings of "increasing N removes the r > 1 region":

* at a fixed prefactor :math:`c` (Fig. 4a): some :math:`L` gives :math:`r > 1` iff
  :math:`N < 2c_2^*(L^*)/c` with :math:`L^*` the peak of the contour
  (:data:`UNITY_CONTOUR_PEAK`, :func:`rotation_bound`);
* at a fixed filament radius :math:`d` (Fig. 4b): iff
  :math:`N < \sup_L 2c_2^*(L)/c(L)` (:func:`rotation_bound_fixed_radius`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from nflag.constants import BodyDrag
from nflag.model.rft import normal_drag, slender_prefactor
from nflag.polygon.closed_form import critical_rates
from nflag.polygon.symmetry import flagella_count
from nflag.validation import (
    require_integer,
    require_positive,
    require_positive_scalar,
    require_real,
)

__all__ = [
    "UNITY_CONTOUR_PEAK",
    "radius_window",
    "ratio_r",
    "rod_arrays",
    "rotation_bound",
    "rotation_bound_fixed_radius",
    "rotation_window",
    "slender_rod_prefactor",
    "unity_contour",
    "unity_contour_radius",
    "window_closing_N",
]


def rod_arrays(c: Any, L: Any, K_T: Any = -1.0, gamma: Any = 0.5) -> dict[str, np.ndarray]:
    r"""Constants of a rod-like active flagellum on a grid (Section 3A).

    :math:`C_n = -4\pi c`, :math:`k_C = C_n L`, :math:`K_C = \gamma C_n L`,
    :math:`k_T = C_n L^2/2`, :math:`k_F = C_n L^3/3`, :math:`k_D = K_F = 0`; ``K_T`` is the
    prescribed propulsion (it cancels in the ratio r).

    Parameters
    ----------
    c : float or array_like
        Normal drag prefactor :math:`c > 0` (so :math:`C_n = -4\pi c`, nondimensional).
    L : float or array_like
        Flagellum length :math:`L > 0` in units of the body radius.
    K_T : float or array_like, optional
        Propulsive coupling :math:`K_T` (real; default -1).
    gamma : float or array_like, optional
        Drag anisotropy :math:`\gamma = C_t/C_n > 0` (default 1/2, slender rod).

    Returns
    -------
    dict of str to numpy.ndarray
        The seven constants ``k_C, K_C, k_T, K_T, k_D, k_F, K_F`` broadcast over ``c``
        and ``L``, accepted as the ``flagellum`` of :func:`critical_rates`.
    """
    c = np.asarray(require_positive("c", c), dtype=float)
    L = np.asarray(require_positive("L", L), dtype=float)
    Cn = normal_drag(c)
    gamma = np.asarray(require_positive("gamma", gamma), dtype=float)
    return {
        "k_C": Cn * L, "K_C": gamma * Cn * L, "k_T": 0.5 * Cn * L**2,
        "K_T": require_real("K_T", K_T) + 0.0 * L, "k_D": 0.0 * L,
        "k_F": Cn * L**3 / 3.0, "K_F": 0.0 * L,
    }


def ratio_r(c: Any, L: Any, N: Any = 2, body: BodyDrag | None = None) -> np.ndarray:
    r""":math:`r = \omega_{0T}/\omega_{0R}` for rod-like flagella (Section 3A, Fig. 4).

    For N = 2 this is eq. (49) (label eq:81e1) over eq. (50) (eq:81e2),
    :math:`r = |C_D + 2k_C|\,|k_T + k_F| / (|C_R + 2k_C + 4k_T + 2k_F|\,|k_T|)`.  For
    N >= 3 it is the ratio of the lowest translation and rotation thresholds,
    :math:`\omega_{0T3}/\omega_{0R}` (eq. (76), eq:153c), i.e. the N = 2 ratio with
    :math:`c \mapsto (N/2)c` (Section 4D).  r < 1: translation goes unstable first.

    Parameters
    ----------
    c : float or array_like
        Normal drag prefactor :math:`c > 0` (:func:`rod_arrays`).
    L : float or array_like
        Flagellum length :math:`L > 0` in units of the body radius.
    N : int or array_like of int, optional
        Number of flagella, :math:`N \ge 2` (default 2).
    body : BodyDrag or None, optional
        Body drag :math:`C_D, C_R`; ``None`` is the Stokes sphere of unit radius,
        :math:`C_D = -6\pi`, :math:`C_R = -8\pi`.

    Returns
    -------
    numpy.ndarray
        The ratio :math:`\omega_{0T3}/\omega_{0R}` of the ``model="paper"`` rates
        (:math:`\kappa = 1`, which cancels), broadcast over ``c``, ``L`` and ``N``.
    """
    rates = critical_rates(N, rod_arrays(c, L), 1.0, body, model="paper")
    return np.asarray(rates["omega0T3"] / rates["omega0R"])


def unity_contour(L: Any, N: Any = 2) -> np.ndarray:
    r"""The contour :math:`r = 1` of Fig. 4(a) in closed form, :math:`c^*(L)`.

    For rod-like flagella with the sphere's :math:`C_D = -6\pi`, :math:`C_R = -8\pi`,
    writing :math:`a = 4\pi c` the ratio of :func:`ratio_r` (N = 2) is

    .. math:: r = \frac{(6\pi + 2aL)(1 + 2L/3)}{8\pi + 2aL + 2aL^2 + \tfrac23 aL^3},

    and :math:`r = 1` is linear in :math:`a`:

    .. math:: c^*(L) = \frac{3(2L - 1)}{4L^2(L + 1)}\,\frac{2}{N},

    the factor :math:`2/N` from :math:`c \mapsto (N/2)c` (Section 4D).  Rotation goes
    unstable first (r > 1) exactly when :math:`c < c^*(L)`; for :math:`L \le 1/2`
    translation always wins.

    Parameters
    ----------
    L : float or array_like
        Flagellum length :math:`L > 0` in units of the body radius.
    N : int or array_like of int, optional
        Number of flagella, :math:`N \ge 2` (default 2).

    Returns
    -------
    numpy.ndarray
        :math:`c^*(L)`, broadcast over ``L`` and ``N`` (negative for :math:`L < 1/2`).
    """
    L = np.asarray(require_positive("L", L), dtype=float)
    Nf = flagella_count(N)
    return 3.0 * (2.0 * L - 1.0) / (4.0 * L**2 * (L + 1.0)) * (2.0 / Nf)


#: Maximum of :func:`unity_contour` for N = 2: at :math:`L^* = (1+\sqrt{33})/8`, where
#: :math:`d c^*/dL = 0 \Leftrightarrow 4L^2 - L - 2 = 0`.  Above :math:`c^*(L^*)`
#: translation is always the first instability (the paper's "c ≈ 0.4").
UNITY_CONTOUR_PEAK = {
    "L": (1.0 + np.sqrt(33.0)) / 8.0,
    "c": float(3.0 * (2.0 * (1.0 + np.sqrt(33.0)) / 8.0 - 1.0)
               / (4.0 * ((1.0 + np.sqrt(33.0)) / 8.0) ** 2 * ((1.0 + np.sqrt(33.0)) / 8.0 + 1.0))),
}


def rotation_window(c: float, N: int = 2) -> tuple[float, float] | None:
    r"""The interval of :math:`L` in which rotation goes unstable first (r > 1).

    The roots of :math:`c^*(L) = c`, i.e. of :math:`4c' L^3 + 4c' L^2 - 6L + 3 = 0` with
    :math:`c' = (N/2)c`, that bracket :math:`L^*` (:data:`UNITY_CONTOUR_PEAK`).

    Parameters
    ----------
    c : float
        Normal drag prefactor :math:`c > 0` (a real scalar).
    N : int, optional
        Number of flagella, :math:`N \ge 2` (default 2).

    Returns
    -------
    tuple of (float, float) or None
        The smallest and largest real roots above :math:`L = 1/2` (lengths in units of
        the body radius); ``None`` when :math:`c' \ge c^*(L^*)` (no window: translation
        always wins).
    """
    c = require_positive_scalar("c", c)
    c_eff = c * float(require_integer("N", N, 2)) / 2.0
    if c_eff >= UNITY_CONTOUR_PEAK["c"]:
        return None
    roots = np.roots([4.0 * c_eff, 4.0 * c_eff, -6.0, 3.0])
    real = np.sort(roots[np.abs(roots.imag) < 1e-9].real)
    inside = real[real > 0.5]
    return float(inside[0]), float(inside[-1])


def slender_rod_prefactor(L: Any, d: Any) -> np.ndarray:
    r"""The RFT prefactor of a slender rod, :math:`c = [\ln(2L/d) + 1/2]^{-1}` (Section 3A),
    so that :math:`C_n = -4\pi\mu c` (:func:`nflag.model.rft.slender_prefactor`, with the
    rod's length and radius named as in Fig. 4).

    Parameters
    ----------
    L : float or array_like
        Flagellum length :math:`L > 0`, in cell radii.
    d : float or array_like
        Filament radius :math:`d > 0`, in cell radii.

    Returns
    -------
    numpy.ndarray
        :math:`c`, broadcast over ``L`` and ``d``.

    Raises
    ------
    ParameterError
        Unless :math:`\ln(2L/d) + 1/2 > 0` (the rod is slender enough for the formula).
    """
    require_positive("L", L)
    require_positive("d", d)
    return slender_prefactor(L, d)


def unity_contour_radius(L: Any, N: Any = 2) -> np.ndarray:
    r"""The :math:`r = 1` contour of Fig. 4(b) in closed form, :math:`d^*(L)`.

    With :math:`c = [\ln(2L/d) + 1/2]^{-1}` the condition :math:`c < c^*(L)` of
    :func:`unity_contour` (rotation first) reads
    :math:`\ln(2L/d) > 1/c^* - 1/2`, i.e.

    .. math:: d < d^*(L) = 2L\,\exp\!\left(\tfrac12 - \frac{1}{c^*(L)}\right)
              \quad (L > 1/2),

    and :math:`d^* = 0` for :math:`L \le 1/2` (translation always first).

    Parameters
    ----------
    L : float or array_like
        Flagellum length :math:`L > 0` in units of the body radius.
    N : int or array_like of int, optional
        Number of flagella, :math:`N \ge 2` (default 2; :math:`c^*` carries the factor
        :math:`2/N`).

    Returns
    -------
    numpy.ndarray
        The filament radius :math:`d^*(L)` in units of the body radius (0 for
        :math:`L \le 1/2`), broadcast over ``L`` and ``N``.

    Raises
    ------
    ParameterError
        If ``L`` is not positive or ``N`` not an integer :math:`\ge 2`.
    """
    L = np.asarray(require_positive("L", L), dtype=float)
    cstar = unity_contour(L, N)
    with np.errstate(divide="ignore", over="ignore"):
        safe = np.where(cstar > 0, cstar, 1.0)
        out = np.where(cstar > 0, 2.0 * L * np.exp(0.5 - 1.0 / safe), 0.0)
    return out


def radius_window(d: float, N: int = 2) -> tuple[float, float] | None:
    r"""The interval of :math:`L` in which rotation goes unstable first at flagellar
    radius ``d`` (the roots of :math:`d^*(L) = d`, bracketing the maximum of
    :math:`d^*`), or ``None`` if ``d`` exceeds that maximum.

    Parameters
    ----------
    d : float
        Filament radius :math:`d > 0` in units of the body radius (a real scalar).
    N : int, optional
        Number of flagella, :math:`N \ge 2` (default 2).

    Returns
    -------
    tuple of (float, float) or None
        The two lengths :math:`L` (body radii, both above 1/2) between which
        :math:`d < d^*(L)` (:func:`unity_contour_radius`), found by Brent's method to
        round-off; ``None`` when ``d`` is at least the maximum of :math:`d^*` (no window:
        translation always goes first).

    Raises
    ------
    ParameterError
        If ``d`` is not a positive real scalar or ``N`` not an integer :math:`\ge 2`.
    """
    from scipy.optimize import brentq, minimize_scalar  # on first use: see nflag.model.rft.helix

    d = require_positive_scalar("d", d)
    N = require_integer("N", N, 2)

    def log_ratio(x: float) -> float:
        # ln(d*(x)/d) = ln(2x/d) + 1/2 - 1/c*(x), finite for every x > 1/2.
        return math.log(2.0 * x / d) + 0.5 - 1.0 / float(unity_contour(x, N))

    # d*(L) rises from 0 at L = 1/2 to one maximum and then decays like L exp(-2L^2/3):
    # a bounded scalar search for the maximum, then Brent's method on each side.
    peak = minimize_scalar(lambda x: -log_ratio(x), bounds=(0.5 + 1e-9, 10.0),
                           method="bounded", options={"xatol": 1e-12})
    L_peak = float(peak.x)
    if log_ratio(L_peak) <= 0:
        return None

    def root(lo: float, hi: float) -> float:
        # Brent's method to round-off (log_ratio changes sign once on [lo, hi]).
        return brentq(log_ratio, lo, hi, xtol=1e-300, rtol=4 * np.finfo(float).eps, maxiter=500)

    hi_L = 2.0 * L_peak
    while log_ratio(hi_L) > 0:
        hi_L *= 2.0
    left, right = root(0.5 + 1e-9, L_peak), root(L_peak, hi_L)
    return float(left), float(right)


def rotation_bound(c: float) -> float:
    r""":math:`2c_2^*(L^*)/c`: rotation can go unstable first, for some L, iff N is below it.

    Parameters
    ----------
    c : float
        Normal drag prefactor :math:`c > 0` (:math:`C_n = -4\pi c`, nondimensional),
        fixed as :math:`L` varies (Fig. 4a).

    Returns
    -------
    float
        The bound :math:`2c_2^*(L^*)/c`, with :math:`c_2^*(L^*)` the peak of the
        :math:`N = 2` contour (:data:`UNITY_CONTOUR_PEAK`); :func:`window_closing_N`
        turns it into a number of flagella.

    Raises
    ------
    ParameterError
        If ``c`` is not positive.
    """
    return 2.0 * UNITY_CONTOUR_PEAK["c"] / require_positive_scalar("c", c)


def rotation_bound_fixed_radius(d: float) -> tuple[float, float]:
    r""":math:`\sup_L 2c_2^*(L)/c(L)` at a fixed filament radius, and the L where it is reached.

    Rotation goes unstable first for some flagellar length iff N is below the bound.
    The supremum is a single smooth maximum (c* vanishes at L = 1/2 and decays as
    :math:`L^{-2}`, while :math:`1/c` grows only logarithmically); it is found by a
    bounded scalar search in :math:`\ln L`.

    Parameters
    ----------
    d : float
        Filament radius :math:`d > 0` in units of the body radius, fixed as :math:`L`
        varies (Fig. 4b); :math:`c(L) = [\ln(2L/d) + 1/2]^{-1}`
        (:func:`slender_rod_prefactor`).

    Returns
    -------
    bound : float
        :math:`\sup_L 2c_2^*(L)/c(L)`; :func:`window_closing_N` turns it into a number
        of flagella.
    L : float
        The length at which it is reached, in body radii (searched in
        :math:`1/2 < L < 50`).

    Raises
    ------
    ParameterError
        If ``d`` is not positive, or (possible only for
        :math:`d \ge e^{1/2} \approx 1.65`, a filament thicker than the body) the search
        meets a length at which the rod is not slender (:func:`slender_rod_prefactor`).
    """
    from scipy.optimize import minimize_scalar  # on first use: see nflag.model.rft.helix

    d = require_positive_scalar("d", d)

    def minus_bound(logL: float) -> float:
        L = math.exp(logL)
        return -float(2.0 * unity_contour(L, 2) / slender_rod_prefactor(L, d))

    res = minimize_scalar(minus_bound, bounds=(math.log(0.5), math.log(50.0)), method="bounded",
                          options={"xatol": 1e-12})
    return -float(res.fun), math.exp(float(res.x))


def window_closing_N(bound: float) -> int:
    r"""The smallest N >= 2 for which translation always goes unstable first.

    ``bound`` is :func:`rotation_bound` or the first value of
    :func:`rotation_bound_fixed_radius`; :math:`r > 1` somewhere iff ``N < bound``.

    Parameters
    ----------
    bound : float
        The bound on the number of flagella, :math:`> 0`.

    Returns
    -------
    int
        ``max(2, ceil(bound))``: the smallest :math:`N \ge 2` with
        :math:`N \ge` ``bound``.

    Raises
    ------
    ParameterError
        If ``bound`` is not positive.
    """
    return max(2, math.ceil(require_positive_scalar("bound", bound)))
