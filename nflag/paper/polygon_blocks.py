r"""The 2x2 blocks of Section 4 in the paper's own variables: printed, verified, computed.

Section 4 splits the :math:`(2N+6)` linear problem of the regular polygon (eq:90c) into
pairs, each made of one rigid-body unknown and one combination of hook angles:

=========  =================  ==============================  ======================
pair       unknowns           paper, N = 3 (Section 4A)       paper, any N (eq:150)
=========  =================  ==============================  ======================
``Tx``     :math:`U_x, \dot{\tilde\theta}_1`     eq:130a                 eq:151a
``Rx``     :math:`\Omega_x, \dot{\tilde\phi}_1`  eq:130b                 eq:151b
``Tz``     :math:`U_z, \dot{\tilde\phi}_3`       eq:132a                 eq:152a
``Rz``     :math:`\Omega_z, \dot{\tilde\theta}_3` eq:132b                 eq:152b
=========  =================  ==============================  ======================

A pair is written
:math:`\mathsf M\,(X, \dot{\tilde a})^T = \mathsf R\,(\tilde\theta_k, \tilde\phi_k)^T`
with :math:`X` the rigid-body unknown and :math:`k` the index of the combination; its
two rows are the force (or torque) balance and the hook balance combined with the same
weights as the angles.  This module

* builds the paper's changes of variables (:func:`adapted_variables`: Section 4A for
  N = 3, Section 4B for N = 4 as printed or corrected, eq:150a-eq:150b completed by
  Fourier modes for any N),
* rewrites the first-principles system of :func:`nflag.model.linear.linear_system` in them
  (:func:`transform`) and reads each pair off it (:func:`pair`),
* types the pairs as printed (:func:`printed_pairs`) and as verified
  (:func:`verified_pairs`), and the reduced matrices eq:131a and eq:133 with the
  coefficients typed after them (:func:`printed_reduced`),
* and gives the rigid-body motion of each mode of a reduced block (:func:`block_modes`),
  to tell what a sign in a coupling changes (the sense of rotation of the cell).

Rotation drive, chirality neglected as in Sections 3-4 (:math:`k_D = 0`): the
first-principles x pairs then differ from the printed ones only by the
translation-rotation coupling :math:`C_{C1} = \sum_i K_T\cos^2\Theta_i` (Eq:ch02+1),
which eq:75 drops; :func:`pair` reports it as the pair's ``outside_coupling``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

from nflag._docs import shared_parameters
from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model.frames import polygon_angles
from nflag.model.linear import LinearSystem
from nflag.polygon.symmetry import drag_sums, eig2
from nflag.validation import (
    ParameterError,
    require_flagellum,
    require_integer,
    require_positive_scalar,
    require_real_scalar,
    require_shape,
)

__all__ = [
    "PAIRS",
    "Pair",
    "adapted_variables",
    "block_modes",
    "pair",
    "pair_labels",
    "pair_modes",
    "pair_rates",
    "printed_pairs",
    "printed_reduced",
    "printed_threshold",
    "reverse_phi",
    "transform",
    "verified_pairs",
]

Scheme = Literal["section4A", "section4B", "section4B-printed", "eq150"]

#: The four pairs: (row of the rigid-body unknown in eq:90c, angle family, index k).
#: Row 0..5 = U_x, U_y, U_z, Omega_x, Omega_y, Omega_z.
PAIRS: dict[str, tuple[int, str, int]] = {
    "Tx": (0, "theta", 1),
    "Rx": (3, "phi", 1),
    "Tz": (2, "phi", 3),
    "Rz": (5, "theta", 3),
}


def pair_labels(N: int) -> dict[str, str]:
    """The paper's equation label of each pair: Section 4A for N = 3, eq:151a-eq:152b else."""
    N = require_integer("N", N, 3)
    if N == 3:
        return {"Tx": "eq:130a", "Rx": "eq:130b", "Tz": "eq:132a", "Rz": "eq:132b"}
    return {"Tx": "eq:151a", "Rx": "eq:151b", "Tz": "eq:152a", "Rz": "eq:152b"}


def adapted_variables(N: int, scheme: Scheme = "eq150") -> np.ndarray:
    r"""Rows :math:`V_{ki}` of the change of variables
    :math:`\tilde\theta_k = \sum_i V_{ki}\theta_i`.

    The same matrix acts on the :math:`\phi_i`.

    ``"section4A"`` (N = 3): :math:`\theta_2-\theta_3,\ 2\theta_1-\theta_2-\theta_3,\
    \theta_1+\theta_2+\theta_3`.
    ``"section4B"`` (N = 4): :math:`\theta_2-\theta_4,\ \theta_1-\theta_3,\
    \theta_1+\theta_2+\theta_3+\theta_4,\ \theta_1-\theta_2+\theta_3-\theta_4`;
    ``"section4B-printed"`` the same with :math:`\tilde\theta_3 = \theta_1+\theta_2+\theta_3`
    as typed in Section 4B.
    ``"eq150"`` (any N >= 3): :math:`\sum\theta_i\sin\Theta_i,\ \sum\theta_i\cos\Theta_i,\
    \sum\theta_i` (eq:150a), completed by the Fourier modes :math:`\cos m\Theta_i,
    \sin m\Theta_i` (:math:`2 \le m < N/2`) and, for even N, :math:`(-1)^{i-1}`:
    the combinations that exert no force or torque (the proof of Theorem 4.1).
    """
    N = require_integer("N", N, 3)
    if scheme == "section4A":
        if N != 3:
            raise ParameterError("the variables of Section 4A are for N = 3")
        return np.array([[0.0, 1.0, -1.0], [2.0, -1.0, -1.0], [1.0, 1.0, 1.0]])
    if scheme in ("section4B", "section4B-printed"):
        if N != 4:
            raise ParameterError("the variables of Section 4B are for N = 4")
        third = [1.0, 1.0, 1.0, 0.0] if scheme == "section4B-printed" else [1.0, 1.0, 1.0, 1.0]
        return np.array([[0.0, 1.0, 0.0, -1.0], [1.0, 0.0, -1.0, 0.0], third,
                         [1.0, -1.0, 1.0, -1.0]])
    if scheme != "eq150":
        raise ParameterError(f"unknown scheme {scheme!r}")
    Th = polygon_angles(N)
    rows = [np.sin(Th), np.cos(Th), np.ones(N)]
    for m in range(2, (N + 1) // 2):
        rows += [np.cos(m * Th), np.sin(m * Th)]
    if N % 2 == 0:
        rows.append(np.cos(N // 2 * Th))
    return np.array(rows)


def transform(system: LinearSystem, V: np.ndarray) -> LinearSystem:
    r"""The system :math:`\mathcal A\Phi = \mathcal B q` in the variables :math:`\tilde q = Wq`.

    :math:`W = \operatorname{diag}(V, V)`; the unknowns become
    :math:`(U, \Omega, W\dot q)` and the hook rows are combined with the weights of the
    angles, as the paper does: :math:`\tilde{\mathcal A} = P\mathcal A P^{-1}`,
    :math:`\tilde{\mathcal B} = P\mathcal B W^{-1}` with :math:`P = \operatorname{diag}(1_6, W)`.
    """
    if not isinstance(system, LinearSystem):
        raise ParameterError(f"system must be a LinearSystem, got {type(system).__name__}")
    n = (system.A.shape[0] - 6) // 2
    V = require_shape("V", V, (n, n))
    N = V.shape[0]
    W = np.zeros((2 * N, 2 * N))
    W[:N, :N] = V
    W[N:, N:] = V
    P = np.eye(2 * N + 6)
    P[6:, 6:] = W
    Wi = np.linalg.inv(W)
    Pi = np.eye(2 * N + 6)
    Pi[6:, 6:] = Wi
    return LinearSystem(A=P @ system.A @ Pi, B=P @ system.B @ Wi)


@dataclass(frozen=True)
class Pair:
    r"""One 2x2 pair
    :math:`\mathsf M (X, \dot{\tilde a}) = \mathsf R (\tilde\theta_k, \tilde\phi_k)`.

    ``outside_coupling`` is the largest entry of the pair's two rows outside its own columns (in
    :math:`\tilde{\mathcal A}` and :math:`\tilde{\mathcal B}`), relative to the largest
    entry of ``M``: zero when the pair is closed, :math:`|C_{C1}|/\max|M|` for the
    first-principles x pairs (Eq:ch02+1).
    """

    M: np.ndarray
    R: np.ndarray
    outside_coupling: float


def pair(system: LinearSystem, name: str) -> Pair:
    """Read pair ``name`` (a key of :data:`PAIRS`) off a :func:`transform` ed system."""
    if name not in PAIRS:
        raise ParameterError(f"pair must be one of {sorted(PAIRS)}, got {name!r}")
    if not isinstance(system, LinearSystem):
        raise ParameterError(f"system must be a LinearSystem, got {type(system).__name__}")
    row, family, k = PAIRS[name]
    N = (system.A.shape[0] - 6) // 2
    col = 6 + (k - 1) + (N if family == "phi" else 0)
    rows = [row, col]
    angle_cols = [k - 1, N + k - 1]
    M = system.A[np.ix_(rows, [row, col])]
    R = system.B[np.ix_(rows, angle_cols)]
    others_A = np.delete(system.A[rows], [row, col], axis=1)
    others_B = np.delete(system.B[rows], angle_cols, axis=1)
    scale = float(np.abs(M).max())
    outside = max(float(np.abs(others_A).max(initial=0.0)),
                  float(np.abs(others_B).max(initial=0.0)))
    return Pair(M=M, R=R, outside_coupling=outside / scale)


def reverse_phi(p: Pair, name: str) -> Pair:
    r"""The same pair written for :math:`\phi' = -\phi` (tilt measured towards :math:`-z`).

    The right-hand side's :math:`\tilde\phi` column changes sign; for the pairs whose rate
    is :math:`\dot{\tilde\phi}` (``Rx``, ``Tz``) the rate and the hook row do too, the
    row being combined, as the paper does, so that its right-hand side is
    :math:`+\kappa\tilde\phi'`: :math:`\mathsf M' = D\mathsf MD`,
    :math:`\mathsf R' = D\mathsf RE` with
    :math:`E = \operatorname{diag}(1, -1)` and :math:`D = E` or :math:`1`.
    """
    if name not in PAIRS:
        raise ParameterError(f"pair must be one of {sorted(PAIRS)}, got {name!r}")
    E = np.diag([1.0, -1.0])
    D = E if PAIRS[name][1] == "phi" else np.eye(2)
    return Pair(M=D @ p.M @ D, R=D @ p.R @ E, outside_coupling=p.outside_coupling)


def _printed():
    """The printed forms (:mod:`nflag.paper.ledger.printed`), the source of
    :func:`printed_pairs` and :func:`printed_reduced`; imported on first use (the ledger
    costs about a second to import)."""
    from nflag.paper.ledger import printed

    return printed


def _coefficients(N: int, f: FlagellumConstants, kappa: float, omega0: float,
                  body: BodyDrag | None) -> dict[str, float]:
    """The coefficients of the printed pairs: the one place their inputs are checked."""
    N = require_integer("N", N, 2)
    f = require_flagellum(f, "f")
    kappa = require_positive_scalar("kappa", kappa)
    omega0 = require_real_scalar("omega0", omega0)
    d = {k: float(v) for k, v in drag_sums(N, f, body).items()}
    d.update(kT=f.k_T, kF=f.k_F, kf=f.k_T + f.k_F, wT=omega0 * f.K_T, wF=omega0 * f.K_F,
             kappa=float(kappa))
    return d


def printed_pairs(N: int, f: FlagellumConstants, kappa: float, omega0: float,
                  body: BodyDrag | None = None) -> dict[str, Pair]:
    r"""The pairs as typed in the paper: eq:130a-eq:132b for N = 3, eq:151a-eq:152b else.

    The drag sums are eq:96b, eq:96d.  For N = 3, with :math:`s = \sqrt3`:

    * eq:130a :math:`[[C_{D1}, -\tfrac s2 k_T], [-s k_T, k_F]]`, right-hand side
      :math:`(\tfrac s2\omega_0K_T\tilde\theta_1, \kappa\tilde\theta_1)`;
    * eq:130b :math:`[[C_{R1}, -\tfrac s2 (k_T+k_F)], [-s(k_T+k_F), k_F]]`,
      :math:`(\tfrac s2\omega_0(K_F\tilde\theta_1 - K_T\tilde\phi_1), \kappa\tilde\phi_1)`;
    * eq:132a :math:`[[C_{D3}, -k_T], [-k_T, k_F]]`,
      :math:`(-\omega_0K_T\tilde\phi_3, \kappa\tilde\phi_3)`;
    * eq:132b :math:`[[C_{R3}, k_T+k_F], [3(k_T+k_F), k_F]]`,
      :math:`(-\omega_0(K_F\tilde\phi_3 - K_T\tilde\theta_3), \kappa\tilde\theta_3)`.

    For N >= 3 in the variables eq:150a-eq:150b, with :math:`S = N/2`:

    * eq:151a :math:`[[C_{D1}, -k_T], [-Sk_T, k_F]]`,
      :math:`(\omega_0K_T\tilde\theta_1, \kappa\tilde\theta_1)`;
    * eq:151b :math:`[[C_{R1}, k_T+k_F], [S(k_T+k_F), k_F]]`,
      :math:`(\omega_0(K_F\tilde\theta_1 - K_T\tilde\phi_1), \kappa\tilde\phi_1)`;
    * eq:152a :math:`[[C_{D3}, -k_T], [-Nk_T, k_F]]`,
      :math:`(\omega_0K_T\tilde\phi_3, \kappa\tilde\phi_3)`;
    * eq:152b :math:`[[C_{R3}, k_T+k_F], [N(k_T+k_F), k_F]]`,
      :math:`(\omega_0(K_F\tilde\phi_3 - K_T\tilde\theta_3), \kappa\tilde\theta_3)`.

    ``N = 3`` gives the Section 4A forms; pass ``N`` > 3 for the general ones.
    """
    f = require_flagellum(f, "f")
    c = _coefficients(N, f, kappa, omega0, body)
    printed = _printed()
    values = dict(f.as_dict(), **c, N=N, omega_0=omega0)
    out = {}
    # pair_labels(N), also for N = 2 (the general forms at N = 2, as before).
    labels = pair_labels(3) if N == 3 else pair_labels(4)
    for name, label in labels.items():
        # Columns (theta~_k, phi~_k): the angles of the pair's index k.
        k = PAIRS[name][2]
        angles = tuple(printed.angle_symbol(g, k, tilde=True) for g in ("theta", "phi"))
        M, R = printed.numeric(label.replace(":", ""), angles=angles)(**values)
        out[name] = Pair(M, R, 0.0)
    return out


def verified_pairs(N: int, f: FlagellumConstants, kappa: float, omega0: float,
                   body: BodyDrag | None = None) -> dict[str, Pair]:
    r"""The pairs as the first-principles system gives them (chirality and :math:`C_{C1}` aside).

    N = 3 (Section 4A variables): eq:130a as printed;
    :math:`[[C_{R1}, \tfrac s2(k_T+k_F)], [s(k_T+k_F), k_F]]` for eq:130b;
    :math:`[[C_{D3}, k_T], [3k_T, k_F]]` with
    :math:`(-\omega_0K_T\tilde\phi_3, \kappa\tilde\phi_3)` for eq:132a; eq:132b's matrix with
    :math:`(-\omega_0(K_F\tilde\phi_3 + K_T\tilde\theta_3), \kappa\tilde\theta_3)`.
    N > 3 (eq:150 variables): eq:151a, eq:151b as printed;
    :math:`[[C_{D3}, k_T], [Nk_T, k_F]]` with
    :math:`(-\omega_0K_T\tilde\phi_3, \kappa\tilde\phi_3)` for eq:152a; eq:152b's matrix with
    :math:`(-\omega_0(K_F\tilde\phi_3 + K_T\tilde\theta_3), \kappa\tilde\theta_3)`.
    """
    c = _coefficients(N, f, kappa, omega0, body)
    kT, kF, kf, wT, wF, k = c["kT"], c["kF"], c["kf"], c["wT"], c["wF"], c["kappa"]
    if N == 3:
        s = np.sqrt(3.0)
        out = {
            "Tx": ([[c["C_D1"], -s / 2 * kT], [-s * kT, kF]], [[s / 2 * wT, 0.0], [k, 0.0]]),
            "Rx": ([[c["C_R1"], s / 2 * kf], [s * kf, kF]], [[s / 2 * wF, -s / 2 * wT], [0.0, k]]),
            "Tz": ([[c["C_D3"], kT], [3 * kT, kF]], [[0.0, -wT], [0.0, k]]),
            "Rz": ([[c["C_R3"], kf], [3 * kf, kF]], [[-wT, -wF], [k, 0.0]]),
        }
    else:
        S = N / 2
        out = {
            "Tx": ([[c["C_D1"], -kT], [-S * kT, kF]], [[wT, 0.0], [k, 0.0]]),
            "Rx": ([[c["C_R1"], kf], [S * kf, kF]], [[wF, -wT], [0.0, k]]),
            "Tz": ([[c["C_D3"], kT], [N * kT, kF]], [[0.0, -wT], [0.0, k]]),
            "Rz": ([[c["C_R3"], kf], [N * kf, kF]], [[-wT, -wF], [k, 0.0]]),
        }
    return {n: Pair(np.array(M), np.array(R), 0.0) for n, (M, R) in out.items()}


@shared_parameters("kappa:scalar", "omega0:scalar", "body")
def printed_reduced(N: int, f: FlagellumConstants, kappa: float, omega0: float,
                    body: BodyDrag | None = None, *,
                    literal: bool = False) -> dict[str, np.ndarray]:
    r"""The reduced matrices eq:131a (``"x"``, order :math:`(\tilde\theta_1, \tilde\phi_1)`) and
    eq:133 (``"z"``, order :math:`(\tilde\phi_3, \tilde\theta_3)`) with the coefficients typed
    after them (Section 4A for N = 3, Section 4B for N = 4; other N by the same pattern).

    :math:`[[A_T, 0], [A_{TR3}, A_{R3}]]` with
    :math:`A_{TR3} = +S\Delta_{R3}^{-1}|K_F(k_T+k_F)|\omega_0` as printed (:math:`S = N/2`), and
    :math:`[[A_{T3}, 0], [-A_{RT3}, A_R]]` with the coefficient typed as
    ":math:`A_{TR3} = N\Delta_R^{-1}|K_F(k_T+k_F)|\omega_0`".  The diagonal is the paper's
    closed forms; with ``literal=True`` the z block's :math:`A_R` is the expression typed
    after eq:133 (and in Section 4B) under the name :math:`A_{R3}`,
    :math:`\Delta_R^{-1}(N|K_T(k_T+k_F)|\omega_0 - |C_{R1}|\kappa)`.

    Parameters
    ----------
    N : int
        Number of flagella, :math:`N \ge 3` (:math:`S = N/2` in the in-plane block,
        :math:`N` in the normal one).
    f : FlagellumConstants or mapping of str to float
        The constants of one flagellum (nondimensional, :math:`R = \mu = 1`; one set of
        scalars, a mapping converted).  The printed forms have no :math:`k_D`; it enters
        only the drag sums' couplings, which they do not use.
    %(kappa:scalar)s
    %(omega0:scalar)s
    %(body)s
    literal : bool, optional
        Take the z block's :math:`A_R` as typed after eq:133 (with :math:`|C_{R1}|`)
        instead of the closed form eq:152d (with :math:`|C_{R3}|`); default ``False``.

    Returns
    -------
    dict of str to numpy.ndarray
        ``"x"``: eq:131a, the float array ``[[A_T, 0], [A_TR3, A_R3]]`` of shape (2, 2)
        on :math:`(\tilde\theta_1, \tilde\phi_1)`; ``"z"``: eq:133,
        ``[[A_T3, 0], [-A_RT3, A_R]]`` of shape (2, 2) on
        :math:`(\tilde\phi_3, \tilde\theta_3)` (the reverse of the order of
        :func:`nflag.polygon.symmetry.reduced_matrices`).  The diagonal entries are the
        closed forms eq:151c, eq:151d, eq:152c and eq:152d (``literal=True``: the
        :math:`A_R` typed after eq:133), with the drag sums of eq:96b-eq:96d; rates in
        the inverse time unit of :math:`\kappa` and :math:`\omega_0`.

    Raises
    ------
    ParameterError
        If N is not an integer :math:`\ge 3`, ``f`` is not one set of constants, or
        ``kappa`` (:math:`> 0`) or ``omega0`` is not one finite number.
    """
    N = require_integer("N", N, 3)
    f = require_flagellum(f, "f")
    c = _coefficients(N, f, kappa, omega0, body)
    values = dict(f.as_dict(), **c, N=N, omega_0=omega0)
    return _printed().numeric("sec4_reduced", literal=literal)(**values)


def block_modes(A: np.ndarray, G: np.ndarray, J: np.ndarray | None = None
                ) -> list[tuple[float, np.ndarray, float, float]]:
    r"""Eigenmodes of one axis block and the rigid-body motion each one drives.

    ``A``, ``G`` are a 4x4 system
    :math:`\mathsf A (X_T, X_R, \dot{\tilde\theta}, \dot{\tilde\phi})
    = \mathsf G(\tilde\theta, \tilde\phi)` (:func:`nflag.polygon.symmetry.block_systems`; for
    the normal axis :math:`X_T = U_z`, :math:`X_R = \Omega_z`).  ``J`` is the 2x2 reduced matrix
    whose eigenvectors are used (default: the block's own,
    :math:`[\mathsf A^{-1}\mathsf G]_{2:}`);
    passing another ``J`` (e.g. one with a printed coupling) gives the motion that the
    same balance equations attach to *its* modes.  Returns ``(eigenvalue, (theta~,
    phi~), U, Omega)`` in :func:`nflag.polygon.symmetry.eig2` order, with each vector scaled so
    that its largest component is +1.
    """
    A = require_shape("A", A, (4, 4))
    G = require_shape("G", G, (4, 2))
    J = np.linalg.solve(A, G)[2:, :] if J is None else require_shape("J", J, (2, 2))
    out = []
    for value in _real_eigenvalues(J):
        v = _null_vector(J, value)
        y = np.linalg.solve(A, G @ v)
        out.append((value, v, float(y[0]), float(y[1])))
    return out



def pair_rates(p: Pair) -> np.ndarray:
    r"""The angle-rate row a pair implies,
    :math:`\dot{\tilde a} = r_\theta\tilde\theta_k + r_\phi\tilde\phi_k`.

    Solving :math:`\mathsf M (X, \dot{\tilde a}) = \mathsf R(\tilde\theta_k, \tilde\phi_k)`
    for the rate; returns :math:`(r_\theta, r_\phi)`.  For the translation pairs the diagonal
    entry is the growth rate (:math:`A_T` for ``Tx``, :math:`A_{T3}` for ``Tz``); for the
    rotation pairs it is :math:`A_{R3}` (``Rx``) or :math:`A_R` (``Rz``) and the other
    entry is the coupling of eq:131a / eq:133.
    """
    return np.linalg.solve(p.M, p.R)[1]


def printed_threshold(N: int, f: FlagellumConstants, kappa: float, name: str,
                      body: BodyDrag | None = None) -> float:
    r"""Rotation rate at which the growth rate implied by a printed pair crosses zero.

    The diagonal entry of :func:`pair_rates` is affine in :math:`\omega_0` (only the
    right-hand side depends on it), so two evaluations give its root.  For a correct
    pair this is the critical rate of eq:153a-eq:153b.
    """
    if name not in PAIRS:
        raise ParameterError(f"name must be one of {sorted(PAIRS)}, got {name!r}")
    idx = 1 if PAIRS[name][1] == "phi" else 0
    r0 = pair_rates(printed_pairs(N, f, kappa, 0.0, body)[name])[idx]
    r1 = pair_rates(printed_pairs(N, f, kappa, 1.0, body)[name])[idx] - r0
    return float(-r0 / r1)


def _null_vector(J: np.ndarray, value: float) -> np.ndarray:
    Msub = J - value * np.eye(2)
    # The null vector of the singular 2x2 matrix J - lambda is orthogonal to its larger row.
    row = Msub[np.argmax(np.abs(Msub).sum(axis=1))]
    v = np.array([-row[1], row[0]]) if np.abs(row).max() > 0 else np.array([1.0, 0.0])
    return v / v[np.argmax(np.abs(v))]


def _real_eigenvalues(J: np.ndarray) -> list[float]:
    out = []
    for value in eig2(np.asarray(J, dtype=float)):
        value = complex(np.asarray(value))
        if abs(value.imag) > 0:
            raise ParameterError("the modes need real eigenvalues (no oscillatory pair)")
        out.append(value.real)
    return out


def pair_modes(J: np.ndarray, translation: Pair, rotation: Pair
               ) -> list[tuple[float, np.ndarray, float, float]]:
    r"""Modes of a reduced 2x2 matrix and the motion that a translation and a rotation pair
    attach to them.

    ``J`` acts on :math:`(\tilde\theta_k, \tilde\phi_k)` -- the order of the pairs'
    right-hand sides (for the normal axis reverse eq:133's order first).  For each
    eigenvector :math:`v` the velocities are :math:`X = [\mathsf M^{-1}\mathsf R v]_0` of the
    two pairs.  Returns ``(eigenvalue, v, U, Omega)`` in :func:`nflag.polygon.symmetry.eig2` order,
    ``v`` scaled so that its largest component is +1.  The ratio ``Omega / U`` does not
    depend on that scaling: its sign is the sense of the screw motion of the mode.
    """
    J = require_shape("J", J, (2, 2))
    out = []
    for value in _real_eigenvalues(J):
        v = _null_vector(np.asarray(J, dtype=float), value)
        U = float(np.linalg.solve(translation.M, translation.R @ v)[0])
        Om = float(np.linalg.solve(rotation.M, rotation.R @ v)[0])
        out.append((value, v, U, Om))
    return out
