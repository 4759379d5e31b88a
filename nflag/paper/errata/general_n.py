r"""Findings about Section 4: the 2x2 blocks for N = 3, N = 4 and general N.

The evidence uses the ``ecoli-complete`` preset (time unit 1 s) with the chirality
dropped, :math:`k_D = 0`, as Sections 3-4 do, driven at :data:`DRIVE_FREQUENCY`, above
every critical rate (so that every growth rate named below is positive).  The pairs
are read off the first-principles linear system (:func:`nflag.model.linear.linear_system`)
written in the paper's own variables (:mod:`nflag.paper.polygon_blocks`).

Sign of :math:`\phi`.  eq:90a0, eq:90a, eq:90b1 and eq:75 fix it: :math:`\phi_i > 0`
tilts flagellum :math:`i` towards :math:`+z`.  eq:151a-eq:151b are written with that
sign; the printed coupling of eq:131a (and Section 4B), the pairs eq:152a-eq:152b and
the coupling of eq:133 are what the same physics gives with :math:`\phi` measured the
other way; eq:130b, eq:132a and eq:132b agree with neither sign.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from nflag.compare import symmetric_relative_error
from nflag.model.cell import Cell
from nflag.model.linear import linear_system
from nflag.paper.errata import Erratum, Evidence
from nflag.paper.ledger import printed as P
from nflag.paper.polygon_blocks import (
    PAIRS,
    adapted_variables,
    pair,
    pair_modes,
    pair_rates,
    printed_pairs,
    printed_reduced,
    printed_threshold,
    reverse_phi,
    transform,
    verified_pairs,
)
from nflag.physical import presets
from nflag.polygon.closed_form import critical_rates, growth_rates
from nflag.polygon.symmetry import drag_sums, reduced_matrices

__all__ = ["ERRATA", "reference"]


#: Drive of the evidence, in Hz: above the four critical rates of the E. coli cell.
DRIVE_FREQUENCY = 2.0


def reference(N: int) -> dict[str, Any]:
    """The evidence's cell: ``ecoli-complete`` with :math:`k_D = 0` at :data:`DRIVE_FREQUENCY`."""
    p = presets.get("ecoli-complete").nondimensional()
    f = p.flagellum.replace(k_D=0.0)
    omega0 = 2 * math.pi * DRIVE_FREQUENCY * p.scales.time
    ls = linear_system(Cell.polygon(N, f, p.kappa, omega0=omega0, body=p.body))
    scheme = "section4A" if N == 3 else "eq150"
    return {"f": f, "kappa": p.kappa, "omega0": omega0, "body": p.body,
            "system": transform(ls, adapted_variables(N, scheme))}


def _mismatch(a: Any, b: Any) -> float:
    """Largest entry difference of two pairs, the matrix and the right-hand side each
    relative to its own largest entry."""
    return max(symmetric_relative_error(a.M, b.M), symmetric_relative_error(a.R, b.R))


def _pair_evidence(N: int, name: str, label: str) -> Evidence:
    ref = reference(N)
    args = (N, ref["f"], ref["kappa"], ref["omega0"], ref["body"])
    fp = pair(ref["system"], name)
    pr, ve = printed_pairs(*args)[name], verified_pairs(*args)[name]
    rate_idx = 1 if PAIRS[name][1] == "phi" else 0
    drive = rf"$\nu_0 = {DRIVE_FREQUENCY:g}$ Hz"
    return (
        Evidence()
        .add("verified-mismatch", _mismatch(ve, fp),
             f"{label}, corrected form: largest entry difference from the first-principles "
             "pair (matrix and right-hand side each relative to its largest entry)")
        .add("printed-mismatch", _mismatch(pr, fp),
             f"{label} as printed: the same difference")
        .add("printed-mismatch-phi-reversed", _mismatch(pr, reverse_phi(fp, name)),
             f"{label} as printed, against the first-principles pair with $\\phi$ reversed")
        .add("printed-rate", float(pair_rates(pr)[rate_idx]),
             f"growth rate the printed pair implies at {drive}", "1/s")
        .add("first-principles-rate", float(pair_rates(fp)[rate_idx]),
             f"growth rate of the first-principles pair at {drive}", "1/s")
    )


def _threshold_evidence(name: str, rate: str, symbol: str) -> Evidence:
    ref = reference(3)
    w = float(critical_rates(3, ref["f"], ref["kappa"], ref["body"])[rate])
    zero = printed_threshold(3, ref["f"], ref["kappa"], name, ref["body"])
    return Evidence().add(
        "printed-zero-ratio", zero / w,
        f"zero of the printed pair's growth rate / ${symbol}$ of eq:153a-b ($N = 3$)")


def _n3_pair_evidence(name: str, label: str, rate: str, symbol: str) -> Evidence:
    return _pair_evidence(3, name, label) | _threshold_evidence(name, rate, symbol)


def _eq130b_evidence() -> Evidence:
    return _n3_pair_evidence("Rx", "eq:130b", "omega0R3", r"\omega_{0R3}")


def _eq132a_evidence() -> Evidence:
    return _n3_pair_evidence("Tz", "eq:132a", "omega0T3", r"\omega_{0T3}")


def _eq132b_evidence() -> Evidence:
    return _n3_pair_evidence("Rz", "eq:132b", "omega0R", r"\omega_{0R}")


def _in_plane_coupling_evidence() -> Evidence:
    ev = Evidence()
    for N in (3, 4):
        ref = reference(N)
        args = (N, ref["f"], ref["kappa"], ref["omega0"], ref["body"])
        printed = printed_reduced(*args)["x"]
        J = reduced_matrices(*args, couplings=False)["x"]
        ev.add(f"n{N}-atr3-printed", float(printed[1, 0]),
               rf"$N = {N}$: $A_{{TR3}}$ as printed (eq:131a)", "1/s")
        ev.add(f"n{N}-atr3-first-principles", float(J[1, 0]),
               rf"$N = {N}$: the same coupling of the first-principles block, $K_T$ couplings "
               "dropped as in eq:75", "1/s")
    ref = reference(3)
    args = (3, ref["f"], ref["kappa"], ref["omega0"], ref["body"])
    ve = verified_pairs(*args)
    J = reduced_matrices(*args, couplings=False)["x"]
    true_mode = pair_modes(J, ve["Tx"], ve["Rx"])[0]
    printed_mode = pair_modes(printed_reduced(*args)["x"], ve["Tx"], ve["Rx"])[0]
    z_mode = pair_modes(reduced_matrices(*args)["z"], ve["Tz"], ve["Rz"])[1]
    return (
        ev.add("n3-screw-verified", true_mode[3] / true_mode[2],
               r"$N = 3$: $\Omega_x/U_x$ of the $A_T$ mode, corrected coupling")
        .add("n3-screw-printed", printed_mode[3] / printed_mode[2],
             r"$N = 3$: $\Omega_x/U_x$ of the $A_T$ mode, printed coupling with the pairs "
             "eq:130a-b / eq:151a-b")
        .add("n3-screw-z", z_mode[3] / z_mode[2],
             r"$N = 3$: $\Omega_z/U_z$ of the $A_{T3}$ mode (same sense as the corrected $A_T$)")
    )


def _normal_pairs_evidence() -> Evidence:
    N = 5
    ref = reference(N)
    args = (N, ref["f"], ref["kappa"], ref["omega0"], ref["body"])
    ev = Evidence()
    pr, ve = printed_pairs(*args), verified_pairs(*args)
    for name, label in (("Tz", "eq:152a"), ("Rz", "eq:152b")):
        fp = pair(ref["system"], name)
        short = name.lower()
        ev.add(f"{short}-printed-mismatch", _mismatch(pr[name], fp),
               f"$N = 5$, {label} as printed: largest entry difference from the first-principles "
               "pair (relative)")
        ev.add(f"{short}-printed-mismatch-phi-reversed", _mismatch(pr[name], reverse_phi(fp, name)),
               f"$N = 5$, {label} as printed, against the first-principles pair with $\\phi$ "
               "reversed")
    g = growth_rates(*args)
    J = reduced_matrices(*args)["z"]
    Jp = printed_reduced(*args)["z"][::-1, ::-1]
    t3 = pair_modes(J, ve["Tz"], ve["Rz"])[1]
    t3p = pair_modes(Jp, pr["Tz"], pr["Rz"])[1]
    return (
        ev.add("printed-coupling", float(printed_reduced(*args)["z"][1, 0]),
               r"$N = 5$: coupling of eq:133 as printed, $-A_{RT3}$", "1/s")
        .add("first-principles-coupling", float(g["A_RT3"]),
             r"$N = 5$: first-principles coupling of $\tilde\theta_3$ to $\tilde\phi_3$", "1/s")
        .add("uz-per-phi", t3[2] / t3[1][1],
             r"$N = 5$: $U_z/\tilde\phi_3$ in the $A_{T3}$ mode, first principles")
        .add("uz-per-phi-printed", t3p[2] / t3p[1][1],
             r"$N = 5$: $U_z/\tilde\phi_3$ in the $A_{T3}$ mode, eq:152a-b and eq:133 as printed")
        .add("screw-z", t3[3] / t3[2],
             r"$N = 5$: $\Omega_z/U_z$ in the $A_{T3}$ mode, first principles")
        .add("screw-z-printed", t3p[3] / t3p[2],
             r"$N = 5$: $\Omega_z/U_z$ in the $A_{T3}$ mode, as printed")
    )


def _eq133_definitions_evidence() -> Evidence:
    ev = Evidence()
    for N in (3, 4):
        ref = reference(N)
        args = (N, ref["f"], ref["kappa"], ref["omega0"], ref["body"])
        literal = printed_reduced(*args, literal=True)["z"][1, 1]
        J = reduced_matrices(*args)["z"]
        ev.add(f"n{N}-typed-ar3", float(literal),
               rf"$N = {N}$: the '$A_{{R3}}$' typed after eq:133 (with $|C_{{R1}}|$) at "
               rf"$\nu_0 = {DRIVE_FREQUENCY:g}$ Hz", "1/s")
        ev.add(f"n{N}-ar", float(J[0, 0]),
               rf"$N = {N}$: $A_R$, eigenvalue of the normal ($z$) block", "1/s")
        ev.add(f"n{N}-ar3", float(reduced_matrices(*args)["x"][1, 1]),
               rf"$N = {N}$: $A_{{R3}}$, eigenvalue of the in-plane ($x$) block", "1/s")
    return ev


def _determinant_evidence() -> Evidence:
    ev = Evidence()
    for N in (4, 16):
        ref = reference(N)
        f, kappa, omega0, body = ref["f"], ref["kappa"], ref["omega0"], ref["body"]
        g = growth_rates(N, f, kappa, omega0, body)
        d = {k: float(v) for k, v in drag_sums(N, f, body).items()}
        kf = f.k_T + f.k_F
        D_T_printed = d["C_D1"] * f.k_F - N * f.k_T**2
        D_R3_printed = d["C_R1"] * f.k_F - N * kf**2
        numerator_T3 = float(g["A_T3"]) * float(g["Delta_T3"])
        numerator_R = float(g["A_R"]) * float(g["Delta_R"])
        J = reduced_matrices(N, f, kappa, omega0, body)["z"]
        at_rest = growth_rates(N, f, kappa, 0.0, body)
        n = f"$N = {N}$"
        printed_dr3 = r"$\Delta_{R3} = C_{R1}k_F - N(k_T+k_F)^2$"
        dr = r"$\Delta_R = C_{R3}k_F - N(k_T+k_F)^2$"
        ev.add(f"n{N}-at3-printed", numerator_T3 / D_T_printed,
               rf"{n}: $A_{{T3}}$ with the printed $\Delta_T = C_{{D1}}k_F - Nk_T^2$", "1/s")
        ev.add(f"n{N}-at3", float(g["A_T3"]),
               rf"{n}: $A_{{T3}}$ with $\Delta_{{T3}} = C_{{D3}}k_F - Nk_T^2$", "1/s")
        ev.add(f"n{N}-ar-printed", numerator_R / D_R3_printed,
               f"{n}: $A_R$ with the printed {printed_dr3}", "1/s")
        ev.add(f"n{N}-ar", float(g["A_R"]), f"{n}: $A_R$ with {dr}", "1/s")
        ev.add(f"n{N}-z-block-at3", float(J[1, 1]),
               f"{n}: eigenvalue $A_{{T3}}$ of the first-principles normal block", "1/s")
        ev.add(f"n{N}-z-block-ar", float(J[0, 0]),
               f"{n}: eigenvalue $A_R$ of the first-principles normal block", "1/s")
        ev.add(f"n{N}-printed-delta-r3", D_R3_printed, f"{n}: printed {printed_dr3}")
        ev.add(f"n{N}-delta-r", float(g["Delta_R"]), f"{n}: {dr}")
        ev.add(f"n{N}-ar-rest-printed",
               float(at_rest["A_R"]) * float(at_rest["Delta_R"]) / D_R3_printed,
               f"{n}: $A_R$ of the cell at rest ($\\omega_0 = 0$) with the printed "
               r"$\Delta_{R3}$", "1/s")
    return ev


def _theta4_evidence() -> Evidence:
    ref = reference(4)
    cell = Cell.polygon(4, ref["f"], ref["kappa"], omega0=ref["omega0"], body=ref["body"])
    base = linear_system(cell)
    ev = Evidence()
    for scheme, short, what in (
            ("section4B-printed", "printed",
             r"printed $\tilde\theta_3 = \theta_1+\theta_2+\theta_3$"),
            ("section4B", "corrected",
             r"$\tilde\theta_3 = \theta_1+\theta_2+\theta_3+\theta_4$")):
        ts = transform(base, adapted_variables(4, scheme))
        for name, symbol in (("Rz", "rotation"), ("Tz", "translation")):
            ev.add(f"{name.lower()}-leak-{short}", pair(ts, name).outside_coupling,
                   f"coupling of the normal {symbol} pair to the other variables, {what} "
                   "(relative)")
    return ev


def first_flipped_N(preset: str, N_max: int = 400) -> int | None:
    """Smallest N at which the first-principles omega0R3 falls below omega0R (k_D = 0)."""
    p = presets.get(preset).nondimensional()
    f = p.flagellum.replace(k_D=0.0)
    N = np.arange(3, N_max + 1)
    e = critical_rates(N, f, p.kappa, p.body, model="exact")
    flipped = N[np.abs(e["omega0R"]) >= np.abs(e["omega0R3"])]
    return int(flipped[0]) if flipped.size else None


def _rotation_thresholds_evidence() -> Evidence:
    ev = Evidence()
    for name in ("ecoli-complete", "ecoli-rft"):
        p = presets.get(name).nondimensional()
        f = p.flagellum.replace(k_D=0.0)
        paper = critical_rates(4, f, p.kappa, p.body)
        exact = critical_rates(4, f, p.kappa, p.body, model="exact")
        cell = presets.get(name).title
        ev.add(f"{name}-gap-n4", float(paper["omega0R3"] / paper["omega0R"] - 1),
               rf"{cell}, $N = 4$: $\omega_{{0R3}}/\omega_{{0R}} - 1$ of eq:153b")
        ev.add(f"{name}-coupling-shift-n4", float(exact["omega0R3"] / paper["omega0R3"] - 1),
               rf"{cell}, $N = 4$: relative shift of $\omega_{{0R3}}$ by the $K_T$ couplings")
        ev.add(f"{name}-first-flipped-n", first_flipped_N(name),
               rf"{cell}: first $N$ with $\omega_{{0R3}} < \omega_{{0R}}$, first principles")
    return ev


ERRATA = [
    Erratum(
        key="eq130b-offdiagonal-signs",
        where="eq:130b",
        kind="typo",
        summary=r"The off-diagonal entries of the $N = 3$ pair of rotation about an in-plane "
        r"axis are printed as "
        r"$-\tfrac{\sqrt3}{2}(k_T+k_F)$ and $-\sqrt3(k_T+k_F)$; the linear system gives them "
        r"with the opposite sign, as the general-N pair eq:151b has them.",
        printed=r"\begin{pmatrix}C_{R1} & -\frac{\sqrt3}{2}(k_T+k_F)\\ "
        r"-\sqrt3(k_T+k_F) & k_F\end{pmatrix}",
        corrected=r"\begin{pmatrix}C_{R1} & \frac{\sqrt3}{2}(k_T+k_F)\\ "
        r"\sqrt3(k_T+k_F) & k_F\end{pmatrix}",
        consequence="As printed, with its right-hand side, the pair gives the in-plane "
        "rotation mode a growth rate that is negative whenever the flagella push and "
        r"crosses zero at $-\omega_{0R3}$: the mode would go unstable for pullers only, "
        r"contradicting the $A_{R3}$ of eq:131a, which the corrected pair gives (evidence: "
        r"the cell with its physics complete, $k_D = 0$, $N = 3$).",
        evidence=_eq130b_evidence,
    ),
    Erratum(
        key="eq132a-entries",
        where="eq:132a",
        kind="typo",
        summary=r"The $N = 3$ normal translation pair is printed with the matrix "
        r"$\begin{pmatrix}C_{D3} & -k_T\\ -k_T & k_F\end{pmatrix}$; the linear system gives "
        r"$\begin{pmatrix}C_{D3} & k_T\\ 3k_T & k_F\end{pmatrix}$ with the printed "
        r"right-hand side $(-\omega_0K_T\tilde\phi_3, \kappa\tilde\phi_3)$: the factor "
        r"$N = 3$ of the hook row is lost and the signs fit neither sign of $\phi$.",
        printed=r"\begin{pmatrix}C_{D3} & -k_T\\ -k_T & k_F\end{pmatrix}",
        corrected=r"\begin{pmatrix}C_{D3} & k_T\\ 3k_T & k_F\end{pmatrix}",
        consequence="As printed the pair gives the normal translation mode a growth rate "
        r"that is negative whenever the flagella push and crosses zero at a negative "
        r"$\omega_0$ (pullers; the ratio to $\omega_{0T3}$ is in the evidence), instead of "
        r"the $A_{T3}$ of eq:133.",
        evidence=_eq132a_evidence,
    ),
    Erratum(
        key="eq132b-KT-sign",
        where="eq:132b",
        kind="typo",
        summary=r"The right-hand side of the $N = 3$ normal rotation pair is printed as "
        r"$-\omega_0(K_F\tilde\phi_3 - K_T\tilde\theta_3)$; the propulsive torque of eq:90b1 "
        r"gives $-\omega_0(K_F\tilde\phi_3 + K_T\tilde\theta_3)$.",
        printed=r"-\omega_0(K_F\tilde\phi_3 - K_T\tilde\theta_3)",
        corrected=r"-\omega_0(K_F\tilde\phi_3 + K_T\tilde\theta_3)",
        consequence=r"As printed the pair makes the pure rotation about $z$ stable whenever "
        r"the flagella push, with a threshold at $-\omega_{0R}$ (pullers), instead of the "
        r"$A_R$ of eq:133.",
        evidence=_eq132b_evidence,
    ),
    Erratum(
        key="eq131a-ATR3-sign",
        where="eq:131a, eq:131b, Section IV B",
        kind="typo",
        summary=r"The in-plane coupling is printed as $A_{TR3} = +S\Delta_{R3}^{-1}"
        r"|K_F(k_T+k_F)|\omega_0$ ($S = \tfrac N2$: $\tfrac32$ for $N = 3$, 2 for $N = 4$); "
        r"with the sign of $\phi$ of eq:90a0-eq:75, which eq:151b uses, it is "
        r"$-S\Delta_{R3}^{-1}|K_F(k_T+k_F)|\omega_0$.  The printed sign is that of $\phi$ "
        r"measured towards $-z$.",
        printed=r"A_{TR3} = \tfrac{N}{2}\Delta_{R3}^{-1}|K_F(k_T+k_F)|\omega_0",
        corrected=r"A_{TR3} = -\tfrac{N}{2}\Delta_{R3}^{-1}|K_F(k_T+k_F)|\omega_0",
        consequence="The eigenvalues do not change; the eigenvector of the translation "
        r"mode $A_T$ does.  Combined with the pairs eq:130a-b / eq:151a-b, the printed sign "
        "makes the E. coli cell (the cell with its physics complete, $k_D = 0$) turn about "
        "its direction "
        r"of in-plane translation the other way ($\Omega_x/U_x$ changes sign and grows "
        r"several-fold), opposite to the sense of the normal translation mode $A_{T3}$; with "
        "the corrected sign both translation modes are screws of the same sense.",
        evidence=_in_plane_coupling_evidence,
    ),
    Erratum(
        key="eq152a-phi-sign",
        where="eq:152a, eq:152b, eq:133",
        kind="typo",
        summary=r"The normal pairs are printed with the matrix "
        r"$\begin{pmatrix}C_{D3} & -k_T\\ -Nk_T & k_F\end{pmatrix}$ and right-hand side "
        r"$(\omega_0K_T\tilde\phi_3, \kappa\tilde\phi_3)$ and with right-hand side "
        r"$\omega_0(K_F\tilde\phi_3 - K_T\tilde\theta_3)$, and eq:133's coupling as "
        r"$-A_{RT3} < 0$: exactly what the linear system gives for $\tilde\phi_3$ of the "
        "opposite sign to eq:150b, eq:75 and eq:151b.",
        printed=r"\begin{pmatrix}C_{D3} & -k_T\\ -Nk_T & k_F\end{pmatrix}\!\begin{pmatrix}U_z\\ "
        r"\dot{\tilde\phi}_3\end{pmatrix} = \begin{pmatrix}\omega_0K_T\tilde\phi_3\\ "
        r"\kappa\tilde\phi_3\end{pmatrix},\ \ "
        r"\omega_0(K_F\tilde\phi_3 - K_T\tilde\theta_3),\ \ -A_{RT3}",
        corrected=r"\begin{pmatrix}C_{D3} & k_T\\ Nk_T & k_F\end{pmatrix}\!\begin{pmatrix}U_z\\ "
        r"\dot{\tilde\phi}_3\end{pmatrix} = \begin{pmatrix}-\omega_0K_T\tilde\phi_3\\ "
        r"\kappa\tilde\phi_3\end{pmatrix},\ \ "
        r"-\omega_0(K_F\tilde\phi_3 + K_T\tilde\theta_3),\ \ +A_{RT3}",
        consequence=r"The eigenvalues $A_{T3}$, $A_R$ and the sense of the screw motion of "
        r"the $A_{T3}$ mode ($\Omega_z/U_z$) do not change.  Read with $\tilde\phi_3$ as "
        "eq:150b defines it, the printed pairs put the tilted flagella on the leading side "
        r"of the swimming cell ($U_z$ has the sign of $\tilde\phi_3$): a pusher would swim "
        "flagella first.",
        evidence=_normal_pairs_evidence,
    ),
    Erratum(
        key="eq133-definitions",
        where="text after eq:133, Section IV B",
        kind="typo",
        summary=r"The coefficients of the normal block are typed under the in-plane "
        r"names: '$A_{R3} = \Delta_R^{-1}(N|K_T(k_T+k_F)|\omega_0 - |C_{R1}|\kappa)$' and "
        r"'$A_{TR3} = N\Delta_R^{-1}|K_F(k_T+k_F)|\omega_0$' should be $A_R$, with "
        r"$|C_{R3}|$, and $A_{RT3}$ (the matrix eq:133 and eq:152d use these).",
        printed=P.latex("normal_rates", n=P.N, part="A_R", lhs="A_{R3}"),  # the print's name
        corrected=P.latex("eq152d", lhs="A_{R}"),
        consequence="Read literally the formula is neither eigenvalue: it differs from "
        r"$A_R$ (eq:152d) and from $A_{R3}$ (eq:151d).  Nothing else changes: eq:152d prints "
        r"$A_R$ correctly.",
        evidence=_eq133_definitions_evidence,
    ),
    Erratum(
        key="eq152c-determinants",
        where="text after eq:152d",
        kind="typo",
        summary=r"The determinants of the normal block are printed as "
        r"$\Delta_T = C_{D1}k_F - Nk_T^2$ and $\Delta_{R3} = C_{R1}k_F - N(k_T+k_F)^2$; "
        r"eq:152c-eq:152d divide by $\Delta_{T3} = C_{D3}k_F - Nk_T^2$ and "
        r"$\Delta_R = C_{R3}k_F - N(k_T+k_F)^2$ (as Sections IV A and IV B have them).",
        printed=P.latex("eq152_determinants", part=0, lhs=r"\Delta_T") + r",\quad "
        + P.latex("eq152_determinants", part=1, lhs=r"\Delta_{R3}"),
        corrected=P.latex("normal_rates", n=P.N, part="Delta_T3", lhs=r"\Delta_{T3}")
        + r",\quad " + P.latex("normal_rates", n=P.N, part="Delta_R", lhs=r"\Delta_R"),
        consequence=r"Read literally, $A_{T3}$ is off by tens of percent, and the printed "
        r"$\Delta_{R3}$ is negative for long flagella (E. coli included), which would make the "
        r"pure rotation about $z$ unstable at rest and stable above $\omega_{0R}$.  The "
        "critical rates eq:153a-b (numerators only) are unaffected.",
        evidence=_determinant_evidence,
    ),
    Erratum(
        key="eq153c-rotation-thresholds",
        where="eq:153c",
        kind="approximation",
        summary=r"$\omega_{0R} < \omega_{0R3}$ holds for the matrix eq:75, by a margin that "
        r"closes as N grows ($\omega_{0R3}/\omega_{0R} - 1 \to |K_F|/|k_C+2k_T+k_F|$); the "
        r"translation-rotation couplings $C_{C1} = C_{C2} = (N/2)K_T$ that eq:75 drops lower "
        r"$\omega_{0R3}$ by a fixed fraction, and beyond some N the order is reversed.",
        printed=r"\omega_{0R} < \omega_{0R3}",
        corrected=r"\begin{aligned}&\omega_{0R} < \omega_{0R3}\ \text{for eq:75;}\\ "
        r"&\text{first principles: only up to an } N \text{ of order } 10^2 "
        r"\text{ for E. coli}\end{aligned}",
        consequence="Which of the two rotation-dominated modes has the lower threshold; "
        "not the first instability: the normal block still goes unstable before the "
        r"in-plane one ($\omega_{0T3} < \omega_{0T}$ holds), so the most unstable mode "
        r"remains the normal translation or the pure rotation about $z$, as Section IV D "
        "says.",
        evidence=_rotation_thresholds_evidence,
    ),
    Erratum(
        key="sec4B-theta3-missing-theta4",
        where="Section IV B",
        kind="typo",
        summary=r"The normal in-plane variable for $N = 4$ is typed as "
        r"$\tilde\theta_3 = \theta_1+\theta_2+\theta_3$; the combination that pairs with "
        r"$\Omega_z$ (eq:150a) is $\theta_1+\theta_2+\theta_3+\theta_4$.",
        printed=r"\tilde\theta_3 = \theta_1+\theta_2+\theta_3",
        corrected=r"\tilde\theta_3 = \theta_1+\theta_2+\theta_3+\theta_4",
        consequence=r"With the printed variable (and its $\phi$ analogue) the $z$ pairs do "
        "not close: they couple to the other combinations, so the six blocks and eq:140 do "
        "not follow.  Nothing downstream uses the typo.",
        evidence=_theta4_evidence,
    ),
]
