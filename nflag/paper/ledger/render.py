r"""LaTeX of the ledger's forms, and the record of a decided entry for the book's pages.

A :class:`~nflag.paper.ledger.record.Record` is everything the Verification and Errata
pages show of one entry: its identity, verdict and method, and the printed, derived and
corrected forms and their difference rendered by SymPy's ``latex``.  Per-flagellum
forms are shown in :math:`\cos\Theta_i, \sin\Theta_i`; a block as :math:`M\dot x = b`, ODEs as
:math:`\dot q = Jq`; a matrix with more than :data:`MAX_COLUMNS` columns by its nonzero
entries.  :func:`records` renders a decided ledger; :mod:`nflag.paper.ledger.snapshot` stores
the records so that a page need not re-derive the ledger.
"""

from __future__ import annotations

from typing import Any

import sympy as sp

from nflag.paper.ledger import symbolic as S
from nflag.paper.ledger.approximations import APPROXIMATIONS
from nflag.paper.ledger.check import Claim, components, prepare
from nflag.paper.ledger.printed import Theta
from nflag.paper.ledger.record import Record

__all__ = ["MAX_COLUMNS", "latex", "record", "records"]

#: Matrices wider than this are shown by their nonzero entries.
MAX_COLUMNS = 6
_DISPLAY = {S.c: sp.cos(Theta), S.s: sp.sin(Theta)}


def _tex(expr: sp.Expr) -> str:
    expr = sp.sympify(expr).xreplace(_DISPLAY)
    return sp.latex(expr)


def _simplest(expr: sp.Expr) -> sp.Expr:
    """A readable form: factored if that is cheap, else as it is."""
    expr = sp.sympify(expr)
    if sp.count_ops(expr) > 150:
        return expr
    return sp.factor(sp.cancel(expr)) if expr.free_symbols else expr


def _matrix(M: sp.Matrix, simplify: bool = False) -> str:
    f = _simplest if simplify else (lambda x: x)
    if M.shape[1] <= MAX_COLUMNS:
        return _tex(M.applyfunc(f))
    nonzero = [(i, j, M[i, j]) for i in range(M.shape[0]) for j in range(M.shape[1])
               if M[i, j] != 0]
    if not nonzero:
        return rf"\mathsf{{0}}_{{{M.shape[0]}\times{M.shape[1]}}}"
    shown = ",\\ ".join(f"({i + 1},{j + 1}): {_tex(f(v))}" for i, j, v in nonzero)
    return rf"{M.shape[0]}\times{M.shape[1]}:\ \text{{nonzero entries }} {shown}"


def latex(obj: Any, *, simplify: bool = False) -> str:
    """LaTeX of a form (expression, matrix, block, ODEs or claim)."""
    if obj is None:
        return ""
    if isinstance(obj, Claim):
        return obj.statement
    if isinstance(obj, S.Block):
        lhs = _matrix(obj.matrix, simplify)
        x = _tex(sp.Matrix(obj.unknowns))
        return f"{lhs}{x} = {_matrix(obj.rhs, simplify)}"
    if isinstance(obj, S.ODE):
        q = _tex(sp.Matrix(obj.variables))
        return rf"\frac{{d}}{{dt}}{q} = {_matrix(obj.matrix, simplify)}{q}"
    if isinstance(obj, sp.MatrixBase):
        return _matrix(obj, simplify)
    return _tex(_simplest(obj) if simplify else obj)


def _difference(printed: Any, derived: Any, context: dict, constraints: dict) -> str:
    """LaTeX of derived - printed, component by component, where they differ."""
    if printed is None or derived is None or isinstance(printed, Claim):
        return ""
    p = [prepare(x, context, constraints) for x in components(printed)]
    d = [prepare(x, None, constraints) for x in components(derived)]
    names = _component_names(printed)
    parts = []
    for name, a, b in zip(names, p, d, strict=True):
        diff = sp.sympify(b - a)
        if S.is_zero(diff):
            continue
        parts.append(f"{name}:\\ {_tex(_simplest(diff))}")
    leaks = [prepare(x, None, constraints) for x in getattr(derived, "leak", ())]
    leaks = [x for x in leaks if not S.is_zero(x)]
    if leaks:
        parts.append(r"\text{terms outside the block: } " +
                     ",\\ ".join(_tex(_simplest(x)) for x in leaks[:6]))
    return ",\\quad ".join(parts)


def _obligations(claim: Claim | None) -> str:
    """The proof obligations of a claim: what must vanish, be positive, be finite."""
    if claim is None:
        return ""
    if claim.display:
        return claim.display
    parts = [f"{_short(x)} = 0" for x in claim.zero]
    parts += [f"{_short(x)} > 0" for x in claim.positive]
    parts += [f"{_short(x)} < \\infty" for x in claim.finite]
    if len(parts) == 1:
        return parts[0]
    return r"\begin{gathered}" + r" \\ ".join(parts) + r"\end{gathered}"


def _short(expr: sp.Expr) -> str:
    """LaTeX of an obligation, or its size when it is too long to read."""
    expr = _simplest(expr)
    if sp.count_ops(expr) > 60:
        return rf"(\text{{an expression of {sp.count_ops(expr)} operations}})"
    return _tex(expr)


def _component_names(obj: Any) -> list[str]:
    if isinstance(obj, S.Block):
        r, c = obj.matrix.shape
        return ([f"M_{{{i + 1}{j + 1}}}" for i in range(r) for j in range(c)]
                + [f"b_{{{i + 1}}}" for i in range(obj.rhs.shape[0])])
    if isinstance(obj, S.ODE | sp.MatrixBase):
        M = obj.matrix if isinstance(obj, S.ODE) else obj
        r, c = M.shape
        if c == 1:
            return [f"({i + 1})" for i in range(r)]
        return [f"({i + 1},{j + 1})" for i in range(r) for j in range(c)]
    return [r"\text{difference}"]


def record(result: Any) -> Record:
    """The record of one :class:`nflag.paper.ledger.Result`.

    Parameters
    ----------
    result : Result
        One decided ledger entry (:func:`nflag.paper.ledger.verify`, or an item of
        :func:`nflag.paper.ledger.ledger`).

    Returns
    -------
    Record
        The entry's identity (key, anchor, label, part, title, section, model), its
        approximation (key, statement and where it is stated; empty strings if none),
        verdict, method and residual (``None`` when the decision gave none), and its
        printed, derived and corrected forms in LaTeX (:func:`latex`; the derived form
        simplified; for a claim, the proof obligations in place of the derivation).
        ``difference`` (derived minus printed, component by component, where they
        differ) is set only for an identity that differs; ``exact_difference`` (exact
        model minus printed) only for one verified under an approximation whose exact
        form is a matrix or block.  Unset forms are empty strings.
    """
    e = result.entry
    approx = APPROXIMATIONS.get(e.approximation) if e.approximation else None
    constraints = dict(e.constraints)
    claim = e.kind == "claim"
    difference = exact_difference = ""
    if not claim:
        if result.verdict == "differs":
            difference = _difference(result.printed, result.derived, result.context,
                                     constraints)
        # What the approximation drops, shown where it is a few entries of a matrix or
        # block (for a growth rate it is an unreadable rational function).
        if (result.verdict == "verified-approx" and result.exact is not None
                and isinstance(result.exact, S.Block | sp.MatrixBase)):
            exact_ctx = dict(e.context(False)) if e.context else {}
            exact_difference = _difference(result.printed, result.exact, exact_ctx, constraints)
    derived = _obligations(result.printed) if claim else latex(result.derived, simplify=True)
    return Record(
        key=e.key, kind=e.kind, anchor=e.anchor, label=e.label, part=e.part, title=e.title,
        section=e.section, model=e.model, approximation=e.approximation or "",
        approximation_statement=approx.statement if approx else "",
        approximation_stated=approx.stated if approx else "",
        verdict=result.verdict, method=result.method,
        residual=None if result.residual is None else float(result.residual),
        printed=latex(result.printed), derived=derived, corrected=latex(result.corrected),
        difference=difference, exact_difference=exact_difference,
        reading=e.reading, note=e.note, errata=tuple(e.errata),
        errata_where=tuple(_erratum_where(e.errata)), used_in=tuple(e.used_in))


def _erratum_where(keys: Any) -> list[str]:
    from nflag.paper.errata import registry

    where = {e.key: e.where for e in registry()}
    return [where[k] for k in keys]


def records(results: Any) -> list[Record]:
    """The records of a decided ledger, in its order."""
    return [record(r) for r in results]
