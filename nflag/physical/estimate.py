r"""The Discussion's dimensional estimate: critical frequencies of a real cell, what they
assume, how sensitive they are, and the time scales they imply.

The Discussion (search "Using typical parameter values for") turns the critical rates of
eq. (74) (label eq:153a) and eq. (75) (label eq:153b) into frequencies :math:`\nu_0 = \omega_0/2\pi`
for *E. coli* (:math:`R = 1\,\mu m`, :math:`L = 10\,\mu m`, :math:`N = 4`, :math:`\mu = 10^{-3}`
Pa s, :math:`\kappa = 5\times10^{-21}` N m, :math:`|K_T| = 7.0\times10^{-16}` N s,
:math:`c' = 0.13`) and prints 0.36, 0.29, 1.33 and 1.34 Hz.  The parameter sets are the
presets of :mod:`nflag.physical.presets`; this module adds

* :func:`ladder`: the steps from the printed numbers to a model with every constant from
  resistive-force theory, each step removing one assumption;
* :func:`drag_sensitivity`: the frequencies for three choices of RFT coefficients;
* :func:`fastest_mode` and :func:`counter_rotation`: the growth rates of the four
  rigid-body branches at the motor's rate (the largest is the most unstable mode's)
  and the body's counter-rotation, for the time-scale argument of Section 2B;
* :func:`ordering`: the drag ratio and the ordering eq. (76) (label eq:153c) for any body, e.g. the
  prolate spheroid of :mod:`nflag.physical.spheroid`.

Nondimensional units are those of :mod:`nflag.physical.units` with a time unit of 1 s, so rates
are rad/s and :math:`\nu = \omega/2\pi` is in Hz.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, Literal

import numpy as np

from nflag._docs import shared_parameters
from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model.rft import (
    DragCoefficients,
    effective_normal_coefficient,
    flagellum_constants,
    helix,
)
from nflag.physical import presets
from nflag.physical.units import Scales, to_nondimensional
from nflag.polygon.closed_form import RATE_NAMES, critical_rates, growth_rates
from nflag.polygon.symmetry import BRANCHES, drag_sums, eig2, reduced_matrices
from nflag.validation import ParameterError, require_body

__all__ = [
    "CELL_ROTATION_HZ",
    "DRAG_SETS",
    "KAPPA_RANGE",
    "MOTOR_HZ",
    "Ordering",
    "Step",
    "counter_rotation",
    "drag_sensitivity",
    "fastest_mode",
    "filament_drag",
    "frequencies",
    "growth_crossover",
    "helix_geometry",
    "ladder",
    "ordering",
    "preset_constants",
]

Model = Literal["paper", "exact"]

#: The hook stiffness range quoted in the Discussion (N m), "estimated ... using
#: measured values of the hook bending stiffness and length" (Son et al. 2013;
#: Riley et al. 2018); the estimate itself uses 5e-21 N m.
KAPPA_RANGE: tuple[float, float] = (2.9e-21, 8.7e-21)
#: The flagellar rotation rate the Discussion and Section 2B compare with (Hz).
MOTOR_HZ = 100.0
#: The "typical frequency of cell rotation" of Section 2B (Hz).
CELL_ROTATION_HZ = 10.0

#: The RFT coefficient sets of :func:`filament_drag`, in the order they are tabulated.
DRAG_SETS = ("gray-hancock", "lighthill", "paper")


@shared_parameters("N:polygon", "kappa:seconds", "body:sphere")
def frequencies(
    N: int,
    flagellum: FlagellumConstants | Mapping[str, Any],
    kappa: float,
    body: BodyDrag | None = None,
    model: Model = "paper",
) -> dict[str, float]:
    r"""The four critical frequencies :math:`\nu_0 = \omega_0/2\pi` (Hz, time unit 1 s).

    The rates of :func:`nflag.polygon.closed_form.critical_rates` (eq. (74), eq. (75);
    labels eq:153a, eq:153b, for ``model="paper"``) over :math:`2\pi`.

    Parameters
    ----------
    flagellum : FlagellumConstants or mapping of str to float
        The constants of one flagellum (nondimensional, :math:`R = \mu = 1`).
    %(kappa:seconds)s
    %(body:sphere)s
    model : {"paper", "exact"}, optional
        The paper's closed forms or the first-principles model.
        Default ``"paper"``.

    Returns
    -------
    dict of str to float
        ``nu0T, nu0T3, nu0R, nu0R3``: signed critical frequencies in Hz.

    Raises
    ------
    ParameterError
        If a rate is complex or not finite (an oscillatory onset has no real crossing
        to report).
    """
    rates = critical_rates(N, flagellum, kappa, body, model=model)
    out: dict[str, float] = {}
    for name in RATE_NAMES:
        value = complex(np.asarray(rates[name]))
        if abs(value.imag) > 1e-12 * abs(value.real) or not math.isfinite(value.real):
            raise ParameterError(f"{name} has no real value ({value}) in model {model!r}")
        out["nu" + name.removeprefix("omega")] = value.real / (2.0 * math.pi)
    return out


def preset_constants(name: str, length: float | None = None) -> tuple[FlagellumConstants, float]:
    r"""Flagellum constants and :math:`\kappa` of preset ``name`` in units of ``length``.

    The flagellum constants of eq. (25) (label eq:90a1) are properties of the filament
    about its base, so a different body only changes their nondimensional values.  A
    zero :math:`K_C` is passed on as :math:`-\epsilon|k_C|` as in
    :meth:`nflag.physical.presets.Preset.nondimensional`.

    Parameters
    ----------
    name : str
        A preset of :func:`nflag.physical.presets.names`.
    length : float or None, optional
        The engine's unit of length in metres, the distance of the flagellar bases
        from the body's centre (> 0); ``None`` (default) is the preset's :math:`R`.

    Returns
    -------
    flagellum : FlagellumConstants
        The seven constants over :math:`\mu\,\ell^k` (viscosity of the preset).
    kappa : float
        :math:`\kappa/(\mu\ell^3)` with time unit 1 s.
    """
    p = presets.get(name)
    s = Scales(length=p.value("R") if length is None else length, viscosity=p.value("mu"))
    nd = {n: to_nondimensional(n, p.value(n), s) for n in presets.FLAGELLUM_SYMBOLS}
    if nd["K_C"] == 0.0:
        nd["K_C"] = -presets.K_C_REGULARISATION * abs(nd["k_C"])
    return FlagellumConstants(**nd), to_nondimensional("kappa", p.value("kappa"), s)


def helix_geometry() -> dict[str, float]:
    r"""The normal *E. coli* helix of the presets, in units of :math:`R`, and its helix angle.

    Read from the ``ecoli-rft`` preset.

    Returns
    -------
    dict of str to float
        ``L`` (arc length), ``pitch``, ``helix_radius`` and ``filament_radius``, each
        over the preset's :math:`R`, and ``helix_angle`` :math:`\Psi` in radians.
    """
    rft = presets.get("ecoli-rft")
    R = rft.value("R")
    return {
        "L": rft.value("L") / R,
        "pitch": rft.value("pitch") / R,
        "helix_radius": rft.value("helix_radius") / R,
        "filament_radius": rft.value("filament_radius") / R,
        "helix_angle": rft.value("helix_angle"),
    }


def filament_drag(name: str, geometry: Mapping[str, float] | None = None) -> DragCoefficients:
    r"""Filament RFT coefficients of one of :data:`DRAG_SETS` (nondimensional, :math:`\mu = 1`).

    ``"gray-hancock"``: Gray & Hancock (1955) with the helical pitch;
    ``"lighthill"``: Lighthill (1976), as in the ``ecoli-rft`` preset;
    ``"paper"``: the coefficients whose helix average (eq. (52), label eq:82b) is the
    paper's :math:`c' = 0.13` with :math:`\gamma = 0.7`, as in ``ecoli-complete``:
    :math:`C_n = C_n'/[1 - \tfrac12(1-\gamma)\sin^2\Psi]`, :math:`C_t = \gamma C_n`.

    Parameters
    ----------
    name : {"gray-hancock", "lighthill", "paper"}
        The coefficient set.
    geometry : mapping of str to float or None, optional
        ``pitch``, ``filament_radius`` (units of :math:`R`) and ``helix_angle`` (rad),
        as :func:`helix_geometry` returns (the default).

    Returns
    -------
    DragCoefficients
        :math:`C_n, C_t` (negative).

    Raises
    ------
    ParameterError
        If ``name`` is not in :data:`DRAG_SETS`.
    """
    g = dict(helix_geometry() if geometry is None else geometry)
    if name == "gray-hancock":
        return DragCoefficients.gray_hancock(g["pitch"], g["filament_radius"])
    if name == "lighthill":
        return DragCoefficients.lighthill(g["pitch"], g["filament_radius"], g["helix_angle"])
    if name == "paper":
        paper = presets.get("ecoli-complete")
        c_prime, gamma = paper.value("c_prime"), paper.value("gamma")
        sin2 = math.sin(g["helix_angle"]) ** 2
        Cn = -4.0 * math.pi * c_prime / (1.0 - 0.5 * (1.0 - gamma) * sin2)
        return DragCoefficients(C_n=Cn, C_t=gamma * Cn, source="paper c'=0.13, gamma=0.7 (eq:82b)")
    raise ParameterError(f"unknown drag set {name!r}; choose one of {', '.join(DRAG_SETS)}")


def _helix(
    drag: DragCoefficients, geometry: Mapping[str, float] | None = None
) -> FlagellumConstants:
    g = dict(helix_geometry() if geometry is None else geometry)
    return flagellum_constants(helix(g["L"], g["pitch"], g["helix_radius"], handedness=-1), drag)


@dataclass(frozen=True)
class Step:
    """One step of :func:`ladder`: the constants, the model, and the frequencies (Hz)."""

    key: str
    change: str
    flagellum: FlagellumConstants
    model: Model
    frequencies: dict[str, float]


def ladder() -> tuple[Step, ...]:
    r"""From the printed estimate to every constant from RFT, one assumption at a time.

    Each step changes one thing with respect to the previous one (``change``):

    0. ``paper``: preset ``ecoli-paper`` (:math:`K_C = K_F = k_D = 0`, rod formulas with
       :math:`c' = 0.13`, :math:`|K_T| = 7.0\times10^{-16}` N s), eq. (74)-(75)
       (labels eq:153a-b);
    1. ``axial-drag``: :math:`K_C = \gamma k_C` (:math:`\gamma = 0.7`);
    2. ``spin-drag``: :math:`K_F` of the helix (RFT);
    3. ``couplings``: the first-principles blocks, which keep :math:`C_{C1}, C_{C2}`
       (``model="exact"``);
    4. ``chirality``: :math:`k_D = -K_T/2` (exact in RFT); this is ``ecoli-complete``;
    5. ``helix-geometry``: :math:`k_C, K_C, k_T, k_F, K_F` from the helix itself (RFT,
       same filament drag) instead of the rod formulas, :math:`K_T` still the paper's;
    6. ``helix-propulsion``: :math:`K_T` (and so :math:`k_D`) from RFT too;
    7. ``lighthill``: Lighthill's filament coefficients; this is ``ecoli-rft``.

    All steps use the ``ecoli-paper`` preset's ``N`` and :math:`\kappa`, in units of its
    :math:`R`.

    Returns
    -------
    tuple of Step
        The eight steps in this order, each with ``key``, ``change``, the
        ``flagellum`` constants (nondimensional), the ``model`` and the
        :func:`frequencies` (Hz).
    """
    N = presets.get("ecoli-paper").N
    paper, kappa = preset_constants("ecoli-paper")
    complete, _ = preset_constants("ecoli-complete")
    rft, _ = preset_constants("ecoli-rft")
    own = _helix(filament_drag("paper"))
    specs: list[tuple[str, str, FlagellumConstants, Model]] = []
    specs.append(("paper", "the paper's estimate (K_C = K_F = k_D = 0)", paper, "paper"))
    f = paper.replace(K_C=complete.K_C)
    specs.append(("axial-drag", "axial drag K_C = gamma k_C", f, "paper"))
    f = f.replace(K_F=complete.K_F)
    specs.append(("spin-drag", "spin drag K_F of the helix", f, "paper"))
    specs.append(("couplings", "couplings C_C1, C_C2 kept (first principles)", f, "exact"))
    f = f.replace(k_D=complete.k_D)
    specs.append(("chirality", "chirality k_D = -K_T/2", f, "exact"))
    f = own.replace(K_T=paper.K_T, k_D=-0.5 * paper.K_T)
    specs.append(("helix-geometry", "k_C, K_C, k_T, k_F, K_F of the helix (RFT)", f, "exact"))
    specs.append(("helix-propulsion", "K_T of the helix (RFT)", own, "exact"))
    specs.append(("lighthill", "Lighthill's filament coefficients", rft, "exact"))
    return tuple(Step(k, c, fl, m, frequencies(N, fl, kappa, model=m)) for k, c, fl, m in specs)


def drag_sensitivity(kappa: float | None = None) -> list[dict[str, Any]]:
    r"""The frequencies for each RFT coefficient set of :data:`DRAG_SETS`.

    For each set two estimates (Hz): ``rod``: the paper's procedure (rod formulas with
    the helix-averaged :math:`c'` of that set, eq. (52) (label eq:82b),
    :math:`K_C = K_F = k_D = 0` (:math:`K_C` regularised), the paper's :math:`K_T`,
    eq. (74)-(75) (eq:153a-b)); ``helix``: all seven constants from RFT of the helix
    with that set (exact model).  Geometry, :math:`N` and units are those of the
    ``ecoli-paper`` preset.

    Parameters
    ----------
    kappa : float or None, optional
        Hook stiffness in N m; ``None`` (default) is the preset's 5e-21 N m.

    Returns
    -------
    list of dict
        One row per set, keys ``name``, ``c`` :math:`= -C_n/4\pi`, ``c_prime``
        :math:`= -C_n'/4\pi`, ``gamma``, ``K_T_SI`` (the RFT :math:`K_T` in N s), and
        ``rod`` and ``helix`` (dicts of :func:`frequencies`, Hz).
    """
    p = presets.get("ecoli-paper")
    s = p.scales
    k = to_nondimensional("kappa", p.value("kappa") if kappa is None else kappa, s)
    g = helix_geometry()
    K_T_paper = to_nondimensional("K_T", p.value("K_T"), s)
    rows = []
    for name in DRAG_SETS:
        drag = filament_drag(name, g)
        Cn_eff = effective_normal_coefficient(drag.C_n, drag.gamma, g["helix_angle"])
        L = g["L"]
        rod = {"k_C": Cn_eff * L, "K_C": -presets.K_C_REGULARISATION * abs(Cn_eff * L),
               "k_T": Cn_eff * L**2 / 2, "K_T": K_T_paper, "k_D": 0.0,
               "k_F": Cn_eff * L**3 / 3, "K_F": 0.0}
        full = _helix(drag, g)
        rows.append({
            "name": name,
            "c": drag.c,
            "c_prime": -Cn_eff / (4.0 * math.pi),
            "gamma": drag.gamma,
            "K_T_SI": full.K_T * s.unit_of("K_T"),
            "rod": frequencies(p.N, FlagellumConstants(**rod), k, model="paper"),
            "helix": frequencies(p.N, full, k, model="exact"),
        })
    return rows


#: The parameters of a growth rate at a given drive, described once (nflag._docs).
_RATE_PARAMETERS = ("N:polygon", "flagellum:scalar", "kappa:seconds", "omega0:seconds",
                    "body:sphere")


@shared_parameters(*_RATE_PARAMETERS)
def fastest_mode(
    N: int,
    flagellum: FlagellumConstants,
    kappa: float,
    omega0: Any,
    body: BodyDrag | None = None,
) -> dict[str, np.ndarray]:
    r"""Growth rates of the four rigid-body branches at ``omega0`` (first principles).

    The branches are followed by continuity from the diagonal entries
    (:func:`nflag.polygon.symmetry.eig2`) of the y and z blocks of
    :func:`nflag.polygon.symmetry.reduced_matrices`.

    Parameters
    ----------

    Returns
    -------
    dict of str to numpy.ndarray
        Keys ``A_T, A_R3, A_T3, A_R`` (the branch names of
        :data:`nflag.polygon.symmetry.BRANCHES`: the in-plane y block gives ``A_T, A_R3``,
        the z block ``A_R, A_T3``); values are real parts (1/time unit), shape of
        ``omega0``.
    """
    J = reduced_matrices(N, flagellum, kappa, np.asarray(omega0, dtype=float), body)
    out: dict[str, np.ndarray] = {}
    for axis in ("y", "z"):
        first, second = eig2(J[axis])
        names = BRANCHES[axis]
        out[names[0]], out[names[1]] = np.real(first), np.real(second)
    return out


@shared_parameters("N:polygon", "flagellum:scalar", "kappa:seconds", "body:sphere")
def growth_crossover(
    N: int, flagellum: FlagellumConstants, kappa: float, body: BodyDrag | None = None
) -> float:
    r"""Rotation rate above which the pure-rotation branch :math:`A_R` outgrows :math:`A_{T3}`.

    In the paper's closed forms both are affine in :math:`\omega_0` (eq. (72), eq. (73);
    labels eq:152c, eq:152d): :math:`A = (a\,\omega_0 - b)/\Delta`; they cross at
    :math:`\omega_\times = (b_R/\Delta_R - b_{T3}/\Delta_{T3})/(a_R/\Delta_R - a_{T3}/\Delta_{T3})`.
    The threshold (zero crossing) of :math:`A_{T3}` is lower, but :math:`A_R` grows
    faster with :math:`\omega_0`, so above :math:`\omega_\times` the rotation mode has
    the larger growth rate.  Computed from :func:`~nflag.polygon.closed_form.growth_rates`
    at :math:`\omega_0 = 0` and 1.

    Parameters
    ----------

    Returns
    -------
    float
        :math:`\omega_\times` (signed, nondimensional rate; rad/s with time unit 1 s).
    """
    g0 = growth_rates(N, flagellum, kappa, 0.0, body)
    g1 = growth_rates(N, flagellum, kappa, 1.0, body)
    slope_R, slope_T = float(g1["A_R"] - g0["A_R"]), float(g1["A_T3"] - g0["A_T3"])
    return float((float(g0["A_T3"]) - float(g0["A_R"])) / (slope_R - slope_T))


@shared_parameters("flagellum:scalar", "body:sphere")
def counter_rotation(
    N: int, flagellum: FlagellumConstants, omega0: Any, body: BodyDrag | None = None
) -> np.ndarray:
    r"""Body rotation rate of a cell whose N flagella all point straight back along its axis.

    A crude picture of the swimming state (a bundle along the body's symmetry axis
    :math:`e_z`, no interactions): torque balance about that axis,
    :math:`C_{R,z}\Omega + N K_F(\Omega - \omega_0) = 0`, gives the counter-rotation
    :math:`|\Omega| = N|K_F|\,\omega_0/(|C_{R,z}| + N|K_F|)`.  It vanishes for the
    active rod (:math:`K_F = 0`).

    Parameters
    ----------
    N : int
        Number of flagella in the bundle.
    %(flagellum:scalar)s
    omega0 : float or array_like
        Signed rotation rate :math:`\omega_0` (nondimensional: rad/s with time unit 1 s).
    %(body:sphere)s

    Returns
    -------
    numpy.ndarray
        :math:`N|K_F|\,\omega_0/(|C_{R,z}| + N|K_F|)`, shape of ``omega0``, in the unit
        of ``omega0``.
    """
    CRz = float(require_body(body).per_axis()[1][2])
    NK = N * abs(flagellum.K_F)
    return np.asarray(omega0, dtype=float) * NK / (abs(CRz) + NK)



@dataclass(frozen=True)
class Ordering:
    r"""The Discussion's conditions on the order of the critical rates (:func:`ordering`).

    Attributes
    ----------
    CD1_CD3, CD3_CD1, CR3_CR1 : float
        Ratios of the summed drags of :func:`~nflag.polygon.symmetry.drag_sums`.
    printed_condition : bool
        The printed condition :math:`C_{D1}/C_{D3} > 2`.
    translation_paper, rotation_paper, translation_exact, rotation_exact : bool
        :math:`\omega_{0T3} < \omega_{0T}` and :math:`\omega_{0R} < \omega_{0R3}` (real
        parts) in the paper's closed forms and in the first-principles model.
    """

    CD1_CD3: float
    CD3_CD1: float
    CR3_CR1: float
    printed_condition: bool
    translation_paper: bool
    rotation_paper: bool
    translation_exact: bool
    rotation_exact: bool


@shared_parameters("N:polygon", "flagellum:scalar", "kappa:seconds", "body:sphere")
def ordering(
    N: int, flagellum: FlagellumConstants, kappa: float, body: BodyDrag | None = None
) -> Ordering:
    r"""The drag ratio of the Discussion and the ordering eq. (76) (label eq:153c) for ``body``.

    Eq. (74) (eq:153a) gives :math:`\omega_{0T3} < \omega_{0T} \Leftrightarrow |C_{D3}| <
    2|C_{D1}|`, i.e. :math:`C_{D3}/C_{D1} < 2`, and eq. (75) (eq:153b) gives
    :math:`\omega_{0R} < \omega_{0R3} \Leftrightarrow |C_{R3}| < 2|C_{R1}|`.

    Parameters
    ----------

    Returns
    -------
    Ordering
        The drag ratios, the printed condition and the four orderings.
    """
    d = drag_sums(N, flagellum, body)
    paper = critical_rates(N, flagellum, kappa, body, model="paper")
    exact = critical_rates(N, flagellum, kappa, body, model="exact")
    CD1, CD3 = float(d["C_D1"]), float(d["C_D3"])
    CR1, CR3 = float(d["C_R1"]), float(d["C_R3"])

    def real(rates: Mapping[str, Any], name: str) -> float:
        return float(np.real(np.asarray(rates[name])))

    return Ordering(
        CD1_CD3=CD1 / CD3,
        CD3_CD1=CD3 / CD1,
        CR3_CR1=CR3 / CR1,
        printed_condition=CD1 / CD3 > 2.0,
        translation_paper=real(paper, "omega0T3") < real(paper, "omega0T"),
        rotation_paper=real(paper, "omega0R") < real(paper, "omega0R3"),
        translation_exact=real(exact, "omega0T3") < real(exact, "omega0T"),
        rotation_exact=real(exact, "omega0R") < real(exact, "omega0R3"),
    )
