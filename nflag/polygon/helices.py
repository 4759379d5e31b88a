"""Quasi-random helices: the RFT constants of a deterministic spread of helical flagella.

Used to test the closed forms of Section 5 and Appendix B away from the E. coli helix:
a Halton sequence (:class:`scipy.stats.qmc.Halton`, unscrambled) over a box of arc
length, pitch, helix radius and drag law.  Units: cell radius :math:`R = 1`.
"""

from __future__ import annotations

import numpy as np

from nflag.validation import ParameterError, require_integer

__all__ = ["SAMPLE_BOX", "sample_helices"]


#: The box of :func:`sample_helices`: log-uniform arc length L, pitch, helix radius and
#: drag prefactor c (:math:`C_n = -4\pi c`), uniform :math:`\gamma = C_t/C_n`.
SAMPLE_BOX = {"L": (0.3, 20.0), "pitch": (0.5, 5.0), "radius": (0.05, 0.5), "c": (0.05, 0.6),
              "gamma": (0.4, 0.95)}


def _halton(n: int, dims: int, skip: int = 1) -> np.ndarray:
    """The first ``n`` points (after ``skip``) of the Halton sequence in ``[0, 1)^dims``.

    :class:`scipy.stats.qmc.Halton` unscrambled (radical inverses in the first ``dims``
    primes): the same points, bit for bit, as the radical inverses typed here before.
    Imported on first use (about 0.8 s).  At most 10 dimensions, as before.
    """
    if dims > 10:
        raise ParameterError(f"at most 10 dimensions, got {dims}")
    from scipy.stats import qmc

    sequence = qmc.Halton(d=dims, scramble=False)
    if skip:
        sequence.fast_forward(skip)
    return sequence.random(n)


def sample_helices(
    n: int, skip: int = 1, per_panel: int = 16
) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    r"""RFT constants of ``n`` left-handed helices spread over :data:`SAMPLE_BOX`.

    Points ``skip .. skip + n - 1`` of the Halton sequence, mapped onto the box, then
    :func:`nflag.model.rft.flagellum_constants` of each helix (chirality included:
    :math:`k_D = -K_T/2`).  Deterministic.  Returns ``(constants, geometry)``: the
    seven constants and the five parameters of the box, as arrays of length ``n``.

    Parameters
    ----------
    n : int
        Number of helices, :math:`n \ge 1`.
    skip : int, optional
        Index of the first Halton point, a non-negative integer (default 1: point 0,
        the lower corner of the box, is left out).
    per_panel : int, optional
        Gauss-Legendre nodes per panel of each centreline in
        :func:`~nflag.model.rft.flagellum_constants` (:math:`\ge 2`; default 16).

    Returns
    -------
    constants : dict of str to numpy.ndarray
        The constants ``k_C, K_C, k_T, K_T, k_D, k_F, K_F`` of each helix, shape
        ``(n,)`` each (nondimensional, :math:`R = \mu = 1`).
    geometry : dict of str to numpy.ndarray
        The keys of :data:`SAMPLE_BOX`, shape ``(n,)`` each: arc length ``L``,
        ``pitch`` and helix ``radius`` in cell radii, drag prefactor ``c``
        (:math:`C_n = -4\pi c`) and ``gamma`` :math:`= C_t/C_n`.

    Raises
    ------
    ParameterError
        If ``n`` is not an integer :math:`\ge 1`, ``skip`` not an integer :math:`\ge 0`
        or ``per_panel`` not an integer :math:`\ge 2`.
    """
    from nflag.model.rft import DragCoefficients, flagellum_constants, helix

    n = require_integer("n", n, 1)
    skip = require_integer("skip", skip, 0)
    names = tuple(SAMPLE_BOX)
    lo = np.array([SAMPLE_BOX[k][0] for k in names])
    hi = np.array([SAMPLE_BOX[k][1] for k in names])
    log = np.array([k != "gamma" for k in names])
    u = _halton(n, len(names), skip)
    x = np.where(log, np.exp(np.log(lo) + u * (np.log(hi) - np.log(lo))), lo + u * (hi - lo))
    consts = [flagellum_constants(helix(L, pitch, a, -1), DragCoefficients.from_prefactor(c, g),
                                  per_panel=per_panel) for L, pitch, a, c, g in x]
    constants = {k: np.array([getattr(f, k) for f in consts]) for k in consts[0].as_dict()}
    return constants, {k: x[:, i] for i, k in enumerate(names)}
