"""Findings about Section 5 (small chirality) and Appendix B (torque-driven motors).

The evidence uses the ``ecoli-rft`` preset (every constant from RFT of the normal
*E. coli* helix; time unit 1 s), with :math:`k_D = 0` where the paper's own setting
drops the chirality (Appendix B), and the short thick helix of
:mod:`nflag.paper.errata.frames_and_matrices` where a contrast is needed.  Chapters 05 and 06
show the same computations with figures.
"""

from __future__ import annotations

import numpy as np

from nflag.compare import relative_error
from nflag.model.balance import solve
from nflag.model.cell import Cell
from nflag.model.linear import angle_frames, jacobian
from nflag.paper.errata import Erratum, Evidence
from nflag.paper.errata.frames_and_matrices import ecoli_helix, short_thick_helix
from nflag.paper.ledger import printed as P
from nflag.paper.variables import pm_similar
from nflag.polygon.appendix_b import (
    appendix_b_matrix,
    appendix_b_onset,
    appendix_b_systems,
    torque_onset_bracket,
)
from nflag.polygon.closed_form import critical_rates
from nflag.polygon.helices import sample_helices
from nflag.polygon.perturbation import chiral_blocks, first_order
from nflag.polygon.torque import model_i_critical_rates, onset_torques
from nflag.polygon_cell import PolygonCell

__all__ = ["ERRATA"]


def _ecoli():
    p = ecoli_helix()
    return p.flagellum, p.kappa, p.body


def _omega_half(N, f, kappa, body):
    rates = critical_rates(N, f.replace(k_D=0.0), kappa, body, model="exact")
    return 0.5 * min(float(np.real(v)) for v in rates.values())


def _r3t(N, f, kappa, omega0, delta, body, **kwargs) -> float:
    r"""The :math:`\tilde A_{R3T}` entry of the in-plane (:math:`x`) block after eq:5.9."""
    A, G = chiral_blocks(N, f, kappa, omega0, delta, body, **kwargs)["x"]
    return float(np.linalg.solve(A, G)[2, 1])


def _expansion_evidence() -> Evidence:
    f, kappa, body = _ecoli()
    N = 6
    omega0 = _omega_half(N, f, kappa, body)
    delta = f.k_D / f.k_F
    fo = first_order(PolygonCell(N, f, kappa, omega0=omega0, body=body))["x"]
    where = r"($N = 6$, $\omega_0$ half the lowest critical rate)"
    return (
        Evidence()
        .add("r3t-delta0", _r3t(N, f, kappa, omega0, 0.0, body, kt_couplings=True),
             rf"$\tilde A_{{R3T}}$ at $\delta = 0$ with the matrix Eq:ch02 {where}", "1/s")
        .add("r3t-delta0-no-kt", _r3t(N, f, kappa, omega0, 0.0, body, kt_couplings=False),
             r"$\tilde A_{R3T}$ at $\delta = 0$ with the $K_T$ couplings dropped (as in eq:75)",
             "1/s")
        .add("r3t-rft-delta", _r3t(N, f, kappa, omega0, delta, body),
             r"$\tilde A_{R3T}$ at the RFT $\delta$, matrix Eq:ch02", "1/s")
        .add("rft-delta", float(delta), r"RFT $\delta = k_D/k_F$")
        .add("kt-over-kf", float(f.K_T / f.k_F),
             r"$K_T/k_F$ ($= -2\delta$ in RFT, since $k_D = -K_T/2$)")
        .add("translation-per-rotation", float(fo.translation_per_rotation(0.0)[1]),
             r"$|\boldsymbol U|/|\boldsymbol\Omega|$ of the $A_{R3}$ mode at $\delta = 0$, "
             "matrix Eq:ch02 (in units of $R$)")
    )


def _x_block_evidence() -> Evidence:
    f, kappa, body = _ecoli()
    N = 6
    omega0 = _omega_half(N, f, kappa, body)
    ev = Evidence()
    for short, delta, what in (("rft", f.k_D / f.k_F, r"the RFT $\delta$"),
                               ("large", -3e-2, r"$\delta = -3\times10^{-2}$")):
        A, G = chiral_blocks(N, f, kappa, omega0, delta, body)["x"]
        sym = A.copy()
        sym[2:, :2] = A[:2, 2:].T  # the printed symmetric form: no factor N/2 in the hook rows
        ok = np.sort(np.linalg.eigvals(np.linalg.solve(A, G)[2:]).real)
        bad = np.sort(np.linalg.eigvals(np.linalg.solve(sym, G)[2:]).real)
        ev.add(f"symmetric-error-{short}", float(np.abs(bad / ok - 1).max()),
               f"largest relative eigenvalue error of the symmetric (printed) block at {what}, "
               "$N = 6$")
    dense = np.linalg.eigvals(jacobian(Cell.polygon(N, f, kappa, omega0=omega0, body=body)))
    A, G = chiral_blocks(N, f, kappa, omega0, f.k_D / f.k_F, body)["x"]
    block = np.linalg.eigvals(np.linalg.solve(A, G)[2:])
    return (
        ev.add("block-vs-dense", float(
            max(np.abs(dense - b).min() for b in block) / np.abs(dense).max()),
            r"distance of the eigenvalues of the block with $\tfrac N2$ to the first-principles "
            "spectrum, relative to its largest eigenvalue")
        .add("hook-to-force-ratio", float(A[2, 0] / A[0, 2]),
             r"hook-row entry / force-row entry ($= \tfrac N2 = 3$ for $N = 6$)")
    )


def _delta_evidence() -> Evidence:
    f, _, _ = _ecoli()
    return (
        Evidence()
        .add("rft-delta", float(f.k_D / f.k_F), r"RFT $\delta = k_D/k_F$")
        .add("kd-over-kt", float(f.k_D / f.k_T), r"RFT $k_D/k_T$")
        .add("paper-delta", 1e-2, r"the paper's estimate $\delta \sim 10^{-2}$ (Section V)")
        .add("paper-over-rft", float(1e-2 / abs(f.k_D / f.k_F)),
             r"the paper's $\delta$ / the RFT $|\delta|$")
    )


def _spin_evidence() -> Evidence:
    f0, kappa, _ = _ecoli()
    # K_F made five times K_T so that the two readings differ clearly (for the RFT
    # E. coli helix K_T and K_F happen to be within a few percent of each other).
    f = f0.replace(K_F=5.0 * f0.K_T)
    ev = Evidence()
    for N in (2, 3):
        cell = Cell.polygon(N, f, kappa, M0=1.0, torque_model="axis")
        q = np.zeros((N, 2))
        q[:, 0] = 1e-4 * np.cos(np.arange(N) + 0.3)
        q[:, 1] = 1e-4 * np.sin(2.0 * np.arange(N) + 0.1)
        frames = angle_frames(cell, q)
        m = solve(cell, frames)
        e = frames[:, :, 2]
        dw = m.w[:, 2] - 1.0 / abs(f.K_F)
        ev.add(f"n{N}-axial-velocity", float(np.abs(e @ m.U).max() / np.linalg.norm(m.U)),
               rf"$N = {N}$: largest $|\boldsymbol e^{{(i)}}\cdot\boldsymbol U|/|\boldsymbol U|$ "
               r"(model (i), angles of order $10^{-4}$, $K_F = 5K_T$)")
        if N == 2:
            # e.U and e.Omega vanish at first order: the spin change is second order.
            ev.add("n2-spin-change", float(np.abs(dw).max() * abs(f.K_F)),
                   r"$N = 2$: largest spin change / $\omega_0$ (second order in the angles)")
            continue
        scale = np.abs(f.K_F * dw).max()
        for coeff in ("K_T", "K_F"):
            r = f.K_F * dw + getattr(f, coeff) * (e @ m.U) + f.K_F * (e @ m.Omega)
            ev.add(f"n{N}-residual-{coeff.replace('_', '').lower()}",
                   float(np.abs(r).max() / scale),
                   rf"$N = {N}$: residual of the spin equation eq:T07 with ${coeff}$ in front of "
                   r"$\boldsymbol e^{(i)}\cdot\boldsymbol U$, relative")
    return ev


def _appendix_b_cell() -> tuple:
    r"""The evidence's cell of Appendix B: the E. coli helix with :math:`k_D = 0`,
    :math:`N = 2`, motor model (ii), :math:`M_0 = 1`; and its Jacobian in the variables
    :math:`(\theta_+, \phi_+, \theta_-, \phi_-)` of the appendix."""
    f0, kappa, _ = _ecoli()
    f = f0.replace(k_D=0.0)
    M0 = 1.0
    J = jacobian(Cell.polygon(2, f, kappa, M0=M0, torque_model="normal"))
    # (theta1, theta2, phi1, phi2) -> (theta+, phi+, theta-, phi-), Appendix B's order.
    return f, kappa, M0, pm_similar(J, "pairs")


def _t10_evidence() -> Evidence:
    f, kappa, M0, Jp = _appendix_b_cell()
    layout = {"T10a1": (1, [0, 1]), "T10a2": (0, [0, 1]),
              "T10b1": (2, [2, 3]), "T10b2": (3, [2, 3])}
    ev = Evidence()
    scale = np.abs(Jp).max()
    for printed in (True, False):
        systems = appendix_b_systems(f, kappa, M0, printed=printed)
        for key, (rate, cols) in layout.items():
            X = np.linalg.solve(*systems[key])
            err = float(np.abs(X[1] - Jp[rate, cols]).max() / scale)
            how = "printed" if printed else "derived"
            ev.add(f"{key.lower()}-{how}", err,
                   f"eq:{key} as {how}: largest angle-rate error against the first-principles "
                   r"Jacobian ($N = 2$, $M_0 = 1$, $k_D = 0$), relative")
    return ev


def _t13_evidence() -> Evidence:
    f, kappa, M0, Jp = _appendix_b_cell()
    block = Jp[:2, :2]
    pr = appendix_b_matrix(f, kappa, M0, printed=True)
    ok = appendix_b_matrix(f, kappa, M0)
    pull = appendix_b_matrix(f, kappa, -M0)
    onset_ok, _ = appendix_b_onset(f, kappa)
    onset_pr, _ = appendix_b_onset(f, kappa, printed=True)
    return (
        Evidence()
        .add("art-jacobian", float(block[0, 1]),
             r"$A_{RT}$ of the first-principles Jacobian ($N = 2$, $M_0 = 1$, $k_D = 0$)", "1/s")
        .add("art-printed", float(pr["A_RT"]), r"$A_{RT}$ as printed in eq:T13a", "1/s")
        .add("art-derived", float(ok["A_RT"]), r"$A_{RT}$ as derived", "1/s")
        .add("atr-jacobian", float(block[1, 0]),
             r"$A_{TR}$ of the first-principles Jacobian", "1/s")
        .add("atr-printed", float(pr["A_TR"]), r"$A_{TR}$ as printed in eq:T13b", "1/s")
        .add("atr-derived", float(ok["A_TR"]), r"$A_{TR}$ as derived", "1/s")
        .add("puller-signs", f"{np.sign(pull['A_RT']):+.0f}, {np.sign(pull['A_TR']):+.0f}",
             r"pullers ($M_0 = -1$): signs of $A_{RT}$, $A_{TR}$")
        .add("onset-derived", float(onset_ok),
             r"onset torque $M_0^\ast$ with the derived entries ($k_D = 0$)")
        .add("onset-printed", float(onset_pr), r"onset torque $M_0^\ast$ with the printed entries")
    )


def _t14_evidence() -> Evidence:
    constants, geometry = sample_helices(128)
    achiral = dict(constants, k_D=0.0 * constants["k_D"])
    r0 = torque_onset_bracket(achiral)
    r = torque_onset_bracket(constants)
    f0, kappa, _ = _ecoli()
    e = torque_onset_bracket(f0.replace(k_D=0.0), kappa)
    fat = torque_onset_bracket(short_thick_helix().replace(k_D=0.0))
    fat_chiral = torque_onset_bracket(short_thick_helix())
    fails = ~r["holds"]
    return (
        Evidence()
        .add("sampled", len(r0["holds"]), "sampled helices")
        .add("kd0-hypotheses", int(r0["theorem"].sum()),
             r"$k_D = 0$: the sign conditions of Section II (negative drag constants) hold")
        .add("kd0-holds", int(r0["holds"].sum()), r"$k_D = 0$: eq:T14 holds")
        .add("kd0-oscillatory", int(r0["oscillatory"].sum()),
             r"$k_D = 0$: the onset is a complex pair (oscillatory)")
        .add("ecoli-oscillatory", bool(e["oscillatory"]),
             r"E. coli helix ($k_D = 0$): the onset is oscillatory")
        .add("fat-oscillatory", bool(fat["oscillatory"]),
             r"short thick helix ($k_D = 0$): the onset is oscillatory")
        .add("rft-holds", int(r["holds"].sum()),
             r"with the RFT $k_D$: eq:T14 holds against the bounds eq:81e1-e2")
        .add("rft-holds-exact", int(r["holds_exact"].sum()),
             r"with the RFT $k_D$: it holds against the first-principles rotation-given rates")
        .add("rft-failures-oscillatory", int(r["oscillatory"][fails].sum()),
             r"with the RFT $k_D$: failures with an oscillatory onset")
        .add("rft-longest-failing", float(geometry["L"][fails].max()) if fails.any() else 0.0,
             r"with the RFT $k_D$: the longest failing helix, $L/R$")
        .add("fat-onset-ratio", float(fat_chiral["omega_star"] / fat_chiral["lower"]),
             r"short thick helix with its RFT $k_D$: "
             r"$\omega_0^\ast/\min\{\omega_{0T},\omega_{0R}\}$")
    )


def _model_i_evidence() -> Evidence:
    f0, kappa, body = _ecoli()
    f = f0.replace(k_D=0.0)
    ev = Evidence()
    for N in (2, 3, 4):
        M0 = 2.0
        Jt = jacobian(Cell.polygon(N, f, kappa, M0=M0, torque_model="axis"))
        Jr = jacobian(Cell.polygon(N, f, kappa, omega0=M0 / abs(f.K_F)))
        a, b = np.sort_complex(np.linalg.eigvals(Jt)), np.sort_complex(np.linalg.eigvals(Jr))
        ev.add(f"n{N}-spectrum-difference", relative_error(a, b),
               rf"$N = {N}$: largest difference of the spectra of model (i) and of the "
               "rotation drive, relative to the largest eigenvalue ($k_D = 0$)")
    N = 4
    mi = model_i_critical_rates(N, f, kappa, body)
    rot = critical_rates(N, f, kappa, body, model="exact")
    on = onset_torques(N, f, kappa, body, model="axis")
    return (
        ev.add("n4-threshold-ratio", float(mi["omega0T"] / np.real(rot["omega0T"])),
               r"$N = 4$: in-plane translation threshold $\omega_{0T}$, model (i) / rotation drive")
        .add("n4-onset-ratio", float(
            abs(on["in_plane"]) / abs(f.K_F) / min(mi["omega0T"], mi["omega0R3"])),
            r"$N = 4$: in-plane onset of model (i) / its closed form")
    )


ERRATA = [
    Erratum(
        key="eq5_9-R3T-zeroth-order",
        where="eq:5.9 (the expansion after it), Eq:ch02",
        kind="approximation",
        summary=r"The expansion after eq:5.9 writes the in-plane coupling as "
        r"$\tilde A_{R3T} = \delta A'_{R3T}$, as if it came from $k_D$ alone.  With the "
        r"matrix Eq:ch02 it is printed with, whose $C_{C1}$ contains "
        r"$\sum_i K_T\cos^2\Theta_i = \tfrac N2 K_T$, it has a second part, proportional to "
        r"$K_T$, which does not vanish as $k_D \to 0$ with $K_T$ held fixed.  Within the "
        r"paper's RFT $K_T = -2k_D$ (see erratum:kD-not-independent), so this part is of order "
        r"$\delta$ too and the printed ordering is self-consistent; it fails for a $K_T$ not "
        r"tied to $k_D$ (a measured $K_T$).",
        printed=r"\tilde A_{R3T} = \delta A'_{R3T}",
        corrected=r"\begin{aligned}\tilde A_{R3T} &= A^{(K_T)}_{R3T} + \delta A'_{R3T},\\ "
        r"A^{(K_T)}_{R3T} &\propto \tfrac N2 K_T = -N k_D\ \text{(RFT)}\end{aligned}",
        consequence=r"Only the normal block is perturbed as the paper describes.  In the "
        r"plane the 'pure rotation' modes translate already through $K_T$ (see "
        r"erratum:eq75-drops-KT-couplings); for the E. coli helix (all constants from RFT) "
        r"the $K_T$ "
        r"part of $\tilde A_{R3T}$ is larger than the part from $k_D$ (evidence), so the "
        r"first-order coefficient $A'_{R3T}$ must include it.",
        evidence=_expansion_evidence,
    ),
    Erratum(
        key="sec5-x-block-hook-rows",
        where=r"Section V, the explicit $4\times4$ system Eq:ch03b+1",
        kind="typo",
        summary=r"The explicit $x$ block is printed symmetric, with the same entries "
        r"$C_{TF1}, D_{TF1}, D_{TR1}, C_{TR1}$ in the hook rows as in the force and torque "
        r"rows; projecting Eq:ch02 on $\tilde\theta_1=\sum_i\theta_i\sin\Theta_i$ multiplies "
        r"the hook-row entries by $\sum_i\sin^2\Theta_i = \tfrac N2$, as eq:151a writes "
        r"$-\tfrac N2 k_T$.",
        printed=r"\begin{pmatrix}C_{TF1} & D_{TR1}\\ D_{TF1} & C_{TR1}\end{pmatrix}"
        r"\ \text{(hook rows)}",
        corrected=r"\tfrac N2\begin{pmatrix}C_{TF1} & D_{TR1}\\ D_{TF1} & C_{TR1}"
        r"\end{pmatrix}\ \text{(hook rows)}",
        consequence=r"Read literally, the block's eigenvalues are grossly wrong for $N = 6$ "
        r"(one of them by nearly its whole size); with the factor $\tfrac N2$ they are those "
        "of the first-principles Jacobian (evidence).  No later result of the paper uses "
        "the literal reading.",
        evidence=_x_block_evidence,
    ),
    Erratum(
        key="sec5-delta-estimate",
        where="Section V, after eq:5.9",
        kind="claim",
        summary=r"The perturbation parameter is estimated as $\delta \sim k_D/k_F \sim "
        r"10^{-2}$ for E. coli (lengths in units of the body radius $R$, so $\delta$ is in "
        r"units of $1/R$).  RFT of the normal E. coli helix (all constants from RFT, "
        r"$R = 1\,\mu\mathrm m$) gives $|k_D/k_F|$ more than ten times smaller (evidence); "
        r"the ratio $k_D/k_T$ the paper also estimates is of the size it says.",
        printed=r"\delta \sim k_D/k_F \sim 10^{-2}",
        corrected=r"\delta = k_D/k_F = -K_T/(2k_F)\ \text{(RFT; value in the evidence)}",
        consequence=r"Chirality is an even smaller correction than the paper says; the "
        r"first-order theory is accurate at the physical $\delta$ (its error falls as "
        r"$\delta^2$).",
        evidence=_delta_evidence,
    ),
    Erratum(
        key="eqT07-KF-for-KT",
        where="eq:T07",
        kind="typo",
        summary=r"The first term of the spin equation eq:T06 is printed with $K_F$; "
        r"$\mathsf{Q}_0\cdot\mathsf{K}^{(0)}_{FT}\cdot\mathsf{R}_i^{-1}\cdot\bm U$ picks the "
        r"axial entry $K_T$ of $\mathsf{K}^{(0)}_{TF}$ (eq:90a1).",
        printed=r"\begin{aligned}&\mathsf{Q}_0\cdot\mathsf{K}^{(0)}_{FT}\cdot"
        r"\mathsf{R}^{-1}_i\cdot\bm{U}\\ &\quad\simeq K_F(\cos\Theta_iU_x+\sin\Theta_i U_y)"
        r"\bm{e}_z\end{aligned}",
        corrected=r"\begin{aligned}&\mathsf{Q}_0\cdot\mathsf{K}^{(0)}_{FT}\cdot"
        r"\mathsf{R}^{-1}_i\cdot\bm{U}\\ &\quad\simeq K_T(\cos\Theta_iU_x+\sin\Theta_i U_y)"
        r"\bm{e}_z\end{aligned}",
        consequence=r"None for $N = 2$ ($U_x = 0$, as the appendix says).  For $N \ge 3$ the "
        r"spin responds to in-plane motion through $K_T$: a flagellum free to spin has the "
        r"axial drag $K_C - K_T^2/K_F$ and no $K_T$ coupling (chapter on torque-driven motors).",
        evidence=_spin_evidence,
    ),
    Erratum(
        key="eqT10a1-motor-sign",
        where="eq:T10a1, eq:T10a2, eq:T10b1, eq:T10b2",
        kind="typo",
        summary=r"The motor terms of the hook rows have the opposite sign to what eq:T05 "
        r"gives with the appendix's own $\mathsf{P}_0\cdot\tilde{\bm M}_{motor}\simeq "
        r"M_0(\theta_i\bm e_y-\phi_i\bm e_x)$.",
        printed=r"\begin{aligned}&\kappa\phi_+ + M_0\theta_+,\ \kappa\theta_+ - M_0\phi_+,\\ "
        r"&\kappa\theta_- - M_0\phi_-,\ \kappa\phi_- + M_0\theta_-\end{aligned}",
        corrected=r"\begin{aligned}&\kappa\phi_+ - M_0\theta_+,\ \kappa\theta_+ + M_0\phi_+,\\ "
        r"&\kappa\theta_- + M_0\phi_-,\ \kappa\phi_- - M_0\theta_-\end{aligned}",
        consequence=r"The $M_0$ parts of $A_{RT}$ and $A_{TR}$ (eq:T13a, eq:T13b) change "
        "sign; their product, and so the stability conclusions, do not.",
        evidence=_t10_evidence,
    ),
    Erratum(
        key="eqT10a2-torque-row",
        where="eq:T10a2",
        kind="typo",
        summary=r"The torque row of eq:T10a2 exchanges $\theta_+$ and $\phi_+$ relative to "
        "eq:81d04 and eq:90b1.",
        printed=r"-\omega_0K_T\phi_+ - \omega_0K_F\theta_+",
        corrected=r"-\omega_0K_T\theta_+ - \omega_0K_F\phi_+",
        consequence=r"Taken literally the diagonal entry $A_R$ would carry $K_F$ instead of "
        r"$K_T$; eq:T12b prints the right $A_R$, so the slip is confined to eq:T10a2 (and the "
        r"$K_T$ of eq:T13a, see erratum:eqT13a-entries).",
        evidence=_t10_evidence,
    ),
    Erratum(
        key="eqT13a-entries",
        where="eq:T13a",
        kind="typo",
        summary=r"$A_{RT}$ is printed with $K_T$ for $K_F$, $|C'_D|$ for $|C'_R|$ and the "
        "motor term with the wrong sign.",
        printed=r"A_{RT}=\Delta_R^{-1}(2\omega_0|K_T(k_T+k_F)|+M_0|C'_D|)",
        corrected=r"\begin{aligned}A_{RT}&=\Delta_R^{-1}(2\omega_0|K_F(k_T+k_F)|-M_0|C'_R|)\\ "
        r"&=\Delta_R^{-1}M_0(C_R+2k_C+2k_T)\end{aligned}",
        consequence=r"$A_{RT}$ is negative for pushers (printed: positive); with the printed "
        r"entries the onset torque of the E. coli helix (all constants from RFT, $k_D = 0$) "
        r"is off by "
        "more than ten percent (evidence).",
        evidence=_t13_evidence,
    ),
    Erratum(
        key="eqT13b-sign",
        where="eq:T13b and the paragraph after it",
        kind="typo",
        summary=r"$A_{TR}$ has the opposite sign; for pullers $A_{RT} > 0$ and $A_{TR} < 0$, "
        r"not '$A_{RT} < 0$ and $A_{TR} > 0$' as the text says.",
        printed=P.latex("eqT13b", lhs="A_{TR}"),
        corrected=P.latex("eqT13b", corrected=True, lhs="A_{TR}"),
        consequence=r"None for the conclusions: $A_{RT}A_{TR}$ keeps its sign (negative for "
        r"either sign of $M_0$), so pullers stay stable and eq:T14 keeps its proof.",
        evidence=_t13_evidence,
    ),
    Erratum(
        key="eqT14-assumptions",
        where="eq:T14",
        kind="claim",
        summary=r"eq:T14 is a theorem for $k_D = 0$.  Its proof needs $K_Tk_T>0$, "
        r"$K_T(k_T+k_F)>0$ and $C_R+2k_C+2k_T<0$, which follow from the convention of "
        r"Section II that every drag constant, $K_T$ and $K_F$ included, is negative; the "
        "appendix uses them without saying so.  The onset is then often a complex pair "
        "(oscillatory), yet inside the bounds.  With the chirality RFT gives a helix "
        r"($k_D = -K_T/2$) the bounds of eq:81e1-e2 fail for strongly chiral, mostly short "
        "and thick, helices; the first-principles rotation-given rates still bound the onset "
        "(evidence).",
        printed=r"\min\{\omega_{0T},\omega_{0R}\}\leq\omega_0^\ast\leq"
        r"\max\{\omega_{0T},\omega_{0R}\}",
        corrected=r"\begin{aligned}&\text{holds for } k_D=0 \text{ (drag constants negative, "
        r"Section II)};\\ &k_D=-K_T/2:\ \text{only with the first-principles rotation-given "
        r"rates}\end{aligned}",
        consequence=r"For the E. coli helix (all constants from RFT) nothing changes (a real "
        "crossing, inside the bounds).  The appendix's 'two critical values of "
        r"$M_0$' merge into one when the onset is oscillatory, which is the common case.",
        evidence=_t14_evidence,
    ),
    Erratum(
        key="appB-model-i-general-N",
        where="Appendix B, Discussion",
        kind="claim",
        summary="'The torque applied along the long axis ... coincides with the "
        r"fixed-rotation case' holds for $N = 2$ only: for $N \ge 3$ the spin rates respond "
        r"to the in-plane motion (eq:T07 with $K_T$) and the in-plane thresholds change.",
        printed=r"\text{model (i)} \equiv \text{rotation-given problem}",
        corrected=r"\begin{aligned}&\text{model (i)} \equiv \text{rotation-given problem "
        r"only for } N=2;\\ &N\ge3:\ C_{D1}\to C_{D1}-\tfrac N2\tfrac{K_T^2}{K_F},\ "
        r"C_{C1}\to k_D\tfrac N2,\\ &\phantom{N\ge3:\ }C_{R1}\to C_{R1}-\tfrac N2 K_F"
        r"\end{aligned}",
        consequence=r"The in-plane translation threshold is lower than that of the rotation "
        r"drive (by about two percent for the E. coli helix, all constants from RFT, $N = 4$, "
        r"$k_D = 0$); the normal block is unchanged, and without chirality model (i) has "
        "pure rotation modes about in-plane axes.",
        evidence=_model_i_evidence,
    ),
]
