r"""The record of one decided ledger entry, as the book's pages show it, and its markdown.

Plain data (strings and floats), without SymPy: :mod:`nflag.paper.ledger.render` makes
records from a decided ledger, :mod:`nflag.paper.ledger.snapshot` stores and loads them,
and the Verification and Errata pages read them without deriving anything.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

__all__ = ["Record", "for_mathjax", "table_cell"]


def for_mathjax(text: str) -> str:
    r"""LaTeX as MathJax reads it: the paper's ``\bm`` is MathJax's ``\boldsymbol``.

    Parameters
    ----------
    text : str
        LaTeX, or markdown with inline math (``$...$``).

    Returns
    -------
    str
        ``text`` with every ``\bm{`` replaced by ``\boldsymbol{``; nothing else changes
        (a ``\bm`` without a brace is left as it is).
    """
    return text.replace(r"\bm{", r"\boldsymbol{")


def table_cell(text: str) -> str:
    r"""Markdown with ``$...$`` math made safe for a table cell.

    Outside math, markdown's specials are escaped; inside, a bar ``|`` (which would end
    the cell) becomes ``\vert``.

    Parameters
    ----------
    text : str
        Markdown with inline math between single dollars (``$...$``); every ``$`` is
        taken as a delimiter (there is no escaped dollar).

    Returns
    -------
    str
        The text for one cell of a markdown table: :func:`for_mathjax` applied, then
        outside math each of ``\ * _ < ` |`` escaped with a backslash, and inside math
        each ``|`` written ``\vert`` followed by a space; the dollars are kept.
    """
    parts = for_mathjax(text).split("$")
    for k, part in enumerate(parts):
        if k % 2:
            parts[k] = part.replace("|", r"\vert ")
        else:
            for special in ("\\", "*", "_", "<", "`", "|"):
                part = part.replace(special, "\\" + special)
            parts[k] = part
    return "$".join(parts)


@dataclass(frozen=True)
class Record:
    """What the pages show of one decided entry (plain data: strings, floats)."""

    key: str
    #: The entry's kind (:data:`nflag.paper.ledger.entries.Kind`): a "claim" shows obligations.
    kind: str
    anchor: str
    label: str
    part: str
    title: str
    section: str
    model: str
    approximation: str
    approximation_statement: str
    approximation_stated: str
    verdict: str
    method: str
    residual: float | None
    printed: str
    derived: str
    corrected: str
    difference: str
    exact_difference: str
    reading: str
    note: str
    errata: tuple[str, ...]
    #: Where each of ``errata`` is in the paper (its ``where``, as registry text), so
    #: that a page links an erratum by name without building the errata registry
    #: (whose printed forms need SymPy).
    errata_where: tuple[str, ...]
    used_in: tuple[str, ...]

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Record:
        data = dict(data)
        data["errata"] = tuple(data["errata"])
        data["errata_where"] = tuple(data["errata_where"])
        data["used_in"] = tuple(data["used_in"])
        return cls(**data)
