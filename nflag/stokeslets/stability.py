r"""Linear stability of the polygon cell with the full Stokeslet grand resistance.

Issue 14, item 3: the hook-angle dynamics of Section II linearised about the polygon
equilibrium, with the resistance of the whole cell (sphere and :math:`N` helices, every
interaction block) from :func:`~nflag.stokeslets.cell.cell_resistance` in place of the
block-diagonal resistance of resistive-force theory.

**The balance.**  Body 0 is the sphere (reference point its centre), body :math:`i` the
rigid flagellum :math:`i` (reference point its base
:math:`\boldsymbol x_i = (R+g)\boldsymbol n^{(i)}`, carried rigidly by the body).  The
unknowns are :math:`y = (\boldsymbol U, \boldsymbol\Omega, w_{1,x}, w_{1,y}, \dots,
w_{N,x}, w_{N,y})`, the body's motion and each flagellum's bending rates in its own frame
:math:`\mathsf R_i(q)` (columns :math:`\boldsymbol e_x, \boldsymbol e_y, \boldsymbol e`);
the spin :math:`\omega_0` about :math:`\boldsymbol e^{(i)}` is imposed (rotation drive,
eq. (11)).  The rigid motion of every body is :math:`\mathcal V = \mathsf P(q)^T y +
\omega_0\,\boldsymbol s(q)`, with :math:`\mathsf P^T` the map of
:math:`(\boldsymbol U, \boldsymbol\Omega)` to body :math:`b`'s
:math:`(\boldsymbol U + \boldsymbol\Omega\times\boldsymbol x_b, \boldsymbol\Omega)` plus
:math:`\mathsf R_i[:, :2]\,w_i` on flagellum :math:`i`'s angular velocity, and
:math:`\boldsymbol s` holding :math:`\boldsymbol e^{(i)}` in flagellum :math:`i`'s angular
velocity.  The balance equations (eqs. (6), (8), (11)) -- total force, total torque about
the centre, and the two bending components of the torque on each flagellum about its
base including the hook -- are the rows of the *same* :math:`\mathsf P`:

.. math::

    r(y, q) = \mathsf P(q)\bigl[\mathcal R(q)\bigl(\mathsf P(q)^T y + \omega_0\boldsymbol
    s(q)\bigr) + \kappa\,\boldsymbol m(q)\bigr] = 0,

:math:`\boldsymbol m` the hook torques per unit stiffness in the flagellum rows (kept
out of the total force and torque rows: the hook is internal to the cell).  The
matrix of the unknowns, :math:`\mathsf A(q) = \mathsf P\mathcal R\mathsf P^T`, is
symmetric negative definite (the reciprocal theorem); it is solved, never inverted.

**Linearisation.**  At the polygon equilibrium :math:`q = 0` the body is at rest and
the hooks do not bend, :math:`y_0 = 0`, and every flagellum spins.  Differentiating
:math:`r(y(q), q) = 0`,

.. math::

    \mathsf A_0\,\frac{\partial y}{\partial q} = -\partial_q r\big|_{y_0}
    = -\omega_0\,\partial_q\bigl[\mathsf P\mathcal R\boldsymbol s\bigr]
      - \kappa\,\partial_q\bigl[\mathsf P\boldsymbol m\bigr],

because the term :math:`\partial_q(\mathsf P\mathcal R\mathsf P^T)\,y_0` vanishes with
:math:`y_0`: of the configuration derivative of the resistance only
:math:`\partial_q\mathcal R` contracted with the spin motion :math:`\boldsymbol s`
survives, with :math:`\mathcal R_0\,\partial_q\boldsymbol s` (the spin axis turning) and
:math:`\partial_q\mathsf P` applied to the spin forces (the bending directions turning
while the spin torque along the axis is not zero).  The hook term has
:math:`\boldsymbol m(0) = 0`, so only :math:`\mathsf P_0\,\partial_q\boldsymbol m`
remains.  Both terms are linear in their parameter, so the Jacobian of the hook-angle
rates (at :math:`\phi = 0`, :math:`\dot\theta_i = w_{i,x}`, :math:`\dot\phi_i = w_{i,y}`,
the chart of :func:`nflag.model.linear.angle_frames`) is

.. math:: J(\kappa, \omega_0) = \kappa\,J_\kappa + \omega_0\,J_\omega

exactly, and a real eigenvalue crosses zero where :math:`\det(\kappa J_\kappa +
\omega_0 J_\omega) = 0`: at the finite real eigenvalues of the pencil
:math:`(\kappa J_\kappa, -J_\omega)` (QZ), as in :mod:`nflag.model.unequal`.

**Derivatives.**  :math:`\partial_q[\mathsf P\mathcal R\boldsymbol s]` needs the
resistance in neighbouring configurations: central differences in each of the :math:`2N`
hook angles, :math:`4N` solves of the whole cell.  The step is relative to the angle
scale of the problem, one radian (the hook angle at which the geometry changes at first
order): :math:`h = 10^{-3}` by default, truncation :math:`O(h^2) \approx 10^{-6}`
relative; the tests compare two steps.  The flagellum's material frame turns with its
hook (the spin phase passed to :func:`~nflag.stokeslets.cell.cell_resistance` is the one
that makes its frame :math:`\mathsf R_i(q)`), so the phase-averaged resistance is a
smooth function of :math:`q`.

**Equilibrium.**  By the cell's dihedral symmetry (rotation by :math:`2\pi/N` about the
normal and by :math:`\pi` about each flagellum's axis) the spinning polygon exerts no net
force or torque and no bending torque; the discretisation (Fibonacci points, a finite
phase average) breaks it slightly.  :attr:`Linearisation.equilibrium_defect` records
that residual relative to the spin torque, and the linearisation uses the exact
:math:`y_0 = 0`.

Units: :math:`R = \mu = 1`.
"""

from __future__ import annotations

import functools
import json
import math
from dataclasses import dataclass
from importlib import resources

import numpy as np
import scipy.linalg
from tqdm import tqdm

from nflag._docs import shared_parameters
from nflag.model.balance import elastic_torque
from nflag.model.frames import polygon_frames, rotation, skew
from nflag.model.modes import classify
from nflag.model.rft import helix, rotation_average
from nflag.pencil import REAL_TOL, pencil_crossings
from nflag.pencil import first_onset as affine_first_onset
from nflag.stokeslets.cell import align, cell_resistance
from nflag.stokeslets.defaults import DEFAULT_RESOLUTION, STEP
from nflag.stokeslets.helix import helix_resistance, helix_segments
from nflag.stokeslets.interactions import sphere_alone
from nflag.validation import (
    ParameterError,
    require_integer,
    require_positive,
    require_positive_scalar,
    require_real_scalar,
)

__all__ = ["DEFAULT_RESOLUTION", "Crossing", "HookModes", "Linearisation", "Onset",
           "ShippedRun", "StokesletCell", "body_motion_class", "critical_rates", "ecoli_cell",
           "first_onset", "hook_modes", "jacobian", "linearise", "lowest_by_label",
           "polygon_chart_frames", "shipped_run", "shipped_runs", "stokeslet_cell"]

_EY = np.array([0.0, 1.0, 0.0])
_EZ = np.array([0.0, 0.0, 1.0])


@dataclass(frozen=True, eq=False)
class StokesletCell:
    r"""The polygon cell and its Stokeslet discretisation (units of the body radius).

    Attributes
    ----------
    N : int
        Number of flagella, :math:`N \ge 2`.
    length, pitch, helix_radius, filament_radius : float
        The helix of :func:`nflag.model.rft.helix`.
    handedness : int
        -1 left-handed (default).
    body_points, per_turn, gap, phases : int, int, float, int
        Points on the sphere, segments per helical turn, base gap :math:`g`, spin phases
        averaged (:func:`~nflag.stokeslets.cell.cell_resistance`).
    interactions : bool
        ``True``: the whole cell's resistance.  ``False``: the sphere alone and each
        isolated helix's closed-form spin-averaged resistance turned with its frame,
        no interaction blocks (resistive-force theory's structure, Stokeslet blocks).
    body : numpy.ndarray or None
        Without interactions, the sphere's 6x6 block (default the discretised sphere
        alone, :func:`~nflag.stokeslets.interactions.sphere_alone`).
    """

    N: int
    length: float
    pitch: float
    helix_radius: float
    filament_radius: float
    handedness: int = -1
    body_points: int = DEFAULT_RESOLUTION["body_points"]
    per_turn: int = DEFAULT_RESOLUTION["per_turn"]
    gap: float = DEFAULT_RESOLUTION["gap"]
    phases: int = DEFAULT_RESOLUTION["phases"]
    interactions: bool = True
    body: np.ndarray | None = None

    def __post_init__(self) -> None:
        require_integer("N", self.N, 2)
        for name in ("length", "pitch", "helix_radius", "filament_radius"):
            require_positive_scalar(name, getattr(self, name))
        if self.handedness not in (-1, 1):
            raise ParameterError(f"handedness must be -1 or 1, got {self.handedness!r}")
        require_integer("body_points", self.body_points, 20)
        require_integer("per_turn", self.per_turn, 4)
        require_integer("phases", self.phases, 1)
        if not (isinstance(self.gap, int | float) and math.isfinite(self.gap)
                and self.gap >= 0):
            raise ParameterError(f"gap must be a finite number >= 0, got {self.gap!r}")

    @property
    def bases(self) -> np.ndarray:
        r"""Base points :math:`(1+g)\boldsymbol n^{(i)}`, shape (N, 3)."""
        return (1.0 + self.gap) * polygon_frames(self.N)[:, :, 2]

    @property
    def segments(self) -> int:
        return helix_segments(self.length, self.pitch, self.helix_radius, self.per_turn)

    def resistance(self, frames: np.ndarray) -> np.ndarray:
        r"""The grand resistance with flagellum :math:`i` in the frame ``frames[i]``.

        Parameters
        ----------
        frames : numpy.ndarray, shape (N, 3, 3)
            Flagellum frames (lab = body frame), column 2 the axis.

        Returns
        -------
        numpy.ndarray, shape (6(N+1), 6(N+1))
            Body 0 about its centre, flagellum :math:`i` about its base.
        """
        N = self.N
        if not self.interactions:
            own = _isolated_average(self.length, self.pitch, self.helix_radius,
                                    self.filament_radius, self.handedness, self.segments)
            out = np.zeros((6 * (N + 1), 6 * (N + 1)))
            out[:6, :6] = sphere_alone(self.body_points) if self.body is None else self.body
            for i in range(N):
                Q = np.kron(np.eye(2), frames[i])
                out[6 * i + 6:6 * i + 12, 6 * i + 6:6 * i + 12] = Q @ own @ Q.T
            return out
        axes = frames[:, :, 2] / np.linalg.norm(frames[:, :, 2], axis=1)[:, None]
        # The spin phase that makes the helix's frame align(e) . Rz(s) the flagellum's
        # frame, so that its material frame turns with the hook.
        spins = []
        for e, F in zip(axes, frames, strict=True):
            M = align(e).T @ F
            spins.append(math.atan2(M[1, 0], M[0, 0]))
        return cell_resistance(helix(self.length, self.pitch, self.helix_radius,
                                     self.handedness), self.filament_radius,
                               polygon_frames(N)[:, :, 2], axes, body_points=self.body_points,
                               segments=self.segments, gap=self.gap,
                               spin_phases=np.array(spins), phases=self.phases).matrix


@functools.cache
def _isolated_average(length, pitch, helix_radius, filament_radius, handedness, segments):
    """The closed-form spin average of the isolated helix's 6x6 resistance (cached: every
    configuration of a linearisation without interactions turns the same block)."""
    R = helix_resistance(length, pitch, helix_radius, filament_radius, handedness,
                         segments=segments)
    return np.block([[rotation_average(R[:3, :3]), rotation_average(R[:3, 3:])],
                     [rotation_average(R[3:, :3]), rotation_average(R[3:, 3:])]])


def polygon_chart_frames(N: int, q: np.ndarray) -> np.ndarray:
    r"""Frames :math:`\mathsf R_i(q) = R(\theta_i; \boldsymbol e_x^{0,(i)})\,\mathsf R_i^0\,
    R(\phi_i; \boldsymbol e_y)` of :func:`nflag.model.linear.angle_frames` on the polygon.

    Parameters
    ----------
    N : int
        Number of flagella.
    q : numpy.ndarray, shape (N, 2)
        :math:`(\theta_i, \phi_i)`.

    Returns
    -------
    numpy.ndarray, shape (N, 3, 3)
    """
    R0 = polygon_frames(N)
    return rotation(R0[:, :, 0], q[:, 0]) @ R0 @ rotation(_EY, q[:, 1])


def _projection(cell: StokesletCell, frames: np.ndarray) -> np.ndarray:
    r"""The matrix :math:`\mathsf P(q)`, shape (6 + 2N, 6(N+1)) (module docstring)."""
    N = cell.N
    V = np.zeros((6 * (N + 1), 6 + 2 * N))
    V[:6, :6] = np.eye(6)
    x = cell.bases
    for i in range(N):
        r = 6 * (i + 1)
        V[r:r + 3, :3] = np.eye(3)
        V[r:r + 3, 3:6] = -skew(x[i])  # Omega x x_i
        V[r + 3:r + 6, 3:6] = np.eye(3)
        V[r + 3:r + 6, 6 + 2 * i:8 + 2 * i] = frames[i][:, :2]
    return V.T


def _spin_motion(cell: StokesletCell, frames: np.ndarray) -> np.ndarray:
    s = np.zeros(6 * (cell.N + 1))
    for i in range(cell.N):
        s[6 * (i + 1) + 3:6 * (i + 1) + 6] = frames[i][:, 2]
    return s


def _hook_torques(cell: StokesletCell, frames: np.ndarray) -> np.ndarray:
    m = np.zeros(6 * (cell.N + 1))
    torque = elastic_torque(polygon_frames(cell.N)[:, :, 2], frames[:, :, 2], 1.0)
    for i in range(cell.N):
        m[6 * (i + 1) + 3:6 * (i + 1) + 6] = torque[i]
    return m


def _residuals(cell: StokesletCell, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    r""":math:`\mathsf P\mathcal R\boldsymbol s` and :math:`\mathsf P\boldsymbol m` at ``q``."""
    frames = polygon_chart_frames(cell.N, q)
    P = _projection(cell, frames)
    hook = P @ _hook_torques(cell, frames)
    hook[:6] = 0.0  # the hook torque is internal: it acts on the flagellum rows only
    return P @ (cell.resistance(frames) @ _spin_motion(cell, frames)), hook


@dataclass(frozen=True, eq=False)
class Linearisation:
    r"""The linearised hook-angle dynamics, :math:`J = \kappa J_\kappa + \omega_0 J_\omega`.

    Attributes
    ----------
    J_kappa, J_omega : numpy.ndarray, shape (2N, 2N)
        Rows :math:`(\dot\theta_1..\dot\theta_N, \dot\phi_1..\dot\phi_N)`, columns
        :math:`(\theta_1..\theta_N, \phi_1..\phi_N)`.
    response_kappa, response_omega : numpy.ndarray, shape (6, 2N)
        The same for the body's :math:`(\boldsymbol U, \boldsymbol\Omega)`.
    equilibrium_defect : float
        :math:`|\mathsf P\mathcal R\boldsymbol s|` at :math:`q = 0` over the spin torque
        :math:`|\boldsymbol e\cdot\tilde{\boldsymbol M}|` of one flagellum: the symmetry
        broken by the discretisation (zero in exact arithmetic).
    step : float
        The finite-difference step (radians).
    """

    J_kappa: np.ndarray
    J_omega: np.ndarray
    response_kappa: np.ndarray
    response_omega: np.ndarray
    equilibrium_defect: float
    step: float

    def jacobian(self, kappa: float, omega0: float) -> np.ndarray:
        r""":math:`J(\kappa, \omega_0)`, shape (2N, 2N)."""
        return kappa * self.J_kappa + omega0 * self.J_omega

    def response(self, kappa: float, omega0: float) -> np.ndarray:
        r"""The body's :math:`(\boldsymbol U, \boldsymbol\Omega)` per hook angle, (6, 2N)."""
        return kappa * self.response_kappa + omega0 * self.response_omega


def linearise(cell: StokesletCell, step: float = STEP, *,
              progress: bool = False) -> Linearisation:
    r"""The Jacobian parts of :class:`Linearisation` by central differences in the angles.

    Parameters
    ----------
    cell : StokesletCell
        The cell and its discretisation.
    step : float, optional
        Step :math:`h` in every hook angle (radians, default :data:`STEP`), in
        :math:`(0, 0.1]`.
    progress : bool, optional
        Show a progress bar of the :math:`4N + 1` whole-cell solves on stderr (tqdm).

    Returns
    -------
    Linearisation
    """
    step = require_positive_scalar("step", step)
    if step > 0.1:
        raise ParameterError(f"step must be in (0, 0.1] radians, got {step!r}")
    N = cell.N
    rest = polygon_frames(N)
    P0 = _projection(cell, rest)
    R0 = cell.resistance(rest)
    A0 = P0 @ R0 @ P0.T
    spin_forces = R0 @ _spin_motion(cell, rest)
    r0 = P0 @ spin_forces
    # The spin torque of flagellum 1 about its base (torque rows 9:12), the scale of r0.
    spin_torque = float(abs(rest[0][:, 2] @ spin_forces[9:12]))
    D_omega = np.zeros((6 + 2 * N, 2 * N))
    D_kappa = np.zeros((6 + 2 * N, 2 * N))
    for col in tqdm(range(2 * N), desc=f"Stokeslet linearisation, N = {N}",
                    unit="angle", disable=not progress, leave=False):
        which, i = divmod(col, N)
        q = np.zeros((N, 2))
        q[i, which] = step
        sp, mp = _residuals(cell, q)
        sm, mm = _residuals(cell, -q)
        D_omega[:, col] = (sp - sm) / (2 * step)
        D_kappa[:, col] = (mp - mm) / (2 * step)
    # A0 dy/dq = -D, i.e. (-A0) dy/dq = D with -A0 symmetric positive definite.
    factor = scipy.linalg.cho_factor(-A0)
    Y_omega = scipy.linalg.cho_solve(factor, D_omega)
    Y_kappa = scipy.linalg.cho_solve(factor, D_kappa)

    def rates(Y):
        w = Y[6:].reshape(N, 2, 2 * N)
        return np.concatenate([w[:, 0, :], w[:, 1, :]], axis=0)

    return Linearisation(J_kappa=rates(Y_kappa), J_omega=rates(Y_omega),
                         response_kappa=Y_kappa[:6], response_omega=Y_omega[:6],
                         equilibrium_defect=float(np.abs(r0).max()) / spin_torque,
                         step=float(step))


def jacobian(N: int, kappa: float, omega0: float, *, step: float = STEP,
             **resolution) -> np.ndarray:
    r"""The :math:`2N\times 2N` Jacobian of the hook angles of the E. coli polygon cell.

    Parameters
    ----------
    N : int
        Number of flagella.
    kappa, omega0 : float
        Hook stiffness :math:`\kappa > 0` and spin rate :math:`\omega_0` (nondimensional).
    step : float, optional
        Finite-difference step (radians).
    **resolution
        ``body_points``, ``per_turn``, ``gap``, ``phases``, ``interactions`` of
        :class:`StokesletCell`.

    Returns
    -------
    numpy.ndarray, shape (2N, 2N)
    """
    kappa = require_positive_scalar("kappa", kappa)
    omega0 = require_real_scalar("omega0", omega0)
    return linearise(ecoli_cell(N, **resolution), step).jacobian(kappa, omega0)


def ecoli_cell(N: int, **resolution) -> StokesletCell:
    """The ``ecoli-rft`` preset's helix (units of the body radius) as a :class:`StokesletCell`."""
    from nflag.physical import presets

    return stokeslet_cell(presets.get("ecoli-rft"), N, **resolution)


def stokeslet_cell(source, N: int | None = None, **resolution) -> StokesletCell:
    r"""The helix of a preset or a cell file as a :class:`StokesletCell` (units of :math:`R`).

    Parameters
    ----------
    source : nflag.physical.presets.Preset or nflag.physical.cellfile.CellFile
        A cell with a spherical body and a helical flagellum: the values ``R``, ``L``,
        ``pitch``, ``helix_radius`` and ``filament_radius`` of a preset (left-handed),
        or a cell file's sphere and helix.
    N : int, optional
        Number of flagella (default the source's).
    **resolution
        The discretisation keywords of :class:`StokesletCell`.

    Returns
    -------
    StokesletCell

    Raises
    ------
    ParameterError
        If the source has no helix geometry or its body is not a sphere.
    """
    from nflag.physical.cellfile import CellFile

    N = source.N if N is None else N
    if isinstance(source, CellFile):
        if source.shape != "sphere":
            raise ParameterError(f"cell {source.name}: the Stokeslet cell has a spherical "
                                 f"body; this one is a {source.shape}")
        if source.pitch is None or source.filament_radius is None:
            raise ParameterError(f"cell {source.name}: the Stokeslet cell needs a helical "
                                 "flagellum (pitch, helix_radius, filament_radius); drag law "
                                 f"{source.drag_law!r} has none")
        R = source.length_unit
        geometry = (source.length, source.pitch, source.helix_radius, source.filament_radius)
        return StokesletCell(N, *(x / R for x in geometry), handedness=source.handedness,
                             **resolution)
    symbols = {v.symbol for v in source.values}
    missing = [k for k in ("L", "pitch", "helix_radius", "filament_radius") if k not in symbols]
    if missing:
        raise ParameterError(f"preset {source.name} has no {', '.join(missing)}: the Stokeslet "
                             "cell needs the helix's geometry (preset ecoli-rft has it)")
    R = source.value("R")
    return StokesletCell(N, *(source.value(k) / R for k in ("L", "pitch", "helix_radius",
                                                              "filament_radius")),
                         **resolution)


@dataclass(frozen=True)
class Crossing:
    r"""A real zero crossing of the spectrum as :math:`\omega_0` grows.

    Attributes
    ----------
    omega0 : float
        The critical rate (positive: pushing flagella).
    kind, axis : str
        The body motion of the null mode (:func:`nflag.model.modes.classify`).
    """

    omega0: float
    kind: str
    axis: str | None
    label: str
    translation_share: float


#: Default tolerance for a crossing to count as real: the discretisation breaks the
#: polygon's symmetry at about 1e-4 relative at coarse resolution, which splits a
#: degenerate in-plane pair into a complex pair that close to the real axis.
SYMMETRY_TOL = 1e-3


def _clusters(omegas: np.ndarray, tol: float) -> list[list[float]]:
    """Crossings closer than ``tol`` (relative) grouped: a degenerate root."""
    out: list[list[float]] = []
    for w in omegas:
        if out and w - out[-1][-1] <= tol * w:
            out[-1].append(float(w))
        else:
            out.append([float(w)])
    return out


def body_motion_class(UO: np.ndarray, typical: float, real_tol: float = SYMMETRY_TOL
                      ) -> tuple[str, str | None, float]:
    r"""Kind, axis and translation share of a mode's body motion.

    Parameters
    ----------
    UO : numpy.ndarray, shape (6,)
        The body's :math:`(\boldsymbol U, \boldsymbol\Omega)` the mode drives (complex for
        a complex mode: the moduli of its components are classified).
    typical : float
        The largest body response of a unit hook angle, the scale of ``UO``.
    real_tol : float, optional
        Below this fraction of ``typical`` the mode moves no body (default
        :data:`SYMMETRY_TOL`).

    Returns
    -------
    kind, axis : str, str or None
        As :func:`nflag.model.modes.classify`, or ``"none"``, ``None``.
    share : float
        :math:`|\boldsymbol U|/(|\boldsymbol U| + |\boldsymbol\Omega|)`.
    """
    # A mode of a symmetry class that does not move the body drives only the
    # discretisation's symmetry defect: below real_tol of the typical response.
    if np.abs(UO).max() <= real_tol * typical:
        kind, axis = "none", None
    else:
        kind, axis = classify(UO[:3], UO[3:], scale=typical, pure_tol=1e-3)
    u, o = float(np.linalg.norm(UO[:3])), float(np.linalg.norm(UO[3:]))
    return kind, axis, u / (u + o) if u + o > 0 else 0.0


def _classify_cluster(lin: Linearisation, kappa: float, cluster: list[float],
                      real_tol: float) -> list[tuple[float, str, str | None, float]]:
    r"""The null modes of ``len(cluster)`` (nearly) coincident crossings, by symmetry class.

    A degenerate root (for :math:`N = 2` the cell is, spin-averaged, symmetric about the
    flagellar axis, so its normal and in-plane modes pair up) has a null *space*; no
    single eigenvector of it is meaningful.  Its orthonormal basis is split by the body
    motion it drives: the part moving the body along or about the normal (z class,
    the right singular vectors of the z rows of the response) and its orthogonal
    complement (in-plane, or no motion).  A crossing alone is the same with a
    one-dimensional space.
    """
    k = len(cluster)
    w = float(np.mean(cluster))
    lam, vec = np.linalg.eig(lin.jacobian(kappa, w))
    V = vec[:, np.argsort(np.abs(lam))[:k]]
    # A real orthonormal basis of the (near-)null space: real crossings have real modes.
    B = scipy.linalg.orth(np.hstack([V.real, V.imag]), rcond=real_tol)[:, :k]
    response = lin.response(kappa, w)
    typical = float(np.abs(response).max())
    R = response @ B
    _, _, Wt = np.linalg.svd(R[[2, 5]], full_matrices=True)
    # Columns by decreasing normal motion: those that drive it first, then its null space.
    basis = B @ Wt.T
    # Which coincident value goes with which class is immaterial (they agree to the
    # pencil's resolution); the normal class takes the lower ones.
    return [(omega, *body_motion_class(response @ basis[:, j], typical, real_tol))
            for j, omega in enumerate(cluster)]


@shared_parameters("lin", "kappa:scalar")
def critical_rates(lin: Linearisation, kappa: float,
                   real_tol: float = SYMMETRY_TOL) -> list[Crossing]:
    r"""The real crossings, ascending: finite real eigenvalues of :math:`(\kappa J_\kappa,
    -J_\omega)`.

    Parameters
    ----------
    real_tol : float, optional
        A pencil eigenvalue with :math:`|\operatorname{Im}\omega| \le` ``real_tol``
        :math:`|\omega|` counts as real (its real part is reported); default
        :data:`SYMMETRY_TOL`, the discretisation's symmetry defect.

    Returns
    -------
    list of Crossing
        Every real crossing with :math:`\omega_0 > 0` (degenerate in-plane ones twice),
        ascending.  ``axis`` (:func:`nflag.model.modes.classify`) is a symmetry class of
        the polygon, z (normal) or in-plane; ``translation_share`` is
        :math:`|\boldsymbol U|/(|\boldsymbol U| + |\boldsymbol\Omega|)` of the null
        mode's body motion (lengths in body radii).  ``label`` names the paper's rates
        :math:`\omega_{0T}` (in-plane translation), :math:`\omega_{0T3}` (along the
        normal), :math:`\omega_{0R}` (rotation about the normal), :math:`\omega_{0R3}`
        (about an in-plane axis), as in :func:`nflag.polygon.closed_form.critical_rates`:
        within each axis class the lower distinct crossing is the translational one and
        the higher the rotational one, further ones and modes that do not move the body
        (``axis`` None, from N = 4) ``"other"``.  Translation and
        rotation along one axis share a symmetry class, so the chirality and the
        interactions mix them (with interactions the rotational modes translate about
        as much as they rotate); the order is what resistive-force theory has for this
        cell, where the modes are nearly pure, and is an assumption here.
    """
    kappa = require_positive("kappa", require_real_scalar("kappa", kappa))
    real_tol = require_positive_scalar("real_tol", real_tol)
    found = []
    omegas = pencil_crossings(kappa * lin.J_kappa, lin.J_omega, real_tol)
    # Only coincident roots need a basis of their null space: crossings apart by more
    # than the pencil's resolution have well-defined null vectors (their sensitivity to
    # round-off is eps over the gap), even when the discretisation nearly pairs them.
    for cluster in _clusters(omegas, REAL_TOL):
        found += _classify_cluster(lin, kappa, cluster, real_tol)
    names = {"z": ("T3", "R"), "in-plane": ("T", "R3")}
    out = []
    for omega, kind, axis, share in found:
        # Rank among the distinct crossings of the same axis class (a degenerate pair,
        # split by the discretisation, counts once).
        lower = sorted(x for x, _, ax, _ in found if ax == axis and x < omega * (1 - real_tol))
        rank = sum(1 for k, x in enumerate(lower)
                   if k == 0 or x - lower[k - 1] > real_tol * omega)
        label = names[axis][rank] if axis in names and rank < 2 else "other"
        out.append(Crossing(omega, kind, axis, label, share))
    return out


def _sector_basis(N: int, m: int) -> np.ndarray:
    r"""Orthonormal real basis of the wavenumber-:math:`m` hook angles, shape (2N, k).

    The cyclic symmetry maps flagellum :math:`i` to :math:`i+1` (each frame is the
    previous one turned by :math:`2\pi/N` about the normal), so the angles
    :math:`(\theta_i, \phi_i)` decompose into Fourier sectors :math:`m` (with
    :math:`N - m` its conjugate): :math:`\cos(2\pi m i/N)` and :math:`\sin(2\pi m i/N)`
    in :math:`\theta` and in :math:`\phi` (the sine vanishes for :math:`m = 0` and
    :math:`m = N/2`).
    """
    phase = 2.0 * math.pi * m * np.arange(N) / N
    columns = [np.cos(phase)] + ([np.sin(phase)] if 0 < 2 * m < N else [])
    out = []
    for half in (0, 1):
        for c in columns:
            v = np.zeros(2 * N)
            v[half * N:(half + 1) * N] = c / np.linalg.norm(c)
            out.append(v)
    return np.array(out).T


@dataclass(frozen=True)
class HookModes:
    r"""The :math:`2N - 6` hook modes of Theorem IV.1 (:func:`hook_modes`).

    Attributes
    ----------
    eigenvalues : numpy.ndarray, complex, shape (2N - 6,)
        Ordered by wavenumber, then by decreasing real part.
    wavenumbers : numpy.ndarray, int, shape (2N - 6,)
        The sector :math:`m \in \{2, \dots, \lfloor N/2\rfloor\}` of each.
    invariance_defect : float
        :math:`\max_m \|J B_m - B_m (B_m^T J B_m)\| / \|J\|` (2-norms): how far the
        discretisation's broken symmetry lets the sectors couple (0 in exact arithmetic).
    """

    eigenvalues: np.ndarray
    wavenumbers: np.ndarray
    invariance_defect: float


@shared_parameters("lin")
def hook_modes(lin: Linearisation, kappa: float, omega0: float) -> HookModes:
    r"""The eigenvalues of the hook modes that move neither body nor cell (Theorem IV.1).

    The rigid-body modes live in the sectors :math:`m = 0` (normal translation, rotation
    about the normal) and :math:`m = \pm 1` (in-plane); the other :math:`2N - 6` hook
    angles, sectors :math:`2 \le m \le N - 2`, exert no net force or torque on the body
    by symmetry, with or without interactions.  In resistive-force theory each flagellum
    then relaxes alone, at :math:`\kappa/k_F` (Theorem IV.1); with interactions the
    neighbours' flow couples them, differently in each sector.  The eigenvalues are those
    of :math:`J` restricted to each sector, :math:`B_m^T J B_m` with :math:`B_m`
    orthonormal (:func:`_sector_basis`): no eigenvector of the full, nearly degenerate
    spectrum is needed.

    Parameters
    ----------
    kappa, omega0 : float
        Hook stiffness :math:`\kappa > 0` and spin rate.

    Returns
    -------
    HookModes
        Empty arrays for :math:`N \le 3`.
    """
    kappa = require_positive("kappa", require_real_scalar("kappa", kappa))
    omega0 = require_real_scalar("omega0", omega0)
    J = lin.jacobian(kappa, omega0)
    N = J.shape[0] // 2
    scale = float(np.linalg.norm(J, 2))
    values, ms, defect = [], [], 0.0
    for m in range(2, N // 2 + 1):
        B = _sector_basis(N, m)
        block = B.T @ J @ B
        defect = max(defect, float(np.linalg.norm(J @ B - B @ block, 2)) / scale)
        lam = np.linalg.eigvals(block)
        lam = lam[np.lexsort((-lam.imag, -lam.real))]
        values += list(lam)
        ms += [m] * len(lam)
    return HookModes(np.array(values, dtype=complex), np.array(ms, dtype=int), defect)


@dataclass(frozen=True)
class Onset:
    r"""The first loss of stability of the interacting cell (:func:`first_onset`).

    Attributes
    ----------
    omega0 : float or None
        The smallest :math:`\omega_0 > 0` beyond which a mode grows (``None``: stable for
        every :math:`\omega_0 > 0`).
    oscillatory : bool
        A complex pair through the imaginary axis (else a real eigenvalue through zero).
    frequency : float
        :math:`|\operatorname{Im}\lambda|` there (0 for a real onset).
    axis : str or None
        The symmetry class of the crossing mode's body motion, ``"z"`` or
        ``"in-plane"`` (:func:`nflag.model.modes.classify`).
    label : str or None
        For a real onset, the rate of :func:`critical_rates` it is (``"T3"``, ...).
    """

    omega0: float | None
    oscillatory: bool
    frequency: float
    axis: str | None
    label: str | None


def lowest_by_label(crossings: list[Crossing]) -> dict[str, float]:
    r"""The lowest rate of each label of :func:`critical_rates` (a degenerate in-plane pair,
    split by the discretisation, gives its lower member).

    Parameters
    ----------
    crossings : list of Crossing
        Ascending, as :func:`critical_rates` returns them.

    Returns
    -------
    dict of str to float
        Label (``"T"``, ``"T3"``, ``"R"``, ``"R3"``, ``"other"``) -> :math:`\omega_0`.
    """
    out: dict[str, float] = {}
    for c in crossings:
        out.setdefault(c.label, c.omega0)
    return out


@shared_parameters("lin", "kappa:scalar")
def first_onset(lin: Linearisation, kappa: float, real_tol: float = SYMMETRY_TOL) -> Onset:
    r"""The first loss of stability as :math:`\omega_0 > 0` grows, real or oscillatory.

    Exact over every :math:`\omega_0 > 0`: :func:`nflag.pencil.first_onset` of
    :math:`(\kappa J_\kappa, J_\omega)`.

    Parameters
    ----------
    real_tol : float, optional
        As for :func:`critical_rates`.

    Returns
    -------
    Onset
    """
    kappa = require_positive("kappa", require_real_scalar("kappa", kappa))
    found = affine_first_onset(kappa * lin.J_kappa, lin.J_omega, real_tol)
    if found.omega0 is None:
        return Onset(None, False, 0.0, None, None)
    if not found.oscillatory:
        c = min(critical_rates(lin, kappa, real_tol), key=lambda c: abs(c.omega0 - found.omega0))
        return Onset(found.omega0, False, 0.0, c.axis, c.label)
    _, vec = np.linalg.eig(lin.jacobian(kappa, found.omega0))
    response = lin.response(kappa, found.omega0)
    _, axis, _ = body_motion_class(response @ vec[:, found.index],
                                   float(np.abs(response).max()), real_tol)
    return Onset(found.omega0, True, found.frequency, axis, None)


@dataclass(frozen=True)
class ShippedRun:
    r"""One run of ``scripts/stokeslet_thresholds.py`` (:func:`shipped_runs`).

    Attributes
    ----------
    name : str
        Its purpose: ``"chapter"`` (the chapter's resolution), ``"step"`` (three times the
        finite-difference step), ``"coarse"``, ``"fine"`` (half and twice the resolution),
        ``"phases"`` (twice the spin phases) or ``"gap"`` (another base gap).
    N : int
    resolution : dict
        The keywords of :class:`StokesletCell`.
    step : float
    interacting, isolated : Linearisation
        With the whole cell's resistance, and with the interaction blocks removed.
    seconds, peak_bytes : float, int
        Wall time and peak Python allocation of the interacting linearisation.
    """

    name: str
    N: int
    resolution: dict
    step: float
    interacting: Linearisation
    isolated: Linearisation
    seconds: float
    peak_bytes: int


def _shipped_linearisation(entry: dict, step: float) -> Linearisation:
    return Linearisation(**{k: np.array(entry[k]) for k in (
        "J_kappa", "J_omega", "response_kappa", "response_omega")},
        equilibrium_defect=float(entry["equilibrium_defect"]), step=step)


def shipped_runs() -> list[ShippedRun]:
    r"""The Stokeslet linearisations shipped in ``data/stokeslet_thresholds.json``.

    Written by ``scripts/stokeslet_thresholds.py`` (about an hour of whole-cell solves):
    the ``ecoli-rft`` cell (:func:`ecoli_cell`) for several :math:`N` and resolutions.

    Returns
    -------
    list of ShippedRun
    """
    text = resources.files("nflag.stokeslets").joinpath(
        "data/stokeslet_thresholds.json").read_text(encoding="utf-8")
    data = json.loads(text)
    return [ShippedRun(r["name"], int(r["N"]), dict(r["resolution"]), float(r["step"]),
                       _shipped_linearisation(r["interacting"], float(r["step"])),
                       _shipped_linearisation(r["isolated"], float(r["step"])),
                       float(r["seconds"]), int(r["peak_bytes"]))
            for r in data["runs"]]


def shipped_run(name: str, N: int, **resolution) -> ShippedRun:
    """The shipped run of purpose ``name`` for ``N`` flagella (:func:`shipped_runs`).

    Parameters
    ----------
    name : str
    N : int
    **resolution
        Keywords of :class:`StokesletCell` the run must have (``gap=0.05``): needed
        where one purpose was run at several settings (the two base gaps).

    Returns
    -------
    ShippedRun

    Raises
    ------
    ParameterError
        If no such run was shipped, or several were and ``resolution`` does not tell
        them apart (the message lists the candidates).
    """
    runs = shipped_runs()
    found = [r for r in runs if r.name == name and r.N == N
             and all(r.resolution.get(k) == v for k, v in resolution.items())]
    if len(found) == 1:
        return found[0]
    if found:
        settings = "; ".join(str(r.resolution) for r in found)
        raise ParameterError(f"{len(found)} shipped Stokeslet runs {name!r} with N = {N}: "
                             f"choose one by its resolution ({settings})")
    have = ", ".join(f"{r.name} N={r.N}" for r in runs)
    raise ParameterError(f"no shipped Stokeslet run {name!r} with N = {N}"
                         f"{f' and {resolution}' if resolution else ''}; shipped: {have}")
