r"""Deciding whether a printed form equals its derivation, and whether a claim holds.

An identity is decided symbolically first: the difference of the two forms, component
by component, is brought to a canonical form (:func:`nflag.paper.ledger.symbolic.is_zero`:
absolute values of quantities of known sign evaluated, ``together``, numerator
expanded, :math:`\cos^2 + \sin^2 = 1` reduced).  For rational functions of independent
symbols that canonical form is zero iff the identity holds, so a nonzero one proves a
difference.  When SymPy cannot settle a component (an unevaluated sign, a limit, a
transcendental function), a high-precision numerical check decides: the difference is
evaluated with mpmath at random *admissible* parameters -- the signs of eq:90a1, a
negative-definite flagellum resistance (:math:`k_T^2 + k_D^2 < k_Ck_F`,
:math:`K_T^2 < K_CK_F`), :math:`\kappa > 0` -- and the outcome records which method decided.

A :class:`Claim` is a statement proved by obligations: expressions that must vanish
identically, be positive for every admissible parameter, or be finite.
"""

from __future__ import annotations

import math
import random
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import mpmath
import sympy as sp

from nflag.paper.ledger import symbolic as S
from nflag.paper.ledger.printed import Theta

__all__ = [
    "Claim",
    "Outcome",
    "Sampler",
    "compare",
    "components",
    "prove",
]

#: digits of the numerical check, and the relative size below which a difference is zero
DIGITS = 50
_TOL = mpmath.mpf(10) ** -(DIGITS - 10)


@dataclass(frozen=True, eq=False)
class Claim:
    """A statement and the obligations that prove it.

    ``statement`` is LaTeX for the page; ``zero`` must vanish identically, ``positive``
    be positive and ``finite`` be finite for every admissible parameter; ``display``
    (optional) says in LaTeX what the obligations are, for the page.
    """

    statement: str
    zero: tuple[sp.Expr, ...] = ()
    positive: tuple[sp.Expr, ...] = ()
    finite: tuple[sp.Expr, ...] = ()
    #: LaTeX of the obligations for the page, where the expressions are too long to show
    display: str = ""


@dataclass(frozen=True)
class Outcome:
    """The decision: does it hold, which method decided, and the evidence.

    ``residual`` is the largest relative numerical difference found (``None`` when the
    symbolic test settled everything and no number was needed); ``failed`` lists the
    indices of the components (or obligations) that do not hold.
    """

    holds: bool
    method: str
    residual: float | None = None
    failed: tuple[int, ...] = ()


def components(obj: Any) -> list[sp.Expr]:
    """The scalar components of a form: an expression, a matrix, a block or ODEs.

    A block contributes its matrix and right-hand side (and its leak, which must be
    zero); ODEs their matrix (and leak).
    """
    if isinstance(obj, S.Block):
        return [*obj.matrix, *obj.rhs]
    if isinstance(obj, S.ODE):
        return list(obj.matrix)
    if isinstance(obj, sp.MatrixBase):
        return list(obj)
    return [sp.sympify(obj)]


def _shape(obj: Any) -> tuple:
    if isinstance(obj, S.Block):
        return ("block", obj.matrix.shape, obj.rhs.shape)
    if isinstance(obj, S.ODE):
        return ("ode", obj.matrix.shape)
    if isinstance(obj, sp.MatrixBase):
        return ("matrix", obj.shape)
    return ("scalar",)


def _leak(obj: Any) -> list[sp.Expr]:
    return list(getattr(obj, "leak", ()))


#: Per-flagellum printed forms are typed in cos(Theta_i), sin(Theta_i); the derivation
#: works with c, s.
_TRIG = {sp.cos(Theta): S.c, sp.sin(Theta): S.s}


def prepare(expr: sp.Expr, context: Mapping[sp.Symbol, sp.Expr] | None = None,
            constraints: Mapping[sp.Symbol, sp.Expr] | None = None) -> sp.Expr:
    """Substitute the named quantities, map the trigonometry to ``c, s``, evaluate ``|x|``.

    ``xreplace`` rebuilds the expression, so an unevaluated :math:`|x|` is evaluated as
    soon as the sign of its argument is known.
    """
    expr = sp.sympify(expr)
    if context:
        expr = expr.xreplace(dict(context))
    expr = expr.xreplace(_TRIG)
    if constraints:
        expr = expr.xreplace(dict(constraints))
    return expr.doit() if expr.has(sp.Abs) else expr


class Sampler:
    r"""Random admissible parameter values (deterministic for a seed), as mpmath numbers.

    ``N_values`` are the numbers of flagella drawn for a symbolic N; ``domain`` fixes the
    sign of :math:`\omega_0` or :math:`M_0` (``{"M_0": -1}``: pullers).
    """

    def __init__(self, seed: int = 20190403, N_values: Sequence[int] = (3, 4, 7),
                 domain: Mapping[str, int] | None = None) -> None:
        self.seed = seed
        self.rng = random.Random(seed)
        self.N_values = tuple(N_values)
        self.domain = dict(domain or {})

    def _u(self, lo: float, hi: float) -> mpmath.mpf:
        return mpmath.mpf(self.rng.uniform(lo, hi))

    def _log(self, lo: float, hi: float) -> mpmath.mpf:
        return mpmath.exp(self._u(math.log(lo), math.log(hi)))

    def point(self, symbols: Iterable[sp.Symbol]) -> dict[sp.Symbol, Any]:
        """Values for ``symbols`` (the model's constants, N, c/s and any other real symbol)."""
        with mpmath.workdps(DIGITS):
            kC, kF = -self._log(0.1, 100), -self._log(0.1, 1000)
            kT = -self._u(0.05, 0.95) * mpmath.sqrt(kC * kF)
            kD = self._u(-0.95, 0.95) * mpmath.sqrt(kC * kF - kT**2)
            KC, KF = -self._log(0.1, 100), -self._log(0.01, 100)
            KT = -self._u(0.05, 0.95) * mpmath.sqrt(KC * KF)
            ang = self._u(0, 2 * math.pi)
            values: dict[sp.Symbol, Any] = {
                S.k_C: kC, S.K_C: KC, S.k_T: kT, S.K_T: KT, S.k_D: kD, S.k_F: kF, S.K_F: KF,
                S.C_D: -self._log(1, 100), S.C_R: -self._log(1, 100),
                S.kappa: self._log(0.1, 10),
                S.omega0: self.domain.get("omega_0", 1) * self._log(0.1, 10),
                S.M0: self.domain.get("M_0", 1) * self._log(0.1, 10),
                S.N: self.rng.choice(self.N_values),
                S.c: mpmath.cos(ang), S.s: mpmath.sin(ang),
                S.C_n: -self._log(0.1, 10), S.gamma: self._u(0.3, 1.0), S.L: self._log(0.1, 20),
            }
            # sorted: a set's order varies between processes (hash randomisation)
            for sym in sorted(symbols, key=str):
                if sym not in values:
                    values[sym] = self._u(-1, 1)
        return values


def _compiled(expr: sp.Expr):
    """``expr`` as an mpmath function of its free symbols (compiled once)."""
    free = sorted(expr.free_symbols, key=str)
    # no docstring: printing a large expression into it costs more than the function
    f = sp.lambdify(free, expr, modules="mpmath", docstring_limit=0)

    def evaluate(point: Mapping[sp.Symbol, Any]) -> mpmath.mpc:
        with mpmath.workdps(DIGITS):
            return mpmath.mpmathify(f(*(point[s] for s in free)))

    return evaluate


def _numeric_zero(diffs: Sequence[sp.Expr], scales: Sequence[sp.Expr], sampler: Sampler,
                  points: int, tol: Any = _TOL) -> tuple[list[bool], float]:
    """Whether each difference vanishes at ``points`` random points, and the largest
    relative value seen."""
    ok = [True] * len(diffs)
    worst = 0.0
    free = set().union(*(d.free_symbols for d in diffs), *(s.free_symbols for s in scales))
    funcs = [(_compiled(d), _compiled(sc)) for d, sc in zip(diffs, scales, strict=True)]
    for _ in range(points):
        pt = sampler.point(free)
        for k, (d, sc) in enumerate(funcs):
            rel = abs(d(pt)) / max(mpmath.mpf(1), abs(sc(pt)))
            worst = max(worst, float(rel))
            if rel > tol:
                ok[k] = False
    return ok, worst


def compare(printed: Any, derived: Any, *, context: Mapping | None = None,
            constraints: Mapping | None = None, sampler: Sampler | None = None,
            points: int = 3, quick_reject: bool = False) -> Outcome:
    r"""Whether the printed form equals the derived one (and the derived one is closed).

    Parameters
    ----------
    printed, derived : expression, Matrix, Block or ODE
        Forms of the same shape; a derived block or ODE must also have an empty leak.
    context : mapping, optional
        Values of the printed named quantities (:math:`C_{D1}`, :math:`\Delta_T`, ...).
    constraints : mapping, optional
        Substitutions for both forms, e.g. :math:`\omega_0 = -M_0/K_F` (eq:T09).
    sampler : Sampler, optional
        Source of admissible parameters for the numerical check.
    points : int
        Parameter sets at which a component SymPy does not settle is evaluated.
    quick_reject : bool
        Evaluate the differences at one point first and, if one is clearly nonzero,
        return the (numerically established) failure without the symbolic work -- for
        attempts expected to fail, such as the exact model before its approximation.

    Returns
    -------
    Outcome
        Symbolic first; the components SymPy leaves open are decided by mpmath.
    """
    if _shape(printed) != _shape(derived):
        raise ValueError(f"shapes differ: printed {_shape(printed)}, derived {_shape(derived)}")
    p = [prepare(x, context, constraints) for x in components(printed)]
    d = [prepare(x, None, constraints) for x in components(derived)]
    leaks = [prepare(x, None, constraints) for x in _leak(derived)]
    diffs = [a - b for a, b in zip(p, d, strict=True)] + leaks
    # the size a difference is measured against (only built where numbers are needed:
    # |x| of a large expression is costly for SymPy's sign rules)
    sizes = [(a, b) for a, b in zip(p, d, strict=True)] + [(x, 0) for x in leaks]
    sampler = sampler or Sampler()
    if quick_reject:
        nonzero = [k for k, x in enumerate(diffs) if x != 0]
        ok, worst = _numeric_zero([diffs[k] for k in nonzero], [_scale(*sizes[k]) for k in nonzero],
                                  Sampler(seed=sampler.seed + 1, N_values=sampler.N_values,
                                          domain=sampler.domain), 1, tol=mpmath.mpf(10)**-20)
        failed = tuple(k for k, good in zip(nonzero, ok, strict=True) if not good)
        if failed:
            return Outcome(False, "mpmath", worst, failed)
    return _decide(diffs, sizes, sampler, points)


def _scale(a: sp.Expr, b: sp.Expr) -> sp.Expr:
    return sp.Abs(a, evaluate=False) + sp.Abs(b, evaluate=False)


def _decide(diffs: Sequence[sp.Expr], sizes: Sequence[tuple[sp.Expr, sp.Expr]],
            sampler: Sampler, points: int) -> Outcome:
    symbolic = [S.is_zero(x) for x in diffs]
    if all(symbolic):
        return Outcome(True, "symbolic")
    open_ = [k for k, z in enumerate(symbolic) if not z]
    ok, worst = _numeric_zero([diffs[k] for k in open_], [_scale(*sizes[k]) for k in open_],
                              sampler, points)
    failed = tuple(k for k, good in zip(open_, ok, strict=True) if not good)
    if not failed:
        # SymPy left them open and the numbers close them.
        return Outcome(True, "mpmath", worst)
    rational = all(_is_rational(diffs[k]) for k in failed)
    return Outcome(False, "symbolic" if rational else "mpmath", worst, failed)


def _is_rational(expr: sp.Expr) -> bool:
    """A rational function of symbols with algebraic coefficients, for which a nonzero
    canonical form proves a difference."""
    expr = sp.sympify(expr).doit()
    return not expr.has(sp.Abs, sp.sign, sp.Function, sp.Limit) and all(
        p.exp.is_Integer or not p.base.free_symbols for p in expr.atoms(sp.Pow))


_MARGIN = sp.Symbol("m", positive=True)


def _is_positive(expr: sp.Expr) -> bool | None:
    """Symbolic positivity from the signs of eq:90a1 and negative definiteness.

    Tries SymPy's sign rules on the expression, then on numerator and denominator with
    :math:`k_C = (k_T^2 + k_D^2 + m)/k_F`, :math:`m > 0` (every negative-definite transverse
    resistance has this form).  ``None``: undecided (the numbers decide).
    """
    expr = sp.sympify(expr)
    if expr.is_positive:
        return True
    if sp.count_ops(expr) > 300:
        return None  # the sign rules would not see through it; leave it to the numbers
    margin = {S.k_C: (S.k_T**2 + S.k_D**2 + _MARGIN) / S.k_F}
    num, den = sp.fraction(sp.together(expr.xreplace(margin)))
    num, den = sp.expand(num), sp.expand(den)
    if (num.is_positive and den.is_positive) or ((-num).is_positive and (-den).is_positive):
        return True
    return None


def prove(claim: Claim, *, constraints: Mapping | None = None, sampler: Sampler | None = None,
          points: int = 3) -> Outcome:
    """Whether every obligation of ``claim`` holds.

    Parameters
    ----------
    claim : Claim
    constraints : mapping, optional
        Substitutions applied to every obligation first.
    sampler : Sampler, optional
    points : int
        Admissible parameter sets for the obligations SymPy does not settle.

    Returns
    -------
    Outcome
        ``"symbolic"`` if SymPy settled every obligation (an identity reduced to zero, a
        sum of terms of known sign), else ``"mpmath"``; a positivity decided by numbers
        is evidence at ``points`` admissible parameter sets, not a proof.
    """
    sampler = sampler or Sampler()
    zero = [prepare(x, None, constraints) for x in claim.zero]
    positive = [prepare(x, None, constraints) for x in claim.positive]
    finite = [prepare(x, None, constraints) for x in claim.finite]
    failed: list[int] = []
    method = "symbolic"
    worst: float | None = None
    open_zero = [k for k, x in enumerate(zero) if not S.is_zero(x)]
    if open_zero:
        ok, worst = _numeric_zero([zero[k] for k in open_zero], [sp.S.One] * len(open_zero),
                                  sampler, points)
        method = "mpmath"
        failed += [k for k, good in zip(open_zero, ok, strict=True) if not good]
    for k, x in enumerate(positive):
        if _is_positive(x):
            continue
        method = "mpmath"
        evaluate = _compiled(x)
        for _ in range(points):
            value = evaluate(sampler.point(x.free_symbols))
            if not (value.imag == 0 and value.real > 0):
                failed.append(len(zero) + k)
                break
    for k, x in enumerate(finite):
        if x.is_finite:
            continue
        failed.append(len(zero) + len(positive) + k)
    return Outcome(not failed, method, worst, tuple(failed))
