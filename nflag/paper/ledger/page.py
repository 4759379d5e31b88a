r"""The Verification pages: the stored ledger as MyST markdown, one page per part of the paper.

The ledger is shown part by part (:data:`PARTS`: Section II, Section III, Section IV in
two halves, Section V, Appendix A, Appendix B) so that each page stays small enough to
typeset quickly; :func:`overview` is the table of the parts, :func:`part_summary`,
:func:`part_table` and :func:`part_forms` (one ledger section) the blocks of one part's
page.  Every
equation is named by the number the paper prints (:func:`nflag.paper.numbering.cite`);
ledger and erratum keys appear only in anchors (``ledger-KEY``, ``erratum-KEY``).

Display equations are kept within a text column: a list of matrix entries or of
differences (``(i,j):\ x,\ (k,l):\ y``) is set one entry a line (:func:`wrap`).
"""

from __future__ import annotations

import collections
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from nflag.paper.ledger.approximations import APPROXIMATIONS
from nflag.paper.ledger.record import Record, for_mathjax, table_cell
from nflag.paper.numbering import cite
from nflag.paper.numbering import name as numbering_name

__all__ = ["PARTS", "Part", "approximations", "display_math", "name", "overview", "part",
           "part_forms", "part_summary", "part_table", "ref", "wrap"]


@dataclass(frozen=True)
class Part:
    """One Verification page: the ledger sections of one part of the paper."""

    chapter: str
    title: str
    sections: tuple[tuple[str, str], ...]  # (ledger section, heading as the paper names it)


#: The Verification pages, in the paper's order.
PARTS = (
    Part("90_verification_ii", "Section II C: the linear system",
         (("2C", "Section II C: the linear system"),)),
    Part("90_verification_iii", "Section III: two flagella",
         (("3", "Section III: two flagella"), ("3A", "Section III A: rods and helices"))),
    Part("90_verification_iv_ab", "Section IV A-B: three and four flagella",
         (("4", "Section IV: polygon sums"), ("4A", "Section IV A: three flagella"),
          ("4B", "Section IV B: four flagella"))),
    Part("90_verification_iv_cd", "Section IV C-D: any number of flagella",
         (("4C", "Section IV C: any number of flagella"),
          ("4D", "Section IV D: critical rates"))),
    Part("90_verification_v", "Section V: chirality", (("5", "Section V: chirality"),)),
    Part("90_verification_a", "Appendix A: the matrix entries",
         (("A", "Appendix A: the matrix entries"),)),
    Part("90_verification_b", "Appendix B: torque-driven motors",
         (("B", "Appendix B: torque-driven motors"),)),
)

_VERDICT = {"verified": "verified", "verified-approx": "verified under an approximation",
            "differs": "**differs**"}
_METHOD = {"symbolic": "symbolically", "mpmath": "by mpmath"}


def part(chapter: str) -> Part:
    """The :class:`Part` shown by ``chapter``."""
    for p in PARTS:
        if p.chapter == chapter:
            return p
    raise ValueError(f"no Verification page {chapter!r}; known: {[p.chapter for p in PARTS]}")


def check_sections(records: Iterable[Record]) -> None:
    """Raise if a ledger section has no page (so no entry can drop off the pages)."""
    shown = {s for p in PARTS for s, _ in p.sections}
    missing = {r.section for r in records} - shown
    if missing:
        raise ValueError(f"ledger sections without a Verification page: {sorted(missing)}")


def _in(p: Part, records: Iterable[Record]) -> list[Record]:
    sections = [s for s, _ in p.sections]
    return sorted((r for r in records if r.section in sections),
                  key=lambda r: sections.index(r.section))


_SYMBOL = re.compile(r"\b(Delta|omega0|[A-Z])_?([A-Z0-9]+\d?)\b")
_GREEK = {"Delta": r"\Delta", "omega0": r"\omega"}


def _part_math(part: str) -> str:
    r"""A ledger part name in the paper's notation: ``Delta_R3`` -> :math:`\Delta_{R3}`,
    ``omega0T`` -> :math:`\omega_{0T}`, ``N=2`` -> :math:`N = 2`, ``theta~3`` ->
    :math:`\tilde\theta_3`."""
    part = re.sub(r"\bN ?= ?(\d+)", r"$N = \1$", part)
    part = part.replace("theta~3", r"$\tilde\theta_3$").replace("N/2", r"$N/2$")

    def symbol(m: re.Match[str]) -> str:
        head, sub = m.group(1), m.group(2)
        if head == "omega0":
            sub = "0" + sub
        return f"${_GREEK.get(head, head)}_{{{sub}}}$"

    return _SYMBOL.sub(symbol, part) if "$" not in part else part


_ROMAN = {"2": "II", "3": "III", "4": "IV", "5": "V"}


def label_name(label: str) -> str:
    """A ledger label as the paper prints it: ``eq:75`` -> ``(31)``, ``Sec. 4B`` ->
    ``Section IV B``, ``App. A`` -> ``Appendix A``, ``T2`` -> ``Theorem IV.1``."""
    m = re.fullmatch(r"Sec\. (\d)([A-Z]?)", label)
    if m:
        return f"Section {_ROMAN[m.group(1)]} {m.group(2)}".strip()
    if label.startswith("App. "):
        return "Appendix " + label.removeprefix("App. ")
    if re.fullmatch(r"T\d", label):
        return numbering_name(label)
    return cite(label)


def name(r: Record) -> str:
    """The entry as a reader names it: the printed equation number and the part."""
    return f"{label_name(r.label)} {_part_math(r.part)}".strip()


def ref(r: Record) -> str:
    r"""A link to the entry: the printed number as the link text (a link's text cannot
    hold math), the part in the paper's notation after it.

    Parameters
    ----------
    r : Record
        A ledger entry as the pages show it (:class:`~nflag.paper.ledger.record.Record`,
        fresh from :func:`~nflag.paper.ledger.render.record` or stored in the snapshot).

    Returns
    -------
    str
        MyST markdown: a ``{ref}`` link to the entry's anchor ``r.anchor``
        (``ledger-KEY``) on its Verification page, its text the label as the paper
        prints it (:func:`label_name`: ``"(31)"``, ``"Section III A"``,
        ``"Theorem IV.1"``), followed by the entry's part, if it has one, with its
        symbols as inline math (``Delta_R3`` -> ``$\Delta_{R3}$``), e.g.
        ``{ref}`Theorem IV.1 <ledger-t2-n-4>` $N = 4$``.
    """
    return f"{{ref}}`{label_name(r.label)} <{r.anchor}>` {_part_math(r.part)}".strip()


def _errata_links(r: Record) -> str:
    from nflag.paper.errata import link_text

    return ", ".join(f"{{ref}}`{link_text(where)} <erratum-{k}>`"
                     for k, where in zip(r.errata, r.errata_where, strict=True))


def _counts(records: Sequence[Record]) -> collections.Counter[str]:
    return collections.Counter(r.verdict for r in records)


def overview(records: Sequence[Record]) -> str:
    """The table of the parts: entries, verdicts and a link to each page.

    Parameters
    ----------
    records : sequence of Record
        Every record of the ledger (:func:`nflag.paper.ledger.snapshot.load`).

    Returns
    -------
    str
        A MyST markdown table, one row per page of :data:`PARTS` in the paper's
        order: a ``{doc}`` link to the page, titled by its part of the paper, then
        the numbers of its entries, of those verified, verified under an
        approximation and differing.

    Raises
    ------
    ValueError
        If a record's ledger section has no page (:func:`check_sections`).
    """
    check_sections(records)
    rows = ["| part of the paper | entries | verified | with an approximation | differ |",
            "|:---|---:|---:|---:|---:|"]
    for p in PARTS:
        rs = _in(p, records)
        c = _counts(rs)
        rows.append(f"| {{doc}}`{p.title} <{p.chapter}>` | {len(rs)} | {c['verified']} | "
                    f"{c['verified-approx']} | {c['differs']} |")
    return "\n".join(rows)


def part_summary(chapter: str, records: Sequence[Record]) -> str:
    """What was verified in this part, before the detail: counts, and what differs.

    Parameters
    ----------
    chapter : str
        The part's page, a ``chapter`` of :data:`PARTS` (e.g.
        ``"90_verification_a"``; a page passes its own ``ch.id``).
    records : sequence of Record
        Every record of the ledger; those of the part's ledger sections are shown.

    Returns
    -------
    str
        MyST markdown: a sentence with the numbers of entries, of those verified,
        verified under an approximation and differing, and of those decided
        symbolically and by mpmath; then, if any differ, the list "Differing as
        printed" (each entry's link, :func:`ref`, its title and links to its errata);
        then, if any are verified only under an approximation, a line naming each
        approximation used (a link to ``ledger-approximations``) with its number of
        entries.

    Raises
    ------
    ValueError
        If ``chapter`` is not a page of :data:`PARTS`.
    """
    rs = _in(part(chapter), records)
    c = _counts(rs)
    methods = collections.Counter(r.method for r in rs)
    out = [f"This page checks {len(rs)} entries: {c['verified']} verified, "
           f"{c['verified-approx']} verified under an approximation and {c['differs']} "
           f"differing from the derivation (decided symbolically: {methods['symbolic']}; "
           f"by mpmath: {methods['mpmath']})."]
    differ = [r for r in rs if r.verdict == "differs"]
    if differ:
        out += ["", "Differing as printed:", ""]
        out += [f"* {ref(r)}: {for_mathjax(cite(r.title))}; erratum: {_errata_links(r)}"
                for r in differ]
    approx = [r for r in rs if r.verdict == "verified-approx"]
    if approx:
        used = collections.Counter(r.approximation for r in approx)
        what = "; ".join(f"{{ref}}`{APPROXIMATIONS[k].name} <ledger-approximations>` ({n})"
                         for k, n in sorted(used.items()))
        out += ["", f"Verified only under an approximation: {what}."]
    return "\n".join(out)


def part_table(chapter: str, records: Sequence[Record]) -> str:
    """The entries of this part, by printed number: a narrow table (verdict and links).

    Parameters
    ----------
    chapter : str
        The part's page, a ``chapter`` of :data:`PARTS`.
    records : sequence of Record
        Every record of the ledger; those of the part's ledger sections are shown,
        section by section in the order of :attr:`Part.sections`, each in the
        records' own order.

    Returns
    -------
    str
        A MyST markdown table with the columns equation (the link of :func:`ref`),
        quantity (the entry's title, equation labels as printed numbers, made safe
        for a table cell) and verdict ("verified", "verified under an
        approximation" or "**differs**"; then, for an entry with an approximation
        whose verdict is not "verified", a link to the approximation, and links to
        its errata).

    Raises
    ------
    ValueError
        If ``chapter`` is not a page of :data:`PARTS`.
    """
    rows = ["| equation | quantity | verdict |", "|:---|:---|:---|"]
    for r in _in(part(chapter), records):
        verdict = _VERDICT[r.verdict]
        if r.approximation and r.verdict != "verified":
            verdict += f" ({{ref}}`{APPROXIMATIONS[r.approximation].name} <ledger-approximations>`)"
        if r.errata:
            verdict += f"; see {_errata_links(r)}"
        rows.append(f"| {ref(r)} | {table_cell(cite(r.title))} | {verdict} |")
    return "\n".join(rows)


# Separators of a list of entries in a rendered form, at the top level of the LaTeX.
_SEPARATORS = (r",\quad ", r",\ ")
_ENTRIES = re.compile(r"^(\d+\\times\d+):\\ \\text\{nonzero entries \}(.*)$", re.S)


def _split_top(latex: str, sep: str) -> list[str]:
    out, depth, start, k = [], 0, 0, 0
    while k < len(latex):
        ch = latex[k]
        if latex.startswith(r"\left", k):
            depth += 1
        elif latex.startswith(r"\right", k):
            depth -= 1
        elif latex.startswith(r"\begin", k):
            depth += 1
        elif latex.startswith(r"\end", k):
            depth -= 1
        elif ch == "{":
            depth += 1
        elif ch == "}":
            depth -= 1
        elif depth == 0 and latex.startswith(sep, k):
            out.append(latex[start:k])
            k += len(sep)
            start = k
            continue
        k += 1
    out.append(latex[start:])
    return out


_ODE = re.compile(r"^(\\frac\{d\}\{dt\}(\\left\[\\begin\{matrix\}.*?\\end\{matrix\}\\right\])) = "
                  r"\\left\[\\begin\{matrix\}(.*)\\end\{matrix\}\\right\]"
                  r"(\\left\[\\begin\{matrix\}.*?\\end\{matrix\}\\right\])$", re.S)


def _aligned(lines: Sequence[str]) -> str:
    return r"\begin{aligned}" + r"\\ ".join(f"&{line}" for line in lines) + r"\end{aligned}"


def _matrix_entries(body: str) -> list[str]:
    r"""The nonzero entries of a ``matrix`` environment's body, as ``(i,j):\ x``."""
    out = []
    for i, row in enumerate(_split_top(body, "\\\\"), 1):
        for j, cell in enumerate(_split_top(row, "&"), 1):
            if cell.strip() not in ("0", ""):
                out.append(rf"({i},{j}):\ {cell.strip()}")
    return out


def wrap(latex: str, width: int = 70) -> str:
    r"""``latex`` set within a text column, for a display longer than ``width``
    characters of LaTeX: a list of entries one entry a line (``\begin{aligned}``); the
    ODEs :math:`\dot q = Jq` with a wide :math:`J` as :math:`\dot q = Jq` followed by the
    nonzero entries of :math:`J`, one a line; a statement broken before its prose
    (``\ \text{...}``).  Anything else is returned unchanged."""
    if len(latex) <= width:
        return latex
    m = _ODE.match(latex)
    if m:
        lhs, _, body, q2 = m.groups()
        if max(len(row) for row in _split_top(body, "\\\\")) > width:
            return _aligned([rf"{lhs} = \mathsf J\,{q2},\quad \mathsf J\text{{: nonzero "
                             r"entries}", *_matrix_entries(body)])
        return latex
    m = _ENTRIES.match(latex)
    head, body = (m.group(1), m.group(2)) if m else ("", latex)
    for sep in _SEPARATORS:
        items = _split_top(body, sep)
        if len(items) > 1:
            if head:
                items.insert(0, rf"{head}\ \text{{matrix, nonzero entries:}}")
            return _aligned(items)
    for sep in (r"\ \text{", r": \text{"):
        items = _split_top(latex, sep)
        if len(items) == 2:
            return _aligned([items[0] + sep.removesuffix(r"\text{").strip(" \\"),
                             r"\text{" + items[1]])
    return latex


def display_math(latex: str, width: int | None = None) -> str:
    """``latex`` as a display-math block of a page, its labels cited by the paper's
    numbers; with ``width``, set within a text column first (:func:`wrap`).

    Parameters
    ----------
    latex : str
        LaTeX for math mode (a ledger record's form, an erratum's printed form).
    width : int or None, optional
        Characters of LaTeX beyond which the form is broken into lines (default: none).

    Returns
    -------
    str
        ``$$``, the LaTeX (MathJax-safe, :func:`~nflag.paper.ledger.record.for_mathjax`)
        and ``$$`` on lines of their own; empty for empty ``latex``.
    """
    if not latex:
        return ""
    return f"$$\n{for_mathjax(cite(latex if width is None else wrap(latex, width)))}\n$$"


def _block(r: Record, width: int) -> str:
    lines = [f"**{name(r)}** — {for_mathjax(cite(r.title))}.  Verdict: "
             f"{_VERDICT[r.verdict]}, decided {_METHOD[r.method]}."]
    lines.append(f"Model: {for_mathjax(cite(r.model))}.")
    if r.approximation:
        lines.append(f"Approximation: {{ref}}`{APPROXIMATIONS[r.approximation].name} "
                     "<ledger-approximations>`.")
    if r.errata:
        lines.append(f"Errata: {_errata_links(r)}.")
    if r.reading:
        lines.append(f"Reading of the print: {for_mathjax(cite(r.reading))}.")
    if r.note:
        lines.append(f"Note: {for_mathjax(cite(r.note))}.")
    out = [f"({r.anchor})=", " ".join(lines), ""]
    claim = r.kind == "claim"
    derived = "Obligations" if claim else "Derived"
    if r.verdict == "differs":
        out += ["Printed:", "", display_math(r.printed, width), "", f"{derived}:", "",
                display_math(r.derived, width), "", "Corrected:", "",
                display_math(r.corrected, width), ""]
        if r.difference and not claim:
            out += [":::{dropdown} Derived minus printed", display_math(r.difference, width),
                    ":::", ""]
    else:
        out += ["Printed:", "", display_math(r.printed, width), ""]
        if r.derived:
            out += [f"{derived}:", "", display_math(r.derived, width), ""]
        if r.exact_difference:
            out += [":::{dropdown} What the approximation drops (exact minus printed)",
                    display_math(r.exact_difference, width), ":::", ""]
    return "\n".join(out)


def part_forms(section: str, records: Sequence[Record], width: int = 70) -> str:
    """Printed and derived forms of every entry of one ledger ``section`` (the page sets
    the heading: glued markdown cannot hold one).

    Parameters
    ----------
    section : str
        A ledger section, the first item of a pair of :attr:`Part.sections` (``"2C"``,
        ``"3A"``, ``"B"``, ...).
    records : sequence of Record
        Every record of the ledger; those of ``section`` are shown, in their order.
    width : int, optional
        Characters of LaTeX above which a display is set one entry a line
        (:func:`wrap`; default 70, the pages pass their parameter ``wrap_width``).

    Returns
    -------
    str
        MyST markdown, one block per entry, separated by blank lines: the anchor
        ``(ledger-KEY)=``; a paragraph with the entry's name, title, verdict and how it
        was decided, its model and, where it has them, its approximation, errata,
        reading of the print and note; then the displayed forms, printed and derived
        ("Obligations" for a claim).  A differing entry adds its corrected form and,
        folded (not for a claim), derived minus printed; an agreeing one that needs an
        approximation adds, folded, what the approximation drops.  Empty if no record
        is of ``section``.
    """
    return "\n\n".join(_block(r, width) for r in records if r.section == section)


def approximations(records: Sequence[Record]) -> str:
    """The approximations beyond the sections' models, with the entries that need them.

    Parameters
    ----------
    records : sequence of Record
        Every record of the ledger.

    Returns
    -------
    str
        A MyST markdown list, one item per approximation of
        :data:`nflag.paper.ledger.approximations.APPROXIMATIONS` in its order: its name in
        bold, the statement, where the paper states it, and links (:func:`ref`) to the
        records whose ``approximation`` is that key, in their order.
    """
    lines = []
    for a in APPROXIMATIONS.values():
        users = [r for r in records if r.approximation == a.key]
        links = ", ".join(ref(r) for r in users)
        lines.append(f"* **{a.name}**: {for_mathjax(cite(a.statement))} "
                     f"({for_mathjax(cite(a.stated))}).  Needed by: {links}.")
    return "\n".join(lines)
