r"""Closed forms of Sections 3-5: growth rates, critical rotation rates and the ratio r.

Two families, both vectorised (NumPy broadcasting over every argument):

* the paper's closed forms, ``model="paper"``: the growth rates
  :math:`A_T, A_{R3}` (eq. (68) (label eq:151c), eq. (69) (label eq:151d)), :math:`A_{T3}, A_R` (eq.
  (72) (label eq:152c), eq. (73) (label eq:152d)) -- for N = 2 eq. (46) (label eq:81d2a), eq. (47)
  (label eq:81d2b) -- and the critical rates of eq. (74) (label eq:153a), eq. (75) (label eq:153b)
  (N = 2: eq. (49) (label eq:81e1), eq. (50) (label eq:81e2)).  They follow from the blocks of
  :mod:`nflag.polygon.symmetry` once the translation-rotation couplings :math:`C_{Cj}` and the
  chirality :math:`k_D` are dropped, as eq. (31) (label eq:75) does.  They are written here with
  signs rather than the paper's absolute values; the two agree for the paper's sign convention
  :math:`K_T k_T > 0` (pushers at :math:`\omega_0 > 0`), and the signed form stays right for the
  other handedness.
* the first-principles critical rates, ``model="exact"``: the rotation rate at which an
  eigenvalue of a reduced block of :mod:`nflag.polygon.symmetry` (couplings and chirality
  kept) crosses zero.  A zero eigenvalue needs a static solution
  :math:`\dot{\tilde\theta} = \dot{\tilde\phi} = 0` of the 4x4 system, i.e.
  :math:`\kappa\,\mathsf{M}\,\mathsf{L}^{-1} x = \omega_0\mathsf{G}' x` with
  :math:`\mathsf{M}` the rigid-body block, :math:`\mathsf{L}` the hook-row coupling and
  :math:`\omega_0\mathsf{G}'` the propulsive part of the right-hand side: the two critical
  rates of an axis are the eigenvalues of :math:`\kappa\,\mathsf{G}'^{-1}\mathsf{M}\mathsf{L}^{-1}`.

In-plane quantities are computed on the y axis, which exists for every N (the x
combinations vanish identically when N = 2; for N >= 3 the x and y axes are equivalent).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal

import numpy as np

from nflag._docs import shared_parameters
from nflag.constants import BodyDrag, FlagellumConstants
from nflag.polygon.affine import affine_onset, scale_onset
from nflag.polygon.symmetry import (
    as_arrays,
    drag_sums,
    eig2_entries,
    flagella_count,
    polygon_sums,
    reduced_matrices,
)
from nflag.validation import (
    ParameterError,
    require_broadcast,
    require_finite_result,
    require_nonzero,
    require_positive,
    require_real,
)

__all__ = [
    "RATE_NAMES",
    "critical_rates",
    "growth_rates",
    "most_unstable",
    "onset_rates",
]

#: The four critical rates, in the order of eq:153a, eq:153b.
RATE_NAMES = ("omega0T", "omega0T3", "omega0R", "omega0R3")

Flagellum = FlagellumConstants | Mapping[str, Any]


@shared_parameters("N", "flagellum", "kappa", "omega0", "body")
def growth_rates(
    N: Any, flagellum: Flagellum, kappa: Any, omega0: Any, body: BodyDrag | None = None
) -> dict[str, np.ndarray]:
    r"""The paper's growth rates and couplings (no :math:`C_{Cj}`, no :math:`k_D`).

    Evaluates eq. (68) (label eq:151c), eq. (69) (eq:151d), eq. (72) (eq:152c) and
    eq. (73) (eq:152d) -- for N = 2 eq. (46) (eq:81d2a) and eq. (47) (eq:81d2b) -- with
    the in-plane sums taken on the y axis, :math:`S = \sum_i\cos^2\Theta_i`.

    Parameters
    ----------

    Returns
    -------
    dict of str to numpy.ndarray
        ``A_T`` (eq. (68) / eq. (46)), ``A_R3`` (eq. (69)), ``A_T3`` (eq. (72)),
        ``A_R`` (eq. (73) / eq. (47)), the in-plane coupling ``A_TR3`` (lower-left entry
        of eq. (58) (eq:131a), eq. (66)-(67) (eq:151a-b): rate of :math:`\tilde\phi`
        driven by :math:`\tilde\theta`) and the normal coupling ``A_RT3`` (rate of
        :math:`\tilde\theta_3` driven by :math:`\tilde\phi_3`, eq. (62) (eq:133)), and
        the determinants ``Delta_T``, ``Delta_R3``, ``Delta_T3``, ``Delta_R``; all
        broadcast to the common shape of the arguments.  Rates are in the inverse time
        unit of :math:`\kappa` and :math:`\omega_0`.  For N = 2, ``A_T == A_T3`` and
        ``A_R == A_R3``.

    Raises
    ------
    ParameterError
        If an argument is out of range or a result is not finite.
    """
    f = as_arrays(flagellum)
    kappa = np.asarray(require_positive("kappa", kappa), dtype=float)
    omega0 = require_real("omega0", omega0)
    require_broadcast(N=flagella_count(N), kappa=kappa, omega0=omega0, **f)
    with np.errstate(over="ignore", invalid="ignore"):
        out = _growth_rates(N, f, kappa, omega0, body)
    return require_finite_result("the growth rates", out, kappa=kappa, omega0=omega0)


def _growth_rates(N, f, kappa, omega0, body):
    d = drag_sums(N, f, body)
    Nf = flagella_count(N)
    _, S = polygon_sums(Nf)  # in-plane on the y axis: sum of cos^2
    kT, kF, KT, KF = f["k_T"], f["k_F"], f["K_T"], f["K_F"]
    kf = kT + kF
    Delta_T = d["C_D2"] * kF - S * kT**2
    Delta_R3 = d["C_R2"] * kF - S * kf**2
    Delta_T3 = d["C_D3"] * kF - Nf * kT**2
    Delta_R = d["C_R3"] * kF - Nf * kf**2
    return {
        "A_T": (S * KT * kT * omega0 + d["C_D2"] * kappa) / Delta_T,
        "A_R3": (S * KT * kf * omega0 + d["C_R2"] * kappa) / Delta_R3,
        "A_T3": (Nf * KT * kT * omega0 + d["C_D3"] * kappa) / Delta_T3,
        "A_R": (Nf * KT * kf * omega0 + d["C_R3"] * kappa) / Delta_R,
        "A_TR3": -S * kf * KF * omega0 / Delta_R3,
        "A_RT3": Nf * kf * KF * omega0 / Delta_R,
        "Delta_T": Delta_T,
        "Delta_R3": Delta_R3,
        "Delta_T3": Delta_T3,
        "Delta_R": Delta_R,
    }


def critical_rates(
    N: Any,
    flagellum: Flagellum,
    kappa: Any,
    body: BodyDrag | None = None,
    *,
    model: Literal["paper", "exact"] = "paper",
) -> dict[str, np.ndarray]:
    r"""The critical rotation rates :math:`\omega_{0T}, \omega_{0T3}, \omega_{0R}, \omega_{0R3}`.

    ``model="paper"``: eq. (74) (label eq:153a) and eq. (75) (eq:153b) -- for N = 2
    eq. (49) (eq:81e1) and eq. (50) (eq:81e2) -- signed:
    :math:`\omega_{0T} = -\kappa C_{D2}/(S K_T k_T)` etc., with :math:`S = N/2` in plane
    (the in-plane sums taken on the y axis).  ``model="exact"``: the zero crossings of
    the first-principles blocks (module docstring), the eigenvalues of
    :math:`\kappa\,\mathsf{G}'^{-1}\mathsf{M}\mathsf{L}^{-1}` per axis; the rates are
    returned complex where a block has no real crossing (its onset is then
    oscillatory: see :func:`onset_rates`).  Positive rates mean the instability needs
    pushing flagella (Section 4D).

    Parameters
    ----------
    N : int or array_like of int
        Number of flagella on the regular polygon, :math:`N \ge 2` (broadcasts).
    flagellum : FlagellumConstants or mapping of str to array_like
        The seven constants :math:`k_C, K_C, k_T, K_T, k_D, k_F, K_F` of one flagellum
        (nondimensional, :math:`R = \mu = 1`); a mapping of arrays broadcasts over a
        grid, and a missing ``k_D`` means zero chirality (validated by
        :func:`~nflag.polygon.symmetry.as_arrays`).
        :math:`K_T` must be nonzero; ``model="paper"`` also needs :math:`k_T \ne 0` and
        :math:`k_T + k_F \ne 0`, ``model="exact"`` needs
        :math:`k_T(k_T + k_F) + k_D^2 \ne 0`.
    kappa : float or array_like
        Hook stiffness :math:`\kappa > 0` (nondimensional).
    body : BodyDrag or None, optional
        Body drag :math:`C_D, C_R`; ``None`` is the Stokes sphere of unit radius,
        :math:`C_D = -6\pi`, :math:`C_R = -8\pi`.
    model : {"paper", "exact"}, optional
        The paper's closed forms (default) or the first-principles crossings.

    Returns
    -------
    dict of str to numpy.ndarray
        Keys :data:`RATE_NAMES` (``omega0T``, ``omega0T3``, ``omega0R``, ``omega0R3``),
        the signed critical :math:`\omega_0` of each branch (nondimensional rate,
        the time unit of :math:`\kappa`), broadcast over the arguments; real for
        ``model="paper"``, possibly complex for ``model="exact"``.

    Raises
    ------
    ParameterError
        If ``model`` is unknown, a divisor above vanishes, an argument is out of range
        or a result is not finite.
    """
    f = as_arrays(flagellum)
    kappa = np.asarray(require_positive("kappa", kappa), dtype=float)
    require_broadcast(N=flagella_count(N), kappa=kappa, **f)
    if model not in ("paper", "exact"):
        raise ParameterError(f"model must be 'paper' or 'exact', got {model!r}")
    _nonzero(f, "K_T", f["K_T"], "without propulsion there is no critical rate")
    rates = (_paper_rates if model == "paper" else _exact_rates)(N, f, kappa, body)
    return require_finite_result("the critical rates", rates, kappa=kappa)


def _paper_rates(N: Any, f: Mapping[str, np.ndarray], kappa: np.ndarray,
                 body: BodyDrag | None) -> dict[str, np.ndarray]:
    """eq. (74)-(75) (labels eq:153a, eq:153b), signed."""
    # eq:153a divides by K_T k_T, eq:153b by K_T (k_T + k_F).
    _nonzero(f, "k_T", f["k_T"], "eq:153a (eq:81e1) divides by K_T k_T")
    _nonzero(f, "k_T + k_F", f["k_T"] + f["k_F"],
             "eq:153b (eq:81e2) divides by K_T (k_T + k_F)")
    with np.errstate(over="ignore", invalid="ignore"):
        d = drag_sums(N, f, body)
        Nf = flagella_count(N)
        _, S = polygon_sums(Nf)
        kT, kf, KT = f["k_T"], f["k_T"] + f["k_F"], f["K_T"]
        return {
            "omega0T": -kappa * d["C_D2"] / (S * KT * kT),
            "omega0T3": -kappa * d["C_D3"] / (Nf * KT * kT),
            "omega0R": -kappa * d["C_R3"] / (Nf * KT * kf),
            "omega0R3": -kappa * d["C_R2"] / (S * KT * kf),
        }


def _exact_rates(N: Any, f: Mapping[str, np.ndarray], kappa: np.ndarray,
                 body: BodyDrag | None) -> dict[str, np.ndarray]:
    r"""The zero crossings of the first-principles blocks: eigenvalues of
    :math:`\kappa\,G'^{-1} M L^{-1}` (module docstring)."""
    # Entry by entry (2x2 algebra on arrays, never stacked): the grid of Fig. 4 has 10^6
    # points, where stacking 4x4 blocks and batched LAPACK calls cost 15x the paper's
    # closed forms.
    d = drag_sums(N, f, body)
    Nf = flagella_count(N)
    _, Sc = polygon_sums(Nf)
    kT, kD, kF, KT, KF = f["k_T"], f["k_D"], f["k_F"], f["K_T"], f["K_F"]
    kf = kT + kF
    # (M, L, G') of each axis block (symmetry._blocks): M the rigid-body rows' drag, L the
    # hook rows' coupling to (U, Omega), G' the propulsive right-hand side at omega0 = 1.
    parts = {
        "y": ((d["C_D2"], d["C_C2"], d["C_C2"], d["C_R2"]),
              (kT * Sc, -kD * Sc, -kD * Sc, -kf * Sc),
              (-KT, 0.0, -KF, KT)),
        "z": ((d["C_D3"], d["C_C3"], d["C_C3"], d["C_R3"]),
              (Nf * kD, Nf * kf, Nf * kT, -Nf * kD),
              (0.0, -KT, -KT, -KF)),
    }
    out: dict[str, np.ndarray] = {}
    for axis, names in (("y", ("omega0T", "omega0R3")), ("z", ("omega0R", "omega0T3"))):
        M, L, Gp = parts[axis]
        # The hook rows' coupling L has determinant -S^2 (k_T (k_T + k_F) + k_D^2) (times N^2
        # on z): without it no static tilt balances the hook and there is no crossing.
        det_L = L[0] * L[3] - L[1] * L[2]
        _nonzero(f, "k_T (k_T + k_F) + k_D^2", det_L,
                 "the exact critical rates invert the hook-row coupling")
        with np.errstate(over="ignore", invalid="ignore"):
            # K = kappa G'^-1 M L^-1 = kappa adj(G') M adj(L) / (det G' det L); det G' = -K_T^2.
            P = _mul2(_mul2(_adj2(Gp), M), _adj2(L))
            scale = np.asarray(kappa) / ((Gp[0] * Gp[3] - Gp[1] * Gp[2]) * det_L)
            first, second = eig2_entries(*(scale * p for p in P))
        out[names[0]], out[names[1]] = first, second
    return {name: out[name] for name in RATE_NAMES}


Pair = tuple[Any, Any, Any, Any]


def _adj2(m: Pair) -> Pair:
    """Adjugate of the 2x2 matrix ``(a, b, c, d)`` (row major), entrywise on arrays."""
    a, b, c, d = m
    return d, -b, -c, a


def _mul2(m: Pair, n: Pair) -> Pair:
    """Product of two 2x2 matrices given row major, entrywise on arrays."""
    a, b, c, d = m
    e, f, g, h = n
    return a * e + b * g, a * f + b * h, c * e + d * g, c * f + d * h


def _nonzero(f: Mapping[str, np.ndarray], name: str, value: Any, why: str) -> None:
    require_nonzero(name, value, why, **{k: f[k] for k in ("k_T", "K_T", "k_D", "k_F")})


@shared_parameters("N", "flagellum", "kappa", "body")
def onset_rates(
    N: Any, flagellum: Flagellum, kappa: Any, body: BodyDrag | None = None
) -> dict[str, np.ndarray]:
    r"""Rotation rate at which each axis block of the first-principles model first loses
    stability, and whether it does so through a complex pair.

    As :math:`\omega_0` grows from 0 in the pushing direction (sign of :math:`-K_T`) a
    reduced block :math:`J(\omega_0) = J_0 + \omega_0 J_1` (affine, since only the
    right-hand side of the 4x4 system depends on :math:`\omega_0`) loses stability at a
    zero of :math:`\det J` (a real eigenvalue through zero; the ``exact`` rates of
    :func:`critical_rates`) or at the zero of :math:`\operatorname{tr}J` while
    :math:`\det J > 0` (a complex pair through the imaginary axis: an oscillatory onset),
    whichever comes first (:func:`nflag.polygon.affine.affine_onset`).  The in-plane
    block is the y block, the normal block the z block of
    :func:`~nflag.polygon.symmetry.reduced_matrices` (couplings kept).

    Parameters
    ----------

    Returns
    -------
    dict of str to numpy.ndarray
        ``in_plane`` and ``normal``: the signed onset rates :math:`\omega_0`
        (nondimensional; ``inf`` if the block never goes unstable, 0 if it is unstable
        without a drive); boolean ``in_plane_oscillatory`` and ``normal_oscillatory``:
        whether that onset is through a complex pair.
    """
    f = as_arrays(flagellum)
    kappa = np.asarray(require_positive("kappa", kappa), dtype=float)
    _nonzero(f, "K_T", f["K_T"], "without propulsion nothing pushes: no onset direction")
    direction = -np.sign(f["K_T"])
    # Blocks at kappa = 1, onsets scaled (nflag.polygon.affine.scale_onset).
    J0 = reduced_matrices(N, f, 1.0, 0.0, body)
    at_one = reduced_matrices(N, f, 1.0, 1.0, body)
    out: dict[str, np.ndarray] = {}
    for key, axis in (("in_plane", "y"), ("normal", "z")):
        found = affine_onset(J0[axis], at_one[axis] - J0[axis], direction)
        out[key] = scale_onset(kappa, found.drive, f"the {key} onset")
        out[key + "_oscillatory"] = np.broadcast_to(found.oscillatory, out[key].shape)
    return out


def most_unstable(rates: Mapping[str, Any]) -> np.ndarray:
    """Name of the critical rate of smallest magnitude in the pushing direction.

    Only real, nonzero rates count (a complex rate is no real crossing: see
    :func:`onset_rates`); rates of either sign are accepted as long as they share one
    sign (the pushing direction is the sign of :math:`-K_T`).

    Parameters
    ----------
    rates : mapping of str to array_like
        The four rates keyed by :data:`RATE_NAMES`, as returned by
        :func:`critical_rates` (real or complex, broadcastable; not NaN).

    Returns
    -------
    numpy.ndarray of str
        Entrywise, the key of the rate of smallest real magnitude, or ``""`` where no
        rate is real.

    Raises
    ------
    ParameterError
        If ``rates`` is not a mapping with all four keys or holds NaN.
    """
    if not isinstance(rates, Mapping) or set(RATE_NAMES) - set(rates):
        missing = sorted(set(RATE_NAMES) - set(rates)) if isinstance(rates, Mapping) else RATE_NAMES
        raise ParameterError(f"rates must be a mapping with the keys {RATE_NAMES} (as returned by "
                             f"critical_rates); missing {list(missing)}")
    names = np.array([*RATE_NAMES, ""])
    values = [np.asarray(rates[n], dtype=complex) for n in RATE_NAMES]
    for n, v in zip(RATE_NAMES, values, strict=True):
        if not np.all(np.isfinite(v) | np.isinf(v.real)):
            raise ParameterError(f"rates[{n!r}] must not be NaN, got {rates[n]!r}")
    stack = np.stack(np.broadcast_arrays(*values))
    real = np.abs(stack.imag) <= 1e-12 * np.maximum(np.abs(stack.real), 1e-300)
    magnitude = np.where(real & (stack.real != 0), np.abs(stack.real), np.inf)
    first = np.argmin(magnitude, axis=0)
    none = np.all(np.isinf(magnitude), axis=0)
    return names[np.where(none, len(RATE_NAMES), first)]
