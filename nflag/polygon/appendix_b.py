r"""Appendix B as printed, for N = 2 with motor model (ii): its 2x2 systems eq:T10a1-eq:T10b2,
the matrix eq:T11b with its entries eq:T12a-eq:T13b, and the bracket eq:T14 of the onset.

The linearisation these are compared with is derived in :mod:`nflag.polygon.torque`;
here are the paper's reduced forms, numerically generated from the printed SymPy forms
(:mod:`nflag.paper.ledger.printed`) with ``printed=True``, and in the signed form the
balance gives with ``printed=False``.

**Appendix B's N = 2, k_D = 0 matrix (eq:T11b)** in :math:`(\theta_+, \phi_+)`, signed
(:func:`appendix_b_matrix`), with :math:`C'_D = C_D + 2k_C`, :math:`C'_R = C_R + 2k_C + 4k_T +
2k_F`,
:math:`\Delta_D = C'_Dk_F - 2k_T^2`, :math:`\Delta_R = C'_Rk_F - 2(k_T+k_F)^2`:

.. math:: A_T = \frac{2\omega_0K_Tk_T + \kappa C'_D}{\Delta_D},\;
          A_R = \frac{2\omega_0K_T(k_T+k_F) + \kappa C'_R}{\Delta_R},\;
          A_{RT} = \frac{2\omega_0K_F(k_T+k_F) + M_0C'_R}{\Delta_R}
                 = \frac{M_0(C_R + 2k_C + 2k_T)}{\Delta_R},\;
          A_{TR} = -\frac{M_0C'_D}{\Delta_D}.

**eq:T14 as a theorem.**  If :math:`K_Tk_T > 0`, :math:`K_T(k_T+k_F) > 0` (both
rotation-given thresholds eq:81e1, eq:81e2 positive), :math:`\Delta_D, \Delta_R > 0` and
:math:`C_R + 2k_C + 2k_T < 0` (true whenever :math:`k_T < 0`), then
:math:`A_T = \alpha_T(\omega_0 - \omega_{0T})`, :math:`A_R = \alpha_R(\omega_0 - \omega_{0R})` with
:math:`\alpha_T, \alpha_R > 0` and :math:`A_{RT}A_{TR} = -pM_0^2` with :math:`p \ge 0`.  Below
:math:`\min(\omega_{0T}, \omega_{0R})` the trace is negative and
:math:`\det = A_RA_T + pM_0^2 > 0`: stable (and so are all pullers); above the max the
trace is positive.  The trace vanishes at :math:`\omega_h` between the two, and
:math:`\det` can only change sign where :math:`A_RA_T < 0`, i.e. between them too.
Hence :math:`\min \le \omega_0^* \le \max`.  The onset is *oscillatory* (at
:math:`\omega_h`) when :math:`\det` stays positive up to :math:`\omega_h`; this needs
:math:`pM_h^2 > A_T(\omega_h)^2` (:math:`\det > 0` at :math:`\omega_h`), and otherwise a real
eigenvalue crosses zero first, at a root of :math:`\det`.  With :math:`k_D \ne 0`
the pairs couple and the argument does not apply (:func:`torque_onset_bracket`).

Units: cell radius :math:`R = 1`, viscosity :math:`\mu = 1`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from nflag._docs import shared_parameters
from nflag.constants import BodyDrag
from nflag.polygon.affine import affine_onset, scale_onset
from nflag.polygon.closed_form import critical_rates
from nflag.polygon.symmetry import drag_sums
from nflag.polygon.torque import Flagellum, onset_torques, torque_flagellum
from nflag.validation import (
    ParameterError,
    require_body,
    require_broadcast,
    require_finite_result,
    require_positive,
    require_real,
)

__all__ = [
    "appendix_b_matrix",
    "appendix_b_onset",
    "appendix_b_systems",
    "torque_onset_bracket",
]


def _ledger_printed():
    """The printed forms (:mod:`nflag.paper.ledger.printed`), the source of the numeric
    forms of Appendix B below; imported on first use (the ledger costs about a second)."""
    from nflag.paper.ledger import printed

    return printed


def _primed_drags(f: Mapping[str, np.ndarray], body: BodyDrag | None) -> dict[str, np.ndarray]:
    r"""Appendix B's primed drags :math:`C_D', C_R'` of the two-flagella cell and the
    determinants :math:`\Delta_D, \Delta_R` of its blocks (from the z entries: see the
    ``body`` entry)."""
    d = drag_sums(2, f, body)
    CDp = d["C_D3"]  # C_D + 2 k_C (the z and y entries coincide for N = 2)
    CRp = d["C_R3"]  # C_R + 2(k_C + 2k_T + k_F)
    # Delta_D = C'_D k_F - 2k_T^2 (the determinant of eq:81d01), Delta_R = C'_R k_F - 2(k_T+k_F)^2.
    det = _ledger_printed().numeric("eq81d2_determinants", corrected=True)(
        Cp_D=CDp, Cp_R=CRp, **f)
    return {"CDp": CDp, "CRp": CRp, "Delta_D": det[..., 0, 0], "Delta_R": det[..., 1, 0]}


@shared_parameters("flagellum:appendix-b", "kappa", "M0")
def appendix_b_systems(
    flagellum: Flagellum,
    kappa: Any,
    M0: Any,
    body: BodyDrag | None = None,
    *,
    printed: bool = False,
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    r"""The four 2x2 systems eq:T10a1-eq:T10b2 (N = 2, model (ii), k_D = 0).

    Each entry is ``(matrix, rhs)`` with ``rhs`` the 2x2 map from the angle pair to the
    right-hand side: ``"T10a1"`` :math:`(U_z, \dot\phi_+)` and ``"T10a2"``
    :math:`(\Omega_z, \dot\theta_+)` from :math:`(\theta_+, \phi_+)`; ``"T10b1"``
    :math:`(U_y, \dot\theta_-)` and ``"T10b2"`` :math:`(\Omega_y, \dot\phi_-)` from
    :math:`(\theta_-, \phi_-)`.  ``printed=True`` types them as printed; the default
    is the form the balance gives (module docstring): the motor terms with the opposite
    sign, and in eq:T10a2 the torque row :math:`-\omega_0K_T\theta_+ - \omega_0K_F\phi_+`
    of eq:81d04 (printed with :math:`\theta_+, \phi_+` exchanged).

    Parameters
    ----------
    %(flagellum:appendix-b)s
    %(kappa)s
    %(M0)s
    body : BodyDrag or None, optional
        Body drag; ``None`` is the Stokes sphere of unit radius, :math:`C_D = -6\pi`,
        :math:`C_R = -8\pi`.  All four systems take :math:`C'_D = C_D + 2k_C` and
        :math:`C'_R = C_R + 2k_C + 4k_T + 2k_F` from the body's z entries.
    printed : bool, optional
        ``True``: eq:T10a1-eq:T10b2 as printed; ``False`` (default): as the balance
        gives them.

    Returns
    -------
    dict of str to tuple of (numpy.ndarray, numpy.ndarray)
        For each of ``"T10a1"``, ``"T10a2"``, ``"T10b1"``, ``"T10b2"`` the pair
        ``(matrix, rhs)``, both of shape ``(..., 2, 2)`` (``...`` the broadcast shape of
        ``kappa``, ``M0`` and the constants): ``matrix`` times the unknowns listed above
        equals ``rhs`` times the angles :math:`(\theta_\pm, \phi_\pm)`, in that order.

    Raises
    ------
    ParameterError
        If :math:`K_F = 0`, ``kappa`` is not positive, ``M0`` not real, or the arguments
        do not broadcast.
    """
    f = torque_flagellum(flagellum)
    p = _primed_drags(f, body)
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


@shared_parameters("flagellum:appendix-b", "kappa", "M0", "body")
def appendix_b_matrix(
    flagellum: Flagellum,
    kappa: Any,
    M0: Any,
    body: BodyDrag | None = None,
    *,
    printed: bool = False,
) -> dict[str, np.ndarray]:
    r"""The entries of eq:T11b, :math:`d(\theta_+, \phi_+)/dt = [[A_R, A_{RT}], [A_{TR}, A_T]]`.

    ``printed=False``: the signed forms of the module docstring (what the balance
    gives).  ``printed=True``: eq:T12a-eq:T13b as printed, with absolute values,
    :math:`A_{RT} = \Delta_R^{-1}(2\omega_0|K_T(k_T+k_F)| + M_0|C'_D|)` and
    :math:`A_{TR} = -\Delta_D^{-1}M_0|C'_D|` (and the correct
    :math:`\Delta_D = C'_Dk_F - 2k_T^2`).  Also returns ``matrix`` (..., 2, 2).

    Parameters
    ----------
    %(flagellum:appendix-b)s
    %(kappa)s
    %(M0)s
    %(body)s
    printed : bool, optional
        ``True``: the entries as printed; ``False`` (default): the signed forms.

    Returns
    -------
    dict of str to numpy.ndarray
        ``A_R``, ``A_RT``, ``A_TR``, ``A_T``: the entries (rates, nondimensional: the
        inverse time unit of :math:`\kappa`), each broadcast over the arguments it
        depends on (``A_RT`` and ``A_TR`` do not depend on ``kappa``); ``matrix``:
        :math:`[[A_R, A_{RT}], [A_{TR}, A_T]]`, shape ``(..., 2, 2)`` with ``...`` the
        broadcast shape of all the arguments.

    Raises
    ------
    ParameterError
        If :math:`K_F = 0`, ``kappa`` is not positive, ``M0`` not real, the arguments
        do not broadcast, or an entry is not finite.
    """
    f = torque_flagellum(flagellum)
    p = _primed_drags(f, body)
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
    R, RT, TR, T = np.broadcast_arrays(A_R, A_RT, A_TR, A_T)
    matrix = np.stack([np.stack([R, RT], -1), np.stack([TR, T], -1)], -2)
    return {"A_R": A_R, "A_RT": A_RT, "A_TR": A_TR, "A_T": A_T, "matrix": matrix}


@shared_parameters("body")
def torque_onset_bracket(
    flagellum: Flagellum, kappa: Any = 1.0, body: BodyDrag | None = None
) -> dict[str, np.ndarray]:
    r"""eq:T14 for motor model (ii), N = 2, vectorised over the constants.

    Returns the onset ``omega_star`` :math:`= |M_0^*|/|K_F|` (pushing direction, from
    :func:`onset_torques`, so with the flagellum's own :math:`k_D`) and whether it is
    ``oscillatory``; the paper's bounds ``lower``, ``upper``
    :math:`= \min, \max\{\omega_{0T}, \omega_{0R}\}` of eq:81e1, eq:81e2 (which ignore
    :math:`k_D`) and ``holds``; the same with the first-principles rotation-given
    rates of the same constants (``lower_exact``, ``upper_exact``, ``holds_exact``;
    :func:`nflag.polygon.closed_form.critical_rates` with ``model="exact"``); ``theorem``:
    whether the hypotheses of the module docstring hold (then ``holds`` is
    guaranteed); and ``pullers_stable``.  Rates are magnitudes (the pushing sign).

    Parameters
    ----------
    flagellum : FlagellumConstants or mapping of str to array_like
        The seven constants of one flagellum (nondimensional, :math:`R = \mu = 1`); a
        mapping of arrays broadcasts over a grid.  :math:`K_F < 0` and :math:`K_T \ne 0`
        are required, and the rates of eq:81e1, eq:81e2 need :math:`k_T \ne 0`,
        :math:`k_T + k_F \ne 0` (:func:`~nflag.polygon.closed_form.critical_rates`).
    kappa : float or array_like, optional
        Hook stiffness :math:`\kappa > 0` (nondimensional; default 1).
    %(body)s

    Returns
    -------
    dict of str to numpy.ndarray
        Broadcast over ``kappa`` and the constants (``theorem``, which does not involve
        :math:`\kappa`, over the constants only):

        - ``omega_star``: the onset spin rate :math:`|M_0^*|/|K_F|` (nondimensional;
          ``inf`` if the pushing cell never goes unstable);
        - ``oscillatory`` (bool): the onset is a complex pair crossing the imaginary
          axis;
        - ``lower``, ``upper``: :math:`\min` and :math:`\max` of
          :math:`|\omega_{0T}|, |\omega_{0R}|` of eq:81e1, eq:81e2;
        - ``holds`` (bool): ``lower <= omega_star <= upper`` (to a relative 1e-10);
        - ``lower_exact``, ``upper_exact``, ``holds_exact``: the same with
          :math:`|\operatorname{Re}\,\omega_{0T}|, |\operatorname{Re}\,\omega_{0R}|` of
          the first-principles rates;
        - ``theorem`` (bool): :math:`k_D = 0` and the hypotheses of the module
          docstring hold;
        - ``pullers_stable`` (bool): the pulling direction has no onset at all.

    Raises
    ------
    ParameterError
        If a constant or ``kappa`` is out of range, :math:`K_F = 0` or :math:`K_T = 0`,
        a divisor of the rates vanishes, or a result is not finite.
    """
    f = torque_flagellum(flagellum)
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
    p = _primed_drags(f, body)
    CR = require_body(body).per_axis()[1][2]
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


@shared_parameters("kappa", "body")
def appendix_b_onset(
    flagellum: Flagellum, kappa: Any, body: BodyDrag | None = None, *, printed: bool = False
) -> tuple[np.ndarray, np.ndarray]:
    r"""Onset torque of the 2x2 matrix eq:T11b (pushing direction) and whether it is oscillatory.

    With ``printed=False`` this is the (theta+, phi+) block of the first-principles
    problem (k_D = 0); ``printed=True`` uses eq:T12a-eq:T13b as printed, to measure what
    the printed entries change.  The matrix is affine in :math:`M_0` (module docstring).

    Parameters
    ----------
    flagellum : FlagellumConstants or mapping of str to array_like
        The constants of one flagellum (nondimensional, :math:`R = \mu = 1`; a mapping
        of arrays broadcasts over a grid); :math:`K_F < 0` and :math:`K_T \ne 0` are
        required.  Its :math:`k_D` is not used (eq:T11b is the :math:`k_D = 0` matrix).
    %(kappa)s
    %(body)s
    printed : bool, optional
        ``True``: the entries eq:T12a-eq:T13b as printed; ``False`` (default): the
        signed forms (:func:`appendix_b_matrix`).

    Returns
    -------
    drive : numpy.ndarray
        The signed onset torque :math:`M_0^*` (nondimensional, in the units of
        :math:`\kappa`; the pushing sign :math:`-\operatorname{sign}K_T`), broadcast
        over ``kappa`` and the constants; ``inf`` of that sign if the matrix never loses
        stability, 0 if it is unstable without a torque.
    oscillatory : numpy.ndarray of bool
        Of the shape of ``drive``: True where the onset is a complex pair crossing the
        imaginary axis.

    Raises
    ------
    ParameterError
        If :math:`K_F = 0` or :math:`K_T = 0`, ``kappa`` is not positive, or a result
        is not finite.
    """
    f = torque_flagellum(flagellum)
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
