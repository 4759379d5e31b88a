"""Findings about the Discussion's dimensional estimate for *E. coli* and its spheroid remark."""

from __future__ import annotations

import math
from typing import Any

from nflag.paper.errata import Erratum, Evidence
from nflag.physical import presets
from nflag.physical.estimate import (
    MOTOR_HZ,
    fastest_mode,
    frequencies,
    growth_crossover,
    ordering,
    preset_constants,
)
from nflag.physical.species import E_COLI
from nflag.physical.spheroid import Spheroid, body_drag
from nflag.plot.numbers import number_latex

__all__ = ["ERRATA", "ecoli_spheroid_body"]


def _kc_evidence() -> Evidence:
    paper, kappa = preset_constants("ecoli-paper")
    complete, _ = preset_constants("ecoli-complete")
    N = presets.get("ecoli-paper").N
    with_axial = paper.replace(K_C=complete.K_C)
    return (
        Evidence()
        .add("printed-nu0t", presets.PRINTED_FREQUENCIES["nu0T"],
             r"$\nu_{0T}$ as printed (Discussion)", "Hz")
        .add("nu0t-kc0", frequencies(N, paper, kappa)["nu0T"],
             r"$\nu_{0T}$ of eq:153a with $K_C = 0$ (the Discussion's cell)", "Hz")
        .add("nu0t-kc-gamma", frequencies(N, with_axial, kappa)["nu0T"],
             r"$\nu_{0T}$ with $K_C = \gamma k_C$, $\gamma = 0.7$ "
             r"(the cell with its physics complete)", "Hz")
        .add("others-unchanged", bool(all(
            frequencies(N, paper, kappa)[k] == frequencies(N, with_axial, kappa)[k]
            for k in ("nu0T3", "nu0R", "nu0R3"))),
            r"$\nu_{0T3}$, $\nu_{0R}$, $\nu_{0R3}$ unchanged by $K_C$")
    )


def ecoli_spheroid_body() -> tuple[float, Any]:
    """Length unit (equatorial radius, m) and per-axis body drag of the *E. coli* spheroid."""
    shape = Spheroid.from_rod(E_COLI.body_length.value, E_COLI.body_width.value)
    return shape.equatorial, body_drag(shape, length_unit=shape.equatorial, viscosity=1e-3)


def _spheroid_evidence() -> Evidence:
    N = presets.get("ecoli-paper").N
    f, kappa = preset_constants("ecoli-complete")
    sphere = ordering(N, f, kappa)
    unit, body = ecoli_spheroid_body()
    fs, ks = preset_constants("ecoli-complete", length=unit)
    spheroid = ordering(N, fs, ks, body)
    C_D = body.C_D
    return (
        Evidence()
        .add("sphere-cd-ratio", sphere.CD1_CD3, r"sphere: $C_{D1}/C_{D3}$")
        .add("sphere-printed-condition", sphere.printed_condition,
             r"sphere: the printed condition $C_{D1}/C_{D3} > 2$ holds")
        .add("spheroid-cd-ratio", spheroid.CD1_CD3, r"E. coli spheroid: $C_{D1}/C_{D3}$")
        .add("spheroid-printed-condition", spheroid.printed_condition,
             r"E. coli spheroid: the printed condition $C_{D1}/C_{D3} > 2$ holds")
        .add("spheroid-body-ratio", float(C_D[0] / C_D[2]),
             r"spheroid body alone: $C_{D,\perp}/C_{D,\parallel}$")
        .add("spheroid-translation-order", spheroid.translation_exact,
             r"E. coli spheroid: $\omega_{0T3} < \omega_{0T}$ (first principles)")
        .add("spheroid-rotation-order", spheroid.rotation_exact,
             r"E. coli spheroid: $\omega_{0R} < \omega_{0R3}$ (first principles)")
    )


def _fastest_evidence() -> Evidence:
    N = presets.get("ecoli-complete").N
    f, kappa = preset_constants("ecoli-complete")
    rates = {k: float(v) for k, v in fastest_mode(N, f, kappa, 2.0 * math.pi * MOTOR_HZ).items()}
    nu = frequencies(N, f, kappa, model="exact")
    # the names as the paper writes them: nu0T3 -> $\nu_{0T3}$, A_T3 -> $A_{T3}$
    lowest = min(nu, key=nu.get)
    lowest = rf"$\nu_{{{lowest[2:]}}}$"
    fastest = max(rates, key=rates.get)
    fastest = rf"$A_{{{fastest[2:]}}}$"
    return (
        Evidence()
        .add("lowest-threshold", lowest, "lowest threshold (the cell with its physics complete)")
        .add("growth-ar", rates["A_R"], r"growth rate $A_R$ at $\nu_0 = 100$ Hz", "1/s")
        .add("growth-at3", rates["A_T3"], r"growth rate $A_{T3}$ at $\nu_0 = 100$ Hz", "1/s")
        .add("fastest-branch", fastest, r"fastest-growing branch at $\nu_0 = 100$ Hz")
        .add("crossover", growth_crossover(N, f, kappa) / (2.0 * math.pi),
             r"$A_R$ outgrows $A_{T3}$ above", "Hz")
    )


#: The printed nu0T of the Discussion, in Hz.
_PRINTED_NU0T = presets.PRINTED_FREQUENCIES["nu0T"]

ERRATA = [
    Erratum(
        key="ecoli-nu0T-needs-KC0",
        where="Discussion (E. coli estimate), eq:96b, eq:153a",
        kind="assumption",
        summary=rf"The printed $\nu_{{0T}} \approx {number_latex(_PRINTED_NU0T, 2)}$ Hz is "
        r"what eq:153a gives with no axial drag on the flagella, $K_C = 0$, which the paper "
        r"does not state; $K_C$ enters only $C_{D1} = C_D + \tfrac N2(K_C + k_C)$, so the "
        "other three printed frequencies do not depend on it.",
        printed=rf"\nu_{{0T}} \approx {number_latex(_PRINTED_NU0T, 2)}\ \mathrm{{Hz}}",
        corrected=r"K_C = \gamma k_C\ (\gamma = C_t/C_n = 0.7):\ \nu_{0T}\ "
        r"\text{larger (evidence)}",
        consequence=r"Only $\nu_{0T}$ moves (evidence: the Discussion's cell and the cell "
        r"with its physics complete); $\nu_{0T3} < \nu_{0T}$ and the conclusion "
        "(translation normal to the plane has the lowest threshold) are unchanged.",
        evidence=_kc_evidence,
    ),
    Erratum(
        key="spheroid-drag-ratio",
        where="Discussion (spheroidal body), eq:153c",
        kind="typo",
        summary=r"The Discussion states that $C_{D1}/C_{D3} > 2$ 'still holds' for a prolate "
        "body and so gives eq:153c; but eq:153a-b give eq:153c exactly when "
        r"$|C_{D3}| < 2|C_{D1}|$ and $|C_{R3}| < 2|C_{R1}|$.  The printed inequality is "
        "inverted: it fails for the sphere and for an E. coli-shaped spheroid, while the "
        r"condition eq:153c needs holds for both.  A spheroid also changes $C_R$, not only "
        r"$C_D$.",
        printed=r"C_{D1}/C_{D3} > 2",
        corrected=r"C_{D3}/C_{D1} < 2\ \ (\text{and}\ C_{R3}/C_{R1} < 2)",
        consequence="None on the conclusion: with the flagella in the equatorial plane of a "
        "prolate spheroid (symmetry axis normal to that plane) both orderings of eq:153c "
        "survive.",
        evidence=_spheroid_evidence,
    ),
    Erratum(
        key="fastest-mode-at-motor-rate",
        where="Section IV D, Discussion, abstract",
        kind="claim",
        summary="'Most unstable' in the paper means 'lowest critical rate' (eq:153c): "
        r"translation normal to the flagellar plane.  At the motor rate of the Discussion "
        r"($\nu_0 = 100$ Hz, far above every threshold) every rigid-body branch is unstable "
        r"and the linear growth rates are ordered the other way: the rotation-dominated branch "
        r"$A_R$ grows several times faster than the translation branch $A_{T3}$ (evidence, "
        "the cell with its physics complete).",
        printed=r"\text{the most unstable mode: swimming along one direction with rotation "
        r"about the same axis}",
        corrected=r"\begin{aligned}&\text{lowest threshold: } A_{T3},\\ &\text{fastest growth "
        r"at } \nu_0 = 100\ \mathrm{Hz}: A_R\end{aligned}",
        consequence="Linear theory alone does not select translation at the motor rate; "
        "which state is reached is a nonlinear question (the time-scale argument of "
        "Section II B is also marginal for the fastest branch).",
        evidence=_fastest_evidence,
    ),
]
