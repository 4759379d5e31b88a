r"""Where a 2x2 system affine in its drive first loses stability.

Every reduced block of the polygon, driven by a rotation rate (:mod:`nflag.polygon.symmetry`)
or a motor torque (:mod:`nflag.polygon.torque`), is a :math:`2\times2` matrix
:math:`J(w) = J_0 + w J_1` in the drive :math:`w` (only the right-hand sides of the
block systems depend on it, linearly).  It is stable exactly when
:math:`\operatorname{tr}J < 0` and :math:`\det J > 0`, where :math:`\det J(w)` is a
quadratic and :math:`\operatorname{tr}J(w)` a linear polynomial with coefficients in closed
form.  Stability can only be lost at a root of the determinant (a real eigenvalue through
zero) or at the root of the trace while the determinant is positive (a complex pair
:math:`\pm i\sqrt{\det J}` on the imaginary axis, an oscillatory onset).  The roots are
computed exactly; between consecutive roots the signs are constant and are read at the
midpoints, where neither polynomial vanishes, so a root at which nothing changes (the
determinant touching zero) is not taken for an onset.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from nflag.validation import ParameterError

__all__ = ["AffineOnset", "affine_onset", "scale_onset"]


@dataclass(frozen=True)
class AffineOnset:
    r"""The first loss of stability along the drive, entry by entry.

    Attributes
    ----------
    drive : ndarray
        The signed drive :math:`w` (``direction * s`` with :math:`s > 0` the distance
        travelled); ``direction * inf`` where the block stays stable, 0 where it is
        unstable without any drive.
    oscillatory : ndarray of bool
        True where the onset is a complex pair crossing the imaginary axis.
    frequency : ndarray
        :math:`|\operatorname{Im}\lambda|` at the onset (0 for a real onset or none).
    undriven : ndarray of bool
        True where the block is already unstable at :math:`w = 0`.
    """

    drive: np.ndarray
    oscillatory: np.ndarray
    frequency: np.ndarray
    undriven: np.ndarray


def _positive_roots(c2: np.ndarray, c1: np.ndarray, c0: np.ndarray) -> np.ndarray:
    """The positive real roots of :math:`c_2 s^2 + c_1 s + c_0` (either leading coefficient
    may vanish), computed without cancellation; ``inf`` fills the missing ones.  Shape
    ``(..., 2)``."""
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        disc = c1 * c1 - 4.0 * c2 * c0
        q = -0.5 * (c1 + np.copysign(np.sqrt(np.maximum(disc, 0.0)), c1))
        quadratic = c2 != 0.0
        first = np.where(quadratic, q / c2, np.where(c1 != 0.0, -c0 / c1, np.inf))
        second = np.where(quadratic & (q != 0.0), c0 / q, np.inf)
        roots = np.stack([first, second], axis=-1)
    real = (disc >= 0.0) | ~quadratic
    ok = real[..., None] & np.isfinite(roots) & (roots > 0.0)
    return np.where(ok, roots, np.inf)


def affine_onset(
    J0: np.ndarray, J1: np.ndarray, direction: np.ndarray | float = 1.0
) -> AffineOnset:
    r"""The first :math:`w` with :math:`w\cdot\text{direction} > 0` at which
    :math:`J_0 + w J_1` loses stability (module docstring), vectorised.

    Parameters
    ----------
    J0, J1 : ndarray, shape (..., 2, 2)
        The undriven matrix and the change per unit drive.
    direction : ndarray or float
        The sign of the drive searched (+1 or -1, broadcast against the batch).

    Returns
    -------
    AffineOnset
    """
    J0, J1 = np.asarray(J0, dtype=float), np.asarray(J1, dtype=float)
    sign = np.asarray(direction, dtype=float)
    if not (np.all(np.isfinite(J0)) and np.all(np.isfinite(J1))):
        raise ParameterError("the block matrices J0, J1 must be finite (a non-finite entry "
                             "means the constants or the drive left double precision)")
    if np.any(np.abs(sign) != 1.0):
        raise ParameterError("direction must be +1 or -1 entry by entry (the sign of the "
                             "drive that pushes; 0 means no propulsion, K_T = 0)")
    a0, b0, c0_, d0 = J0[..., 0, 0], J0[..., 0, 1], J0[..., 1, 0], J0[..., 1, 1]
    a1, b1, c1_, d1 = J1[..., 0, 0], J1[..., 0, 1], J1[..., 1, 0], J1[..., 1, 1]
    # In the distance s = w * direction >= 0 travelled along the drive.
    det2 = a1 * d1 - b1 * c1_
    det1 = sign * (a0 * d1 + a1 * d0 - b0 * c1_ - b1 * c0_)
    det0 = a0 * d0 - b0 * c0_
    tr1, tr0 = sign * (a1 + d1), a0 + d0
    det0, det1, det2, tr0, tr1 = np.broadcast_arrays(det0, det1, det2, tr0, tr1)

    def det(s):
        return (det2 * s + det1) * s + det0

    def stable(s):
        with np.errstate(invalid="ignore", over="ignore"):
            return (tr1 * s + tr0 < 0.0) & (det(s) > 0.0)

    det_roots = _positive_roots(det2, det1, det0)
    tr_root = _positive_roots(np.zeros_like(tr1), tr1, tr0)[..., 0]
    candidates = np.sort(np.concatenate([det_roots, tr_root[..., None]], axis=-1), axis=-1)
    undriven = ~stable(np.zeros_like(det0))
    onset = np.full(det0.shape, np.inf)
    found = undriven.copy()
    onset[undriven] = 0.0
    for k in range(3):
        s = candidates[..., k]
        # The next distinct root (a double root of the determinant appears twice): the
        # signs are read half-way to it, where neither polynomial vanishes.
        later = np.where(candidates > s[..., None], candidates, np.inf).min(axis=-1)
        after = np.where(np.isfinite(later), later, 2.0 * s)
        with np.errstate(invalid="ignore", over="ignore"):
            lost = np.isfinite(s) & ~found & ~stable(0.5 * (s + after))
        onset = np.where(lost, s, onset)
        found |= lost
    with np.errstate(invalid="ignore", over="ignore"):
        det_there = np.where(np.isfinite(onset), det(np.where(np.isfinite(onset), onset, 0.0)), 0.0)
    at_trace = (onset == tr_root) & ~np.any(det_roots == onset[..., None], axis=-1)
    oscillatory = found & ~undriven & at_trace & (det_there > 0.0)
    frequency = np.where(oscillatory, np.sqrt(np.maximum(det_there, 0.0)), 0.0)
    return AffineOnset(sign * onset, oscillatory, frequency, undriven)


def scale_onset(kappa: np.ndarray, unit: np.ndarray, what: str) -> np.ndarray:
    r"""An onset (or a critical rate, or a frequency there) found at :math:`\kappa = 1`,
    scaled to ``kappa``.

    Every block is homogeneous of degree one in the hook stiffness and the drive together
    (the balance is forced by :math:`\kappa\theta` and by the drive, linearly), so
    :math:`J(\kappa, w) = \kappa J(1, w/\kappa)` and the onset is :math:`\kappa` times
    the onset at :math:`\kappa = 1`: exact for any :math:`\kappa`, where building the
    blocks at an extreme :math:`\kappa` would under- or overflow their determinant.

    Parameters
    ----------
    kappa : ndarray
        Hook stiffness :math:`\kappa > 0`.
    unit : ndarray
        The onset at :math:`\kappa = 1` (``inf`` for none).
    what : str
        What is scaled, for the error message (e.g. ``"the normal onset"``).

    Returns
    -------
    ndarray
        ``kappa * unit``; ``inf`` stays "never unstable".

    Raises
    ------
    ParameterError
        If a finite onset overflows a float.
    """
    with np.errstate(over="ignore", invalid="ignore"):
        scaled = kappa * unit
    if np.any(np.isfinite(unit) & ~np.isfinite(scaled)):
        raise ParameterError(f"{what} (kappa times its value at kappa = 1) overflows a float "
                             f"for kappa = {kappa!r}; give a smaller kappa (values below "
                             "1.8e308)")
    return scaled
