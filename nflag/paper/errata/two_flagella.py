"""Findings about the matrix eq:75 as printed and the two-flagella problem (Section 3).

(That the lowest threshold is not the fastest growth at the motor rate is the finding
``fastest-mode-at-motor-rate`` of :mod:`nflag.paper.errata.ecoli`; chapter 03 shows it for
N = 2.)

The evidence uses the ``ecoli-complete`` preset (time unit 1 s) with the chirality
dropped, :math:`k_D = 0`, as Sections 3-4 do; for :math:`N = 2` its constants give the
same critical rates as ``ecoli-paper`` (:math:`K_C` does not enter when :math:`N = 2`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from nflag.compare import relative_error
from nflag.model.cell import Cell
from nflag.model.linear import (
    jacobian,
    jacobian_from_system,
    linear_system,
    printed_matrix,
    printed_rhs,
)
from nflag.paper.errata import Erratum, Evidence
from nflag.paper.ledger import printed as P
from nflag.paper.numbering import name
from nflag.paper.two_flagella import block_modes, growth_rates_printed
from nflag.physical import presets
from nflag.polygon.closed_form import critical_rates

__all__ = ["ERRATA"]


#: The motor rate of the Discussion ("nu ~ 100 Hz"), in Hz.
OPERATING_FREQUENCY = 100.0


def _ecoli() -> tuple[Any, float]:
    p = presets.get("ecoli-complete").nondimensional()
    return p.flagellum.replace(k_D=0.0), p.kappa


def _determinant_evidence() -> Evidence:
    f, kappa = _ecoli()
    omega0 = 2 * math.pi * OPERATING_FREQUENCY
    printed = growth_rates_printed(f, kappa, omega0, determinant="printed")
    corrected = growth_rates_printed(f, kappa, omega0, determinant="corrected")
    at_rest = growth_rates_printed(f, kappa, 0.0, determinant="printed")
    dense = {m.axis: m.eigenvalue for m in block_modes(Cell.polygon(2, f, kappa, omega0=omega0))
             if m.name == "A_T"}
    eig = np.linalg.eigvals(jacobian(Cell.polygon(2, f, kappa, omega0=omega0)))
    return (
        Evidence()
        .add("printed-delta-d", float(printed["Delta_D"]),
             r"$\Delta_D$ as printed in eq:81d2a, $C_D'k_F - 2k_F^2$ ($N = 2$)")
        .add("block-delta-d", float(corrected["Delta_D"]),
             r"$\Delta_D = \det$ of eq:81d01, $C_D'k_F - 2k_T^2$")
        .add("printed-at", float(printed["A_T"]),
             r"$A_T$ at $\nu_0 = 100$ Hz with the printed $\Delta_D$", "1/s")
        .add("block-at", float(corrected["A_T"]),
             r"$A_T$ at $\nu_0 = 100$ Hz with $\Delta_D = \det$ eq:81d01", "1/s")
        .add("jacobian-at", float(dense["z"]),
             r"$A_T$ at $\nu_0 = 100$ Hz, eigenvalue of the first-principles Jacobian", "1/s")
        .add("printed-at-distance", float(np.abs(eig - printed["A_T"]).min() / abs(printed["A_T"])),
             r"distance of the printed $A_T$ to the nearest first-principles eigenvalue, relative")
        .add("printed-at-rest", float(at_rest["A_T"]),
             r"$A_T$ of the cell at rest ($\omega_0 = 0$) with the printed $\Delta_D$", "1/s")
    )


def _ctf1_evidence() -> Evidence:
    f, kappa = _ecoli()
    N = 6
    rates = critical_rates(N, f, kappa)
    omega0 = 2.0 * float(rates["omega0T3"])
    read = printed_matrix(N, f)
    literal = read.copy()
    # C_TF1 sits in row 0 (force x) and column 0 (hook theta rows); its last entry is
    # printed with the opposite sign, -k_T * (-sin Theta_N).
    literal[0, 6 + N - 1] *= -1.0
    literal[6 + N - 1, 0] *= -1.0
    first = linear_system(Cell.polygon(N, f, kappa, omega0=omega0)).A
    rhs = printed_rhs(N, f, kappa, omega0)
    ev_read = np.sort_complex(np.linalg.eigvals(jacobian_from_system(read, rhs)))
    ev_lit = np.sort_complex(np.linalg.eigvals(jacobian_from_system(literal, rhs)))
    hook = kappa / f.k_F

    def at_hook(ev) -> int:
        return int(np.sum(np.abs(ev - hook) < 1e-9 * np.abs(ev).max()))

    return (
        Evidence()
        .add("last-entry", float(abs(read[0, 6 + N - 1])),
             r"$|$last entry of $\boldsymbol C_{TF1}|$ read as $-k_T\sin\Theta_N$, $N = 6$")
        .add("read-difference", float(np.abs(first[0, 6:6 + N] - read[0, 6:6 + N]).max()),
             r"largest $|$first principles $-$ eq:75$|$ in the entries of $\boldsymbol C_{TF1}$, "
             "as read")
        .add("literal-difference", float(np.abs(first[0, 6:6 + N] - literal[0, 6:6 + N]).max()),
             r"the same, eq:75 taken literally")
        .add("read-hook-eigenvalues", at_hook(ev_read),
             rf"eigenvalues at $\kappa/k_F$, as read ({name('T2')}: $2N - 6 = 6$)")
        .add("literal-hook-eigenvalues", at_hook(ev_lit),
             r"eigenvalues at $\kappa/k_F$, literal")
        .add("literal-shift", relative_error(ev_lit, ev_read),
             r"largest eigenvalue shift, literal vs read, relative to the largest eigenvalue")
    )


ERRATA = [
    Erratum(
        key="eq81d2a-determinant",
        where="eq:81d2a",
        kind="typo",
        summary="The determinant of the translation block is printed as "
        r"$\Delta_D = C_D'k_F - 2k_F^2$; the determinant of eq:81d01, which the growth rate "
        r"$A_T$ divides by, is $C_D'k_F - 2k_T^2$.",
        printed=P.latex("eq81d2_determinants", part=0, lhs=r"\Delta_D"),
        corrected=P.latex("eq81d2_determinants", part=0, corrected=True, lhs=r"\Delta_D"),
        consequence=r"With the printed form $\Delta_D$ is negative for long flagella "
        r"($L$ of a few body radii $R$ and more, E. coli included), which would make the "
        r"translation mode unstable at rest and stable above $\omega_{0T}$; with the corrected "
        r"form $A_T$ is the eigenvalue of the first-principles Jacobian (evidence: the cell "
        r"with its physics complete, $k_D = 0$, $N = 2$) and the critical rate eq:81e1, which has "
        r"only the numerator, is unchanged.",
        evidence=_determinant_evidence,
    ),
    Erratum(
        key="eq75-CTF1-last-entry",
        where="eq:76d+1, a vector of the matrix eq:75",
        kind="typo",
        summary=r"The entry list of $\bm{C}_{TF1}$ is printed as "
        r"$-k_T(\sin\Theta_1,\cdots,-\sin\Theta_N)^T$; every entry is $-k_T\sin\Theta_i$, as "
        "Appendix A (eq:72b) and the first-principles linearisation give.",
        printed=r"\bm{C}_{TF1} = -k_T(\sin\Theta_1,\cdots,-\sin\Theta_N)^T",
        corrected=r"\bm{C}_{TF1} = -k_T(\sin\Theta_1,\cdots,\sin\Theta_N)^T",
        consequence=r"None for $N = 2$ ($\sin\Theta_2 = 0$).  For $N \ge 3$ the literal "
        "reading would change the rigid-body eigenvalues (by tens of percent for $N = 6$, "
        "evidence); every result of the paper uses the intended entries.",
        evidence=_ctf1_evidence,
    ),
]
