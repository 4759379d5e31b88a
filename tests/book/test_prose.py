"""The chapters' prose: no hand-typed numbers; figure titles and citations."""

from __future__ import annotations

import re

import pytest

from tests.book.support import (
    NOTEBOOK_HEADER,
    ROOT,
)

_NUMBER_IN_PROSE = re.compile(r"(?<![\w.{-])(\d+\.\d+|\d+(\.\d+)?[eE][-+]?\d+|\d{3,})(?![\w}])")


_REFERENCE = re.compile(
    r"\b(eqs?|Eqs?|equations?|Equations?|Theorems?|Lemma|Corollary|Proposition|Sections?|Sec"
    r"|Figs?|Figures?|Tables?|Appendix|Ref)\.?\s*\(?\d[\w.]*?\)?(?=[\s,;:)]|\.\s|\.?$)",
    re.M,
)


def _prose(text: str) -> str:
    """Markdown cells only, without math, roles, directives' options, code and links."""
    import jupytext

    nb = jupytext.reads(text, fmt="md:myst")
    prose = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    prose = re.sub(r"```.*?```", " ", prose, flags=re.S)  # directives, code blocks
    prose = re.sub(r"\$\$.*?\$\$", " ", prose, flags=re.S)  # display math
    prose = re.sub(r"\$[^$]*\$", " ", prose)  # inline math
    prose = re.sub(r"\{[\w:-]+\}`[^`]*`", " ", prose)  # roles, glue included
    prose = re.sub(r"`[^`]*`", " ", prose)  # inline code
    prose = re.sub(r"\]\([^)]*\)", "]", prose)  # link targets
    prose = re.sub(r"\b(19|20)\d\d\b", " ", prose)  # years of cited papers
    # References into the paper: "eq. (81e1)", "Theorem 5.1", "Section 3A", "(90a1)".
    prose = re.sub(_REFERENCE, " ", prose)
    prose = re.sub(r"\(\d+[A-Za-z][\w-]*\)", " ", prose)
    return prose


@pytest.mark.parametrize(
    "notebook", sorted((ROOT / "notebooks").glob("*.md")), ids=lambda p: p.stem
)
def test_chapter_prose_has_no_hand_typed_numbers(notebook):
    """Decimals, powers of ten and long numbers in the prose must be glued, not typed."""
    hits = [m.group(0) for m in _NUMBER_IN_PROSE.finditer(_prose(notebook.read_text()))]
    assert not hits, f"{notebook.name}: numbers typed in the prose: {hits}; glue them"


def test_prose_check_catches_typed_numbers():
    sample = NOTEBOOK_HEADER + (
        "\n# T\n\nThe ratio is 0.013 and $k=2.5$ and {glue:text}`x:.3g`, "
        "1e-3 (Berg 2004) and 4500 cells, eq. (81e1), eq. 82b, Theorem 5.1, eq. (133) and 2e5.\n"
    )
    hits = [m.group(0) for m in _NUMBER_IN_PROSE.finditer(_prose(sample))]
    assert hits == ["0.013", "1e-3", "4500", "2e5"]





def test_figure_titles_stop_at_the_first_real_sentence_end():
    from nflag_book.pages import first_sentence

    assert first_sentence("Drag of an *E. coli*-like helix, eq. (82b). Left: rods.") == (
        "Drag of an *E. coli*-like helix, eq. (82b)."
    )
    assert first_sentence("Rates against $L$. $k_C$ is exact.") == "Rates against $L$."
    assert first_sentence("No full stop at all") == "No full stop at all"


def test_bibtex_escapes_text_but_keeps_math():
    from nflag_book.pages import bib_escape

    assert bib_escape("50% of *E. coli* & $k_{C}$ in_x") == (
        r"50\% of \textit{E. coli} \& $k_{C}$ in\_x"
    )


def test_citations_come_from_citation_cff():
    from nflag_book import pages

    cite = pages.Citation.load(ROOT / "CITATION.cff")
    book = pages.bibtex_for_book(cite, "9.9.9", "a" * 40 + "-dirty", "2026")
    assert re.search(r"version\s*=\s*\{9\.9\.9\}", book), book
    assert "aaaaaaaaaaaa-dirty" in book
    paper = pages.bibtex_for_paper(cite)
    assert paper and "Ishimoto, Kenta and Lauga, Eric" in paper and "1904.01374" in paper
    fig = {
        "label": "x-y",
        "caption": "A test. More.",
        "chapter": "01_rft",
        "params_sha256": "0" * 64,
    }
    entry = pages.bibtex_for_figure(fig, cite, "9.9.9", "b" * 40, "2026")
    assert entry.startswith("@misc{nflag-fig-x-y,")
    # A short plain title (no TeX), the label kept in the citation key and the note.
    assert re.search(r"title\s*=\s*\{\{A test\}\}", entry) and "9.9.9" in entry
    assert "x-y" in entry


