r"""First-order perturbation theory in the chirality :math:`\delta = k_D/k_F` (Section 5).

Section 5 puts the diagonal entry :math:`k_D` of :math:`\mathsf{K}_{TF}^{(0)}` (eq:90a1)
back and treats it as a small perturbation of Sections 3-4, with
:math:`\delta \sim k_D/k_F` (the expansion after eq:5.9).  Here the perturbation
problem is posed exactly as the paper poses it: every other constant is held fixed
and :math:`k_D = \delta\,k_F` is varied.  (Within RFT :math:`k_D = -K_T/2`, so this
sweep leaves the set of RFT filaments; see :mod:`nflag.paper.errata.frames_and_matrices`,
``kD-not-independent``.)

The linearised balance of the regular polygon splits into three :math:`4\times4`
systems :math:`\mathsf{A}_j(\delta)\,X = \mathsf{G}_j`
(:func:`nflag.polygon.symmetry.block_systems`, which equal Eq:ch02 reduced with eq:150a, eq:150b),
and :math:`\mathsf{A}_j` is *affine* in :math:`k_D` while :math:`\mathsf{G}_j` does not depend on
it:

.. math:: \mathsf{A}_j = \mathsf{A}_j^{(0)} + k_D\,\mathsf{A}_j^{(1)}, \qquad
          J_j = \mathsf{S}\,\mathsf{A}_j^{-1}\mathsf{G}_j ,

with :math:`\mathsf{S}` selecting the angle rates.  Differentiating
:math:`\mathsf{A}^{-1}` gives the exact first derivative of the reduced matrix of eq:5.9,

.. math:: \frac{dJ}{d\delta}\Big|_0
          = -k_F\,\mathsf{S}\,\mathsf{A}^{(0)-1}\mathsf{A}^{(1)}X_0,
          \qquad X_0 = \mathsf{A}^{(0)-1}\mathsf{G},

and, for a simple eigenvalue :math:`\lambda_i` of :math:`J_0` with right and left
eigenvectors :math:`v_i, w_i`, the first-order shift and eigenvector change

.. math:: \lambda_i'(0) = \frac{w_i^T J' v_i}{w_i^T v_i},\qquad
          v_i'(0) = \sum_{k\ne i}\frac{w_k^T J' v_i}{(\lambda_i-\lambda_k)\,w_k^T v_k}\,v_k .

The second derivative, :math:`\lambda_i'' = w_i^TJ''v_i + 2\sum_{k\ne
i}(w_i^TJ'v_k)(w_k^TJ'v_i)/(\lambda_i-\lambda_k)` with :math:`J'' =
-2k_F\mathsf{S}\mathsf{A}^{(0)-1}\mathsf{A}^{(1)}X'` (normalised
:math:`w_i^Tv_i = 1`), tells where the first-order term stops dominating: at
:math:`|\delta| \sim |2\lambda'/\lambda''|`.

The motion a mode drives is :math:`X v` (its first two entries are :math:`U_j, \Omega_j`),
so its first-order change is :math:`X' v_i + X_0 v_i'` with
:math:`X' = -k_F\mathsf{A}^{(0)-1}\mathsf{A}^{(1)}X_0`.

For the normal (:math:`z`) block the perturbation is purely *off-diagonal*:
:math:`\mathsf{A}^{(1)}` only couples the pair :math:`(U_z, \tilde\phi_3)` to the pair
:math:`(\Omega_z, \tilde\theta_3)`, and the only other link between the pairs is the
axial-torque term :math:`\omega_0K_F` of eq:90b1.  Hence (:func:`normal_block_first_order`)

.. math:: \frac{dA_R}{d\delta} = k_F\,\frac{A_{RT3}\,g_\theta}{A_R - A_{T3}},\qquad
          \frac{dA_{T3}}{d\delta} = k_F\Big(g_\phi - \frac{A_{RT3}\,g_\theta}{A_R -
          A_{T3}}\Big),

with :math:`g(\Omega, \dot\theta) = N[(C_{D3} + Nk_T)\Omega + k_T\dot\theta]/\Delta_{T3}`,
:math:`g_\theta = g(\Omega^\theta, A_R)`, :math:`g_\phi = g(\Omega^\phi, A_{RT3})`,
:math:`\Omega^\theta = -(\omega_0K_T + (k_T+k_F)A_R)/C_{R3}` the rotation rate of the
:math:`A_R` mode per unit :math:`\tilde\theta_3` and
:math:`\Omega^\phi = -\omega_0K_Fk_F/\Delta_R` the rotation a unit :math:`\tilde\phi_3`
drives.  :math:`A_{RT3}` and :math:`\Omega^\phi` are proportional to :math:`K_F`: **for a
flagellum without axial rotational drag the normal-block eigenvalues move only at
second order in** :math:`\delta`, while the former pure rotation about :math:`z` acquires
a translation at first order.

All lengths in cell radii, :math:`\mu = 1`.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from nflag._derived import computed_from
from nflag._docs import shared_parameters
from nflag.compare import is_real
from nflag.constants import BodyDrag, FlagellumConstants
from nflag.polygon import symmetry
from nflag.polygon.symmetry import AXES, BRANCHES
from nflag.polygon_cell import PolygonCell
from nflag.validation import (
    ParameterError,
    require_broadcast,
    require_finite_result,
    require_polygon_cell,
    require_positive,
    require_real,
)

__all__ = [
    "FirstOrder",
    "chiral_blocks",
    "chiral_spectrum",
    "chirality_derivative",
    "first_order",
    "normal_block_first_order",
    "track",
]

Flagellum = FlagellumConstants | Mapping[str, Any]


def chirality_derivative(N: Any) -> dict[str, np.ndarray]:
    r""":math:`\mathsf{A}_j^{(1)} = \partial\mathsf{A}_j/\partial k_D` of the three blocks.

    Read off :func:`nflag.polygon.symmetry.block_systems` (Eq:ch02 with Eq:ch03a, Eq:ch03b
    reduced by eq:150a, eq:150b): :math:`k_D` enters :math:`C_{Cj}` (with weight
    :math:`S_s, S_c, N`), the force/torque rows of the angle columns and the hook rows
    of the rigid-body columns.  Unknowns :math:`(U_j, \Omega_j, \dot{\tilde\theta}_j,
    \dot{\tilde\phi}_j)`.  Shapes ``(..., 4, 4)`` for array ``N``.
    """
    Nf = symmetry.flagella_count(N)
    Ss, Sc = symmetry.polygon_sums(Nf)
    one, zero = np.ones_like(Nf), np.zeros_like(Nf)

    def mat(rows):
        return np.stack([np.stack(list(r), -1) for r in rows], -2)

    return {
        "x": mat([[zero, Ss, zero, one], [Ss, zero, one, zero],
                  [zero, Ss, zero, zero], [Ss, zero, zero, zero]]),
        "y": mat([[zero, Sc, zero, -one], [Sc, zero, -one, zero],
                  [zero, -Sc, zero, zero], [-Sc, zero, zero, zero]]),
        "z": mat([[zero, Nf, one, zero], [Nf, zero, zero, -one],
                  [Nf, zero, zero, zero], [zero, -Nf, zero, zero]]),
    }


def _base(flagellum: Flagellum) -> dict[str, np.ndarray]:
    f = dict(symmetry.as_arrays(flagellum))
    f["k_D"] = np.zeros_like(f["k_F"])
    return f


@shared_parameters("N", "flagellum", "kappa", "omega0", "body")
def chiral_blocks(
    N: Any,
    flagellum: Flagellum,
    kappa: Any,
    omega0: Any,
    delta: Any,
    body: BodyDrag | None = None,
    *,
    kt_couplings: bool = True,
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    r"""The blocks with :math:`k_D = \delta k_F` and every other constant fixed.

    Parameters
    ----------
    %(N)s
    %(flagellum)s
    %(kappa)s
    %(omega0)s
    delta : float or array_like
        The chirality :math:`\delta = k_D/k_F`; it broadcasts against the constants,
        whose own :math:`k_D` is ignored.
    %(body)s
    kt_couplings : bool, optional
        ``False`` removes the :math:`K_T` parts of :math:`C_{C1}, C_{C2}` (what eq:75
        and the expansion after eq:5.9, :math:`\tilde A_{R3T} = \delta A'_{R3T}`,
        presuppose) but keeps every :math:`k_D` term.  Default ``True``.

    Returns
    -------
    dict of str to tuple of (numpy.ndarray, numpy.ndarray)
        For each axis the pair ``(A, G)`` of
        :func:`~nflag.polygon.symmetry.block_systems`.

    Raises
    ------
    ParameterError
        If ``delta`` is not real, an argument is out of range (as for
        :func:`~nflag.polygon.symmetry.block_systems`), the arguments do not broadcast,
        or a result is not finite.
    """
    f = _base(flagellum)
    delta = require_real("delta", delta)
    require_broadcast(delta=delta, **f)
    f["k_D"] = delta * f["k_F"]
    return symmetry.block_systems(N, f, kappa, omega0, body, axial=kt_couplings)


@computed_from(chiral_blocks)
def chiral_spectrum(blocks: Any, inputs: Mapping[str, Any]) -> dict[str, np.ndarray]:
    r"""Exact eigenvalues of the three reduced matrices (eq:5.9) at :math:`k_D = \delta k_F`.

    Returns
    -------
    dict of str to numpy.ndarray
        Per axis an array ``(..., 2)`` (complex), unordered; pair them with the
        first-order predictions by :func:`track`.
    """
    J = symmetry.reduce_blocks(blocks, kappa=inputs["kappa"], omega0=inputs["omega0"],
                      delta=inputs["delta"])
    return {a: np.linalg.eigvals(m.astype(complex)) for a, m in J.items()}


def track(exact: np.ndarray, predicted: np.ndarray) -> np.ndarray:
    """Order each pair of ``exact`` eigenvalues (..., 2) like ``predicted`` (..., 2).

    Of the two pairings, the one with the smaller total distance is taken.

    Parameters
    ----------
    exact : array_like, shape (..., 2)
        Pairs of eigenvalues in any order (real or complex), e.g. one axis of
        :func:`chiral_spectrum`.
    predicted : array_like, shape (..., 2)
        The pairs to follow, in the order wanted (e.g. :meth:`FirstOrder.predicted`);
        broadcastable against ``exact``.

    Returns
    -------
    numpy.ndarray, shape (..., 2)
        ``exact`` with each pair swapped where the swap lies closer to ``predicted``
        (sum of the two distances; ties keep the order), broadcast against
        ``predicted``.

    Raises
    ------
    ParameterError
        If an argument is not numeric of shape ``(..., 2)``, or the two do not
        broadcast.
    """
    exact = np.asarray(exact)
    predicted = np.asarray(predicted)
    for name, arr in (("exact", exact), ("predicted", predicted)):
        if arr.ndim < 1 or arr.shape[-1] != 2 or arr.dtype.kind not in "iufc":
            raise ParameterError(f"{name} must be a numeric array of shape (..., 2), "
                                 f"got shape {arr.shape} (dtype {arr.dtype})")
    require_broadcast(exact=exact, predicted=predicted)
    same = np.abs(exact[..., 0] - predicted[..., 0]) + np.abs(exact[..., 1] - predicted[..., 1])
    swap = np.abs(exact[..., 1] - predicted[..., 0]) + np.abs(exact[..., 0] - predicted[..., 1])
    return np.where((swap < same)[..., None], exact[..., ::-1], exact)


@dataclass(frozen=True)
class FirstOrder:
    r"""First-order data of one reduced block at :math:`\delta = 0`.

    ``names`` are the paper's branches (:data:`nflag.polygon.symmetry.BRANCHES`);
    ``eigenvalues[i]``, ``slopes[i]`` and ``curvatures[i]`` are :math:`\lambda_i(0)`,
    :math:`d\lambda_i/d\delta` and :math:`d^2\lambda_i/d\delta^2`;
    ``vectors[:, i]`` the right eigenvector in
    :math:`(\tilde\theta_j, \tilde\phi_j)`, normalised to unit length;
    ``motion[:, i]`` the driven :math:`(U_j, \Omega_j, \dot{\tilde\theta}_j,
    \dot{\tilde\phi}_j)` and ``motion_slopes[:, i]`` its :math:`\delta`-derivative.
    """

    axis: str
    names: tuple[str, str]
    eigenvalues: np.ndarray
    slopes: np.ndarray
    curvatures: np.ndarray
    vectors: np.ndarray
    motion: np.ndarray
    motion_slopes: np.ndarray

    def predicted(self, delta: Any) -> np.ndarray:
        r""":math:`\lambda_i(0) + \delta\,\lambda_i'(0)`, shape ``(..., 2)``."""
        d = np.asarray(delta, dtype=float)[..., None]
        return self.eigenvalues + d * self.slopes

    def predicted2(self, delta: Any) -> np.ndarray:
        r"""The second-order prediction, adding :math:`\tfrac12\delta^2\lambda_i''(0)`."""
        d = np.asarray(delta, dtype=float)[..., None]
        return self.eigenvalues + d * self.slopes + 0.5 * d**2 * self.curvatures

    def translation_per_rotation(self, delta: Any) -> np.ndarray:
        r"""First-order :math:`|U_j|/|\Omega_j|` of each mode, shape ``(..., 2)``."""
        d = np.asarray(delta, dtype=float)[..., None]
        m = self.motion + d[..., None, :] * self.motion_slopes
        return np.abs(m[..., 0, :]) / np.abs(m[..., 1, :])


def first_order(polygon: PolygonCell, *, kt_couplings: bool = True) -> dict[str, FirstOrder]:
    r"""Eigenvalues, eigenvectors and their first :math:`\delta`-derivatives, per axis.

    The base point is the cell's flagellum with :math:`k_D = 0` (its own :math:`k_D` is
    ignored) and :math:`\delta = k_D/k_F` is varied about it; the formulas are those of
    the module docstring.  For ``N = 2`` the :math:`x` block is absent (its
    combinations vanish, Section 3).

    Parameters
    ----------
    polygon : PolygonCell
        The cell, with a rotation drive :math:`\omega_0`.
    kt_couplings : bool, optional
        ``False`` removes the :math:`K_T` parts of :math:`C_{C1}, C_{C2}` (what eq:75
        and the expansion after eq:5.9 presuppose) but keeps every :math:`k_D` term
        (:func:`chiral_blocks`).  Default ``True``.

    Returns
    -------
    dict of str to FirstOrder
        For each axis ``"x"``, ``"y"``, ``"z"`` (only ``"y"``, ``"z"`` for ``N = 2``)
        the :class:`FirstOrder` data at :math:`\delta = 0`: eigenvalues and their
        :math:`\delta`-derivatives (rates in the inverse time unit of :math:`\kappa`,
        :math:`\omega_0`), unit eigenvectors and the motion they drive; real arrays
        where the eigenpairs are real, complex otherwise.

    Raises
    ------
    ParameterError
        If ``polygon`` is not a :class:`PolygonCell` or has no rotation drive, or a
        block has a double eigenvalue at :math:`\delta = 0` (first-order theory fails).
    """
    polygon = require_polygon_cell(polygon)
    omega0 = polygon.rotation_rate("the first-order chirality expansion")
    N, f = polygon.N, _base(polygon.flagellum)
    blocks = chiral_blocks(N, f, polygon.kappa, omega0, 0.0, polygon.body,
                           kt_couplings=kt_couplings)
    derivs = chirality_derivative(N)
    kF = float(f["k_F"])
    out: dict[str, FirstOrder] = {}
    for axis in (("y", "z") if N == 2 else AXES):
        A0, G = blocks[axis]
        X0 = np.linalg.solve(A0, G)
        J0 = X0[2:]
        # dX/d(delta) = -k_F A0^{-1} A1 X0 (A is affine in k_D, G independent of it).
        X1 = -kF * np.linalg.solve(A0, derivs[axis] @ X0)
        J1 = X1[2:]
        # d^2X/d(delta)^2 = -2 k_F A0^{-1} A1 X' (differentiate A X' = -k_F A1 X once more).
        J2 = (-2.0 * kF * np.linalg.solve(A0, derivs[axis] @ X1))[2:]
        first, second = symmetry.eig2(J0)
        lam = np.array([complex(first), complex(second)])
        # Before anything divides by the gap: relative to the block's own size (its
        # largest entry bounds the spectral radius up to a factor 2).
        if abs(lam[0] - lam[1]) <= 1e-12 * float(np.abs(J0).max()):
            raise ParameterError(f"{axis} block has a double eigenvalue: first-order theory fails")
        V = np.stack([_right_vector(J0, l) for l in lam], axis=1)
        W = np.linalg.inv(V)  # rows: left eigenvectors with w_i . v_k = delta_ik
        slopes = np.array([W[i] @ J1 @ V[:, i] for i in range(2)])
        # lambda_i'' = w_i J'' v_i + 2 sum_k (w_i J' v_k)(w_k J' v_i) / (lambda_i - lambda_k).
        curvatures = np.array([W[i] @ J2 @ V[:, i]
                               + 2 * (W[i] @ J1 @ V[:, 1 - i]) * (W[1 - i] @ J1 @ V[:, i])
                               / (lam[i] - lam[1 - i]) for i in range(2)])
        dV = np.zeros((2, 2), dtype=complex)
        for i in range(2):
            k = 1 - i
            dV[:, i] = (W[k] @ J1 @ V[:, i]) / (lam[i] - lam[k]) * V[:, k]
        motion = X0 @ V
        motion_slopes = X1 @ V + X0 @ dV
        # Real eigenpairs stay real (the complex arithmetic leaves ~1e-30 imaginary dust);
        # the eigenvectors are unit vectors, so their tolerance is absolute.
        real = bool(np.all(is_real(lam)) and np.abs(V.imag).max() <= 1e-12)
        cast = (lambda a: np.real(a)) if real else (lambda a: a)
        out[axis] = FirstOrder(axis, BRANCHES[axis], cast(lam), cast(slopes), cast(curvatures),
                               cast(V),
                               cast(motion), cast(motion_slopes))
    return out


def _right_vector(J: np.ndarray, lam: complex) -> np.ndarray:
    """Unit right eigenvector of a 2x2 matrix for eigenvalue ``lam`` (best-conditioned form)."""
    a, b, c, d = J[0, 0], J[0, 1], J[1, 0], J[1, 1]
    cands = [np.array([b, lam - a]), np.array([lam - d, c])]
    v = max(cands, key=lambda x: float(np.linalg.norm(x)))
    if np.linalg.norm(v) == 0:  # J = lam * 1: any vector; pick the axis of the branch
        v = np.array([1.0, 0.0])
    v = v.astype(complex) / np.linalg.norm(v)
    # Real modes come out real: fix the phase by the largest entry.
    v = v * np.exp(-1j * np.angle(v[np.argmax(np.abs(v))]))
    return v


@shared_parameters("N", "kappa", "omega0", "body")
def normal_block_first_order(
    N: Any, flagellum: Flagellum, kappa: Any, omega0: Any, body: BodyDrag | None = None
) -> dict[str, np.ndarray]:
    r"""Closed-form first order of the normal block (module docstring), vectorised.

    Returns ``A_R``, ``A_T3``, ``A_RT3`` at :math:`\delta = 0`, the slopes
    ``dA_R`` and ``dA_T3`` (:math:`d/d\delta`), and ``translation_slope``: the
    :math:`\delta`-derivative of :math:`U_z/\Omega_z` of the former pure-rotation
    (:math:`A_R`) mode, so that its translation per unit rotation is
    :math:`|\delta\cdot` ``translation_slope`` :math:`|` at first order.

    Parameters
    ----------
    %(N)s
    flagellum : FlagellumConstants or mapping of str to array_like
        The constants of one flagellum (nondimensional, :math:`R = \mu = 1`; a mapping
        of arrays broadcasts over a grid); :math:`k_D` is set to 0 (the base point of
        the expansion in :math:`\delta = k_D/k_F`).
    %(kappa)s
    %(omega0)s
    %(body)s

    Returns
    -------
    dict of str to numpy.ndarray
        ``A_R``, ``A_T3``: the diagonal entries, and so the eigenvalues, of the
        (triangular) achiral normal block; ``A_RT3``: its entry coupling
        :math:`\tilde\phi_3` into :math:`\dot{\tilde\theta}_3`; ``dA_R``, ``dA_T3``:
        the :math:`\delta`-derivatives of ``A_R``, ``A_T3`` at :math:`\delta = 0`.  All
        rates in the inverse time unit of :math:`\kappa`, :math:`\omega_0`.
        ``translation_slope``: :math:`d(U_z/\Omega_z)/d\delta` of the :math:`A_R` mode
        (cell radii).  Each is broadcast over the arguments it depends on (``A_RT3``
        does not depend on ``kappa``).

    Raises
    ------
    ParameterError
        If an argument is out of range or does not broadcast, or a result is not finite
        (e.g. :math:`A_R = A_{T3}`, where the expansion fails).
    """
    f = _base(flagellum)
    kappa = np.asarray(require_positive("kappa", kappa), dtype=float)
    omega0 = require_real("omega0", omega0)
    require_broadcast(N=symmetry.flagella_count(N), kappa=kappa, omega0=omega0, **f)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        out = _normal_block_first_order(N, f, kappa, omega0, body)
    return require_finite_result("the normal-block first-order terms", out,
                                 kappa=kappa, omega0=omega0)


def _normal_block_first_order(N, f, kappa, omega0, body):
    d = symmetry.drag_sums(N, f, body)
    Nf = symmetry.flagella_count(N)
    kT, kF, KT, KF = f["k_T"], f["k_F"], f["K_T"], f["K_F"]
    kf = kT + kF
    CD3, CR3 = d["C_D3"], d["C_R3"]
    Delta_T3 = CD3 * kF - Nf * kT**2
    Delta_R = CR3 * kF - Nf * kf**2
    # The two pairs of eq:152a, eq:152b (C_C3 = 0 at delta = 0).
    A_T3 = (Nf * KT * kT * omega0 + CD3 * kappa) / Delta_T3
    A_R = (Nf * KT * kf * omega0 + CR3 * kappa) / Delta_R
    A_RT3 = Nf * kf * KF * omega0 / Delta_R
    Omega_theta = -(omega0 * KT + kf * A_R) / CR3
    Omega_phi = -omega0 * KF * kF / Delta_R
    U_phi = -(omega0 * KT * kF + kT * kappa) / Delta_T3

    def g(Omega, rate):
        return Nf * ((CD3 + Nf * kT) * Omega + kT * rate) / Delta_T3

    g_theta = g(Omega_theta, A_R)
    g_phi = g(Omega_phi, A_RT3)
    gap = A_R - A_T3
    dA_R = kF * A_RT3 * g_theta / gap
    dA_T3 = kF * (g_phi - A_RT3 * g_theta / gap)
    # U_z of the A_R mode per unit theta~_3: k_D [u_theta + c U_phi],
    # c = J'[phi,theta]/(A_R - A_T3).
    u_theta = (-kF * (Nf * Omega_theta + A_R) - kT * Nf * Omega_theta) / Delta_T3
    translation_slope = kF * (u_theta + g_theta / gap * U_phi) / Omega_theta
    return {"A_R": A_R, "A_T3": A_T3, "A_RT3": A_RT3, "dA_R": dA_R, "dA_T3": dA_T3,
            "translation_slope": translation_slope}
