r"""The cell with two flagella (Section 3): the four 2x2 blocks and the reduced system.

With :math:`N = 2` the flagella sit at :math:`\Theta = 0, \pi` and the paper combines
the angles into :math:`\theta_\pm = \theta_1 \pm \theta_2`,
:math:`\phi_\pm = \phi_1 \pm \phi_2`.
Ordering the angles as in eq:81d, :math:`q' = (\theta_+, \phi_+, \phi_-, \theta_-) = P q`
with :math:`q = (\theta_1, \theta_2, \phi_1, \phi_2)` (:data:`PM_TRANSFORM`), the
(2N + 6) = 10 dimensional system of eq:90c splits into the :math:`x` pair
:math:`(U_x, \Omega_x)`, which no angle drives, and four 2x2 blocks (eq:81d01-eq:81d04)

.. math::

    \begin{pmatrix} C_D' & k_T\\ 2k_T & k_F\end{pmatrix}
    \begin{pmatrix} U_y\\ \dot\theta_-\end{pmatrix} =
    \begin{pmatrix} -\omega_0 K_T\theta_-\\ \kappa\theta_-\end{pmatrix},\quad
    \begin{pmatrix} C_D' & k_T\\ 2k_T & k_F\end{pmatrix}
    \begin{pmatrix} U_z\\ \dot\phi_+\end{pmatrix} =
    \begin{pmatrix} -\omega_0 K_T\phi_+\\ \kappa\phi_+\end{pmatrix},

    \begin{pmatrix} C_R' & -(k_T+k_F)\\ -2(k_T+k_F) & k_F\end{pmatrix}
    \begin{pmatrix} \Omega_y\\ \dot\phi_-\end{pmatrix} =
    \begin{pmatrix} \omega_0 K_T\phi_- - \omega_0 K_F\theta_-\\
    \kappa\phi_-\end{pmatrix},\quad
    \begin{pmatrix} C_R' & k_T+k_F\\ 2(k_T+k_F) & k_F\end{pmatrix}
    \begin{pmatrix} \Omega_z\\ \dot\theta_+\end{pmatrix} =
    \begin{pmatrix} -\omega_0 K_T\theta_+ - \omega_0 K_F\phi_+\\
    \kappa\theta_+\end{pmatrix},

with :math:`C_D' = C_D + 2k_C`, :math:`C_R' = C_R + 2k_C + 4k_T + 2k_F`.  Eliminating the
rigid-body velocities gives the block-triangular eq:81d with the growth rates
eq:81d2a-eq:81d2c.  Solving the translation block for :math:`\dot\theta_-`,

.. math:: A_T = \frac{2\omega_0 K_T k_T + \kappa C_D'}{\Delta_D},\qquad
          \Delta_D = \det\begin{pmatrix} C_D' & k_T\\ 2k_T & k_F\end{pmatrix}
          = C_D' k_F - 2k_T^2,

whereas eq:81d2a prints :math:`\Delta_D = C_D' k_F - 2k_F^2`
(:func:`growth_rates_printed`, ``determinant="printed"``); see
:mod:`nflag.paper.errata.two_flagella`.

This module extracts the blocks from the first-principles system of
:func:`nflag.model.linear.linear_system` (:func:`first_principles_blocks`), types the printed
ones (:func:`printed_blocks`), gives the modes of each block with the rigid-body motion
they drive (:func:`block_modes`), the critical rates as the zero crossings of the full
Jacobian (:func:`jacobian_critical_rates`).  Fig. 4 (the ratio r of rod-like flagella
in the :math:`(c, L)` and :math:`(d, L)` planes) is :mod:`nflag.polygon.rods`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from nflag._docs import shared_parameters
from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model.cell import Cell
from nflag.model.linear import LinearSystem, linear_system
from nflag.paper.variables import pm_inverse, pm_names, pm_similar, pm_transform
from nflag.validation import (
    ParameterError,
    require_body,
    require_cell,
    require_finite_result,
    require_flagellum,
    require_positive,
    require_positive_scalar,
    require_real,
    require_real_scalar,
)

__all__ = [
    "BLOCKS",
    "PM_NAMES",
    "PM_TRANSFORM",
    "BlockMode",
    "block_modes",
    "first_principles_blocks",
    "growth_rates_printed",
    "jacobian_critical_rates",
    "pm_jacobian",
    "printed_blocks",
]

#: :math:`q' = P q`: rows :math:`\theta_+, \phi_+, \phi_-, \theta_-` (the order of eq:81d)
#: of :math:`q = (\theta_1, \theta_2, \phi_1, \phi_2)` (the order of eq:90c).
#: (:func:`nflag.paper.variables.pm_transform`, ordering ``"eq81d"``.)
PM_TRANSFORM = pm_transform("eq81d")
PM_INVERSE = pm_inverse("eq81d")
PM_NAMES = pm_names("eq81d")

#: The four blocks of eq:81d01-eq:81d04: (rigid-body unknown index in (U, Omega),
#: angle index in PM_NAMES, right-hand-side angle indices in PM_NAMES).
BLOCKS: dict[str, tuple[int, int, tuple[int, ...]]] = {
    "eq:81d01": (1, 3, (3,)),       # (U_y, theta-dot_-) <- theta_-
    "eq:81d02": (2, 1, (1,)),       # (U_z, phi-dot_+)   <- phi_+
    "eq:81d03": (4, 2, (2, 3)),     # (Omega_y, phi-dot_-) <- phi_-, theta_-
    "eq:81d04": (5, 0, (0, 1)),     # (Omega_z, theta-dot_+) <- theta_+, phi_+
}


def _check_two(cell: Cell) -> None:
    require_cell(cell)
    if cell.N != 2:
        raise ParameterError(f"Section 3 is the cell with N = 2 flagella, got N = {cell.N}")


def _transformed(ls: LinearSystem) -> tuple[np.ndarray, np.ndarray]:
    r""":math:`\mathcal{A}' = T\mathcal{A}T^{-1}`, :math:`\mathcal{B}' = T\mathcal{B}P^{-1}` with
    :math:`T = \mathrm{diag}(1_6, P)`: unknowns :math:`(U, \Omega, \dot q')`, rows combined
    the same way (hook row of :math:`\theta_+` = row :math:`\theta_1` + row :math:`\theta_2`)."""
    T = np.eye(10)
    T[6:, 6:] = PM_TRANSFORM
    Tinv = np.eye(10)
    Tinv[6:, 6:] = PM_INVERSE
    return T @ ls.A @ Tinv, T @ ls.B @ PM_INVERSE


@dataclass(frozen=True, eq=False)
class _Blocks:
    blocks: dict[str, tuple[np.ndarray, np.ndarray]]
    x_matrix: np.ndarray
    x_rhs: np.ndarray
    leakage: float


@shared_parameters("raises:two-flagella")
def first_principles_blocks(cell: Cell) -> _Blocks:
    r"""The blocks of eq:81d01-eq:81d04 read off the first-principles system.

    Returns an object with ``blocks[name] = (M, G)`` -- ``M`` the 2x2 matrix acting on
    (rigid-body velocity, angle rate) and ``G`` the 2 x k right-hand side acting on the
    angles of :data:`BLOCKS` -- the :math:`x` pair ``x_matrix`` (2x2, acting on
    :math:`(U_x, \Omega_x)`) with its right-hand side ``x_rhs`` (2 x 4), and ``leakage``:
    the largest entry of :math:`\mathcal{A}'` (of :math:`\mathcal{B}'`) outside these
    blocks relative to the largest entry of :math:`\mathcal{A}'` (of :math:`\mathcal{B}'`),
    the larger of the two: zero up to round-off when the decomposition is exact.

    Parameters
    ----------
    cell : Cell
        A rotation-driven cell with :math:`N = 2` flagella, linearised about its rest
        configuration (nondimensional, :math:`R = \mu = 1`); normally
        ``Cell.polygon(2, flagellum, kappa, omega0=omega0)``, flagella at
        :math:`\Theta = 0, \pi`.  The decomposition is exact for an achiral flagellum
        (:math:`k_D = 0`); otherwise ``leakage`` measures what it leaves out.

    Returns
    -------
    _Blocks
        A frozen record with the attributes

        * ``blocks``: dict mapping each key of :data:`BLOCKS` (``"eq:81d01"`` to
          ``"eq:81d04"``) to ``(M, G)``, two numpy arrays.  ``M``, shape ``(2, 2)``:
          rows the force or torque component and the combined hook balance, columns
          the unknowns :math:`(U_y, \dot\theta_-)`, :math:`(U_z, \dot\phi_+)`,
          :math:`(\Omega_y, \dot\phi_-)`, :math:`(\Omega_z, \dot\theta_+)` of the four
          blocks.  ``G``, shape ``(2, 1)`` or ``(2, 2)``: columns the driving angles
          :math:`\theta_-`; :math:`\phi_+`; :math:`(\phi_-, \theta_-)`;
          :math:`(\theta_+, \phi_+)`.
        * ``x_matrix``: numpy.ndarray, shape ``(2, 2)``: the :math:`x` force and torque
          rows of :math:`\mathcal{A}'` on :math:`(U_x, \Omega_x)`.
        * ``x_rhs``: numpy.ndarray, shape ``(2, 4)``: the same rows of
          :math:`\mathcal{B}'`, columns :math:`q'` in the order of :data:`PM_NAMES`
          (zero up to round-off: nothing drives :math:`U_x, \Omega_x`).
        * ``leakage``: float :math:`\ge 0`, the relative size of the entries outside
          the blocks, as above.

        Entries are nondimensional (:math:`R = \mu = 1`); angles in radians.

    Raises
    ------
    %(raises:two-flagella)s
    """
    _check_two(cell)
    A, B = _transformed(linear_system(cell))
    mask_A = np.zeros_like(A, dtype=bool)
    mask_B = np.zeros_like(B, dtype=bool)
    out = {}
    for name, (rigid, angle, rhs) in BLOCKS.items():
        idx = [rigid, 6 + angle]
        out[name] = (A[np.ix_(idx, idx)], B[np.ix_(idx, list(rhs))])
        mask_A[np.ix_(idx, idx)] = True
        mask_B[np.ix_(idx, list(rhs))] = True
    ix = [0, 3]
    mask_A[np.ix_(ix, ix)] = True
    x_rhs = B[ix]
    mask_B[ix] = True
    leak_A = float(np.abs(np.where(mask_A, 0.0, A)).max()) / float(np.abs(A).max())
    leak_B = float(np.abs(np.where(mask_B, 0.0, B)).max()) / float(np.abs(B).max())
    return _Blocks(out, A[np.ix_(ix, ix)], x_rhs, max(leak_A, leak_B))


def _printed():
    """The printed forms (:mod:`nflag.paper.ledger.printed`), the source of every numeric
    form below; imported on first use, as the ledger costs about a second to import."""
    from nflag.paper.ledger import printed

    return printed


def _printed_primed_drags(f: FlagellumConstants, body: BodyDrag | None) -> tuple[float, float]:
    """:math:`C_D', C_R'` as printed after eq:81d04 (:func:`printed.two_flagella_definitions`)."""
    body = require_body(body)
    CD, CR = body.per_axis()
    if CD[1] != CD[2] or CR[1] != CR[2]:
        raise ParameterError("the printed blocks of Section 3 assume C_D, C_R equal along y and z")
    printed = _printed()
    d = printed.numeric("two_flagella_definitions")(C_D=CD[2], C_R=CR[2], **f.as_dict())
    return float(d[printed.Cp_D]), float(d[printed.Cp_R])


@shared_parameters("flagellum:section3", "kappa:scalar", "omega0:scalar", "body:section3")
def printed_blocks(
    flagellum: FlagellumConstants, kappa: float, omega0: float, body: BodyDrag | None = None
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    r"""eq:81d01-eq:81d04 as printed: ``{name: (M, G)}`` in the layout of
    :func:`first_principles_blocks` (right-hand-side columns in the order of
    :data:`BLOCKS`).

    Parameters
    ----------
    %(flagellum:section3)s
    %(kappa:scalar)s
    %(omega0:scalar)s
    %(body:section3)s

    Returns
    -------
    dict of str to tuple of (numpy.ndarray, numpy.ndarray)
        For each key of :data:`BLOCKS` the pair ``(M, G)``: ``M`` of shape ``(2, 2)``,
        ``G`` of shape ``(2, 1)`` (eq:81d01, eq:81d02) or ``(2, 2)`` (eq:81d03,
        eq:81d04), nondimensional.

    Raises
    ------
    ParameterError
        If ``flagellum`` is not one valid set of constants, ``kappa`` is not one
        positive number, ``omega0`` not one finite number, or the body's drag differs
        between y and z.
    """
    f = require_flagellum(flagellum)
    kappa = require_positive_scalar("kappa", kappa)
    omega0 = require_real_scalar("omega0", omega0)
    CDp, CRp = _printed_primed_drags(f, body)
    values = dict(f.as_dict(), Cp_D=CDp, Cp_R=CRp, omega_0=omega0, kappa=kappa)
    printed = _printed()
    return {name: printed.numeric(name.replace(":", ""))(**values) for name in BLOCKS}


@shared_parameters("flagellum:section3", "kappa", "omega0", "body:section3")
def growth_rates_printed(
    flagellum: FlagellumConstants,
    kappa: Any,
    omega0: Any,
    body: BodyDrag | None = None,
    *,
    determinant: Literal["printed", "corrected"] = "corrected",
) -> dict[str, np.ndarray]:
    r"""eq:81d2a-eq:81d2c literally, with the printed absolute values.

    :math:`A_T = \Delta_D^{-1}(2\omega_0|K_Tk_T| - \kappa|C_D'|)`,
    :math:`A_R = \Delta_R^{-1}(2\omega_0|K_T(k_T+k_F)| - \kappa|C_R'|)`,
    :math:`A_{RT} = \Delta_R^{-1}\,2\omega_0|K_F(k_T+k_F)|`, with
    :math:`\Delta_R = C_R'k_F - 2(k_T+k_F)^2` and :math:`\Delta_D = C_D'k_F - 2k_F^2` as
    printed (``determinant="printed"``) or :math:`C_D'k_F - 2k_T^2`, the determinant of
    the block eq:81d01 (``"corrected"``).  The absolute values are right for the
    paper's sign convention :math:`K_Tk_T > 0` (pushers at :math:`\omega_0 > 0`); for the
    other sign use :func:`nflag.polygon.closed_form.growth_rates`.  Broadcasts over ``kappa`` and
    ``omega0``.

    Parameters
    ----------
    %(flagellum:section3)s
    %(kappa)s
    %(omega0)s
    %(body:section3)s
    determinant : {"printed", "corrected"}, optional
        Which :math:`\Delta_D` divides :math:`A_T`: the printed
        :math:`C_D'k_F - 2k_F^2` or the block's :math:`C_D'k_F - 2k_T^2` (default).

    Returns
    -------
    dict of str to numpy.ndarray
        ``A_T``, ``A_R`` (the broadcast shape of ``kappa`` and ``omega0``) and ``A_RT``
        (the shape of ``omega0``: it does not involve :math:`\kappa`), the entries of
        eq:81d, in the inverse time unit of :math:`\kappa` and :math:`\omega_0`; and the
        determinants ``Delta_D`` (as chosen by ``determinant``) and ``Delta_R``,
        nondimensional, shape ``()``.

    Raises
    ------
    ParameterError
        If ``kappa`` is not positive, ``omega0`` not finite, ``determinant`` not one of
        the two names, the body's drag differs between y and z, or a result is not
        finite (e.g. a vanishing determinant).
    """
    f = require_flagellum(flagellum)
    CDp, CRp = _printed_primed_drags(f, body)
    kappa = np.asarray(require_positive("kappa", kappa), dtype=float)
    omega0 = require_real("omega0", omega0)
    if determinant not in ("printed", "corrected"):
        raise ParameterError(f"determinant must be 'printed' or 'corrected', got {determinant!r}")
    printed = _printed()
    values = dict(f.as_dict(), Cp_D=CDp, Cp_R=CRp)
    Delta_D, Delta_R = printed.numeric(
        "eq81d2_determinants", corrected=determinant == "corrected")(**values)[:, 0]
    values.update(Delta_D=Delta_D, Delta_R=Delta_R, kappa=kappa, omega_0=omega0)
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        out = {
            "A_T": printed.numeric("eq81d2a")(**values),
            "A_R": printed.numeric("eq81d2b")(**values),
            "A_RT": printed.numeric("eq81d2c")(**values),
            "Delta_D": np.asarray(Delta_D),
            "Delta_R": np.asarray(Delta_R),
        }
    return require_finite_result("the printed growth rates", out, kappa=kappa, omega0=omega0)


@shared_parameters("raises:two-flagella")
def pm_jacobian(cell: Cell) -> np.ndarray:
    r"""The first-principles Jacobian in the variables of eq:81d,
    :math:`J' = P J P^{-1}`, rows and columns :data:`PM_NAMES`.

    Parameters
    ----------
    cell : Cell
        A rotation-driven cell with :math:`N = 2` flagella, linearised about its rest
        configuration (nondimensional, :math:`R = \mu = 1`); normally
        ``Cell.polygon(2, flagellum, kappa, omega0=omega0)``.

    Returns
    -------
    numpy.ndarray, shape (4, 4)
        :math:`J'` with :math:`dq'/dt = J'q'`,
        :math:`q' = (\theta_+, \phi_+, \phi_-, \theta_-)`, in the inverse time unit of
        :math:`\kappa` and :math:`\omega_0`.  For an achiral flagellum
        (:math:`k_D = 0`) on the polygon it has the block-triangular form of eq:81d
        (entries :math:`A_R, A_{RT}, A_T`).

    Raises
    ------
    %(raises:two-flagella)s
    """
    _check_two(cell)
    J = linear_system(cell).jacobian()
    return pm_similar(J)


@dataclass(frozen=True, eq=False)
class BlockMode:
    r"""One of the four rigid-body modes of the two-flagella cell.

    ``name`` is the paper's eigenvalue (``"A_T"`` or ``"A_R"``), ``axis`` the body axis
    of its block (``"y"`` or ``"z"``), ``vector`` the angle pattern
    :math:`(\theta_1, \theta_2, \phi_1, \phi_2)` (unit norm), ``U`` and ``Omega`` the
    rigid-body motion it drives (eq:90c) and ``residual``
    :math:`|Jv - \lambda v|/\max_{ij}|J_{ij}|` for the full first-principles Jacobian
    (zero up to round-off if the block is exact).
    """

    name: str
    axis: str
    eigenvalue: float
    vector: np.ndarray
    U: np.ndarray
    Omega: np.ndarray
    residual: float


def block_modes(cell: Cell) -> list[BlockMode]:
    r"""The four modes of eq:81d from the first-principles Jacobian.

    In :math:`(\theta_+, \phi_+)` (the :math:`z` block) and :math:`(\phi_-, \theta_-)`
    (the :math:`y` block) :math:`J'` is upper triangular (eq:81d): the first variable is a
    pure rotation mode (:math:`A_R`, eigenvector :math:`(1, 0)`), and the translation mode
    (:math:`A_T`) is :math:`(J'_{01}/(J'_{11} - J'_{00}), 1)`.  The triangular structure is
    *checked* (the lower-left entries must vanish), not assumed; each mode's eigen-residual
    for the full 4x4 Jacobian is returned.  Order: :math:`A_T` (y), :math:`A_T` (z),
    :math:`A_R` (z), :math:`A_R` (y).

    Parameters
    ----------
    cell : Cell
        A rotation-driven cell with :math:`N = 2` flagella of zero chirality
        (:math:`k_D = 0`), linearised about its rest configuration (nondimensional,
        :math:`R = \mu = 1`); normally ``Cell.polygon(2, flagellum, kappa, omega0=omega0)``.

    Returns
    -------
    list of BlockMode
        The four modes in the order above.  ``eigenvalue``: the growth rate
        (:math:`A_T` or :math:`A_R`, in the inverse time unit of :math:`\kappa` and
        :math:`\omega_0`); ``vector``: shape ``(4,)``, over
        :math:`(\theta_1, \theta_2, \phi_1, \phi_2)`, unit norm; ``U`` and ``Omega``:
        shape ``(3,)`` each, the first-order body velocity (cell radii per time unit)
        and angular velocity driven by the angles ``vector`` (radians), body frame;
        ``residual`` as in :class:`BlockMode`.  Where :math:`J'_{11} = J'_{00}` exactly
        (:math:`A_T = A_R`) the translation mode is taken as :math:`(0, 1)`.

    Raises
    ------
    ParameterError
        If ``cell`` is not a rotation-driven :class:`~nflag.model.cell.Cell` with
        :math:`N = 2` at an equilibrium, or if :math:`J'` is not of the form of eq:81d
        (an entry that should vanish exceeds :math:`10^{-8}` of the largest, as for
        :math:`k_D \ne 0`).
    """
    _check_two(cell)
    ls = linear_system(cell)
    J = ls.jacobian()
    Jp = pm_similar(J)
    scale = float(np.abs(Jp).max())
    # Zero blocks of eq:81d: z and y pairs do not couple, and each pair is triangular.
    zeros = [(1, 0), (3, 2), (0, 2), (0, 3), (1, 2), (1, 3), (2, 0), (2, 1), (3, 0), (3, 1)]
    worst = max(abs(Jp[i, j]) for i, j in zeros)
    if worst > 1e-8 * scale:
        raise ParameterError(
            f"the Jacobian is not of the form of eq:81d (entry {worst:.3g} should vanish); "
            "is the chirality k_D zero?"
        )
    response = ls.rigid_body_response()
    out = []
    for name, axis, pair in (("A_T", "y", (2, 3)), ("A_T", "z", (0, 1)),
                             ("A_R", "z", (0, 1)), ("A_R", "y", (2, 3))):
        a, b = pair  # (rotation variable, translation variable)
        vp = np.zeros(4)
        if name == "A_R":
            lam = Jp[a, a]
            vp[a] = 1.0
        else:
            lam = Jp[b, b]
            gap = Jp[b, b] - Jp[a, a]
            vp[a] = Jp[a, b] / gap if gap != 0 else 0.0
            vp[b] = 1.0
        v = PM_INVERSE @ vp
        v /= np.linalg.norm(v)
        motion = response @ v
        res = float(np.linalg.norm(J @ v - lam * v)) / float(np.abs(J).max())
        out.append(BlockMode(name, axis, float(lam), v, motion[:3], motion[3:], res))
    return out


def jacobian_critical_rates(make_cell: Callable[[float], Cell]) -> np.ndarray:
    r"""The rotation rates at which an eigenvalue of the full Jacobian vanishes.

    For a rotation drive the Jacobian is affine in :math:`\omega_0`,
    :math:`J(\omega_0) = J_0 + \omega_0 J_1` (only the right-hand side of eq:90c depends on
    it), so :math:`\det J = 0` is the generalised eigenproblem
    :math:`J_0 v = -\omega_0 J_1 v`.  ``make_cell(omega0)`` builds the cell; the real,
    finite roots are returned sorted, with multiplicity.  This uses no closed form: it
    is the check of eq:81e1, eq:81e2 (and of eq:153a, eq:153b for any N).

    Parameters
    ----------
    make_cell : callable
        ``make_cell(omega0) -> Cell``: the rotation-driven cell spinning at the float
        ``omega0``, everything else fixed, e.g.
        ``lambda w: Cell.polygon(2, flagellum, kappa, omega0=w)`` (any :math:`N \ge 2`).
        It is called at :math:`\omega_0 = 0` and 1 only: the affine form above is
        assumed, so nothing else may depend on ``omega0``.

    Returns
    -------
    numpy.ndarray, shape (m,)
        The real critical :math:`\omega_0` (signed, in the unit of ``make_cell``'s
        argument), ascending, each repeated by its multiplicity (for :math:`N = 2` each
        twice: the y and z blocks); :math:`m \le 2N`.  A root is taken as real when its
        imaginary part is at most :math:`10^{-6}` of its real part.  Only zero
        eigenvalues are found, not a complex pair crossing the imaginary axis.

    Raises
    ------
    ParameterError
        If ``make_cell`` is not callable, or a cell it builds is not a rotation-driven
        :class:`~nflag.model.cell.Cell` at an equilibrium.
    """
    if not callable(make_cell):
        raise ParameterError(f"make_cell must be a callable omega0 -> Cell, got {make_cell!r}")
    J0 = linear_system(make_cell(0.0)).jacobian()
    J1 = linear_system(make_cell(1.0)).jacobian() - J0
    # J1 (the propulsive part) is invertible when every rigid-body block is driven; then
    # the pencil is the ordinary eigenproblem of -J1^{-1} J0 and no scipy is needed.
    if np.linalg.cond(J1) < 1e12:
        roots = np.linalg.eigvals(-np.linalg.solve(J1, J0))
    else:
        from scipy.linalg import eigvals

        roots = eigvals(J0, -J1)
    finite = roots[np.isfinite(roots)]
    # Each root is double for N = 2 (y and z blocks); round-off splits a double root
    # into a pair with a tiny imaginary part, so "real" is judged at 1e-6 relative.
    real = finite[np.abs(finite.imag) <= 1e-6 * np.maximum(np.abs(finite.real), 1e-300)].real
    return np.sort(real)
