"""Deciding the ledger: each printed form against its derivation.

:func:`verify` decides one entry, :func:`ledger` all of them; the verdicts and methods
are described in :mod:`nflag.paper.ledger`.
"""

from __future__ import annotations

import time
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from typing import Any

from nflag.paper.ledger.check import Claim, Sampler, compare, prove
from nflag.paper.ledger.entries import Entry, all_entries

__all__ = ["VERDICTS", "LedgerError", "Result", "ledger", "verify"]

VERDICTS = ("verified", "verified-approx", "differs")


class LedgerError(RuntimeError):
    """An entry cannot be decided consistently (e.g. its corrected form is wrong too)."""


@dataclass(frozen=True, eq=False)
class Result:
    """The decision on one entry and the forms it was made on.

    ``derived`` is the derivation the verdict refers to (with the approximation for
    ``"verified-approx"`` and ``"differs"`` when the entry has one) and ``context`` the
    values given to the printed named quantities; for claims, ``printed`` and
    ``corrected`` are :class:`~nflag.paper.ledger.check.Claim` objects and ``derived`` is
    ``None``.  ``residual`` is the largest relative numerical difference seen (the size
    of a difference, or the round-off of a numerical confirmation).
    """

    entry: Entry
    verdict: str
    method: str
    residual: float | None
    seconds: float
    printed: Any
    derived: Any
    corrected: Any
    context: Mapping
    exact: Any = None

    @property
    def key(self) -> str:
        return self.entry.key


def _sampler(entry: Entry, seed: int) -> Sampler:
    return Sampler(seed=seed, N_values=entry.N_values, domain=entry.domain)


def verify(entry: Entry, *, points: int = 3, seed: int = 20190403) -> Result:
    """Decide one entry: compare its printed form with its derivation.

    Parameters
    ----------
    entry : Entry
        The equation (or named quantity) to decide.
    points : int
        Random admissible parameter sets used wherever SymPy does not settle a component.
    seed : int
        Seed of those parameter sets (the decision is reproducible).

    Returns
    -------
    Result
        ``"verified"`` if the printed form equals the derivation within the section's
        model; else ``"verified-approx"`` if it does under the entry's approximation; else
        ``"differs"``, with the corrected form checked against the derivation.

    Raises
    ------
    LedgerError
        If the printed form differs and no corrected form is given, or the corrected form
        does not equal the derivation either.
    """
    start = time.perf_counter()
    if entry.kind == "claim":
        return _verify_claim(entry, points, seed, start)
    constraints = entry.constraints
    printed = entry.printed()
    exact = entry.derived(False) if entry.derived else None
    ctx0 = dict(entry.context(False)) if entry.context else {}
    outcome = None
    if exact is not None:
        # With an approximation to fall back on, the exact model usually fails: one
        # clearly nonzero number settles that without the symbolic work.
        outcome = compare(printed, exact, context=ctx0, constraints=constraints,
                          sampler=_sampler(entry, seed), points=points,
                          quick_reject=bool(entry.approximation))
        if outcome.holds:
            return Result(entry, "verified", outcome.method, outcome.residual,
                          time.perf_counter() - start, printed, exact, None, ctx0, exact)
    target, ctx = exact, ctx0
    if entry.approximation:
        target = entry.derived(True)
        ctx = dict(entry.context(True)) if entry.context else {}
        outcome = compare(printed, target, context=ctx, constraints=constraints,
                          sampler=_sampler(entry, seed), points=points)
        if outcome.holds:
            return Result(entry, "verified-approx", outcome.method, outcome.residual,
                          time.perf_counter() - start, printed, target, None, ctx, exact)
    if outcome is None or target is None:
        raise LedgerError(f"{entry.key}: nothing to compare the printed form with")
    if entry.corrected is None:
        raise LedgerError(f"{entry.key}: the printed form differs and no corrected form is given")
    corrected = entry.corrected()
    check = compare(corrected, target, context=ctx, constraints=constraints,
                    sampler=_sampler(entry, seed), points=points)
    if not check.holds:
        raise LedgerError(f"{entry.key}: the corrected form does not equal the derivation")
    return Result(entry, "differs", outcome.method, outcome.residual,
                  time.perf_counter() - start, printed, target, corrected, ctx, exact)


def _verify_claim(entry: Entry, points: int, seed: int, start: float) -> Result:
    def run(claim: Claim | None):
        if claim is None:
            return None
        return prove(claim, constraints=entry.constraints, sampler=_sampler(entry, seed),
                     points=points)

    exact = entry.printed(False)
    outcome = run(exact)
    if outcome is not None and outcome.holds:
        return Result(entry, "verified", outcome.method, outcome.residual,
                      time.perf_counter() - start, exact, None, None, {}, exact)
    claim = exact
    if entry.approximation:
        claim = entry.printed(True)
        outcome = run(claim)
        if outcome is not None and outcome.holds:
            return Result(entry, "verified-approx", outcome.method, outcome.residual,
                          time.perf_counter() - start, claim, None, None, {}, exact)
    if outcome is None:
        raise LedgerError(f"{entry.key}: the claim has no obligations to check")
    if entry.corrected is None:
        raise LedgerError(f"{entry.key}: the claim fails and no corrected statement is given")
    corrected = entry.corrected(bool(entry.approximation))
    check = run(corrected)
    if check is None or not check.holds:
        raise LedgerError(f"{entry.key}: the corrected statement does not hold either")
    return Result(entry, "differs", outcome.method, outcome.residual,
                  time.perf_counter() - start, claim, None, corrected, {}, exact)


@cache
def ledger(points: int = 3, seed: int = 20190403) -> tuple[Result, ...]:
    """Decide every entry of :func:`~nflag.paper.ledger.entries.all_entries`, in the paper's order.

    Parameters
    ----------
    points, seed : int
        As for :func:`verify`.

    Returns
    -------
    tuple of Result
        One per entry; cached per process for the same arguments.
    """
    return tuple(verify(e, points=points, seed=seed) for e in all_entries())
