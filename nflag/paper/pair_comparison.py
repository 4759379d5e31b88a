r"""The pairs of Section IV as printed, as verified, and as the first-principles system has them.

Section IV writes the linear problem of a regular N-polygon of flagella as
:math:`2\times2` pairs
:math:`\mathsf M\,(X, \dot{\tilde a})^T = \mathsf R\,(\tilde\theta_k, \tilde\phi_k)^T`
(eq:130a-eq:132b for N = 3, eq:151a-eq:152b for any N; the pairs themselves are
:mod:`nflag.paper.polygon_blocks`).  This module decides, pair by pair, how the print
compares with the first-principles system of :func:`nflag.model.linear.linear_system`
rewritten in the paper's variables:

* :func:`pair_difference`: the difference of two pairs, matrix and right-hand side each
  by :func:`nflag.compare.symmetric_relative_error`, the larger of the two;
* :func:`check_pairs`: for each printed pair, that difference with the sign of
  :math:`\phi` as the model measures it (towards :math:`+z`, eq:75) and reversed, and the
  growth rate the printed pair implies against the first-principles one;
* :func:`phi_sign`: which sign of :math:`\phi` a printed equation is written for;
* :func:`reduced_differences`: the same question for the reduced matrices eq:131a and
  eq:133 (couplings dropped, as the paper does);
* :func:`pair_latex`: each pair as printed and, where it differs, as verified, in LaTeX
  generated from the ledger's SymPy forms (:mod:`nflag.paper.ledger`), never retyped.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np

from nflag._docs import shared_parameters
from nflag.compare import symmetric_relative_error
from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model.cell import Cell
from nflag.model.linear import LinearSystem, linear_system
from nflag.paper.polygon_blocks import (
    PAIRS,
    Pair,
    adapted_variables,
    pair,
    pair_labels,
    pair_rates,
    printed_pairs,
    printed_reduced,
    reverse_phi,
    transform,
)
from nflag.polygon.symmetry import reduced_matrices
from nflag.validation import ParameterError, require_integer

__all__ = [
    "SIGN_TOLERANCE",
    "PairCheck",
    "adapted_system",
    "check_pairs",
    "pair_difference",
    "pair_latex",
    "phi_sign",
    "reduced_differences",
]

#: Below this difference a printed pair is taken to be the first-principles one: far above
#: the round-off of the transformed system (about :math:`10^{-13}`), far below the O(1)
#: differences that a wrong sign or factor makes.
SIGN_TOLERANCE = 1e-8


def adapted_system(N: int, f: FlagellumConstants, kappa: float, omega0: float,
                   body: BodyDrag | None = None, scheme: str | None = None) -> LinearSystem:
    r"""The first-principles linear system of the regular N-polygon in the paper's variables.

    Parameters
    ----------
    N : int
        Number of flagella, :math:`N \ge 3`.
    f, kappa, omega0, body
        The flagellum, hook stiffness, motor rate and body drag of
        :meth:`nflag.model.cell.Cell.polygon`.
    scheme : str, optional
        The change of variables of :func:`nflag.paper.polygon_blocks.adapted_variables`;
        default Section IV A's for N = 3, eq:150a-eq:150b completed for other N.

    Returns
    -------
    LinearSystem
        :func:`nflag.paper.polygon_blocks.transform` of the system of
        :func:`nflag.model.linear.linear_system`.
    """
    N = require_integer("N", N, 3)
    scheme = scheme or ("section4A" if N == 3 else "eq150")
    ls = linear_system(Cell.polygon(N, f, kappa, omega0=omega0, body=body))
    return transform(ls, adapted_variables(N, scheme))


def pair_difference(a: Pair, b: Pair) -> float:
    r"""How far two pairs differ: :math:`\max(\varepsilon(\mathsf M_a, \mathsf M_b),
    \varepsilon(\mathsf R_a, \mathsf R_b))` with :math:`\varepsilon` the symmetric relative
    error of :mod:`nflag.compare` (matrix and right-hand side each on its own scale)."""
    return max(symmetric_relative_error(a.M, b.M), symmetric_relative_error(a.R, b.R))


@dataclass(frozen=True)
class PairCheck:
    r"""One printed pair against the first-principles system.

    ``difference`` and ``difference_reversed``: :func:`pair_difference` with the
    first-principles pair, with :math:`\phi` as in eq:75 and reversed
    (:func:`nflag.paper.polygon_blocks.reverse_phi`).  ``printed_rate`` and ``rate``: the
    diagonal growth rate of :func:`nflag.paper.polygon_blocks.pair_rates` of the printed and of
    the first-principles pair.  ``outside_coupling``: the first-principles pair's coupling
    to the other variables (:class:`~nflag.paper.polygon_blocks.Pair`).
    """

    name: str
    label: str
    difference: float
    difference_reversed: float
    printed_rate: float
    rate: float
    outside_coupling: float


@shared_parameters("kappa:scalar", "omega0:scalar")
def check_pairs(N: int, f: FlagellumConstants, kappa: float, omega0: float,
                body: BodyDrag | None, system: LinearSystem) -> dict[str, PairCheck]:
    r"""Every printed pair of Section IV (:data:`~nflag.paper.polygon_blocks.PAIRS`) against
    ``system``, the first-principles system in the same variables (:func:`adapted_system`).

    For N = 3 the printed pairs are eq:130a-eq:132b, else eq:151a-eq:152b
    (:func:`nflag.paper.polygon_blocks.printed_pairs`).

    Parameters
    ----------
    N : int
        Number of flagella, :math:`N \ge 3`: 3 compares the pairs of Section IV A, any
        other N those of eq:151a-eq:152b; the N of ``system``.
    f : FlagellumConstants or mapping of str to float
        The constants of one flagellum (nondimensional, :math:`R = \mu = 1`; one set of
        scalars, a mapping converted).  The printed pairs neglect chirality, as
        Sections III-IV do; the book passes :math:`k_D = 0`.
    %(kappa:scalar)s
    %(omega0:scalar)s
    body : BodyDrag or None
        Body drag :math:`C_D, C_R` (no default); ``None`` is the unit Stokes sphere,
        :math:`C_D = -6\pi`, :math:`C_R = -8\pi`.
    system : LinearSystem
        The first-principles system of the same cell in the same variables,
        :func:`adapted_system` ``(N, f, kappa, omega0, body)``.  Its size is checked
        against N; that it is the same cell otherwise is not.

    Returns
    -------
    dict of str to PairCheck
        For each pair ``"Tx"``, ``"Rx"``, ``"Tz"``, ``"Rz"`` (the order of
        :data:`~nflag.paper.polygon_blocks.PAIRS`) its :class:`PairCheck`: the label of
        the printed equation; the differences (:func:`pair_difference`: 0 for equal
        pairs, at most 2) from the first-principles pair with :math:`\phi` as in eq:75
        and reversed; the growth rates, the diagonal entry of
        :func:`~nflag.paper.polygon_blocks.pair_rates` (:math:`A_T`, :math:`A_{R3}`,
        :math:`A_{T3}`, :math:`A_R` for ``Tx``, ``Rx``, ``Tz``, ``Rz``) of the printed
        and of the first-principles pair, in the inverse time unit of :math:`\kappa` and
        :math:`\omega_0`; and the first-principles pair's ``outside_coupling``.

    Raises
    ------
    ParameterError
        If ``system`` is not a :class:`~nflag.model.linear.LinearSystem` of size
        :math:`2N + 6`, N is not an
        integer :math:`\ge 3`, or ``kappa`` or ``omega0`` is not one finite number
        (``kappa > 0``).
    """
    if not isinstance(system, LinearSystem):
        raise ParameterError(f"system must be a LinearSystem, got {type(system).__name__}")
    printed = printed_pairs(N, f, kappa, omega0, body)
    labels = pair_labels(N)
    if system.A.shape != (2 * N + 6, 2 * N + 6):
        raise ParameterError(f"system must be the cell's with N = {N} flagella (A of size "
                             f"2N + 6 = {2 * N + 6}), got A of shape {system.A.shape}")
    out = {}
    for name in PAIRS:
        fp = pair(system, name)
        idx = 1 if PAIRS[name][1] == "phi" else 0
        out[name] = PairCheck(
            name=name, label=labels[name],
            difference=pair_difference(printed[name], fp),
            difference_reversed=pair_difference(printed[name], reverse_phi(fp, name)),
            printed_rate=float(pair_rates(printed[name])[idx]),
            rate=float(pair_rates(fp)[idx]),
            outside_coupling=fp.outside_coupling)
    return out


def phi_sign(difference: float, difference_reversed: float,
             tolerance: float = SIGN_TOLERANCE) -> str:
    r"""Which sign of :math:`\phi` a printed equation is written for, from its differences with
    :math:`\phi` towards :math:`+z` (eq:75) and towards :math:`-z`.

    Returns
    -------
    str
        ``"+z"`` or ``"-z"`` (matches with that sign only), ``"either"`` (both: the equation
        involves no :math:`\phi`), ``"neither"`` (a slip beyond the sign).
    """
    plus, minus = difference < tolerance, difference_reversed < tolerance
    if plus and minus:
        return "either"
    if plus:
        return "+z"
    return "-z" if minus else "neither"


@shared_parameters("kappa:scalar", "omega0:scalar", "body")
def reduced_differences(N: int, f: FlagellumConstants, kappa: float, omega0: float,
                        body: BodyDrag | None = None) -> dict[str, tuple[float, float]]:
    r"""The reduced matrices eq:131a (``"x"``) and eq:133 (``"z"``) as printed against the
    first-principles blocks with the couplings dropped, as the paper does.

    Each value is ``(difference, difference_reversed)``:
    :func:`nflag.compare.relative_error` of the printed matrix against the block
    :math:`J_0`, and against :math:`EJ_0E`, :math:`E = \operatorname{diag}(1, -1)`, the same
    block with :math:`\phi` measured towards :math:`-z`.  eq:133's order
    :math:`(\tilde\phi_3, \tilde\theta_3)` is brought to the block's
    :math:`(\tilde\theta_3, \tilde\phi_3)` first.

    Parameters
    ----------
    N : int
        Number of flagella, :math:`N \ge 3`; both matrices are taken for this N
        (:func:`~nflag.paper.polygon_blocks.printed_reduced`).
    f : FlagellumConstants or mapping of str to float
        The constants of one flagellum (nondimensional, :math:`R = \mu = 1`; scalars).
        The printed matrices have no chirality: with :math:`k_D \ne 0` the
        first-principles blocks keep it and the differences include it; the book
        passes :math:`k_D = 0`, as Sections III-IV assume.
    %(kappa:scalar)s
    %(omega0:scalar)s
    %(body)s

    Returns
    -------
    dict of str to tuple of (float, float)
        For ``"x"`` (eq:131a) and ``"z"`` (eq:133) the pair
        ``(difference, difference_reversed)``, each :math:`\max|P - J|/\max|J|` with
        :math:`P` the printed matrix and :math:`J = J_0` or :math:`EJ_0E` the reference
        (0 when they are equal); a round-off ``difference_reversed`` with a large
        ``difference`` means the print is written for :math:`\phi` towards :math:`-z`
        (:func:`phi_sign`).

    Raises
    ------
    ParameterError
        If an argument is out of range (:math:`N \ge 3` integer, :math:`\kappa > 0`,
        ``kappa`` and ``omega0`` single finite numbers) or a result is not finite.
    """
    from nflag.compare import relative_error

    J0 = reduced_matrices(N, f, kappa, omega0, body, couplings=False)
    printed = printed_reduced(N, f, kappa, omega0, body)
    E = np.diag([1.0, -1.0])
    out = {}
    for axis in ("x", "z"):
        p = printed[axis] if axis == "x" else printed[axis][::-1, ::-1]
        out[axis] = (relative_error(p, J0[axis]), relative_error(p, E @ J0[axis] @ E))
    return out


@cache
def _entries() -> dict[str, object]:
    from nflag.paper.ledger import all_entries

    return {e.label: e for e in all_entries() if e.part == ""}


def pair_latex(label: str) -> tuple[str, str | None]:
    r"""A printed pair in LaTeX, and its verified form where it differs.

    Parameters
    ----------
    label : str
        The paper's label of a pair: ``"eq:130a"`` ... ``"eq:132b"``, ``"eq:151a"`` ...
        ``"eq:152b"``.

    Returns
    -------
    (str, str or None)
        The matrix equation :math:`\mathsf M x = \mathsf b` as printed
        (:func:`nflag.paper.ledger.printed.latex`), and the ledger entry's corrected form in
        the same layout, or ``None`` where the print is right.
    """
    import sympy as sp

    from nflag.paper.ledger import printed

    entries = _entries()
    if label not in entries or not label.startswith(("eq:13", "eq:15")):
        raise ParameterError(f"label must be a pair of Section IV, got {label!r}")
    entry = entries[label]
    form = label.replace(":", "")
    text = printed.latex(form)
    if entry.corrected is None:
        return text, None
    c = entry.corrected()
    verified = (f"{sp.latex(c.matrix)} {sp.latex(sp.Matrix(c.unknowns))} = "
                f"{sp.latex(c.rhs)}")
    return text, verified
