r"""The ledger's entries: each printed equation paired with its derivation.

One :class:`Entry` per printed equation (or per named quantity of an equation that
defines several), in the paper's order.  An entry holds

* the paper's label (``eq:81d2a``; a section, ``Sec. 4B``, for unlabelled text) and the
  part of it that is checked;
* the printed form, from :mod:`nflag.paper.ledger.printed`, and the context that gives its
  named quantities their values (the verified :math:`C_{Dj}` of eq:76a, the
  determinant of the derived block for a :math:`\Delta`, ...), so that each entry
  checks its own claim and a typo is charged to the one entry that contains it;
* the derivation, from :mod:`nflag.paper.ledger.symbolic`, within the section's model (e.g.
  :math:`k_D = 0` in Sections 3-4) and, when the paper needs one, under a named
  approximation (:data:`~nflag.paper.ledger.approximations.APPROXIMATIONS`);
* for a printed form that differs, the simplest correct form, typed in the paper's
  notation (it must itself equal the derivation);
* the errata keys that explain a difference or a flawed approximation, and the
  chapters that use the equation.

Claims (inequalities, limits, theorems) are entries whose printed statement is proved
by obligations (:class:`nflag.paper.ledger.check.Claim`).

How an ODE matrix (eq:81d, eq:131a, eq:133, eq:T11b) is checked: its *pattern* --
which entries vanish, which repeat and with which sign -- by giving each named symbol
the derived entry where it first appears; the named quantities themselves are checked
by their own entries.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field, replace
from functools import cache
from typing import Any, Literal

import sympy as sp

from nflag.paper.ledger import printed as P
from nflag.paper.ledger import symbolic as S
from nflag.paper.ledger.approximations import APPROXIMATIONS
from nflag.paper.ledger.check import Claim
from nflag.paper.ledger.printed import ab, named
from nflag.paper.ledger.symbolic import (
    C_D,
    C_R,
    K_F,
    K_T,
    M0,
    N,
    k_C,
    k_F,
    k_T,
    kappa,
    omega0,
)
from nflag.paper.variables import PLUS_MINUS

__all__ = ["USED_IN", "Entry", "all_entries"]


FULL = r"full model ($k_D$ kept)"
ACHIRAL = r"$k_D = 0$ (stated at the end of Section II B)"

Kind = Literal["identity", "claim"]


@dataclass(frozen=True, eq=False)
class Entry:
    """One printed equation (or one named quantity of it) and its derivation.

    For ``kind="identity"``: ``printed()`` is the typed form, ``derived(approx)`` the
    derivation without (``False``) or with (``True``) the entry's ``approximation``
    (``None`` where the derived object does not exist in that model), ``context(approx)``
    the values of the printed named quantities, ``corrected()`` the simplest correct form.
    For ``kind="claim"``: ``printed(approx)`` and ``corrected(approx)`` return
    :class:`~nflag.paper.ledger.check.Claim` objects (or ``None``).
    """

    label: str
    part: str
    title: str
    section: str
    model: str
    printed: Callable[..., Any]
    derived: Callable[[bool], Any] | None = None
    context: Callable[[bool], Mapping] | None = None
    corrected: Callable[..., Any] | None = None
    approximation: str | None = None
    kind: Kind = "identity"
    reading: str = ""
    note: str = ""
    errata: tuple[str, ...] = ()
    used_in: tuple[str, ...] = ()
    N_values: tuple[int, ...] = (3, 4, 7)
    domain: Mapping[str, int] = field(default_factory=dict)
    constraints: Mapping[sp.Symbol, sp.Expr] = field(default_factory=dict)

    @property
    def key(self) -> str:
        """Stable slug for anchors: ``eq:81d2c`` + ``Delta_D`` -> ``eq-81d2c-delta-d``."""
        text = f"{self.label} {self.part}".strip().lower()
        text = text.replace("'", "p").replace("+", "plus").replace("~", "")
        return re.sub(r"[^a-z0-9]+", "-", text).strip("-")

    @property
    def anchor(self) -> str:
        """The MyST target of the entry's row on the Verification page."""
        return f"ledger-{self.key}"


# ---------------------------------------------------------------------------------
# Derivations composed from nflag.paper.ledger.symbolic

_PM = sp.Matrix(PLUS_MINUS)  # theta_+- = theta_1 +- theta_2 (nflag.paper.variables)
_T3 = sp.Matrix([[0, 1, -1], [2, -1, -1], [1, 1, 1]])  # eq:130a's variables


def _theta(k: object, *, tilde: bool = True) -> sp.Symbol:
    return S.angle_symbol("theta", k, tilde=tilde)


def _phi(k: object, *, tilde: bool = True) -> sp.Symbol:
    return S.angle_symbol("phi", k, tilde=tilde)


@cache
def two(drive: str = "rotation", *, chirality: bool = False, couplings: bool = True
        ) -> S.SymbolicSystem:
    r"""N = 2 in the variables :math:`\theta_\pm = \theta_1 \pm \theta_2` (Section 3)."""
    groups = ("theta", "phi") if drive == "rotation" else ("theta", "phi", "omega")
    return S.polygon_system(2, drive, chirality=chirality, couplings=couplings).transformed(
        _PM, ("+", "-"), tilde=False, groups=groups)


@cache
def three(*, couplings: bool = True) -> S.SymbolicSystem:
    """N = 3 in the variables of Section 4A (k_D = 0)."""
    return S.polygon_system(3, chirality=False, couplings=couplings).transformed(_T3, (1, 2, 3))


@cache
def four(*, chirality: bool = False, couplings: bool = True, printed: bool = False
         ) -> S.SymbolicSystem:
    r"""N = 4 in the variables of Section 4B (``printed=True``: with its printed
    :math:`\tilde\theta_3`)."""
    return S.polygon_system(4, chirality=chirality, couplings=couplings).transformed(
        P.sec4b_variables(printed=printed), (1, 2, 3, 4))


def _pm(g: str, sign: str) -> sp.Symbol:
    return S.angle_symbol(g, sign)


@cache
def two_blocks(drive: str = "rotation", *, chirality: bool = False) -> dict[str, S.Block]:
    """The four blocks of eq:81d01-eq:81d04 (or eq:T10a1-eq:T10b2 for a torque drive)."""
    sysm = two(drive, chirality=chirality)
    tp, tm, pp, pm = _pm("theta", "+"), _pm("theta", "-"), _pm("phi", "+"), _pm("phi", "-")
    return {
        "U_y": sysm.block(["F_y", "theta[-]"], [tm, pm]),
        "U_z": sysm.block(["F_z", "phi[+]"], [pp, tp]),
        "Omega_y": sysm.block(["M_y", "phi[-]"], [pm, tm]),
        "Omega_z": sysm.block(["M_z", "theta[+]"], [tp, pp]),
    }


def _without(block: S.Block, angle: sp.Symbol) -> S.Block:
    """The block with an angle its rows must not contain moved into the leak."""
    keep = tuple(a for a in block.angles if a != angle)
    rhs = [sp.expand(r - r.coeff(angle) * angle) for r in block.rhs]
    leak = (*block.leak, *(r.coeff(angle) for r in block.rhs))
    return S.Block(block.matrix, sp.Matrix(rhs), block.unknowns, keep, leak)


@cache
def two_ode(drive: str = "rotation", *, chirality: bool = False) -> S.ODE:
    r"""The ODEs of eq:81d over :math:`(\theta_+, \phi_+, \phi_-, \theta_-)`, from the
    y and z axis blocks (4x4 each: exact for either chirality)."""
    sysm = two(drive, chirality=chirality)
    tp, tm, pp, pm = _pm("theta", "+"), _pm("theta", "-"), _pm("phi", "+"), _pm("phi", "-")
    y = sysm.block(["F_y", "M_y", "theta[-]", "phi[-]"], [tm, pm])
    z = sysm.block(["F_z", "M_z", "theta[+]", "phi[+]"], [tp, pp])
    return S.ode([y, z], P.pm_symbols("eq81d"))


def _order(axis: str) -> tuple[sp.Symbol, sp.Symbol]:
    """The paper's order of an axis's ODE variables: (theta~, phi~), or (phi~3, theta~3)."""
    k = S.AXES.index(axis) + 1
    return (_phi(k), _theta(k)) if axis == "z" else (_theta(k), _phi(k))


def _axis_block(sysm: S.SymbolicSystem, axis: str) -> S.Block:
    k = S.AXES.index(axis) + 1
    rows = [f"F_{axis}", f"M_{axis}", f"theta[{k}]", f"phi[{k}]"]
    return sysm.block(rows, [_theta(k), _phi(k)])


@cache
def three_block(axis: str, *, couplings: bool = True) -> S.Block:
    """The 4x4 system of one axis for N = 3 (variables of Section 4A)."""
    return _axis_block(three(couplings=couplings), axis)


@cache
def three_ode(axis: str, *, couplings: bool) -> S.ODE:
    return S.ode([three_block(axis, couplings=couplings)], _order(axis))


@cache
def four_block(axis: str, *, couplings: bool = True) -> S.Block:
    return _axis_block(four(couplings=couplings), axis)


@cache
def four_ode(axis: str, *, couplings: bool) -> S.ODE:
    return S.ode([four_block(axis, couplings=couplings)], _order(axis))


def general(axis: str, *, chirality: bool = False, couplings: bool = True) -> S.Block:
    """The 4x4 system of one axis for a symbolic N (eq:150a-eq:150b)."""
    return S.general_block(axis, chirality=chirality, couplings=couplings)[0]


@cache
def general_ode(axis: str, *, chirality: bool = False, couplings: bool = True) -> S.ODE:
    return S.ode([general(axis, chirality=chirality, couplings=couplings)], _order(axis))


def own_rate(block: S.Block) -> sp.Expr:
    """The growth rate of a closed 2x2 block (rigid-body unknown, one rate): the
    coefficient of the rate's own angle."""
    sol = S.solve_block(block)
    angle = block.angles[0] if len(block.angles) == 1 else None
    for k, a in enumerate(block.angles):
        if S._rate_of(a) == block.unknowns[1]:
            angle = k
    return sol[1, angle]


def det(block: S.Block) -> sp.Expr:
    return S.exact_det(block.matrix)


def critical_rate(rate: sp.Expr) -> sp.Expr:
    r"""The :math:`\omega_0` at which a growth rate (affine in :math:`\omega_0` over a
    constant) vanishes."""
    num = sp.Poly(sp.expand(sp.numer(sp.together(rate))), omega0)
    if num.degree() != 1:
        raise ValueError(f"a growth rate affine in omega_0 was expected, got {rate}")
    a, b = num.all_coeffs()
    return sp.factor(-b / a)


def _circle(m: sp.Matrix) -> sp.Matrix:
    return m.applyfunc(S.on_circle)


def lin(drive: str = "rotation", *, chirality: bool = True) -> S.FlagellumLinearisation:
    return S.flagellum_linearisation(drive, chirality=chirality)


_q = sp.Matrix([S.theta, S.phi])


def _approx(exact: Callable[[], Any], approx: Callable[[], Any]) -> Callable[[bool], Any]:
    return lambda a: approx() if a else exact()


def _same(f: Callable[[], Any]) -> Callable[[bool], Any]:
    return lambda a: f()


def _only_approx(f: Callable[[], Any]) -> Callable[[bool], Any]:
    """A derivation that exists only under the approximation (None without it)."""
    return lambda a: f() if a else None


def _ctx(f: Callable[[], Mapping]) -> Callable[[bool], Mapping]:
    return lambda a: f()


def _pattern(ode_: S.ODE, printed_ode: S.ODE) -> dict[sp.Symbol, sp.Expr]:
    """Give each named symbol of a printed ODE matrix the derived entry where it first
    appears (with its printed sign), so that comparing checks the pattern only."""
    out: dict[sp.Symbol, sp.Expr] = {}
    for k, entry in enumerate(printed_ode.matrix):
        for sym in entry.free_symbols:
            if sym not in out:
                coeff = entry.coeff(sym)
                out[sym] = ode_.matrix[k] / coeff
    return out


# ---------------------------------------------------------------------------------
# The entries


def _section_2c() -> list[Entry]:
    R0, (Rt, Rp) = S._frame_derivatives()
    model_expansion = R0 + S.theta * Rt + S.phi * Rp

    def first_order(m: sp.Matrix) -> sp.Matrix:
        rest = {S.theta: 0, S.phi: 0}
        out = m.subs(rest) + S.theta * m.diff(S.theta).subs(rest) + S.phi * m.diff(S.phi).subs(rest)
        return out.applyfunc(lambda v: sp.expand(sp.expand_trig(v)))

    def printed_line1() -> sp.Matrix:
        return first_order(P.eq90a0_composition_first_line())

    def corrected_line1() -> sp.Matrix:
        return first_order(S.frame(sp.cos(P.Theta), sp.sin(P.Theta)))

    f = lin("rotation")
    return [
        Entry("eq:90a0", "composition", "the composition on the first line of eq:90a0, "
              r"$\mathsf{R}(\phi_i;\bm{e}_y)\cdot\mathsf{R}(\Theta_i+\theta_i;\bm{e}_x)\cdot B$, "
              "expanded to first order", "2C", FULL,
              printed=printed_line1, derived=_same(lambda: model_expansion),
              corrected=corrected_line1, errata=("frames-eq90a0",),
              note="compared through first-order expansions in the angles"),
        Entry("eq:90a0", "expansion", "the first-order expansion printed on the second line",
              "2C", FULL, printed=P.eq90a0_expansion, derived=_same(lambda: model_expansion)),
        Entry("eq:90a", "", r"$\bm{F}_{prop}$, flagellum $i$'s share", "2C", FULL,
              printed=P.eq90a_summand, derived=_same(lambda: _circle(f.dF * _q))),
        Entry("eq:90b1", "", r"$\bm{M}_{prop}$, flagellum $i$'s share", "2C", FULL,
              printed=P.eq90b1_summand, derived=_same(lambda: _circle(f.dM * _q))),
        Entry("eq:90c2", "", r"the right-hand side $\bm{b}$, flagellum $i$'s share", "2C", FULL,
              printed=P.eq90c2_summand,
              derived=_same(lambda: _circle(sp.Matrix([*(-f.dF * _q), *(-f.dM * _q),
                                                       *(-f.dT[:2, :] * _q)])))),
    ]


def _matrices() -> list[Entry]:
    f0, f = lin(chirality=False), lin()
    out = []
    for n in (2, 3, 4):
        out.append(Entry(
            "eq:75", f"N={n}", f"the matrix $\\mathcal{{A}}$ for $N = {n}$", "2C", ACHIRAL,
            printed=lambda n=n: P.eq75(n),
            derived=lambda a, n=n: S.polygon_system(n, chirality=False, couplings=not a).A,
            context=lambda a, n=n: P.polygon_coefficients(n), approximation="no-couplings",
            reading=r"$\bm{C}_{TF1}$ read as $-k_T(\sin\Theta_1,\dots,\sin\Theta_N)^T$",
            errata=("eq75-drops-KT-couplings",)))
    vectors = {"C_TF1": f0.F_w[0, 0], "C_TF2": f0.F_w[1, 0], "C_TF3": f0.F_w[2, 1],
               "C_RF1": f0.M_w[0, 1], "C_RF2": f0.M_w[1, 1], "C_RF3": f0.M_w[2, 0]}
    out.append(Entry(
        "eq:75", "vectors", r"entry $i$ of the vectors $\bm{C}_{TF1..3}$, $\bm{C}_{RF1..3}$ "
        "(eqs. eq:76d+1-eq:76d+3)",
        "2C", ACHIRAL, printed=lambda: sp.Matrix(list(P.eq75_vector_entries().values())),
        derived=_same(lambda: sp.Matrix(list(vectors.values()))),
        reading=r"$\bm{C}_{TF1}$ read as $-k_T(\sin\Theta_1,\dots,\sin\Theta_N)^T$"))
    trig3 = S.polygon_trig(3)
    out.append(Entry(
        "eq:75", "C_TF1 as printed", r"$\bm{C}_{TF1} = -k_T(\sin\Theta_1,\cdots,-\sin\Theta_N)^T$ "
        "taken literally ($N = 3$)", "2C", ACHIRAL,
        printed=lambda: sp.Matrix([
            P._at(P.eq75_vector_entries(literal=True, last=(i == 2))["C_TF1"], ct, st)
            for i, (ct, st) in enumerate(trig3)]),
        derived=_same(lambda: sp.Matrix([f0.F_w[0, 0].subs({S.c: ct, S.s: st})
                                         for ct, st in trig3])),
        corrected=lambda: sp.Matrix([-k_T * st for _, st in trig3]),
        errata=("eq75-CTF1-last-entry",)))
    derived76 = {"C_D1": f.F_U[0, 0], "C_D2": f.F_U[1, 1], "C_D3": f.F_U[2, 2],
                 "C_R1": f.M_O[0, 0], "C_R2": f.M_O[1, 1], "C_R3": f.M_O[2, 2]}
    labels = {"C_D1": "eq:76a", "C_D2": "eq:76a2", "C_D3": "eq:76b", "C_R1": "eq:76c",
              "C_R2": "eq:76c2", "C_R3": "eq:76d"}
    for name, label in labels.items():
        out.append(Entry(
            label, "", f"the summand of ${name.replace('_', '_{')}}}$ (flagellum $i$)", "2C",
            FULL, printed=lambda name=name: P.eq76_summands()[name],
            derived=_same(lambda name=name: derived76[name])))
    for n in (2, 3, 4):
        out.append(Entry(
            "Eq:ch02", f"N={n}", f"the matrix $\\mathcal{{A}}$ with chirality, $N = {n}$", "5",
            FULL, printed=lambda n=n: P.eq_ch02(n),
            derived=_same(lambda n=n: S.polygon_system(n).A),
            context=lambda a, n=n: P.polygon_coefficients(n),
            reading=r"$\bm{D}_{TRj}$, $\bm{C}_{TRj}$ (never defined) read as the "
                    r"$\bm{D}_{RFj}$ of Eq:ch03a+1-Eq:ch03b and the $\bm{C}_{RFj}$ of "
                    r"eq:76d+1-eq:76d+3",
            errata=("eqch02-vector-names",)))
    out.append(Entry(
        "Eq:ch03a", "", r"the summands of $C_{C1}, C_{C2}, C_{C3}$ (eqs. Eq:ch02+1-Eq:ch03a)",
        "5", FULL,
        printed=lambda: sp.Matrix(list(P.eq_ch03a_summands().values())),
        derived=_same(lambda: sp.Matrix([f.F_O[0, 0], f.F_O[1, 1], f.F_O[2, 2]]))))
    out.append(Entry(
        "Eq:ch03b", "", r"entry $i$ of $\bm{D}_{TF1..3}$, $\bm{D}_{RF1..3}$ "
        "(eqs. Eq:ch03a+1-Eq:ch03b)", "5", FULL,
        printed=lambda: sp.Matrix(list(P.eq_ch03b_entries().values())),
        derived=_same(lambda: sp.Matrix([f.F_w[0, 1], f.M_w[0, 0], f.F_w[1, 1], f.M_w[1, 0],
                                         f.F_w[2, 0], f.M_w[2, 1]]))))
    return out


def _two_flagella() -> list[Entry]:
    defs = P.two_flagella_definitions()
    tp, pm = _pm("theta", "+"), _pm("phi", "-")

    @cache
    def strict() -> dict[str, S.Block]:
        # A block's rows may not contain the other angle of its axis except where printed.
        b = two_blocks()
        return {"U_y": _without(b["U_y"], pm), "U_z": _without(b["U_z"], tp),
                "Omega_y": b["Omega_y"], "Omega_z": b["Omega_z"]}

    def dets() -> dict:
        b = two_blocks()
        return {**defs, named("Delta_D"): det(b["U_z"]), named("Delta_R"): det(b["Omega_z"])}

    def J() -> sp.Matrix:
        return two_ode().matrix

    rows = {"eq:81d01": ("U_y", P.eq81d01, r"$(U_y, \dot\theta_-)$"),
            "eq:81d02": ("U_z", P.eq81d02, r"$(U_z, \dot\phi_+)$"),
            "eq:81d03": ("Omega_y", P.eq81d03, r"$(\Omega_y, \dot\phi_-)$"),
            "eq:81d04": ("Omega_z", P.eq81d04, r"$(\Omega_z, \dot\theta_+)$")}
    out = [Entry(label, "", f"the $2\\times2$ system in {title}", "3", ACHIRAL, printed=form,
                 derived=_same(lambda key=key: strict()[key]), context=_ctx(lambda: defs))
           for label, (key, form, title) in rows.items()]
    out += [
        Entry("eq:81d", "", r"the ODEs in $(\theta_+, \phi_+, \phi_-, \theta_-)$ (pattern)",
              "3", ACHIRAL, printed=P.eq81d, derived=_same(two_ode),
              context=_ctx(lambda: _pattern(two_ode(), P.eq81d()))),
        Entry("eq:81d2a", "", r"$A_T$", "3", ACHIRAL, printed=P.eq81d2a,
              derived=_same(lambda: J()[1, 1]), context=_ctx(dets),
              note=r"with $\Delta_D$ the determinant of eq:81d02"),
        Entry("eq:81d2b", "", r"$A_R$", "3", ACHIRAL, printed=P.eq81d2b,
              derived=_same(lambda: J()[0, 0]), context=_ctx(dets),
              reading=r"the unbalanced $|K_T(k_T+k_F)-\kappa|C_R'|$ read as "
                      r"$|K_T(k_T+k_F)| - \kappa|C_R'|$"),
        Entry("eq:81d2c", "", r"$A_{RT}$", "3", ACHIRAL, printed=P.eq81d2c,
              derived=_same(lambda: J()[0, 1]), context=_ctx(dets),
              reading=r"the unclosed $(2\omega_0|K_F(k_T+k_F)|$ read as closed"),
        Entry("eq:81d2c", "Delta_D", r"$\Delta_D$ (printed after eq:81d2c)", "3", ACHIRAL,
              printed=lambda: P.eq81d2_determinants()[0],
              derived=_same(lambda: det(two_blocks()["U_z"])), context=_ctx(lambda: defs),
              corrected=lambda: named("C'_D") * k_F - 2 * k_T**2, errata=("eq81d2a-determinant",)),
        Entry("eq:81d2c", "Delta_R", r"$\Delta_R$ (printed after eq:81d2c)", "3", ACHIRAL,
              printed=lambda: P.eq81d2_determinants()[1],
              derived=_same(lambda: det(two_blocks()["Omega_z"])), context=_ctx(lambda: defs)),
        Entry("eq:81d2c", "positivity", r"$\Delta_D, \Delta_R > 0$ "
              "(negative-definite resistance)", "3", ACHIRAL, kind="claim",
              printed=lambda a: Claim(r"\Delta_D > 0,\ \Delta_R > 0",
                                      positive=(det(two_blocks()["U_z"]),
                                                det(two_blocks()["Omega_z"]))),
              note=r"for the corrected $\Delta_D = C_D'k_F - 2k_T^2$"),
        Entry("eq:81e1", "", r"$\omega_{0T}$", "3", ACHIRAL, printed=P.eq81e1,
              derived=_same(lambda: critical_rate(J()[1, 1]))),
        Entry("eq:81e2", "", r"$\omega_{0R}$", "3", ACHIRAL, printed=P.eq81e2,
              derived=_same(lambda: critical_rate(J()[0, 0]))),
    ]
    return out


def _rods() -> list[Entry]:
    KC0, KTF0, KFF0 = S.rod_tensors()
    rod = {k_C: S.C_n * S.L, k_T: S.C_n * S.L**2 / 2, k_F: S.C_n * S.L**3 / 3,
           K_F: 0, S.k_D: 0, C_D: -6 * sp.pi, C_R: -8 * sp.pi}

    def r_claim(a: bool) -> Claim:
        J = two_ode()
        wT, wR = critical_rate(J.matrix[1, 1]), critical_rate(J.matrix[0, 0])
        r = sp.cancel((wT / wR).subs(rod))
        small = sp.limit(r, S.L, 0)
        large = sp.limit(S.L * r, S.L, sp.oo)
        return Claim(r"r \to \tfrac{3}{4}\ (L \ll 1),\quad r = O(L^{-1})\ (L \gg 1)",
                     zero=(small - sp.Rational(3, 4),), positive=(large,), finite=(large,))

    return [
        Entry("eq:82a", "", r"local drag along $\bm{e}^{(i)}_x$ on a helix", "3A", FULL,
              printed=P.eq82a, derived=_same(S.helix_local_drag), used_in=("01_rft",)),
        Entry("eq:82b", "", r"the effective normal coefficient $C'_n$", "3A", FULL,
              printed=P.eq82b, derived=_same(S.helix_averaged_drag), used_in=("01_rft",)),
        Entry("Sec. 3A", "rod constants", r"$k_C, k_T, k_F$ of a rod, and $k_D = K_T = K_F = 0$",
              "3A", FULL, printed=P.rod_constants, used_in=("01_rft",),
              derived=_same(lambda: sp.Matrix([KC0[0, 0], KTF0[0, 1], KFF0[0, 0], KTF0[0, 0],
                                               KTF0[2, 2], KFF0[2, 2]]))),
        Entry("Sec. 3A", "ratio limits", r"$r = \omega_{0T}/\omega_{0R}$ for short and long rods",
              "3A", ACHIRAL, kind="claim", printed=r_claim,
              note=r"rod constants, $C_D = -6\pi$, $C_R = -8\pi$; "
                   r"$\lim_{L\to\infty} L\,r$ must be finite and positive"),
    ]


def _general_sums() -> list[Entry]:
    f = lin(chirality=False)

    def sums() -> sp.Matrix:
        values = [S.polygon_sum(S.c**2), S.polygon_sum(S.s**2)]
        return sp.Matrix([v for v, _ in values])

    def d96(keys, rows) -> sp.Matrix:
        return sp.Matrix([body + S.polygon_sum(entry)[0] for body, entry in rows])

    return [
        Entry("eq:79a", "", r"$\sum_i\cos^2\Theta_i = \sum_i\sin^2\Theta_i = N/2$", "4", FULL,
              printed=P.eq79a, derived=_same(sums),
              note="polygon sums hold for N above the highest harmonic (2): N >= 3"),
        Entry("eq:96b", "", r"$C_{D1} = C_{D2}$ and $C_{D3}$ for $N \ge 3$", "4", FULL,
              printed=lambda: sp.Matrix([P.eq96()[k] for k in ("C_D1", "C_D2", "C_D3")]),
              derived=_same(lambda: d96(None, [(C_D, f.F_U[0, 0]), (C_D, f.F_U[1, 1]),
                                               (C_D, f.F_U[2, 2])]))),
        Entry("eq:96d", "", r"$C_{R1} = C_{R2}$ and $C_{R3}$ for $N \ge 3$", "4", FULL,
              printed=lambda: sp.Matrix([P.eq96()[k] for k in ("C_R1", "C_R2", "C_R3")]),
              derived=_same(lambda: d96(None, [(C_R, f.M_O[0, 0]), (C_R, f.M_O[1, 1]),
                                               (C_R, f.M_O[2, 2])]))),
    ]


def _plane_context(n: int, sub: Callable[[bool], S.SymbolicSystem]) -> Callable[[bool], dict]:
    """Context of the in-plane definitions: the n-gon's coefficients and the determinants
    of the derived (U_x, theta~1) and (Omega_x, phi~1) blocks."""
    def ctx(a: bool) -> dict:
        sysm = sub(True)
        return {**P.polygon_coefficients(n),
                named("Delta_T"): det(sysm.block(["F_x", "theta[1]"], [_theta(1)])),
                named("Delta_R3"): det(sysm.block(["M_x", "phi[1]"], [_theta(1), _phi(1)]))}
    return ctx


def _normal_context(n: int, sysm: Callable[[], S.SymbolicSystem]) -> Callable[[bool], dict]:
    def ctx(a: bool) -> dict:
        s_ = sysm()
        return {**P.polygon_coefficients(n),
                named("Delta_T3"): det(s_.block(["F_z", "phi[3]"], [_phi(3)])),
                named("Delta_R"): det(s_.block(["M_z", "theta[3]"], [_theta(3), _phi(3)]))}
    return ctx


def _in_plane_entries(label: str, part: Callable[[str], str], n: int, S_: sp.Expr,
                      sysm: Callable[[bool], S.SymbolicSystem],
                      jx: Callable[[bool], S.ODE], section: str) -> list[Entry]:
    """A_T, A_R3, A_TR3, Delta_T, Delta_R3 of an n-gon (printed with the factor S_)."""
    rates = P.in_plane_rates(S_)
    ctx = _plane_context(n, sysm)
    coeffs = _ctx(lambda: P.polygon_coefficients(n))
    approx = {"approximation": "no-couplings", "errata": ("eq75-drops-KT-couplings",)}
    bt = lambda: sysm(False).block(["F_x", "theta[1]"], [_theta(1)])  # noqa: E731
    bp = lambda: sysm(False).block(["M_x", "phi[1]"], [_theta(1), _phi(1)])  # noqa: E731
    return [
        Entry(label, part("A_T"), f"$A_T$ for $N = {n}$", section, ACHIRAL,
              printed=lambda: rates["A_T"], derived=lambda a: jx(a).matrix[0, 0], context=ctx,
              **approx),
        Entry(label, part("A_R3"), f"$A_{{R3}}$ for $N = {n}$", section, ACHIRAL,
              printed=lambda: rates["A_R3"], derived=lambda a: jx(a).matrix[1, 1], context=ctx,
              **approx),
        Entry(label, part("A_TR3"), f"$A_{{TR3}}$ for $N = {n}$ (rate of $\\tilde\\phi_1$ "
              "driven by $\\tilde\\theta_1$)", section, ACHIRAL,
              printed=lambda: rates["A_TR3"], derived=lambda a: jx(a).matrix[1, 0], context=ctx,
              approximation="no-couplings", corrected=lambda: -rates["A_TR3"],
              errata=("eq131a-ATR3-sign",),
              reading=(r"the unbalanced $(2\Delta_{R3}^{-1}|\cdot|\omega_0$ read as closed"
                       if n == 4 else "")),
        Entry(label, part("Delta_T"), f"$\\Delta_T$ for $N = {n}$", section, ACHIRAL,
              printed=lambda: rates["Delta_T"], derived=_same(lambda: det(bt())), context=coeffs),
        Entry(label, part("Delta_R3"), f"$\\Delta_{{R3}}$ for $N = {n}$", section, ACHIRAL,
              printed=lambda: rates["Delta_R3"], derived=_same(lambda: det(bp())),
              context=coeffs),
    ]


def _normal_entries(label: str, part: Callable[[str], str], n: int,
                    sysm: Callable[[], S.SymbolicSystem], jz: Callable[[], S.ODE],
                    section: str) -> list[Entry]:
    """A_T3, A_R, the coupling, Delta_T3, Delta_R of an n-gon."""
    nrates = P.normal_rates(n)
    ctx = _normal_context(n, sysm)
    coeffs = _ctx(lambda: P.polygon_coefficients(n))
    bp = lambda: sysm().block(["F_z", "phi[3]"], [_phi(3)])  # noqa: E731
    bt = lambda: sysm().block(["M_z", "theta[3]"], [_theta(3), _phi(3)])  # noqa: E731
    return [
        Entry(label, part("A_T3"), f"$A_{{T3}}$ for $N = {n}$", section, ACHIRAL,
              printed=lambda: nrates["A_T3"], derived=_same(lambda: jz().matrix[0, 0]),
              context=ctx),
        Entry(label, part("A_R"), f"$A_R$ for $N = {n}$ (printed under the name $A_{{R3}}$)",
              section, ACHIRAL, printed=lambda: nrates["A_R"],
              derived=_same(lambda: jz().matrix[1, 1]), context=ctx,
              corrected=lambda: nrates["A_R"].subs(named("C_R1"), named("C_R3")),
              errata=("eq133-definitions",)),
        Entry(label, part("coupling"), r"the lower-left entry $-A_{RT3}$ of eq:133 (printed "
              f"definition $A_{{TR3}} = {n}\\Delta_R^{{-1}}|K_F(k_T+k_F)|\\omega_0$)", section,
              ACHIRAL, printed=lambda: -nrates["A_RT3"],
              derived=_same(lambda: jz().matrix[1, 0]), context=ctx,
              corrected=lambda: nrates["A_RT3"], errata=("eq152a-phi-sign",)),
        Entry(label, part("Delta_T3"), f"$\\Delta_{{T3}}$ for $N = {n}$", section, ACHIRAL,
              printed=lambda: nrates["Delta_T3"], derived=_same(lambda: det(bp())),
              context=coeffs),
        Entry(label, part("Delta_R"), f"$\\Delta_R$ for $N = {n}$", section, ACHIRAL,
              printed=lambda: nrates["Delta_R"], derived=_same(lambda: det(bt())),
              context=coeffs),
    ]


def _three_flagella() -> list[Entry]:
    coeffs3 = _ctx(lambda: P.polygon_coefficients(3))
    t1, p1, t3, p3 = _theta(1), _phi(1), _theta(3), _phi(3)

    def sysm(a: bool) -> S.SymbolicSystem:
        return three(couplings=not a)

    def jx(a: bool) -> S.ODE:
        return three_ode("x", couplings=not a)

    def jz() -> S.ODE:
        return three_ode("z", couplings=True)

    approx = {"approximation": "no-couplings", "errata": ("eq75-drops-KT-couplings",)}
    out = [
        Entry("eq:130a", "", r"the $2\times2$ system in $(U_x, \dot{\tilde\theta}_1)$", "4A",
              ACHIRAL, printed=P.eq130a,
              derived=lambda a: sysm(a).block(["F_x", "theta[1]"], [t1]), context=coeffs3,
              **approx),
        Entry("eq:130b", "", r"the $2\times2$ system in $(\Omega_x, \dot{\tilde\phi}_1)$",
              "4A", ACHIRAL, printed=P.eq130b,
              derived=lambda a: sysm(a).block(["M_x", "phi[1]"], [t1, p1]), context=coeffs3,
              approximation="no-couplings", corrected=lambda: P.eq130b(sign=1),
              errata=("eq130b-offdiagonal-signs", "eq75-drops-KT-couplings")),
        Entry("eq:131a", "", r"the ODEs in $(\tilde\theta_1, \tilde\phi_1)$ (pattern)", "4A",
              ACHIRAL, printed=lambda: P.in_plane_ode(1), derived=jx,
              context=lambda a: _pattern(jx(a), P.in_plane_ode(1)), **approx),
        *_in_plane_entries("eq:131a", lambda name: name, 3, sp.Rational(3, 2), sysm, jx, "4A"),
        Entry("eq:131b", "", r"the ODEs in $(\tilde\theta_2, \tilde\phi_2)$: those of "
              "eq:131a", "4A", ACHIRAL, printed=lambda: P.in_plane_ode(2),
              derived=lambda a: three_ode("y", couplings=not a),
              context=lambda a: _pattern(jx(a), P.in_plane_ode(1)), **approx),
        Entry("eq:132a", "", r"the $2\times2$ system in $(U_z, \dot{\tilde\phi}_3)$", "4A",
              ACHIRAL, printed=P.eq132a,
              derived=_same(lambda: three().block(["F_z", "phi[3]"], [p3])), context=coeffs3,
              corrected=lambda: P._block([[named("C_D3"), k_T], [3 * k_T, k_F]],
                                         P.eq132a().rhs, P.eq132a().unknowns,
                                         P.eq132a().angles),
              errata=("eq132a-entries",)),
        Entry("eq:132b", "", r"the $2\times2$ system in $(\Omega_z, \dot{\tilde\theta}_3)$",
              "4A", ACHIRAL, printed=P.eq132b,
              derived=_same(lambda: three().block(["M_z", "theta[3]"], [t3, p3])),
              context=coeffs3,
              corrected=lambda: P._block(P.eq132b().matrix,
                                         [-omega0 * (K_F * p3 + K_T * t3), kappa * t3],
                                         P.eq132b().unknowns, P.eq132b().angles),
              errata=("eq132b-KT-sign",)),
        Entry("eq:133", "", r"the ODEs in $(\tilde\phi_3, \tilde\theta_3)$ (pattern)", "4A",
              ACHIRAL, printed=P.normal_ode, derived=_same(jz),
              context=_ctx(lambda: _pattern(jz(), P.normal_ode()))),
        *_normal_entries("eq:133", lambda name: name, 3, three, jz, "4A"),
    ]
    return out


def _four_flagella() -> list[Entry]:
    def sysm(a: bool) -> S.SymbolicSystem:
        return four(couplings=not a)

    def jx(a: bool) -> S.ODE:
        return four_ode("x", couplings=not a)

    def jz() -> S.ODE:
        return four_ode("z", couplings=True)

    return [
        Entry("Sec. 4B", "theta~3", r"the weights of $\tilde\theta_3 = \theta_1+\theta_2+"
              r"\theta_3$", "4B", ACHIRAL, printed=P.sec4b_theta3_weights,
              derived=_same(lambda: sp.Matrix([[1, 1, 1, 1]])),
              corrected=lambda: sp.Matrix([[1, 1, 1, 1]]), errata=("sec4B-theta3-missing-theta4",),
              note=r"derived: $\tilde\theta_3 = \sum_i\theta_i$ of eq:150a; with the printed "
                   r"weights the $\tilde\theta_3$ row does not decouple"),
        *_in_plane_entries("Sec. 4B", lambda name: name, 4, sp.Integer(2), sysm, jx, "4B"),
        *_normal_entries("Sec. 4B", lambda name: name, 4, four, jz, "4B"),
        Entry("eq:140", "", r"$\tilde\theta_4, \tilde\phi_4$: no force, no torque, rate "
              r"$\kappa/k_F$", "4B", FULL, printed=P.eq140,
              derived=_same(lambda: S.polygon_system(4).transformed(
                  P.sec4b_variables(printed=False), (1, 2, 3, 4)).block(
                  ["theta[4]", "phi[4]"], [_theta(4), _phi(4)], isolated=True)),
              note="derived with chirality and the couplings: the decoupling is exact"),
    ]


@cache
def torque_ode(approx: bool) -> S.ODE:
    r"""Appendix B model (ii), N = 2: the ODEs in :math:`(\theta_+, \phi_+)`, from the two
    2x2 blocks (``approx``: k_D = 0) or the 4x4 z-axis block (chirality kept)."""
    tp, pp = _pm("theta", "+"), _pm("phi", "+")
    if approx:
        b = two_blocks("normal", chirality=False)
        return S.ode([b["U_z"], b["Omega_z"]], (tp, pp))
    z = two("normal", chirality=True).block(["F_z", "M_z", "theta[+]", "phi[+]"], [tp, pp])
    return S.ode([z], (tp, pp))


def complement_system(n: int, *, chirality: bool) -> tuple[S.SymbolicSystem, list[int]]:
    """The n-gon in the variables of eq:150a plus the harmonics 2..n/2 (Theorems 4.1, 5.1)."""
    trig = S.polygon_trig(n)
    rows = [[st for _, st in trig], [ct for ct, _ in trig], [1] * n]
    k = 2
    while len(rows) < n:
        ang = [2 * sp.pi * k * i / n for i in range(n)]
        rows.append([sp.nsimplify(sp.cos(a)) for a in ang])
        if len(rows) < n:
            rows.append([sp.nsimplify(sp.sin(a)) for a in ang])
        k += 1
    labels = list(range(1, n + 1))
    sysm = S.polygon_system(n, chirality=chirality).transformed(sp.Matrix(rows), labels)
    return sysm, labels[3:]


def _theorems() -> list[Entry]:
    @cache
    def theorem(n: int, chirality: bool) -> tuple[S.Block, S.Block]:
        sysm, rest = complement_system(n, chirality=chirality)
        angles = [_theta(k) for k in rest] + [_phi(k) for k in rest]
        rows = [f"theta[{k}]" for k in rest] + [f"phi[{k}]" for k in rest]
        derived = sysm.block(rows, angles, isolated=True)
        m = len(angles)
        printed = S.Block(k_F * sp.eye(m), sp.Matrix([kappa * a for a in angles]),
                          derived.unknowns, tuple(angles))
        return printed, derived

    out = []
    for label, chirality, model, section in (("T2", False, ACHIRAL, "4C"), ("T3", True, FULL, "5")):
        for n in (4, 6):
            out.append(Entry(
                label, f"N={n}", f"the $2N-6$ remaining modes for $N = {n}$: no force or torque, "
                r"rate $\kappa/k_F$", section, model,
                printed=lambda n=n, c=chirality: theorem(n, c)[0],
                derived=_same(lambda n=n, c=chirality: theorem(n, c)[1]),
                note="variables: eq:150a and the harmonics cos, sin of 2..N/2"))
    return out


#: (axis block, sub-block of the branch) of each critical rate of Section IV D.
_CRITICAL_WHERE = {"omega0T": ("x", [0, 2]), "omega0R3": ("x", [1, 3]),
                   "omega0T3": ("z", [0, 3]), "omega0R": ("z", [1, 2])}



def _gx(a: bool) -> S.Block:
    return general("x", couplings=not a)


def _gz() -> S.Block:
    return general("z")


def _gjx(a: bool) -> S.ODE:
    return general_ode("x", couplings=not a)


def _gjz() -> S.ODE:
    return general_ode("z")


def _general_ctx(a: bool = False) -> dict:
    return {**P.general_coefficients(),
            named("Delta_T"): det(_gx(True).sub([0, 2])),
            named("Delta_R3"): det(_gx(True).sub([1, 3])),
            named("Delta_T3"): det(_gz().sub([0, 3])), named("Delta_R"): det(_gz().sub([1, 2]))}



def _general_critical(name: str) -> Callable[[bool], Claim]:
    def build(a: bool) -> Claim:
        axis, sub = _CRITICAL_WHERE[name]
        rates153 = P.eq153()
        block = _gx(a) if axis == "x" else _gz()
        w = rates153[name].xreplace(P.general_coefficients()).doit()
        branch = sp.numer(sp.together(own_rate(block.sub(sub))))
        return Claim(f"\\omega_0 = {sp.latex(rates153[name])}: \\text{{a static state exists "
                     "and the branch's growth rate vanishes}",
                     zero=(S.static_determinant(block).subs(omega0, w),
                           sp.expand(branch.subs(omega0, w))),
                     display=r"\det\left[M_{:,(U,\Omega)}\,\middle|\,-G\right] = 0"
                             r"\ \text{(the axis block has a static state) and the "
                             r"numerator of the branch's growth rate} = 0")
    return build


def _general_c153(a: bool) -> Claim | None:
    if not a:
        return None  # the in-plane rates have no closed form with the couplings
    wT = critical_rate(own_rate(_gx(True).sub([0, 2])))
    wR3 = critical_rate(own_rate(_gx(True).sub([1, 3])))
    wT3, wR = critical_rate(own_rate(_gz().sub([0, 3]))), critical_rate(own_rate(_gz().sub([1, 2])))
    return Claim(r"\omega_{0T3} < \omega_{0T},\ \omega_{0R} < \omega_{0R3}",
                 positive=(wT - wT3, wR3 - wR))


def _general_scaling(a: bool) -> Claim:
    J2 = two_ode()
    sub = {k_C: N / 2 * k_C, k_T: N / 2 * k_T, k_F: N / 2 * k_F}
    wT2, wR2 = critical_rate(J2.matrix[1, 1]), critical_rate(J2.matrix[0, 0])
    wT3, wR = critical_rate(own_rate(_gz().sub([0, 3]))), critical_rate(own_rate(_gz().sub([1, 2])))
    return Claim(r"\omega_{0T3},\ \omega_{0R} \text{ are eq:81e1, eq:81e2 with } "
                 r"k_{C,T,F} \mapsto (N/2)k_{C,T,F}",
                 zero=(wT3 - wT2.subs(sub, simultaneous=True),
                       wR - wR2.subs(sub, simultaneous=True)))


def _general_positivity(a: bool) -> Claim:
    return Claim(r"\Delta_T > 0,\ \Delta_{R3} > 0",
                 positive=(det(_gx(True).sub([0, 2])), det(_gx(True).sub([1, 3]))))


def _general_n() -> list[Entry]:
    gc = _ctx(P.general_coefficients)
    rates = P.in_plane_rates(N / 2)
    x, z, jx, jz, ctx = _gx, _gz, _gjx, _gjz, _general_ctx
    critical, c153, scaling = _general_critical, _general_c153, _general_scaling
    positivity = _general_positivity

    approx = {"approximation": "no-couplings", "errata": ("eq75-drops-KT-couplings",)}
    return [
        Entry("eq:151a", "", r"the $2\times2$ system in $(U_x, \dot{\tilde\theta}_1)$", "4C",
              ACHIRAL, printed=P.eq151a, derived=lambda a: x(a).sub([0, 2]), context=gc,
              **approx),
        Entry("eq:151b", "", r"the $2\times2$ system in $(\Omega_x, \dot{\tilde\phi}_1)$",
              "4C", ACHIRAL, printed=P.eq151b, derived=lambda a: x(a).sub([1, 3]), context=gc,
              **approx),
        Entry("eq:151c", "", r"$A_T$", "4C", ACHIRAL, printed=lambda: rates["A_T"],
              derived=lambda a: jx(a).matrix[0, 0], context=ctx, **approx),
        Entry("eq:151d", "", r"$A_{R3}$", "4C", ACHIRAL, printed=lambda: rates["A_R3"],
              derived=lambda a: jx(a).matrix[1, 1], context=ctx, **approx),
        Entry("eq:151d", "determinants", r"$\Delta_T$, $\Delta_{R3}$ (printed after eq:151d)",
              "4C", ACHIRAL, printed=lambda: sp.Matrix([rates["Delta_T"], rates["Delta_R3"]]),
              derived=_same(lambda: sp.Matrix([det(x(False).sub([0, 2])),
                                               det(x(False).sub([1, 3]))])),
              context=gc),
        Entry("eq:151d", "positivity", r"$\Delta_T, \Delta_{R3} > 0$", "4C", ACHIRAL,
              kind="claim", printed=positivity),
        Entry("eq:152a", "", r"the $2\times2$ system in $(U_z, \dot{\tilde\phi}_3)$", "4C",
              ACHIRAL, printed=P.eq152a, derived=_same(lambda: z().sub([0, 3])), context=gc,
              corrected=lambda: P._block([[named("C_D3"), k_T], [N * k_T, k_F]],
                                         [-omega0 * K_T * _phi(3), kappa * _phi(3)],
                                         P.eq152a().unknowns, P.eq152a().angles),
              errata=("eq152a-phi-sign",)),
        Entry("eq:152b", "", r"the $2\times2$ system in $(\Omega_z, \dot{\tilde\theta}_3)$",
              "4C", ACHIRAL, printed=P.eq152b, derived=_same(lambda: z().sub([1, 2])),
              context=gc,
              corrected=lambda: P._block(P.eq152b().matrix,
                                         [-omega0 * (K_F * _phi(3) + K_T * _theta(3)),
                                          kappa * _theta(3)],
                                         P.eq152b().unknowns, P.eq152b().angles),
              errata=("eq152a-phi-sign",)),
        Entry("eq:152c", "", r"$A_{T3}$", "4C", ACHIRAL, printed=P.eq152c,
              derived=_same(lambda: jz().matrix[0, 0]), context=ctx),
        Entry("eq:152d", "", r"$A_R$", "4C", ACHIRAL, printed=P.eq152d,
              derived=_same(lambda: jz().matrix[1, 1]), context=ctx),
        Entry("eq:152d", "determinants", r"the determinants printed after eq:152d "
              r"(as $\Delta_T$, $\Delta_{R3}$)", "4C", ACHIRAL, printed=P.eq152_determinants,
              derived=_same(lambda: sp.Matrix([det(z().sub([0, 3])), det(z().sub([1, 2]))])),
              context=gc,
              corrected=lambda: P.eq152_determinants().subs(
                  {named("C_D1"): named("C_D3"), named("C_R1"): named("C_R3")}),
              reading=r"named $\Delta_T$, $\Delta_{R3}$ in the print; they are the "
                      r"$\Delta_{T3}$, $\Delta_R$ of eq:152c-eq:152d",
              errata=("eq152c-determinants",)),
        Entry("eq:153a", "omega0T", r"$\omega_{0T}$", "4D", ACHIRAL, kind="claim",
              printed=critical("omega0T"), **approx),
        Entry("eq:153a", "omega0T3", r"$\omega_{0T3}$", "4D", ACHIRAL, kind="claim",
              printed=critical("omega0T3")),
        Entry("eq:153b", "omega0R", r"$\omega_{0R}$", "4D", ACHIRAL, kind="claim",
              printed=critical("omega0R")),
        Entry("eq:153b", "omega0R3", r"$\omega_{0R3}$", "4D", ACHIRAL, kind="claim",
              printed=critical("omega0R3"), **approx),
        Entry("eq:153c", "", r"$\omega_{0T3} < \omega_{0T}$, $\omega_{0R} < \omega_{0R3}$",
              "4D", ACHIRAL, kind="claim", printed=c153, approximation="no-couplings",
              errata=("eq153c-rotation-thresholds", "eq75-drops-KT-couplings")),
        Entry("Sec. 4D", "N/2 scaling", r"$\omega_{0T3}, \omega_{0R}$ from eq:81e1-eq:81e2 "
              r"with $k \mapsto (N/2)k$", "4D", ACHIRAL, kind="claim", printed=scaling),
    ]


def _chirality() -> list[Entry]:
    def corrected() -> S.Block:
        b = P.sec5_x_block()
        M = b.matrix.copy()
        for i in (2, 3):
            for j in (0, 1):
                M[i, j] = N / 2 * M[i, j]
        return S.Block(M, b.rhs, b.unknowns, b.angles)

    return [
        Entry("Sec. 5", "x block", r"the $4\times4$ system in $(U_1, \Omega_1, "
              r"\dot{\tilde\theta}_1, \dot{\tilde\phi}_1)$", "5", FULL, printed=P.sec5_x_block,
              derived=_same(lambda: general("x", chirality=True)),
              context=_ctx(P.general_coefficients), corrected=corrected,
              reading=r"the scalar entries read as the coefficients of $\sin\Theta_i$ in the "
                      r"vectors: $C_{TF1} \to -k_T$, $D_{TF1}, D_{TR1} \to k_D$, "
                      r"$C_{TR1} \to k_T + k_F$",
              errata=("sec5-x-block-hook-rows",)),
        Entry("5.9", "", r"the $\delta \to 0$ limit of eq:5.9 is the system of Section IV "
              r"($\tilde A_{R3T} = O(\delta)$)", "5", FULL,
              printed=lambda: general_ode("x", chirality=False, couplings=False),
              derived=lambda a: general_ode("x", chirality=False, couplings=not a),
              approximation="no-couplings",
              errata=("eq5_9-R3T-zeroth-order", "eq75-drops-KT-couplings"),
              note=r"printed: the ODEs of eq:151a-eq:151b; derived: those of the 4x4 system "
                   r"of Section V at $k_D = 0$"),
    ]


def _appendix_a() -> list[Entry]:
    t = S.lab_tensors()
    # eq:73a from eq:10 with A = A' + A~, by noncommutative algebra.
    Ap, ApT, At, AtT, C = sp.symbols("A' A'^T Atilde Atilde^T C", commutative=False)
    KC, KTF, KFT, KFF = sp.symbols("K_C K_TF K_FT K_FF", commutative=False)

    def eq73a_derived() -> sp.Expr:
        integrand = sp.expand((ApT + AtT) * C * (Ap + At))
        # the integrals of eq:m04 and eq:20: int C = K_C, int C A~ = K_TF,
        # int A~^T C = K_FT (= K_TF^T, C symmetric), int A~^T C A~ = K_FF; A' is constant
        return sp.expand(integrand.subs({AtT * C * At: KFF}).subs({C * At: KTF})
                         .subs({AtT * C: KFT}).subs({C: KC}))

    def sums() -> sp.Matrix:
        general_ = [S.polygon_sum(e)[0] for e in (S.s, S.c, S.s * S.c)]
        two_ = [sum(e.subs({S.c: ct, S.s: st}) for ct, st in S.polygon_trig(2))
                for e in (S.s, S.c, S.s * S.c)]
        return sp.Matrix(general_ + two_)

    rows = [("eq:71a", r"$\mathsf{K}_C^{(i)}$", P.eq71a, "K_C"),
            ("eq:72a", r"$\mathsf{K}_C^{(i)}\cdot\mathsf{A}'_i$", P.eq72a, "K_C A'"),
            ("eq:72b", r"$\mathsf{K}_{TF}^{(i)}$", P.eq72b, "K_TF"),
            ("eq:73b", r"$\mathsf{A}_i'^T\cdot\mathsf{K}_C^{(i)}\cdot\mathsf{A}'_i$", P.eq73b,
             "A'^T K_C A'"),
            ("eq:73c", r"$\mathsf{A}_i'^T\cdot\mathsf{K}_{TF}^{(i)}$", P.eq73c, "A'^T K_TF"),
            ("eq:73d", r"$\mathsf{K}_{FF}^{(i)}$", P.eq73d, "K_FF")]
    out = []
    for label, title, form, key in rows:
        extra: dict[str, Any] = {}
        if label == "eq:73c":
            extra = {"corrected": lambda: P.eq73c(corrected=True),
                     "errata": ("eq73c-cos-entries",)}
        out.append(Entry(label, "", title, "A", FULL, printed=form,
                         derived=_same(lambda key=key: t[key]), **extra))
    out.insert(3, Entry(
        "eq:73a", "", r"$\mathsf{K}_{RR}$ from eq:10 with $\mathsf{A}_i = \mathsf{A}'_i + "
        r"\tilde{\mathsf{A}}_i$", "A", FULL,
        printed=lambda: ApT * KC * Ap + ApT * KTF + KFT * Ap + KFF,
        derived=_same(eq73a_derived), note="noncommutative algebra, per flagellum"))
    out.append(Entry("App. A", "sums", r"$\sum_i\sin\Theta_i = \sum_i\cos\Theta_i = "
                     r"\sum_i\sin\Theta_i\cos\Theta_i = 0$ ($N \ge 3$, and $N = 2$)", "A", FULL,
                     printed=lambda: sp.zeros(6, 1), derived=_same(sums)))
    return out


def _torque_blocks(a: bool) -> dict[str, S.Block]:
    """The N = 2 blocks of the torque drive about the body normal (model (ii)); ``a``:
    the paper's approximation k_D = 0."""
    return two_blocks("normal", chirality=not a)


def _appendix_b_t14(a: bool) -> Claim | None:
    """eq:T14 as a claim: the torque-driven onset lies between the two rotation-given
    thresholds (needs the k_D = 0 reduction)."""
    if not a:
        return None  # the 2x2 reduction behind eq:T14 needs k_D = 0
    J = torque_ode(True).matrix
    b = _torque_blocks(True)
    defs = P.two_flagella_definitions()
    DR, DD = det(b["Omega_z"]), det(b["U_z"])
    CpD, CpR = defs[named("C'_D")], defs[named("C'_R")]
    kf = k_T + k_F
    proof_form = ((2 * ab(K_T * kf) * omega0 - ab(CpR) * kappa)
                  * (2 * ab(K_T * k_T) * omega0 - ab(CpD) * kappa)
                  + omega0**2 * ab(CpD) * K_F**2 * (ab(CpR) - 2 * ab(kf)))
    return Claim(r"\min\{\omega_{0T},\omega_{0R}\} \le \omega_0^* \le "
                 r"\max\{\omega_{0T},\omega_{0R}\}",
                 zero=(sp.cancel(J.det() * DR * DD).subs(M0, -K_F * omega0)
                       - proof_form.doit(),),
                 positive=((ab(CpR) - 2 * ab(kf)).doit(), DR, DD),
                 display=r"\begin{gathered}\Delta_R\Delta_D\det J = (2|K_T(k_T+k_F)|\omega_0"
                         r" - |C_R'|\kappa)(2|K_Tk_T|\omega_0 - |C_D'|\kappa) \\"
                         r" + \omega_0^2|C_D'|K_F^2(|C_R'| - 2|k_T+k_F|), \\"
                         r" |C_R'| - 2|k_T+k_F| = -(C_R + 2k_C + 2k_T) > 0,\quad"
                         r" \Delta_R, \Delta_D > 0\end{gathered}")

def _appendix_b_signs(printed_signs: bool) -> Callable[[bool], Claim]:
    """The signs of A_T, A_RT, A_R, A_TR for M_0 < 0: as printed, or as derived."""
    def build(a: bool) -> Claim:
        J = torque_ode(a).matrix
        A_R, A_RT, A_TR, A_T = J[0, 0], J[0, 1], J[1, 0], J[1, 1]
        if printed_signs:
            return Claim(r"A_T,\, A_{RT},\, A_R < 0,\quad A_{TR} > 0 \text{ for } M_0 < 0",
                         positive=(-A_T, -A_RT, -A_R, A_TR),
                         display=r"-A_T,\, -A_{RT},\, -A_R,\, A_{TR} > 0\ \text{for the "
                                 r"derived } J \text{ of eq:T11b at } M_0 < 0")
        # Within a statement the commas are thin-spaced, between statements \quad: the
        # page's wrapping breaks a long display at the latter only, one statement a line.
        return Claim(r"A_T,\, A_R,\, A_{TR} < 0,\quad A_{RT} > 0,\quad \det J > 0,\quad "
                     r"\operatorname{tr}J < 0 \text{ for } M_0 < 0",
                     positive=(-A_T, A_RT, -A_R, -A_TR, J.det(), -(A_R + A_T)),
                     display=r"-A_T,\, A_{RT},\, -A_R,\, -A_{TR},\, \det J,\, "
                             r"-\operatorname{tr}J > 0\ \text{for the derived } J "
                             r"\text{ at } M_0 < 0")
    return build


def _appendix_b() -> list[Entry]:
    rot, axis, normal = lin("rotation"), lin("axis"), lin("normal")
    wM = {omega0: -M0 / K_F}  # eq:T09, the equilibrium spin of a torque drive
    defs = P.two_flagella_definitions()
    tp, pp = _pm("theta", "+"), _pm("phi", "+")

    blocks = _torque_blocks
    ode_ii = torque_ode

    def t11_ctx(a: bool) -> dict:
        J, J_rot = ode_ii(a), two_ode()  # J_rot: rotation given, k_D = 0
        return {named("A_R"): J_rot.matrix[0, 0], named("A_T"): J_rot.matrix[1, 1],
                named("A_RT"): J.matrix[0, 1], named("A_TR"): J.matrix[1, 0]}

    def dets(a: bool) -> dict:
        b = blocks(True)
        return {**defs, named("Delta_D"): det(b["U_z"]), named("Delta_R"): det(b["Omega_z"])}

    approx = {"approximation": "no-chirality"}
    tb = {key: (lambda a, key=key: blocks(a)[key]) for key in ("U_z", "Omega_z", "U_y", "Omega_y")}
    out = [
        Entry("eq:T07", "", r"$\mathsf{Q}_0\cdot\mathsf{K}^{(0)}_{FT}\cdot\mathsf{R}^{-1}_i\cdot"
              r"\bm{U}$", "B", FULL, printed=P.eqT07,
              derived=_same(lambda: sp.Matrix([0, 0, (rot.T_U[2, :] * P.U_vec)[0]])),
              corrected=lambda: P.eqT07(corrected=True), errata=("eqT07-KF-for-KT",)),
        Entry("eq:T07", "rotation term", r"$\mathsf{Q}_0\cdot\mathsf{R}^{-1}_i\cdot"
              r"\mathsf{K}^{(i)}_{FR}\cdot\bm{\Omega}$ (after eq:T07)", "B", FULL,
              printed=P.eqT07_rotation_term,
              derived=_same(lambda: sp.Matrix([0, 0, (rot.T_O[2, :] * P.Omega_vec)[0]]))),
        Entry("eq:T09", "", r"the spin $\omega_0$ of a torque drive", "B", FULL, printed=P.eqT09,
              derived=_same(lambda: sp.solve(axis.T0[2], omega0)[0])),
        Entry("App. B", "motor (ii)", r"model (ii): $\mathsf{P}_0\cdot\tilde{\bm{M}}_{motor}"
              r"\simeq M_0(\theta_i\bm{e}_y - \phi_i\bm{e}_x)$", "B", FULL,
              printed=P.motor_bending_normal,
              derived=_same(lambda: sp.Matrix([*((normal.dT - rot.dT)[:2, :] * _q), 0]))),
        Entry("App. B", "motor (i)", r"model (i): $\mathsf{P}_0\cdot\tilde{\bm{M}}_{motor} = 0$",
              "B", FULL, printed=P.motor_bending_axis,
              derived=_same(lambda: sp.Matrix([*((axis.dT - rot.dT)[:2, :] * _q), 0]))),
        Entry("App. B", "model (i)", r"model (i) with $N = 2$ is the rotation-given problem",
              "B", FULL,
              printed=lambda: two("rotation", chirality=True).block(
                  ["F_z", "M_z", "theta[+]", "phi[+]"], [tp, pp]),
              derived=_same(lambda: two("axis", chirality=True).block(
                  ["F_z", "M_z", "theta[+]", "phi[+]"], [tp, pp])),
              constraints=wM, errata=("appB-model-i-general-N",),
              note="the z-axis block of both drives, chirality kept; the y-axis block is its "
                   "mirror; for N >= 3 the drives differ (see the erratum)"),
        Entry("eq:T10a1", "", r"the system in $(U_z, \dot\phi_+)$", "B", FULL,
              printed=P.eqT10a1, derived=_approx(lambda: tb["U_z"](False), lambda: tb["U_z"](True)),
              context=_ctx(lambda: defs), constraints=wM, corrected=lambda: P.eqT10a1(sign=-1),
              errata=("eqT10a1-motor-sign",), **approx),
        Entry("eq:T10a2", "", r"the system in $(\Omega_z, \dot\theta_+)$", "B", FULL,
              printed=P.eqT10a2, derived=lambda a: tb["Omega_z"](a),
              context=_ctx(lambda: defs), constraints=wM,
              corrected=lambda: P.eqT10a2(printed=False),
              errata=("eqT10a1-motor-sign", "eqT10a2-torque-row"), **approx),
        Entry("eq:T10b1", "", r"the system in $(U_y, \dot\theta_-)$", "B", FULL,
              printed=P.eqT10b1, derived=lambda a: tb["U_y"](a), context=_ctx(lambda: defs),
              constraints=wM, corrected=lambda: P.eqT10b1(sign=1), errata=("eqT10a1-motor-sign",),
              **approx),
        Entry("eq:T10b2", "", r"the system in $(\Omega_y, \dot\phi_-)$", "B", FULL,
              printed=P.eqT10b2, derived=lambda a: tb["Omega_y"](a), context=_ctx(lambda: defs),
              constraints=wM, corrected=lambda: P.eqT10b2(sign=-1), errata=("eqT10a1-motor-sign",),
              **approx),
        Entry("eq:T11b", "", r"the ODEs in $(\theta_+, \phi_+)$ (pattern; diagonal of eq:81d)",
              "B", FULL, printed=P.eqT11b, derived=ode_ii, context=t11_ctx, constraints=wM,
              **approx),
        Entry("eq:T12a", "", r"$A_T$", "B", FULL, printed=lambda: P.eqT12()["A_T"],
              derived=lambda a: ode_ii(a).matrix[1, 1], context=dets, constraints=wM, **approx),
        Entry("eq:T12b", "", r"$A_R$", "B", FULL, printed=lambda: P.eqT12()["A_R"],
              derived=lambda a: ode_ii(a).matrix[0, 0], context=dets, constraints=wM, **approx),
        Entry("eq:T13a", "", r"$A_{RT}$", "B", FULL, printed=P.eqT13a,
              derived=lambda a: ode_ii(a).matrix[0, 1], context=dets, constraints=wM,
              corrected=lambda: P.eqT13a(corrected=True),
              errata=("eqT13a-entries", "eqT10a1-motor-sign"), **approx),
        Entry("eq:T13b", "", r"$A_{TR}$", "B", FULL, printed=P.eqT13b,
              derived=lambda a: ode_ii(a).matrix[1, 0], context=dets, constraints=wM,
              corrected=lambda: P.eqT13b(corrected=True),
              errata=("eqT13b-sign", "eqT10a1-motor-sign"), **approx),
        Entry("App. B", "pullers", r"the signs of $A_T, A_{RT}, A_R, A_{TR}$ for $M_0 < 0$",
              "B", FULL, kind="claim", printed=_appendix_b_signs(True),
              corrected=_appendix_b_signs(False),
              domain={"M_0": -1}, constraints=wM, errata=("eqT13b-sign",), **approx),
        Entry("eq:T14", "", r"the torque-driven onset lies between $\omega_{0T}$ and "
              r"$\omega_{0R}$", "B", FULL, kind="claim", printed=_appendix_b_t14, constraints=wM,
              errata=("eqT14-assumptions",), **approx,
              note=r"proof: below $\min$ both diagonal entries are negative and, by the "
                   r"identity, $\det J > 0$: stable; at $\max$, $\operatorname{tr} J > 0$: "
                   r"unstable"),
    ]
    return out


#: The chapters that use each equation (the book's chapter ids), for the links of the
#: Verification table; tests/paper/test_ledger.py checks that each chapter mentions the label.
USED_IN: dict[str, tuple[str, ...]] = {
    "eq:90a0": ("02_model", "04_general_n", "80_beyond"),
    "eq:90a": ("02_model", "04_general_n", "05_chirality"),
    "eq:90b1": ("02_model", "04_general_n", "05_chirality", "06_torque_driven"),
    "eq:90c2": ("02_model", "05_chirality"),
    "eq:75": ("02_model", "03_two_flagella", "04_general_n", "05_chirality", "07_ecoli"),
    "Eq:ch02": ("02_model", "05_chirality"),
    "eq:72b": ("02_model",),
    "eq:81d01": ("03_two_flagella",), "eq:81d02": ("03_two_flagella",),
    "eq:81d03": ("03_two_flagella",), "eq:81d04": ("03_two_flagella", "06_torque_driven"),
    "eq:81d": ("03_two_flagella",), "eq:81d2a": ("03_two_flagella",),
    "eq:81d2c": ("03_two_flagella",),
    "eq:81e1": ("03_two_flagella", "06_torque_driven"),
    "eq:81e2": ("03_two_flagella", "06_torque_driven"),
    "eq:82a": ("01_rft", "03_two_flagella"), "eq:82b": ("01_rft", "03_two_flagella", "07_ecoli"),
    "eq:96b": ("04_general_n",), "eq:96d": ("04_general_n",),
    "eq:130a": ("04_general_n",), "eq:130b": ("04_general_n",), "eq:131a": ("04_general_n",),
    "eq:132a": ("04_general_n",), "eq:132b": ("04_general_n",),
    "eq:133": ("04_general_n", "05_chirality"), "eq:140": ("04_general_n",),
    "eq:151a": ("04_general_n", "05_chirality"), "eq:151b": ("04_general_n",),
    "eq:151c": ("04_general_n",), "eq:152a": ("04_general_n",), "eq:152b": ("04_general_n",),
    "eq:152c": ("04_general_n",), "eq:152d": ("04_general_n",),
    "eq:153a": ("04_general_n", "06_torque_driven", "07_ecoli"),
    "eq:153b": ("04_general_n", "06_torque_driven", "07_ecoli"),
    "eq:153c": ("04_general_n", "07_ecoli"),
    "T2": ("04_general_n",), "T3": ("05_chirality",), "5.9": ("05_chirality",),
    "eq:T07": ("06_torque_driven",), "eq:T09": ("06_torque_driven",),
    "eq:T10a1": ("06_torque_driven",), "eq:T10a2": ("06_torque_driven",),
    "eq:T10b1": ("06_torque_driven",), "eq:T10b2": ("06_torque_driven",),
    "eq:T11b": ("06_torque_driven",), "eq:T12a": ("06_torque_driven",),
    "eq:T12b": ("06_torque_driven",), "eq:T13a": ("06_torque_driven",),
    "eq:T13b": ("06_torque_driven",), "eq:T14": ("06_torque_driven",),
}


def _with_approximation_erratum(e: Entry) -> tuple[str, ...]:
    """The entry's errata and, for an entry verified under an approximation, the finding
    that records the approximation."""
    extra = (APPROXIMATIONS[e.approximation].erratum,) if e.approximation else ()
    return tuple(dict.fromkeys((*e.errata, *extra)))


@cache
def all_entries() -> tuple[Entry, ...]:
    """Every entry of the ledger, in the paper's order (keys unique).

    Returns
    -------
    tuple of Entry
        The entries of every section, in the paper's order, each with the chapters of
        :data:`USED_IN` for its label appended to its own ``used_in`` and, for an entry
        verified under an approximation, that approximation's erratum
        (:data:`~nflag.paper.ledger.approximations.APPROXIMATIONS`) appended to its
        ``errata`` (both without repeats).
        Built once and cached: every call returns the same tuple.

    Raises
    ------
    ValueError
        If two entries have the same :attr:`Entry.key`.
    """
    out = [*_section_2c(), *_matrices(), *_two_flagella(), *_rods(), *_general_sums(),
           *_three_flagella(), *_four_flagella(), *_general_n(), *_theorems(), *_chirality(),
           *_appendix_a(), *_appendix_b()]
    out = [replace(e, used_in=tuple(dict.fromkeys((*e.used_in, *USED_IN.get(e.label, ())))),
                   errata=_with_approximation_erratum(e)) for e in out]
    keys = [e.key for e in out]
    dup = {k for k in keys if keys.count(k) > 1}
    if dup:
        raise ValueError(f"duplicate ledger keys {sorted(dup)}")
    return tuple(out)
