r"""The paper's printed equations, typed once from its LaTeX source as SymPy.

Nothing here is derived: each function returns what the paper prints, symbol for
symbol, in the paper's own named quantities (:math:`C_{D1}`, :math:`\Delta_T`,
:math:`A_{RT}`, ...).  Where the print needs a reading to be typed at all (an
unbalanced bracket, a name used but never defined), the reading is the one stated in
the ledger entry that uses the form; where it can be typed literally, it is, typos
included -- the ledger's job is to find them.

Absolute values are typed unevaluated (:func:`ab`) so that the forms render as printed;
with the sign conventions of eq:90a1 (every constant negative) they evaluate to signed
expressions when compared.

Conventions: ``cos(Theta)``, ``sin(Theta)`` are :math:`\cos\Theta_i, \sin\Theta_i` of a
generic flagellum; the angles and rates are the symbols of
:func:`nflag.paper.ledger.symbolic.angle_symbol` and
:func:`~nflag.paper.ledger.symbolic.rate_symbol`,
shared with the derivation.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from nflag.paper.ledger.symbolic import (
    C_D,
    C_R,
    K_C,
    K_F,
    K_T,
    M0,
    ODE,
    OMEGA_SYMBOLS,
    U_SYMBOLS,
    Block,
    C_n,
    L,
    N,
    Psi,
    angle_symbol,
    beta,
    gamma,
    k_C,
    k_D,
    k_F,
    k_T,
    kappa,
    omega0,
    polygon_trig,
    rate_symbol,
)
from nflag.paper.variables import ORDERINGS

__all__ = [
    "CH02_COUPLINGS",
    "CH02_LAYOUT",
    "DERIVED",
    "EQ75_DIAGONAL",
    "EQ75_LAYOUT",
    "NAMED",
    "Numeric",
    "Theta",
    "ab",
    "block_arrays",
    "display",
    "latex",
    "named",
    "numeric",
    "place",
    "pm_symbols",
    "signed",
]

#: :math:`\Theta_i` of a generic flagellum.
Theta = sp.Symbol("Theta_i", real=True)
_cos, _sin = sp.cos(Theta), sp.sin(Theta)


def ab(x: sp.Expr) -> sp.Expr:
    """:math:`|x|` as printed (unevaluated until the comparison)."""
    return sp.Abs(x, evaluate=False)


def _names(text: str) -> dict[str, sp.Symbol]:
    return {n: sp.Symbol(n, real=True) for n in text.split()}


#: Every quantity the paper names and the printed forms use, by name (C_D1, Delta_T, ...).
NAMED = _names(
    "C_D1 C_D2 C_D3 C_R1 C_R2 C_R3 C_C1 C_C2 C_C3 C'_D C'_R "
    "Delta_D Delta_R Delta_T Delta_R3 Delta_T3 "
    "A_T A_R A_RT A_TR A_T3 A_R3 A_TR3 A_RT3"
)


def named(name: str) -> sp.Symbol:
    """The symbol of a named quantity, e.g. ``named("Delta_T")``."""
    return NAMED[name]


kf = k_T + k_F  # the paper writes (k_T + k_F) throughout

# ---------------------------------------------------------------------------------
# Section 2C


def eq90a0_composition_first_line() -> sp.Matrix:
    r"""eq:90a0, first line: :math:`R(\phi_i; e_y)\cdot R(\Theta_i+\theta_i; e_x)\cdot B`
    (lab axes), as a function of the angles."""
    th, ph = sp.symbols("theta phi", real=True)
    a = Theta + th
    Rx = sp.Matrix([[1, 0, 0], [0, sp.cos(a), -sp.sin(a)], [0, sp.sin(a), sp.cos(a)]])
    Ry = sp.Matrix([[sp.cos(ph), 0, sp.sin(ph)], [0, 1, 0], [-sp.sin(ph), 0, sp.cos(ph)]])
    B = sp.Matrix([[0, 0, 1], [0, -1, 0], [1, 0, 0]])
    return Ry * Rx * B


def eq90a0_expansion() -> sp.Matrix:
    r"""eq:90a0, second line: the first-order expansion of :math:`R_i` in
    :math:`\theta_i, \phi_i`."""
    th, ph = sp.symbols("theta phi", real=True)
    R0 = sp.Matrix([[0, _sin, _cos], [0, -_cos, _sin], [1, 0, 0]])
    Rt = sp.Matrix([[0, _cos, -_sin], [0, _sin, _cos], [0, 0, 0]])
    Rp = sp.Matrix([[-_cos, 0, 0], [-_sin, 0, 0], [0, 0, 1]])
    return R0 + th * Rt + ph * Rp


def eq90a_summand() -> sp.Matrix:
    r"""eq:90a: flagellum i's share of :math:`F_{prop}`,
    :math:`\omega_0 K_T(-\theta_i\sin\Theta_i, \theta_i\cos\Theta_i, \phi_i)`."""
    th, ph = sp.symbols("theta phi", real=True)
    return omega0 * K_T * sp.Matrix([-th * _sin, th * _cos, ph])


def eq90b1_summand() -> sp.Matrix:
    """eq:90b1: flagellum i's share of :math:`M_{prop}`."""
    th, ph = sp.symbols("theta phi", real=True)
    return (omega0 * K_T * sp.Matrix([ph * _sin, -ph * _cos, th])
            + omega0 * K_F * sp.Matrix([-th * _sin, th * _cos, ph]))


def eq90c2_summand() -> sp.Matrix:
    r"""eq:90c2: :math:`b = (-F_{prop}, -M_{prop}, \kappa\theta_i, \kappa\phi_i)`, flagellum
    i's share."""
    th, ph = sp.symbols("theta phi", real=True)
    return sp.Matrix([*(-eq90a_summand()), *(-eq90b1_summand()), kappa * th, kappa * ph])


# ---------------------------------------------------------------------------------
# eq:75, eq:76a-eq:76d, Eq:ch02, Eq:ch03a-Eq:ch03b


def eq76_summands() -> dict[str, sp.Expr]:
    r"""eq:76a-eq:76d: :math:`C_{Dj} = C_D + \sum_i(\cdot)`,
    :math:`C_{Rj} = C_R + \sum_i(\cdot)`;
    the summands (per flagellum) of the six coefficients."""
    kk = k_C + 2 * k_T + k_F
    return {
        "C_D1": K_C * _cos**2 + k_C * _sin**2,
        "C_D2": K_C * _sin**2 + k_C * _cos**2,
        "C_D3": k_C,
        "C_R1": kk * _sin**2 + K_F * _cos**2,
        "C_R2": kk * _cos**2 + K_F * _sin**2,
        "C_R3": kk,
    }


def eq75_vector_entries(*, literal: bool = False, last: bool = False) -> dict[str, sp.Expr]:
    r"""The entries :math:`i` of the six N-vectors listed after eq:76d.

    The first is printed :math:`C_{TF1} = -k_T(\sin\Theta_1, \cdots, -\sin\Theta_N)^T`.
    Read as :math:`-k_T\sin\Theta_i` for every i (``literal=False``); ``literal=True``
    with ``last=True`` gives the last entry as printed, :math:`+k_T\sin\Theta_N`.
    """
    ctf1 = -k_T * _sin
    if literal and last:
        ctf1 = -k_T * (-_sin)
    return {
        "C_TF1": ctf1, "C_TF2": k_T * _cos, "C_TF3": k_T,
        "C_RF1": kf * _sin, "C_RF2": -kf * _cos, "C_RF3": kf,
    }


def eq_ch03a_summands() -> dict[str, sp.Expr]:
    """Eq:ch03a: the summands of :math:`C_{C1}, C_{C2}` and :math:`C_{C3} = Nk_D` (per
    flagellum)."""
    return {
        "C_C1": K_T * _cos**2 + k_D * _sin**2,
        "C_C2": K_T * _sin**2 + k_D * _cos**2,
        "C_C3": k_D,
    }


def eq_ch03b_entries() -> dict[str, sp.Expr]:
    """Eq:ch03b: entry i of :math:`D_{TFj}` and :math:`D_{RFj}`."""
    return {
        "D_TF1": k_D * _sin, "D_RF1": k_D * _sin,
        "D_TF2": -k_D * _cos, "D_RF2": -k_D * _cos,
        "D_TF3": k_D, "D_RF3": -k_D,
    }


def _at(expr: sp.Expr, cT: sp.Expr, sT: sp.Expr) -> sp.Expr:
    return expr.subs({_cos: cT, _sin: sT})


@cache
def polygon_coefficients(n: int) -> dict[sp.Symbol, sp.Expr]:
    r""":math:`C_{Dj}, C_{Rj}, C_{Cj}` of the n-gon from the printed sums eq:76a-eq:76d and
    Eq:ch03a, evaluated with the exact :math:`\Theta_i` (a context for the printed forms)."""
    trig = polygon_trig(n)
    out = {}
    for name, summand in {**eq76_summands(), **eq_ch03a_summands()}.items():
        body = C_D if name.startswith("C_D") else C_R if name.startswith("C_R") else 0
        out[named(name)] = sp.expand(body + sum(_at(summand, ct, st) for ct, st in trig))
    return out


def general_coefficients() -> dict[sp.Symbol, sp.Expr]:
    """:math:`C_{Dj}, C_{Rj}` of eq:96b, eq:96d and :math:`C_{Cj}` of Eq:ch03a with
    eq:79a, for N >= 3 (a context for the printed general-N forms)."""
    d = eq96()
    return {
        named("C_D1"): d["C_D1"], named("C_D2"): d["C_D2"], named("C_D3"): d["C_D3"],
        named("C_R1"): d["C_R1"], named("C_R2"): d["C_R2"], named("C_R3"): d["C_R3"],
        named("C_C1"): N / 2 * (K_T + k_D), named("C_C2"): N / 2 * (K_T + k_D),
        named("C_C3"): N * k_D,
    }


#: Where eq:75 puts the N-vectors: (row of the rigid-body unknown, angle family, vector).
#: Each is placed in that row and, transposed, in that column.
EQ75_LAYOUT = ((0, "theta", "C_TF1"), (1, "theta", "C_TF2"), (2, "phi", "C_TF3"),
               (3, "phi", "C_RF1"), (4, "phi", "C_RF2"), (5, "theta", "C_RF3"))
#: The chirality vectors of Eq:ch02, placed the same way; :math:`D_{TR}` of Eq:ch02 is read
#: as :math:`D_{RF}` of Eq:ch03b (and :math:`C_{TR}` as :math:`C_{RF}` of eq:75).
CH02_LAYOUT = ((0, "phi", "D_TF1"), (1, "phi", "D_TF2"), (2, "theta", "D_TF3"),
               (3, "theta", "D_RF1"), (4, "theta", "D_RF2"), (5, "phi", "D_RF3"))
#: The diagonal of eq:75 and the chirality couplings C_Cj (at (j, j + 3)) of Eq:ch02.
EQ75_DIAGONAL = ("C_D1", "C_D2", "C_D3", "C_R1", "C_R2", "C_R3")
CH02_COUPLINGS = ("C_C1", "C_C2", "C_C3")


def place(A: Any, n: int, diagonal: Mapping[str, Any], vectors: Mapping[str, Any],
          hook: Any, *, chirality: bool) -> Any:
    """Fill the (2n+6) matrix ``A`` of eq:75 (``chirality=False``) or Eq:ch02 in place.

    The one layout of both printed matrices, used by :func:`eq75`, :func:`eq_ch02` (SymPy)
    and :func:`nflag.model.linear.printed_matrix` (NumPy): ``diagonal`` holds the named
    coefficients (:data:`EQ75_DIAGONAL`, and :data:`CH02_COUPLINGS` with chirality),
    ``vectors`` the n entries of each vector of :data:`EQ75_LAYOUT` (:data:`CH02_LAYOUT`),
    ``hook`` the hook diagonal :math:`k_F`.
    """
    cols = {"theta": range(6, 6 + n), "phi": range(6 + n, 6 + 2 * n)}
    for k, name in enumerate(EQ75_DIAGONAL):
        A[k, k] = diagonal[name]
    layouts = EQ75_LAYOUT + (CH02_LAYOUT if chirality else ())
    for row, family, name in layouts:
        for col, value in zip(cols[family], vectors[name], strict=True):
            A[row, col] = value
            A[col, row] = value
    for i in (*cols["theta"], *cols["phi"]):
        A[i, i] = hook
    if chirality:
        for k, name in enumerate(CH02_COUPLINGS):
            A[k, k + 3] = A[k + 3, k] = diagonal[name]
    return A


def _place(A: sp.Matrix, n: int, chirality: bool) -> sp.Matrix:
    """Fill the (2n+6) matrix of eq:75 (``chirality=False``) or Eq:ch02."""
    trig = polygon_trig(n)
    table = {**eq75_vector_entries(), **eq_ch03b_entries()}
    vectors = {name: [_at(e, ct, st) for ct, st in trig] for name, e in table.items()}
    diagonal = {name: named(name) for name in EQ75_DIAGONAL + CH02_COUPLINGS}
    return place(A, n, diagonal, vectors, k_F, chirality=chirality)


def eq75(n: int) -> sp.Matrix:
    """eq:75 for N = n, with the entries of eq:76a-eq:76d left as the named
    :math:`C_{Dj}, C_{Rj}`."""
    return _place(sp.zeros(2 * n + 6, 2 * n + 6), n, chirality=False)


def eq_ch02(n: int) -> sp.Matrix:
    """Eq:ch02 for N = n (named :math:`C_{Dj}, C_{Rj}, C_{Cj}`)."""
    return _place(sp.zeros(2 * n + 6, 2 * n + 6), n, chirality=True)


# ---------------------------------------------------------------------------------
# Section 3: N = 2

Cp_D, Cp_R = named("C'_D"), named("C'_R")


def two_flagella_definitions() -> dict[sp.Symbol, sp.Expr]:
    """:math:`C_D' = C_D + 2k_C`, :math:`C_R' = C_R + 2k_C + 4k_T + 2k_F` (after eq:81d04)."""
    return {Cp_D: C_D + 2 * k_C, Cp_R: C_R + 2 * k_C + 4 * k_T + 2 * k_F}


def _pm(group: str, sign: str) -> sp.Symbol:
    return angle_symbol(group, sign)


def pm_symbols(ordering: str = "eq81d") -> tuple[sp.Symbol, ...]:
    r""":math:`\theta_\pm, \phi_\pm` as symbols, in an ordering of
    :data:`nflag.paper.variables.ORDERINGS`."""
    return tuple(angle_symbol(group, sign) for group, sign in ORDERINGS[ordering])


def _rate(group: str, sign: object, tilde: bool = False) -> sp.Symbol:
    return rate_symbol(group, sign, tilde=tilde)


def _block(M, rhs, unknowns, angles) -> Block:
    return Block(sp.Matrix(M), sp.Matrix(rhs), tuple(unknowns), tuple(angles))


def eq81d01() -> Block:
    tm = _pm("theta", "-")
    return _block([[Cp_D, k_T], [2 * k_T, k_F]], [-omega0 * K_T * tm, kappa * tm],
                  (U_SYMBOLS[1], _rate("theta", "-")), (tm,))


def eq81d02() -> Block:
    pp = _pm("phi", "+")
    return _block([[Cp_D, k_T], [2 * k_T, k_F]], [-omega0 * K_T * pp, kappa * pp],
                  (U_SYMBOLS[2], _rate("phi", "+")), (pp,))


def eq81d03() -> Block:
    pm, tm = _pm("phi", "-"), _pm("theta", "-")
    return _block([[Cp_R, -kf], [-2 * kf, k_F]],
                  [omega0 * K_T * pm - omega0 * K_F * tm, kappa * pm],
                  (OMEGA_SYMBOLS[1], _rate("phi", "-")), (pm, tm))


def eq81d04() -> Block:
    tp, pp = _pm("theta", "+"), _pm("phi", "+")
    return _block([[Cp_R, kf], [2 * kf, k_F]],
                  [-omega0 * K_T * tp - omega0 * K_F * pp, kappa * tp],
                  (OMEGA_SYMBOLS[2], _rate("theta", "+")), (tp, pp))


def eq81d() -> ODE:
    r"""eq:81d over :math:`(\theta_+, \phi_+, \phi_-, \theta_-)`."""
    A_R, A_RT, A_T = named("A_R"), named("A_RT"), named("A_T")
    J = sp.Matrix([[A_R, A_RT, 0, 0], [0, A_T, 0, 0], [0, 0, A_R, -A_RT], [0, 0, 0, A_T]])
    return ODE(J, pm_symbols("eq81d"))


def eq81d2a() -> sp.Expr:
    return named("Delta_D") ** -1 * (2 * omega0 * ab(K_T * k_T) - kappa * ab(Cp_D))


def eq81d2b() -> sp.Expr:
    r"""Printed :math:`\Delta_R^{-1}(2\omega_0|K_T(k_T+k_F)-\kappa|C_R'|)`; the first bar
    is read as closing after :math:`(k_T+k_F)`."""
    return named("Delta_R") ** -1 * (2 * omega0 * ab(K_T * kf) - kappa * ab(Cp_R))


def eq81d2c() -> sp.Expr:
    r"""Printed :math:`\Delta_R^{-1}(2\omega_0|K_F(k_T+k_F)|`; the bracket is read as closed."""
    return named("Delta_R") ** -1 * (2 * omega0 * ab(K_F * kf))


def eq81d2_determinants(*, corrected: bool = False) -> sp.Matrix:
    r""":math:`\Delta_D = C_D'k_F - 2k_F^2`, :math:`\Delta_R = C_R'k_F - 2(k_T+k_F)^2` (after
    eq:81d2c); ``corrected=True``: :math:`\Delta_D = C_D'k_F - 2k_T^2`, the determinant of
    the block eq:81d01."""
    return sp.Matrix([Cp_D * k_F - 2 * (k_T if corrected else k_F) ** 2, Cp_R * k_F - 2 * kf**2])


def eq81e1() -> sp.Expr:
    return ab(C_D + 2 * k_C) / (2 * ab(K_T * k_T)) * kappa


def eq81e2() -> sp.Expr:
    return ab(C_R + 2 * k_C + 4 * k_T + 2 * k_F) / (2 * ab(K_T * kf)) * kappa


def eq82a() -> sp.Expr:
    r"""eq:82a per unit length and velocity:
    :math:`C_n[1 - (1-\gamma)\sin^2\Psi\sin^2\beta]`."""
    return C_n * (1 - (1 - gamma) * sp.sin(Psi) ** 2 * sp.sin(beta) ** 2)


def eq82b() -> sp.Expr:
    return (1 - sp.Rational(1, 2) * (1 - gamma) * sp.sin(Psi) ** 2) * C_n


def rod_constants() -> sp.Matrix:
    """Section 3A: :math:`k_C = C_nL`, :math:`k_T = (C_n/2)L^2`, :math:`k_F = (C_n/3)L^3`,
    and :math:`k_D = 0` for rods (Section 2B); read with :math:`K_T = K_F = 0` (active rod)."""
    return sp.Matrix([C_n * L, C_n / 2 * L**2, C_n / 3 * L**3, 0, 0, 0])


# ---------------------------------------------------------------------------------
# Section 4


def eq79a() -> sp.Matrix:
    return sp.Matrix([N / 2, N / 2])


def eq96() -> dict[str, sp.Expr]:
    r"""eq:96b, eq:96d (N >= 3).

    Returns
    -------
    dict of str to sympy.Expr
        ``"C_D1"``, ``"C_D2"``, ``"C_D3"`` (eq:96b) and ``"C_R1"``, ``"C_R2"``,
        ``"C_R3"`` (eq:96d) as printed: :math:`C_{D1} = C_{D2} = C_D + \frac N2(K_C +
        k_C)`, :math:`C_{D3} = C_D + Nk_C`, :math:`C_{R1} = C_{R2} = C_R + \frac N2(k_C
        + 2k_T + k_F + K_F)`, :math:`C_{R3} = C_R + N(k_C + 2k_T + k_F)`, in the symbols
        of :mod:`nflag.paper.ledger.symbolic` (:math:`N` a positive integer symbol).
    """
    return {
        "C_D1": C_D + N / 2 * (K_C + k_C), "C_D2": C_D + N / 2 * (K_C + k_C),
        "C_D3": C_D + N * k_C,
        "C_R1": C_R + N / 2 * (k_C + 2 * k_T + k_F + K_F),
        "C_R2": C_R + N / 2 * (k_C + 2 * k_T + k_F + K_F),
        "C_R3": C_R + N * (k_C + 2 * k_T + k_F),
    }


def _t(group: str, k: int) -> sp.Symbol:
    return angle_symbol(group, k, tilde=True)


def _trate(group: str, k: int) -> sp.Symbol:
    return rate_symbol(group, k, tilde=True)


r3 = sp.sqrt(3)


def eq130a() -> Block:
    t1 = _t("theta", 1)
    return _block([[named("C_D1"), -r3 / 2 * k_T], [-r3 * k_T, k_F]],
                  [r3 / 2 * omega0 * K_T * t1, kappa * t1], (U_SYMBOLS[0], _trate("theta", 1)),
                  (t1,))


def eq130b(*, sign: int = -1) -> Block:
    """As printed (``sign=-1``: both off-diagonal entries negative)."""
    t1, p1 = _t("theta", 1), _t("phi", 1)
    return _block([[named("C_R1"), sign * r3 / 2 * kf], [sign * r3 * kf, k_F]],
                  [r3 / 2 * omega0 * (K_F * t1 - K_T * p1), kappa * p1],
                  (OMEGA_SYMBOLS[0], _trate("phi", 1)), (t1, p1))


def in_plane_ode(k: int) -> ODE:
    """eq:131a (k = 1) and eq:131b (k = 2): :math:`[[A_T, 0], [A_{TR3}, A_{R3}]]`."""
    J = sp.Matrix([[named("A_T"), 0], [named("A_TR3"), named("A_R3")]])
    return ODE(J, (_t("theta", k), _t("phi", k)))


def in_plane_rates(S: sp.Expr) -> dict[str, sp.Expr]:
    """The in-plane definitions printed after eq:131a (S = 3/2) and in Section 4B (S = 2),
    and eq:151c-eq:151d (S = N/2): ``A_T``, ``A_R3``, ``A_TR3`` (as printed, with a
    positive sign), ``Delta_T``, ``Delta_R3``."""
    return {
        "A_T": named("Delta_T") ** -1 * (S * ab(K_T * k_T) * omega0 - ab(named("C_D1")) * kappa),
        "A_R3": named("Delta_R3") ** -1 * (S * ab(K_T * kf) * omega0
                                          - ab(named("C_R1")) * kappa),
        "A_TR3": S * named("Delta_R3") ** -1 * ab(K_F * kf) * omega0,
        "Delta_T": named("C_D1") * k_F - S * k_T**2,
        "Delta_R3": named("C_R1") * k_F - S * kf**2,
    }


def eq132a() -> Block:
    p3 = _t("phi", 3)
    return _block([[named("C_D3"), -k_T], [-k_T, k_F]], [-omega0 * K_T * p3, kappa * p3],
                  (U_SYMBOLS[2], _trate("phi", 3)), (p3,))


def eq132b() -> Block:
    t3, p3 = _t("theta", 3), _t("phi", 3)
    return _block([[named("C_R3"), kf], [3 * kf, k_F]],
                  [-omega0 * (K_F * p3 - K_T * t3), kappa * t3],
                  (OMEGA_SYMBOLS[2], _trate("theta", 3)), (t3, p3))


def normal_ode() -> ODE:
    r"""eq:133 over :math:`(\tilde\phi_3, \tilde\theta_3)`:
    :math:`[[A_{T3}, 0], [-A_{RT3}, A_R]]`."""
    J = sp.Matrix([[named("A_T3"), 0], [-named("A_RT3"), named("A_R")]])
    return ODE(J, (_t("phi", 3), _t("theta", 3)))


def normal_rates(n: sp.Expr) -> dict[str, sp.Expr]:
    """The normal-axis definitions printed after eq:133 (n = 3) and in Section 4B (n = 4).

    The print calls the rotation rate "A_R3" and the coupling "A_TR3"; they are the
    :math:`A_R` and :math:`A_{RT3}` of the matrix eq:133 (and the ``|C_R1|`` is as printed).
    """
    return {
        "A_T3": named("Delta_T3") ** -1 * (n * ab(K_T * k_T) * omega0 - ab(named("C_D3")) * kappa),
        "A_R": named("Delta_R") ** -1 * (n * ab(K_T * kf) * omega0 - ab(named("C_R1")) * kappa),
        "A_RT3": n * named("Delta_R") ** -1 * ab(K_F * kf) * omega0,
        "Delta_T3": named("C_D3") * k_F - n * k_T**2,
        "Delta_R": named("C_R3") * k_F - n * kf**2,
    }


def sec4b_theta3_weights() -> sp.Matrix:
    r"""Section 4B: :math:`\tilde\theta_3 = \theta_1 + \theta_2 + \theta_3` (weights on
    :math:`\theta_1..\theta_4`)."""
    return sp.Matrix([[1, 1, 1, 0]])


def sec4b_variables(*, printed: bool = True) -> sp.Matrix:
    r"""Section 4B's :math:`\tilde\theta_1..\tilde\theta_4` as rows of :math:`T^{-1}`."""
    third = list(sec4b_theta3_weights()) if printed else [1, 1, 1, 1]
    return sp.Matrix([[0, 1, 0, -1], [1, 0, -1, 0], third, [1, -1, 1, -1]])


def eq140() -> Block:
    t4, p4 = _t("theta", 4), _t("phi", 4)
    return _block([[k_F, 0], [0, k_F]], [kappa * t4, kappa * p4],
                  (_trate("theta", 4), _trate("phi", 4)), (t4, p4))


def eq151a() -> Block:
    t1 = _t("theta", 1)
    return _block([[named("C_D1"), -k_T], [-N / 2 * k_T, k_F]], [omega0 * K_T * t1, kappa * t1],
                  (U_SYMBOLS[0], _trate("theta", 1)), (t1,))


def eq151b() -> Block:
    t1, p1 = _t("theta", 1), _t("phi", 1)
    return _block([[named("C_R1"), kf], [N / 2 * kf, k_F]],
                  [omega0 * (K_F * t1 - K_T * p1), kappa * p1],
                  (OMEGA_SYMBOLS[0], _trate("phi", 1)), (t1, p1))


def eq152a() -> Block:
    p3 = _t("phi", 3)
    return _block([[named("C_D3"), -k_T], [-N * k_T, k_F]], [omega0 * K_T * p3, kappa * p3],
                  (U_SYMBOLS[2], _trate("phi", 3)), (p3,))


def eq152b() -> Block:
    t3, p3 = _t("theta", 3), _t("phi", 3)
    return _block([[named("C_R3"), kf], [N * kf, k_F]],
                  [omega0 * (K_F * p3 - K_T * t3), kappa * t3],
                  (OMEGA_SYMBOLS[2], _trate("theta", 3)), (t3, p3))


def eq152c() -> sp.Expr:
    return named("Delta_T3") ** -1 * (N * ab(K_T * k_T) * omega0 - ab(named("C_D3")) * kappa)


def eq152d() -> sp.Expr:
    return named("Delta_R") ** -1 * (N * ab(K_T * kf) * omega0 - ab(named("C_R3")) * kappa)


def eq152_determinants() -> sp.Matrix:
    r"""After eq:152d: ":math:`\Delta_T = C_{D1}k_F - Nk_T^2` and
    :math:`\Delta_{R3} = C_{R1}k_F - N(k_T+k_F)^2`", the determinants of eq:152a-eq:152b."""
    return sp.Matrix([named("C_D1") * k_F - N * k_T**2, named("C_R1") * k_F - N * kf**2])


def eq153() -> dict[str, sp.Expr]:
    """eq:153a, eq:153b."""
    return {
        "omega0T": 2 * ab(named("C_D1")) / (N * ab(K_T * k_T)) * kappa,
        "omega0T3": ab(named("C_D3")) / (N * ab(K_T * k_T)) * kappa,
        "omega0R": ab(named("C_R3")) / (N * ab(K_T * kf)) * kappa,
        "omega0R3": 2 * ab(named("C_R1")) / (N * ab(K_T * kf)) * kappa,
    }


# ---------------------------------------------------------------------------------
# Section 5


def sec5_x_block() -> Block:
    r"""The 4x4 system printed after Eq:ch03b, with its scalar entries read as the
    coefficients of the vectors of eq:75 / Eq:ch03b: :math:`C_{TF1} \to -k_T`,
    :math:`D_{TF1} \to k_D`, :math:`D_{TR1} \to k_D`, :math:`C_{TR1} \to k_T + k_F`."""
    C_D1, C_R1, C_C1 = named("C_D1"), named("C_R1"), named("C_C1")
    CTF1, DTF1, DTR1, CTR1 = -k_T, k_D, k_D, kf
    t1, p1 = _t("theta", 1), _t("phi", 1)
    M = [[C_D1, C_C1, CTF1, DTF1], [C_C1, C_R1, DTR1, CTR1],
         [CTF1, DTR1, k_F, 0], [DTF1, CTR1, 0, k_F]]
    rhs = [omega0 * K_T * t1, omega0 * (K_F * t1 - K_T * p1), kappa * t1, kappa * p1]
    return _block(M, rhs, (U_SYMBOLS[0], OMEGA_SYMBOLS[0], _trate("theta", 1),
                           _trate("phi", 1)), (t1, p1))


# ---------------------------------------------------------------------------------
# Appendix A


def eq71a() -> sp.Matrix:
    return sp.Matrix([
        [K_C * _cos**2 + k_C * _sin**2, (K_C - k_C) * _sin * _cos, 0],
        [(K_C - k_C) * _sin * _cos, K_C * _sin**2 + k_C * _cos**2, 0],
        [0, 0, k_C]])


def eq72a() -> sp.Matrix:
    return sp.Matrix([[0, 0, -k_C * _sin], [0, 0, k_C * _cos], [k_C * _sin, -k_C * _cos, 0]])


def eq72b() -> sp.Matrix:
    return sp.Matrix([
        [K_T * _cos**2 + k_D * _sin**2, (K_T - k_D) * _sin * _cos, -k_T * _sin],
        [(K_T - k_D) * _cos * _sin, K_T * _sin**2 + k_D * _cos**2, k_T * _cos],
        [k_T * _sin, -k_T * _cos, k_D]])


def eq73b() -> sp.Matrix:
    return sp.Matrix([
        [k_C * _sin**2, -k_C * _sin * _cos, 0],
        [-k_C * _sin * _cos, k_C * _cos**2, 0],
        [0, 0, k_C]])


def eq73c(*, corrected: bool = False) -> sp.Matrix:
    r"""As printed, or with :math:`\cos\Theta_i` in the two entries where the derivation has it."""
    f = _cos if corrected else _sin
    return sp.Matrix([
        [k_T * _sin**2, -k_T * _sin * _cos, k_D * _sin],
        [-k_T * _sin * _cos, k_T * _cos**2, -k_D * f],
        [-k_D * _sin, k_D * f, k_T]])


def eq73d() -> sp.Matrix:
    return sp.Matrix([
        [K_F * _cos**2 + k_F * _sin**2, (K_F - k_F) * _sin * _cos, 0],
        [(K_F - k_F) * _sin * _cos, K_F * _sin**2 + k_F * _cos**2, 0],
        [0, 0, k_F]])


def appendix_a_sums() -> sp.Matrix:
    r""":math:`\sum_i\sin\Theta_i = \sum_i\cos\Theta_i =
    \sum_i\sin\Theta_i\cos\Theta_i = 0`."""
    return sp.zeros(3, 1)


# ---------------------------------------------------------------------------------
# Appendix B (N = 2, torque drive)

U_vec = sp.Matrix(U_SYMBOLS)
Omega_vec = sp.Matrix(OMEGA_SYMBOLS)


def eqT07(*, corrected: bool = False) -> sp.Matrix:
    r""":math:`Q_0\cdot K_{FT}^{(0)}\cdot R_i^{-1}\cdot U \simeq K_F(\cos\Theta_iU_x +
    \sin\Theta_iU_y)e_z`.

    Parameters
    ----------
    corrected : bool, optional
        ``False`` (default): as printed, with :math:`K_F`; ``True``: with :math:`K_T`,
        what the axial row :math:`(0, 0, K_T)` of :math:`K_{FT}^{(0)}` gives (the
        erratum ``eqT07-KF-for-KT``).

    Returns
    -------
    sympy.Matrix, shape (3, 1)
        :math:`(0, 0, K(\cos\Theta_iU_x + \sin\Theta_iU_y))` for a generic flagellum
        (:data:`Theta`), :math:`K = K_F` as printed or :math:`K_T` corrected.
    """
    K = K_T if corrected else K_F
    return sp.Matrix([0, 0, K * (_cos * U_SYMBOLS[0] + _sin * U_SYMBOLS[1])])


def eqT07_rotation_term() -> sp.Matrix:
    r"""The second term after eq:T07:
    :math:`K_F(\Omega_x\cos\Theta_i + \Omega_y\sin\Theta_i)e_z`."""
    return sp.Matrix([0, 0, K_F * (OMEGA_SYMBOLS[0] * _cos + OMEGA_SYMBOLS[1] * _sin)])


def eqT09() -> sp.Expr:
    return M0 / ab(K_F)


def motor_bending_normal() -> sp.Matrix:
    r"""Model (ii): :math:`P_0\cdot\tilde M_{motor} \simeq M_0(\theta_i e_y - \phi_i e_x)`."""
    th, ph = sp.symbols("theta phi", real=True)
    return sp.Matrix([-M0 * ph, M0 * th, 0])


def motor_bending_axis() -> sp.Matrix:
    r"""Model (i): the correction :math:`P_0\cdot\tilde M_{motor}` vanishes."""
    return sp.zeros(3, 1)


def eqT10a1(*, sign: int = 1) -> Block:
    r"""As printed with ``sign=1`` (:math:`+M_0\theta_+`).

    Parameters
    ----------
    sign : int, optional
        Factor of the motor term :math:`M_0\theta_+` of the hook row: 1 (default) as
        printed, -1 as derived (eq:T05 with the motor bending of model (ii),
        :func:`motor_bending_normal`).

    Returns
    -------
    Block
        The matrix :math:`[[C_D', k_T], [2k_T, k_F]]` on the unknowns
        :math:`(U_z, \dot\phi_+)`, the right-hand side
        :math:`(-\omega_0K_T\phi_+,\ \kappa\phi_+ + \mathrm{sign}\,M_0\theta_+)` and the
        angles :math:`(\phi_+, \theta_+)`; :math:`C_D'` is the named symbol of
        :func:`two_flagella_definitions`.
    """
    pp, tp = _pm("phi", "+"), _pm("theta", "+")
    return _block([[Cp_D, k_T], [2 * k_T, k_F]],
                  [-omega0 * K_T * pp, kappa * pp + sign * M0 * tp],
                  (U_SYMBOLS[2], _rate("phi", "+")), (pp, tp))


def eqT10a2(*, printed: bool = True) -> Block:
    r"""As printed, or (``printed=False``) with the propulsion of eq:81d04 and
    :math:`+M_0\phi_+`.

    Parameters
    ----------
    printed : bool, optional
        True (default): the right-hand side as printed, :math:`(-\omega_0K_T\phi_+ -
        \omega_0K_F\theta_+,\ \kappa\theta_+ - M_0\phi_+)`; False: as derived,
        :math:`(-\omega_0K_T\theta_+ - \omega_0K_F\phi_+,\ \kappa\theta_+ +
        M_0\phi_+)` (the torque row of eq:81d04, the motor sign of eq:T05).

    Returns
    -------
    Block
        The matrix :math:`[[C_R', k_T+k_F], [2(k_T+k_F), k_F]]` on the unknowns
        :math:`(\Omega_z, \dot\theta_+)`, that right-hand side and the angles
        :math:`(\theta_+, \phi_+)`; :math:`C_R'` is the named symbol of
        :func:`two_flagella_definitions`.
    """
    tp, pp = _pm("theta", "+"), _pm("phi", "+")
    if printed:
        rhs = [-omega0 * K_T * pp - omega0 * K_F * tp, kappa * tp - M0 * pp]
    else:
        rhs = [-omega0 * K_T * tp - omega0 * K_F * pp, kappa * tp + M0 * pp]
    return _block([[Cp_R, kf], [2 * kf, k_F]], rhs, (OMEGA_SYMBOLS[2], _rate("theta", "+")),
                  (tp, pp))


def eqT10b1(*, sign: int = -1) -> Block:
    r"""eq:T10b1, the system in :math:`(U_y, \dot\theta_-)`.

    Parameters
    ----------
    sign : int, optional
        Factor of the motor term :math:`M_0\phi_-` of the hook row: -1 (default) as
        printed, 1 as derived (eq:T05 with the motor bending of model (ii),
        :func:`motor_bending_normal`).

    Returns
    -------
    Block
        The matrix :math:`[[C_D', k_T], [2k_T, k_F]]` on the unknowns
        :math:`(U_y, \dot\theta_-)`, the right-hand side
        :math:`(-\omega_0K_T\theta_-,\ \kappa\theta_- + \mathrm{sign}\,M_0\phi_-)` and
        the angles :math:`(\theta_-, \phi_-)`.
    """
    tm, pm = _pm("theta", "-"), _pm("phi", "-")
    return _block([[Cp_D, k_T], [2 * k_T, k_F]],
                  [-omega0 * K_T * tm, kappa * tm + sign * M0 * pm],
                  (U_SYMBOLS[1], _rate("theta", "-")), (tm, pm))


def eqT10b2(*, sign: int = 1) -> Block:
    r"""eq:T10b2, the system in :math:`(\Omega_y, \dot\phi_-)`.

    Parameters
    ----------
    sign : int, optional
        Factor of the motor term :math:`M_0\theta_-` of the hook row: 1 (default) as
        printed, -1 as derived (eq:T05 with the motor bending of model (ii),
        :func:`motor_bending_normal`).

    Returns
    -------
    Block
        The matrix :math:`[[C_R', -(k_T+k_F)], [-2(k_T+k_F), k_F]]` on the unknowns
        :math:`(\Omega_y, \dot\phi_-)`, the right-hand side
        :math:`(\omega_0K_T\phi_- - \omega_0K_F\theta_-,\ \kappa\phi_- +
        \mathrm{sign}\,M_0\theta_-)` and the angles :math:`(\phi_-, \theta_-)`.
    """
    pm, tm = _pm("phi", "-"), _pm("theta", "-")
    return _block([[Cp_R, -kf], [-2 * kf, k_F]],
                  [omega0 * K_T * pm - omega0 * K_F * tm, kappa * pm + sign * M0 * tm],
                  (OMEGA_SYMBOLS[1], _rate("phi", "-")), (pm, tm))


def eqT11b() -> ODE:
    J = sp.Matrix([[named("A_R"), named("A_RT")], [named("A_TR"), named("A_T")]])
    return ODE(J, (_pm("theta", "+"), _pm("phi", "+")))


def eqT12() -> dict[str, sp.Expr]:
    """eq:T12a, eq:T12b (the same as eq:81d2a, eq:81d2b)."""
    return {"A_T": eq81d2a(), "A_R": eq81d2b()}


def eqT13a(*, corrected: bool = False) -> sp.Expr:
    if corrected:
        return named("Delta_R") ** -1 * (2 * omega0 * ab(K_F * kf) - M0 * ab(Cp_R))
    return named("Delta_R") ** -1 * (2 * omega0 * ab(K_T * kf) + M0 * ab(Cp_D))


def eqT13b(*, corrected: bool = False) -> sp.Expr:
    if corrected:
        return named("Delta_D") ** -1 * (M0 * ab(Cp_D))
    return named("Delta_D") ** -1 * (-M0 * ab(Cp_D))


# ---------------------------------------------------------------------------------
# The numeric and LaTeX forms, generated from the SymPy forms above


def _arg_name(sym: sp.Symbol) -> str:
    """The keyword a numeric form takes for ``sym``: its name, ``'`` spelt ``p``
    (``C'_D`` -> ``Cp_D``)."""
    name = str(sym).replace("'", "p")
    if not name.isidentifier():
        raise ValueError(f"no keyword for the symbol {sym}")
    return name


@dataclass(frozen=True, eq=False)
class Numeric:
    """A printed form compiled by :func:`sympy.lambdify` (NumPy), see :func:`numeric`.

    Call it with the values of its symbols as keywords (``names``; extra keywords are
    ignored, so a form can be given every constant at once).  Each part of the form
    comes back as an array broadcast to the common shape of the arguments that part
    uses (or to ``shape``): a scalar part of that shape, a matrix part of shape
    ``shape + (rows, cols)``.  A dict form gives a dict, a tuple form a tuple.
    """

    names: tuple[str, ...]
    keys: tuple[Any, ...] | None
    shapes: tuple[tuple[int, int] | None, ...]
    uses: tuple[tuple[int, ...], ...]
    function: Callable[..., Any]

    def __call__(self, shape: tuple[int, ...] | None = None, **values: Any) -> Any:
        try:
            args = [np.asarray(values[n], dtype=float) for n in self.names]
        except KeyError as exc:
            raise TypeError(f"missing the value of {exc.args[0]!r}; the form takes "
                            f"{', '.join(self.names)}") from None
        flat = self.function(*args)
        out, pos = [], 0
        for part, uses in zip(self.shapes, self.uses, strict=True):
            where = shape if shape is not None else np.broadcast_shapes(
                *(args[i].shape for i in uses))
            size = 1 if part is None else part[0] * part[1]
            entries = [np.broadcast_to(np.asarray(v, dtype=float), where)
                       for v in flat[pos:pos + size]]
            pos += size
            if part is None:
                out.append(entries[0].copy())
            else:
                out.append(np.stack(entries, axis=-1).reshape(*where, *part))
        if self.keys is None:
            return out[0]
        if isinstance(self.keys[0], int):
            return tuple(out)
        return dict(zip(self.keys, out, strict=True))


def block_arrays(block: Block, order: tuple[int, ...] | None = None,
                 angles: tuple[sp.Symbol, ...] | None = None) -> tuple[sp.Matrix, sp.Matrix]:
    """``(M, G)`` of a :class:`~nflag.paper.ledger.symbolic.Block`: its matrix and the
    right-hand side as a matrix on its angles (in ``order``, indices into
    ``block.angles``; default their own order), or on ``angles`` if given."""
    if angles is None:
        angles = block.angles if order is None else tuple(block.angles[i] for i in order)
    return block.matrix, block.rhs.jacobian(list(angles))


def signed(expr: Any) -> Any:
    """``expr`` with its :math:`|x|` evaluated under the sign convention of eq:90a1 (every
    constant negative, so :math:`|K_Tk_T| = K_Tk_T`); the primed drags
    :math:`C'_D, C'_R` are sums of such constants and are negative too.

    The numeric forms that are "what the balance gives" for the paper's signs use this.
    """
    neg = {Cp_D: sp.Symbol(str(Cp_D), negative=True), Cp_R: sp.Symbol(str(Cp_R), negative=True)}
    back = {v: k for k, v in neg.items()}
    return sp.sympify(expr).xreplace(neg).doit().xreplace(back)


#: The forms of :func:`numeric` that are not functions of this module (name -> builder).
DERIVED: dict[str, Callable[..., Any]] = {
    # The per-flagellum entries of eq:75 / Eq:ch02 (the summands of eq:76a-eq:76d and
    # Eq:ch03a, the vector entries after eq:76d and Eq:ch03b), functions of Theta_i.
    "eq75_entries": lambda: {**eq76_summands(), **eq_ch03a_summands(),
                             **eq75_vector_entries(), **eq_ch03b_entries()},
    # eq:90c2 per flagellum as a matrix on (theta_i, phi_i): column i and N + i of b.
    "eq90c2_rates": lambda: eq90c2_summand().jacobian(list(sp.symbols("theta phi", real=True))),
}


def _sec4_reduced(*, literal: bool = False) -> dict[str, sp.Matrix]:
    """eq:131a (``"x"``) and eq:133 (``"z"``) with the coefficients typed after them, for
    any N (:math:`S = N/2`), the determinants substituted.  The diagonal entry
    :math:`A_R` of eq:133 is the closed form eq:152d (with :math:`|C_{R3}|`); with
    ``literal=True`` it is the expression typed after eq:133 (with :math:`|C_{R1}|`)."""
    ip, nr = in_plane_rates(N / 2), normal_rates(N)
    dets = {named(k): v for k, v in {**ip, **nr}.items() if k.startswith("Delta")}
    rates = {named(k): v.xreplace(dets) for k, v in {**ip, **nr}.items()
             if not k.startswith("Delta")}
    if not literal:
        rates[named("A_R")] = eq152d().xreplace(dets)
    return {"x": in_plane_ode(1).matrix.xreplace(rates), "z": normal_ode().matrix.xreplace(rates)}


DERIVED["sec4_reduced"] = _sec4_reduced


def _eqT11b_entries(*, printed: bool = True) -> dict[str, sp.Expr]:
    """The entries of eq:T11b: eq:T12a-eq:T13b as printed (``printed=True``), or their
    corrected forms (:func:`eqT13a`, :func:`eqT13b` with ``corrected=True``) evaluated
    under the sign convention (:func:`signed`), which is what the balance gives."""
    if printed:
        return {"A_R": eq81d2b(), "A_RT": eqT13a(), "A_TR": eqT13b(), "A_T": eq81d2a()}
    return {"A_R": signed(eq81d2b()), "A_RT": signed(eqT13a(corrected=True)),
            "A_TR": signed(eqT13b(corrected=True)), "A_T": signed(eq81d2a())}


DERIVED["eqT11b_entries"] = _eqT11b_entries


def _build(form: str, options: tuple[tuple[str, Any], ...]) -> Any:
    opts = dict(options)
    order, angles = opts.pop("order", None), opts.pop("angles", None)
    obj = DERIVED[form](**opts) if form in DERIVED else globals()[form](**opts)
    if isinstance(obj, Block):
        obj = block_arrays(obj, order, angles)
    return obj


@cache
def numeric(form: str, **options: Any) -> Numeric:
    """The printed form ``form`` (a function of this module, or a key of :data:`DERIVED`)
    as a NumPy function, compiled once per form and options.

    ``options`` are passed to the form (e.g. ``numeric("eqT10a1", sign=-1)``); a
    :class:`~nflag.paper.ledger.symbolic.Block` gives the tuple ``(M, G)`` of
    :func:`block_arrays` (``order=`` or ``angles=`` choose the columns of ``G``).  The
    absolute values of the print are evaluated as ``abs``, as printed.

    Parameters
    ----------
    form : str
        The name of a printed form: a function of this module (``"eq82b"``,
        ``"eqT10a1"``) or a key of :data:`DERIVED` (``"sec4_reduced"``).
    **options
        Keywords of the form (``sign=-1``, ``corrected=True``, ``printed=False``); for
        a Block also ``order`` (a tuple of indices into ``block.angles``) or ``angles``
        (a tuple of SymPy symbols), which :func:`block_arrays` takes.  They must be
        hashable: the result is cached per form and options.

    Returns
    -------
    Numeric
        The compiled form (:class:`Numeric`): called with the values of its symbols as
        keywords (``names``, sorted by symbol name; ``C'_D`` is spelt ``Cp_D``), it
        gives float arrays broadcast over those values, a dict for a dict form (same
        keys), the tuple ``(M, G)`` for a Block, an array of shape
        ``shape + (rows, cols)`` for a matrix form.
    """
    obj = _build(form, tuple(sorted(options.items())))
    if isinstance(obj, dict):
        keys, parts = tuple(obj), list(obj.values())
    elif isinstance(obj, tuple):
        keys, parts = tuple(range(len(obj))), list(obj)
    else:
        keys, parts = None, [obj]
    parts = [p if isinstance(p, sp.MatrixBase) else sp.sympify(p) for p in parts]
    symbols = sorted(set().union(*(p.free_symbols for p in parts)), key=str)
    flat, shapes, uses = [], [], []
    for part in parts:
        shapes.append(part.shape if isinstance(part, sp.MatrixBase) else None)
        flat.extend(part if isinstance(part, sp.MatrixBase) else [part])
        uses.append(tuple(i for i, x in enumerate(symbols) if x in part.free_symbols))
    names = tuple(_arg_name(x) for x in symbols)
    function = sp.lambdify(symbols, flat, modules="numpy")
    return Numeric(names, keys, tuple(shapes), tuple(uses), function)


def latex(form: str, *, part: Any = None, lhs: str | None = None, **options: Any) -> str:
    r"""The LaTeX of a printed form: :func:`sympy.latex` of it.

    ``form`` as for :func:`numeric`; ``part`` selects a key of a dict
    form, an entry of a matrix form (an index), or a field of a Block or ODE
    (``"matrix"``, ``"rhs"``, ``"unknowns"``, ...); ``lhs`` (LaTeX) is prefixed as
    ``lhs = ...``.  A whole dict form gives ``name = value`` lines joined by ``\\``, a
    Block its matrix equation :math:`M x = b`, an ODE :math:`\dot q = Jq`.

    Parameters
    ----------
    form : str
        The name of a printed form: a function of this module (``"eq96"``,
        ``"eqT13a"``) or a key of :data:`DERIVED`.
    part : object, optional
        One part of the form: a key of a dict form (``"C_D1"``), an index of a matrix
        form (``0``, or ``(i, j)``), or the name of a field of a Block or ODE.  Default:
        the whole form.
    lhs : str, optional
        LaTeX set before the form, as ``lhs = ...`` (default: none).
    **options
        Keywords of the form's function (``corrected=True``, ``sign=-1``, ``S=...``),
        passed to it unchanged: unlike :func:`numeric`, no ``order`` or ``angles``.

    Returns
    -------
    str
        LaTeX for math mode, without ``$`` delimiters: :func:`sympy.latex` of the form
        or its part, the absolute values as printed bars; a Block as
        :math:`M x = b` (matrix, column of unknowns, right-hand side), an ODE as
        :math:`\frac{d}{dt} q = J q`, a dict as ``name = value`` joined by ``\\`` (a
        quantity of :data:`NAMED` in the paper's symbol, any other key, such as
        ``"omega0T"``, in typewriter text); with ``lhs``, that and ``" = "`` first.
    """
    obj = DERIVED[form](**options) if form in DERIVED else globals()[form](**options)
    if part is not None:
        obj = getattr(obj, part) if isinstance(obj, Block | ODE) else obj[part]
    if isinstance(obj, Block):
        text = (f"{sp.latex(obj.matrix)} {sp.latex(sp.Matrix(obj.unknowns))} = "
                f"{sp.latex(obj.rhs)}")
    elif isinstance(obj, ODE):
        q = sp.latex(sp.Matrix(obj.variables))
        text = f"\\frac{{d}}{{dt}} {q} = {sp.latex(obj.matrix)} {q}"
    elif isinstance(obj, dict):
        text = " \\\\ ".join(
            f"{sp.latex(named(k)) if k in NAMED else sp.latex(k)} = {sp.latex(v)}"
            for k, v in obj.items())
    else:
        text = sp.latex(obj)
    return text if lhs is None else f"{lhs} = {text}"



def display(rows: Iterable[str], *, align: bool = False) -> str:
    r"""A display of several printed forms for a page: one MyST math block, a row a line.

    Parameters
    ----------
    rows : iterable of str
        The LaTeX of each row (math mode, e.g. :func:`latex` with ``lhs``).
    align : bool, optional
        Align the rows at their first ``" = "`` (default ``False``: the rows carry their
        own ``&``, or none).

    Returns
    -------
    str
        ``$$``, ``\begin{aligned}``, the rows joined by ``\\``, ``\end{aligned}``,
        ``$$``, each on a line of its own (a phone's width needs the rows short).
    """
    rows = [row.replace(" = ", " &= ", 1) if align else row for row in rows]
    return "$$\n\\begin{aligned}\n" + " \\\\\n".join(rows) + "\n\\end{aligned}\n$$"
