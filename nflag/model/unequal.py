r"""Cells whose flagella differ: the regular polygon with unequal flagella, hooks or motors.

The paper's Discussion names non-identical flagella as an open case.  On the regular
polygon (attachments and rest frames of Section 2C) each flagellum may carry its own
constants (a different length gives different :math:`k_C, \dots, K_F`), its own hook
stiffness :math:`\kappa_i` and its own motor rate :math:`\omega_0 r_i`.  The symmetry
that splits the problem into 4x4 axis blocks is then broken, so only the
first-principles route applies: the :math:`2N\times 2N` Jacobian of
:mod:`nflag.model.linear`.

**Thresholds without a search.**  The linearised balance
:math:`\mathcal A\Phi = \mathcal Bq` has a resistance matrix :math:`\mathcal A` that does
not depend on the spin rate, and a right-hand side affine in it (the hook terms in
:math:`\kappa_i`, the propulsion terms in :math:`\omega_0 r_i`).  The Jacobian is
therefore affine, :math:`J(\omega_0) = J_0 + \omega_0 J_1`, and a real eigenvalue
crosses zero exactly where :math:`\det(J_0 + \omega_0 J_1) = 0`: at the finite real
eigenvalues :math:`\omega_0` of the pencil :math:`J_0 v = -\omega_0 J_1 v`, found by the
QZ algorithm (no matrix is inverted).  The identical cell's four critical rates
:math:`\omega_{0T}, \omega_{0T3}, \omega_{0R}, \omega_{0R3}` are among them (the in-plane
ones twice, one per axis).  Crossings by a complex pair (an oscillatory onset) are not
roots of the determinant; :func:`thresholds` reports whether the spectrum just above
the first real crossing is stable elsewhere, so such an onset cannot pass unnoticed.

**When the rest state moves.**  Unequal lengths or motor rates leave the propulsive
forces unbalanced: the symmetric rest configuration is no longer an equilibrium (the
cell swims and turns, and the hooks bend, at any spin rate).  The state to linearise
about is then the steady state of the nonlinear model connected to the rest state at
:math:`\omega_0 = 0` (:func:`nflag.model.dynamics.steady_state`, followed in
:math:`\omega_0` by continuation), and a threshold is where that branch loses stability
(:func:`branch_thresholds`).  Such a spread does *not* keep the reflection through the
plane of the flagella, even for achiral flagella (:math:`k_D = 0`): the net motor torque
is not along the normal, the body turns about an in-plane axis and the steady axes tilt
out of the plane, so the bifurcations become imperfect and the branch from rest may
turn into swimming without losing stability (:mod:`nflag.model.spread`, which also
follows the branch with step control: a plain grid can land on a neighbouring branch).

Units: cell radius :math:`R = 1`, viscosity :math:`\mu = 1`.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from nflag.compare import is_real
from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model.balance import solve
from nflag.model.cell import Cell, RotationDrive
from nflag.model.dynamics import SteadyState, steady_state, tangent_frames
from nflag.model.equilibrium import rest_motion
from nflag.model.frames import polygon_angles, polygon_frames
from nflag.model.linear import jacobian, linear_system
from nflag.model.modes import Mode, classify, modes
from nflag.pencil import REAL_TOL, pencil_crossings
from nflag.validation import (
    ParameterError,
    require_body,
    require_flagellum,
    require_positive,
    require_real_scalar,
)

__all__ = ["BranchOnset", "Thresholds", "branch_thresholds", "rest_is_equilibrium",
           "thresholds", "unequal_polygon"]


def unequal_polygon(
    flagella: Sequence[FlagellumConstants],
    kappa: Any,
    omega0: float,
    *,
    rate_factors: Any = 1.0,
    body: BodyDrag | None = None,
) -> Cell:
    r"""The regular-polygon cell of Section 2C with flagellum-by-flagellum parameters.

    Parameters
    ----------
    flagella : sequence of FlagellumConstants
        One set of constants per flagellum, :math:`N \ge 2` of them (nondimensional).
    kappa : float or array_like, shape (N,)
        Hook stiffnesses :math:`\kappa_i > 0`.
    omega0 : float
        The common spin-rate scale :math:`\omega_0`; flagellum ``i`` spins at
        :math:`\omega_0 r_i`.
    rate_factors : float or array_like, shape (N,)
        The motor-rate factors :math:`r_i > 0` (default 1: identical motors).
    body : BodyDrag or None
        Body drag; ``None`` is the unit Stokes sphere.

    Returns
    -------
    Cell
        The cell at its rest configuration, flagellum ``i`` at
        :math:`\Theta_i = 2\pi(i-1)/N` normal to the body.

    Raises
    ------
    ParameterError
        For fewer than two flagella, or a parameter of the wrong shape or sign.
    """
    flagella = tuple(require_flagellum(f, f"flagella[{i}]") for i, f in enumerate(flagella))
    N = len(flagella)
    if N < 2:
        raise ParameterError(f"flagella must hold at least 2 sets of constants, got {N}")
    kappa = np.asarray(require_positive("kappa", kappa), dtype=float)
    if kappa.shape not in ((), (N,)):
        raise ParameterError(f"kappa must be a scalar or have shape ({N},), "
                             f"got shape {kappa.shape}")
    kappa = np.broadcast_to(kappa, (N,))
    factors = np.asarray(require_positive("rate_factors", rate_factors), dtype=float)
    if factors.shape not in ((), (N,)):
        raise ParameterError(f"rate_factors must be a scalar or have shape ({N},), "
                             f"got shape {factors.shape}")
    omega0 = require_real_scalar("omega0", omega0)
    Theta = polygon_angles(N)
    return Cell(
        attachments=np.stack([np.cos(Theta), np.sin(Theta), np.zeros(N)], axis=1),
        rest_frames=polygon_frames(N),
        flagella=flagella,
        kappa=np.array(kappa),
        drive=RotationDrive(omega0 * np.broadcast_to(factors, (N,))),
        body=require_body(body),
    )


@dataclass(frozen=True)
class Thresholds:
    r"""Where the spectrum of an unequal cell crosses the imaginary axis.

    Attributes
    ----------
    crossings : numpy.ndarray
        The positive spin rates :math:`\omega_0` at which a real eigenvalue crosses zero,
        ascending (the identical cell's degenerate in-plane crossings appear twice).
    onset : float
        The first of them: below it the cell at rest is stable.
    mode : Mode
        The mode that crosses at ``onset`` (its kind and axis: translation, rotation,
        their combination), from the Jacobian at ``onset``.
    unstable_above : int
        How many eigenvalues have a positive real part just above ``onset`` (1 for a
        simple crossing; 2 where two flagella-plane directions are still degenerate).
    """

    crossings: np.ndarray
    onset: float
    mode: Mode
    unstable_above: int


def rest_is_equilibrium(cell: Cell) -> bool:
    """Whether ``cell`` at its rest frames neither moves nor bends
    (:func:`nflag.model.equilibrium.rest_motion`), to round-off relative to its largest
    drive value and hook stiffness."""
    rest = rest_motion(cell)
    scale = float(np.abs(cell.drive_values).max() + cell.kappa.max())
    return max(rest.speed, rest.rotation, rest.bending) <= 1e-12 * scale


def _affine_parts(cell_at) -> tuple[np.ndarray, np.ndarray]:
    J0 = jacobian(cell_at(0.0))
    J1 = jacobian(cell_at(1.0)) - J0
    return J0, J1


def thresholds(cell_at) -> Thresholds:
    r"""The real zero crossings of a cell's spectrum as its spin-rate scale grows.

    Parameters
    ----------
    cell_at : callable
        ``cell_at(omega0)`` returns the cell (a :class:`~nflag.model.cell.Cell` with a
        rotation drive) at spin-rate scale ``omega0``, e.g.
        ``lambda w: unequal_polygon(flagella, kappa, w)``.

    Returns
    -------
    Thresholds
        The crossings (module docstring: the finite real eigenvalues of the pencil
        :math:`(J_0, -J_1)`), the first one and the mode that crosses there.

    Raises
    ------
    ParameterError
        If no real eigenvalue crosses zero for :math:`\omega_0 > 0`, or if the cell is
        already unstable at :math:`\omega_0 = 0`, or if just above the first real
        crossing an eigenvalue other than the crossing one is unstable (an oscillatory
        onset came first: it is not reported as a real one).
    """
    if not rest_is_equilibrium(cell_at(1.0)):
        raise ParameterError("the rest configuration of this cell is not an equilibrium "
                             "(unequal propulsion): use branch_thresholds")
    J0, J1 = _affine_parts(cell_at)
    lam0 = np.linalg.eigvals(J0)
    if lam0.real.max() > REAL_TOL * float(np.abs(lam0).max()):
        raise ParameterError("the cell is unstable without spin (check the hook stiffnesses)")
    crossings = pencil_crossings(J0, J1)
    if crossings.size == 0:
        raise ParameterError("no real eigenvalue crosses zero for omega0 > 0")
    onset = float(crossings[0])
    # Just above the onset (well below the next distinct crossing) only the crossing
    # eigenvalues may be unstable.
    nxt = crossings[crossings > onset * (1 + 1e-6)]
    above = onset + 1e-3 * ((nxt[0] - onset) if nxt.size else onset)
    lam = np.linalg.eigvals(J0 + above * J1)
    rho = float(np.abs(lam).max())
    unstable = lam.real > REAL_TOL * rho
    growing = lam[unstable]
    if not np.all(is_real(lam, REAL_TOL)[unstable]):
        raise ParameterError("an oscillatory (complex-pair) onset comes before the first "
                             "real crossing")
    ms = modes(linear_system(cell_at(onset)))
    crossing = min(ms, key=lambda m: abs(m.eigenvalue))
    return Thresholds(crossings=crossings, onset=onset, mode=crossing,
                      unstable_above=int(growing.size))


@dataclass(frozen=True)
class BranchOnset:
    r"""Where the steady branch of an unequal cell first loses stability.

    Attributes
    ----------
    onset : float
        The spin-rate scale :math:`\omega_0` at which the largest real part of the
        branch's eigenvalues crosses zero.
    below : SteadyState
        The last steady state of the continuation below ``onset`` (its motion
        :math:`U, \Omega`: how the cell already moves there).  At the onset itself the
        steady state is ill-conditioned (a zero eigenvalue), so it is not returned.
    oscillatory : bool
        Whether a complex pair crosses (else a real eigenvalue).
    kind, axis : str
        The rigid-body motion the crossing mode drives (:func:`nflag.model.modes.classify`).
    """

    onset: float
    below: SteadyState
    oscillatory: bool
    kind: str
    axis: str | None


def _first_unstable(cell_at, omegas: np.ndarray, frames: np.ndarray):
    """Follow the branch along ``omegas`` until a state is unstable: (index, states).

    The branch is not followed past its first loss of stability (beyond it the steady
    state may fold away, and nothing further is needed)."""
    states = []
    for i, w in enumerate(omegas):
        state = steady_state(cell_at(float(w)), frames)
        if not state.converged:
            raise ParameterError(f"no steady state found at omega0 = {w:.6g} (residual "
                                 f"{state.residual:.2g}); refine the continuation grid")
        frames = state.frames
        states.append(state)
        rho = float(np.abs(state.eigenvalues).max())
        if state.eigenvalues.real.max() > REAL_TOL * rho:
            return i, states
    return None, states


def branch_thresholds(cell_at, omega_max: float, n_steps: int = 40) -> BranchOnset:
    r"""The first loss of stability of the steady branch that starts at rest.

    The branch is followed from :math:`\omega_0 = 0` to ``omega_max`` in ``n_steps``
    equal steps (each steady state polished from the previous one), the largest real
    part of its eigenvalues bracketed and the crossing located by Brent's method.

    Parameters
    ----------
    cell_at : callable
        ``cell_at(omega0)`` returns the cell at spin-rate scale ``omega0``.
    omega_max : float
        The end of the search, :math:`> 0`.
    n_steps : int
        Continuation steps (default 40; more for a branch that turns fast).

    Returns
    -------
    BranchOnset

    Raises
    ------
    ParameterError
        If the branch stays stable up to ``omega_max`` or a steady state is not found.
    """
    from scipy.optimize import brentq

    omega_max = require_positive("omega_max", require_real_scalar("omega_max", omega_max))
    omegas = np.linspace(omega_max / n_steps, omega_max, n_steps)
    i, states = _first_unstable(cell_at, omegas, cell_at(0.0).rest_frames)
    if i is None:
        raise ParameterError(f"the steady branch is stable up to omega0 = {omega_max:.6g}")
    lo, start = (omegas[i - 1], states[i - 1].frames) if i else (0.0, cell_at(0.0).rest_frames)

    def top(w: float) -> float:
        return float(steady_state(cell_at(w), start).eigenvalues.real.max())

    below = states[i - 1] if i else steady_state(cell_at(1e-3 * omegas[0]), start)
    # A grid point on the crossing itself (its growth zero to round-off, of either sign)
    # is the onset; otherwise the crossing is bracketed strictly.
    on_grid = i > 0 and (below.eigenvalues.real.max()
                         >= -REAL_TOL * float(np.abs(below.eigenvalues).max()))
    onset = float(lo) if on_grid else brentq(top, lo, omegas[i], xtol=1e-12 * omega_max,
                                              rtol=1e-12)
    state = steady_state(cell_at(onset), start)
    lam, vectors = np.linalg.eig(state.jacobian)
    k = int(np.argmax(lam.real))
    motion = _mode_motion(cell_at(onset), state, vectors[:, k])
    kind, axis = classify(*motion, scale=float(np.abs(state.jacobian).max()))
    return BranchOnset(onset=float(onset), below=below,
                       oscillatory=not bool(is_real(lam, REAL_TOL)[k]), kind=kind, axis=axis)


def _mode_motion(cell: Cell, state: SteadyState, vector: np.ndarray,
                 step: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
    """The change of (U, Omega) along a chart direction (the real part of a mode), by
    central differences about the steady state."""
    v = np.real(vector) if np.abs(np.real(vector)).max() > 0 else np.imag(vector)
    v = v / np.abs(v).max()
    plus = solve(cell, tangent_frames(state.frames, step * v))
    minus = solve(cell, tangent_frames(state.frames, -step * v))
    return (plus.U - minus.U) / (2 * step), (plus.Omega - minus.Omega) / (2 * step)
