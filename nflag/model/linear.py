r"""Linearisation of the nonlinear balance about an equilibrium (Section 2C).

The state of flagellum ``i`` relative to its rest frame :math:`R_i^0` is a pair of
angles :math:`q_i = (\theta_i, \phi_i)`:

.. math:: R_i(q) = R(\theta_i; e_x^{0,(i)})\cdot R_i^0\cdot R(\phi_i; e_y),

which for the regular polygon is the frame of eq:90a0 (:func:`nflag.model.frames.polygon_frames`).
Its angular velocity relative to the body is
:math:`\dot\theta_i e_x^{0,(i)} + \dot\phi_i e_y^{(i)}`, so the rates follow from the
bending rates of the balance as :math:`\dot\phi = w_y`, :math:`\dot\theta = w_x/\cos\phi`.

Three routes to the Jacobian :math:`J = \partial(\dot\theta, \dot\phi)/\partial(\theta,
\phi)`, ordered :math:`(\theta_1..\theta_N, \phi_1..\phi_N)` as in eq:90c:

* :func:`jacobian_bruteforce`: sixth-order central differences of the full nonlinear
  balance (dense solves).  Independent of everything else; the reference for small N.
* :func:`jacobian`: the implicit-function theorem on the residual
  :math:`r(y, q) = \mathsf{A}(q) y - b(q)`, :math:`dy/dq = -\mathsf{A}_0^{-1}\partial_q r`, with
  :math:`\partial_q r` obtained by perturbing every flagellum at once (each flagellum's
  residual depends on its own angles only), by the complex step.  Dense
  :math:`2N\times 2N`, any N.
* :mod:`nflag.polygon.symmetry`: the O(N) block decomposition (eq:150a, eq:150b).

:func:`linear_system` returns the first-principles :math:`(2N+6)` system
:math:`\mathcal{A}\Phi = \mathcal{B} q` in the ordering of eq:90c, and
:func:`printed_matrix` the matrices typed from the paper (eq:75, Eq:ch02).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from nflag._docs import shared_parameters
from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model.balance import assemble, contributions, solve
from nflag.model.cell import Cell, RotationDrive
from nflag.model.frames import polygon_angles, rotation
from nflag.polygon_cell import PolygonCell
from nflag.validation import (
    ParameterError,
    require_body,
    require_cell,
    require_finite_result,
    require_flagellum,
    require_integer,
    require_positive_scalar,
    require_shape,
)

__all__ = [
    "LinearSystem",
    "angle_frames",
    "angle_rates",
    "jacobian",
    "jacobian_bruteforce",
    "jacobian_from_system",
    "linear_system",
    "linearise",
    "printed_matrix",
    "printed_rhs",
]

_EY = np.array([0.0, 1.0, 0.0])
# Sixth-order central-difference stencil for f'(0): offsets and weights (x 1/h).  With
# the default step 1e-2 the truncation error (~h^6) and the round-off (~eps/h) are both
# below 1e-12 relative, which the O(N) spectrum is checked against.
_STENCIL = (
    (3.0, 1.0 / 60.0), (2.0, -9.0 / 60.0), (1.0, 45.0 / 60.0),
    (-1.0, -45.0 / 60.0), (-2.0, 9.0 / 60.0), (-3.0, -1.0 / 60.0),
)


def angle_frames(cell: Cell, q: np.ndarray) -> np.ndarray:
    r"""Flagellum frames at angles ``q`` of shape (N, 2): ``q[:, 0] = theta``, ``q[:, 1] = phi``.

    Complex ``q`` gives the analytic continuation (used for complex-step derivatives).

    Parameters
    ----------
    cell : Cell
        The cell; only its rest frames :math:`R_i^0` (and so its N) enter.
    q : array_like, shape (N, 2)
        The angles :math:`(\theta_i, \phi_i)` of each flagellum relative to its rest frame
        (radians; finite, real or complex; zero is the rest configuration).

    Returns
    -------
    numpy.ndarray, shape (N, 3, 3)
        The frames :math:`R_i(q) = R(\theta_i; e_x^{0,(i)})\cdot R_i^0\cdot R(\phi_i; e_y)`
        of the module docstring, in the body frame; column 2 is the flagellum axis
        :math:`e^{(i)}`.  Complex if ``q`` is.

    Raises
    ------
    ParameterError
        If ``cell`` is not a :class:`~nflag.model.cell.Cell` or ``q`` is not finite of
        shape (N, 2).
    """
    cell = require_cell(cell)
    q = require_shape("q", q, (cell.N, 2), complex_ok=True)
    R0 = cell.rest_frames
    return rotation(R0[:, :, 0], q[:, 0]) @ R0 @ rotation(_EY, q[:, 1])


def angle_rates(cell: Cell, q: np.ndarray, method: str = "schur") -> np.ndarray:
    r""":math:`(\dot\theta_i, \dot\phi_i)` of the nonlinear model at angles ``q``, shape
    (N, 2)."""
    cell = require_cell(cell)
    q = require_shape("q", q, (cell.N, 2))
    motion = solve(cell, angle_frames(cell, q), method=method)  # type: ignore[arg-type]
    cos_phi = np.cos(q[:, 1])
    if np.any(np.abs(cos_phi) < 1e-12):
        raise ParameterError("phi = +-pi/2: the (theta, phi) chart is singular there")
    return np.stack([motion.w[:, 0] / cos_phi, motion.w[:, 1]], axis=1)


def jacobian_bruteforce(cell: Cell, step: float = 1e-2, method: str = "dense") -> np.ndarray:
    """Jacobian of the angle rates by central differences of the full nonlinear balance.

    Every column perturbs one angle of one flagellum and re-solves the whole
    :math:`(2N+6)` system, so the cost is :math:`O(N^4)` with dense solves: a reference
    for small N, deliberately sharing nothing with :func:`jacobian` but the balance.
    """
    cell = require_cell(cell)
    require_positive_scalar("step", step)
    N = cell.N
    J = np.zeros((2 * N, 2 * N))
    for col in range(2 * N):
        which, i = divmod(col, N)
        deriv = np.zeros((N, 2))
        for offset, weight in _STENCIL:
            q = np.zeros((N, 2))
            q[i, which] = offset * step
            deriv += weight * angle_rates(cell, q, method=method)
        J[:, col] = np.concatenate([deriv[:, 0], deriv[:, 1]]) / step
    return J


def _residual_derivatives(cell: Cell):
    r"""Per-flagellum derivatives of the residual at the equilibrium unknowns.

    Returns the equilibrium block system and arrays ``dF, dM, dT`` of shape (2, N, 3):
    the derivative of flagellum ``j``'s force, torque and base torque (its own frame)
    with respect to its own angle ``a`` (0 = theta, 1 = phi).  Each flagellum's share
    of the residual depends on its own angles only, so one perturbation of every
    flagellum at once gives all N derivatives.  They are taken by the complex step,
    :math:`f'(0) = \mathrm{Im} f(ih)/h`, exact to round-off because nothing is
    subtracted; the hook torque enters through its first-order form, which has the same
    derivative at an unbent hook.
    """
    cell = require_cell(cell)
    rest = cell.rest_frames
    system = assemble(cell, rest)
    y_g, y_f = system.solve()
    m = system.m
    w0 = np.zeros((cell.N, 3))
    w0[:, :m] = y_f
    if m == 2:
        w0[:, 2] = cell.drive_values
    U0, O0 = y_g[:3], y_g[3:]
    scale = max(1.0, float(np.abs(cell.drive_values).max()))
    if max(np.abs(y_g).max(), np.abs(w0[:, :2]).max()) > 1e-9 * scale:
        raise ParameterError(
            "the rest configuration is not an equilibrium (U, Omega or bending rates do not "
            "vanish); linearise with jacobian_bruteforce about a chosen state instead"
        )
    # At an equilibrium U, Omega and the bending rates vanish; their round-off (relative
    # to the spin) would otherwise leak into the derivatives through the large rotational
    # resistances, so the exact zeros are used.
    U0, O0 = np.zeros(3), np.zeros(3)
    w0[:, :2] = 0.0
    h = 1e-30
    dF = np.zeros((2, cell.N, 3))
    dM = np.zeros((2, cell.N, 3))
    dT = np.zeros((2, cell.N, 3))
    for a in (0, 1):
        q = np.zeros((cell.N, 2), dtype=complex)
        q[:, a] = 1j * h
        F, M, T = contributions(cell, angle_frames(cell, q), U0, O0, w0, small_angle_hooks=True)
        dF[a], dM[a], dT[a] = F.imag / h, M.imag / h, T.imag / h
    return system, dF, dM, dT


@shared_parameters("cell", "raises:equilibrium")
def linearise(cell: Cell) -> tuple[np.ndarray, np.ndarray]:
    r"""The Jacobian and the rigid-body response at the rest configuration.

    Returns ``(J, response)``: ``J`` as :func:`jacobian`, and ``response`` (6, 2N), the
    first-order body velocity :math:`(U, \Omega)` driven by each angle (rotation or
    torque drive alike).

    Parameters
    ----------

    Returns
    -------
    J : numpy.ndarray, shape (2N, 2N)
        The Jacobian :math:`\partial(\dot\theta, \dot\phi)/\partial(\theta, \phi)` at
        :math:`q = 0`, as :func:`jacobian`.
    response : numpy.ndarray, shape (6, 2N)
        The body's velocity and angular velocity per unit angle, :math:`(U, \Omega) =`
        ``response @ q`` to first order (body frame, nondimensional), columns ordered as
        :math:`q = (\theta_1..\theta_N, \phi_1..\phi_N)`.

    Raises
    ------
    %(raises:equilibrium)s
    """
    system, dF, dM, dT = _residual_derivatives(cell)
    N, m = cell.N, system.m
    cols = np.arange(N)
    # Column c = a*N + j holds -d r / d q_{j,a}.
    b_g = -np.concatenate([dF, dM], axis=2).reshape(2 * N, 6).T
    b_f = np.zeros((N, m, 2 * N))
    for a in (0, 1):
        b_f[cols, :, a * N + cols] = -dT[a, :, :m]
    y_g, y_f = system.solve(b_g, b_f)
    return np.concatenate([y_f[:, 0, :], y_f[:, 1, :]], axis=0), y_g


@shared_parameters("cell", "raises:equilibrium")
def jacobian(cell: Cell) -> np.ndarray:
    r"""Jacobian :math:`J` of :math:`(\dot\theta, \dot\phi)` at the rest configuration.

    Uses the implicit-function theorem on the residual of the nonlinear balance
    (rotation or torque drive alike); see the module docstring.  Raises if the rest
    configuration is not an equilibrium.

    Parameters
    ----------

    Returns
    -------
    numpy.ndarray, shape (2N, 2N)
        :math:`J = \partial(\dot\theta, \dot\phi)/\partial(\theta, \phi)` at :math:`q = 0`,
        so that :math:`\dot q = Jq` to first order; rows
        :math:`(\dot\theta_1..\dot\theta_N, \dot\phi_1..\dot\phi_N)`, columns
        :math:`(\theta_1..\theta_N, \phi_1..\phi_N)` as in eq:90c.  Its eigenvalues are
        the growth rates (nondimensional, inverse time in the unit of the drive).

    Raises
    ------
    %(raises:equilibrium)s
    """
    return linearise(cell)[0]


@dataclass(frozen=True, eq=False)
class LinearSystem:
    r"""The linearised balance :math:`\mathcal{A}\Phi = \mathcal{B}\,q` in the ordering of eq:90c.

    :math:`\Phi = (U, \Omega, \dot\theta_1..\dot\theta_N, \dot\phi_1..\dot\phi_N)`,
    :math:`q = (\theta_1..\theta_N, \phi_1..\phi_N)`; rows are the force, the torque,
    the in-plane (:math:`\theta`) and out-of-plane (:math:`\phi`) hook balances, so
    :math:`\mathcal{B}q` is the paper's :math:`b` of eq:90c2 at first order.
    """

    A: np.ndarray
    B: np.ndarray

    def jacobian(self) -> np.ndarray:
        r""":math:`J = S\mathcal{A}^{-1}\mathcal{B}`, with S selecting the angle rates."""
        return jacobian_from_system(self.A, self.B)

    def rigid_body_response(self) -> np.ndarray:
        r"""The (6, 2N) map from angles to :math:`(U, \Omega)`,
        :math:`[\mathcal{A}^{-1}\mathcal{B}]_{:6}`."""
        return np.linalg.solve(self.A, self.B)[:6]


def jacobian_from_system(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    r"""Angle-rate block of :math:`\mathcal{A}^{-1}\mathcal{B}` for a (2N+6) system."""
    A = require_shape("A", A, (None, None))
    n = A.shape[0]
    if A.shape != (n, n) or n < 10 or n % 2:
        raise ParameterError(f"A must be square of size 2N + 6 with N >= 2, got shape {A.shape}")
    B = require_shape("B", B, (n, n - 6))
    return np.linalg.solve(A, B)[6:]


def linear_system(cell: Cell) -> LinearSystem:
    r"""The first-principles linearised system in the paper's ordering (rotation drive).

    Parameters
    ----------
    cell : Cell
        The cell, with a :class:`~nflag.model.cell.RotationDrive`, whose rest
        configuration is an equilibrium (nondimensional, :math:`R = \mu = 1`).

    Returns
    -------
    LinearSystem
        :math:`\mathcal{A}\Phi = \mathcal{B}\,q` (eq:90c at first order): ``A`` of shape
        (2N+6, 2N+6) on :math:`\Phi = (U, \Omega, \dot\theta_1..\dot\theta_N,
        \dot\phi_1..\dot\phi_N)` and ``B`` of shape (2N+6, 2N) on
        :math:`q = (\theta_1..\theta_N, \phi_1..\phi_N)`; rows the body force and torque
        (body frame) and the hook balances in :math:`\theta` and in :math:`\phi` (the
        :math:`e_x^{(i)}`, :math:`e_y^{(i)}` components of the torque about each base).
        :meth:`LinearSystem.jacobian` is :func:`jacobian` ``(cell)``.

    Raises
    ------
    ParameterError
        If ``cell`` is not a :class:`~nflag.model.cell.Cell`, has a torque drive (use
        :func:`jacobian`), or its rest configuration is not an equilibrium.
    """
    cell = require_cell(cell)
    if not isinstance(cell.drive, RotationDrive):
        raise ParameterError(
            "linear_system is the rotation-driven system of eq:90c; for a torque drive the "
            "spin is an unknown too: use jacobian(cell)"
        )
    system, dF, dM, dT = _residual_derivatives(cell)
    N = cell.N
    A_full, _ = system.dense()
    perm = np.concatenate([np.arange(6), 6 + 2 * np.arange(N), 7 + 2 * np.arange(N)])
    A = A_full[np.ix_(perm, perm)]
    B = np.zeros((2 * N + 6, 2 * N))
    cols = np.arange(N)
    for a in (0, 1):
        B[:3, a * N + cols] = -dF[a].T
        B[3:6, a * N + cols] = -dM[a].T
        B[6 + cols, a * N + cols] = -dT[a, :, 0]
        B[6 + N + cols, a * N + cols] = -dT[a, :, 1]
    return LinearSystem(A=A, B=B)


@shared_parameters("N:scalar", "flagellum:scalar")
def printed_matrix(
    N: int,
    flagellum: FlagellumConstants,
    body: BodyDrag | None = None,
    *,
    chirality: bool = False,
) -> np.ndarray:
    r"""The matrix :math:`\mathcal{A}` as typed from the paper.

    ``chirality=False`` is eq:75 with eq:76a-eq:76d; ``chirality=True`` is Eq:ch02 with
    Eq:ch03a-Eq:ch03b.  Two readings are needed to type them: the first entry list of
    :math:`C_{TF1}` is printed as :math:`-k_T(\sin\Theta_1, \dots, -\sin\Theta_N)` and is
    read as :math:`-k_T(\sin\Theta_1, \dots, \sin\Theta_N)`; the vectors
    :math:`D_{TR}` of Eq:ch02 are the :math:`D_{RF}` of Eq:ch03b, and :math:`C_{TR}`
    the :math:`C_{RF}` of eq:75.

    Parameters
    ----------
    %(N:scalar)s
    %(flagellum:scalar)s
    body : BodyDrag or None, optional
        Body drag :math:`C_D, C_R` (one value, or one per body axis: the rigid parts of
        :math:`C_{D1}..C_{D3}`, :math:`C_{R1}..C_{R3}`), without a coupling ``C_C``;
        ``None`` (default) is the unit Stokes sphere, :math:`C_D = -6\pi`,
        :math:`C_R = -8\pi`.
    chirality : bool, optional
        ``False`` (default): eq:75, which has no :math:`k_D` (the flagellum's ``k_D`` is
        not used); ``True``: Eq:ch02, with the :math:`k_D` couplings :math:`C_{Cj}` and
        :math:`D_{TFj}`, :math:`D_{RFj}`.

    Returns
    -------
    numpy.ndarray, shape (2N+6, 2N+6)
        :math:`\mathcal{A}` at :math:`\Theta_i = 2\pi(i-1)/N`, rows and columns in the
        ordering of eq:90c, :math:`(U, \Omega, \dot\theta_1..\dot\theta_N,
        \dot\phi_1..\dot\phi_N)` (nondimensional, :math:`R = \mu = 1`).

    Raises
    ------
    ParameterError
        If ``N`` is not an integer :math:`\ge 2`, ``flagellum`` is not one valid set of
        constants, or ``body`` is not a BodyDrag (or None) or has a coupling ``C_C``.
    """
    N = require_integer("N", N, 2)
    body = require_body(body)
    if body.coupled:
        raise ParameterError("the printed matrix eq:75 has no body coupling C_C; "
                             "use a body without one")
    f = require_flagellum(flagellum)
    # The entries and their layout are the SymPy forms of nflag.paper.ledger.printed
    # (eq:75, Eq:ch02), compiled once; imported here as the ledger costs ~1 s to import.
    from nflag.paper.ledger import printed

    e = printed.numeric("eq75_entries")((N,), Theta_i=polygon_angles(N), **f.as_dict())
    CD, CR = body.per_axis()
    rigid = dict(zip(printed.EQ75_DIAGONAL, (*CD, *CR), strict=True))
    diagonal = {name: rigid.get(name, 0.0) + np.sum(e[name])
                for name in printed.EQ75_DIAGONAL + printed.CH02_COUPLINGS}
    A = np.zeros((2 * N + 6, 2 * N + 6))
    return printed.place(A, N, diagonal, e, f.k_F, chirality=chirality)


@shared_parameters("N:scalar", "flagellum:scalar", "kappa:scalar", "omega0:scalar")
def printed_rhs(N: int, flagellum: FlagellumConstants, kappa: float, omega0: float) -> np.ndarray:
    r"""The map :math:`q \mapsto b` of eq:90c2 with :math:`F_{prop}`, :math:`M_{prop}` of
    eq:90a, eq:90b1.

    Parameters
    ----------

    Returns
    -------
    numpy.ndarray, shape (2N+6, 2N)
        The matrix :math:`\mathcal{B}` with :math:`b = \mathcal{B}q`,
        :math:`q = (\theta_1..\theta_N, \phi_1..\phi_N)`: rows :math:`-F_{prop}`,
        :math:`-M_{prop}` (body frame), then :math:`\kappa\theta_i` and
        :math:`\kappa\phi_i` (nondimensional, :math:`R = \mu = 1`).  Of the flagellum
        only :math:`K_T` and :math:`K_F` enter.

    Raises
    ------
    ParameterError
        If a parameter is out of range (:class:`~nflag.polygon_cell.PolygonCell`), or an
        entry is not finite (an overflow).
    """
    p = PolygonCell(N, flagellum, kappa, omega0=omega0)
    N, flagellum, kappa, omega0 = p.N, p.flagellum, p.kappa, p.omega0
    from nflag.paper.ledger import printed  # eq:90c2 as typed (see printed_matrix)

    form = printed.numeric("eq90c2_rates")
    with np.errstate(over="ignore", invalid="ignore"):
        # (N, 8, 2): flagellum i's share of b as a matrix on (theta_i, phi_i).
        b = form((N,), Theta_i=polygon_angles(N), omega_0=omega0, kappa=kappa,
                 **flagellum.as_dict())
        B = np.zeros((2 * N + 6, 2 * N))
        i = np.arange(N)
        B[:6, i] = b[:, :6, 0].T
        B[:6, N + i] = b[:, :6, 1].T
        B[6 + i, i] = b[:, 6, 0]
        B[6 + N + i, N + i] = b[:, 7, 1]
    return require_finite_result("the right-hand side b", B, kappa=kappa, omega0=omega0)
