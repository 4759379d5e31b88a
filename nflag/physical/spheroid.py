r"""Stokes resistance of a spheroidal cell body in closed form (the Discussion's extension).

The Discussion notes that the model extends to a spheroidal body when the flagella are
arranged in its *equatorial plane*; only the body's drag changes.  This module gives
the four resistance coefficients of a spheroid with semi-axis :math:`a_\parallel` along
its symmetry axis and equatorial radius :math:`a_\perp`, and the per-axis
:class:`~nflag.constants.BodyDrag` of the model with the symmetry axis along the lab
:math:`e_z`: the normal of the flagellar plane, so that ``C_D = (C_\perp, C_\perp,
C_\parallel)``.

Closed forms
------------
With :math:`a` the *major* semi-axis (:math:`a_\parallel` for a prolate spheroid,
:math:`a_\perp` for an oblate one), the eccentricity
:math:`e = \sqrt{1 - (\text{minor}/\text{major})^2}`, the force and torque on the body
moving with velocity :math:`U` and angular velocity :math:`\Omega` are

.. math:: F = -6\pi\mu a\,X^A U_\parallel - 6\pi\mu a\,Y^A U_\perp,\qquad
          T = -8\pi\mu a^3\,X^C \Omega_\parallel - 8\pi\mu a^3\,Y^C \Omega_\perp

(Chwang & Wu 1975; Kim & Karrila 1991, Table 3.4).  Prolate, with
:math:`L = \ln[(1+e)/(1-e)]`:

.. math::

    X^A = \tfrac83 e^3 [-2e + (1+e^2)L]^{-1},\quad
    Y^A = \tfrac{16}3 e^3 [2e + (3e^2-1)L]^{-1},

    X^C = \tfrac43 e^3(1-e^2) [2e - (1-e^2)L]^{-1},\quad
    Y^C = \tfrac43 e^3(2-e^2) [-2e + (1+e^2)L]^{-1}.

Oblate, with :math:`S = \arcsin e` and :math:`q = e\sqrt{1-e^2}`:

.. math::

    X^A = \tfrac43 e^3 [(2e^2-1)S + q]^{-1},\quad
    Y^A = \tfrac83 e^3 [(2e^2+1)S - q]^{-1},

    X^C = \tfrac23 e^3 [S - q]^{-1},\quad
    Y^C = \tfrac23 e^3(2-e^2) [q - (1-2e^2)S]^{-1}.

Every factor tends to 1 as :math:`e \to 0` (the Stokes sphere).  The closed forms lose
digits there (numerator and denominator are both :math:`O(e^3)`), so below
:data:`SERIES_BELOW` the Taylor series to :math:`O(e^8)` is used instead (relative
error below :math:`10^{-10}`).  Limits checked by the tests: the sphere; the flat disk
(oblate, :math:`e \to 1`: :math:`16\mu a`, :math:`\tfrac{32}3\mu a`, and
:math:`\tfrac{32}3\mu a^3` for both rotations); the slender prolate body
(:math:`F_\parallel \to 4\pi\mu a/[\ln(2a/b) - \tfrac12]`,
:math:`F_\perp \to 8\pi\mu a/[\ln(2a/b) + \tfrac12]`).

Rod-shaped cells
----------------
:meth:`Spheroid.from_rod` takes a rod-shaped cell of measured length :math:`\ell` and
width :math:`w` to the prolate spheroid with the same length and width,
:math:`a_\parallel = \ell/2`, :math:`a_\perp = w/2`.  When a single sphere has to stand
for the body (the paper's model), :func:`equivalent_sphere_radius` gives the radius of
the sphere with the same orientation-averaged translational mobility (the Stokes, or
hydrodynamic, radius),
:math:`1/(6\pi\mu R) = \tfrac13\,(1/|C_\parallel| + 2/|C_\perp|)`, or, with
``rule="volume"``, the sphere of the same volume.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Literal

import numpy as np

from nflag.constants import BodyDrag
from nflag.validation import ParameterError, require_positive

__all__ = [
    "SERIES_BELOW",
    "Spheroid",
    "SpheroidDrag",
    "body_drag",
    "equivalent_sphere_radius",
    "resistance",
    "shape_factors",
]

#: Eccentricity below which the Taylor series replaces the closed forms.
SERIES_BELOW = 0.1

# Taylor coefficients in e^2 (orders e^0 .. e^8) of X^A, Y^A, X^C, Y^C (sympy).
_PROLATE_SERIES = {
    "X_A": (1.0, -2 / 5, -17 / 175, -128 / 2625, -31168 / 1010625),
    "Y_A": (1.0, -3 / 10, -57 / 700, -907 / 21000, -152421 / 5390000),
    "X_C": (1.0, -6 / 5, 27 / 175, 64 / 2625, 2944 / 336875),
    "Y_C": (1.0, -9 / 10, 18 / 175, -1 / 5250, -2176 / 336875),
}
_OBLATE_SERIES = {
    "X_A": (1.0, -1 / 10, -31 / 1400, -397 / 42000, -665029 / 129360000),
    "Y_A": (1.0, -1 / 5, -79 / 1400, -76 / 2625, -2366429 / 129360000),
    "X_C": (1.0, -3 / 10, -99 / 1400, -1459 / 42000, -928703 / 43120000),
    "Y_C": (1.0, -3 / 5, 39 / 1400, 17 / 10500, -17883 / 43120000),
}


@dataclass(frozen=True)
class Spheroid:
    """A spheroid: semi-axis ``axial`` along its symmetry axis, equatorial radius ``equatorial``.

    ``axial > equatorial``: prolate (cigar, e.g. *E. coli*); ``axial < equatorial``:
    oblate (disk); equal: a sphere.  Any length unit.
    """

    axial: float
    equatorial: float

    def __post_init__(self) -> None:
        for name in ("axial", "equatorial"):
            value = getattr(self, name)
            if isinstance(value, bool):
                raise ParameterError(f"{name} must be a real number, got {value!r}")
            require_positive(name, value)
            object.__setattr__(self, name, float(value))

    @classmethod
    def from_rod(cls, length: float, width: float) -> Spheroid:
        r"""The prolate spheroid with the length and width of a rod-shaped cell.

        Parameters
        ----------
        length : float
            Cell length (> 0), any length unit (SI metres in :mod:`nflag.physical.species`).
        width : float
            Cell width, :math:`0 < \text{width} \le \text{length}`, same unit.

        Returns
        -------
        Spheroid
            ``axial = length/2``, ``equatorial = width/2``.

        Raises
        ------
        ParameterError
            If a size is not positive or ``width > length``.
        """
        require_positive("length", length)
        require_positive("width", width)
        if width > length:
            raise ParameterError(
                f"a rod-shaped cell is longer than wide: got length={length!r}, width={width!r}"
            )
        return cls(axial=0.5 * length, equatorial=0.5 * width)

    @property
    def kind(self) -> Literal["prolate", "oblate", "sphere"]:
        if self.axial > self.equatorial:
            return "prolate"
        if self.axial < self.equatorial:
            return "oblate"
        return "sphere"

    @property
    def major(self) -> float:
        """The major semi-axis :math:`a` (the normalising length of the factors)."""
        return max(self.axial, self.equatorial)

    @property
    def eccentricity(self) -> float:
        r""":math:`e = \sqrt{1 - (\text{minor}/\text{major})^2}`."""
        ratio = min(self.axial, self.equatorial) / self.major
        return math.sqrt((1.0 - ratio) * (1.0 + ratio))

    @property
    def volume(self) -> float:
        r""":math:`\tfrac43\pi a_\parallel a_\perp^2`."""
        return 4.0 / 3.0 * math.pi * self.axial * self.equatorial**2


@dataclass(frozen=True)
class SpheroidDrag:
    """The four resistance coefficients of a spheroid (negative, paper's sign convention).

    ``translation_axial`` multiplies the velocity along the symmetry axis (force
    :math:`C U`), ``translation_transverse`` a velocity across it; ``rotation_axial``
    and ``rotation_transverse`` the angular velocity about and across the axis.
    """

    translation_axial: float
    translation_transverse: float
    rotation_axial: float
    rotation_transverse: float


def _series(coefficients: tuple[float, ...], e: float) -> float:
    e2 = e * e
    return float(sum(c * e2**k for k, c in enumerate(coefficients)))


def shape_factors(spheroid: Spheroid) -> dict[str, float]:
    r"""The dimensionless factors ``X_A, Y_A, X_C, Y_C`` (module docstring).

    They multiply the drag of the sphere whose radius is the *major* semi-axis.  The
    closed forms are evaluated through the axis ratio :math:`r` = minor/major
    (:math:`1 - e^2 = r^2`, :math:`L = 2\ln[(1+e)/r]`,
    :math:`\arcsin e = \operatorname{atan2}(e, r)`), so that they stay accurate for
    very slender or very flat bodies; below eccentricity :data:`SERIES_BELOW` a series
    in :math:`e^2` is used instead.

    Parameters
    ----------
    spheroid : Spheroid
        The body (semi-axes in any length unit).

    Returns
    -------
    dict of str to float
        ``X_A`` (translation along the symmetry axis), ``Y_A`` (across it), ``X_C``
        (rotation about it) and ``Y_C`` (across it); all 1 for a sphere.
    """
    r = min(spheroid.axial, spheroid.equatorial) / spheroid.major
    e = spheroid.eccentricity
    prolate = spheroid.kind == "prolate"
    if e < SERIES_BELOW:
        table = _PROLATE_SERIES if prolate else _OBLATE_SERIES
        return {k: _series(v, e) for k, v in table.items()}
    r2, e2 = r * r, e * e
    if prolate:
        L = 2.0 * math.log((1.0 + e) / r)
        return {
            "X_A": 8.0 / 3.0 * e**3 / (-2.0 * e + (1.0 + e2) * L),
            "Y_A": 16.0 / 3.0 * e**3 / (2.0 * e + (3.0 * e2 - 1.0) * L),
            "X_C": 4.0 / 3.0 * e**3 * r2 / (2.0 * e - r2 * L),
            "Y_C": 4.0 / 3.0 * e**3 * (2.0 - e2) / (-2.0 * e + (1.0 + e2) * L),
        }
    S = math.atan2(e, r)
    q = e * r
    return {
        "X_A": 4.0 / 3.0 * e**3 / ((2.0 * e2 - 1.0) * S + q),
        "Y_A": 8.0 / 3.0 * e**3 / ((2.0 * e2 + 1.0) * S - q),
        "X_C": 2.0 / 3.0 * e**3 / (S - q),
        "Y_C": 2.0 / 3.0 * e**3 * (2.0 - e2) / (q - (1.0 - 2.0 * e2) * S),
    }


def resistance(spheroid: Spheroid, viscosity: float = 1.0) -> SpheroidDrag:
    r"""Translational and rotational resistance of ``spheroid`` in a fluid of ``viscosity``.

    :math:`-6\pi\mu a\,(X^A, Y^A)` and :math:`-8\pi\mu a^3\,(X^C, Y^C)` with :math:`a`
    the major semi-axis (:func:`shape_factors`).  Signs follow the paper: the force on
    the body is :math:`C_D U` with :math:`C_D < 0`.

    Parameters
    ----------
    spheroid : Spheroid
        The body (semi-axes in any length unit).
    viscosity : float, optional
        Dynamic viscosity :math:`\mu > 0` (default 1: engine units).

    Returns
    -------
    SpheroidDrag
        The four coefficients in the units of the inputs (SI in, SI out: N s/m and
        N m s; or :math:`\mu = 1` and lengths in cell radii for the engine).
    """
    require_positive("viscosity", viscosity)
    f = shape_factors(spheroid)
    a, mu = spheroid.major, float(viscosity)
    CD, CR = -6.0 * math.pi * mu * a, -8.0 * math.pi * mu * a**3
    return SpheroidDrag(
        translation_axial=CD * f["X_A"],
        translation_transverse=CD * f["Y_A"],
        rotation_axial=CR * f["X_C"],
        rotation_transverse=CR * f["Y_C"],
    )


def body_drag(spheroid: Spheroid, length_unit: float, viscosity: float = 1.0) -> BodyDrag:
    r"""The model's per-axis body drag, symmetry axis along :math:`e_z`, in engine units.

    The flagella lie in the equatorial plane (the lab x-y plane of Section 2C), so the
    body's symmetry axis is the normal :math:`e_z` of that plane.

    Parameters
    ----------
    spheroid : Spheroid
        The body (semi-axes in any length unit).
    length_unit : float
        The engine's unit of length :math:`\ell > 0`, in the unit of the semi-axes; for
        flagella attached at the equator choose ``spheroid.equatorial``, the distance of
        their bases from the centre, which the closed forms of
        :mod:`nflag.polygon.closed_form` take to be one.
    viscosity : float, optional
        Dynamic viscosity :math:`\mu > 0` in the unit system of the semi-axes
        (default 1).

    Returns
    -------
    BodyDrag
        ``C_D = (C_perp, C_perp, C_par) / (mu l)`` and
        ``C_R = (C_R,perp, C_R,perp, C_R,par) / (mu l^3)`` (nondimensional, negative).
    """
    require_positive("length_unit", length_unit)
    d = resistance(spheroid, viscosity)
    mu, l = float(viscosity), float(length_unit)
    C_D = np.array([d.translation_transverse, d.translation_transverse, d.translation_axial])
    C_R = np.array([d.rotation_transverse, d.rotation_transverse, d.rotation_axial])
    return BodyDrag(C_D=tuple(C_D / (mu * l)), C_R=tuple(C_R / (mu * l**3)))


def equivalent_sphere_radius(
    spheroid: Spheroid, rule: Literal["mobility", "volume"] = "mobility"
) -> float:
    r"""Radius of the sphere that stands for ``spheroid`` (module docstring, "Rod-shaped cells").

    Parameters
    ----------
    spheroid : Spheroid
        The body (semi-axes in any length unit).
    rule : {"mobility", "volume"}, optional
        ``"mobility"`` (default): same orientation-averaged translational mobility,
        :math:`1/R = \tfrac13\,[1/(aX^A) + 2/(aY^A)]`; ``"volume"``: same volume,
        :math:`R = (a_\parallel a_\perp^2)^{1/3}`.

    Returns
    -------
    float
        :math:`R`, in the unit of the semi-axes.

    Raises
    ------
    ParameterError
        If ``rule`` is unknown.
    """
    if rule == "volume":
        return (spheroid.axial * spheroid.equatorial**2) ** (1.0 / 3.0)
    if rule != "mobility":
        raise ParameterError(f"rule must be 'mobility' or 'volume', got {rule!r}")
    f = shape_factors(spheroid)
    a = spheroid.major
    return 3.0 * a / (1.0 / f["X_A"] + 2.0 / f["Y_A"])
