"""The approximations a printed result may need beyond its section's model.

An entry of the ledger that holds only under one of these is ``"verified-approx"``;
the pages name the approximation in words (:attr:`Approximation.name`) and link the
erratum that records it.  Plain data, without SymPy: the pages read it from the stored
ledger without deriving anything.
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["APPROXIMATIONS", "Approximation"]


@dataclass(frozen=True)
class Approximation:
    """An approximation a printed result needs beyond its section's model."""

    key: str
    statement: str
    stated: str  # where (and whether) the paper states it
    erratum: str  # the finding of nflag.paper.errata that records it
    name: str  # what the pages call it, in plain words (link text holds no math)


APPROXIMATIONS = {
    "no-couplings": Approximation(
        "no-couplings",
        r"the translation-rotation couplings $C_{C1} = \sum_i K_T\cos^2\Theta_i$, "
        r"$C_{C2} = \sum_i K_T\sin^2\Theta_i$ are dropped from $\mathcal{A}$",
        "stated in Appendix A, justified there by the smallness of $k_D$, which does not "
        "bound $K_T$",
        "eq75-drops-KT-couplings",
        "the translation-rotation couplings dropped",
    ),
    "no-chirality": Approximation(
        "no-chirality",
        r"chirality neglected, $k_D = 0$",
        "not stated in Appendix B (Sections III–IV state it; Section V restores $k_D$)",
        "appB-no-chirality",
        "chirality neglected",
    ),
}
