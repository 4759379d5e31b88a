r"""The Errata page: the registry's findings as MyST markdown, with their evidence.

Each finding is shown as the reader needs it (:func:`finding`): where it is, what kind it
is, the printed and the corrected form side by side, what it changes, the evidence values
computed for the page (folded) and the verdicts of the equation ledger on the equations
it names.  Findings stand in the paper's order (:func:`in_paper_order`); the ledger's
differences that no finding records (:func:`unrecorded`) and its readings of the print
(:func:`readings`) close the page.  Equations are named by the numbers the paper prints
(:func:`nflag.paper.numbering.cite`), evidence values by the book's number rule
(:func:`nflag.plot.numbers.number_text`).
"""

from __future__ import annotations

import numbers
from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np

from nflag.paper.errata import Erratum, Evidence, reader_text
from nflag.paper.ledger.page import display_math, ref
from nflag.paper.ledger.record import Record, for_mathjax, table_cell
from nflag.paper.numbering import cite
from nflag.plot.numbers import number_text

__all__ = ["VERDICT_WORDS", "evidence_table", "evidence_value", "finding", "in_paper_order",
           "readings", "text", "unrecorded", "unrecorded_list"]

#: The ledger's verdicts as the page words them.
VERDICT_WORDS = {"verified": "verified", "verified-approx": "verified under an approximation",
                 "differs": "differs"}

#: More ledger entries than this under one finding are folded, as its evidence is.
_FOLD_ENTRIES = 4


def text(s: str) -> str:
    """Registry prose as the reader sees it: printed equation numbers, links between
    findings, math for MathJax.

    Parameters
    ----------
    s : str
        A registry text (``where``, ``summary``, ``consequence``, ``reference``).

    Returns
    -------
    str
        MyST markdown.
    """
    return for_mathjax(reader_text(s))


def in_paper_order(errata: Sequence[Erratum], records: Sequence[Record]) -> list[Erratum]:
    """The findings in the paper's order: by the first ledger entry that names them (the
    ledger is in the paper's order), then those no entry names; ties by key.

    Parameters
    ----------
    errata : sequence of Erratum
        The findings (:func:`nflag.paper.errata.registry`).
    records : sequence of Record
        The ledger's stored records (:func:`nflag.paper.ledger.snapshot.load`).

    Returns
    -------
    list of Erratum
        A new list of the same findings.
    """
    first: dict[str, int] = {}
    for position, r in enumerate(records):
        for key in r.errata:
            first.setdefault(key, position)
    return sorted(errata, key=lambda e: (first.get(e.key, len(records)), e.key))


def evidence_value(value: Any, digits: int, unit: str = "") -> str:
    r"""One evidence value as text: numbers by the book's rule, booleans (Python or numpy)
    as yes/no.

    Parameters
    ----------
    value : bool, int, float, complex or str
        The value.
    digits : int
        Significant digits of a non-integer number (:math:`\ge 1`).
    unit : str, optional
        The unit of a real number (code spelling, :func:`~nflag.plot.numbers.unit_text`);
        booleans, complex numbers and text are shown without one.

    Returns
    -------
    str
        ``"yes"``/``"no"``, ``"a + bi"`` (both parts by the number rule, a true minus
        sign), a number with its unit, or ``str(value)`` for anything else.
    """
    if isinstance(value, bool | np.bool_):
        return "yes" if value else "no"
    if isinstance(value, complex):
        real = number_text(value.real, digits)
        imag = number_text(abs(value.imag), digits)
        return f"{real} {'+' if value.imag >= 0 else '−'} {imag}i"
    if isinstance(value, numbers.Real):
        return number_text(value, digits, unit)
    return str(value)


def evidence_table(evidence: Evidence, digits: int) -> str:
    r"""The evidence of one finding as a two-column table: label, and value with its unit
    (a real number's; booleans, complex numbers and text are shown without one).

    Parameters
    ----------
    evidence : Evidence
        What the finding's ``evidence()`` computed.
    digits : int
        Significant digits of a non-integer value (:math:`\ge 1`).

    Returns
    -------
    str
        A markdown table, one row per value in the order the evidence was added.
    """
    rows = ["| quantity | value |", "|:---|---:|"]
    for r in evidence.records():
        shown = evidence_value(r.value, digits, r.unit)
        rows.append(f"| {table_cell(cite(r.label))} | {table_cell(shown)} |")
    return "\n".join(rows)


def _form(s: str) -> str:
    """A printed or corrected form: display math if it is LaTeX, else registry prose."""
    return display_math(s) if "\\" in s or "_" in s or "^" in s else text(s)


def _ledger_lines(key: str, records: Sequence[Record]) -> list[str]:
    users = [r for r in records if key in r.errata]
    if not users:
        return []
    lines = [f"* {ref(r)}: {VERDICT_WORDS[r.verdict]} ({r.method})" for r in users]
    if len(lines) > _FOLD_ENTRIES:
        return [f":::{{dropdown}} Equation ledger ({len(lines)} entries)", *lines, ":::", ""]
    return ["Equation ledger:", "", *lines, ""]


def finding(erratum: Erratum, evidence: Evidence, records: Sequence[Record],
            digits: int) -> str:
    r"""One finding's section of the page, under the anchor ``erratum-KEY``.

    Parameters
    ----------
    erratum : Erratum
        The finding.
    evidence : Evidence
        Its evidence, computed once by the caller (``erratum.evidence()``).
    records : sequence of Record
        The ledger's stored records, for the verdicts on the equations it names.
    digits : int
        Significant digits of the evidence values (:math:`\ge 1`).

    Returns
    -------
    str
        MyST markdown: a rubric, the kind and summary, the printed and corrected forms
        as two cards, the consequence, the evidence table in a dropdown, the ledger's
        verdicts (folded beyond four entries) and the reference, if any.
    """
    out = [f"(erratum-{erratum.key})=", f"```{{rubric}} {text(erratum.where)}", "```", "",
           f"*{erratum.kind}.*  {text(erratum.summary)}", "",
           "::::{grid} 1 1 2 2", ":gutter: 2", "",
           ":::{grid-item-card} Printed", _form(erratum.printed), ":::", "",
           ":::{grid-item-card} Corrected", _form(erratum.corrected), ":::",
           "::::", "",
           f"**What it changes.** {text(erratum.consequence)}", "",
           f":::{{dropdown}} Evidence ({len(evidence)} values, computed for this page)",
           evidence_table(evidence, digits), ":::", ""]
    out += _ledger_lines(erratum.key, records)
    if erratum.reference:
        out += [f"Reference: {text(erratum.reference)}", ""]
    return "\n".join(out)


def unrecorded(records: Sequence[Record], errata: Iterable[Erratum]) -> list[Record]:
    """The ledger entries that differ from the derivation but name no known finding.

    Parameters
    ----------
    records : sequence of Record
        The ledger's stored records.
    errata : iterable of Erratum
        The findings.

    Returns
    -------
    list of Record
        In the ledger's order; empty when the registry records every difference.
    """
    keys = {e.key for e in errata}
    return [r for r in records if r.verdict == "differs" and not set(r.errata) & keys]


def unrecorded_list(unrecorded_records: Sequence[Record]) -> str:
    """The page's list of :func:`unrecorded` entries, or the sentence that there are none.

    Parameters
    ----------
    unrecorded_records : sequence of Record
        What :func:`unrecorded` returned.

    Returns
    -------
    str
        MyST markdown.
    """
    if not unrecorded_records:
        return "None: every difference the ledger finds is a finding above."
    return "\n".join(f"* {ref(r)}: {for_mathjax(cite(r.title))}" for r in unrecorded_records)


def readings(records: Sequence[Record]) -> tuple[int, str]:
    """The ledger's readings of the print (an unbalanced bracket, an undefined name).

    Parameters
    ----------
    records : sequence of Record
        The ledger's stored records.

    Returns
    -------
    count : int
        How many entries state a reading.
    markdown : str
        One line per such entry, in the ledger's order.
    """
    read = [r for r in records if r.reading]
    return len(read), "\n".join(f"* {ref(r)}: {for_mathjax(cite(r.reading))}" for r in read)
