r"""The seven constants of eq. (25) (label eq:90a1) of one rigid helix, by regularised Stokeslets.

The helix of :func:`nflag.model.rft.helix` (base at the origin, axis :math:`\boldsymbol
e_z`) alone in the fluid gives the 6x6 resistance about its base,

.. math::

    \mathcal R = \begin{pmatrix}\mathsf K_C & \mathsf K_{TF}\\ \mathsf K_{TF}^T &
    \mathsf K_{FF}\end{pmatrix},

in the sense of eq. (4) and eq. (9) (labels eq:m04, eq:20): :math:`\mathsf K_C` force per
translation velocity, :math:`\mathsf K_{TF}` force per angular velocity about the base
(velocity :math:`\boldsymbol\omega\times\boldsymbol\xi`), :math:`\mathsf K_{FF}` torque about
the base per angular velocity; the sign convention of :mod:`nflag.constants` (negative
definite).  Unlike the RFT of :mod:`nflag.model.rft` it includes the hydrodynamic
interaction between distant parts of the filament.

Phase average (Section II B, eq. (16) (label eq:51)).  Spinning the helix by
:math:`\alpha` about its axis turns its resistance into
:math:`\mathsf Q(\alpha)\,\mathcal R\,\mathsf Q(\alpha)^T` *exactly* for an isolated
helix (Stokes flow and the discretisation, which is spun with it, are both covariant),
so the average over :math:`\alpha\in[0, 2\pi)` is the closed form of
:func:`nflag.model.rft.rotation_average` applied to each 3x3 block: one solve is
enough.  Entries of a rotated second-rank tensor carry the harmonics
:math:`e^{ik\alpha}`, :math:`|k|\le 2`, so an equally spaced average over :math:`P \ge 3`
phases is exact too; the tests check the closed form against :math:`P = 3` and
:math:`P = 5` solves.  Near a body (next round) the interaction adds higher harmonics
and :func:`nflag.stokeslets.cell.cell_resistance` averages numerically.
"""

from __future__ import annotations

import math

import numpy as np

from nflag.constants import FlagellumConstants
from nflag.model.frames import rotation
from nflag.model.rft import helix, rotation_average
from nflag.stokeslets.defaults import SEGMENTS_PER_TURN
from nflag.stokeslets.filaments import filament
from nflag.stokeslets.resistance import resistance_matrix
from nflag.validation import require_integer, require_positive

__all__ = ["SEGMENTS_PER_TURN", "constants_from_resistance", "helix_constants",
           "helix_resistance", "helix_segments"]


def helix_segments(length: float, pitch: float, helix_radius: float,
                   per_turn: int = SEGMENTS_PER_TURN) -> int:
    r"""Segments for ``per_turn`` per helical turn of arc :math:`\sqrt{\lambda^2+(2\pi b)^2}`.

    Parameters
    ----------
    length, pitch, helix_radius : float
        Arc length :math:`L`, pitch :math:`\lambda` and helix radius (amplitude) :math:`b`.
    per_turn : int, optional
        Segments per turn (default :data:`SEGMENTS_PER_TURN`), at least 4.

    Returns
    -------
    int
        :math:`\max(8, \lceil \text{per\_turn}\cdot L/\sqrt{\lambda^2+(2\pi b)^2}\rceil)`.
    """
    require_positive("length", length)
    require_positive("pitch", pitch)
    require_positive("helix_radius", helix_radius)
    per_turn = require_integer("per_turn", per_turn, 4)
    turns = length / math.hypot(pitch, 2.0 * math.pi * helix_radius)
    return max(8, math.ceil(per_turn * turns))


def helix_resistance(length: float, pitch: float, helix_radius: float,
                     filament_radius: float, handedness: int = -1, *,
                     segments: int | None = None, phase: float = 0.0,
                     method: str = "lu") -> np.ndarray:
    r"""The raw 6x6 resistance of the helix about its base, spun by ``phase`` (not averaged).

    Parameters
    ----------
    length, pitch, helix_radius : float
        The helix of :func:`nflag.model.rft.helix` (units of the body radius).
    filament_radius : float
        Filament radius :math:`a`; :math:`\varepsilon = \sqrt e\,a`.
    handedness : {-1, 1}, optional
        -1 left-handed (default, normal *E. coli*), +1 right-handed.
    segments : int or None, optional
        Number of segments (default :func:`helix_segments`).
    phase : float, optional
        Spin angle :math:`\alpha` about :math:`\boldsymbol e_z` (radians, default 0).
    method : {"lu", "gmres"}, optional
        Solver of :func:`nflag.stokeslets.resistance.resistance_matrix`.

    Returns
    -------
    numpy.ndarray, shape (6, 6)
        :math:`\mathcal R` (force, torque about the base) against (velocity, angular
        velocity), in the helix frame.
    """
    line = helix(length, pitch, helix_radius, handedness)
    n = helix_segments(length, pitch, helix_radius) if segments is None else segments
    f = filament(line, filament_radius, n)
    if phase:
        f = f.moved(rotation(np.array([0.0, 0.0, 1.0]), float(phase)), np.zeros(3))
    return resistance_matrix([f], method=method).matrix


def constants_from_resistance(R: np.ndarray) -> FlagellumConstants:
    r"""Phase-average a helix-frame 6x6 resistance and read off the seven constants.

    Each 3x3 block is averaged by :func:`nflag.model.rft.rotation_average` (the closed-form
    spin average of eq. (16)-(18), labels eq:51-eq:52b), then read as eq. (25) (eq:90a1).

    Parameters
    ----------
    R : array_like, shape (6, 6)
        Resistance about the base, axis :math:`\boldsymbol e_z`.

    Returns
    -------
    FlagellumConstants
        :math:`k_C, K_C, k_T, K_T, k_D, k_F, K_F`.
    """
    R = np.asarray(R, dtype=float)
    return FlagellumConstants.from_tensors(
        rotation_average(R[:3, :3]), rotation_average(R[:3, 3:]), rotation_average(R[3:, 3:]))


def helix_constants(length: float, pitch: float, helix_radius: float,
                    filament_radius: float, handedness: int = -1, *,
                    segments: int | None = None, method: str = "lu") -> FlagellumConstants:
    r"""The seven constants of eq. (25) (eq:90a1) of an isolated helix, spin-averaged.

    Drop-in for :func:`nflag.model.rft.flagellum_constants` of the same
    :func:`nflag.model.rft.helix` (same frame, base, signs; nondimensional with
    :math:`R = \mu = 1`).  Arguments as :func:`helix_resistance`.

    Parameters
    ----------
    length, pitch, helix_radius : float
        Arc length :math:`L`, pitch :math:`\lambda` and helix radius (amplitude)
        :math:`b` of the helix of :func:`nflag.model.rft.helix`, all positive (units of
        the body radius, :math:`R = 1`).
    filament_radius : float
        Filament radius :math:`a > 0` (same unit); the regularisation is
        :math:`\varepsilon = \sqrt e\,a`.
    handedness : {-1, 1}, optional
        -1 left-handed (default, normal *E. coli*), +1 right-handed.
    segments : int or None, optional
        Number of Stokeslet segments, at least 2; ``None`` (default) is
        :func:`helix_segments` (:data:`SEGMENTS_PER_TURN` per helical turn, at least 8).
    method : {"lu", "gmres"}, optional
        Solver of :func:`nflag.stokeslets.resistance.resistance_matrix` (default
        ``"lu"``, dense).

    Returns
    -------
    FlagellumConstants
        The constants from one Stokeslet solve, averaged in closed form (module
        docstring): :math:`k_C, K_C, k_T, K_T, k_D, k_F, K_F` in the sign convention of
        :mod:`nflag.constants` (nondimensional, :math:`R = \mu = 1`).

    Raises
    ------
    ParameterError
        If a length is not positive, ``handedness`` is not +1 or -1, ``segments`` is not
        an integer of at least 2, ``method`` is unknown or GMRES does not converge.
    """
    return constants_from_resistance(helix_resistance(
        length, pitch, helix_radius, filament_radius, handedness,
        segments=segments, method=method))
