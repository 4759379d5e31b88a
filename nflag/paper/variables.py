r"""The paper's variables for N = 2: :math:`\theta_\pm = \theta_1 \pm \theta_2`,
:math:`\phi_\pm = \phi_1 \pm \phi_2` (Section 3, Appendix B) -- the one home of the
:math:`\pm` transform.

The angles of the model are ordered as in eq:90c, :math:`q = (\theta_1, \theta_2,
\phi_1, \phi_2)`.  Two orderings of the :math:`\pm` variables are used:

``"eq81d"``
    :math:`(\theta_+, \phi_+, \phi_-, \theta_-)`, the order of the matrix eq:81d
    (two upper-triangular 2x2 blocks);
``"pairs"``
    :math:`(\theta_+, \phi_+, \theta_-, \phi_-)`, the order of the systems eq:T10a1-eq:T10b2
    and of eq:T11b (the :math:`+` pair, then the :math:`-` pair, each as
    :math:`(\theta, \phi)`).

:data:`PLUS_MINUS` is the 2x2 combination itself (rows :math:`+, -` of the flagella
1, 2), from which both 4x4 matrices are built and which the symbolic derivation uses.
"""

from __future__ import annotations

from typing import Literal

import numpy as np

__all__ = ["ORDERINGS", "PLUS_MINUS", "pm_inverse", "pm_names", "pm_similar", "pm_transform"]

#: :math:`(x_+, x_-) = (x_1 + x_2, x_1 - x_2)`: rows ``+``, ``-``; columns flagella 1, 2.
PLUS_MINUS: tuple[tuple[int, int], tuple[int, int]] = ((1, 1), (1, -1))

Ordering = Literal["eq81d", "pairs"]

#: The rows of each ordering, as (angle family, sign).
ORDERINGS: dict[str, tuple[tuple[str, str], ...]] = {
    "eq81d": (("theta", "+"), ("phi", "+"), ("phi", "-"), ("theta", "-")),
    "pairs": (("theta", "+"), ("phi", "+"), ("theta", "-"), ("phi", "-")),
}


def _ordering(ordering: str) -> tuple[tuple[str, str], ...]:
    if ordering not in ORDERINGS:
        from nflag.validation import ParameterError

        raise ParameterError(f"ordering must be one of {sorted(ORDERINGS)}, got {ordering!r}")
    return ORDERINGS[ordering]


def pm_transform(ordering: Ordering = "eq81d") -> np.ndarray:
    r""":math:`P` with :math:`q' = Pq`, :math:`q = (\theta_1, \theta_2, \phi_1, \phi_2)`:
    rows in the given ordering (module docstring).  A new array each call.

    Parameters
    ----------
    ordering : {"eq81d", "pairs"}, optional
        The order of the rows of :math:`q'`: ``"eq81d"`` (default),
        :math:`(\theta_+, \phi_+, \phi_-, \theta_-)` as in the matrix eq:81d;
        ``"pairs"``, :math:`(\theta_+, \phi_+, \theta_-, \phi_-)`.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        The float matrix :math:`P` of entries 0 and :math:`\pm 1` (rows :data:`PLUS_MINUS`
        placed on the :math:`\theta` or :math:`\phi` columns); its inverse is
        :math:`P^T/2`.  A matrix :math:`J` on :math:`q` becomes :math:`PJP^{-1}` on
        :math:`q'`.

    Raises
    ------
    ParameterError
        If ``ordering`` is not a key of :data:`ORDERINGS`.
    """
    P = np.zeros((4, 4))
    for row, (family, sign) in enumerate(_ordering(ordering)):
        offset = 0 if family == "theta" else 2
        P[row, offset:offset + 2] = PLUS_MINUS[0 if sign == "+" else 1]
    return P


def pm_inverse(ordering: Ordering = "eq81d") -> np.ndarray:
    r""":math:`P^{-1} = P^T/2`, exactly: the rows of :math:`P` are orthogonal, each of
    squared norm 2 (:data:`PLUS_MINUS` is :math:`\sqrt2` times an orthogonal matrix).

    Parameters
    ----------
    ordering : {"eq81d", "pairs"}, optional
        As for :func:`pm_transform`.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        The inverse, entries 0 and :math:`\pm 1/2`, without a numerical inversion.

    Raises
    ------
    ParameterError
        If ``ordering`` is not a key of :data:`ORDERINGS`.
    """
    return pm_transform(ordering).T / 2.0


def pm_similar(J: np.ndarray, ordering: Ordering = "eq81d") -> np.ndarray:
    r"""A matrix :math:`J` on :math:`q` as it acts on :math:`q' = Pq`: :math:`PJP^{-1}`.

    Parameters
    ----------
    J : numpy.ndarray, shape (4, 4)
        A matrix on the angles :math:`q = (\theta_1, \theta_2, \phi_1, \phi_2)`, e.g. a
        Jacobian :math:`dq/dt = Jq`.
    ordering : {"eq81d", "pairs"}, optional
        As for :func:`pm_transform`.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        :math:`PJP^{-1}`, with :math:`P^{-1}` of :func:`pm_inverse`.

    Raises
    ------
    ParameterError
        If ``ordering`` is not a key of :data:`ORDERINGS`.
    """
    return pm_transform(ordering) @ np.asarray(J) @ pm_inverse(ordering)


def pm_names(ordering: Ordering = "eq81d") -> tuple[str, ...]:
    """The row names, e.g. ``("theta+", "phi+", "phi-", "theta-")`` for ``"eq81d"``."""
    return tuple(family + sign for family, sign in _ordering(ordering))
