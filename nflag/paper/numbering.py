r"""The numbers the paper prints, read from its LaTeX source.

A reader holds the paper's PDF, which numbers equations (1), (2), ... in one sequence
through the text and the appendices, figures 1, 2, ..., sections in Roman numerals
(II, III A, ...) and theorems by section (IV.1).  The source knows its equations only by
labels (``eq:75``, ``Eq:ch02``), and some labels look like numbers they are not
(``eq:75`` is printed as (31)).  This module counts what LaTeX counts, so the book can
say "eq. (31)" and keep the label only as an anchor.

The rules are REVTeX's (``aps``, ``pra``), as LaTeX applies them:

* ``equation`` is one numbered equation, unless it holds ``\nonumber``/``\notag``;
* each row of ``align``, ``eqnarray``, ``gather`` (rows end at a top-level ``\\``) is
  numbered unless it holds ``\nonumber``/``\notag``; starred environments number nothing;
* ``\label`` inside a numbered row names that row's number; a label in inline math names
  no equation (LaTeX would give it the current sectioning number): it is reported as
  unnumbered, with the equation before it;
* ``\section``, ``\subsection``, ``\subsubsection`` step Roman / letter / arabic counters
  (``\section*`` steps nothing, and a label after it names the last numbered section,
  as in LaTeX; the appendices' equations run on in the same sequence); figures are
  numbered in order; theorems as ``<section>.<n>``, the counter reset at each section.

:func:`numbering` parses a source; :func:`paper_numbering` reads the table stored in
``data/numbering.json`` (made by ``python -m nflag.paper.numbering SOURCE``), which
tests/paper/test_numbering.py checks against the source and, where TeX is installed,
against the ``.aux`` file LaTeX writes.
"""

from __future__ import annotations

import hashlib
import json
import re
import sys
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

__all__ = ["DATA", "Numbering", "cite", "equation_name", "name", "numbering", "paper_numbering",
           "source_name"]

#: The stored table of the paper's numbers.
DATA = Path(__file__).resolve().parent / "data" / "numbering.json"

_ROWED = {"align", "eqnarray", "gather", "flalign", "alignat"}
_SINGLE = {"equation", "multline"}
_TOKEN = re.compile(
    r"\\begin\{(?P<begin>[A-Za-z*]+)\}|\\end\{(?P<end>[A-Za-z*]+)\}"
    r"|\\label\{(?P<label>[^}]*)\}|(?P<nonumber>\\nonumber|\\notag)"
    r"|(?P<row>\\\\)|\\(?P<sec>section|subsection|subsubsection)(?P<star>\*?)\s*[\[{]"
    r"|(?P<dollar>\$)"
)
_APPENDIX = re.compile(r"\s*Appendix\s+([A-Z])\b")
_ROMAN = ["", "I", "II", "III", "IV", "V", "VI", "VII", "VIII", "IX", "X", "XI", "XII"]


@dataclass
class Numbering:
    r"""The printed numbers of one source, by label.

    Attributes
    ----------
    equations : dict
        Label -> equation number (an int, as printed in parentheses).
    unnumbered : dict
        Label of math that has no number of its own -> the number of the equation
        before it (``None`` before the first).
    unlabelled : dict
        A numbered equation the source gives no label, under a key made from the label
        of the numbered equation before it, ``"<label>+k"`` for the k-th after it
        (``"+k"`` before any) -> its number.  With ``equations`` it covers every number
        from 1 to ``count``.
    figures, sections, theorems : dict
        Label -> "2", "III A", "IV.1".
    headings : dict
        Label of an unnumbered heading that prints its own name (``\section*{Appendix
        A. ...}``) -> that name, "Appendix A": what a reader sees, where LaTeX's
        ``\ref`` would give the last numbered section.
    count : int
        How many numbered equations the source has.
    sha256 : str
        Of the source text, to tell which source a stored table belongs to.
    """

    equations: dict[str, int] = field(default_factory=dict)
    unnumbered: dict[str, int | None] = field(default_factory=dict)
    unlabelled: dict[str, int] = field(default_factory=dict)
    figures: dict[str, str] = field(default_factory=dict)
    sections: dict[str, str] = field(default_factory=dict)
    theorems: dict[str, str] = field(default_factory=dict)
    headings: dict[str, str] = field(default_factory=dict)
    count: int = 0
    sha256: str = ""

    def as_dict(self) -> dict:
        return {"sha256": self.sha256, "count": self.count, "equations": self.equations,
                "unnumbered": self.unnumbered, "unlabelled": self.unlabelled,
                "figures": self.figures,
                "sections": self.sections, "theorems": self.theorems,
                "headings": self.headings}


def _strip_comments(text: str) -> str:
    r"""Drop ``%`` comments (not ``\%``) and ``comment`` environments."""
    text = re.sub(r"(?<!\\)%[^\n]*", "", text)
    return re.sub(r"\\begin\{comment\}.*?\\end\{comment\}", "", text, flags=re.S)


class _Counter:
    """LaTeX's equation, figure, sectioning and theorem counters while scanning."""

    def __init__(self) -> None:
        self.equation = self.figure = self.theorem = 0
        self.section = self.subsection = self.subsubsection = 0

    def step_section(self, level: str) -> None:
        if level == "section":
            self.section += 1
            self.subsection = self.subsubsection = self.theorem = 0
        elif level == "subsection":
            self.subsection += 1
            self.subsubsection = 0
        else:
            self.subsubsection += 1

    @property
    def section_name(self) -> str:
        parts = [_ROMAN[self.section]]
        if self.subsection:
            parts.append(chr(ord("A") + self.subsection - 1))
            if self.subsubsection:
                parts.append(str(self.subsubsection))
        return " ".join(parts)


def numbering(source: str) -> Numbering:
    """The printed numbers of a LaTeX ``source`` (module docstring for the rules)."""
    out = Numbering(sha256=hashlib.sha256(source.encode("utf-8")).hexdigest())
    text = _strip_comments(source)
    text = text[text.find(r"\begin{document}"):] if r"\begin{document}" in text else text
    n = _Counter()
    stack: list[str] = []
    row_labels: list[str] = []
    row_suppressed = False
    inline = False
    heading = ""  # the name a starred heading prints, until the next heading
    # The label of the last labelled numbered equation and the count since it, which
    # name an unlabelled one: the reader sees its number, code needs a key for it.
    last_label, since = "", 0

    def close_row(env: str) -> None:
        nonlocal row_labels, row_suppressed, last_label, since
        numbered = not env.endswith("*") and not row_suppressed
        if numbered:
            n.equation += 1
            if row_labels:
                last_label, since = row_labels[-1], 0
            else:
                since += 1
                out.unlabelled[f"{last_label}+{since}"] = n.equation
        for label in row_labels:
            if numbered:
                out.equations[label] = n.equation
            else:
                out.unnumbered[label] = n.equation or None
        row_labels, row_suppressed = [], False

    def display() -> str | None:
        for env in reversed(stack):
            if env.rstrip("*") in _ROWED | _SINGLE:
                return env
        return None

    for m in _TOKEN.finditer(text):
        kind = "sec" if m.group("sec") else m.lastgroup
        if kind == "dollar" and display() is None:
            inline = not inline
        elif kind == "begin":
            env = m.group("begin")
            stack.append(env)
            if env.rstrip("*") in _ROWED | _SINGLE and display() == env:
                row_labels, row_suppressed = [], False
            elif env == "figure" or env == "figure*":
                n.figure += 1
            elif env == "theorem":
                n.theorem += 1
        elif kind == "end":
            env = m.group("end")
            if stack and stack[-1] == env:
                stack.pop()
            if env.rstrip("*") in _ROWED | _SINGLE and display() is None:
                close_row(env)
        elif kind == "row":
            env = display()
            # A row break of the display itself, not of a matrix inside it.
            if env is not None and env.rstrip("*") in _ROWED and stack[-1] == env:
                close_row(env)
        elif kind == "nonumber":
            row_suppressed = True
        elif kind == "label":
            label = m.group("label")
            if display() is not None:
                row_labels.append(label)
            elif inline:
                out.unnumbered[label] = n.equation or None
            elif stack and stack[-1].startswith("figure"):
                out.figures[label] = str(n.figure)
            elif stack and stack[-1] == "theorem":
                out.theorems[label] = f"{n.section_name.split()[0]}.{n.theorem}"
            else:
                out.sections[label] = n.section_name
                if heading:
                    out.headings[label] = heading
        elif kind == "sec":
            heading = ""
            if not m.group("star"):
                n.step_section(m.group("sec"))
            else:
                named = _APPENDIX.match(text, m.end())
                heading = f"Appendix {named.group(1)}" if named else ""
    out.count = n.equation
    return out


@cache
def paper_numbering() -> Numbering:
    """The stored table of the paper's numbers (``data/numbering.json``)."""
    data = json.loads(DATA.read_text(encoding="utf-8"))
    return Numbering(**{k: data[k] for k in ("equations", "unnumbered", "unlabelled", "figures",
                                               "sections", "theorems", "headings", "count",
                                               "sha256")})


def equation_name(label: str) -> str:
    """How the paper names the equation ``label``: ``"(31)"``, or for math without a
    number of its own, ``"the equation after (10)"``.  A numbered equation without a
    label is named by its key in :attr:`Numbering.unlabelled` (``"Eq:ch03b+1"``, the
    first numbered equation after ``Eq:ch03b``: ``"(84)"``).

    Raises
    ------
    KeyError
        For a label the paper does not have.
    """
    table = paper_numbering()
    if label in table.equations:
        return f"({table.equations[label]})"
    if label in table.unlabelled:
        return f"({table.unlabelled[label]})"
    if label in table.unnumbered:
        before = table.unnumbered[label]
        return "the first equation" if before is None else f"the equation after ({before})"
    raise KeyError(f"the paper has no equation labelled {label!r}")


def name(label: str) -> str:
    r"""What the paper prints for ``label``: an equation's ``"(31)"`` (or ``"the equation
    after (99)"``), ``"Fig. 4"``, ``"Section IV"``, ``"Appendix B"``, ``"Theorem IV.1"``.

    Parameters
    ----------
    label : str
        A ``\label`` of the paper's source, exactly as written there: an equation's
        (``"eq:75"``, ``"Eq:ch02"``, ``"5.9"``), a figure's (``"fig_model"``), a
        section's or appendix heading's (``"sec:generalN"``, ``"Sec:appA"``) or a
        theorem's (``"T2"``); for a numbered equation the source leaves unlabelled, its
        key ``"<label>+k"`` (:attr:`Numbering.unlabelled`).

    Returns
    -------
    str
        The name the reader sees in the PDF, looked up in the stored table
        (:func:`paper_numbering`): equations as :func:`equation_name` gives them, then
        figures, unnumbered headings that print their own name, sections and theorems.

    Raises
    ------
    KeyError
        For a label the paper does not have.
    """
    table = paper_numbering()
    if label in table.equations or label in table.unlabelled or label in table.unnumbered:
        return equation_name(label)
    if label in table.figures:
        return f"Fig. {table.figures[label]}"
    if label in table.headings:
        return table.headings[label]
    if label in table.sections:
        return f"Section {table.sections[label]}"
    if label in table.theorems:
        return f"Theorem {table.theorems[label]}"
    raise KeyError(f"the paper has no label {label!r}")


_ORDINALS = {1: "first", 2: "second", 3: "third"}


def source_name(label: str) -> str:
    """Where ``label`` stands in the paper's LaTeX source, in words (the hover title of a
    reference): ``"eq:75 in the paper's LaTeX source"``, or for the key of an unlabelled
    equation, ``"the first numbered equation after Eq:ch03b in the paper's LaTeX source
    (it has no label)"``."""
    if label in paper_numbering().unlabelled:
        base, _, k = label.rpartition("+")
        nth = _ORDINALS.get(int(k), f"{k}th")
        after = f"after {base}" if base else "of the source"
        return f"the {nth} numbered equation {after} in the paper's LaTeX source (it has no label)"
    return f"{label} in the paper's LaTeX source"


@cache
def _label_pattern() -> re.Pattern[str]:
    table = paper_numbering()
    labels = sorted((*table.equations, *table.unlabelled, *table.unnumbered), key=len,
                    reverse=True)
    # Code writes a bare label such as "5.9" as "eq:5.9" (in prose a bare 5.9 is a
    # number; cite takes it for the label only when it is the whole text); a label ends
    # where no longer label could go on ("eq:15" is not "eq:153a"; a full stop after it
    # ends a sentence).
    alternatives = [re.escape(x) if x.lower().startswith("eq:") else f"eq:{re.escape(x)}"
                    for x in labels]
    return re.compile(r"(?<![A-Za-z0-9:])(?:" + "|".join(alternatives) + r")(?![A-Za-z0-9]|\.\d)")


#: "eq:153a-b" in code: the range eq:153a to eq:153b.
_SUFFIX_RANGE = re.compile(r"\b((?:eq|Eq):[A-Za-z]*\d+)([a-z]\d?)-([a-z]\d?)\b")


def cite(text: str) -> str:
    """``text`` with every equation label (``eq:75``, ``Eq:ch02``, the range
    ``eq:153a-b``) replaced by the paper's name for it (:func:`equation_name`), for
    prose generated from code.

    Parameters
    ----------
    text : str
        Prose, markdown or LaTeX naming equations by their labels in the paper's
        source (or the key ``"<label>+k"`` of an unlabelled one).  The label ``5.9`` is
        written ``eq:5.9`` (a bare 5.9 in prose is a number), or stands alone as the
        whole text.  Only equation labels are
        replaced (sections, figures and theorems: :func:`name`).

    Returns
    -------
    str
        ``text`` with each label the paper has replaced by its printed number,
        ``"(31)"``, or ``"the equation after (99)"`` for unnumbered math; the range
        ``eq:153a-b`` becomes ``eq:153a-eq:153b``, and two numbers joined by a hyphen,
        ``(74)-(75)``, are joined by an en dash.  A label the paper does not have is
        left as it is (no error).

    Examples
    --------
    >>> cite("the matrix eq:75, eq:153a-b")
    'the matrix (31), (74)–(75)'
    """
    table = paper_numbering()
    known = {**table.equations, **table.unlabelled, **table.unnumbered}
    if text in known:  # a label alone, bare or not
        return equation_name(text)
    text = _SUFFIX_RANGE.sub(r"\1\2-\1\3", text)

    def named(m: re.Match[str]) -> str:
        label = m.group(0)
        if label not in known:
            label = label.removeprefix("eq:")
        return equation_name(label)

    out = _label_pattern().sub(named, text)
    return re.sub(r"(?<=\d)\)-\((?=\d)", ")\u2013(", out)  # (74)-(75) only


def main(argv: list[str] | None = None) -> int:
    """``python -m nflag.paper.numbering SOURCE``: write the table of SOURCE to DATA."""
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1:
        print("usage: python -m nflag.paper.numbering SOURCE.tex", file=sys.stderr)
        return 2
    table = numbering(Path(args[0]).read_text(encoding="utf-8"))
    DATA.parent.mkdir(parents=True, exist_ok=True)
    DATA.write_text(json.dumps(table.as_dict(), indent=1) + "\n", encoding="utf-8")
    print(f"{table.count} numbered equations, {len(table.figures)} figures -> {DATA}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
