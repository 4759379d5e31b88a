r"""Eigenmodes of the linearised problem and the rigid-body motion each one carries.

An eigenvector :math:`v` of :math:`J` is a pattern of hook angles; the linearised balance
maps it to a body velocity :math:`(U, \Omega) = [\mathcal{A}^{-1}\mathcal{B}v]_{1..6}`
(eq. (29) (label eq:90c)).  A mode is classified by that motion:

* ``"none"``: no force or torque (the :math:`2N-6` modes at :math:`\kappa/k_F`, Theorem 4.1);
* ``"rotation"``: pure rotation (:math:`U = 0`), e.g. the :math:`A_R, A_{R3}` modes;
* ``"translation"``: pure translation (:math:`\Omega = 0`);
* ``"translation+rotation"``: both (the :math:`A_T` modes with :math:`K_F \ne 0`, and
  every rigid-body mode once :math:`k_D \ne 0`, Section 5, or once the :math:`K_T`
  couplings :math:`C_{C1}, C_{C2}` of eqs. (78)-(79) (keys Eq:ch02+1, Eq:ch02+2) are kept).

Magnitudes alone do not say which of the paper's branches a mode belongs to (the
:math:`A_T` mode of an *E. coli*-like helix rotates more than it translates), so for the
regular polygon each mode also carries the paper's ``label`` (``A_T``, ``A_R3``,
``A_T3``, ``A_R`` or ``kappa/k_F``) by matching its eigenvalue to
:func:`nflag.polygon.symmetry.labelled_spectrum`.

``axis`` is ``"z"`` (normal to the plane of the flagella) or ``"in-plane"``: the x and y
modes are degenerate for N >= 3, so only their plane is meaningful.

Which function gives which modes:

* :func:`modes` -- every mode of a rotation-driven :class:`~nflag.model.linear.LinearSystem`
  (the :math:`(2N+6)` system in the ordering of eq:90c, e.g. of a printed matrix);
* :func:`cell_modes` -- every mode of any :class:`~nflag.model.cell.Cell`, rotation or
  torque drive, linearised about its rest frames (:func:`nflag.model.linear.linearise`);
  :meth:`nflag.polygon_cell.PolygonCell.modes` calls one of the two, with the branch
  names for a rotation drive;
* :func:`nflag.model.dynamics.leading_mode` -- only the leading eigenpair, as an angle
  pattern to start a nonlinear run from (:func:`sorted_eigenpairs`, the same order and
  phase as here);
* the analytic side has no eigenvectors of the full problem: the regular polygon's
  :func:`nflag.polygon.symmetry.labelled_spectrum` gives the :math:`2N` eigenvalues with
  their names in O(N), and :func:`nflag.polygon.symmetry.polygon_modes` the angle patterns
  :math:`p_j(\Theta_i)` that lift a block's eigenvector to a full mode (the block
  eigenvectors of the paper's printed pairs are :func:`nflag.paper.polygon_blocks.block_modes`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from nflag._docs import shared_parameters
from nflag.compare import is_real
from nflag.model.cell import Cell
from nflag.model.linear import LinearSystem, linearise

__all__ = ["Mode", "cell_modes", "classify", "modes", "sorted_eigenpairs"]


@dataclass(frozen=True, eq=False)
class Mode:
    """One eigenmode: eigenvalue, angle pattern and the rigid-body motion it drives."""

    eigenvalue: complex
    vector: np.ndarray
    U: np.ndarray
    Omega: np.ndarray
    kind: str
    axis: str | None
    label: str | None = None

    @property
    def translation_per_rotation(self) -> float:
        r""":math:`|U| / |\Omega|` (inf for a pure translation, nan for ``kind == "none"``)."""
        u, o = float(np.linalg.norm(self.U)), float(np.linalg.norm(self.Omega))
        if self.kind == "none":
            return float("nan")
        return u / o if o > 0 else float("inf")


def classify(
    U: np.ndarray, Omega: np.ndarray, scale: float, pure_tol: float = 1e-7
) -> tuple[str, str | None]:
    r"""Kind and axis of a motion ``(U, Omega)``.

    Parameters
    ----------
    U, Omega : array_like, shape (3,)
        Body velocity and angular velocity (body-frame components, nondimensional).
    scale : float
        The size of the motion a unit angle pattern typically drives; a motion with
        :math:`|U| + |\Omega| \le 10^{-9}` ``scale`` is ``"none"``.
    pure_tol : float, optional
        A part (translation or rotation) below ``pure_tol`` times the other is absent
        (default 1e-7).

    Returns
    -------
    kind : str
        ``"none"``, ``"rotation"``, ``"translation"`` or ``"translation+rotation"``.
    axis : str or None
        ``"z"`` if the larger of :math:`|U|, |\Omega|` has a z component of at least
        half its norm, else ``"in-plane"``; ``None`` when ``kind == "none"``.
    """
    U = np.abs(np.asarray(U))
    O = np.abs(np.asarray(Omega))
    u, o = float(np.linalg.norm(U)), float(np.linalg.norm(O))
    if u + o <= 1e-9 * scale:
        return "none", None
    if u <= pure_tol * o:
        kind = "rotation"
    elif o <= pure_tol * u:
        kind = "translation"
    else:
        kind = "translation+rotation"
    main = U if u >= o else O
    axis = "z" if main[2] >= 0.5 * np.linalg.norm(main) else "in-plane"
    return kind, axis


def _eigenspace_basis(J: np.ndarray, value: complex, rank: int, tol: float) -> np.ndarray | None:
    r"""An orthonormal real basis of the eigenspace of the real eigenvalue ``value``.

    Taken from the right singular vectors of :math:`J - \lambda 1` (its numerical null
    space), not from the eigenvectors LAPACK returns: those may be nearly parallel for a
    repeated eigenvalue, and which near-parallel pair comes back depends on the BLAS
    kernel.  ``None`` when the null space is smaller than ``rank`` (a defective
    eigenvalue, whose eigenvectors do not span its algebraic multiplicity).
    """
    shifted = J - value.real * np.eye(J.shape[0])
    _, sing, vt = np.linalg.svd(shifted)
    if np.count_nonzero(sing <= tol) < rank:
        return None
    return vt[-rank:].T


def _align_degenerate(
    J: np.ndarray, values: np.ndarray, vectors: np.ndarray, response: np.ndarray
) -> np.ndarray:
    """Choose the basis of each degenerate real eigenspace by the motion it carries.

    LAPACK returns an arbitrary basis of a degenerate eigenspace (e.g. A_T and A_T3 for
    N = 2, where a translation can point anywhere in the y-z plane, Section 3; or the
    2N - 6 hook modes at kappa/k_F of Theorem 4.1).  Within an orthonormal basis Q of
    the eigenspace, the singular value decomposition of its motion ``response @ Q``
    separates the patterns that move the body from those that do not (singular values
    below ``1e-9`` of the response norm, the threshold of :func:`classify`); among the
    moving ones, the eigenvectors of the z-share of the (orthonormalised) motion give
    modes of definite axis, z first.  No Gram matrix is inverted: the motion-free
    directions, whose Gram matrix is zero in exact arithmetic, are set apart first.
    """
    out = vectors.copy()
    spectral_radius = float(np.abs(values).max())
    if spectral_radius == 0.0:
        return out
    cluster = 1e-9 * spectral_radius
    # The numerical null space of J - lambda: round-off of order eps * ||J||.
    null_tol = 1e-10 * float(np.linalg.norm(J, 2))
    moving_tol = 1e-9 * float(np.linalg.norm(response, 2))
    n = len(values)
    real = is_real(values, 1e-9)
    start = 0
    while start < n:
        stop = start + 1
        while stop < n and abs(values[stop] - values[start]) <= cluster:
            stop += 1
        rank = stop - start
        if rank > 1 and np.all(real[start:stop]):
            basis = _eigenspace_basis(J, complex(values[start:stop].mean()), rank, null_tol)
            if basis is not None:
                w, s, vt = np.linalg.svd(response @ basis, full_matrices=True)
                moving = int(np.count_nonzero(s > moving_tol))
                directions = vt.T  # (rank, rank): moving directions first
                if moving > 1:
                    # Orthonormal motions w[:, :moving]; their z-share (U_z, Omega_z).
                    wz = w[[2, 5], :moving]
                    _, c = np.linalg.eigh(wz.T @ wz)
                    # Back from unit motions to angle patterns: divide by s > moving_tol.
                    lifted = directions[:, :moving] @ (c[:, ::-1] / s[:moving, None])
                    directions = np.hstack([lifted, directions[:, moving:]])
                patterns = basis @ directions
                patterns /= np.linalg.norm(patterns, axis=0)
                out[:, start:stop] = patterns.astype(out.dtype)
        start = stop
    return out


def _axis_kind(axis: str | None) -> str | None:
    return None if axis is None else ("z" if axis == "z" else "in-plane")


@shared_parameters("labels")
def modes(
    system: LinearSystem, labels: list[tuple[complex, str, str | None]] | None = None
) -> list[Mode]:
    r"""All eigenmodes of ``system``, sorted by decreasing real part of the eigenvalue.

    The modes of :meth:`~nflag.model.linear.LinearSystem.jacobian`, each mapped to its rigid-body
    motion by :meth:`~nflag.model.linear.LinearSystem.rigid_body_response` (eq. (29), label eq:90c).

    Parameters
    ----------
    system : ~nflag.model.linear.LinearSystem
        The linearised balance (:mod:`nflag.model.linear`).
    %(labels)s

    Returns
    -------
    list of Mode
        One :class:`Mode` per eigenvalue of the :math:`2N\times 2N` Jacobian, sorted by
        decreasing real part (then imaginary part): eigenvalue, angle pattern (phase
        fixed so that real modes are real; degenerate real eigenspaces aligned with the
        motion they carry), the body-frame :math:`U, \Omega` it drives, ``kind`` and
        ``axis`` (:func:`classify`) and ``label``.

    Raises
    ------
    ValueError
        If ``labels`` does not have one entry per mode.
    """
    return _modes(system.jacobian(), system.rigid_body_response(), labels)


@shared_parameters("labels")
def cell_modes(
    cell: Cell, labels: list[tuple[complex, str, str | None]] | None = None
) -> list[Mode]:
    r"""Eigenmodes at the rest configuration of any drive (rotation or torque).

    Linearises ``cell`` about its rest frames (:func:`nflag.model.linear.linearise`)
    and returns the modes of that Jacobian, as :func:`modes` does.

    Parameters
    ----------
    cell : Cell
        The cell (any geometry, drive and torque model; nondimensional).
    %(labels)s

    Returns
    -------
    list of Mode
        As :func:`modes`, for the Jacobian of :func:`nflag.model.linear.linearise`.
    """
    J, response = linearise(cell)
    return _modes(J, response, labels)


def sorted_eigenpairs(J: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Eigenvalues of ``J`` by decreasing real part (then imaginary part) and their
    eigenvectors (columns).

    The one ordering of modes in the package: :func:`modes`, :func:`cell_modes` and
    :func:`nflag.model.dynamics.leading_mode` all take it from here.

    Parameters
    ----------
    J : numpy.ndarray, shape (n, n)
        A real square matrix (a Jacobian).

    Returns
    -------
    values : numpy.ndarray, shape (n,)
    vectors : numpy.ndarray, shape (n, n)
        ``vectors[:, k]`` belongs to ``values[k]``.
    """
    values, vectors = np.linalg.eig(J)
    order = np.lexsort((-values.imag, -values.real))
    return values[order], vectors[:, order]


def fix_phase(v: np.ndarray) -> np.ndarray:
    """``v`` times the unit complex number that makes its largest entry real and positive,
    so that the eigenvector of a real eigenvalue comes out real."""
    return v * np.exp(-1j * np.angle(v[np.argmax(np.abs(v))]))


def _modes(
    J: np.ndarray, response: np.ndarray, labels: list[tuple[complex, str, str | None]] | None
) -> list[Mode]:
    values, vectors = sorted_eigenpairs(J)
    vectors = _align_degenerate(J, values, vectors, response)
    scale = float(np.linalg.norm(response, 2))
    out = []
    for k in range(len(values)):
        v = fix_phase(vectors[:, k])
        motion = response @ v
        kind, axis = classify(motion[:3], motion[3:], scale * np.linalg.norm(v))
        out.append(Mode(complex(values[k]), v, motion[:3], motion[3:], kind, axis))
    if labels is not None:
        if len(labels) != len(out):
            raise ValueError(f"{len(labels)} labels for {len(out)} modes")
        free = list(labels)
        named = []
        spread = max(1.0, max(abs(value) for value, _, _ in labels))
        for mode in out:
            dist = [abs(value - mode.eigenvalue) for value, _, _ in free]
            near = [i for i, d in enumerate(dist) if d <= min(dist) + 1e-9 * spread]
            # Degenerate branches (e.g. A_T and A_T3 for N = 2) are told apart by axis.
            want = None if mode.axis is None else ("z" if mode.axis == "z" else "in-plane")
            j = next((i for i in near if _axis_kind(free[i][2]) == want), near[0])
            named.append(Mode(mode.eigenvalue, mode.vector, mode.U, mode.Omega, mode.kind,
                              mode.axis, free.pop(j)[1]))
        out = named
    return out
