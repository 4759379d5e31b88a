r"""How strongly the bodies of a cell interact: the off-diagonal blocks of its resistance.

The grand resistance :math:`\mathcal R` of a sphere and :math:`N` flagella
(:func:`~nflag.stokeslets.cell.cell_resistance`) has 6x6 self blocks
:math:`\mathcal R_{aa}` (the force and torque on body :math:`a` from its own motion)
and interaction blocks :math:`\mathcal R_{ab}`, :math:`a \ne b`, which resistive-force
theory sets to zero.  Their size *relative* to the self blocks is measured in the one
way that does not depend on units or on the mix of forces and torques in a block: with
:math:`-\mathcal R_{aa} = \mathsf C_a\mathsf C_a^T` (Cholesky; :math:`-\mathcal R` is
positive definite, so every self block is),

.. math::

    c_{ab} = \bigl\|\mathsf C_a^{-1}(-\mathcal R_{ab})\,\mathsf C_b^{-T}\bigr\|_2 ,

the off-diagonal block of the block-diagonally normalised matrix
:math:`\mathsf D^{-1/2}(-\mathcal R)\mathsf D^{-T/2}`.  It is invariant under a change of
units or of reference point of either body (a congruence of its rows and columns), and
:math:`0 \le c_{ab} < 1` for a positive-definite :math:`-\mathcal R` (a 2x2 block
submatrix of a positive-definite matrix, normalised, has off-diagonal norm below one):
:math:`c_{ab} = 0` is resistive-force theory, :math:`c_{ab} \to 1` two bodies that cannot
move independently.  The same measure on the 3x3 force-velocity blocks alone,
:math:`c^{UU}_{ab}`, is the translational coupling.

The regular polygon of Section II C (label sec:model) places flagellum :math:`i` at
:math:`\boldsymbol n^{(i)} = (\cos\Theta_i, \sin\Theta_i, 0)` with its axis along
:math:`\boldsymbol n^{(i)}` (:func:`nflag.model.frames.polygon_frames`);
:func:`polygon_resistance` builds that cell.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from functools import cache
from importlib import resources

import numpy as np
import scipy.linalg

from nflag.model.frames import polygon_frames, skew
from nflag.model.rft import helix, rotation_average
from nflag.stokeslets.cell import align, cell_resistance
from nflag.stokeslets.helix import helix_resistance, helix_segments
from nflag.stokeslets.resistance import GrandResistance, resistance_matrix
from nflag.stokeslets.surfaces import sphere_surface
from nflag.validation import ParameterError, require_integer

__all__ = ["Couplings", "coupling", "couplings", "isolated_resistance", "polygon_geometry",
           "polygon_resistance", "rigid_cell_resistance", "shipped_polygon_resistance",
           "sphere_alone"]


def polygon_geometry(N: int) -> tuple[np.ndarray, np.ndarray]:
    r"""Attachment normals and axes of the regular polygon at rest (Section II C).

    Parameters
    ----------
    N : int
        Number of flagella, :math:`N \ge 2`.

    Returns
    -------
    normals, directions : numpy.ndarray, shape (N, 3)
        :math:`\boldsymbol n^{(i)} = \boldsymbol e^{(i)} = (\cos\Theta_i, \sin\Theta_i, 0)`,
        the axes of :func:`~nflag.model.frames.polygon_frames` at zero hook angles.
    """
    N = require_integer("N", N, 2)
    axes = polygon_frames(N)[:, :, 2]
    # Exact zeros where the frames carry round-off (cos(pi/2)), so normals are unit rows.
    axes = np.where(np.abs(axes) < 1e-15, 0.0, axes)
    return axes, axes.copy()


def coupling(R: np.ndarray, a: int, b: int, part: str = "full") -> float:
    r"""The normalised interaction :math:`c_{ab}` of bodies ``a`` and ``b`` (module docstring).

    Parameters
    ----------
    R : numpy.ndarray, shape (6B, 6B)
        A grand resistance matrix (negative definite).
    a, b : int
        Body indices, :math:`a \ne b`.
    part : {"full", "translation"}, optional
        The 6x6 blocks (default) or their 3x3 force-velocity parts.

    Returns
    -------
    float
        :math:`c_{ab} \in [0, 1)`.

    Raises
    ------
    ParameterError
        For ``a == b``, an index out of range or an unknown ``part``.
    """
    R = np.asarray(R, dtype=float)
    B = R.shape[0] // 6
    for name, k in (("a", a), ("b", b)):
        if not (isinstance(k, int | np.integer) and 0 <= k < B):
            raise ParameterError(f"{name} must be a body index in [0, {B}), got {k!r}")
    if a == b:
        raise ParameterError("a and b must be different bodies")
    if part not in ("full", "translation"):
        raise ParameterError(f"part must be 'full' or 'translation', got {part!r}")
    w = 6 if part == "full" else 3

    def blk(i, j):
        return -R[6 * i:6 * i + w, 6 * j:6 * j + w]

    Ca = scipy.linalg.cholesky(blk(a, a), lower=True)
    Cb = scipy.linalg.cholesky(blk(b, b), lower=True)
    X = scipy.linalg.solve_triangular(Ca, blk(a, b), lower=True)
    X = scipy.linalg.solve_triangular(Cb, X.T, lower=True).T
    return float(np.linalg.norm(X, 2))


@dataclass(frozen=True)
class Couplings:
    r"""The interaction measures of a polygon cell (body 0, flagella 1..N).

    Attributes
    ----------
    body_flagellum, neighbours, flagella : float
        The largest :math:`c_{0i}` (body and a flagellum), :math:`c_{i,i+1}` (adjacent
        flagella) and :math:`c_{ij}` over all flagellum pairs (by symmetry the cell's
        equivalent pairs agree up to the discretisation).
    body_flagellum_translation, neighbours_translation, flagella_translation : float
        The same for the 3x3 force-velocity blocks.
    """

    body_flagellum: float
    neighbours: float
    flagella: float
    body_flagellum_translation: float
    neighbours_translation: float
    flagella_translation: float


def couplings(R: np.ndarray) -> Couplings:
    r"""The interaction measures :class:`Couplings` of a cell's grand resistance ``R``.

    Parameters
    ----------
    R : numpy.ndarray, shape (6(N+1), 6(N+1))
        Body 0 the sphere, bodies 1..N the flagella in polygon order, :math:`N \ge 2`.

    Returns
    -------
    Couplings
    """
    R = np.asarray(R, dtype=float)
    N = R.shape[0] // 6 - 1
    if N < 2 or R.shape != (6 * (N + 1), 6 * (N + 1)):
        raise ParameterError(f"R must be the 6(N+1)-square matrix of N >= 2 flagella, "
                             f"got shape {R.shape}")
    out = {}
    for part, tag in (("full", ""), ("translation", "_translation")):
        out["body_flagellum" + tag] = max(coupling(R, 0, i, part) for i in range(1, N + 1))
        out["neighbours" + tag] = max(coupling(R, i, i % N + 1, part)
                                      for i in range(1, N + 1))
        out["flagella" + tag] = max(coupling(R, i, j, part) for i in range(1, N + 1)
                                    for j in range(i + 1, N + 1))
    return Couplings(**out)


def polygon_resistance(N: int, length: float, pitch: float, helix_radius: float,
                       filament_radius: float, handedness: int = -1, *,
                       body_points: int = 800, per_turn: int = 32, gap: float = 0.1,
                       phases: int = 4) -> GrandResistance:
    r"""The spin-averaged grand resistance of the regular-polygon cell at rest.

    Parameters
    ----------
    N : int
        Number of flagella, :math:`N \ge 2`.
    length, pitch, helix_radius, filament_radius : float
        The helix of :func:`nflag.model.rft.helix` (units of the body radius).
    handedness : {-1, 1}, optional
        -1 left-handed (default).
    body_points, per_turn, gap, phases : optional
        Resolution: points on the sphere, segments per helical turn, base gap, spin
        phases (:func:`~nflag.stokeslets.cell.cell_resistance`).

    Returns
    -------
    GrandResistance
        Body 0 the sphere, body :math:`i` flagellum :math:`i` at :math:`\Theta_i`.
    """
    normals, axes = polygon_geometry(N)
    return cell_resistance(helix(length, pitch, helix_radius, handedness), filament_radius,
                           normals, axes, body_points=body_points,
                           segments=helix_segments(length, pitch, helix_radius, per_turn),
                           gap=gap, phases=phases)


@cache
def shipped_polygon_resistance() -> dict:
    r"""The polygon cells' resistances shipped in ``data/polygon_resistance.json``.

    Written by ``scripts/stokeslet_polygon.py`` (too slow to recompute on every build).

    Returns
    -------
    dict
        ``settings`` (the arguments of :func:`polygon_resistance`), ``matrices``
        (``N`` as a string to a NumPy array) and ``phase_check`` (the relative change of
        one cell's matrix when the spin phases are doubled).
    """
    text = resources.files("nflag.stokeslets").joinpath(
        "data/polygon_resistance.json").read_text(encoding="utf-8")
    data = json.loads(text)
    data["matrices"] = {k: np.array(v) for k, v in data["matrices"].items()}
    return data


def rigid_cell_resistance(R: np.ndarray, references: np.ndarray) -> np.ndarray:
    r"""The 6x6 resistance of the whole cell moving as one rigid body, about the origin.

    A rigid motion :math:`(\boldsymbol U, \boldsymbol\Omega)` moves body :math:`b` with
    :math:`(\boldsymbol U + \boldsymbol\Omega\times\boldsymbol x_b, \boldsymbol\Omega)`
    about its reference point :math:`\boldsymbol x_b`, i.e.
    :math:`\mathsf T_b = \begin{pmatrix}\mathsf 1 & -[\boldsymbol x_b]_\times\\ 0 &
    \mathsf 1\end{pmatrix}`, and the total force and torque about the origin are
    :math:`\mathsf T^T\mathcal R\,\mathsf T`.  Its diagonal in the polygon's axes is the
    rigid part of the block constants: in-plane and normal translation (the
    :math:`C_{D1}`, :math:`C_{D3}` of eq. (53) (label eq:96b)), in-plane and normal
    rotation (:math:`C_{R1}`, :math:`C_{R3}`).

    Parameters
    ----------
    R : numpy.ndarray, shape (6B, 6B)
        Grand resistance, blocks about the ``references``.
    references : numpy.ndarray, shape (B, 3)
        Reference point of each body.

    Returns
    -------
    numpy.ndarray, shape (6, 6)
        :math:`\mathsf T^T\mathcal R\,\mathsf T`.
    """
    x = np.asarray(references, dtype=float)
    B = len(x)
    T = np.zeros((B, 6, 6))
    T[:, :3, :3] = np.eye(3)
    T[:, 3:, 3:] = np.eye(3)
    T[:, :3, 3:] = -skew(x)
    T = T.reshape(6 * B, 6)
    return T.T @ np.asarray(R, dtype=float) @ T


def block_diagonal(R: np.ndarray) -> np.ndarray:
    r"""``R`` with every interaction (off-diagonal 6x6) block set to zero.

    Parameters
    ----------
    R : array_like, shape (6B, 6B)
        A grand resistance matrix of :math:`B` bodies (e.g. the ``matrix`` of
        :func:`polygon_resistance`), 6x6 blocks :math:`\mathcal R_{ab}` of force and
        torque against velocity and angular velocity.

    Returns
    -------
    numpy.ndarray, shape (6B, 6B)
        A new float array: the self blocks :math:`\mathcal R_{aa}` on the diagonal,
        zeros elsewhere (the structure resistive-force theory assumes).

    Raises
    ------
    ParameterError
        If ``R`` is not a square matrix whose size is a positive multiple of 6.
    """
    R = np.asarray(R, dtype=float)
    if R.ndim != 2 or R.shape[0] != R.shape[1] or R.shape[0] % 6 or not R.size:
        raise ParameterError(f"R must be a square matrix of 6x6 blocks (6B x 6B, B >= 1), "
                             f"got shape {R.shape}")
    out = np.zeros_like(R)
    for b in range(R.shape[0] // 6):
        s = slice(6 * b, 6 * b + 6)
        out[s, s] = R[s, s]
    return out


@cache
def sphere_alone(body_points: int) -> np.ndarray:
    r"""The 6x6 resistance of the discretised unit sphere alone, about its centre (cached).

    The same for every cell, so one LU of :math:`3n` unknowns serves them all.

    Parameters
    ----------
    body_points : int
        Points :math:`n` on the sphere (:func:`~nflag.stokeslets.surfaces.sphere_surface`).

    Returns
    -------
    numpy.ndarray, shape (6, 6)
        Read-only; close to :math:`-6\pi\mu R` and :math:`-8\pi\mu R^3` on the diagonal.
    """
    R = resistance_matrix([sphere_surface(body_points)]).matrix
    R.setflags(write=False)
    return R


def isolated_resistance(N: int, length: float, pitch: float, helix_radius: float,
                        filament_radius: float, handedness: int = -1, *,
                        body_points: int = 800, per_turn: int = 32,
                        **_ignored) -> np.ndarray:
    r"""The polygon cell's resistance *without* interactions, same discretisation.

    Block diagonal: the sphere alone (``body_points`` points) and, for each flagellum,
    the isolated helix's spin-averaged 6x6 resistance (closed-form average of
    :mod:`nflag.stokeslets.helix`, the blocks the seven constants are read from) turned
    to the flagellum's axis; each block about its own reference point, so the base gap
    does not enter (it does in :func:`rigid_cell_resistance`).  It is
    what resistive-force theory's structure assumes, with Stokeslet constants.

    Parameters
    ----------
    N, length, pitch, helix_radius, filament_radius, handedness, body_points, per_turn
        As :func:`polygon_resistance` (other keywords, ``gap`` and ``phases``, are ignored,
        so that the same settings can be passed to both).

    Returns
    -------
    numpy.ndarray, shape (6(N+1), 6(N+1))
        The block-diagonal resistance.
    """
    _, axes = polygon_geometry(N)
    own = helix_resistance(length, pitch, helix_radius, filament_radius, handedness,
                           segments=helix_segments(length, pitch, helix_radius, per_turn))
    avg = np.block([[rotation_average(own[:3, :3]), rotation_average(own[:3, 3:])],
                    [rotation_average(own[3:, :3]), rotation_average(own[3:, 3:])]])
    out = np.zeros((6 * (N + 1), 6 * (N + 1)))
    out[:6, :6] = sphere_alone(body_points)
    for i, e in enumerate(axes, start=1):
        Q = np.kron(np.eye(2), align(e))
        out[6 * i:6 * i + 6, 6 * i:6 * i + 6] = Q @ avg @ Q.T
    return out
