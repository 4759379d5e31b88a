r"""Symmetry-adapted variables and the O(N) spectrum of the regular polygon (Sections 3-5).

With the combinations of eq. (64) (label eq:150a) and eq. (65) (label eq:150b),

.. math:: \tilde\theta_1 = \sum_i \theta_i\sin\Theta_i,\;
          \tilde\theta_2 = \sum_i \theta_i\cos\Theta_i,\;
          \tilde\theta_3 = \sum_i \theta_i

(and likewise :math:`\tilde\phi_j`), the linearised balance of the regular polygon splits
exactly into three :math:`4\times4` systems, one per body axis :math:`j`,

.. math:: \mathsf{A}_j\,(U_j, \Omega_j, \dot{\tilde\theta}_j, \dot{\tilde\phi}_j)^T
          = \mathsf{G}_j\,(\tilde\theta_j, \tilde\phi_j)^T,

plus :math:`2N-6` combinations orthogonal to :math:`1, \cos\Theta_i, \sin\Theta_i` that
exert no force or torque and relax at :math:`\kappa/k_F` (Theorems 4.1 and 5.1).  The
blocks below are derived from the first-principles balance of :mod:`nflag.model.balance`
(not from eq. (31) (label eq:75)): they keep the translation-rotation couplings
:math:`C_{C1}, C_{C2}, C_{C3}` of eqs. (78)-(80) (keys Eq:ch02+1 to Eq:ch03a), which eq. (31)
drops (the first two contain :math:`K_T`), and the chiral constant :math:`k_D`.  With
:math:`C_{Cj} = k_D = 0` the x and z blocks reduce to the paper's pairs eqs. (66)-(67)
(labels eq:151a-eq:151b) and eqs. (70)-(71) (labels eq:152a-eq:152b).  For ``N = 2`` the
x combinations vanish identically and four eigenvalues remain (Section 3).

All functions broadcast over arrays of parameters.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from nflag._derived import computed_from
from nflag._docs import shared_parameters
from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model.frames import polygon_angles
from nflag.polygon_cell import PolygonCell
from nflag.validation import (
    ParameterError,
    require_body,
    require_broadcast,
    require_constants,
    require_finite_result,
    require_integer,
    require_positive,
    require_real,
)

__all__ = [
    "AXES",
    "BRANCHES",
    "HOOK",
    "as_arrays",
    "axial_weights",
    "block_systems",
    "drag_sums",
    "eig2",
    "eig2_entries",
    "flagella_count",
    "labelled_spectrum",
    "polygon_modes",
    "polygon_sums",
    "reduce_blocks",
    "reduced_matrices",
    "structured_spectrum",
]

AXES = ("x", "y", "z")


def as_arrays(flagellum: FlagellumConstants | Mapping[str, Any]) -> dict[str, np.ndarray]:
    r"""The seven constants as broadcastable float arrays, validated entrywise.

    Accepts a :class:`FlagellumConstants` or a mapping of arrays (for grids); a missing
    ``k_D`` means zero chirality.  A mapping obeys the rules of
    :class:`FlagellumConstants` entry by entry (signs, finiteness, negative definite
    resistance): :func:`nflag.validation.require_constants`, the one choke point for a
    constants argument.

    Parameters
    ----------
    flagellum : FlagellumConstants or mapping of str to array_like
        The constants :math:`k_C, K_C, k_T, K_T, k_D, k_F, K_F` (nondimensional,
        :math:`R = \mu = 1`).

    Returns
    -------
    dict of str to numpy.ndarray
        The seven constants keyed by name, as float arrays.

    Raises
    ------
    ParameterError
        If a constant is missing, not finite or of the wrong sign.
    """
    return require_constants(flagellum)


def flagella_count(N: Any) -> np.ndarray:
    r"""``N`` validated as a number of flagella and returned as a float array.

    Parameters
    ----------
    N : int or array_like of int
        Number of flagella, :math:`N \ge 2` (an array for vectorised callers).

    Returns
    -------
    ndarray
        ``N`` as floats, ready to broadcast against the constants.

    Raises
    ------
    ParameterError
        If an entry is not an integer >= 2.
    """
    if (isinstance(N, np.ndarray) and N.ndim > 0) or isinstance(N, list | tuple):
        N_arr = np.asarray(N)
        if N_arr.dtype.kind not in "iuf":
            raise ParameterError(f"N must be integers >= 2, got an array of dtype {N_arr.dtype}")
        if not np.all(np.isfinite(N_arr)) or np.any(N_arr != np.round(N_arr)) or np.any(N_arr < 2):
            raise ParameterError(f"N must be integers >= 2, got {N_arr!r}")
        return N_arr.astype(float)
    return np.asarray(require_integer("N", N, 2), dtype=float)


def polygon_sums(N: Any) -> tuple[np.ndarray, np.ndarray]:
    r""":math:`S_s = \sum_i\sin^2\Theta_i` and :math:`S_c = \sum_i\cos^2\Theta_i`
    (eq. (55), label eq:79a).

    Both are :math:`N/2` for :math:`N \ge 3`; for :math:`N = 2`, :math:`(0, 2)`.

    Parameters
    ----------
    N : int or array_like of int
        Number of flagella, :math:`N \ge 2`.

    Returns
    -------
    tuple of (ndarray, ndarray)
        :math:`(S_s, S_c)`, entry by entry.
    """
    Nf = flagella_count(N)
    return np.where(Nf == 2, 0.0, Nf / 2.0), np.where(Nf == 2, 2.0, Nf / 2.0)


@shared_parameters("N")
def axial_weights(N: Any) -> dict[str, np.ndarray]:
    r"""The weight of a flagellum's axial terms (:math:`K_T`, :math:`K_F`) in each axis
    block: :math:`S_c` for x, :math:`S_s` for y, 0 for z.

    The axial direction :math:`e^{(i)} = (\cos\Theta_i, \sin\Theta_i, 0)` lies in the
    plane, so its axial couplings sum to :math:`K_T S_c` in :math:`C_{C1}` and
    :math:`K_T S_s` in :math:`C_{C2}` (eqs. (78)-(79), Eq:ch02+1, Eq:ch02+2) and vanish along z; the
    torque drive and the chirality expansion remove or add exactly these terms.

    Parameters
    ----------

    Returns
    -------
    dict of str to numpy.ndarray
        ``{"x": S_c, "y": S_s, "z": 0}`` (:func:`polygon_sums`), broadcast over ``N``.
    """
    Ss, Sc = polygon_sums(flagella_count(N))
    return {"x": Sc, "y": Ss, "z": 0.0 * Sc}


@shared_parameters("N", "flagellum", "body")
def drag_sums(
    N: Any, flagellum: FlagellumConstants | Mapping[str, Any], body: BodyDrag | None = None
) -> dict[str, np.ndarray]:
    r"""The summed coefficients of the regular polygon.

    :math:`C_{D1..3}` (eq. (32)-(34), labels eq:76a-eq:76b), :math:`C_{R1..3}`
    (eq. (35)-(37), eq:76c-eq:76d) and :math:`C_{C1..3}` (eqs. (78)-(80), Eq:ch02+1 to
    Eq:ch03a): the body drag plus the flagella's summed contributions, e.g.
    :math:`C_{D2} = C_{D,2} + K_C S_s + k_C S_c`, :math:`C_{D3} = C_{D,3} + N k_C`.

    Parameters
    ----------

    Returns
    -------
    dict of str to numpy.ndarray
        Keys ``C_D1, C_D2, C_D3, C_R1, C_R2, C_R3, C_C1, C_C2, C_C3`` (nondimensional
        drag, negative for :math:`C_D, C_R`), broadcast over the arguments.
    """
    f = as_arrays(flagellum)
    body = require_body(body)
    if body.coupled:
        # A body coupling (a wall) ties the x block to the y block: the three axis
        # blocks are no longer independent, and per-axis sums would silently drop it.
        raise ParameterError(
            "body has a translation-rotation coupling C_C, which couples the x and y "
            "blocks; use nflag.polygon.wall for the coupled in-plane system")
    Nf = flagella_count(N)
    require_broadcast(N=Nf, **f)
    Ss, Sc = polygon_sums(Nf)
    CD, CR = body.per_axis()
    kk = f["k_C"] + 2 * f["k_T"] + f["k_F"]
    return {
        "C_D1": CD[0] + f["K_C"] * Sc + f["k_C"] * Ss,
        "C_D2": CD[1] + f["K_C"] * Ss + f["k_C"] * Sc,
        "C_D3": CD[2] + Nf * f["k_C"],
        "C_R1": CR[0] + kk * Ss + f["K_F"] * Sc,
        "C_R2": CR[1] + kk * Sc + f["K_F"] * Ss,
        "C_R3": CR[2] + Nf * kk,
        "C_C1": f["K_T"] * Sc + f["k_D"] * Ss,
        "C_C2": f["K_T"] * Ss + f["k_D"] * Sc,
        "C_C3": Nf * f["k_D"],
    }


@shared_parameters("N", "flagellum", "kappa", "omega0", "body")
def block_systems(
    N: Any,
    flagellum: FlagellumConstants | Mapping[str, Any],
    kappa: Any,
    omega0: Any,
    body: BodyDrag | None = None,
    *,
    couplings: bool = True,
    axial: bool = True,
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    r"""The three :math:`4\times4` systems :math:`(\mathsf{A}_j, \mathsf{G}_j)`, j = x, y, z.

    Unknowns :math:`(U_j, \Omega_j, \dot{\tilde\theta}_j, \dot{\tilde\phi}_j)`, angles
    :math:`(\tilde\theta_j, \tilde\phi_j)`, so that
    :math:`\mathsf{A}_j(U_j, \Omega_j, \dot{\tilde\theta}_j, \dot{\tilde\phi}_j)^T
    = \mathsf{G}_j(\tilde\theta_j, \tilde\phi_j)^T`.

    Parameters
    ----------
    couplings : bool, optional
        Keep the translation-rotation couplings :math:`C_{C1}, C_{C2}, C_{C3}` (default);
        ``False`` drops them as eq. (31) (label eq:75) does (the paper's approximation).
    axial : bool, optional
        Keep the axial-propulsion part :math:`K_T\,w_j` of :math:`C_{C1}, C_{C2}`
        (:math:`w_j` from :func:`axial_weights`; default).  ``False`` takes it out: what
        a spin free to adjust cancels (the torque drive, Appendix B) and what the
        chirality expansion after eq:5.9 presupposes.  Couplings that ``couplings``
        drops stay dropped.

    Returns
    -------
    dict of str to tuple of (numpy.ndarray, numpy.ndarray)
        For each axis ``"x"``, ``"y"``, ``"z"`` the pair ``(A, G)`` of shapes
        ``(..., 4, 4)`` and ``(..., 4, 2)``, ``...`` the broadcast shape of the arguments.
    """
    f = as_arrays(flagellum)
    kappa = np.asarray(require_positive("kappa", kappa), dtype=float)
    omega0 = require_real("omega0", omega0)
    require_broadcast(N=flagella_count(N), kappa=kappa, omega0=omega0, **f)
    with np.errstate(over="ignore", invalid="ignore"):
        blocks = _blocks(N, f, kappa, omega0, body, couplings, axial)
    require_finite_result("the block systems", [m for pair in blocks.values() for m in pair],
                          kappa=kappa, omega0=omega0)
    return blocks


def _blocks(N, f, kappa, omega0, body, couplings, axial):
    d = drag_sums(N, f, body)
    Nf = flagella_count(N)
    Ss, Sc = polygon_sums(Nf)
    kT, kD, kF, KT, KF = f["k_T"], f["k_D"], f["k_F"], f["K_T"], f["K_F"]
    kf = kT + kF
    on = 1.0 if couplings else 0.0
    # C_C1 = K_T S_c + k_D S_s, C_C2 = K_T S_s + k_D S_c (Eq:ch02+1, Eq:ch02+2): the K_T
    # parts, K_T times the axis's weight.
    cut = 0.0 if axial else 1.0
    w = axial_weights(N)
    C_C1 = d["C_C1"] - cut * KT * w["x"]
    C_C2 = d["C_C2"] - cut * KT * w["y"]
    shape = np.broadcast(*f.values(), *d.values(), kappa, omega0, Nf).shape
    z = np.zeros(shape)

    def mat(rows):
        return np.stack([np.stack([np.broadcast_to(e, shape) for e in r], -1) for r in rows], -2)

    wT, wF = omega0 * KT, omega0 * KF
    A_x = mat([[d["C_D1"], on * C_C1, -kT, kD],
               [on * C_C1, d["C_R1"], kD, kf],
               [-kT * Ss, kD * Ss, kF, z],
               [kD * Ss, kf * Ss, z, kF]])
    G_x = mat([[wT, z], [wF, -wT], [kappa, z], [z, kappa]])
    A_y = mat([[d["C_D2"], on * C_C2, kT, -kD],
               [on * C_C2, d["C_R2"], -kD, -kf],
               [kT * Sc, -kD * Sc, kF, z],
               [-kD * Sc, -kf * Sc, z, kF]])
    G_y = mat([[-wT, z], [-wF, wT], [kappa, z], [z, kappa]])
    A_z = mat([[d["C_D3"], on * d["C_C3"], kD, kT],
               [on * d["C_C3"], d["C_R3"], kf, -kD],
               [Nf * kD, Nf * kf, kF, z],
               [Nf * kT, -Nf * kD, z, kF]])
    G_z = mat([[z, -wT], [-wT, -wF], [kappa, z], [z, kappa]])
    return {"x": (A_x, G_x), "y": (A_y, G_y), "z": (A_z, G_z)}


@computed_from(block_systems)
def reduced_matrices(blocks: Any, inputs: Mapping[str, Any]) -> dict[str, np.ndarray]:
    r"""The :math:`2\times2` matrices
    :math:`d(\tilde\theta_j, \tilde\phi_j)/dt = J_j(\tilde\theta_j, \tilde\phi_j)`.

    :math:`J_j` is the last two rows of :math:`\mathsf{A}_j^{-1}\mathsf{G}_j`
    (:func:`block_systems`, whose parameters these are).  For the x axis with
    :math:`C_{C1} = k_D = 0` this is the matrix of eq. (58) (label eq:131a) and
    eq. (66)-(67) (eq:151a-eq:151b); with :math:`k_D \ne 0` it is the matrix of eq:5.9.

    Returns
    -------
    dict of str to numpy.ndarray
        For each axis ``"x"``, ``"y"``, ``"z"`` the matrix :math:`J_j`, shape
        ``(..., 2, 2)`` (rates in the inverse time unit of :math:`\kappa`, :math:`\omega_0`).

    Raises
    ------
    ParameterError
        If an argument is out of range or a result is not finite.
    """
    return reduce_blocks(blocks, kappa=inputs["kappa"], omega0=inputs["omega0"])


def reduce_blocks(
    blocks: Mapping[str, tuple[np.ndarray, np.ndarray]], **inputs: Any
) -> dict[str, np.ndarray]:
    r"""The reduced :math:`2\times2` matrices :math:`J_j = [\mathsf{A}_j^{-1}\mathsf{G}_j]_{2:}`
    of axis blocks :math:`(\mathsf{A}_j, \mathsf{G}_j)`: the angle-rate rows.

    The one reduction of the rotation-driven (:func:`block_systems`), torque-driven
    (:func:`nflag.polygon.torque.torque_blocks`) and chiral
    (:func:`nflag.polygon.perturbation.chiral_blocks`) blocks.

    Parameters
    ----------
    blocks : mapping of str to tuple of (numpy.ndarray, numpy.ndarray)
        For each axis the pair ``(A, G)`` of shapes ``(..., 4, 4)`` and ``(..., 4, 2)``.
    **inputs
        The inputs the blocks were built from (e.g. ``kappa``, ``omega0``), named in the
        error if a result is not finite.

    Returns
    -------
    dict of str to numpy.ndarray
        For each axis the matrix :math:`J_j`, shape ``(..., 2, 2)``.

    Raises
    ------
    ParameterError
        If a result is not finite (an overflow of the inputs).
    """
    with np.errstate(over="ignore", invalid="ignore"):
        out = {axis: np.linalg.solve(A, G)[..., 2:, :] for axis, (A, G) in blocks.items()}
    return require_finite_result("the reduced matrices", out, **inputs)


#: Beyond these magnitudes :func:`eig2` rescales its argument (see there).
_SCALE_ABOVE, _SCALE_BELOW = 2.0**500, 2.0**-500


def eig2(M: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    r"""Eigenvalues of batched 2x2 matrices in closed form, ordered by continuity.

    The first eigenvalue is the one closer to ``M[..., 0, 0]`` (so that for a
    triangular matrix it *is* ``M[..., 0, 0]``).  Matrices of extreme magnitude
    (above :math:`2^{500}` or below :math:`2^{-500}`) are scaled by a power of two
    first, which is exact.

    Parameters
    ----------
    M : array_like, shape (..., 2, 2)
        Real or complex matrices.

    Returns
    -------
    first, second : numpy.ndarray, shape (...)
        The two eigenvalues :math:`\tfrac12\operatorname{tr}M \pm \sqrt{\Delta}`; real
        when every imaginary part vanishes, complex when a discriminant is negative.

    Raises
    ------
    ParameterError
        If ``M`` is not numeric or not of shape ``(..., 2, 2)``.
    """
    M = np.asarray(M)
    if M.ndim < 2 or M.shape[-2:] != (2, 2):
        raise ParameterError(f"M must have shape (..., 2, 2), got shape {M.shape}")
    if M.dtype.kind not in "iufc":
        raise ParameterError(f"M must be a numeric array, got dtype {M.dtype}")
    return eig2_entries(M[..., 0, 0], M[..., 0, 1], M[..., 1, 0], M[..., 1, 1])


def eig2_entries(a: Any, b: Any, c: Any, d: Any) -> tuple[np.ndarray, np.ndarray]:
    r"""Eigenvalues of the 2x2 matrices :math:`\begin{pmatrix} a & b \\ c & d\end{pmatrix}`
    given entry by entry: :func:`eig2` without stacking the entries into matrices (the
    arrays of a 10^6-point grid are then never copied).

    Parameters
    ----------
    a, b, c, d : array_like
        The entries, numeric, broadcast against each other.

    Returns
    -------
    first, second : numpy.ndarray
        As for :func:`eig2`, of the broadcast shape.
    """
    a, b, c, d = np.broadcast_arrays(*(np.asarray(e) for e in (a, b, c, d)))
    if any(e.dtype.kind not in "iufc" for e in (a, b, c, d)):
        raise ParameterError("the entries a, b, c, d must be numeric arrays")
    mags = [np.abs(e) for e in (a, b, c, d)]
    big = float(np.max([m.max(initial=0.0) for m in mags])) if a.size else 0.0
    if not math.isfinite(big):
        # A NaN or infinite entry decides nothing (its matrix's eigenvalues are NaN or
        # infinite whatever is done), wherever it stands: the finite entries decide
        # whether to rescale, and an infinite one cannot make the rescaling recurse.
        mags = [np.where(np.isfinite(m), m, 0.0) for m in mags]
        big = float(np.max([m.max(initial=0.0) for m in mags]))
    if big > _SCALE_ABOVE or 0.0 < big < _SCALE_BELOW:
        # Extreme magnitudes: the squares below would overflow (or underflow).  Scale each
        # matrix by a power of two (exact) and scale the eigenvalues back.
        m = np.maximum(np.maximum(mags[0], mags[1]), np.maximum(mags[2], mags[3]))
        e = np.frexp(np.where(m > 0, m, 1.0))[1] - 1
        down = np.ldexp(1.0, -e)
        first, second = eig2_entries(a * down, b * down, c * down, d * down)
        back = np.ldexp(1.0, e)
        return first * back, second * back
    half_tr = 0.5 * (a + d)
    disc = (0.5 * (a - d)) ** 2 + b * c
    if np.result_type(a, b, c, d).kind != "c" and np.all(disc >= 0):
        # Every eigenvalue real: the same values as the complex branch, in real arithmetic
        # (half the cost on the 10^6-point grids of Fig. 4).
        root = np.sqrt(disc)
        lam1, lam2 = half_tr + root, half_tr - root
        swap = np.abs(lam2 - a) < np.abs(lam1 - a)
        return np.where(swap, lam2, lam1), np.where(swap, lam1, lam2)
    root = np.sqrt(disc + 0j)
    lam1, lam2 = half_tr + root, half_tr - root
    swap = np.abs(lam2 - a) < np.abs(lam1 - a)
    first = np.where(swap, lam2, lam1)
    second = np.where(swap, lam1, lam2)
    if np.all(np.abs(first.imag) <= 1e-300) and np.all(np.abs(second.imag) <= 1e-300):
        return first.real, second.real
    return first, second


#: Paper names of the two eigenvalues of each reduced block, in :func:`eig2` order
#: (the in-plane blocks are lower triangular in (theta~, phi~) without couplings, the
#: normal block upper triangular).
BRANCHES = {"x": ("A_T", "A_R3"), "y": ("A_T", "A_R3"), "z": ("A_R", "A_T3")}
HOOK = "kappa/k_F"


@shared_parameters(
    "N:scalar", "flagellum:scalar", "kappa:scalar", "omega0:scalar", "body")
def labelled_spectrum(
    N: int,
    flagellum: FlagellumConstants,
    kappa: float,
    omega0: float,
    body: BodyDrag | None = None,
) -> list[tuple[complex, str, str | None]]:
    r"""All :math:`2N` eigenvalues with the paper's name and axis of each.

    Six entries (four for N = 2, where the x block vanishes) come from the three
    reduced blocks of :func:`reduced_matrices` (couplings kept), the other
    :math:`2N-6` are :math:`\kappa/k_F` (Theorem 4.1, Theorem 5.1).

    Parameters
    ----------

    Returns
    -------
    list of tuple of (complex, str, str or None)
        ``(eigenvalue, name, axis)`` sorted by decreasing real part (then imaginary
        part); ``name`` is one of ``A_T, A_R3, A_T3, A_R`` (the branch that reduces to
        that closed form when the couplings vanish, :data:`BRANCHES`) or
        ``"kappa/k_F"`` (:data:`HOOK`) for the hook modes, whose axis is ``None``.
    """
    p = PolygonCell(N, flagellum, kappa, omega0=omega0, body=body)
    N, flagellum, kappa, omega0 = p.N, p.flagellum, p.kappa, p.omega0
    J = reduced_matrices(N, flagellum, kappa, omega0, p.body)
    axes = ("y", "z") if N == 2 else AXES
    out: list[tuple[complex, str, str | None]] = []
    for axis in axes:
        l1, l2 = eig2(J[axis])
        out += [(complex(l1), BRANCHES[axis][0], axis), (complex(l2), BRANCHES[axis][1], axis)]
    out += [(complex(kappa / flagellum.k_F), HOOK, None)] * max(0, 2 * N - 6)
    require_finite_result("the spectrum", [v for v, _, _ in out], kappa=kappa, omega0=omega0)
    out.sort(key=lambda item: (-item[0].real, -item[0].imag))
    return out


@shared_parameters(
    "N:scalar", "flagellum:scalar", "kappa:scalar", "omega0:scalar", "body")
def structured_spectrum(
    N: int,
    flagellum: FlagellumConstants,
    kappa: float,
    omega0: float,
    body: BodyDrag | None = None,
) -> np.ndarray:
    r"""All :math:`2N` eigenvalues of the regular polygon in O(N), sorted by decreasing real part.

    Six (four for N = 2) come from the three reduced blocks; the other :math:`2N-6` are
    :math:`\kappa/k_F` (Theorem 4.1, Theorem 5.1).  The values of
    :func:`labelled_spectrum` without their labels.

    Parameters
    ----------

    Returns
    -------
    numpy.ndarray, shape (2N,)
        The eigenvalues; real dtype when all are real, complex otherwise.
    """
    out = np.array([value for value, _, _ in labelled_spectrum(N, flagellum, kappa, omega0, body)])
    return out.real if np.all(out.imag == 0) else out


@shared_parameters("N:scalar")
def polygon_modes(N: int) -> dict[str, np.ndarray]:
    r"""Angle patterns of the symmetry-adapted combinations, shape (N,) each.

    A block eigenvector :math:`(\tilde\theta_j, \tilde\phi_j) = (\alpha, \beta)` is the
    full mode :math:`\theta_i = \alpha\,p_j(\Theta_i)/S_j`, :math:`\phi_i =
    \beta\,p_j(\Theta_i)/S_j` with :math:`p_x = \sin`, :math:`p_y = \cos`, :math:`p_z = 1`.

    Parameters
    ----------

    Returns
    -------
    dict of str to numpy.ndarray
        ``{"x": sin(Theta_i), "y": cos(Theta_i), "z": ones}``, each of shape (N,), with
        :math:`\Theta_i = 2\pi(i-1)/N`.
    """
    Th = polygon_angles(N)
    return {"x": np.sin(Th), "y": np.cos(Th), "z": np.ones(N)}
