"""Motors that prescribe a torque (Appendix B), in closed form and in O(N).

With a torque drive each flagellum's spin :math:`\\tilde\\omega_t^{(i)}` is an unknown
and the full three-component torque balance eq:T01 is imposed.  Two motor models
(Appendix B): (i) ``"axis"``, :math:`M_{motor} = M_0 e^{(i)}` along the flagellum, and
(ii) ``"normal"``, :math:`M_{motor} = M_0 n^{(i)}` along the body normal.  At the
equilibrium the spin is :math:`\\omega_0 = -M_0/K_F = M_0/|K_F|` (eq:T09).

**Linearisation, derived from the first-principles balance** (and checked against
:func:`nflag.model.linear.jacobian` of the torque-driven :class:`nflag.model.cell.Cell` to
round-off in the tests):

* *Spin.*  The axial torque balance (:math:`\\mathsf{Q}_0` part of eq:T04) at first order
  is :math:`K_F\\,\\delta\\tilde\\omega_t^{(i)} + K_T\\,e^{(i)}\\!\\cdot U + K_F\\,e^{(i)}\\!\\cdot\\Omega = 0`:
  the body motion along the flagellum axis changes its spin (the first term of eq:T07
  carries :math:`K_T`, not :math:`K_F` as printed).  The spin change adds the force
  :math:`K_T\\,\\delta\\tilde\\omega_t e^{(i)}` and the torque :math:`K_F\\,\\delta\\tilde\\omega_t e^{(i)}`
  to the body balance (the lever arm :math:`x^{(i)}\\parallel e^{(i)}` adds nothing) and no
  bending torque.  Summed with :math:`\\sum_i e^{(i)}e^{(i)T} = \\mathrm{diag}(S_c, S_s, 0)`
  (eq:79a), the rigid-body entries of block :math:`j` become

  .. math:: C_{Dj} \\to C_{Dj} - S_j\\frac{K_T^2}{K_F},\\quad
            C_{Cj} \\to C_{Cj} - S_jK_T,\\quad C_{Rj} \\to C_{Rj} - S_jK_F,

  with :math:`S_x = S_c`, :math:`S_y = S_s`, :math:`S_z = 0`: a flagellum free to spin
  has the axial drag :math:`K_C - K_T^2/K_F` (the Schur complement), loses its
  :math:`K_T` coupling (so :math:`C_{C1} = k_D S_s`) and no longer resists body rotation
  about its axis.  For ``N = 2`` only the undriven :math:`x` block changes (the
  terms of eq:T07 vanish, as Appendix B says).
* *Motor, model (ii).*  In the flagellum frame the motor torque has the bending part
  :math:`\\mathsf{P}_0\\tilde M_{motor} \\simeq M_0(\\theta_i e_y - \\phi_i e_x)` (Appendix B),
  so by eq:T05 the hook rows read :math:`k_F\\dot\\theta_i + \\ldots = \\kappa\\theta_i + M_0\\phi_i`
  and :math:`k_F\\dot\\phi_i + \\ldots = \\kappa\\phi_i - M_0\\theta_i`.  Model (i) has no bending part.
* *Hook modes.*  The :math:`2N-6` combinations that exert no force or torque obey
  :math:`k_F\\dot q = \\kappa q` (model (i): :math:`\\kappa/k_F`, Theorem 4.1) or
  :math:`k_F(\\dot\\theta, \\dot\\phi) = (\\kappa\\theta + M_0\\phi, \\kappa\\phi - M_0\\theta)`
  (model (ii): the complex pairs :math:`(\\kappa \\pm iM_0)/k_F`).

The reduced matrices are affine in :math:`M_0` (:math:`\\omega_0` and the motor terms are
both proportional to it), :math:`J_j(M_0) = J_j^{(0)} + M_0 J_j^{(1)}`, so each block's
stability boundary is found in closed form (:func:`onset_torques`): a real eigenvalue
crosses zero at a root of the quadratic :math:`\\det J_j(M_0)`, a complex pair at the root
of the linear :math:`\\operatorname{tr}J_j(M_0)` where :math:`\\det J_j > 0`.

**Appendix B's N = 2, k_D = 0 matrix (eq:T11b)** in :math:`(\\theta_+, \\phi_+)`, signed
(:func:`appendix_b_matrix`), with :math:`C'_D = C_D + 2k_C`, :math:`C'_R = C_R + 2k_C + 4k_T + 2k_F`,
:math:`\\Delta_D = C'_Dk_F - 2k_T^2`, :math:`\\Delta_R = C'_Rk_F - 2(k_T+k_F)^2`:

.. math:: A_T = \\frac{2\\omega_0K_Tk_T + \\kappa C'_D}{\\Delta_D},\\;
          A_R = \\frac{2\\omega_0K_T(k_T+k_F) + \\kappa C'_R}{\\Delta_R},\\;
          A_{RT} = \\frac{2\\omega_0K_F(k_T+k_F) + M_0C'_R}{\\Delta_R}
                 = \\frac{M_0(C_R + 2k_C + 2k_T)}{\\Delta_R},\\;
          A_{TR} = -\\frac{M_0C'_D}{\\Delta_D}.

**eq:T14 as a theorem.**  If :math:`K_Tk_T > 0`, :math:`K_T(k_T+k_F) > 0` (both
rotation-given thresholds eq:81e1, eq:81e2 positive), :math:`\\Delta_D, \\Delta_R > 0` and
:math:`C_R + 2k_C + 2k_T < 0` (true whenever :math:`k_T < 0`), then
:math:`A_T = \\alpha_T(\\omega_0 - \\omega_{0T})`, :math:`A_R = \\alpha_R(\\omega_0 - \\omega_{0R})` with
:math:`\\alpha_T, \\alpha_R > 0` and :math:`A_{RT}A_{TR} = -pM_0^2` with :math:`p \\ge 0`.  Below
:math:`\\min(\\omega_{0T}, \\omega_{0R})` the trace is negative and
:math:`\\det = A_RA_T + pM_0^2 > 0`: stable (and so are all pullers); above the max the
trace is positive.  The trace vanishes at :math:`\\omega_h` between the two, and
:math:`\\det` can only change sign where :math:`A_RA_T < 0`, i.e. between them too.
Hence :math:`\\min \\le \\omega_0^* \\le \\max`.  The onset is *oscillatory* (at
:math:`\\omega_h`) when :math:`\\det` stays positive up to :math:`\\omega_h`; this needs
:math:`pM_h^2 > A_T(\\omega_h)^2` (:math:`\\det > 0` at :math:`\\omega_h`), and otherwise a real
eigenvalue crosses zero first, at a root of :math:`\\det`.  With :math:`k_D \\ne 0`
the pairs couple and the argument does not apply (:func:`t14`).

Units: cell radius :math:`R = 1`, viscosity :math:`\\mu = 1`.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any, Literal

import numpy as np

from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model.cell import Cell
from nflag.polygon.affine import affine_onset, scale_onset
from nflag.polygon.closed_form import critical_rates
from nflag.polygon.symmetry import (
    AXES,
    as_arrays,
    block_systems,
    drag_sums,
    flagella_count,
    polygon_sums,
)
from nflag.validation import (
    ParameterError,
    require_broadcast,
    require_finite_result,
    require_flagellum,
    require_integer,
    require_positive,
    require_real,
    require_real_scalar,
)

__all__ = [
    "MODELS",
    "SAMPLE_BOX",
    "appendix_b_matrix",
    "appendix_b_onset",
    "appendix_b_systems",
    "critical_torque",
    "model_i_critical_rates",
    "onset_torques",
    "sample_helices",
    "t14",
    "torque_blocks",
    "torque_reduced_matrices",
    "torque_spectrum",
]

#: The two motor models of Appendix B: (i) along the flagellum, (ii) along the normal.
MODELS = ("axis", "normal")

Model = Literal["axis", "normal"]
Flagellum = FlagellumConstants | Mapping[str, Any]


def _check_model(model: str) -> None:
    if model not in MODELS:
        raise ParameterError(f"torque model must be 'axis' or 'normal', got {model!r}")


def _constants(flagellum: Flagellum) -> dict[str, np.ndarray]:
    f = as_arrays(flagellum)
    if np.any(f["K_F"] == 0):
        raise ParameterError("a torque drive needs K_F < 0 (the spin rate is M0 / |K_F|, eq:T09)")
    return f


def torque_blocks(
    N: Any,
    flagellum: Flagellum,
    kappa: Any,
    M0: Any,
    body: BodyDrag | None = None,
    *,
    model: Model = "axis",
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The three :math:`4\\times4` systems of the torque-driven polygon (module docstring).

    Same unknowns and angles as :func:`nflag.polygon.symmetry.block_systems` (which they equal
    at :math:`\\omega_0 = M_0/|K_F|` up to the spin and motor terms).  Broadcasts over
    array arguments.
    """
    _check_model(model)
    f = _constants(flagellum)
    M0 = require_real("M0", M0)
    require_broadcast(M0=M0, **f)
    with np.errstate(over="ignore"):
        omega0 = -M0 / f["K_F"]  # eq:T09
    if not np.all(np.isfinite(omega0)):
        raise ParameterError(f"the spin rate omega0 = M0/|K_F| overflows for M0 = {M0!r}")
    blocks = block_systems(N, f, kappa, omega0, body)
    Ss, Sc = polygon_sums(flagella_count(N))
    weights = {"x": Sc, "y": Ss, "z": 0.0 * Sc}
    out = {}
    for axis, (A, G) in blocks.items():
        S = weights[axis]
        A = A.copy()
        G = G.copy()
        # Spin free to adjust: eliminate delta omega_t = -e.(K_T U + K_F Omega)/K_F.
        A[..., 0, 0] = A[..., 0, 0] - S * f["K_T"] ** 2 / f["K_F"]
        A[..., 0, 1] = A[..., 0, 1] - S * f["K_T"]
        A[..., 1, 0] = A[..., 1, 0] - S * f["K_T"]
        A[..., 1, 1] = A[..., 1, 1] - S * f["K_F"]
        if model == "normal":
            # Hook rows: + M0 phi in the theta row, - M0 theta in the phi row (eq:T05).
            G[..., 2, 1] = G[..., 2, 1] + M0
            G[..., 3, 0] = G[..., 3, 0] - M0
        out[axis] = (A, G)
    return out


def torque_reduced_matrices(
    N: Any,
    flagellum: Flagellum,
    kappa: Any,
    M0: Any,
    body: BodyDrag | None = None,
    *,
    model: Model = "axis",
) -> dict[str, np.ndarray]:
    """:math:`d(\\tilde\\theta_j, \\tilde\\phi_j)/dt = J_j(\\tilde\\theta_j, \\tilde\\phi_j)`, shape ``(..., 2, 2)``."""
    blocks = torque_blocks(N, flagellum, kappa, M0, body, model=model)
    with np.errstate(over="ignore", invalid="ignore"):
        out = {axis: np.linalg.solve(A, G)[..., 2:, :] for axis, (A, G) in blocks.items()}
    return require_finite_result("the reduced matrices", out, kappa=kappa, M0=M0)


def torque_spectrum(
    N: int,
    flagellum: FlagellumConstants,
    kappa: float,
    M0: float,
    body: BodyDrag | None = None,
    *,
    model: Model = "axis",
) -> np.ndarray:
    """All :math:`2N` eigenvalues of the torque-driven polygon in O(N), by decreasing real part.

    Four (``N = 2``) or six come from the blocks; the other :math:`2N-6` are
    :math:`\\kappa/k_F` (model (i)) or the pairs :math:`(\\kappa \\pm iM_0)/k_F` (model (ii)).
    """
    N = require_integer("N", N, 2)
    flagellum = require_flagellum(flagellum)
    kappa = require_positive("kappa", require_real_scalar("kappa", kappa))
    M0 = require_real_scalar("M0", M0)
    J = torque_reduced_matrices(N, flagellum, kappa, M0, body, model=model)
    values = [np.linalg.eigvals(J[a].astype(complex)) for a in (("y", "z") if N == 2 else AXES)]
    out = list(np.concatenate(values))
    k_F = float(as_arrays(flagellum)["k_F"])
    if model == "axis":
        out += [complex(kappa / k_F)] * max(0, 2 * N - 6)
    else:
        pair = complex(kappa, M0) / k_F
        out += [pair, pair.conjugate()] * max(0, N - 3)
    arr = require_finite_result("the spectrum", np.array(out), kappa=kappa, M0=M0)
    arr = arr[np.lexsort((-arr.imag, -arr.real))]
    return arr.real if np.all(arr.imag == 0) else arr


def onset_torques(
    N: Any,
    flagellum: Flagellum,
    kappa: Any,
    body: BodyDrag | None = None,
    *,
    model: Model = "axis",
    direction: Literal["push", "pull"] = "push",
) -> dict[str, np.ndarray]:
    """The motor torque at which each block first loses stability, vectorised.

    ``direction="push"`` scans :math:`M_0` with the sign that pushes
    (:math:`\\omega_0K_T < 0`, i.e. :math:`\\operatorname{sign}M_0 = -\\operatorname{sign}K_T`),
    ``"pull"`` the other sign.  Returns signed torques ``in_plane`` (the :math:`y` block;
    the :math:`x` block is equivalent for :math:`N \\ge 3` and absent for ``N = 2``) and
    ``normal`` (``inf`` with the sign of the direction if the block never goes
    unstable), booleans ``in_plane_oscillatory`` and ``normal_oscillatory``, and the
    overall ``onset``, ``oscillatory`` and ``block`` (``"in_plane"`` or ``"normal"``).
    The hook modes never go unstable (real part :math:`\\kappa/k_F`).
    """
    if direction not in ("push", "pull"):
        raise ParameterError(f"direction must be 'push' or 'pull', got {direction!r}")
    f = _constants(flagellum)
    require_positive("kappa", kappa)
    sign = -np.sign(f["K_T"]) * (1.0 if direction == "push" else -1.0)
    if np.any(sign == 0):
        raise ParameterError("K_T must be nonzero: without propulsion nothing pushes or pulls")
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
    out["oscillatory"] = np.where(first_in_plane, out["in_plane_oscillatory"], out["normal_oscillatory"])
    out["block"] = np.where(first_in_plane, "in_plane", "normal")
    return out


def critical_torque(
    N: int,
    flagellum: FlagellumConstants,
    kappa: float,
    body: BodyDrag | None = None,
    *,
    model: Model = "axis",
    M_max: float,
    n_scan: int = 64,
    direction: Literal["push", "pull"] = "push",
    growth: Callable[[float], complex] | None = None,
) -> tuple[float, complex]:
    """Onset torque by root finding on the largest real part of the dense spectrum.

    The independent check of :func:`onset_torques`: the spectrum comes from
    :func:`nflag.model.linear.jacobian` of the torque-driven :class:`~nflag.model.cell.Cell` (the
    nonlinear balance, spin rates included).  Scans :math:`|M_0|` on ``n_scan`` points
    of :math:`(0, M_{max}]` and refines the first sign change with Brent's method.
    Returns ``(M0*, eigenvalue)`` (signed torque and the critical eigenvalue, whose
    imaginary part tells a real crossing from an oscillatory one), or
    ``(inf, nan)`` if the scan finds no instability.  ``growth`` overrides the
    eigenvalue of largest real part as a function of the signed torque (for tests).
    """
    # Imported here: scipy.optimize costs about a second to import, and only this
    # independent check needs it.
    from scipy.optimize import brentq

    from nflag.model.linear import jacobian

    N = require_integer("N", N, 2)
    flagellum = require_flagellum(flagellum)
    require_positive("kappa", require_real_scalar("kappa", kappa))
    _check_model(model)
    if direction not in ("push", "pull"):
        raise ParameterError(f"direction must be 'push' or 'pull', got {direction!r}")
    M_max = require_positive("M_max", require_real_scalar("M_max", M_max))
    n_scan = require_integer("n_scan", n_scan, 1)
    sign = -np.sign(flagellum.K_T) * (1.0 if direction == "push" else -1.0)

    def top(M: float) -> complex:
        if growth is not None:
            return growth(M)
        cell = Cell.polygon(N, flagellum, kappa, M0=M, torque_model=model, body=body)
        ev = np.linalg.eigvals(jacobian(cell))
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


def _ledger_printed():
    """The printed forms (:mod:`nflag.paper.ledger.printed`), the source of the numeric
    forms of Appendix B below; imported on first use (the ledger costs about a second)."""
    from nflag.paper.ledger import printed

    return printed


def _primes(f: Mapping[str, np.ndarray], body: BodyDrag | None) -> dict[str, np.ndarray]:
    d = drag_sums(2, f, body)
    CDp = d["C_D3"]  # C_D + 2 k_C (the z and y entries coincide for N = 2)
    CRp = d["C_R3"]  # C_R + 2(k_C + 2k_T + k_F)
    # Delta_D = C'_D k_F - 2k_T^2 (the determinant of eq:81d01), Delta_R = C'_R k_F - 2(k_T+k_F)^2.
    det = _ledger_printed().numeric("eq81d2_determinants", corrected=True)(
        Cp_D=CDp, Cp_R=CRp, **f)
    return {"CDp": CDp, "CRp": CRp, "Delta_D": det[..., 0, 0], "Delta_R": det[..., 1, 0]}


def appendix_b_systems(
    flagellum: Flagellum,
    kappa: Any,
    M0: Any,
    body: BodyDrag | None = None,
    *,
    printed: bool = False,
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The four 2x2 systems eq:T10a1-eq:T10b2 (N = 2, model (ii), k_D = 0).

    Each entry is ``(matrix, rhs)`` with ``rhs`` the 2x2 map from the angle pair to the
    right-hand side: ``"T10a1"`` :math:`(U_z, \\dot\\phi_+)` and ``"T10a2"``
    :math:`(\\Omega_z, \\dot\\theta_+)` from :math:`(\\theta_+, \\phi_+)`; ``"T10b1"``
    :math:`(U_y, \\dot\\theta_-)` and ``"T10b2"`` :math:`(\\Omega_y, \\dot\\phi_-)` from
    :math:`(\\theta_-, \\phi_-)`.  ``printed=True`` types them as printed; the default
    is the form the balance gives (module docstring): the motor terms with the opposite
    sign, and in eq:T10a2 the torque row :math:`-\\omega_0K_T\\theta_+ - \\omega_0K_F\\phi_+`
    of eq:81d04 (printed with :math:`\\theta_+, \\phi_+` exchanged).
    """
    f = _constants(flagellum)
    p = _primes(f, body)
    kappa = np.asarray(require_positive("kappa", kappa), dtype=float)
    M0 = require_real("M0", M0)
    require_broadcast(kappa=kappa, M0=M0, **f)
    w = M0 / np.abs(f["K_F"])  # eq:T09
    shape = np.broadcast(kappa, M0, *f.values()).shape
    values = dict(f, Cp_D=p["CDp"], Cp_R=p["CRp"], kappa=kappa, M_0=M0, omega_0=w)
    # The printed forms (printed=True), or as the balance gives them: the motor terms with
    # the opposite sign and, in eq:T10a2, the propulsion of eq:81d04.  The right-hand
    # sides act on (theta, phi) of the pair: the printed blocks list (phi, theta) for
    # eq:T10a1 and eq:T10b2.
    forms = {
        "T10a1": ("eqT10a1", {"sign": 1 if printed else -1}, (1, 0)),
        "T10a2": ("eqT10a2", {"printed": printed}, (0, 1)),
        "T10b1": ("eqT10b1", {"sign": -1 if printed else 1}, (0, 1)),
        "T10b2": ("eqT10b2", {"sign": 1 if printed else -1}, (1, 0)),
    }
    numeric = _ledger_printed().numeric
    return {key: numeric(form, order=order, **opts)(shape, **values)
            for key, (form, opts, order) in forms.items()}


def appendix_b_matrix(
    flagellum: Flagellum,
    kappa: Any,
    M0: Any,
    body: BodyDrag | None = None,
    *,
    printed: bool = False,
) -> dict[str, np.ndarray]:
    """The entries of eq:T11b, :math:`d(\\theta_+, \\phi_+)/dt = [[A_R, A_{RT}], [A_{TR}, A_T]]`.

    ``printed=False``: the signed forms of the module docstring (what the balance
    gives).  ``printed=True``: eq:T12a-eq:T13b as printed, with absolute values,
    :math:`A_{RT} = \\Delta_R^{-1}(2\\omega_0|K_T(k_T+k_F)| + M_0|C'_D|)` and
    :math:`A_{TR} = -\\Delta_D^{-1}M_0|C'_D|` (and the correct
    :math:`\\Delta_D = C'_Dk_F - 2k_T^2`).  Also returns ``matrix`` (..., 2, 2).
    """
    f = _constants(flagellum)
    p = _primes(f, body)
    kappa = np.asarray(require_positive("kappa", kappa), dtype=float)
    M0 = require_real("M0", M0)
    require_broadcast(kappa=kappa, M0=M0, **f)
    with np.errstate(over="ignore", invalid="ignore"):
        out = _appendix_b_matrix(f, p, kappa, M0, printed)
    return require_finite_result("the entries of eq:T11b", out, kappa=kappa, M0=M0)


def _appendix_b_matrix(f, p, kappa, M0, printed):
    values = dict(f, Cp_D=p["CDp"], Cp_R=p["CRp"], Delta_D=p["Delta_D"], Delta_R=p["Delta_R"],
                  kappa=kappa, M_0=M0, omega_0=M0 / np.abs(f["K_F"]))
    out = _ledger_printed().numeric("eqT11b_entries", printed=printed)(**values)
    A_T, A_R, A_RT, A_TR = out["A_T"], out["A_R"], out["A_RT"], out["A_TR"]
    shape = np.broadcast(A_T, A_R, A_RT, A_TR).shape
    matrix = np.stack([np.stack([np.broadcast_to(A_R, shape), np.broadcast_to(A_RT, shape)], -1),
                       np.stack([np.broadcast_to(A_TR, shape), np.broadcast_to(A_T, shape)], -1)], -2)
    return {"A_R": A_R, "A_RT": A_RT, "A_TR": A_TR, "A_T": A_T, "matrix": matrix}


def model_i_critical_rates(
    N: Any, flagellum: Flagellum, kappa: Any, body: BodyDrag | None = None
) -> dict[str, np.ndarray]:
    """Closed-form critical spin rates of motor model (i) for :math:`k_D = 0`, any N.

    The paper's eq:153a, eq:153b with the torque-drive drag sums of the module
    docstring: in plane :math:`C_{D1} \\to C_{D1} - S K_T^2/K_F` and
    :math:`C_{R1} \\to C_{R1} - S K_F`, :math:`S = N/2`; since the spin elimination also
    cancels the :math:`K_T` coupling :math:`C_{C1}`, these are *exact* for model (i),
    unlike eq:153a for the rotation drive.  The normal rates are unchanged.  For
    ``N = 2`` they are eq:81e1, eq:81e2 (model (i) coincides with the rotation drive).
    Multiply by :math:`|K_F|` for the critical torques (eq:T09).
    """
    f = dict(_constants(flagellum))
    if np.any(f["k_D"] != 0):
        raise ParameterError("model_i_critical_rates is the k_D = 0 closed form")
    rates = critical_rates(N, f, kappa, body, model="paper")
    Nf = flagella_count(N)
    Ss, Sc = polygon_sums(Nf)
    d = drag_sums(N, f, body)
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


def t14(flagellum: Flagellum, kappa: Any = 1.0, body: BodyDrag | None = None) -> dict[str, np.ndarray]:
    """eq:T14 for motor model (ii), N = 2, vectorised over the constants.

    Returns the onset ``omega_star`` :math:`= |M_0^*|/|K_F|` (pushing direction, from
    :func:`onset_torques`, so with the flagellum's own :math:`k_D`) and whether it is
    ``oscillatory``; the paper's bounds ``lower``, ``upper``
    :math:`= \\min, \\max\\{\\omega_{0T}, \\omega_{0R}\\}` of eq:81e1, eq:81e2 (which ignore
    :math:`k_D`) and ``holds``; the same with the first-principles rotation-given
    rates of the same constants (``lower_exact``, ``upper_exact``, ``holds_exact``;
    :func:`nflag.polygon.closed_form.critical_rates` with ``model="exact"``); ``theorem``:
    whether the hypotheses of the module docstring hold (then ``holds`` is
    guaranteed); and ``pullers_stable``.  Rates are magnitudes (the pushing sign).
    """
    f = _constants(flagellum)
    on = onset_torques(2, f, kappa, body, model="normal")
    pull = onset_torques(2, f, kappa, body, model="normal", direction="pull")
    w_star = np.abs(on["onset"]) / np.abs(f["K_F"])
    paper = critical_rates(2, f, kappa, body, model="paper")
    exact = critical_rates(2, f, kappa, body, model="exact")
    lo, hi = (np.minimum(np.abs(paper["omega0T"]), np.abs(paper["omega0R"])),
              np.maximum(np.abs(paper["omega0T"]), np.abs(paper["omega0R"])))
    eT, eR = np.abs(np.real(exact["omega0T"])), np.abs(np.real(exact["omega0R"]))
    lo_e, hi_e = np.minimum(eT, eR), np.maximum(eT, eR)
    tol = 1e-10
    p = _primes(f, body)
    CR = np.broadcast_to(np.asarray((body or BodyDrag()).C_R, dtype=float), (3,))[2]
    theorem = ((f["k_D"] == 0) & (f["K_T"] * f["k_T"] > 0) & (f["K_T"] * (f["k_T"] + f["k_F"]) > 0)
               & (p["Delta_D"] > 0) & (p["Delta_R"] > 0) & (CR + 2 * f["k_C"] + 2 * f["k_T"] < 0))
    return {
        "omega_star": w_star,
        "oscillatory": on["oscillatory"],
        "lower": lo, "upper": hi,
        "holds": (w_star >= lo * (1 - tol)) & (w_star <= hi * (1 + tol)),
        "lower_exact": lo_e, "upper_exact": hi_e,
        "holds_exact": (w_star >= lo_e * (1 - tol)) & (w_star <= hi_e * (1 + tol)),
        "theorem": theorem,
        "pullers_stable": ~np.isfinite(pull["onset"]),
    }


def appendix_b_onset(
    flagellum: Flagellum, kappa: Any, body: BodyDrag | None = None, *, printed: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    """Onset torque of the 2x2 matrix eq:T11b (pushing direction) and whether it is oscillatory.

    With ``printed=False`` this is the (theta+, phi+) block of the first-principles
    problem (k_D = 0); ``printed=True`` uses eq:T12a-eq:T13b as printed, to measure what
    the printed entries change.  The matrix is affine in :math:`M_0` (module docstring).
    """
    f = _constants(flagellum)
    kappa = np.asarray(require_positive("kappa", kappa), dtype=float)
    sign = -np.sign(f["K_T"])
    if np.any(sign == 0):
        raise ParameterError("K_T must be nonzero: without propulsion nothing pushes")
    # At kappa = 1, scaled (nflag.polygon.affine.scale_onset).
    J0 = appendix_b_matrix(f, 1.0, 0.0, body, printed=printed)["matrix"]
    J1 = appendix_b_matrix(f, 1.0, 1.0, body, printed=printed)["matrix"] - J0
    found = affine_onset(J0, J1, sign)
    drive = scale_onset(kappa, found.drive, "the onset torque of eq:T11b")
    return drive, np.broadcast_to(found.oscillatory, drive.shape)


#: The box of :func:`sample_helices`: log-uniform arc length L, pitch, helix radius and
#: drag prefactor c (:math:`C_n = -4\\pi c`), uniform :math:`\\gamma = C_t/C_n`.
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
    """RFT constants of ``n`` left-handed helices spread over :data:`SAMPLE_BOX`.

    Points ``skip .. skip + n - 1`` of the Halton sequence, mapped onto the box, then
    :func:`nflag.model.rft.flagellum_constants` of each helix (chirality included:
    :math:`k_D = -K_T/2`).  Deterministic.  Returns ``(constants, geometry)``: the
    seven constants and the five parameters of the box, as arrays of length ``n``.
    """
    from nflag.model.rft import DragCoefficients, flagellum_constants, helix

    n = require_integer("n", n, 1)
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
