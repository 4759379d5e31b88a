r"""The first-principles linearisation of Section 2, written symbolically (SymPy).

Everything the ledger calls *derived* comes from here, and nothing here is typed from
the paper's results: the inputs are the model of Section 2 only.

* The flagellum-frame tensors of eq:90a1, :math:`K_C^{(0)}`, :math:`K_{TF}^{(0)}`,
  :math:`K_{FF}^{(0)}`.
* The frame of flagellum :math:`i`, :math:`R_i = R(\Theta_i+\theta_i; e_z)\cdot B\cdot
  R(\phi_i; e_y)` (the composition whose expansion eq:90a0 prints; see
  :mod:`nflag.model.frames`), and the lab tensors :math:`K^{(i)} = R_i K^{(0)} R_i^T` (eq:50a).
* The balance of eq:m04, eq:10, eq:20 with :math:`A_i = A'_i + \tilde A_i`,
  :math:`A'_i = -[x^{(i)}]_\times` and the attachment point :math:`x^{(i)} = e^{(i)}`
  at rest on the unit sphere: flagellum force
  :math:`F_i = K_C U + (K_C A' + K_{TF})\Omega + K_{TF}\omega`, torque about the
  centre :math:`M_i = (A'^T K_C + K_{FT})U + (A'^T K_C A' + A'^T K_{TF} + K_{FT}A' +
  K_{FF})\Omega + (A'^T K_{TF} + K_{FF})\omega` and torque about the base
  :math:`\tilde M_i = K_{FT}U + (K_{FT}A' + K_{FF})\Omega + K_{FF}\omega`, with
  :math:`C_D U + \sum F_i = 0` (eq:06), :math:`C_R\Omega + \sum M_i = 0` (eq:11) and
  the hook balance :math:`P_i\cdot\tilde M_i + M_{elast} = 0` (eq:21a) or, for a
  torque drive, :math:`\tilde M_i + M_{elast} + M_{motor} = 0` (eq:21b, eq:T01).
* The hook torque :math:`M_{elast} = -\kappa\, e_{rest}\times e` (the first-order form
  of Section 2A's :math:`-\kappa\vartheta e_\perp`).

Linearising about the equilibrium :math:`U = \Omega = \dot\theta = \dot\phi = 0`
gives :math:`\mathcal{A}\Phi = b` (eq:90c): :math:`\mathcal{A}` is the coefficient
matrix at rest and :math:`b = -\partial_q r_0\, q`, where :math:`r_0(q)` is the residual
of the balance with only the prescribed spin (or motor torque) acting.

Two ways to evaluate the polygon are provided.  :func:`polygon_system` substitutes the
exact values of :math:`\cos\Theta_i, \sin\Theta_i` for a given N and returns the full
:math:`(2N+6)` system, which can then be rewritten in any angle variables
(:meth:`SymbolicSystem.transformed`).  :func:`general_block` works for a symbolic N:
each per-flagellum quantity is a trigonometric polynomial in :math:`\Theta_i`, written
as a Laurent polynomial in :math:`z = e^{i\Theta_i}`, and
:math:`\sum_i z_i^k = N[k \equiv 0 \bmod N]`; a sum with no harmonic of order
:math:`\ge N` is therefore :math:`N` times its mean, and the block records the highest
harmonic it met so that the N for which it holds is known, not assumed.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from typing import Literal, get_args

import sympy as sp

__all__ = [
    "AXES",
    "ODE",
    "Block",
    "Drive",
    "FlagellumLinearisation",
    "SymbolicSystem",
    "angle_symbol",
    "axis_pattern",
    "exact_det",
    "flagellum_linearisation",
    "flagellum_tensors",
    "frame",
    "general_block",
    "helix_averaged_drag",
    "helix_local_drag",
    "is_zero",
    "lab_tensors",
    "ode",
    "on_circle",
    "polygon_sum",
    "polygon_system",
    "polygon_trig",
    "rate_symbol",
    "rft_tensor",
    "rod_tensors",
    "skew",
    "solve_block",
    "static_determinant",
    "trig_coefficients",
]

# The model's constants with the signs of eq:90a1 (all negative; k_D of either sign) and
# the body drag C_D = -6 pi, C_R = -8 pi kept symbolic (negative) so that the
# derivation does not depend on the sphere.  With these assumptions SymPy evaluates the
# paper's absolute values |K_T k_T|, |C_D'|, ... itself.
k_C, K_C, k_T, K_T, k_F, K_F = sp.symbols("k_C K_C k_T K_T k_F K_F", negative=True)
k_D = sp.Symbol("k_D", real=True)
C_D, C_R = sp.symbols("C_D C_R", negative=True)
kappa = sp.Symbol("kappa", positive=True)
omega0 = sp.Symbol("omega_0", real=True)
M0 = sp.Symbol("M_0", real=True)
N = sp.Symbol("N", integer=True, positive=True)
#: cos and sin of a generic flagellum's Theta_i (per-flagellum identities hold on c^2+s^2=1)
c, s = sp.symbols("c s", real=True)
#: the perturbation angles of a generic flagellum
theta, phi = sp.symbols("theta phi", real=True)
#: e^{i Theta} for trigonometric sums over the polygon
_z = sp.Symbol("z", nonzero=True)

Drive = Literal["rotation", "axis", "normal"]
AXES = ("x", "y", "z")
_EYE = sp.eye(3)
#: B of eq:90a0: (e_x, e_y, e_z) of the flagellum at Theta = 0 -> (e_z, -e_y, e_x)
_B = sp.Matrix([[0, 0, 1], [0, -1, 0], [1, 0, 0]])


def skew(v: sp.Matrix) -> sp.Matrix:
    r""":math:`[v]_\times`, the matrix with :math:`[v]_\times w = v\times w`."""
    return sp.Matrix([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])


def _rot_z(ca, sa) -> sp.Matrix:
    return sp.Matrix([[ca, -sa, 0], [sa, ca, 0], [0, 0, 1]])


def _rot_y(ca, sa) -> sp.Matrix:
    return sp.Matrix([[ca, 0, sa], [0, 1, 0], [-sa, 0, ca]])


def frame(cT=c, sT=s, th=theta, ph=phi) -> sp.Matrix:
    r""":math:`R_i = R(\Theta_i + \theta_i; e_z)\cdot B\cdot R(\phi_i; e_y)`, exact in angles.

    ``c, s`` are :math:`\cos\Theta_i, \sin\Theta_i`.
    """
    return _rot_z(cT, sT) * _rot_z(sp.cos(th), sp.sin(th)) * _B * _rot_y(sp.cos(ph), sp.sin(ph))


def flagellum_tensors(*, chirality: bool = True) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """:math:`K_C^{(0)}, K_{TF}^{(0)}, K_{FF}^{(0)}` of eq:90a1 (``chirality=False``: k_D = 0)."""
    kD = k_D if chirality else 0
    KC0 = sp.diag(k_C, k_C, K_C)
    KTF0 = sp.Matrix([[kD, k_T, 0], [-k_T, kD, 0], [0, 0, K_T]])
    KFF0 = sp.diag(k_F, k_F, K_F)
    return KC0, KTF0, KFF0


def on_circle(expr: sp.Expr) -> sp.Expr:
    r"""Canonical form of a polynomial in ``c, s`` modulo :math:`c^2 + s^2 = 1`.

    Every power :math:`c^k` becomes :math:`c^{k \bmod 2}(1-s^2)^{\lfloor k/2\rfloor}`,
    so two polynomials agree on the unit circle iff their canonical forms are equal.
    """
    expr = sp.expand(expr)
    if not expr.has(c):
        return expr
    poly = sp.Poly(expr, c)
    out = sp.S.Zero
    for (k,), coeff in poly.terms():
        out += coeff * c ** (k % 2) * (1 - s**2) ** (k // 2)
    return sp.expand(out)


def is_zero(expr: sp.Expr) -> bool:
    """Whether ``expr`` is identically zero (rational in the symbols, ``c, s`` on the circle).

    ``|x|`` of a quantity of known sign is evaluated first; ``False`` means the
    canonical form is not zero, which for a rational function of independent symbols
    proves that it is not identically zero.
    """
    expr = sp.sympify(expr).doit()
    if expr == 0:
        return True
    num = sp.numer(sp.together(expr))
    return on_circle(num) == 0


@dataclass(frozen=True, eq=False)
class FlagellumLinearisation:
    r"""One flagellum's share of the linearised balance, as functions of ``c, s``.

    Coefficient blocks at rest (3x3): the force ``F_U, F_O, F_w``, the torque about the
    centre ``M_U, M_O, M_w`` and the torque about the base ``T_U, T_O, T_w`` (rows in
    the flagellum frame :math:`e_x^{(i)}, e_y^{(i)}, e^{(i)}`); the ``*_w`` blocks act on
    the flagellum's angular velocity relative to the body written in its own frame,
    :math:`(\dot\theta, \dot\phi, \omega_t)`.  ``dF, dM, dT`` (3x2, columns
    :math:`\theta, \phi`) are the derivatives of the residual at the equilibrium, where
    the spin :math:`\omega_0` (and the motor torque :math:`M_0`) act alone.
    ``T0`` is the base torque at the equilibrium (flagellum frame): its z component
    :math:`K_F\omega_0 + M_0` fixes the spin of a torque drive (eq:T09).
    """

    F_U: sp.Matrix
    F_O: sp.Matrix
    F_w: sp.Matrix
    M_U: sp.Matrix
    M_O: sp.Matrix
    M_w: sp.Matrix
    T_U: sp.Matrix
    T_O: sp.Matrix
    T_w: sp.Matrix
    dF: sp.Matrix
    dM: sp.Matrix
    dT: sp.Matrix
    T0: sp.Matrix

    def at(self, cT, sT) -> FlagellumLinearisation:
        """The same with ``c, s`` replaced by a flagellum's exact values."""
        sub = {c: cT, s: sT}
        return FlagellumLinearisation(
            **{name: getattr(self, name).xreplace(sub).applyfunc(sp.expand)
               for name in self.__dataclass_fields__}
        )


@cache
def flagellum_linearisation(drive: Drive = "rotation", *, chirality: bool = True
                            ) -> FlagellumLinearisation:
    r"""Per-flagellum first-principles linearisation (module docstring), in ``c, s``.

    ``drive`` is ``"rotation"`` (prescribed spin :math:`\omega_0`, Sections 2-5),
    ``"axis"`` (motor torque :math:`M_0 e^{(i)}`, Appendix B model (i)) or ``"normal"``
    (:math:`M_0 n^{(i)}`, model (ii)).  For the torque drives the equilibrium spin is
    the symbol :math:`\omega_0`, tied to :math:`M_0` by the z component of ``T0``.
    """
    if drive not in get_args(Drive):
        raise ValueError(f"drive must be 'rotation', 'axis' or 'normal', got {drive!r}")
    lin = _rotation_linearisation()
    if drive != "rotation":
        # The motor torque adds to the base torque only: M0 e(q) (model i) or M0 n (ii),
        # seen in the flagellum frame R(q)^T.
        R0, dR = _frame_derivatives()
        x = sp.Matrix([c, s, 0])
        m_lab = [M0 * dR[a][:, 2] for a in (0, 1)] if drive == "axis" else [sp.zeros(3, 1)] * 2
        m0 = M0 * (R0[:, 2] if drive == "axis" else x)
        dm = sp.Matrix.hstack(*[dR[a].T * m0 + R0.T * m_lab[a] for a in (0, 1)])
        lin = FlagellumLinearisation(**{
            **{k: getattr(lin, k) for k in lin.__dataclass_fields__},
            "dT": (lin.dT + dm).applyfunc(on_circle),
            "T0": (lin.T0 + R0.T * m0).applyfunc(on_circle),
        })
    if not chirality:
        lin = FlagellumLinearisation(**{k: getattr(lin, k).subs(k_D, 0)
                                        for k in lin.__dataclass_fields__})
    return lin


@cache
def _frame_derivatives() -> tuple[sp.Matrix, tuple[sp.Matrix, sp.Matrix]]:
    r""":math:`R_i` at rest and its derivatives in :math:`\theta, \phi` there."""
    Rq = frame()
    rest = {theta: 0, phi: 0}
    return Rq.subs(rest), (Rq.diff(theta).subs(rest), Rq.diff(phi).subs(rest))


@cache
def _rotation_linearisation() -> FlagellumLinearisation:
    KC0, KTF0, KFF0 = flagellum_tensors(chirality=True)
    R0, dR = _frame_derivatives()
    x = sp.Matrix([c, s, 0])  # attachment point = rest axis = outward normal (R = 1)
    Ap = -skew(x)
    X = skew(x)
    KC, KTF, KFF = (R0 * K * R0.T for K in (KC0, KTF0, KFF0))
    KFT = KTF.T
    e0 = R0[:, 2]
    # Derivatives at rest by the product rule: K(q) = R K0 R^T, e(q) = R e_z, and
    # F = K_TF w0 e, M = (A'^T K_TF + K_FF) w0 e, T = R^T (K_FF w0 e - kappa [x] e).
    dF, dM, dT = [], [], []
    for dRa in dR:
        dKTF = dRa * KTF0 * R0.T + R0 * KTF0 * dRa.T
        dKFF = dRa * KFF0 * R0.T + R0 * KFF0 * dRa.T
        de = dRa[:, 2]
        dF.append(omega0 * (dKTF * e0 + KTF * de))
        dM.append(omega0 * ((Ap.T * dKTF + dKFF) * e0 + (Ap.T * KTF + KFF) * de))
        dT.append(dRa.T * (omega0 * KFF * e0 - kappa * X * e0)
                  + R0.T * (omega0 * (dKFF * e0 + KFF * de) - kappa * X * de))
    blocks = {
        "F_U": KC, "F_O": KC * Ap + KTF, "F_w": KTF * R0,
        "M_U": Ap.T * KC + KFT,
        "M_O": Ap.T * KC * Ap + Ap.T * KTF + KFT * Ap + KFF,
        "M_w": (Ap.T * KTF + KFF) * R0,
        "T_U": R0.T * KFT, "T_O": R0.T * (KFT * Ap + KFF), "T_w": R0.T * KFF * R0,
        "dF": sp.Matrix.hstack(*dF), "dM": sp.Matrix.hstack(*dM), "dT": sp.Matrix.hstack(*dT),
        "T0": R0.T * KFF * omega0 * e0,
    }
    return FlagellumLinearisation(**{k: v.applyfunc(on_circle) for k, v in blocks.items()})


def lab_tensors(*, chirality: bool = True) -> dict[str, sp.Matrix]:
    r"""One flagellum's lab tensors at rest and the products Appendix A prints, in ``c, s``.

    :math:`K^{(i)} = R_i K^{(0)} R_i^T` (eq:50a) with :math:`R_i` at rest and
    :math:`A'_i = -[x^{(i)}]_\times`, :math:`x^{(i)} = (c, s, 0)`.  Keys: ``"K_C"``,
    ``"K_C A'"``, ``"K_TF"``, ``"A'^T K_C A'"``, ``"A'^T K_TF"``, ``"K_FF"``.
    """
    KC0, KTF0, KFF0 = flagellum_tensors(chirality=chirality)
    R0, _ = _frame_derivatives()
    KC, KTF, KFF = (R0 * K * R0.T for K in (KC0, KTF0, KFF0))
    Ap = -skew(sp.Matrix([c, s, 0]))
    out = {"K_C": KC, "K_C A'": KC * Ap, "K_TF": KTF, "A'^T K_C A'": Ap.T * KC * Ap,
           "A'^T K_TF": Ap.T * KTF, "K_FF": KFF}
    return {k: v.applyfunc(on_circle) for k, v in out.items()}


#: Section 3A: the drag coefficients, the length, the helix angle and phase of RFT.
C_n = sp.Symbol("C_n", negative=True)
gamma = sp.Symbol("gamma", positive=True)
L = sp.Symbol("L", positive=True)
Psi, beta = sp.symbols("Psi beta", real=True)


def rft_tensor(t: sp.Matrix) -> sp.Matrix:
    r"""The local resistance of eq:m01, :math:`C_t tt + C_n(1 - tt)`, :math:`C_t = \gamma C_n`."""
    tt = t * t.T
    return gamma * C_n * tt + C_n * (_EYE - tt)


def rod_tensors() -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    r""":math:`K_C^{(0)}, K_{TF}^{(0)}, K_{FF}^{(0)}` of a straight rod of length L (eq:m04, eq:20).

    :math:`\xi = \sigma e_z`, :math:`[\tilde A]_{pq} = \varepsilon_{pqr}\xi_r`, i.e.
    :math:`\tilde A = -[\xi]_\times` (eq:m05), integrated over :math:`\sigma \in [0, L]`.
    """
    sigma = sp.Symbol("sigma", positive=True)
    ez = sp.Matrix([0, 0, 1])
    C = rft_tensor(ez)
    At = -skew(sigma * ez)
    integral = [sp.integrate(m, (sigma, 0, L)) for m in (C, C * At, At.T * C * At)]
    return tuple(m.applyfunc(sp.expand) for m in integral)


def helix_local_drag() -> sp.Expr:
    r""":math:`dF\cdot e_x^{(i)}` per unit length and velocity for a segment with tangent
    :math:`t = \cos\Psi e_z + \sin\Psi(-\sin\beta e_x + \cos\beta e_y)` moving along
    :math:`e_x^{(i)}` (eq:m01)."""
    t = sp.Matrix([-sp.sin(Psi) * sp.sin(beta), sp.sin(Psi) * sp.cos(beta), sp.cos(Psi)])
    ex = sp.Matrix([1, 0, 0])
    return sp.expand((ex.T * rft_tensor(t) * ex)[0])


def helix_averaged_drag() -> sp.Expr:
    r"""The phase average :math:`\frac{1}{2\pi}\int_0^{2\pi}` of :func:`helix_local_drag` over
    :math:`\beta` (a fast rotation, Section 2B)."""
    return sp.expand(sp.integrate(helix_local_drag(), (beta, 0, 2 * sp.pi)) / (2 * sp.pi))


@cache
def polygon_trig(n: int) -> tuple[tuple[sp.Expr, sp.Expr], ...]:
    r"""Exact :math:`(\cos\Theta_i, \sin\Theta_i)`, :math:`\Theta_i = 2\pi(i-1)/n`."""
    out = []
    for i in range(n):
        ang = 2 * sp.pi * i / n
        out.append((sp.nsimplify(sp.cos(ang)), sp.nsimplify(sp.sin(ang))))
    return tuple(out)


def angle_symbol(group: str, label: object, *, tilde: bool = False) -> sp.Symbol:
    r"""The angle :math:`\theta_k` / :math:`\tilde\theta_k` (``group`` ``"theta"`` or ``"phi"``).

    One constructor for the derivation and the printed forms, so that both name the
    same SymPy symbol (``label`` 1, 2, ..., or ``"+"``, ``"-"``).
    """
    base = f"\\tilde{{\\{group}}}" if tilde else f"\\{group}"
    return sp.Symbol(f"{base}_{{{label}}}", real=True)


def rate_symbol(group: str, label: object, *, tilde: bool = False) -> sp.Symbol:
    r"""The rate :math:`\dot\theta_k` / :math:`\dot{\tilde\theta}_k` (display only)."""
    base = f"\\tilde{{\\{group}}}" if tilde else f"\\{group}"
    return sp.Symbol(f"\\dot{{{base}}}_{{{label}}}")


#: The rigid-body unknowns, for display.
U_SYMBOLS = sp.symbols("U_x U_y U_z")
OMEGA_SYMBOLS = sp.symbols("Omega_x Omega_y Omega_z")


@dataclass(frozen=True, eq=False)
class SymbolicSystem:
    r"""A linear system :math:`\mathcal{A}\Phi = b` with :math:`b` linear in the angles.

    ``rows`` and ``unknowns`` name the equations and the components of :math:`\Phi`;
    ``rhs`` is a column of expressions in the ``angles``.
    """

    A: sp.Matrix
    rhs: sp.Matrix
    rows: tuple[str, ...]
    unknowns: tuple[sp.Symbol, ...]
    angles: tuple[sp.Symbol, ...]

    def index(self, names: Sequence[str]) -> list[int]:
        return [self.rows.index(n) for n in names]

    def transformed(self, Tinv: sp.Matrix, labels: Sequence[object], *, tilde: bool = True,
                    groups: Sequence[str] = ("theta", "phi")) -> SymbolicSystem:
        r"""Rewrite the system in new angle variables :math:`\tilde q = T^{-1} q`.

        ``Tinv`` (n x n) defines the new variables of each angle group from the old
        ones (row k: the weights of :math:`\tilde\theta_k`).  The hook rows are
        combined with the same weights -- the row of :math:`\tilde\theta_k` is
        :math:`\sum_i (T^{-1})_{ki}` (row of :math:`\theta_i`) -- and the rates are
        substituted with :math:`T`.  ``labels`` name the new variables (``"+", "-"``
        for :math:`\theta_\pm`, or ``1, 2, 3`` with ``tilde=True``); the new rows are
        ``"theta[+]"`` etc.  A torque drive's axial rows and spins are combined the same
        way when ``"omega"`` is among the ``groups``.
        """
        n = Tinv.shape[0]
        T = Tinv.inv()
        size = self.A.shape[0]
        P = sp.eye(size)
        Q = sp.eye(size)
        rows = list(self.rows)
        unknowns = list(self.unknowns)
        angles = list(self.angles)
        angle_sub = {}
        for g in groups:
            r0 = self.rows.index(f"{g}_1")
            P[r0:r0 + n, r0:r0 + n] = Tinv
            Q[r0:r0 + n, r0:r0 + n] = T
            rows[r0:r0 + n] = [f"{g}[{k}]" for k in labels]
            if g == "omega":
                unknowns[r0:r0 + n] = [sp.Symbol(f"\\delta\\omega_{{{k}}}") for k in labels]
                continue
            unknowns[r0:r0 + n] = [rate_symbol(g, k, tilde=tilde) for k in labels]
            a0 = self.angles.index(angle_symbol(g, 1))
            new = [angle_symbol(g, k, tilde=tilde) for k in labels]
            for i, a in enumerate(self.angles[a0:a0 + n]):
                angle_sub[a] = sum(T[i, k] * new[k] for k in range(n))
            angles[a0:a0 + n] = new
        (Pd, Ad, Qd, rd), to_expr = _ring_matrices(P, self.A, Q, self.rhs)
        A = (Pd * Ad * Qd).to_Matrix().applyfunc(to_expr)
        rhs = (Pd * rd).to_Matrix().applyfunc(to_expr).xreplace(angle_sub).applyfunc(sp.expand)
        return SymbolicSystem(A, rhs, tuple(rows), tuple(unknowns), tuple(angles))

    def block(self, rows: Sequence[str], angles: Sequence[sp.Symbol], *,
              isolated: bool = False) -> Block:
        r"""The sub-system of ``rows`` in the unknowns those rows carry.

        The unknown of a row is the one whose rate it balances (``"F_y"`` carries
        :math:`U_y`, ``"M_z"`` :math:`\Omega_z`, ``"theta[-]"`` :math:`\dot\theta_-`).
        Whatever the rows contain outside the block (other unknowns, angles not in
        ``angles``) is the ``leak``: the block is a closed system iff it all vanishes.
        ``isolated=True`` also puts into the leak what the *other* rows contain of the
        block's unknowns and angles, so that an empty leak means the block is an
        invariant subsystem (its modes drive nothing else).
        """
        ri = self.index(rows)
        keep = set(angles)
        M = self.A.extract(ri, ri)
        others = [j for j in range(self.A.shape[1]) if j not in ri]
        leak = list(self.A.extract(ri, others)) if others else []
        rhs_rows = []
        for r in ri:
            expr = self.rhs[r]
            inside = sum((expr.coeff(a) * a for a in keep), sp.S.Zero)
            leak.append(sp.expand(expr - inside))
            rhs_rows.append(sp.expand(inside))
        if isolated:
            leak += list(self.A.extract(others, ri))
            leak += [self.rhs[r].coeff(a) for r in others for a in keep]
        return Block(M, sp.Matrix(rhs_rows), tuple(self.unknowns[j] for j in ri),
                     tuple(angles), tuple(leak))


@dataclass(frozen=True, eq=False)
class Block:
    r"""A small closed system :math:`M\dot x = G q` (rates and rigid-body velocities).

    ``matrix`` multiplies the ``unknowns``; ``rhs`` is a column of expressions in the
    ``angles``; ``leak`` lists everything the block's rows contain outside it (all zero
    for a closed block).
    """

    matrix: sp.Matrix
    rhs: sp.Matrix
    unknowns: tuple[sp.Symbol, ...]
    angles: tuple[sp.Symbol, ...]
    leak: tuple[sp.Expr, ...] = ()

    def sub(self, idx: Sequence[int]) -> Block:
        """The rows and columns ``idx``, with the other columns added to the leak."""
        idx = list(idx)
        rest = [j for j in range(self.matrix.shape[1]) if j not in idx]
        leak = list(self.leak) + [self.matrix[i, j] for i in idx for j in rest]
        return Block(self.matrix.extract(idx, idx), self.rhs.extract(idx, [0]),
                     tuple(self.unknowns[i] for i in idx), self.angles, tuple(leak))


@dataclass(frozen=True, eq=False)
class ODE:
    r"""Linear ODEs :math:`\dot q = J q` over ``variables`` (angles), with the leak of the
    blocks they were solved from (all zero iff the ODEs are closed)."""

    matrix: sp.Matrix
    variables: tuple[sp.Symbol, ...]
    leak: tuple[sp.Expr, ...] = ()


def _ring_matrices(*mats: sp.Matrix):
    r"""The matrices over one polynomial ring (algebraic numbers such as :math:`\sqrt3` as
    extra generators), and the map back to expressions.

    Exact linear algebra over a polynomial ring (``DomainMatrix``) is orders of magnitude
    faster than on SymPy expressions; a polynomial identity in an extra generator
    :math:`r` holds in particular at :math:`r = \sqrt 3`.
    """
    from sympy.polys.constructor import construct_domain
    from sympy.polys.matrices import DomainMatrix

    entries = [sp.expand(x) for m in mats for x in m]
    algebraic = {a for x in entries for a in x.atoms(sp.Pow)
                 if a.base.is_Number and not a.exp.is_Integer}
    gens = {a: sp.Dummy(f"r{k}") for k, a in enumerate(sorted(algebraic, key=str))}
    back = {v: k for k, v in gens.items()}
    K, elems = construct_domain([x.xreplace(gens) for x in entries])
    out, k = [], 0
    for m in mats:
        r, cols = m.shape
        rows = [elems[k + i * cols:k + (i + 1) * cols] for i in range(r)]
        out.append(DomainMatrix(rows, (r, cols), K))
        k += r * cols

    def to_expr(element) -> sp.Expr:
        expr = K.to_sympy(element)
        return sp.expand(expr.xreplace(back)) if back else expr

    return out, to_expr


def exact_det(M: sp.Matrix) -> sp.Expr:
    r""":math:`\det M`, expanded (polynomial-ring arithmetic)."""
    (A,), to_expr = _ring_matrices(M)
    return to_expr(A.det())


def solve_block(block: Block) -> sp.Matrix:
    """:math:`M^{-1}G` of a block over its angles: (adjugate . G) / det, each fraction
    reduced by its polynomial gcd (ring arithmetic, so the reduction is cheap)."""
    M = block.matrix
    G = sp.Matrix([[sp.expand(r).coeff(a) for a in block.angles] for r in block.rhs])
    (A, B), to_expr = _ring_matrices(M, G)
    ring = A.domain
    det = A.det()
    X = A.adjugate() * B
    out = []
    for i in range(X.shape[0]):
        for j in range(X.shape[1]):
            num = X[i, j].element
            g = ring.gcd(num, det)
            out.append(to_expr(ring.exquo(num, g)) / to_expr(ring.exquo(det, g)))
    return sp.Matrix(X.shape[0], X.shape[1], out)


def static_determinant(block: Block, rigid: Sequence[int] = (0, 1)) -> sp.Expr:
    r""":math:`\det[M_{:,rigid} \,|\, -G]` of an axis block, polynomial in :math:`\omega_0`.

    Its ODEs :math:`\dot q = Jq` have a zero eigenvalue iff a static state exists --
    rates zero, :math:`M_{:,rigid}(U, \Omega) = Gq` with :math:`q \ne 0` -- i.e. iff this
    determinant vanishes (for an invertible M, :math:`\det J = \pm` it :math:`/\det M`).
    The critical rotation rates are its roots.
    """
    M = block.matrix
    G = sp.Matrix([[sp.expand(r).coeff(a) for a in block.angles] for r in block.rhs])
    static = sp.Matrix.hstack(M.extract(list(range(M.shape[0])), list(rigid)), -G)
    return exact_det(static)


def ode(blocks: Sequence[Block], variables: Sequence[sp.Symbol]) -> ODE:
    r"""The ODEs of ``variables`` from the blocks that carry their rates.

    The rate of the angle :math:`X_k` is the unknown :math:`\dot X_k` of whichever block
    has it (:func:`rate_symbol`); a rate's coefficients on angles outside ``variables``
    join the leak, as do the blocks' own leaks.
    """
    variables = tuple(variables)
    rows: dict[sp.Symbol, dict[sp.Symbol, sp.Expr]] = {}
    leak: list[sp.Expr] = []
    for block in blocks:
        sol = solve_block(block)
        for r, unknown in enumerate(block.unknowns):
            for v in variables:
                if unknown == _rate_of(v):
                    rows[v] = {a: sol[r, k] for k, a in enumerate(block.angles)}
        leak += list(block.leak)
    missing = [v for v in variables if v not in rows]
    if missing:
        raise ValueError(f"no block carries the rates of {missing}")
    J = sp.Matrix([[rows[v].get(w, sp.S.Zero) for w in variables] for v in variables])
    leak += [coeff for v in variables for a, coeff in rows[v].items() if a not in variables]
    return ODE(J, variables, tuple(leak))


def _rate_of(angle: sp.Symbol) -> sp.Symbol:
    base, _, label = angle.name.rpartition("_{")
    return sp.Symbol(f"\\dot{{{base}}}_{{{label}")


@cache
def polygon_system(n: int, drive: Drive = "rotation", *, chirality: bool = True,
                   couplings: bool = True) -> SymbolicSystem:
    r"""The linearised balance of the regular n-gon (see :func:`_polygon_system`).

    ``couplings=False`` removes :math:`K_T` from :math:`\mathcal{A}` (it enters only
    through :math:`C_{C1}, C_{C2}` of Eq:ch03a), as eq:75 does.
    """
    full = _polygon_system(n, drive, chirality)
    if couplings:
        return full
    return SymbolicSystem(full.A.xreplace({K_T: 0}), full.rhs, full.rows, full.unknowns,
                          full.angles)


@cache
def _polygon_system(n: int, drive: Drive, chirality: bool) -> SymbolicSystem:
    r"""The linearised balance of the regular n-gon with exact trigonometric values.

    Unknowns :math:`\Phi = (U, \Omega, \dot\theta_1..\dot\theta_n,
    \dot\phi_1..\dot\phi_n)` in the ordering of eq:90c, plus the spin perturbations
    :math:`\delta\omega_i` for a torque drive (whose equilibrium spin :math:`\omega_0`
    satisfies eq:T09).  Rows: the force ``F_x..F_z``, the torque ``M_x..M_z``, the hook
    balances ``theta_i`` (along :math:`e_x^{(i)}`), ``phi_i`` (along :math:`e_y^{(i)}`)
    and, for a torque drive,
    the axial balances ``omega_i``.
    """
    lin = flagellum_linearisation(drive, chirality=chirality)
    trig = polygon_trig(n)
    per = [lin.at(ct, st) for ct, st in trig]
    torque = drive != "rotation"
    m = 3 if torque else 2
    size = 6 + m * n
    A = sp.zeros(size, size)
    A[:3, :3] = C_D * _EYE
    A[3:6, 3:6] = C_R * _EYE
    for f in per:
        A[:3, :3] += f.F_U
        A[:3, 3:6] += f.F_O
        A[3:6, :3] += f.M_U
        A[3:6, 3:6] += f.M_O
    ths = [angle_symbol("theta", i + 1) for i in range(n)]
    phs = [angle_symbol("phi", i + 1) for i in range(n)]
    angles = ths + phs
    rhs = sp.zeros(size, 1)
    for i, f in enumerate(per):
        # columns of flagellum i's rates: theta-dot, phi-dot (, spin) at 6 + k*n + i
        cols = [6 + k * n + i for k in range(m)]
        for k, col in enumerate(cols):
            A[:3, col] = f.F_w[:, k]
            A[3:6, col] = f.M_w[:, k]
            A[col, :3] = f.T_U[k, :]
            A[col, 3:6] = f.T_O[k, :]
            for k2, col2 in enumerate(cols):
                A[col, col2] = f.T_w[k, k2]
        q = sp.Matrix([ths[i], phs[i]])
        rhs[:3, 0] += -f.dF * q
        rhs[3:6, 0] += -f.dM * q
        for k, col in enumerate(cols):
            rhs[col, 0] += -(f.dT[k, :] * q)[0]
    A = A.applyfunc(sp.expand)
    rhs = rhs.applyfunc(sp.expand)
    names = ("theta", "phi", "omega")[:m]
    rows = ("F_x", "F_y", "F_z", "M_x", "M_y", "M_z",
            *(f"{g}_{i + 1}" for g in names for i in range(n)))
    rates = [rate_symbol(g, i + 1) for g in ("theta", "phi") for i in range(n)]
    if torque:
        rates += [sp.Symbol(f"\\delta\\omega_{{{i + 1}}}") for i in range(n)]
    return SymbolicSystem(A, rhs, rows, (*U_SYMBOLS, *OMEGA_SYMBOLS, *rates), tuple(angles))


def _laurent(expr: sp.Expr) -> dict[int, sp.Expr]:
    """Fourier coefficients of a trigonometric polynomial in ``c, s``: ``{k: a_k}`` with
    ``expr = sum_k a_k e^{i k Theta}`` (nonzero ones only)."""
    expr = sp.expand(sp.sympify(expr))
    if not expr.has(c, s):
        return {0: expr} if expr != 0 else {}
    degree = sp.Poly(expr, c, s).total_degree()
    sub = {c: (_z + 1 / _z) / 2, s: (_z - 1 / _z) / (2 * sp.I)}
    poly = sp.Poly(sp.expand(expr.subs(sub) * _z**degree), _z)
    out = {k - degree: sp.expand(coeff) for (k,), coeff in poly.terms()}
    return {k: v for k, v in out.items() if v != 0}


def polygon_sum(expr: sp.Expr) -> tuple[sp.Expr, int]:
    r""":math:`\sum_{i=1}^N f(\Theta_i)` for symbolic N, and the highest harmonic of f.

    Returns ``(N * mean, k_max)``: the sum equals ``N * mean`` for every
    :math:`N > k_{max}` (a harmonic of order k sums to zero unless N divides k).
    """
    coeffs = _laurent(expr)
    k_max = max((abs(k) for k in coeffs), default=0)
    return sp.expand(N * coeffs.get(0, sp.S.Zero)), k_max


def trig_coefficients(expr: sp.Expr) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """``(a, b, d)`` with ``expr = a + b cos + d sin`` on the circle.

    Raises if ``expr`` has a harmonic of order 2 or more (it would not be a combination
    of the symmetry-adapted variables of eq:150a-eq:150b).
    """
    coeffs = _laurent(expr)
    if any(abs(k) > 1 for k in coeffs):
        raise ValueError(f"{expr} has harmonics beyond the first")
    c1, cm1 = coeffs.get(1, sp.S.Zero), coeffs.get(-1, sp.S.Zero)
    return (coeffs.get(0, sp.S.Zero), sp.expand(c1 + cm1), sp.expand(sp.I * (c1 - cm1)))


def axis_pattern(axis: str) -> sp.Expr:
    r"""The weight :math:`p_j(\Theta)` of eq:150a-eq:150b: sin (x), cos (y), 1 (z)."""
    return {"x": s, "y": c, "z": sp.S.One}[axis]


@cache
def general_block(axis: str, *, chirality: bool = True, couplings: bool = True
                  ) -> tuple[Block, int]:
    r"""The :math:`4\times4` system of one body axis for a symbolic N (eq:150a-eq:150b).

    Unknowns :math:`(U_j, \Omega_j, \dot{\tilde\theta}_j, \dot{\tilde\phi}_j)`, angles
    :math:`(\tilde\theta_j, \tilde\phi_j)` with :math:`j` = 1, 2, 3 for x, y, z; the rows
    are the force and the torque along the axis and the hook balances weighted by
    :math:`p_j(\Theta_i)` (:func:`axis_pattern`) and summed over the flagella.  A rate
    or angle enters a force or torque row through :math:`\sum_i f(\Theta_i)\theta_i`
    with f a combination of 1, cos, sin (checked), i.e. through the variables of
    eq:150a.  The leak holds the rows' coefficients on the other axes' unknowns and
    angles.  Returns the block and the highest harmonic met in a polygon sum: the block
    holds for every N above it.
    """
    lin = flagellum_linearisation("rotation", chirality=chirality)
    j = AXES.index(axis)
    p = axis_pattern(axis)
    tilde = {g: {a: angle_symbol(g, k + 1, tilde=True) for k, a in enumerate(AXES)}
             for g in ("theta", "phi")}
    # eq:150a: the harmonic 1 multiplies theta~3, cos theta~2, sin theta~1
    harmonic_axis = ("z", "y", "x")
    k_max = 0

    def summed(expr: sp.Expr) -> sp.Expr:
        nonlocal k_max
        value, k = polygon_sum(expr)
        k_max = max(k_max, k)
        return value

    def by_axis(expr: sp.Expr) -> dict[str, sp.Expr]:
        return dict(zip(harmonic_axis, trig_coefficients(expr), strict=True))

    rows: list[tuple[dict[tuple[str, str], sp.Expr], sp.Expr]] = []
    for name, (XU, XO, Xw, dX) in (("force", (lin.F_U, lin.F_O, lin.F_w, lin.dF)),
                                    ("torque", (lin.M_U, lin.M_O, lin.M_w, lin.dM))):
        body = C_D if name == "force" else C_R
        coeffs = {}
        for k, a in enumerate(AXES):
            coeffs[("U", a)] = summed(XU[j, k]) + (body if (k == j and name == "force") else 0)
            coeffs[("O", a)] = summed(XO[j, k]) + (body if (k == j and name == "torque") else 0)
        for col, g in enumerate(("theta", "phi")):
            for a, w in by_axis(Xw[j, col]).items():
                coeffs[(g, a)] = w
        rhs = sum((w * tilde[g][a] for col, g in enumerate(("theta", "phi"))
                   for a, w in by_axis(-dX[j, col]).items()), sp.S.Zero)
        rows.append((coeffs, sp.expand(rhs)))
    for hook, g_row in enumerate(("theta", "phi")):
        coeffs = {}
        for k, a in enumerate(AXES):
            coeffs[("U", a)] = summed(p * lin.T_U[hook, k])
            coeffs[("O", a)] = summed(p * lin.T_O[hook, k])
        rhs = sp.S.Zero
        for col, g in enumerate(("theta", "phi")):
            # The hook rows' own coefficients must not depend on Theta_i, or the weighted
            # sum would not be a combination of the variables of eq:150a.
            if lin.T_w[hook, col].has(c, s) or lin.dT[hook, col].has(c, s):
                raise ValueError(f"the {g_row} hook row depends on Theta_i")
            coeffs[(g, axis)] = lin.T_w[hook, col]
            rhs += -lin.dT[hook, col] * tilde[g][axis]
        rows.append((coeffs, sp.expand(rhs)))
    cols = [("U", axis), ("O", axis), ("theta", axis), ("phi", axis)]
    M = sp.Matrix([[r[0].get(key, sp.S.Zero) for key in cols] for r in rows])
    inside_angles = (tilde["theta"][axis], tilde["phi"][axis])
    leak: list[sp.Expr] = []
    rhs_rows = []
    for coeffs, rhs in rows:
        outside = [sp.sympify(v) for key, v in coeffs.items() if key not in cols]
        # K_T leaves the matrix only (the couplings), never the propulsion on the right
        leak += [v if couplings else v.subs(K_T, 0) for v in outside]
        inside = sum((rhs.coeff(a) * a for a in inside_angles), sp.S.Zero)
        leak.append(sp.expand(rhs - inside))
        rhs_rows.append(sp.expand(inside))
    if not couplings:
        M = M.subs(K_T, 0)
    unknowns = (U_SYMBOLS[j], OMEGA_SYMBOLS[j], rate_symbol("theta", j + 1, tilde=True),
                rate_symbol("phi", j + 1, tilde=True))
    return Block(M, sp.Matrix(rhs_rows), unknowns, inside_angles, tuple(leak)), k_max
