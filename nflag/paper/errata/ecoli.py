"""Findings about the Discussion's dimensional estimate for *E. coli* and its spheroid remark."""

from __future__ import annotations

import math
from typing import Any

from nflag.paper.errata import Erratum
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

__all__ = ["ERRATA", "ecoli_spheroid_body"]


def _kc_evidence() -> dict[str, Any]:
    paper, kappa = preset_constants("ecoli-paper")
    complete, _ = preset_constants("ecoli-complete")
    N = presets.get("ecoli-paper").N
    with_axial = paper.replace(K_C=complete.K_C)
    return {
        "printed nu0T (Hz)": presets.PRINTED_FREQUENCIES["nu0T"],
        "nu0T with K_C = 0 (Hz)": frequencies(N, paper, kappa)["nu0T"],
        "nu0T with K_C = gamma k_C, gamma = 0.7 (Hz)": frequencies(N, with_axial, kappa)["nu0T"],
        "nu0T3, nu0R, nu0R3 unchanged by K_C": bool(all(
            frequencies(N, paper, kappa)[k] == frequencies(N, with_axial, kappa)[k]
            for k in ("nu0T3", "nu0R", "nu0R3"))),
    }


def ecoli_spheroid_body() -> tuple[float, Any]:
    """Length unit (equatorial radius, m) and per-axis body drag of the *E. coli* spheroid."""
    shape = Spheroid.from_rod(E_COLI.body_length.value, E_COLI.body_width.value)
    return shape.equatorial, body_drag(shape, length_unit=shape.equatorial, viscosity=1e-3)


def _spheroid_evidence() -> dict[str, Any]:
    N = presets.get("ecoli-paper").N
    f, kappa = preset_constants("ecoli-complete")
    sphere = ordering(N, f, kappa)
    unit, body = ecoli_spheroid_body()
    fs, ks = preset_constants("ecoli-complete", length=unit)
    spheroid = ordering(N, fs, ks, body)
    C_D = body.C_D
    return {
        "sphere: C_D1/C_D3": sphere["CD1/CD3"],
        "sphere: printed condition C_D1/C_D3 > 2 holds": sphere["printed condition CD1/CD3 > 2"],
        "spheroid: C_D1/C_D3": spheroid["CD1/CD3"],
        "spheroid: printed condition C_D1/C_D3 > 2 holds": spheroid["printed condition CD1/CD3 > 2"],
        "spheroid body alone: C_D,perp / C_D,par": float(C_D[0] / C_D[2]),
        "spheroid: omega0T3 < omega0T (exact)": spheroid["translation ordering (exact)"],
        "spheroid: omega0R < omega0R3 (exact)": spheroid["rotation ordering (exact)"],
    }


def _fastest_evidence() -> dict[str, Any]:
    N = presets.get("ecoli-complete").N
    f, kappa = preset_constants("ecoli-complete")
    rates = {k: float(v) for k, v in fastest_mode(N, f, kappa, 2.0 * math.pi * MOTOR_HZ).items()}
    nu = frequencies(N, f, kappa, model="exact")
    return {
        "lowest threshold": min(nu, key=nu.get),
        "growth rate A_R at 100 Hz (1/s)": rates["A_R"],
        "growth rate A_T3 at 100 Hz (1/s)": rates["A_T3"],
        "fastest-growing branch at 100 Hz": max(rates, key=rates.get),
        "A_R outgrows A_T3 above (Hz)": growth_crossover(N, f, kappa) / (2.0 * math.pi),
    }


ERRATA = [
    Erratum(
        key="ecoli-nu0T-needs-KC0",
        where="Discussion (E. coli estimate), eq:96b, eq:153a",
        kind="assumption",
        summary="The printed nu_0T ~ 0.36 Hz is obtained only with no axial drag on the "
        r"flagella, $K_C = 0$, which the paper does not state; $K_C$ enters only "
        r"$C_{D1} = C_D + (N/2)(K_C + k_C)$, so the other three printed frequencies do not "
        "depend on it.",
        printed=r"\nu_{0T} \approx 0.36\ \mathrm{Hz}",
        corrected=r"K_C = \gamma k_C\ (\gamma = C_t/C_n)\ \Rightarrow\ \nu_{0T}\ \text{larger (evidence)}",
        consequence="Only nu_0T moves (see the evidence); nu_0T3 < nu_0T and the conclusion "
        "(translation normal to the plane has the lowest threshold) are unchanged.",
        evidence=_kc_evidence,
    ),
    Erratum(
        key="spheroid-drag-ratio",
        where="Discussion (spheroidal body), eq:153c",
        kind="typo",
        summary=r"The Discussion states that $C_{D1}/C_{D3} > 2$ 'still holds' for a prolate "
        "body and gives eq:153c; but eq:153a-b give eq:153c exactly when "
        r"$|C_{D3}| < 2|C_{D1}|$ and $|C_{R3}| < 2|C_{R1}|$. The printed inequality is "
        "inverted: it fails for the sphere and for an E. coli-shaped spheroid, while the "
        "condition eq:153c needs holds for both. A spheroid also changes C_R, not only C_D.",
        printed=r"C_{D1}/C_{D3} > 2",
        corrected=r"C_{D3}/C_{D1} < 2\ \ (\text{and}\ C_{R3}/C_{R1} < 2)",
        consequence="None on the conclusion: with the flagella in the equatorial plane of a "
        "prolate spheroid (symmetry axis normal to that plane) both orderings of eq:153c "
        "survive.",
        evidence=_spheroid_evidence,
    ),
    Erratum(
        key="fastest-mode-at-motor-rate",
        where="Section 4D, Discussion, abstract",
        kind="claim",
        summary="'Most unstable' in the paper means 'lowest critical rate' (eq:153c): "
        "translation normal to the flagellar plane. At the real motor rate (about 100 Hz, "
        "far above every threshold) every rigid-body branch is unstable and the linear "
        r"growth rates are ordered the other way: the pure-rotation branch $A_R$ grows "
        r"several times faster than the translation branch $A_{T3}$ (evidence).",
        printed="the most unstable mode results in linear swimming in one direction "
        "accompanied by rotation around the same axis",
        corrected=r"\text{lowest threshold: } A_{T3};\ \text{fastest growth at } \nu_0 = 100\ "
        r"\mathrm{Hz}: A_R",
        consequence="Linear theory alone does not select translation at the motor rate; "
        "which state is reached is a nonlinear question (the time-scale argument of "
        "Section 2B is also marginal for the fastest branch).",
        evidence=_fastest_evidence,
    ),
]
