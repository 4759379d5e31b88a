r"""Resistance of a sphere near a plane no-slip wall, and the cell body it makes.

A sphere of radius :math:`R` whose centre is at distance :math:`h` from a plane wall.
Every function here takes the **gap** :math:`\epsilon = \delta/R = h/R - 1` (the
clearance between sphere and wall in units of the radius), because the near-wall
asymptotics are series in it; :math:`x = R/h = 1/(1+\epsilon)` is the far-field
variable.  Each function returns a factor that multiplies the bulk Stokes value and
tends to 1 as :math:`\epsilon \to \infty`:

=========================  ==============================  =========================
motion                     resistance                       factor
=========================  ==============================  =========================
translation normal         :math:`F = -6\pi\mu R\,f_\perp U`       :func:`normal_translation`
translation parallel       :math:`F = -6\pi\mu R\,f_\parallel U`   :func:`parallel_translation`
rotation, axis parallel    :math:`T = -8\pi\mu R^3 g_\parallel\Omega`  :func:`parallel_rotation`
rotation, axis normal      :math:`T = -8\pi\mu R^3 g_\perp\Omega`      :func:`normal_rotation`
coupling (parallel)        :math:`T_y = 8\pi\mu R^2\,c\,U_x`         :func:`rotation_coupling`
=========================  ==============================  =========================

Sources and models
------------------
``"exact"``
    *Normal translation*: Brenner's (1961) bispherical-coordinate series, eq. (2.19)
    of that paper (as transcribed in the RigidMultiblobsWall code, file
    ``mobilities/selfMobilityBrenner.py``), with :math:`\cosh\alpha = h/R`,

    .. math:: f_\perp = \tfrac43\sinh\alpha\sum_{n\ge1}\frac{n(n+1)}{(2n-1)(2n+3)}
              \left[\frac{2\sinh(2n+1)\alpha + (2n+1)\sinh2\alpha}
              {4\sinh^2(n+\tfrac12)\alpha - (2n+1)^2\sinh^2\alpha} - 1\right].

    *Normal rotation*: Jeffery's (1915) series
    :math:`g_\perp = \sinh^3\alpha\sum_{n\ge1}\operatorname{csch}^3 n\alpha`
    (**from memory, not found in a searchable source**); checked here against its
    two limits: :math:`\zeta(3)` at contact and the far field below.
``"lubrication"`` (near-wall asymptotics, :math:`\epsilon \to 0`)
    *Normal*: :math:`f_\perp \simeq 1/\epsilon + \tfrac15\ln(1/\epsilon)` (Cox &
    Brenner 1967; the leading term is the Reynolds squeeze film.  The
    :math:`\tfrac15\ln` term is **from memory**; the test checks it against the exact
    series).  *Parallel*: Goldman, Cox & Brenner (1967), their eqs. (2.65) and (3.13)
    (as transcribed in ``mobilities/selfMobilityGoldman.py`` of RigidMultiblobsWall, and
    the translation one also in a public optical-tweezers script):

    .. math:: f_\parallel \simeq @parallel_translation@,\quad
              g_\parallel \simeq @parallel_rotation@,\quad
              c \simeq @rotation_coupling@;

    the force on a rotating sphere, :math:`6\pi\mu R^2\,(-\tfrac{2}{15}\ln\epsilon -
    0.2526)\,\Omega`, is :math:`\tfrac43 c` (reciprocity), the form used here.
    *Normal rotation*: its contact value :math:`\zeta(3)` (finite).
``"reflections"`` (far field, method of reflections, :math:`x = R/h \to 0`)
    *Parallel translation*: Faxén's series,
    :math:`f_\parallel = [1 - \tfrac9{16}x + \tfrac18x^3 - \tfrac{45}{256}x^4 -
    \tfrac1{16}x^5]^{-1}` (Faucheux & Libchaber 1994, as quoted in
    ``mobilities/selfMobilityFauxcheux.py`` of RigidMultiblobsWall).  *Normal
    translation*: :math:`f_\perp = [1 - \tfrac98x + \tfrac12x^3]^{-1}` (Lorentz's
    reflection, quoted beside the Faxén form in a public optical-tweezers script).
    *Rotations and coupling*: the far-field mobilities of Swan & Brady (2007) (as coded
    in ``mobilities/selfMobilitySwanBrady.py``): rotational mobility
    :math:`\tfrac34[1 - \tfrac5{16}x^3]` parallel and :math:`\tfrac34[1 - \tfrac18x^3]`
    normal (units :math:`1/6\pi\mu R^3`), coupling mobility :math:`\tfrac3{32}x^4`
    (units :math:`1/6\pi\mu R^2`), whence :math:`g_\parallel = [1-\tfrac5{16}x^3]^{-1}`,
    :math:`g_\perp = [1-\tfrac18x^3]^{-1}` and, to leading order,
    :math:`c = \tfrac3{32}x^4`.
``"matched"`` (parallel motions only)
    The lubrication form below the gap :func:`matching_gap` at which it equals the
    far-field form, the far-field form above: continuous, and within the accuracy of
    the two asymptotics there.  O'Neill's (1964) exact bispherical values for parallel
    translation (and the tables of Goldman, Cox & Brenner 1967 and Chaoui & Feuillebois
    2003) were **not found** in a searchable source, so the parallel factors are not
    checked against exact values here; their accuracy near the matching gap (a few per
    cent, judged from how the two asymptotics meet) is the weakest link.

The sign of :math:`c`: a sphere translating parallel to the wall without rotating
feels a torque turning it as if it rolled on the wall (the drag on its side nearest
the wall is the largest); :math:`c > 0` near the wall and in the far field.

For the cell body (:func:`wall_body`) the wall normal is the cell's symmetry axis
:math:`e_z` (the flagellar plane parallel to the wall) and the wall lies on the
:math:`-z` side; a rotation by :math:`\pi` about :math:`e_x` maps the regular polygon
onto itself and the wall to the other side, so the side does not matter.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from fractions import Fraction
from functools import cache
from typing import Any, Literal

import numpy as np

from nflag._docs import shared_parameters
from nflag.constants import BodyDrag
from nflag.validation import ParameterError, require_positive

__all__ = [
    "COEFFICIENTS",
    "MIN_GAP",
    "critical_rates",
    "gap_from_height",
    "matching_gap",
    "normal_rotation",
    "normal_translation",
    "overtaking_gap",
    "parallel_rotation",
    "parallel_translation",
    "rotation_coupling",
    "wall_body",
]

#: The near-wall constants of Goldman, Cox & Brenner (1967): (slope of -ln eps, constant).
COEFFICIENTS = {
    "parallel_translation": (8.0 / 15.0, 0.9588),   # their eq. (2.65), F*^t
    "parallel_rotation": (2.0 / 5.0, 0.3817),       # their eq. (3.13), T*^r
    "rotation_coupling": (1.0 / 10.0, -0.1895),     # their eq. (2.65), T*^t
}

#: Relative size of the last series term kept (the series are summed until their
#: terms, which decay geometrically, fall below this fraction of the sum).
_SERIES_TOL = 1e-15


Model = Literal["exact", "lubrication", "reflections", "matched"]


#: Smallest gap accepted: the exact series need ~1/sqrt(gap) terms, and a gap of
#: 1e-10 radii is far below any continuum description of the film anyway.
MIN_GAP = 1e-10


def _gap(gap: Any) -> np.ndarray:
    e = np.asarray(require_positive("gap", gap), dtype=float)
    if np.any(e < MIN_GAP):
        raise ParameterError(f"gap must be >= {MIN_GAP:g} (allowed range [{MIN_GAP:g}, inf)), "
                             f"got {gap!r}")
    return e


def gap_from_height(h_over_R: Any) -> np.ndarray:
    r"""The gap :math:`\epsilon = h/R - 1` from the centre height :math:`h/R > 1`.

    Parameters
    ----------
    h_over_R : float or array_like
        Height of the sphere's centre above the wall in radii, :math:`> 1`.

    Returns
    -------
    numpy.ndarray
        :math:`\epsilon = h/R - 1 > 0`.

    Raises
    ------
    ParameterError
        If an entry is not a finite number above 1 (the sphere would touch or cross
        the wall).
    """
    h = np.asarray(require_positive("h_over_R", h_over_R), dtype=float)
    if np.any(h <= 1.0):
        raise ParameterError(f"h_over_R must be > 1 (allowed range (1, inf)), got {h_over_R!r}")
    return h - 1.0


def _sinh_minus(y: np.ndarray) -> np.ndarray:
    r""":math:`\sinh y - y` without cancellation (Taylor series for small ``y``)."""
    y = np.asarray(y, dtype=float)
    small = np.abs(y) < 0.5
    ys = np.where(small, y, 0.0)
    y2 = ys * ys
    # sum_{k>=1} y^(2k+1)/(2k+1)!, to y^15: the next term is < 1e-17 of the first.
    series = ys * y2 / 6.0 * (1 + y2 / 20 * (1 + y2 / 42 * (1 + y2 / 72 * (
        1 + y2 / 110 * (1 + y2 / 156 * (1 + y2 / 210))))))
    with np.errstate(over="ignore"):
        direct = np.sinh(np.where(small, 1.0, y)) - np.where(small, 1.0, y)
    return np.where(small, series, direct)


def _terms(alpha: float, decay: float) -> np.ndarray:
    """Indices n = 1..n_max of a series whose terms decay like exp(-decay*n*alpha)."""
    # exp(-decay n alpha) < tol needs n > ln(1/tol)/(decay alpha); margin for the
    # algebraic prefactors (checked against the last term afterwards).
    n_max = math.ceil((-math.log(_SERIES_TOL) + 12.0) / (decay * alpha)) + 8
    return np.arange(1, n_max + 1, dtype=float)


def _check_converged(terms: np.ndarray, total: float, what: str) -> None:
    if not abs(terms[-1]) <= 10 * _SERIES_TOL * abs(total):
        raise ParameterError(f"{what}: the series did not converge (last term {terms[-1]:.3g} "
                             f"of a sum {total:.3g})")


def _brenner(alpha: float) -> float:
    n = _terms(alpha, 2.0)
    m = 2 * n + 1
    x = m * alpha
    sa = math.sinh(alpha)
    # 4 sinh^2(x/2) - m^2 sinh^2(alpha), factored; its first factor
    # 2 sinh(x/2) - m sinh(alpha) = 2(sinh(x/2) - x/2) - m(sinh(alpha) - alpha) cancels
    # catastrophically near contact unless written this way.
    with np.errstate(over="ignore"):
        plus = 2 * np.sinh(x / 2) + m * sa
    denominator = (2 * _sinh_minus(x / 2) - m * _sinh_minus(np.array(alpha))) * plus
    # 2 sinh x + m sinh 2a - [4 sinh^2(x/2) - m^2 sinh^2 a], with 2 sinh x - 4 sinh^2(x/2)
    # = 2 - 2 exp(-x) exactly (no cancellation of two exponentials at large x).
    numerator = 2 - 2 * np.exp(-x) + m * math.sinh(2 * alpha) + (m * sa) ** 2
    with np.errstate(over="ignore"):
        terms = n * (n + 1) / ((2 * n - 1) * (2 * n + 3)) * numerator / denominator
    total = float(terms.sum())
    _check_converged(terms, total, "Brenner's series")
    return 4.0 / 3.0 * sa * total


def _jeffery(alpha: float) -> float:
    n = _terms(alpha, 3.0)
    with np.errstate(over="ignore"):
        terms = (math.sinh(alpha) / np.sinh(n * alpha)) ** 3
    total = float(terms.sum())
    _check_converged(terms, total, "Jeffery's series")
    return total


def _per_gap(fun, gap: np.ndarray) -> np.ndarray:
    # cosh(alpha) = 1 + eps: written through sinh(alpha) = sqrt(eps (2 + eps)), since
    # arccosh(1 + eps) loses the digits of eps that 1 + eps rounds away (1e-8 at 1e-8).
    alpha = np.arcsinh(np.sqrt(gap * (2.0 + gap)))
    return np.vectorize(fun, otypes=[float])(alpha)


def _model(model: str, allowed: tuple[str, ...]) -> str:
    if model not in allowed:
        raise ParameterError(f"model must be one of {allowed}, got {model!r}")
    return model


@shared_parameters("gap")
def normal_translation(gap: Any, model: Model = "exact") -> np.ndarray:
    r"""The factor :math:`f_\perp` of the drag on a sphere moving towards the wall.

    Parameters
    ----------
    model : {"exact", "lubrication", "reflections"}
        Brenner's series (default), the near-wall form :math:`1/\epsilon +
        \tfrac15\ln(1/\epsilon)`, or the far-field reflection
        :math:`[1 - \tfrac98x + \tfrac12x^3]^{-1}` (module docstring).

    Returns
    -------
    numpy.ndarray
        :math:`f_\perp \ge 1`, diverging as :math:`1/\epsilon` at contact.
    """
    e = _gap(gap)
    model = _model(model, ("exact", "lubrication", "reflections"))
    if model == "exact":
        return _per_gap(_brenner, e)
    if model == "lubrication":
        return 1.0 / e + 0.2 * np.log(1.0 / e)
    x = 1.0 / (1.0 + e)
    return 1.0 / (1.0 - 9.0 / 8.0 * x + 0.5 * x**3)


@shared_parameters("gap")
def normal_rotation(gap: Any, model: Model = "exact") -> np.ndarray:
    r"""The factor :math:`g_\perp` of the torque on a sphere spinning about the wall normal.

    Parameters
    ----------
    model : {"exact", "lubrication", "reflections"}
        Jeffery's series (default), its contact value :math:`\zeta(3)`, or the far
        field :math:`[1 - \tfrac18x^3]^{-1}` (module docstring).

    Returns
    -------
    numpy.ndarray
        :math:`1 \le g_\perp < \zeta(3)`: finite at contact.
    """
    e = _gap(gap)
    model = _model(model, ("exact", "lubrication", "reflections"))
    if model == "exact":
        return _per_gap(_jeffery, e)
    if model == "lubrication":
        return np.full_like(e, _zeta3())
    x = 1.0 / (1.0 + e)
    return 1.0 / (1.0 - x**3 / 8.0)


@cache
def _zeta3() -> float:
    n = np.arange(1, 200001, dtype=float)
    # Tail beyond n: 1/(2 n^2) to leading order (Euler-Maclaurin).
    return float(np.sum(1.0 / n[::-1] ** 3) + 1.0 / (2 * 200000.5**2))


def _lubrication(name: str, e: np.ndarray) -> np.ndarray:
    slope, const = COEFFICIENTS[name]
    return -slope * np.log(e) + const


def _reflections(name: str, e: np.ndarray) -> np.ndarray:
    x = 1.0 / (1.0 + e)
    if name == "parallel_translation":
        return 1.0 / (1.0 - 9 / 16 * x + x**3 / 8 - 45 / 256 * x**4 - x**5 / 16)
    if name == "parallel_rotation":
        return 1.0 / (1.0 - 5 / 16 * x**3)
    return 3.0 / 32.0 * x**4


@cache
def matching_gap(name: str) -> float:
    r"""The gap at which the near-wall and far-field forms of a parallel factor are equal.

    Parameters
    ----------
    name : {"parallel_translation", "parallel_rotation", "rotation_coupling"}
        The factor.

    Returns
    -------
    float
        The matching gap :math:`\epsilon_m` (between 0.01 and 0.5), where the
        ``"matched"`` model switches from lubrication to reflections.
    """
    if name not in COEFFICIENTS:
        raise ParameterError(f"name must be one of {tuple(COEFFICIENTS)}, got {name!r}")
    from scipy.optimize import brentq

    def diff(log_e: float) -> float:
        e = np.array(math.exp(log_e))
        return float(_lubrication(name, e) - _reflections(name, e))

    return math.exp(brentq(diff, math.log(0.01), math.log(0.5), xtol=1e-14))


def _parallel(name: str, gap: Any, model: str) -> np.ndarray:
    e = _gap(gap)
    model = _model(model, ("lubrication", "reflections", "matched"))
    if model == "lubrication":
        return _lubrication(name, e)
    if model == "reflections":
        return _reflections(name, e)
    return np.where(e < matching_gap(name), _lubrication(name, e), _reflections(name, e))


def _lubrication_tex(name: str) -> str:
    """The near-wall form of a parallel factor in TeX, written from :data:`COEFFICIENTS`."""
    slope, const = COEFFICIENTS[name]
    q = Fraction(slope).limit_denominator(100)
    sign = "-" if const < 0 else "+"
    return rf"-\tfrac{{{q.numerator}}}{{{q.denominator}}}\ln\epsilon {sign} {abs(const)}"


if __doc__:  # the module docstring's near-wall forms, from the same table
    for _name in COEFFICIENTS:
        __doc__ = __doc__.replace(f"@{_name}@", _lubrication_tex(_name))


def _parallel_factor(name: str, summary: str, far: str, returns: str,
                     ) -> Callable[..., np.ndarray]:
    """The parallel factor ``name`` as a function of the gap, with its docstring; the
    near-wall constants are read from :data:`COEFFICIENTS` (so that they are typed once)."""
    def factor(gap: Any, model: Model = "matched") -> np.ndarray:
        return _parallel(name, gap, model)

    factor.__name__ = factor.__qualname__ = name
    # Tracebacks and profiles name the factor, not the factory's inner function.
    factor.__code__ = factor.__code__.replace(co_name=name, co_qualname=name)
    factor.__doc__ = f"""{summary}

Parameters
----------
model : {{"matched", "lubrication", "reflections"}}
    ``"lubrication"``: Goldman, Cox & Brenner's near-wall form
    :math:`{_lubrication_tex(name)}`; ``"reflections"``: {far}, the far field in
    :math:`x = R/h = 1/(1 + \\epsilon)`; ``"matched"`` (default): the first for
    :math:`\\epsilon` below :func:`matching_gap`, the second above.

Returns
-------
numpy.ndarray
    {returns}
"""
    return shared_parameters("gap")(factor)


parallel_translation = _parallel_factor(
    "parallel_translation",
    r"The factor :math:`f_\parallel` of the drag on a sphere translating parallel to the "
    "wall.\n\nThe sphere does not rotate.",
    "Faxén's series",
    r":math:`f_\parallel`, diverging logarithmically at contact.")

parallel_rotation = _parallel_factor(
    "parallel_rotation",
    r"The factor :math:`g_\parallel` of the torque on a sphere rotating parallel to the "
    "wall.\n\nThe axis of rotation is parallel to the wall; the sphere does not translate.",
    r":math:`[1 - \tfrac5{16}x^3]^{-1}`",
    r":math:`g_\parallel`, diverging logarithmically at contact.")

rotation_coupling = _parallel_factor(
    "rotation_coupling",
    r"The coupling :math:`c` of translation parallel to the wall and rotation." "\n\n"
    r"The torque :math:`8\pi\mu R^2 c\,U` on a sphere translating parallel to the wall at "
    r"speed :math:`U` (about the in-plane axis normal to :math:`U`, in the rolling sense),"
    "\n"
    r"and by reciprocity the force :math:`8\pi\mu R^2 c\,\Omega` on a sphere rotating in "
    "that sense.",
    r":math:`\tfrac3{32}x^4`",
    r":math:`c` (positive: the rolling sense), zero in the bulk.")


def wall_body(gap: float, *, coupling: bool = True) -> BodyDrag:
    r"""The body drag of the unit sphere (:math:`R = \mu = 1`) at gap ``gap`` from a wall
    normal to the body's :math:`e_z`, on its :math:`-z` side.

    .. math:: C_D = -6\pi(f_\parallel, f_\parallel, f_\perp),\quad
              C_R = -8\pi(g_\parallel, g_\parallel, g_\perp),\quad
              F_x \mathrel{+}= 8\pi c\,\Omega_y,\; F_y \mathrel{-}= 8\pi c\,\Omega_x,

    i.e. ``C_C`` :math:`= 8\pi c\,(e_x e_y^T - e_y e_x^T)` (force from rotation; the
    torque from translation is its transpose), with the ``"exact"`` normal factors and
    the ``"matched"`` parallel ones.

    Parameters
    ----------
    gap : float
        :math:`\epsilon = h/R - 1 > 0`.
    coupling : bool, optional
        Keep the translation-rotation coupling (default); ``False`` gives the diagonal
        tensor only.

    Returns
    -------
    BodyDrag
        Per-axis drag and, with ``coupling``, the coupling ``C_C``.
    """
    e = float(np.asarray(_gap(gap)))
    fp, fn = float(parallel_translation(e)), float(normal_translation(e))
    gp, gn = float(parallel_rotation(e)), float(normal_rotation(e))
    C_C = None
    if coupling:
        c = 8 * math.pi * float(rotation_coupling(e))
        C_C = ((0.0, c, 0.0), (-c, 0.0, 0.0), (0.0, 0.0, 0.0))
    return BodyDrag(C_D=(-6 * math.pi * fp, -6 * math.pi * fp, -6 * math.pi * fn),
                    C_R=(-8 * math.pi * gp, -8 * math.pi * gp, -8 * math.pi * gn), C_C=C_C)


def critical_rates(N: int, flagellum, kappa: float, gaps: Any, *,
                   coupling: bool = True) -> dict[str, np.ndarray]:
    r"""The four critical rates of the regular polygon against the gap to the wall.

    The body of :func:`wall_body` at each gap, the thresholds of
    :func:`nflag.polygon.wall.critical_rates` (normal branches from the z block, the
    in-plane ones from the coupled in-plane system).

    Parameters
    ----------
    N : int
        Number of flagella, :math:`N \ge 3`.
    flagellum : FlagellumConstants
        The seven constants (nondimensional, :math:`R = \mu = 1`).
    kappa : float
        Hook stiffness :math:`\kappa > 0` (nondimensional).
    gaps : array_like
        Gaps :math:`\epsilon = h/R - 1 > 0`.
    coupling : bool, optional
        Keep the translation-rotation coupling of the body (default).

    Returns
    -------
    dict of str to numpy.ndarray
        ``omega0T, omega0T3, omega0R, omega0R3`` (signed rates, the time unit of
        ``kappa``), one entry per gap.
    """
    from nflag.polygon import wall as polygon_wall

    e = np.atleast_1d(_gap(gaps))
    names = ("omega0T", "omega0T3", "omega0R", "omega0R3")
    out = {k: np.empty(e.shape) for k in names}
    for i, g in enumerate(e):
        r = polygon_wall.critical_rates(N, flagellum, kappa, wall_body(g, coupling=coupling))
        for k in names:
            out[k][i] = r[k]
    return out


def overtaking_gap(N: int, flagellum, kappa: float, *, coupling: bool = True,
                   smallest: float = 1e-9, largest: float = 1e3) -> float | None:
    r"""The gap below which the rotation about the wall normal (:math:`\omega_{0R}`) has
    a lower threshold than both translations (:math:`\omega_{0T}, \omega_{0T3}`).

    Parameters
    ----------
    N, flagellum, kappa, coupling
        As for :func:`critical_rates`.
    smallest, largest : float, optional
        The gap range searched.

    Returns
    -------
    float or None
        The gap :math:`\epsilon^*` (to a relative 1e-10 in :math:`\ln\epsilon`), or
        ``None`` if rotation does not overtake translation in the range.
    """
    from scipy.optimize import brentq

    def margin(log_e: float) -> float:
        r = critical_rates(N, flagellum, kappa, [math.exp(log_e)], coupling=coupling)
        return float(min(abs(r["omega0T"][0]), abs(r["omega0T3"][0])) - abs(r["omega0R"][0]))

    lo, hi = math.log(smallest), math.log(largest)
    if margin(lo) <= 0 or margin(hi) > 0:
        return None
    return math.exp(brentq(margin, lo, hi, xtol=1e-12, rtol=1e-12))
