"""Established differences between the paper and the executed mathematics.

Each finding is an :class:`Erratum`: where it is in the paper (an equation label or a
section), what is printed, what the verified statement is, which assumption or typo
separates them, what it changes downstream, and an ``evidence`` function that
*computes* the numbers that establish it (so that the book's Errata page shows
executed values, never typed ones).  Findings live in topic modules of this package
(``frames_and_matrices``, ...); :func:`registry` collects them all, and every key is
unique.

Registry text (``where``, ``summary``, ``consequence``, evidence labels) is written with
the paper's LaTeX labels (``eq:75``) and refers to another finding as
``erratum:KEY``; :func:`reader_text` turns both into what a reader sees: the printed
equation numbers and a link to the finding.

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
import re
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass, field
from typing import Any, Literal, get_args

__all__ = ["Erratum", "Evidence", "EvidenceValue", "link_text", "reader_text", "registry"]

Kind = Literal["typo", "approximation", "assumption", "claim"]


#: A stable evidence id: lower-case words joined by hyphens (``printed-axis-error``).
_ID = re.compile(r"[a-z0-9]+(-[a-z0-9]+)*")


@dataclass(frozen=True)
class EvidenceValue:
    r"""One executed number of an erratum's evidence.

    ``label`` is what the reader sees: prose with inline math (``$...$``) and the
    paper's equation labels (``eq:75``), which :func:`nflag.paper.numbering.cite`
    turns into the printed numbers when the page is rendered; ``unit`` is an SI
    symbol (``"1/s"``, ``"Hz"``) or ``""`` for a pure number (every length in units
    of the body radius :math:`R`, every time in seconds unless the label says so).
    """

    id: str
    value: Any
    label: str
    unit: str = ""


class Evidence(Mapping[str, Any]):
    """The evidence of one erratum: values under short stable ids, each with its label.

    ``ev[id]`` is the value (a float, int, bool or short string) so that chapters look a
    number up by its id; :meth:`record` gives the typed :class:`EvidenceValue` (label and
    unit) for the Errata page's table.
    """

    def __init__(self) -> None:
        self._items: dict[str, EvidenceValue] = {}

    def add(self, id: str, value: Any, label: str, unit: str = "") -> Evidence:
        """Record ``value`` under ``id`` (unique within this erratum) with its ``label``."""
        if not _ID.fullmatch(id):
            raise ValueError(f"evidence id {id!r} must be lower-case words joined by '-'")
        if id in self._items:
            raise ValueError(f"duplicate evidence id {id!r}")
        self._items[id] = EvidenceValue(id, value, label, unit)
        return self

    def __or__(self, other: Evidence) -> Evidence:
        out = Evidence()
        for r in (*self.records(), *other.records()):
            out.add(r.id, r.value, r.label, r.unit)
        return out

    def __getitem__(self, id: str) -> Any:
        try:
            return self._items[id].value
        except KeyError:
            raise KeyError(f"no evidence {id!r}; known: {', '.join(self._items)}") from None

    def __iter__(self) -> Iterator[str]:
        return iter(self._items)

    def __len__(self) -> int:
        return len(self._items)

    def record(self, id: str) -> EvidenceValue:
        """The typed record (value, label, unit) of ``id``."""
        return self._items[id]

    def records(self) -> list[EvidenceValue]:
        """Every record, in the order the evidence computed them."""
        return list(self._items.values())


@dataclass(frozen=True)
class Erratum:
    """One finding.

    ``printed`` and ``corrected`` are LaTeX (math mode without delimiters) or short
    prose; ``evidence()`` returns the :class:`Evidence` computed by nflag (values
    under short ids, each with a reader-facing label); ``consequence`` says what
    changes downstream (a number, the sense of a rotation, nothing).
    """

    key: str
    where: str
    kind: Kind
    summary: str
    printed: str
    corrected: str
    consequence: str
    evidence: Callable[[], Evidence] = field(repr=False, compare=False)
    reference: str = ""

    def __post_init__(self) -> None:
        if self.kind not in get_args(Kind):
            raise ValueError(f"unknown erratum kind {self.kind!r}")


def registry() -> list[Erratum]:
    """All findings of every topic module, sorted by key (keys are unique).

    The topic modules are the submodules of this package, each imported on the first
    call; a module contributes its ``ERRATA`` (a sequence of :class:`Erratum`), a module
    without one nothing.

    Returns
    -------
    list of Erratum
        Every finding of every topic module, sorted by :attr:`Erratum.key`; a new list
        each call (the :class:`Erratum` objects themselves are shared and frozen).

    Raises
    ------
    ValueError
        If two findings have the same key.
    """
    found: dict[str, Erratum] = {}
    for info in pkgutil.iter_modules(__path__, __name__ + "."):
        module = importlib.import_module(info.name)
        for entry in getattr(module, "ERRATA", ()):
            if entry.key in found:
                raise ValueError(f"duplicate erratum key {entry.key!r} in {info.name}")
            found[entry.key] = entry
    return [found[k] for k in sorted(found)]


#: ``erratum:KEY`` in registry text: a reference to another finding.
_ERRATUM_REF = re.compile(r"erratum:([A-Za-z0-9_-]*[A-Za-z0-9])")


#: An equation number in parentheses right after an opening one: "(eq:72b)" -> "((88))".
_NESTED = re.compile(r"\((\(\d+[a-z]?\)(?:(?:, | and | to |–)\(\d+[a-z]?\))*)(?=[ ,;)])")


def _parenthesised(text: str) -> str:
    """ "((88))" as "(eq. (88))", "((108), (109))" as "(eqs. (108), (109))"."""
    return _NESTED.sub(lambda m: f"(eq{'s' if m.group(1).count('(') > 1 else ''}. "
                       f"{m.group(1)}", text)


def link_text(where: str) -> str:
    r"""``where`` as the text of a link (which cannot hold math): printed numbers, and
    the little math a ``where`` has as plain text (``$4\times4$`` -> ``4×4``)."""
    from nflag.paper.numbering import cite

    text = _parenthesised(cite(where))
    return re.sub(r"\$([^$]*)\$", lambda m: m.group(1).replace(r"\times", "×"), text)


def reader_text(text: str, *, links: bool = True) -> str:
    """Registry prose for the reader (MyST): equation labels as the paper prints them
    (:func:`nflag.paper.numbering.cite`) and ``erratum:KEY`` as a link to that finding,
    named by where it is in the paper (``links=False``: the name without the link).

    Parameters
    ----------
    text : str
        Registry text (an erratum's ``where``, ``summary`` or ``consequence``, an
        evidence label): prose with inline math ``$...$``, the paper's LaTeX equation
        labels (``eq:75``, ``Eq:ch02``, the range ``eq:153a-b``) and references
        ``erratum:KEY`` to other findings.
    links : bool, optional
        Write each ``erratum:KEY`` as a MyST ``{ref}`` link to the anchor
        ``erratum-KEY`` of that finding on the Errata page (default ``True``); ``False``
        writes the link's text only, for text that cannot hold a link.

    Returns
    -------
    str
        ``text`` with every equation label replaced by the number the paper prints
        (``eq:75`` -> ``(31)``), an equation number right after an opening parenthesis
        written as ``(eq. (31)`` (``(eqs. ...`` for several), and each ``erratum:KEY``
        replaced by ``the finding on`` and that finding's ``where`` as plain text
        (:func:`link_text`), linked or not as ``links`` says.  Math is left as it is
        (the Errata page applies :func:`nflag.paper.ledger.record.for_mathjax`).

    Raises
    ------
    ValueError
        If ``text`` refers to a key that is not in the :func:`registry`, or the registry
        has a duplicate key.
    """
    from nflag.paper.numbering import cite

    where = {e.key: e.where for e in registry()}

    def ref(m: re.Match[str]) -> str:
        key = m.group(1)
        if key not in where:
            raise ValueError(f"reference to unknown erratum {key!r}")
        name = f"the finding on {link_text(where[key])}"
        return f"{{ref}}`{name} <erratum-{key}>`" if links else name

    return _ERRATUM_REF.sub(ref, _parenthesised(cite(text)))
