r"""Resistive-force theory for one rigid filament of arbitrary centreline.

A segment of a filament with unit tangent :math:`t` moving with velocity :math:`u`
feels the force (eq. (1) (label eq:m01))

.. math:: dF = \left[C_t\, t t + C_n (1 - t t)\right]\cdot u\, ds,

with negative drag coefficients :math:`C_t, C_n`.  Writing the position along the
filament relative to its base as :math:`\xi(s)` (eq. (3) (label eq:m03)) and
:math:`\tilde A = -[\xi]_\times` (eq. (5) (label eq:m05), so that :math:`\tilde A\cdot\omega =
\omega\times\xi`), the flagellum-frame tensors of eq. (4) (label eq:m04), eq. (7) (label eq:10) and
eq. (9) (label eq:20) are

.. math::

    K_C^{(0)} = \int C\,ds,\qquad
    K_{TF}^{(0)} = \int C\cdot\tilde A\,ds,\qquad
    K_{FF}^{(0)} = \int \tilde A^T\cdot C\cdot\tilde A\,ds .

They are computed here by composite Gauss-Legendre quadrature along the centreline.
A helix is not axisymmetric; following Section 2B the tensors are averaged over the
rotation phase about the flagellum axis (:func:`rotation_average`), which yields the
form of eq. (25) (label eq:90a1) and so the seven constants of
:class:`~nflag.constants.FlagellumConstants`.

Units: lengths in cell radii, viscosity :math:`\mu = 1`.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from nflag._docs import shared_parameters
from nflag.constants import FlagellumConstants
from nflag.model.frames import skew
from nflag.validation import ParameterError, require_integer, require_negative, require_positive

__all__ = [
    "Centreline",
    "DragCoefficients",
    "FlagellumTensors",
    "effective_normal_coefficient",
    "flagellum_constants",
    "flagellum_tensors",
    "helix",
    "helix_angle",
    "normal_drag",
    "rod",
    "rod_constants",
    "rotation_average",
    "slender_prefactor",
]



def slender_prefactor(length: Any, radius: Any) -> np.ndarray:
    r"""The prefactor of the slender-filament drag law, :math:`c = [\ln(2\ell/a) + 1/2]^{-1}`
    (Section 3A), so that :math:`C_n = -4\pi\mu c` (:func:`normal_drag`).

    The one place the law is written: :meth:`DragCoefficients.slender_rod` (:math:`\ell`
    the rod length, the paper's :math:`L`, and :math:`a` its :math:`d`),
    :meth:`DragCoefficients.gray_hancock` (:math:`\ell` the helical pitch) and the
    rod-like flagella of Fig. 4 (:func:`nflag.polygon.rods.slender_rod_prefactor`) use it.

    Parameters
    ----------
    length : float or array_like
        The length :math:`\ell > 0`.
    radius : float or array_like
        Filament radius :math:`a > 0`, in the unit of ``length``.

    Returns
    -------
    numpy.ndarray
        :math:`c`, broadcast over ``length`` and ``radius``.

    Raises
    ------
    ParameterError
        If a length is not positive, or unless :math:`\ln(2\ell/a) + 1/2 > 0`.
    """
    length = np.asarray(require_positive("length", length), dtype=float)
    radius = np.asarray(require_positive("radius", radius), dtype=float)
    denom = np.log(2.0 * length / radius) + 0.5
    if np.any(denom <= 0):
        raise ParameterError("ln(2 length/radius) + 1/2 must be > 0: the filament is not slender")
    return 1.0 / denom


def normal_drag(c: Any) -> Any:
    r"""The normal drag coefficient of the prefactor :math:`c` (Section 3A):
    :math:`C_n = -4\pi c` (per unit length, :math:`\mu = 1`); broadcasts over arrays.

    The one place the relation is written: :meth:`DragCoefficients.from_prefactor` and
    the rod-like flagella of :mod:`nflag.polygon.rods` use it, and
    :attr:`DragCoefficients.c` is its inverse.
    """
    return -4.0 * math.pi * c

@dataclass(frozen=True)
class DragCoefficients:
    r"""The RFT drag coefficients :math:`C_n, C_t` (both < 0, units of :math:`\mu`).

    The paper writes :math:`C_n = -4\pi\mu c` (Section 3A); ``c`` is available as
    :attr:`c` and ``gamma = C_t / C_n`` as :attr:`gamma`.
    """

    C_n: float
    C_t: float
    source: str = "given"

    def __post_init__(self) -> None:
        require_negative("C_n", self.C_n)
        require_negative("C_t", self.C_t)
        object.__setattr__(self, "C_n", float(self.C_n))
        object.__setattr__(self, "C_t", float(self.C_t))

    @property
    def gamma(self) -> float:
        r"""Drag anisotropy :math:`\gamma = C_t / C_n` (eq. (51) (label eq:82a))."""
        return self.C_t / self.C_n

    @property
    def c(self) -> float:
        r"""The paper's prefactor :math:`c = -C_n/(4\pi)` (Section 3A)."""
        return -self.C_n / (4.0 * math.pi)

    @classmethod
    @shared_parameters("returns:drag")
    def from_prefactor(cls, c: float, gamma: float = 0.5) -> DragCoefficients:
        r""":math:`C_n = -4\pi c`, :math:`C_t = \gamma C_n` (Section 3A notation).

        Parameters
        ----------
        c : float
            The prefactor :math:`c > 0`.
        gamma : float, optional
            Anisotropy :math:`\gamma = C_t/C_n > 0` (default 1/2).

        Returns
        -------
        %(returns:drag)s
        """
        require_positive("c", c)
        require_positive("gamma", gamma)
        return cls(C_n=normal_drag(c), C_t=normal_drag(c) * gamma,
                   source=f"prefactor c={c:g}, gamma={gamma:g}")

    @classmethod
    @shared_parameters("sections:log_law")
    def slender_rod(cls, length: float, radius: float) -> DragCoefficients:
        r"""Slender straight rod (Lauga & Powers 2009), the paper's choice for Fig. 4.

        :math:`C_n = -4\pi c` with :math:`c = [\ln(2L/d) + 1/2]^{-1}` (Section 3A,
        ``radius`` is the paper's :math:`d`) and :math:`C_t = -2\pi/[\ln(2L/d) - 1/2]`.

        Parameters
        ----------
        length : float
            Rod length :math:`L > 0`.
        radius : float
            Filament radius :math:`d > 0`, in the unit of ``length``; slenderness needs
            :math:`2L/d > e^{1/2}`.

        %(sections:log_law)s
        """
        return cls._log_law("length", length, radius, "slender rod (Lauga & Powers 2009)")

    @classmethod
    @shared_parameters("sections:log_law")
    def gray_hancock(cls, pitch: float, radius: float) -> DragCoefficients:
        r"""Gray & Hancock (1955): :math:`C_n = -4\pi/[\ln(2\lambda/a)+1/2]`,
        :math:`C_t = -2\pi/[\ln(2\lambda/a)-1/2]`, with :math:`\lambda` the helical
        pitch and :math:`a` the filament radius.

        Parameters
        ----------
        pitch : float
            Helical pitch :math:`\lambda > 0`.
        radius : float
            Filament radius :math:`a > 0`, in the unit of ``pitch``; needs
            :math:`2\lambda/a > e^{1/2}`.

        %(sections:log_law)s
        """
        return cls._log_law("pitch", pitch, radius, "Gray & Hancock (1955)")

    @classmethod
    def _log_law(cls, name: str, scale: float, radius: float, source: str) -> DragCoefficients:
        r""":math:`C_n = -4\pi/[\ln(2\ell/a)+1/2]`, :math:`C_t = -2\pi/[\ln(2\ell/a)-1/2]`.

        The slender-rod and Gray-Hancock coefficients share this form; they differ in
        the length :math:`\ell` (rod length or helical pitch).
        """
        require_positive(name, scale)
        require_positive("radius", radius)
        log = math.log(2.0 * scale / radius)
        if log <= 0.5:
            raise ParameterError(
                f"{source} needs 2*{name}/radius > e^0.5 (a slender filament), got "
                f"{name}={scale!r}, radius={radius!r}"
            )
        return cls(C_n=float(normal_drag(slender_prefactor(scale, radius))),
                   C_t=-2.0 * math.pi / (log - 0.5), source=source)

    @classmethod
    @shared_parameters("returns:drag")
    def lighthill(cls, pitch: float, radius: float, helix_angle: float) -> DragCoefficients:
        r"""Lighthill (1976): :math:`C_n = -4\pi/[\ln(2q/a)+1/2]`,
        :math:`C_t = -2\pi/\ln(2q/a)`, with :math:`q = 0.09\Lambda` and
        :math:`\Lambda = \lambda/\cos\Psi` the wavelength measured along the filament.

        Parameters
        ----------
        pitch : float
            Helical pitch :math:`\lambda > 0`.
        radius : float
            Filament radius :math:`a > 0`, in the unit of ``pitch``.
        helix_angle : float
            Helix angle :math:`\Psi` in radians, :math:`0 \le \Psi < \pi/2`.

        Returns
        -------
        %(returns:drag)s

        Raises
        ------
        ParameterError
            If an argument is out of range or :math:`2q/a \le 1`.
        """
        require_positive("pitch", pitch)
        require_positive("radius", radius)
        if not 0.0 <= helix_angle < math.pi / 2:
            raise ParameterError(
                f"helix_angle must be in [0, pi/2) radians, got {helix_angle!r}"
            )
        q = 0.09 * pitch / math.cos(helix_angle)
        log = math.log(2.0 * q / radius)
        if log <= 0.0:
            raise ParameterError(
                f"lighthill needs 2q/radius > 1 (q = 0.09 * pitch / cos(helix_angle)), got "
                f"pitch={pitch!r}, radius={radius!r}"
            )
        return cls(C_n=-4.0 * math.pi / (log + 0.5), C_t=-2.0 * math.pi / log,
                   source="Lighthill (1976)")

    def tensor(self, tangent: np.ndarray) -> np.ndarray:
        """The local drag tensor :math:`C = C_t tt + C_n(1 - tt)` (eq. (1), label eq:m01), batched.

        Parameters
        ----------
        tangent : array_like, shape (..., 3)
            Unit tangents :math:`t` of the filament.

        Returns
        -------
        numpy.ndarray, shape (..., 3, 3)
            The tensors :math:`C(t)`.
        """
        t = np.asarray(tangent, dtype=float)
        tt = t[..., :, None] * t[..., None, :]
        return self.C_t * tt + self.C_n * (np.eye(3) - tt)


@dataclass(frozen=True)
class Centreline:
    r"""A filament centreline :math:`\xi(p)`, :math:`p \in [0, 1]`, relative to its base.

    ``position(p)`` and ``derivative(p)`` map an array of parameters of shape ``(n,)``
    to arrays of shape ``(n, 3)``; arc length is :math:`ds = |\xi'(p)|\,dp`.
    ``panels`` is the number of Gauss-Legendre panels that resolve one wiggle of the
    shape (e.g. one per helical turn).  The flagellum axis is :math:`e_z`.
    """

    position: Callable[[np.ndarray], np.ndarray]
    derivative: Callable[[np.ndarray], np.ndarray]
    panels: int = 1
    name: str = "centreline"

    def nodes(self, per_panel: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        r"""Quadrature nodes: positions ``(n, 3)``, unit tangents ``(n, 3)``, arc weights ``(n,)``.

        Gauss-Legendre rules of ``per_panel`` nodes on each of the ``panels`` equal panels
        of :math:`p \in [0, 1]`; the weights include the speed :math:`|\xi'(p)|`, so they sum
        to the arc length.

        Parameters
        ----------
        per_panel : int
            Nodes per panel, :math:`\ge 2`.

        Returns
        -------
        positions : numpy.ndarray, shape (n, 3)
            :math:`\xi` at the nodes, ``n = panels * per_panel``.
        tangents : numpy.ndarray, shape (n, 3)
            Unit tangents :math:`\xi'/|\xi'|`.
        weights : numpy.ndarray, shape (n,)
            Arc-length weights :math:`w_k |\xi'(p_k)|`.

        Raises
        ------
        ParameterError
            If the centreline has zero speed at a node.
        """
        per_panel = require_integer("per_panel", per_panel, 2)
        x, w = np.polynomial.legendre.leggauss(per_panel)
        edges = np.linspace(0.0, 1.0, self.panels + 1)
        half = 0.5 * np.diff(edges)
        p = (edges[:-1, None] + half[:, None] * (x[None, :] + 1.0)).ravel()
        wp = (half[:, None] * w[None, :]).ravel()
        d = np.asarray(self.derivative(p), dtype=float)
        speed = np.linalg.norm(d, axis=1)
        if np.any(speed <= 0):
            raise ParameterError(f"centreline {self.name!r} has zero speed somewhere")
        return np.asarray(self.position(p), dtype=float), d / speed[:, None], wp * speed

    def length(self, per_panel: int = 16) -> float:
        r"""Arc length :math:`L = \int ds`.

        Parameters
        ----------
        per_panel : int, optional
            Gauss-Legendre nodes per panel (default 16).

        Returns
        -------
        float
            The arc length, in the unit of the positions.
        """
        return float(self.nodes(per_panel)[2].sum())


def rod(length: float) -> Centreline:
    r"""A straight rod of ``length`` along :math:`e_z`, base at the origin.

    Parameters
    ----------
    length : float
        Rod length :math:`L > 0` (units of the body radius, :math:`R = 1`).

    Returns
    -------
    Centreline
        :math:`\xi(p) = pL\,e_z`, one panel.
    """
    require_positive("length", length)
    ez = np.array([0.0, 0.0, 1.0])
    return Centreline(
        position=lambda p: np.outer(p * length, ez),
        derivative=lambda p: np.outer(np.full_like(p, length), ez),
        panels=1,
        name=f"rod(L={length:g})",
    )


def _axial_extent(length: float, radius: float, k: float, taper: float | None,
                  arc: Callable[[float], float]) -> float:
    """The axial extent Z of a helix of arc length ``length`` (``arc(Z)`` its arc length)."""
    if taper is None:
        # Constant amplitude: |xi'(z)| = sqrt(1 + (a k)^2) exactly.
        return length / math.sqrt(1.0 + (radius * k) ** 2)
    # The arc length grows monotonically with Z: at least Z (the path is never shorter
    # than its axial extent), at most Z times the largest speed |xi'(z)| <=
    # sqrt(1 + (a k)^2) + max|a'| with max|a'| = a sqrt(2/e) / taper.  So the root
    # lies between length / (largest speed) and length.
    # Imported here: scipy.optimize costs a large share of `import nflag` (and of
    # every `nflag` command), and only a tapered helix needs it.
    from scipy.optimize import brentq

    fastest = math.sqrt(1.0 + (radius * k) ** 2) + radius * math.sqrt(2 / math.e) / taper
    return brentq(lambda z: arc(z) - length, length / fastest, length,
                  xtol=1e-15 * length, rtol=4 * np.finfo(float).eps)


def helix(
    length: float,
    pitch: float,
    radius: float,
    handedness: int = -1,
    *,
    taper: float | None = None,
) -> Centreline:
    r"""A helix of arc ``length`` about the axis :math:`e_z` through the base.

    The centreline is
    :math:`\xi = (a(z)\cos kz,\; h\,a(z)\sin kz,\; z)` with :math:`k = 2\pi/\lambda`,
    ``h = handedness`` (+1 right-handed, -1 left-handed: the normal form of an
    *E. coli* filament) and :math:`z \in [0, Z]`, :math:`Z` chosen so that the arc
    length is ``length``.  Without ``taper`` the amplitude is constant and the
    centreline starts one helix radius off the axis (the short radial link to the
    motor axis is not modelled); with ``taper = l`` the amplitude grows as
    :math:`a(1 - e^{-(z/l)^2})` so that :math:`\xi(0) = 0` exactly as in eq. (3)
    (label eq:m03).  The helix angle is :math:`\Psi = \arctan(2\pi a/\lambda)` (constant
    amplitude).

    Parameters
    ----------
    length : float
        Arc length :math:`L > 0` (units of the body radius, :math:`R = 1`).
    pitch : float
        Helical pitch :math:`\lambda > 0`, same unit.
    radius : float
        Helix radius (amplitude) :math:`a > 0`, same unit.
    handedness : {-1, 1}, optional
        -1 left-handed (default), +1 right-handed.
    taper : float or None, optional
        Length :math:`l > 0` over which the amplitude grows from zero; ``None``
        (default) for constant amplitude.

    Returns
    -------
    Centreline
        The helix, with :math:`2\lceil L/\sqrt{\lambda^2 + (2\pi a)^2}\rceil + 2` (at least
        2) panels.  :math:`Z` is exact without taper and found by Brent's method with it.

    Raises
    ------
    ParameterError
        If a length is not positive or ``handedness`` is not +1 or -1.
    """
    require_positive("length", length)
    require_positive("pitch", pitch)
    require_positive("radius", radius)
    if handedness not in (-1, 1):
        raise ParameterError(f"handedness must be +1 (right) or -1 (left), got {handedness!r}")
    if taper is not None:
        require_positive("taper", taper)
    k = 2.0 * math.pi / pitch
    h = float(handedness)

    def amp(z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if taper is None:
            return np.full_like(z, radius), np.zeros_like(z)
        g = np.exp(-((z / taper) ** 2))
        return radius * (1.0 - g), radius * g * 2.0 * z / taper**2

    def pos_z(z: np.ndarray) -> np.ndarray:
        a, _ = amp(z)
        return np.stack([a * np.cos(k * z), h * a * np.sin(k * z), z], axis=1)

    def der_z(z: np.ndarray) -> np.ndarray:
        a, da = amp(z)
        c, s = np.cos(k * z), np.sin(k * z)
        return np.stack([da * c - a * k * s, h * (da * s + a * k * c), np.ones_like(z)], axis=1)

    # Axial extent Z giving the requested arc length.
    turns_guess = length / math.hypot(pitch, 2 * math.pi * radius)
    panels = max(2, 2 * math.ceil(turns_guess) + 2)

    def arc(Z: float) -> float:
        line = Centreline(lambda p: pos_z(p * Z), lambda p: Z * der_z(p * Z), panels)
        return line.length(24)

    Z = _axial_extent(length, radius, k, taper, arc)
    return Centreline(
        position=lambda p: pos_z(p * Z),
        derivative=lambda p: Z * der_z(p * Z),
        panels=panels,
        name=(f"helix(L={length:g}, pitch={pitch:g}, radius={radius:g}, "
              f"{'right' if handedness == 1 else 'left'}"
              + (f", taper={taper:g})" if taper is not None else ")")),
    )


@dataclass(frozen=True)
class FlagellumTensors:
    """Flagellum-frame tensors :math:`K_C^{(0)}, K_{TF}^{(0)}, K_{FF}^{(0)}` (3x3 each)."""

    K_C: np.ndarray
    K_TF: np.ndarray
    K_FF: np.ndarray


@shared_parameters("drag", "per_panel")
def flagellum_tensors(
    centreline: Centreline, drag: DragCoefficients, per_panel: int = 32
) -> FlagellumTensors:
    r"""RFT tensors of eq. (4) (label eq:m04) and eq. (9) (eq:20) in the flagellum frame, by
    Gauss-Legendre quadrature.

    :math:`K_C = \int C\,ds`, :math:`K_{TF} = \int C\tilde A\,ds`,
    :math:`K_{FF} = \int \tilde A^T C \tilde A\,ds` with :math:`\tilde A = -[\xi]_\times`
    (eq. (5), eq:m05).  No phase averaging is applied: for a helix the result depends
    on the phase and is not of the form eq. (25) (eq:90a1) (see
    :func:`rotation_average`).

    Parameters
    ----------
    centreline : Centreline
        The filament shape in its own frame (axis :math:`e_z`).
    %(drag)s
    %(per_panel)s

    Returns
    -------
    FlagellumTensors
        The three 3x3 tensors (nondimensional, :math:`\mu = 1`).
    """
    xi, t, w = centreline.nodes(per_panel)
    C = drag.tensor(t)
    A_tilde = -skew(xi)  # eq:m05: A~ . omega = omega x xi
    K_C = np.einsum("n,nij->ij", w, C)
    K_TF = np.einsum("n,nij,njk->ik", w, C, A_tilde)
    K_FF = np.einsum("n,nji,njk,nkl->il", w, A_tilde, C, A_tilde)
    return FlagellumTensors(K_C=K_C, K_TF=K_TF, K_FF=K_FF)


def rotation_average(tensor: np.ndarray) -> np.ndarray:
    r"""Average a flagellum-frame tensor over rotations about :math:`e_z`.

    Computes :math:`\frac{1}{2\pi}\int_0^{2\pi} R(\alpha; e_z)\,K\,R(\alpha; e_z)^T d\alpha`
    in closed form: the axial entry is kept, the transverse block becomes
    :math:`K_s 1 + K_{ss} J` (eq. (17), eq. (18), labels eq:52a, eq:52b) and the mixed
    entries vanish.  This is the time average of Section 2B for a filament spinning
    much faster than it bends.

    Parameters
    ----------
    tensor : array_like, shape (3, 3)
        A flagellum-frame tensor :math:`K`.

    Returns
    -------
    numpy.ndarray, shape (3, 3)
        The average: :math:`K_s = (K_{00} + K_{11})/2` on the transverse diagonal,
        :math:`\pm (K_{01} - K_{10})/2` off it, :math:`K_{22}` kept, zeros elsewhere.
    """
    K = np.asarray(tensor, dtype=float)
    out = np.zeros((3, 3))
    sym = 0.5 * (K[0, 0] + K[1, 1])
    antisym = 0.5 * (K[0, 1] - K[1, 0])
    out[0, 0] = out[1, 1] = sym
    out[0, 1], out[1, 0] = antisym, -antisym
    out[2, 2] = K[2, 2]
    return out


@shared_parameters("drag", "per_panel")
def flagellum_constants(
    centreline: Centreline, drag: DragCoefficients, per_panel: int = 32
) -> FlagellumConstants:
    r"""The seven constants of eq. (25) (label eq:90a1) from the rotation-averaged RFT tensors.

    :func:`flagellum_tensors`, each tensor averaged by :func:`rotation_average`, then
    :meth:`~nflag.constants.FlagellumConstants.from_tensors`.

    Parameters
    ----------
    centreline : Centreline
        The filament shape in its own frame (axis :math:`e_z`; lengths in units of the
        body radius).
    %(drag)s
    %(per_panel)s

    Returns
    -------
    FlagellumConstants
        :math:`k_C, K_C, k_T, K_T, k_D, k_F, K_F` (nondimensional, :math:`R = \mu = 1`).
    """
    raw = flagellum_tensors(centreline, drag, per_panel)
    return FlagellumConstants.from_tensors(
        rotation_average(raw.K_C), rotation_average(raw.K_TF), rotation_average(raw.K_FF)
    )


def rod_constants(length: float, drag: DragCoefficients, K_T: float = 0.0) -> FlagellumConstants:
    """Closed-form RFT constants of a straight rod (Section 3A).

    :math:`k_C = C_n L`, :math:`K_C = C_t L`, :math:`k_T = C_n L^2/2`,
    :math:`k_F = C_n L^3/3`, :math:`k_D = K_F = 0`.  A passive rod has ``K_T = 0``;
    the paper's *active rod* (Riley et al. 2018) prescribes the propulsion ``K_T``.

    Parameters
    ----------
    length : float
        Rod length :math:`L > 0` (units of the body radius).
    drag : DragCoefficients
        The coefficients :math:`C_n, C_t`.
    K_T : float, optional
        Prescribed propulsive coupling (default 0, a passive rod).

    Returns
    -------
    FlagellumConstants
        The seven constants (nondimensional).
    """
    require_positive("length", length)
    L = float(length)
    return FlagellumConstants(
        k_C=drag.C_n * L, K_C=drag.C_t * L, k_T=0.5 * drag.C_n * L**2, K_T=K_T,
        k_D=0.0, k_F=drag.C_n * L**3 / 3.0, K_F=0.0,
    )


def helix_angle(pitch: float, radius: float) -> float:
    r"""The helix angle :math:`\Psi = \arctan(2\pi a/\lambda)` between the centreline's
    tangent and the helix axis (Section III A, the paper's :math:`\Psi \approx 30°` for
    *E. coli*), of a helix of pitch :math:`\lambda` and radius :math:`a`.

    Parameters
    ----------
    pitch : float
        The pitch :math:`\lambda > 0`.
    radius : float
        The helix radius :math:`a > 0` (the paper's :math:`b/2`), in the unit of ``pitch``.

    Returns
    -------
    float
        :math:`\Psi` in radians, in :math:`(0, \pi/2)`.

    Raises
    ------
    ParameterError
        If ``pitch`` or ``radius`` is not a positive finite number.
    """
    pitch = float(require_positive("pitch", pitch))
    radius = float(require_positive("radius", radius))
    # math.atan of one float: the same last bit on every machine (numpy's may vectorise).
    return math.atan(2.0 * math.pi * radius / pitch)


def effective_normal_coefficient(C_n: float, gamma: float, helix_angle: float) -> float:
    r"""Phase-averaged normal coefficient of a helix, eq. (52) (label eq:82b).

    :math:`C_n' = [1 - \tfrac12 (1-\gamma)\sin^2\Psi]\,C_n`.

    Parameters
    ----------
    C_n : float
        Normal drag coefficient :math:`C_n < 0`.
    gamma : float
        Anisotropy :math:`\gamma = C_t/C_n > 0`.
    helix_angle : float
        Helix angle :math:`\Psi` in radians (not range-checked).

    Returns
    -------
    float
        :math:`C_n'`, in the unit of ``C_n``.
    """
    require_negative("C_n", C_n)
    require_positive("gamma", gamma)
    return (1.0 - 0.5 * (1.0 - gamma) * math.sin(helix_angle) ** 2) * C_n
