r"""Motors that prescribe a torque (Appendix B), in closed form and in O(N).

With a torque drive each flagellum's spin :math:`\tilde\omega_t^{(i)}` is an unknown
and the full three-component torque balance eq:T01 is imposed.  Two motor models
(Appendix B): (i) ``"axis"``, :math:`M_{motor} = M_0 e^{(i)}` along the flagellum, and
(ii) ``"normal"``, :math:`M_{motor} = M_0 n^{(i)}` along the body normal.  At the
equilibrium the spin is :math:`\omega_0 = -M_0/K_F = M_0/|K_F|` (eq:T09).

**Linearisation, derived from the first-principles balance** (and checked against
:func:`nflag.model.linear.jacobian` of the torque-driven :class:`nflag.model.cell.Cell` to
round-off in the tests):

* *Spin.*  The axial torque balance (:math:`\mathsf{Q}_0` part of eq:T04) at first order
  is :math:`K_F\,\delta\tilde\omega_t^{(i)} + K_T\,e^{(i)}\!\cdot U +
  K_F\,e^{(i)}\!\cdot\Omega = 0`: the body motion along the flagellum axis changes its spin (the
  first term of eq:T07 carries :math:`K_T`, not :math:`K_F` as printed).  The spin change adds the
  force
  :math:`K_T\,\delta\tilde\omega_t e^{(i)}` and the torque :math:`K_F\,\delta\tilde\omega_t
  e^{(i)}` to the body balance (the lever arm :math:`x^{(i)}\parallel e^{(i)}` adds nothing) and no
  bending torque.  Summed with :math:`\sum_i e^{(i)}e^{(i)T} = \mathrm{diag}(S_c, S_s, 0)`
  (eq:79a), the rigid-body entries of block :math:`j` become

  .. math:: C_{Dj} \to C_{Dj} - S_j\frac{K_T^2}{K_F},\quad
            C_{Cj} \to C_{Cj} - S_jK_T,\quad C_{Rj} \to C_{Rj} - S_jK_F,

  with :math:`S_x = S_c`, :math:`S_y = S_s`, :math:`S_z = 0`: a flagellum free to spin
  has the axial drag :math:`K_C - K_T^2/K_F` (the Schur complement), loses its
  :math:`K_T` coupling (so :math:`C_{C1} = k_D S_s`) and no longer resists body rotation
  about its axis.  For ``N = 2`` only the undriven :math:`x` block changes (the
  terms of eq:T07 vanish, as Appendix B says).
* *Motor, model (ii).*  In the flagellum frame the motor torque has the bending part
  :math:`\mathsf{P}_0\tilde M_{motor} \simeq M_0(\theta_i e_y - \phi_i e_x)` (Appendix B),
  so by eq:T05 the hook rows read :math:`k_F\dot\theta_i + \ldots = \kappa\theta_i +
  M_0\phi_i` and :math:`k_F\dot\phi_i + \ldots = \kappa\phi_i - M_0\theta_i`.  Model (i) has
  no bending part.
* *Hook modes.*  The :math:`2N-6` combinations that exert no force or torque obey
  :math:`k_F\dot q = \kappa q` (model (i): :math:`\kappa/k_F`, Theorem 4.1) or
  :math:`k_F(\dot\theta, \dot\phi) = (\kappa\theta + M_0\phi, \kappa\phi - M_0\theta)`
  (model (ii): the complex pairs :math:`(\kappa \pm iM_0)/k_F`).

The reduced matrices are affine in :math:`M_0` (:math:`\omega_0` and the motor terms are
both proportional to it), :math:`J_j(M_0) = J_j^{(0)} + M_0 J_j^{(1)}`, so each block's
stability boundary is found in closed form (:func:`onset_torques`): a real eigenvalue
crosses zero at a root of the quadratic :math:`\det J_j(M_0)`, a complex pair at the root
of the linear :math:`\operatorname{tr}J_j(M_0)` where :math:`\det J_j > 0`.

Units: cell radius :math:`R = 1`, viscosity :math:`\mu = 1`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any, Literal

import numpy as np

from nflag._derived import computed_from
from nflag._docs import shared_parameters
from nflag.constants import (
    TORQUE_MODELS,
    BodyDrag,
    FlagellumConstants,
    TorqueModel,
    require_torque_model,
)
from nflag.polygon import symmetry
from nflag.polygon.affine import affine_onset, scale_onset
from nflag.polygon.closed_form import critical_rates
from nflag.polygon.symmetry import AXES
from nflag.polygon_cell import PolygonCell
from nflag.validation import (
    ParameterError,
    require_broadcast,
    require_finite_result,
    require_integer,
    require_polygon_cell,
    require_positive,
    require_positive_scalar,
    require_real,
)

__all__ = [
    "MODELS",
    "critical_torque",
    "model_i_critical_rates",
    "onset_torques",
    "torque_blocks",
    "torque_flagellum",
    "torque_reduced_matrices",
    "torque_spectrum",
]

Model = TorqueModel
#: The two motor models of Appendix B (:data:`nflag.constants.TORQUE_MODELS`).
MODELS = TORQUE_MODELS
Flagellum = FlagellumConstants | Mapping[str, Any]


def _torque_sign(direction: str, K_T: Any) -> Any:
    r"""The sign of the motor torque :math:`M_0` for ``direction``: pushing flagella have
    :math:`M_0K_T < 0` (the spin :math:`\omega_0` has the sign of :math:`M_0`, eq:T09).
    Without propulsion (:math:`K_T = 0`) neither sense exists, so that is refused."""
    if direction not in ("push", "pull"):
        raise ParameterError(f"direction must be 'push' or 'pull', got {direction!r}")
    if np.any(np.asarray(K_T) == 0):
        raise ParameterError("K_T must be nonzero: without propulsion nothing pushes or pulls")
    return -np.sign(K_T) * (1.0 if direction == "push" else -1.0)


def torque_flagellum(flagellum: Flagellum) -> dict[str, np.ndarray]:
    """The constants of ``flagellum`` as arrays, refusing :math:`K_F = 0` (a torque drive
    sets the spin :math:`M_0/|K_F|`, eq:T09)."""
    f = symmetry.as_arrays(flagellum)
    if np.any(f["K_F"] == 0):
        raise ParameterError("a torque drive needs K_F < 0 (the spin rate is M0 / |K_F|, eq:T09)")
    return f


@shared_parameters("N", "flagellum", "kappa", "M0", "body")
def torque_blocks(
    N: Any,
    flagellum: Flagellum,
    kappa: Any,
    M0: Any,
    body: BodyDrag | None = None,
    *,
    model: Model = "axis",
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    r"""The three :math:`4\times4` systems of the torque-driven polygon (module docstring).

    Same unknowns and angles as :func:`nflag.polygon.symmetry.block_systems` (which they equal
    at :math:`\omega_0 = M_0/|K_F|` up to the spin and motor terms).

    Parameters
    ----------
    %(N)s
    %(flagellum)s
    %(kappa)s
    %(M0)s
    %(body)s
    model : {"axis", "normal"}, optional
        The motor of Appendix B: (i) ``"axis"``, the torque along the flagellum
        (default), or (ii) ``"normal"``, along the body normal.

    Returns
    -------
    dict of str to tuple of (numpy.ndarray, numpy.ndarray)
        For each axis ``"x"``, ``"y"``, ``"z"`` the pair ``(A, G)`` of shapes
        ``(..., 4, 4)`` and ``(..., 4, 2)``, ``...`` the broadcast shape of the arguments.

    Raises
    ------
    ParameterError
        If ``model`` is not a motor of Appendix B, :math:`K_F = 0`, ``M0`` is not real,
        the spin :math:`M_0/|K_F|` overflows, ``kappa`` is not positive, an argument is
        out of range, the arguments do not broadcast, or a result is not finite.
    """
    require_torque_model(model)
    f = torque_flagellum(flagellum)
    M0 = require_real("M0", M0)
    require_broadcast(M0=M0, **f)
    with np.errstate(over="ignore"):
        omega0 = -M0 / f["K_F"]  # eq:T09
    if not np.all(np.isfinite(omega0)):
        raise ParameterError(f"the spin rate omega0 = M0/|K_F| overflows for M0 = {M0!r}")
    # Spin free to adjust: eliminate delta omega_t = -e.(K_T U + K_F Omega)/K_F, which
    # cancels the axial coupling and shifts the diagonal.
    blocks = symmetry.block_systems(N, f, kappa, omega0, body, axial=False)
    weights = symmetry.axial_weights(N)
    out = {}
    for axis, (A, G) in blocks.items():
        S = weights[axis]
        A, G = A.copy(), G.copy()
        A[..., 0, 0] = A[..., 0, 0] - S * f["K_T"] ** 2 / f["K_F"]
        A[..., 1, 1] = A[..., 1, 1] - S * f["K_F"]
        if model == "normal":
            # Hook rows: + M0 phi in the theta row, - M0 theta in the phi row (eq:T05).
            G[..., 2, 1] = G[..., 2, 1] + M0
            G[..., 3, 0] = G[..., 3, 0] - M0
        out[axis] = (A, G)
    return out


@computed_from(torque_blocks)
def torque_reduced_matrices(blocks: Any, inputs: Mapping[str, Any]) -> dict[str, np.ndarray]:
    r""":math:`d(\tilde\theta_j, \tilde\phi_j)/dt = J_j(\tilde\theta_j, \tilde\phi_j)`.

    Returns
    -------
    dict of str to numpy.ndarray
        For each axis the matrix :math:`J_j`, shape ``(..., 2, 2)``.
    """
    return symmetry.reduce_blocks(blocks, kappa=inputs["kappa"], M0=inputs["M0"])


@computed_from(torque_reduced_matrices)
@shared_parameters("N:scalar", "flagellum:scalar", "kappa:scalar")
def torque_spectrum(J: Mapping[str, np.ndarray], inputs: Mapping[str, Any]) -> np.ndarray:
    r"""All :math:`2N` eigenvalues of the torque-driven polygon in O(N), by decreasing real part.

    Four (``N = 2``) or six come from the blocks; the other :math:`2N-6` are
    :math:`\kappa/k_F` (model (i)) or the pairs :math:`(\kappa \pm iM_0)/k_F` (model (ii)).
    One cell: every argument a scalar.

    Parameters
    ----------
    M0 : float
        Signed motor torque :math:`M_0`.

    Returns
    -------
    numpy.ndarray
        The :math:`2N` eigenvalues, real if all are, by decreasing real part.

    Raises
    ------
    ParameterError
        As :func:`torque_blocks`, and if an argument is not one scalar (one cell).
    """
    model = inputs["model"]
    p = PolygonCell(inputs["N"], inputs["flagellum"], inputs["kappa"], M0=inputs["M0"],
                    body=inputs["body"], torque_model=model)
    N, flagellum, kappa, M0 = p.N, p.flagellum, p.kappa, p.M0
    values = [np.linalg.eigvals(J[a].astype(complex)) for a in (("y", "z") if N == 2 else AXES)]
    out = list(np.concatenate(values))
    k_F = float(symmetry.as_arrays(flagellum)["k_F"])
    if model == "axis":
        out += [complex(kappa / k_F)] * max(0, 2 * N - 6)
    else:
        pair = complex(kappa, M0) / k_F
        out += [pair, pair.conjugate()] * max(0, N - 3)
    arr = require_finite_result("the spectrum", np.array(out), kappa=kappa, M0=M0)
    arr = arr[np.lexsort((-arr.imag, -arr.real))]
    return arr.real if np.all(arr.imag == 0) else arr


@shared_parameters("N", "kappa", "body")
def onset_torques(
    N: Any,
    flagellum: Flagellum,
    kappa: Any,
    body: BodyDrag | None = None,
    *,
    model: Model = "axis",
    direction: Literal["push", "pull"] = "push",
) -> dict[str, np.ndarray]:
    r"""The motor torque at which each block first loses stability, vectorised.

    ``direction="push"`` scans :math:`M_0` with the sign that pushes
    (:math:`\omega_0K_T < 0`, i.e. :math:`\operatorname{sign}M_0 = -\operatorname{sign}K_T`),
    ``"pull"`` the other sign.  Returns signed torques ``in_plane`` (the :math:`y` block;
    the :math:`x` block is equivalent for :math:`N \ge 3` and absent for ``N = 2``) and
    ``normal`` (``inf`` with the sign of the direction if the block never goes
    unstable), booleans ``in_plane_oscillatory`` and ``normal_oscillatory``, and the
    overall ``onset``, ``oscillatory`` and ``block`` (``"in_plane"`` or ``"normal"``).
    The hook modes never go unstable (real part :math:`\kappa/k_F`).

    Parameters
    ----------
    %(N)s
    flagellum : FlagellumConstants or mapping of str to array_like
        The seven constants :math:`k_C, K_C, k_T, K_T, k_D, k_F, K_F` of one flagellum
        (nondimensional, :math:`R = \mu = 1`); a mapping of arrays broadcasts over a
        grid, and a missing ``k_D`` means zero chirality.  :math:`K_F < 0` (the spin
        :math:`\omega_0 = M_0/|K_F|`, eq:T09) and :math:`K_T \ne 0` are required.
    %(kappa)s
    %(body)s
    model : {"axis", "normal"}, optional
        The motor of Appendix B: (i) ``"axis"``, the torque along the flagellum
        (default), or (ii) ``"normal"``, along the body normal.
    direction : {"push", "pull"}, optional
        The sign of :math:`M_0` scanned (default ``"push"``).

    Returns
    -------
    dict of str to numpy.ndarray
        Broadcast over ``N``, ``kappa`` and the constants: ``in_plane``, ``normal`` and
        ``onset`` (the first of the two), signed motor torques :math:`M_0`
        (nondimensional, in the units of :math:`\kappa`; :math:`\pm\infty` if never
        unstable, 0 if unstable without a torque); booleans ``in_plane_oscillatory``,
        ``normal_oscillatory`` and ``oscillatory`` (the onset is a complex pair crossing
        the imaginary axis); ``block``, an array of str naming the block of ``onset``
        (``"in_plane"`` on a tie).  Divide by :math:`|K_F|` for the spin rate
        :math:`\omega_0` (eq:T09).

    Raises
    ------
    ParameterError
        If ``model`` or ``direction`` is unknown, :math:`K_F = 0` or :math:`K_T = 0`, an
        argument is out of range, or a result is not finite.
    """
    f = torque_flagellum(flagellum)
    require_positive("kappa", kappa)
    sign = _torque_sign(direction, f["K_T"])
    # J(kappa, M0) = kappa J(1, M0/kappa) (the balance is forced by kappa theta and M0):
    # blocks at kappa = 1, onsets scaled, so extreme kappa cannot under- or overflow.
    kappa_arr = np.asarray(kappa, dtype=float)
    J0 = torque_reduced_matrices(N, f, 1.0, 0.0, body, model=model)
    Jm = torque_reduced_matrices(N, f, 1.0, 1.0, body, model=model)
    out: dict[str, np.ndarray] = {}
    for key, axis in (("in_plane", "y"), ("normal", "z")):
        found = affine_onset(J0[axis], Jm[axis] - J0[axis], sign)
        out[key] = scale_onset(kappa_arr, found.drive, f"the {key} onset torque")
        out[key + "_oscillatory"] = np.broadcast_to(found.oscillatory, out[key].shape)
    first_in_plane = np.abs(out["in_plane"]) <= np.abs(out["normal"])
    out["onset"] = np.where(first_in_plane, out["in_plane"], out["normal"])
    out["oscillatory"] = np.where(first_in_plane, out["in_plane_oscillatory"],
                                  out["normal_oscillatory"])
    out["block"] = np.where(first_in_plane, "in_plane", "normal")
    return out


def critical_torque(
    polygon: PolygonCell,
    *,
    M_max: float,
    n_scan: int = 64,
    direction: Literal["push", "pull"] = "push",
    growth: Callable[[float], complex] | None = None,
) -> tuple[float, complex]:
    r"""Onset torque by root finding on the largest real part of the dense spectrum.

    The independent check of :func:`onset_torques`: the spectrum comes from
    :func:`nflag.model.linear.jacobian` of the torque-driven
    :class:`~nflag.model.cell.Cell` (the nonlinear balance, spin rates included).
    Scans :math:`|M_0|` on ``n_scan`` points of :math:`(0, M_{max}]` and refines the
    first sign change with Brent's method (:func:`scipy.optimize.brentq`).

    Parameters
    ----------
    polygon : PolygonCell
        The cell; its drive, if any, is ignored, and its ``torque_model`` is the
        direction of the motor torque (models (i) and (ii) of Appendix B).
    M_max : float
        Largest :math:`|M_0|` scanned, :math:`> 0` (nondimensional).
    n_scan : int, optional
        Number of scan points, :math:`\ge 1` (default 64).
    direction : {"push", "pull"}, optional
        The sense of the torque: pushing flagella have :math:`M_0 K_T < 0` (default
        ``"push"``).
    growth : callable or None, optional
        Replaces the eigenvalue of largest real part as a function of the signed
        torque (for tests).

    Returns
    -------
    M0 : float
        The signed onset torque, or ``inf`` if the scan finds no instability.
    eigenvalue : complex
        The critical eigenvalue (its imaginary part tells a real crossing from an
        oscillatory one); ``nan`` with ``M0 = inf``.

    Raises
    ------
    ParameterError
        If ``polygon`` is not a :class:`PolygonCell`, its flagellum has
        :math:`K_F = 0` (no spin rate for a torque, eq:T09) or :math:`K_T = 0` (nothing
        pushes or pulls), ``direction`` is unknown, a parameter is out of range, or the
        cell is unstable without a torque.
    """
    # Imported here: scipy.optimize costs about a second to import, and only this
    # independent check needs it.
    from scipy.optimize import brentq

    from nflag.model.linear import jacobian

    polygon = require_polygon_cell(polygon)
    sign = _torque_sign(direction, polygon.flagellum.K_T)
    M_max = require_positive_scalar("M_max", M_max)
    n_scan = require_integer("n_scan", n_scan, 1)

    def top(M: float) -> complex:
        if growth is not None:
            return growth(M)
        ev = np.linalg.eigvals(jacobian(polygon.with_drive(M0=M).cell()))
        return complex(ev[np.argmax(ev.real)])

    grid = np.linspace(M_max / n_scan, M_max, n_scan)
    values = [top(sign * m).real for m in grid]
    above = [i for i, v in enumerate(values) if v > 0]
    if not above:
        return float("inf"), complex("nan")
    i = above[0]
    lo = grid[i - 1] if i > 0 else 0.0
    if i == 0 and top(0.0).real > 0:
        raise ParameterError("the cell is unstable without a motor torque")
    m_star = brentq(lambda m: top(sign * m).real, lo, grid[i], xtol=1e-14 * M_max, rtol=1e-13)
    return float(sign * m_star), top(sign * m_star)


@shared_parameters("N", "kappa", "body")
def model_i_critical_rates(
    N: Any, flagellum: Flagellum, kappa: Any, body: BodyDrag | None = None
) -> dict[str, np.ndarray]:
    r"""Closed-form critical spin rates of motor model (i) for :math:`k_D = 0`, any N.

    The paper's eq:153a, eq:153b with the torque-drive drag sums of the module
    docstring: in plane, on the y block as in :func:`~nflag.polygon.closed_form.critical_rates`,
    :math:`C_{D2} \to C_{D2} - S_s K_T^2/K_F` and :math:`C_{R2} \to C_{R2} - S_s K_F`
    (:math:`S_s = N/2` for :math:`N \ge 3`, 0 for ``N = 2``); since the spin elimination
    also cancels the :math:`K_T` coupling :math:`C_{C2}`, these are *exact* for model (i),
    unlike eq:153a for the rotation drive.  The normal rates are unchanged.  For
    ``N = 2`` they are eq:81e1, eq:81e2 (model (i) coincides with the rotation drive).
    Multiply by :math:`|K_F|` for the critical torques (eq:T09).

    Parameters
    ----------
    %(N)s
    flagellum : FlagellumConstants or mapping of str to array_like
        The constants of one flagellum (nondimensional, :math:`R = \mu = 1`; a mapping
        of arrays broadcasts over a grid), with :math:`k_D = 0` (or missing) and
        :math:`K_F < 0`; :math:`K_T`, :math:`k_T` and :math:`k_T + k_F` must be nonzero.
    %(kappa)s
    %(body)s

    Returns
    -------
    dict of str to numpy.ndarray
        Keys ``omega0T``, ``omega0T3``, ``omega0R``, ``omega0R3`` (as
        :func:`~nflag.polygon.closed_form.critical_rates`): the signed critical spin
        rates :math:`\omega_0` of each branch (nondimensional, the time unit of
        :math:`\kappa`), broadcast over the arguments.  ``omega0T`` and ``omega0R3``
        carry the torque-drive in-plane sums; ``omega0T3`` and ``omega0R`` are those of
        the rotation drive.

    Raises
    ------
    ParameterError
        If :math:`k_D \ne 0`, :math:`K_F = 0`, one of :math:`K_T`, :math:`k_T`,
        :math:`k_T + k_F` vanishes, another argument is out of range, or a
        rotation-drive rate is not finite.
    """
    f = dict(torque_flagellum(flagellum))
    if np.any(f["k_D"] != 0):
        raise ParameterError("model_i_critical_rates is the k_D = 0 closed form")
    rates = critical_rates(N, f, kappa, body, model="paper")
    Nf = symmetry.flagella_count(N)
    Ss, Sc = symmetry.polygon_sums(Nf)
    d = symmetry.drag_sums(N, f, body)
    kT, kf, KT, KF = f["k_T"], f["k_T"] + f["k_F"], f["K_T"], f["K_F"]
    kappa = np.asarray(kappa, dtype=float)
    # In-plane on the y axis (as closed_form): S = S_s there.
    CD2 = d["C_D2"] - Ss * KT**2 / KF
    CR2 = d["C_R2"] - Ss * KF
    return {
        "omega0T": -kappa * CD2 / (Sc * KT * kT),
        "omega0T3": rates["omega0T3"],
        "omega0R": rates["omega0R"],
        "omega0R3": -kappa * CR2 / (Sc * KT * kf),
    }
