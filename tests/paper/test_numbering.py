"""The paper's printed numbers (nflag.paper.numbering): the counting rules on small
sources, the stored table against the paper's source, and both against LaTeX itself."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

from nflag.paper.numbering import equation_name, numbering, paper_numbering

ROOT = Path(__file__).resolve().parents[2]
# The paper's LaTeX lies beside the checkout (shared/ in development and in CI).
SOURCES = sorted((ROOT.parent / "shared" / "paper").glob("*.txt"))
needs_source = pytest.mark.skipif(not SOURCES, reason="the paper's source is not beside the "
                                  "checkout (../shared/paper)")


def doc(body: str) -> str:
    return "\\documentclass{revtex4-1}\n\\begin{document}\n" + body + "\n\\end{document}\n"


RULES = [
    # (source body, expected equations, expected unnumbered, expected unlabelled)
    (r"\begin{equation} a \label{a} \end{equation} \begin{equation} b \label{b}\end{equation}",
     {"a": 1, "b": 2}, {}, {}),
    (r"\begin{align} a \label{a}\\ b \nonumber \\ c \label{c} \end{align}",
     {"a": 1, "c": 2}, {}, {}),
    # Row breaks of a matrix inside a display are not rows of the display.
    (r"\begin{align} \begin{pmatrix} 1 \\ 2 \end{pmatrix} \label{m} \\ d \label{d}\end{align}",
     {"m": 1, "d": 2}, {}, {}),
    (r"\begin{eqnarray} x &=& 1 \label{x} \\ y &=& 2 \nonumber \end{eqnarray}"
     r"\begin{equation} z \label{z} \end{equation}", {"x": 1, "z": 2}, {}, {}),
    # Starred environments and comments number nothing.
    ("\\begin{equation*} s \\end{equation*}\n% \\begin{equation} c \\label{c} \\end{equation}\n"
     r"\begin{equation} e \label{e} \end{equation}", {"e": 1}, {}, {}),
    # A label in inline math names no equation: it follows equation (1).
    (r"\begin{equation} a \label{a} \end{equation} text $x = 1 \label{inline}$ more",
     {"a": 1}, {"inline": 1}, {}),
    (r"\begin{equation} a \label{a} \nonumber \end{equation}", {}, {"a": None}, {}),
    # A numbered equation without a label is keyed by the label before it ("+k" before any).
    (r"\begin{equation} u \end{equation} \begin{equation} a \label{a} \end{equation}"
     r"\begin{equation} v \end{equation}"
     r"\begin{align} w \\ x \nonumber \\ y \label{y} \\ z \end{align}",
     {"a": 2, "y": 5}, {}, {"+1": 1, "a+1": 3, "a+2": 4, "y+1": 6}),
]


@pytest.mark.parametrize(("body", "equations", "unnumbered", "unlabelled"), RULES)
def test_counting_rules(body, equations, unnumbered, unlabelled):
    table = numbering(doc(body))
    assert table.equations == equations
    assert table.unnumbered == unnumbered
    assert table.unlabelled == unlabelled
    assert table.count == len({*equations.values(), *unlabelled.values()})


def test_sections_figures_theorems():
    body = (r"\section{One}\label{s1}\section{Two}\subsection{Sub}\label{s2a}"
            r"\begin{theorem}\label{t}x\end{theorem}\section*{Appendix}\label{app}"
            r"\begin{figure}\caption{c}\label{f1}\end{figure}"
            r"\begin{figure}\caption{d}\label{f2}\end{figure}")
    table = numbering(doc(body))
    assert table.sections == {"s1": "I", "s2a": "II A", "app": "II A"}
    assert table.theorems == {"t": "II.1"}
    assert table.figures == {"f1": "1", "f2": "2"}


def test_names_the_reader_sees():
    """The label eq:75 is the paper's equation (31): a label is not a number."""
    assert equation_name("eq:75") == "(31)"
    assert equation_name("Eq:ch02") == "(77)"
    assert equation_name("eq:153a") == "(74)"
    assert equation_name("eq:21b") == "the equation after (11)"
    with pytest.raises(KeyError, match="no equation labelled"):
        equation_name("eq:nope")
    table = paper_numbering()
    assert table.count == 110
    assert sorted(table.equations.values()) == sorted(set(table.equations.values()))
    # Every number is a labelled equation's or an unlabelled one's, never both.
    labelled, unlabelled = set(table.equations.values()), list(table.unlabelled.values())
    assert labelled.isdisjoint(unlabelled) and len(set(unlabelled)) == len(unlabelled)
    assert labelled | set(unlabelled) == set(range(1, table.count + 1))
    # The explicit x block of Section V and the sums closing Appendix A have no label.
    assert equation_name("Eq:ch03b+1") == "(84)" and equation_name("eq:73d+1") == "(93)"


@needs_source
def test_stored_table_is_the_papers():
    """data/numbering.json is what the counting gives for the paper's source today."""
    source = SOURCES[0].read_text(encoding="utf-8")
    fresh = numbering(source)
    assert fresh.as_dict() == paper_numbering().as_dict()


@needs_source
@pytest.mark.skipif(shutil.which("pdflatex") is None,
                    reason="pdflatex not installed (Debian: texlive-publishers, "
                           "texlive-latex-recommended, texlive-latex-extra)")
def test_latex_agrees(tmp_path):
    """Compile the paper and compare every label of its .aux with the table (the check
    does not need the figures or the bibliography; mathrsfs is dropped because its font
    is a large extra package and the paper never uses \\mathscr)."""
    source = SOURCES[0].read_text(encoding="utf-8")
    assert "\\mathscr" not in source
    (tmp_path / "paper.tex").write_text(source.replace("\\usepackage{mathrsfs}", ""))
    subprocess.run(["pdflatex", "-interaction=nonstopmode", "-draftmode", "paper.tex"],
                   cwd=tmp_path, capture_output=True, timeout=300, check=False)
    aux = (tmp_path / "paper.aux").read_text(encoding="utf-8", errors="replace")
    assert "LastPage" in aux, "LaTeX did not reach the end of the paper"
    printed = {m.group(1): m.group(2).replace("\\,", " ")
               for m in re.finditer(r"\\newlabel\{([^}]*)\}\{\{([^}]*)\}", aux)}
    table = paper_numbering()
    for kind in (table.equations, table.figures, table.sections, table.theorems):
        for label, number in kind.items():
            assert printed[label] == str(number), label
    ours = {*table.equations, *table.figures, *table.sections, *table.theorems,
            *table.unnumbered}
    assert set(printed) - {"LastPage", "FirstPage"} == ours
    # An unlabelled equation's key counts on from LaTeX's number of the label before it.
    for key, number in table.unlabelled.items():
        base, _, k = key.rpartition("+")
        assert int(printed[base] if base else 0) + int(k) == number, key


def test_reader_names_of_every_kind():
    from nflag.paper.numbering import name

    assert name("eq:75") == "(31)"
    assert name("fig_mostunst") == "Fig. 4"
    assert name("sec:generalN") == "Section IV"
    # Starred headings print their own name, where \ref would give Section VI.
    assert name("Sec:appA") == "Appendix A" and name("Sec:appB") == "Appendix B"
    assert name("T2") == "Theorem IV.1"
    with pytest.raises(KeyError, match="no label"):
        name("eq:nonesuch")


def test_cite_replaces_labels_and_ranges_only():
    from nflag.paper.numbering import cite

    assert cite("eq:75, eq:153a-b and eq:T14.") == "(31), (74)\u2013(75) and (110)."
    assert cite("eq:5.9 then Eq:ch02") == "(85) then (77)"
    # A longer label is never cut short, and words that only look like labels stay.
    assert cite("eq:153a") == "(74)" and cite("frequency eq:1530") == "frequency eq:1530"
    assert cite("eq:T07") == "the equation after (99)"
    # An unlabelled equation's key is one label, not Eq:ch03b followed by "+1".
    assert cite("the x block Eq:ch03b+1, then Eq:ch03b.") == "the x block (84), then (83)."
    # The one label without "eq:" is a number in prose; alone it is the label.
    assert cite("a ratio of 5.9, then 5.9.") == "a ratio of 5.9, then 5.9."
    assert cite("5.9") == "(85)" == cite("eq:5.9")
    # Only two equation numbers are joined by an en dash, not any ")-(" in prose.
    assert cite("eq:75-eq:76a") == "(31)\u2013(32)" and cite("g(a)-(b)") == "g(a)-(b)"
