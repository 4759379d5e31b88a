"""Established differences between the paper and the executed mathematics.

Each finding is an :class:`Erratum`: where it is in the paper (an equation label or a
section), what is printed, what the verified statement is, which assumption or typo
separates them, what it changes downstream, and an ``evidence`` function that
*computes* the numbers that establish it (so that the book's Errata page shows
executed values, never typed ones).  Findings live in topic modules of this package
(``frames_and_matrices``, ...); :func:`registry` collects them all, and every key is
unique.

Kinds:

* ``"typo"``: the printed expression is not what the paper's own derivation gives;
* ``"approximation"``: the printed result holds under an approximation the paper does
  not state (or states elsewhere) -- the evidence shows the size of the difference;
* ``"assumption"``: a printed number needs an unstated modelling assumption;
* ``"claim"``: a statement in the prose that the executed evidence qualifies.
"""

from __future__ import annotations

import importlib
import pkgutil
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Literal

__all__ = ["Erratum", "registry"]

Kind = Literal["typo", "approximation", "assumption", "claim"]


@dataclass(frozen=True)
class Erratum:
    """One finding.

    ``printed`` and ``corrected`` are LaTeX (math mode without delimiters) or short
    prose; ``evidence()`` returns named numbers (floats, or short strings) computed by
    nflag; ``consequence`` says what changes downstream (a number, the sense of a
    rotation, nothing).
    """

    key: str
    where: str
    kind: Kind
    summary: str
    printed: str
    corrected: str
    consequence: str
    evidence: Callable[[], dict[str, Any]] = field(repr=False, compare=False)
    reference: str = ""

    def __post_init__(self) -> None:
        if self.kind not in ("typo", "approximation", "assumption", "claim"):
            raise ValueError(f"unknown erratum kind {self.kind!r}")


def registry() -> list[Erratum]:
    """All findings of every topic module, sorted by key (keys are unique)."""
    found: dict[str, Erratum] = {}
    for info in pkgutil.iter_modules(__path__, __name__ + "."):
        module = importlib.import_module(info.name)
        for entry in getattr(module, "ERRATA", ()):
            if entry.key in found:
                raise ValueError(f"duplicate erratum key {entry.key!r} in {info.name}")
            found[entry.key] = entry
    return [found[k] for k in sorted(found)]
