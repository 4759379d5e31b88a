"""Findings of the equation ledger (:mod:`nflag.paper.ledger`) not registered by a topic module.

Every ``"differs"`` verdict of the ledger names the erratum that records it; most of
those live with their chapter's topic (``two_flagella``, ``general_n``,
``chirality_and_torque``, ...).  This module holds the ones no topic module covers,
each with evidence computed by the ledger's symbolic derivation.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from nflag.compare import relative_error
from nflag.model.cell import Cell
from nflag.model.linear import jacobian
from nflag.paper.errata import Erratum, Evidence
from nflag.paper.errata.frames_and_matrices import ecoli_helix, short_thick_helix
from nflag.paper.ledger import snapshot, verify
from nflag.paper.ledger import symbolic as S
from nflag.paper.ledger.entries import all_entries
from nflag.polygon.closed_form import critical_rates

__all__ = ["ERRATA"]


def _entry(key: str):
    return next(e for e in all_entries() if e.key == key)


def _eq73c_evidence() -> Evidence:
    derived = S.lab_tensors()["A'^T K_TF"]
    # the printed (2,3) and (3,2) entries carry sin where the derivation has cos
    printed_23, printed_32 = -S.k_D * S.s, S.k_D * S.s
    diff = [sp.expand(printed_23 - derived[1, 2]), sp.expand(printed_32 - derived[2, 1])]
    sums = {str(n): [sum(d.subs({S.c: ct, S.s: st}) for ct, st in S.polygon_trig(n))
                     for d in diff] for n in (2, 3, 4, 6)}
    symmetric = (derived + derived.T).applyfunc(S.on_circle)
    result = verify(_entry("eq-73c"))
    product = r"$\mathsf A_i'^T\mathsf K_{TF}^{(i)}$"
    trig = {S.c: r"\cos\Theta_i", S.s: r"\sin\Theta_i"}
    return (
        Evidence()
        .add("ledger-verdict", result.verdict, "verdict of the equation ledger on eq:73c")
        .add("decided-by", result.method, "how the ledger decided it")
        .add("difference-23", f"${sp.latex(sp.factor(diff[0]), symbol_names=trig)}$",
             f"printed $-$ derived, entry (2,3) of {product}")
        .add("difference-32", f"${sp.latex(sp.factor(diff[1]), symbol_names=trig)}$",
             f"printed $-$ derived, entry (3,2) of {product}")
        .add("polygon-sum", float(max(abs(float(v)) for vals in sums.values() for v in vals)),
             r"largest $|\sum_i|$ of the difference over the regular polygon, $N = 2, 3, 4, 6$")
        .add("kd-in-symmetric-part", "yes" if symmetric.has(S.k_D) else "no",
             r"$k_D$ in $\mathsf A_i'^T\mathsf K_{TF}^{(i)} + \mathsf K_{FT}^{(i)}\mathsf A_i'$ "
             r"(the part $\mathsf K_{RR}$ of eq:73a uses)")
    )


def _names_evidence() -> Evidence:
    ev = Evidence()
    for n in (2, 3, 4):
        result = verify(_entry(f"eq-ch02-n-{n}"))
        ev.add(f"verdict-n{n}", result.verdict,
               r"ledger verdict on Eq:ch02 read with $\boldsymbol D_{TR} = \boldsymbol D_{RF}$, "
               rf"$\boldsymbol C_{{TR}} = \boldsymbol C_{{RF}}$, $N = {n}$")
    return ev.add("decided-by", "symbolic", "how the ledger decided it")


def _appendix_b_chirality_evidence() -> Evidence:
    # the stored ledger (the tests keep it equal to a fresh derivation)
    appendix_b = [r for r in snapshot.load() if r.section == "B" and r.approximation]
    ev = (
        Evidence()
        .add("appendix-b-entries", len(appendix_b),
             r"Appendix B entries of the ledger that need $k_D = 0$")
        .add("verified-with-kd0", sum(r.verdict == "verified-approx" for r in appendix_b),
             r"of these, verified only with $k_D = 0$")
        .add("differing-with-kd0", sum(r.verdict == "differs" for r in appendix_b),
             r"of these, differing as printed, whose corrected forms hold with $k_D = 0$")
    )
    helices = {"ecoli": ("E. coli helix (every constant from RFT)", ecoli_helix().flagellum),
               "fat": ("short thick helix", short_thick_helix())}
    for short, (name, f) in helices.items():
        achiral = f.replace(k_D=0.0)
        rates = critical_rates(2, achiral, 1.0)
        M0 = min(rates["omega0T"], rates["omega0R"]) * abs(f.K_F)  # the lower rotation-given onset
        eig = [np.sort_complex(np.linalg.eigvals(jacobian(
            Cell.polygon(2, g, 1.0, M0=M0, torque_model="normal")))) for g in (f, achiral)]
        ev.add(f"{short}-kd-over-kt", f.k_D / f.k_T, f"{name}: $k_D/k_T$ (RFT)")
        ev.add(f"{short}-eigenvalue-shift",
               relative_error(eig[0], eig[1]),
               f"{name}: largest eigenvalue change from $k_D$, relative to the largest "
               r"eigenvalue (model (ii), $N = 2$, $M_0$ at the lower rotation-given onset)")
    return ev


ERRATA = [
    Erratum(
        key="eq73c-cos-entries",
        where="eq:73c (Appendix A)",
        kind="typo",
        summary=r"Two chiral entries of $\mathsf{A}_i'^T\cdot\mathsf{K}_{TF}^{(i)}$ are printed "
        r"with $\sin\Theta_i$; the product of eq:72b and "
        r"$\mathsf{A}'_i = -[\bm{x}^{(i)}]_\times$ has $\cos\Theta_i$ there: the $k_D$ part of "
        r"the product is $k_D[\bm{e}^{(i)}]_\times$.",
        printed=r"\begin{aligned}\left(\mathsf{A}_i'^T\mathsf{K}_{TF}^{(i)}\right)_{23} &= "
        r"-k_D\sin\Theta_i,\\ \left(\mathsf{A}_i'^T\mathsf{K}_{TF}^{(i)}\right)_{32} &= "
        r"k_D\sin\Theta_i\end{aligned}",
        corrected=r"\begin{aligned}\left(\mathsf{A}_i'^T\mathsf{K}_{TF}^{(i)}\right)_{23} &= "
        r"-k_D\cos\Theta_i,\\ \left(\mathsf{A}_i'^T\mathsf{K}_{TF}^{(i)}\right)_{32} &= "
        r"k_D\cos\Theta_i\end{aligned}",
        consequence=r"Nothing downstream: $\mathsf K_{RR}$ (eq:73a) needs only the symmetric "
        r"part $\mathsf A_i'^T\mathsf K_{TF}^{(i)} + \mathsf K_{FT}^{(i)}\mathsf A_i' = "
        r"2k_T(\mathsf 1 - \boldsymbol e^{(i)}\boldsymbol e^{(i)})$, from which $k_D$ drops out "
        "entry by entry, and the printed entries would vanish on summing over the polygon "
        "anyway.",
        evidence=_eq73c_evidence,
    ),
    Erratum(
        key="eqch02-vector-names",
        where=r"Eq:ch02 and the $4\times4$ system Eq:ch03b+1",
        kind="typo",
        summary=r"The chiral matrix uses vectors $\bm{D}_{TRj}$ and $\bm{C}_{TRj}$ that are "
        r"never defined; Eq:ch03a+1-Eq:ch03b define $\bm{D}_{RFj}$ and eq:76d+1-eq:76d+3 "
        r"$\bm{C}_{RFj}$, and with that reading Eq:ch02 is the first-principles matrix "
        "entry by entry.",
        printed=r"\bm{D}_{TRj},\ \bm{C}_{TRj}",
        corrected=r"\bm{D}_{RFj},\ \bm{C}_{RFj}",
        consequence="None: a naming slip (the torque-flagellum couplings written with the "
        r"subscript $TR$ of the rigid-body block).",
        evidence=_names_evidence,
    ),
    Erratum(
        key="appB-no-chirality",
        where="Appendix B (eq:T10a1 to eq:T14)",
        kind="assumption",
        summary=r"The torque-driven blocks and rates of Appendix B are those of $k_D = 0$: "
        r"with the chirality of a helix the $y$ and $z$ pairs of eq:T10a1-eq:T10b2 couple into "
        r"$4\times4$ systems.  Sections III and IV state $k_D = 0$ and Section V restores it; "
        "Appendix B ('as in the main text') does not say which it takes.",
        printed=r"\text{eq:T10a1 to eq:T13b, with no } k_D",
        corrected=r"\text{eq:T10a1 to eq:T13b hold for } k_D = 0\ \text{(rods); a helix has }"
        r"\ k_D = -K_T/2",
        consequence=r"For the E. coli helix (all constants from RFT) the chirality shifts the "
        "eigenvalues by a small fraction of the largest (evidence); for short thick helices "
        "it is what moves the onset out of the bounds of eq:T14 (see erratum:eqT14-assumptions).",
        evidence=_appendix_b_chirality_evidence,
    ),
]
