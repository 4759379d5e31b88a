r"""The regular polygon with a body that couples translation and rotation (a wall).

Near a plane wall normal to the cell's symmetry axis :math:`e_z`
(:mod:`nflag.physical.wall`) the body's resistance is a tensor: in-plane and normal
drags differ (:math:`C_{D,1} = C_{D,2} \ne C_{D,3}`, :math:`C_{R,1} = C_{R,2} \ne
C_{R,3}`), which the per-axis sums of :func:`nflag.polygon.symmetry.drag_sums` carry
unchanged, and parallel translation couples to rotation about the perpendicular
in-plane axis,

.. math:: F \mathrel{+}= B\Omega,\quad T \mathrel{+}= B^T U,\qquad
          B = b\,(e_x e_y^T - e_y e_x^T).

Which blocks stay decoupled
---------------------------
The three axis blocks of :mod:`nflag.polygon.symmetry` have unknowns
:math:`(U_j, \Omega_j, \dot{\tilde\theta}_j, \dot{\tilde\phi}_j)`.  :math:`B` adds
:math:`b\,\Omega_y` to the x force row, :math:`-b\,U_y` to the x torque row,
:math:`-b\,\Omega_x` to the y force row and :math:`b\,U_x` to the y torque row: it ties
the **x and y blocks** into one :math:`8\times8` system (:func:`in_plane_system`,
reduced to a :math:`4\times4` matrix of the in-plane angles, :func:`in_plane_matrix`),
and leaves the **z block** (normal translation :math:`U_z`, spin :math:`\Omega_z`)
and the :math:`2N-6` hook modes untouched.  So the thresholds of the normal branches
:math:`\omega_{0T3}, \omega_{0R}` are still those of the z block, with the wall's
:math:`C_{D,3}, C_{R,3}`; the in-plane ones must be found from the coupled system.

For :math:`N \ge 3` the polygon's rotation by :math:`2\pi/N` acts on every in-plane
pair as a rotation, so the coupled system is complex-linear (:math:`x + iy`): its
:math:`4\times4` matrix is a :math:`2\times2` complex matrix, whose eigenvalues the
real matrix shows each with its conjugate.  Without chirality (:math:`k_D = 0`) a
reflection in a plane containing :math:`e_z` maps the cell, the wall and the drive
(which enters only as the force :math:`K_T\omega_0` and torque :math:`K_F\omega_0`) to
themselves, which makes that complex matrix real: the in-plane eigenvalues stay real
and doubly degenerate, and the thresholds are real zero crossings as in the bulk.
With :math:`k_D \ne 0` *and* a coupling the degenerate pairs split into complex pairs:
**the in-plane onsets become oscillatory** (a tilt pattern turning about the wall
normal), at a small frequency.  :func:`critical_rates` finds both kinds exactly:
the rates :math:`\omega_0` at which two eigenvalues of
:math:`J(\omega_0) = J_0 + \omega_0 J_1` sum to zero are the generalised eigenvalues
of the bialternate products :math:`(2J_0\odot I, -2J_1\odot I)` (affine in
:math:`\omega_0` as :math:`J` is); those at which a pair sits on the imaginary axis are
the onsets (a single real eigenvalue through zero, a generalised eigenvalue of
:math:`(J_0, -J_1)`, is kept as a candidate too).
Without coupling they reduce to the real zero crossings of
:func:`nflag.polygon.closed_form.critical_rates` (``model="exact"``), each doubly
degenerate.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from nflag._docs import shared_parameters
from nflag.constants import BodyDrag, FlagellumConstants
from nflag.pencil import bialternate
from nflag.polygon.closed_form import critical_rates as block_critical_rates
from nflag.polygon.symmetry import block_systems, reduced_matrices
from nflag.polygon_cell import PolygonCell
from nflag.validation import ParameterError, require_body, require_integer

__all__ = [
    "critical_rates",
    "diagonal_part",
    "in_plane_matrix",
    "in_plane_system",
    "spectrum",
]

#: Indices of (U_x, Omega_x, U_y, Omega_y) in the 8 unknowns of :func:`in_plane_system`.
_UX, _OX, _UY, _OY = 0, 1, 4, 5


def diagonal_part(body: BodyDrag | None) -> BodyDrag:
    """The body without its coupling (the per-axis drag the symmetry blocks take)."""
    body = require_body(body)
    return BodyDrag(C_D=body.C_D, C_R=body.C_R)


def _in_plane_coupling(body: BodyDrag) -> np.ndarray:
    B = body.coupling
    if np.any(B[2, :] != 0) or np.any(B[:, 2] != 0):
        raise ParameterError(
            "body coupling C_C must act in the flagellar plane only (wall normal along "
            f"e_z: row and column z zero), got {body.C_C!r}")
    return B


def _cell(N: Any, flagellum: Any, kappa: Any, body: Any, omega0: Any = None) -> PolygonCell:
    # PolygonCell holds the arguments' ranges; this module adds N >= 3 and a coupling
    # in the flagellar plane only.
    cell = PolygonCell(require_integer("N", N, 3), flagellum, kappa, omega0=omega0, body=body)
    _in_plane_coupling(cell.body)
    return cell


@shared_parameters("N:in-plane", "flagellum:scalar", "kappa:scalar", "omega0:scalar",
                   "body:wall")
def in_plane_system(
    N: int, flagellum: FlagellumConstants, kappa: float, omega0: float,
    body: BodyDrag | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    r"""The coupled :math:`8\times8` in-plane system :math:`(\mathsf{A}, \mathsf{G})`.

    Unknowns :math:`(U_x, \Omega_x, \dot{\tilde\theta}_1, \dot{\tilde\phi}_1, U_y,
    \Omega_y, \dot{\tilde\theta}_2, \dot{\tilde\phi}_2)`, angles
    :math:`(\tilde\theta_1, \tilde\phi_1, \tilde\theta_2, \tilde\phi_2)`: the x and y
    blocks of :func:`nflag.polygon.symmetry.block_systems` on the diagonal (with the
    diagonal part of the body drag), the body coupling :math:`B` off it: force row
    :math:`i` gains :math:`B_{ij}\Omega_j`, torque row :math:`i` gains
    :math:`B_{ji}U_j` (module docstring).

    Parameters
    ----------

    Returns
    -------
    A : numpy.ndarray, shape (8, 8)
    G : numpy.ndarray, shape (8, 4)
    """
    c = _cell(N, flagellum, kappa, body, omega0)
    B = c.body.coupling
    blocks = block_systems(c.N, c.flagellum, c.kappa, c.omega0, diagonal_part(c.body))
    A = np.zeros((8, 8))
    G = np.zeros((8, 4))
    for k, axis in enumerate(("x", "y")):
        Aj, Gj = blocks[axis]
        A[4 * k:4 * k + 4, 4 * k:4 * k + 4] = Aj
        G[4 * k:4 * k + 4, 2 * k:2 * k + 2] = Gj
    U, Om = (_UX, _UY), (_OX, _OY)
    for i in range(2):
        for j in range(2):
            A[U[i], Om[j]] += B[i, j]   # force row i: B_ij Omega_j
            A[Om[i], U[j]] += B[j, i]   # torque row i: (B^T U)_i
    return A, G


@shared_parameters("N:in-plane", "flagellum:scalar", "kappa:scalar", "omega0:scalar",
                   "body:wall")
def in_plane_matrix(
    N: int, flagellum: FlagellumConstants, kappa: float, omega0: float,
    body: BodyDrag | None = None,
) -> np.ndarray:
    r"""The :math:`4\times4` matrix :math:`d(\tilde\theta_1, \tilde\phi_1, \tilde\theta_2,
    \tilde\phi_2)/dt = J(\ldots)`: the angle-rate rows of :math:`\mathsf{A}^{-1}\mathsf{G}`
    (:func:`in_plane_system`).

    Parameters
    ----------

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        Rates in the inverse time unit of :math:`\kappa`.
    """
    A, G = in_plane_system(N, flagellum, kappa, omega0, body)
    return np.linalg.solve(A, G)[[2, 3, 6, 7], :]


@shared_parameters("N:in-plane", "flagellum:scalar", "kappa:scalar", "omega0:scalar",
                   "body:wall")
def spectrum(
    N: int, flagellum: FlagellumConstants, kappa: float, omega0: float,
    body: BodyDrag | None = None,
) -> np.ndarray:
    r"""All :math:`2N` eigenvalues of the polygon with a (possibly coupled) body in O(N).

    Four from the coupled in-plane matrix (:func:`in_plane_matrix`), two from the z block
    of :func:`nflag.polygon.symmetry.reduced_matrices` (untouched by an in-plane
    coupling) and :math:`2N-6` hook rates :math:`\kappa/k_F`.

    Parameters
    ----------

    Returns
    -------
    numpy.ndarray, shape (2N,)
        Complex eigenvalues sorted by decreasing real part, then imaginary part.
    """
    c = _cell(N, flagellum, kappa, body, omega0)
    J = in_plane_matrix(c.N, c.flagellum, c.kappa, c.omega0, c.body)
    Jz = reduced_matrices(c.N, c.flagellum, c.kappa, c.omega0, diagonal_part(c.body))["z"]
    values = np.concatenate([np.linalg.eigvals(J), np.linalg.eigvals(Jz),
                             np.full(2 * c.N - 6, c.kappa / c.flagellum.k_F)]).astype(complex)
    return values[np.lexsort((-values.imag, -values.real))]


@shared_parameters("N:in-plane", "flagellum:scalar", "kappa:scalar", "body:wall")
def critical_rates(
    N: int, flagellum: FlagellumConstants, kappa: float, body: BodyDrag | None = None,
) -> dict[str, Any]:
    r"""The critical rates of the four branches with a wall's body tensor.

    No drive is given: the drive is what is found.  The normal branches (z block,
    untouched by an in-plane coupling) are the real zero crossings of
    :func:`nflag.polygon.closed_form.critical_rates` (``model="exact"``) with the
    diagonal part of the body.  The in-plane branches are the rates at which the
    coupled in-plane matrix (:func:`in_plane_matrix`) has an eigenvalue on the
    imaginary axis (module docstring): without coupling its real zero crossings, the
    exact :math:`\omega_{0T}, \omega_{0R3}`; with coupling the onsets of complex pairs.

    Parameters
    ----------

    Returns
    -------
    dict
        ``omega0T``, ``omega0T3``, ``omega0R``, ``omega0R3``: signed critical rates
        (nondimensional, floats; the in-plane pair named by continuity with the
        uncoupled branches: the smaller magnitude is ``omega0T`` when it is so
        without coupling); ``in_plane_frequency``: the imaginary parts
        :math:`|\operatorname{Im}\lambda|` at the two in-plane onsets (0 for a real
        crossing), keyed like the rates.

    Raises
    ------
    ParameterError
        If an argument is out of range, or the in-plane system has not two onsets.
    """
    c = _cell(N, flagellum, kappa, body)
    N, f, kappa, body = c.N, c.flagellum, c.kappa, c.body
    diag = diagonal_part(body)
    bulk = block_critical_rates(N, f, kappa, diag, model="exact")
    out: dict[str, Any] = {k: float(np.real(bulk[k])) for k in ("omega0T3", "omega0R")}
    J0 = in_plane_matrix(N, f, kappa, 0.0, body)
    J1 = in_plane_matrix(N, f, kappa, 1.0, body) - J0
    from scipy.linalg import eigvals

    # A real eigenvalue through zero: det(J0 + w J1) = 0; a pair through the imaginary
    # axis (or a degenerate pair through zero): an eigenvalue of the bialternate pencil.
    candidates = np.concatenate([eigvals(J0, -J1),
                                 eigvals(bialternate(J0), -bialternate(J1))])
    scale = float(np.abs(J0).max() + np.abs(J1).max())
    onsets: list[tuple[float, float]] = []
    for w in candidates:
        if not np.isfinite(w) or abs(w.imag) > 1e-8 * max(abs(w), 1.0):
            continue
        w = float(w.real)
        lam = np.linalg.eigvals(J0 + w * J1)
        # A pair sums to zero; an onset only if it sits on the imaginary axis (not a
        # real pair +-r): tolerance scaled to the matrix at that drive.
        k = int(np.argmin(np.abs(lam.real)))
        if abs(lam[k].real) <= 1e-7 * scale * max(1.0, abs(w)):
            onsets.append((w, abs(float(lam[k].imag))))
    onsets = _distinct(onsets, scale)
    if len(onsets) != 2:
        raise ParameterError(
            f"the in-plane system has {len(onsets)} onsets, expected 2 (body {body!r})")
    # Order by magnitude as the uncoupled branches are ordered.
    ref = sorted(("omega0T", "omega0R3"), key=lambda k: abs(complex(bulk[k])))
    onsets.sort(key=lambda o: abs(o[0]))
    freq = {}
    for name, (w, y) in zip(ref, onsets, strict=True):
        out[name] = w
        freq[name] = y
    result = {k: out[k] for k in ("omega0T", "omega0T3", "omega0R", "omega0R3")}
    result["in_plane_frequency"] = freq
    return result


def _distinct(onsets: list[tuple[float, float]], scale: float) -> list[tuple[float, float]]:
    """Merge onsets that are the same rate counted twice (degenerate pairs)."""
    out: list[tuple[float, float]] = []
    for w, y in sorted(onsets):
        if out and abs(w - out[-1][0]) <= 1e-6 * max(abs(w), 1.0):
            continue
        out.append((w, y))
    return out
