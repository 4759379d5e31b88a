r"""How two versions of the linear problem of Section II C differ: where, and what it does
to the stability.

The linear problem :math:`\mathcal A\boldsymbol\Phi = \mathcal B\boldsymbol q` (eqs. (29)-(30),
labels eq:90c, eq:90c2) has the unknowns :math:`\boldsymbol\Phi = (\boldsymbol U,
\boldsymbol\Omega, \dot\theta_1, \dots, \dot\theta_N, \dot\phi_1, \dots, \dot\phi_N)` and
its stability is the spectrum of the Jacobian :math:`J = [\mathcal A^{-1}\mathsf
B]_{\dot q}` (:func:`nflag.model.linear.jacobian_from_system`).  Comparing a matrix
typed from the paper (eq. (31), label eq:75) with the first-principles one asks two
things: which entries differ (:func:`differing_entries`, named by
:func:`unknown_labels`) and how far the eigenvalues move (:func:`spectrum_shift`).
Differences are measured as in :mod:`nflag.compare`: relative to the largest entry.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from nflag.compare import relative_error
from nflag.model.linear import jacobian_from_system
from nflag.validation import ParameterError

__all__ = ["differing_entries", "spectrum_shift", "unknown_labels"]


def unknown_labels(N: int) -> list[str]:
    r"""LaTeX names of the :math:`2N + 6` unknowns in the paper's order.

    ``U_x, U_y, U_z, \Omega_x, \Omega_y, \Omega_z, \theta_1 .. \theta_N, \phi_1 .. \phi_N``
    (the rows follow the same order: force, torque, the hook balances in
    :math:`\theta` and in :math:`\phi`).

    Parameters
    ----------
    N : int
        Number of flagella, :math:`N \ge 2` (an ``int`` or NumPy integer, not a bool).

    Returns
    -------
    list of str
        The :math:`2N + 6` names, without ``$`` delimiters: ``"U_x"``, ..., ``r"\Omega_z"``,
        then ``r"\theta_{1}"``, ..., ``r"\theta_{N}"``, ``r"\phi_{1}"``, ...,
        ``r"\phi_{N}"``.  Entry ``k`` names row and column ``k`` of :math:`\mathcal A`
        (an angle's name standing for its rate :math:`\dot\theta_i`, :math:`\dot\phi_i`
        among the unknowns) and, from entry 6 on, column ``k - 6`` of :math:`\mathcal B`.

    Raises
    ------
    ParameterError
        If ``N`` is not an integer ``>= 2``.
    """
    if isinstance(N, bool) or not isinstance(N, int | np.integer) or N < 2:
        raise ParameterError(f"N must be an integer >= 2, got {N!r}")
    return (["U_x", "U_y", "U_z", r"\Omega_x", r"\Omega_y", r"\Omega_z"]
            + [rf"\theta_{{{k + 1}}}" for k in range(N)] + [rf"\phi_{{{k + 1}}}" for k in range(N)])


def differing_entries(M: Any, reference: Any, rtol: float = 1e-9) -> np.ndarray:
    r"""The entries where ``M`` and ``reference`` differ by more than ``rtol`` of the
    largest entry of ``reference``, largest difference first.

    Parameters
    ----------
    M, reference : array_like, same 2-d shape
    rtol : float
        Positive; differences below :math:`\mathrm{rtol}\,\max|\mathrm{reference}|` are
        round-off.

    Returns
    -------
    numpy.ndarray, shape (n, 2)
        (row, column) of each differing entry, sorted by decreasing :math:`|M - \mathrm{ref}|`.

    Raises
    ------
    ParameterError
        If the shapes differ, ``rtol`` is not positive, or ``reference`` is zero.
    """
    M, ref = np.asarray(M), np.asarray(reference)
    if M.shape != ref.shape or M.ndim != 2:
        raise ParameterError(
            f"M and reference must be 2-d of one shape, got {M.shape}, {ref.shape}"
        )
    if not (isinstance(rtol, float | int) and rtol > 0):
        raise ParameterError(f"rtol must be a positive number, got {rtol!r}")
    scale = float(np.abs(ref).max(initial=0.0))
    if scale == 0.0:
        raise ParameterError("differing_entries: the reference is zero everywhere (no scale)")
    d = np.abs(M - ref)
    idx = np.argwhere(d > rtol * scale)
    return idx[np.argsort(-d[tuple(idx.T)], kind="stable")] if len(idx) else idx.reshape(0, 2)


def spectrum_shift(A: Any, B: Any, A_ref: Any, B_ref: Any) -> float:
    r"""How far the eigenvalues of :math:`J = [\mathcal A^{-1}\mathcal B]_{\dot q}` move
    from those of the reference system: the largest shift of the sorted spectra relative
    to the largest reference eigenvalue (:func:`nflag.compare.relative_error`).

    Parameters
    ----------
    A, B, A_ref, B_ref : array_like
        Two linear problems of one size :math:`2N + 6` (:math:`\mathcal B` with the
        :math:`2N` angle columns).

    Returns
    -------
    float
    """
    e1 = np.sort_complex(np.linalg.eigvals(jacobian_from_system(np.asarray(A), np.asarray(B))))
    e0 = np.sort_complex(np.linalg.eigvals(jacobian_from_system(np.asarray(A_ref),
                                                                np.asarray(B_ref))))
    return relative_error(e1, e0)
