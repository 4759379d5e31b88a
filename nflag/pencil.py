r"""Stability of a Jacobian affine in the drive, :math:`J(\omega_0) = J_0 + \omega_0 J_1`.

The linearised hook-angle dynamics is affine in the rotation rate whenever the
resistance does not depend on the drive: the first-principles polygon with unequal
flagella (:mod:`nflag.model.unequal`), the wall's coupled in-plane block
(:mod:`nflag.polygon.wall`) and the whole-cell Stokeslet linearisation
(:mod:`nflag.stokeslets.stability`).  Two exact searches then replace any scan in
:math:`\omega_0`:

* a real eigenvalue passes through zero where :math:`\det J(\omega_0) = 0`: at the finite
  real eigenvalues of the pencil :math:`(J_0, -J_1)` (QZ, in homogeneous form so that an
  infinite eigenvalue is never divided out), :func:`pencil_crossings`;
* a complex pair crosses the imaginary axis where two eigenvalues sum to zero: at the
  eigenvalues of the pencil of the bialternate products
  :math:`(2J_0\odot I, -2J_1\odot I)` (Guckenheimer, Myers & Sturmfels 1997, whose
  product has the sums :math:`\lambda_i + \lambda_j`, :math:`i<j`, as eigenvalues),
  :func:`bialternate`.

Between consecutive candidates the number of eigenvalues with positive real part is
constant, so :func:`first_onset` evaluates it at the midpoints only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg

__all__ = ["REAL_TOL", "PencilOnset", "bialternate", "first_onset", "pencil_crossings"]

#: A pencil eigenvalue counts as real when its imaginary part is below this fraction of
#: its modulus; as finite when :math:`|\beta|` exceeds this fraction of :math:`|\alpha|`.
REAL_TOL = 1e-8


def pencil_crossings(J0: np.ndarray, J1: np.ndarray, real_tol: float = REAL_TOL) -> np.ndarray:
    r"""Every :math:`\omega_0 > 0` at which :math:`J_0 + \omega_0 J_1` has a zero eigenvalue.

    Parameters
    ----------
    J0, J1 : numpy.ndarray, shape (n, n)
        The parts of a Jacobian affine in the drive.
    real_tol : float, optional
        An eigenvalue counts as real when its imaginary part is at most this fraction of
        its modulus (default :data:`REAL_TOL`; a discretisation that breaks a symmetry
        needs its own defect here).

    Returns
    -------
    numpy.ndarray
        The real parts of those eigenvalues of :math:`(J_0, -J_1)`, ascending.
    """
    alpha, beta = scipy.linalg.eigvals(J0, -J1, homogeneous_eigvals=True)
    finite = np.abs(beta) > REAL_TOL * np.abs(alpha)
    w = alpha[finite] / beta[finite]
    real = np.abs(w.imag) <= real_tol * np.abs(w)
    return np.sort(w.real[real & (w.real > 0)])


def bialternate(M: np.ndarray) -> np.ndarray:
    r"""The bialternate product :math:`2M\odot I` of a square matrix.

    Parameters
    ----------
    M : numpy.ndarray, shape (n, n)

    Returns
    -------
    numpy.ndarray, shape (n(n-1)/2, n(n-1)/2)
        Rows and columns indexed by the pairs :math:`(p, q)`, :math:`p > q`, in the
        order of ``numpy.tril_indices(n, -1)``;
        :math:`(2M\odot I)_{(p,q),(r,s)} = m_{pr}\delta_{qs} - m_{ps}\delta_{qr}
        + m_{qs}\delta_{pr} - m_{qr}\delta_{ps}`.  Its eigenvalues are
        :math:`\lambda_i + \lambda_j`, :math:`i < j`, for the eigenvalues
        :math:`\lambda` of ``M``.
    """
    M = np.asarray(M)
    n = M.shape[0]
    p, q = np.tril_indices(n, -1)
    P, Q = p[:, None], q[:, None]
    R, S = p[None, :], q[None, :]
    # The deltas as boolean masks, the four terms of the definition vectorised.
    return (np.where(Q == S, M[P, R], 0.0) - np.where(Q == R, M[P, S], 0.0)
            + np.where(P == R, M[Q, S], 0.0) - np.where(P == S, M[Q, R], 0.0))


@dataclass(frozen=True)
class PencilOnset:
    r"""The first loss of stability of :math:`J_0 + \omega_0 J_1` for :math:`\omega_0 > 0`.

    One dense system (any size), found from the pencils; the polygon's :math:`2\times2`
    blocks, entry by entry over a grid, have :class:`nflag.polygon.affine.AffineOnset`.

    Attributes
    ----------
    omega0 : float or None
        The smallest :math:`\omega_0 > 0` beyond which an eigenvalue has a positive real
        part (``None``: stable for every :math:`\omega_0 > 0`).
    oscillatory : bool
        ``True`` for a complex pair through the imaginary axis (a Hopf onset).
    frequency : float
        :math:`|\operatorname{Im}\lambda|` of the crossing eigenvalue (0 for a real one).
    index : int
        Position of the crossing eigenvalue in ``numpy.linalg.eig`` of
        :math:`J(\omega_0)` at the onset (-1 when there is none).
    """

    omega0: float | None
    oscillatory: bool
    frequency: float
    index: int


def first_onset(J0: np.ndarray, J1: np.ndarray, real_tol: float = REAL_TOL) -> PencilOnset:
    r"""The first onset of instability of :math:`J_0 + \omega_0 J_1`, real or oscillatory.

    Parameters
    ----------
    J0, J1 : numpy.ndarray, shape (n, n)
        :math:`J_0` stable (every eigenvalue with negative real part).
    real_tol : float, optional
        As for :func:`pencil_crossings`; also the fraction of the spectral radius below
        which an imaginary part counts as zero at the onset.

    Returns
    -------
    PencilOnset

    Raises
    ------
    ValueError
        If :math:`J_0` itself is not stable.
    """
    J0, J1 = np.asarray(J0, dtype=float), np.asarray(J1, dtype=float)
    lam0 = np.linalg.eigvals(J0)
    if lam0.real.max() >= 0:
        raise ValueError("J0 must be stable: the onset is sought from a stable state")
    candidates = np.concatenate([pencil_crossings(J0, J1, real_tol),
                                 pencil_crossings(bialternate(J0), bialternate(J1), real_tol)])
    candidates = np.unique(candidates)
    if candidates.size == 0:
        return PencilOnset(None, False, 0.0, -1)
    # Midpoints between consecutive candidates, and one beyond the last.
    probes = np.append(0.5 * (candidates[1:] + candidates[:-1]), 2.0 * candidates[-1])
    for w, probe in zip(candidates, probes, strict=True):
        if np.linalg.eigvals(J0 + probe * J1).real.max() <= 0:
            continue
        lam = np.linalg.eigvals(J0 + w * J1)
        k = int(np.argmin(np.abs(lam.real)))
        rho = float(np.abs(lam).max())
        oscillatory = abs(lam[k].imag) > real_tol * rho
        return PencilOnset(float(w), bool(oscillatory),
                           abs(float(lam[k].imag)) if oscillatory else 0.0, k)
    return PencilOnset(None, False, 0.0, -1)
