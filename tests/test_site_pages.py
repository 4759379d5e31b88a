"""What a reader sees on each page of the built site: layout, text, downloads, search.

Run with tests/test_site.py, against the same site (the quick build, or
``NFLAG_SITE_DIR``) and with the same served-on-loopback chromium; every page is opened
once, in one browser session, at a laptop's width (1366 px) and then a phone's (390 px).
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from urllib.parse import urljoin, urlsplit

import pytest

from tests.site_support import (
    _RAW_TEX,
    ROOT,
    WIDTHS,
    _parse,
    landing_page,
    open_pages,
    serve,
)

pytestmark = pytest.mark.site

# MathJax must have typeset a page this long after navigation started.
TYPESET_BUDGET_MS = 5000.0
# What the author of a chapter writes and a reader must never see.
AUTHORING = ("{cite", "{ref}", "{glue", "{paper}", "{numref}", "{doc}", "For chapter authors")
# Pages kept out of the search index: they repeat every chapter's words.
NOT_SEARCHED = ("execution-report", "figure-index")


@pytest.fixture(scope="module")
def seen(browser_report):
    # Every page, and the search page, was opened once for all the browser checks
    # (tests/conftest.py).
    return {**browser_report["pages"], "__search__": browser_report["search"]}


def _pages(seen: dict) -> dict[str, dict]:
    return {k: v for k, v in seen.items() if not k.startswith("__")}


@pytest.mark.parametrize("width", WIDTHS)
def test_no_page_scrolls_sideways(seen, width):
    wide = {
        name: (r["layout"][width]["scrollWidth"], r["layout"][width]["clientWidth"],
               r["layout"][width]["wide"])
        for name, r in _pages(seen).items()
        if r["layout"][width]["scrollWidth"] > r["layout"][width]["clientWidth"]
    }
    assert not wide, f"wider than a {width} px screen (scrollWidth, clientWidth, what): {wide}"


def test_no_authoring_markup_in_any_page(seen):
    found = {
        name: [r["inner_text"][max(0, i - 40) : i + 40] for m in AUTHORING
               if (i := r["inner_text"].find(m)) >= 0]
        for name, r in _pages(seen).items()
        if any(m in r["inner_text"] for m in AUTHORING)
    }
    assert not found, f"authoring markup shown to readers: {found}"


def _label_patterns() -> list[tuple[str, re.Pattern[str]]]:
    """A pattern for each of the paper's LaTeX labels as a reader might see it leak:
    the label itself (``eq:75``, ``fig_mostunst``), or an equation label's name where
    a printed number belongs (``(81d2a)``, ``m04``, ``(5.9)``, ``(150)``: the paper
    prints 1-99)."""
    data = json.loads((ROOT / "nflag" / "paper" / "data" / "numbering.json").read_text())
    printed = {str(n) for n in data["equations"].values()}
    out = []
    for group in ("equations", "unnumbered", "figures", "sections", "theorems", "headings"):
        for label in data.get(group, {}):
            if not re.search(r"[A-Za-z]", label):
                # A label that is a bare decimal ("5.9") is also an ordinary number
                # (a timing, a ratio): only its equation form "(5.9)" is a leak.
                out.append((label, re.compile(rf"\({re.escape(label)}\)")))
                continue
            out.append((label, re.compile(rf"(?<![\w:]){re.escape(label)}(?![\w])")))
            if ":" in label and group in ("equations", "unnumbered"):
                suffix = label.split(":", 1)[1]
                if re.search(r"[A-Za-z]", suffix):
                    out.append((label, re.compile(rf"(?<![\w.]){re.escape(suffix)}(?![\w])")))
                elif suffix not in printed:
                    out.append((label, re.compile(rf"\({re.escape(suffix)}\)")))
    return out


def test_no_latex_label_of_the_paper_in_visible_text(seen):
    patterns = _label_patterns()
    assert len(patterns) > 100
    found = {}
    for name, r in _pages(seen).items():
        hits = sorted({m.group(0) for _, p in patterns for m in p.finditer(r["inner_text"])})
        if hits:
            found[name] = hits[:8]
    assert not found, f"LaTeX labels shown to readers: {found}"


def test_every_page_typesets_its_math_within_5_s(seen, site_dir, record_property):
    timed = {name: r["typeset_ms"] for name, r in _pages(seen).items()
             if r["typeset_ms"] is not None}
    assert any(n.startswith("chapters/") for n in timed), "no chapter loads MathJax"
    # The pages were timed while other tests shared the two cores.  A page over budget
    # is timed again, up to twice: a page counts as slow only if its best time is, as a
    # benchmark takes the minimum of its repeats to see past the machine's load.
    with serve(site_dir) as server:
        for _ in range(2):
            over = sorted(n for n, ms in timed.items() if ms > TYPESET_BUDGET_MS)
            if not over:
                break
            # Each page twice in one browser, the second visit kept: the first pass
            # timed most pages with MathJax and the theme's scripts already cached.
            again = open_pages(server, [n for n in over for _ in range(2)], workers=1)["pages"]
            timed.update({n: min(timed[n], again[n]["typeset_ms"]) for n in over})
    for name, ms in sorted(timed.items()):
        record_property(f"typeset_ms {name}", round(ms))
    print("\nMathJax typeset, ms after navigation start (best of the repeats): " +
          ", ".join(f"{n} {ms:.0f}" for n, ms in sorted(timed.items())))
    slow = {n: round(ms) for n, ms in timed.items() if ms > TYPESET_BUDGET_MS}
    assert not slow, f"math typeset later than {TYPESET_BUDGET_MS:.0f} ms: {slow}"


def test_every_chapter_offers_its_notebook_and_source(site_dir, pages):
    chapters = [p for p in pages if p.startswith("chapters/")]
    assert chapters
    for name in chapters:
        chapter = Path(name).stem
        hrefs = _parse(site_dir / name).hrefs
        targets = {urlsplit(urljoin(f"http://site/{name}", h)).path.lstrip("/") for h in hrefs}
        ipynb = f"_sources/chapters/{chapter}.ipynb"
        md = f"notebooks/{chapter}.md"
        assert ipynb in targets and md in targets, f"{name}: no download of {ipynb} / {md}"
        nb = json.loads((site_dir / ipynb).read_text(encoding="utf-8"))
        assert nb["metadata"].get("nflag_book", {}).get("chapter") == chapter and any(
            "injected-parameters" in c["metadata"].get("tags", []) for c in nb["cells"]
        ), f"{ipynb} is not the executed notebook"
        source = (ROOT / "notebooks" / f"{chapter}.md").read_text(encoding="utf-8")
        assert (site_dir / md).read_text(encoding="utf-8") == source, f"{md} is not the source"


def test_figures_page_numbers_are_the_chapters_numbers(site_dir):
    """The Figures page names each figure by the number its chapter's caption shows
    (Sphinx numbers them through the book; the runner predicts it)."""
    page = (site_dir / "figure-index.html").read_text(encoding="utf-8")
    heads = re.findall(r'<a class="reference internal" href="(chapters/[^"#]+)#([^"]+)">'
                       r'<span class="std std-ref">Figure (\d+)</span>', page)
    assert len(heads) >= 10, "the Figures page heads too few figures with a number"
    numbers = [int(n) for _, _, n in heads]
    assert numbers == list(range(1, len(numbers) + 1)), numbers
    for chapter, target, number in heads:
        html = (site_dir / chapter).read_text(encoding="utf-8")
        at = html.index(f'id="{target}"')
        shown = re.search(r'caption-number">Figure (\d+)', html[at:])
        assert shown and shown.group(1) == number, (chapter, target, number)


def _search_index(site: Path) -> dict:
    text = (site / "searchindex.js").read_text(encoding="utf-8")
    return json.loads(text[text.index("(") + 1 : text.rindex(")")])


def test_execution_report_and_figure_index_are_not_searched(site_dir):
    index = _search_index(site_dir)
    docs = index["docnames"]
    searched = {docs.index(landing_page(site_dir).removesuffix(".html")),
                docs.index("chapters/05_chirality")}

    def docs_of(entry) -> set[int]:
        if isinstance(entry, int):
            return {entry}
        return {i if isinstance(i, int) else i[0] for i in entry}

    indexed = set()
    for group in ("terms", "titleterms"):
        for entry in index[group].values():
            indexed |= docs_of(entry)
    assert searched <= indexed, "the check itself: searched pages must be indexed"
    for name in NOT_SEARCHED:
        i = docs.index(name)
        assert i not in indexed, f"{name} is in the search index"


def test_search_finds_the_chapter_first_and_shows_no_tex(seen):
    search = seen["__search__"]
    assert search and "error" not in search, f"the search page failed: {search}"
    assert search["hooked"], "the search page's snippets are not passed through nflag-search.js"
    assert search["plain"] == "kD, ω0T", search["plain"]
    results = search["results"]
    assert results, "searching 'chirality' found nothing"
    hrefs = [r["href"].split("?")[0].split("#")[0] for r in results]
    assert hrefs[0].endswith("chapters/05_chirality.html"), hrefs
    assert not any(h.endswith(f"{n}.html") for h in hrefs for n in NOT_SEARCHED), hrefs
    for r in results:
        assert not _RAW_TEX.findall(r["summary"]), (r["href"], r["summary"])


def test_the_page_checks_can_fail(tmp_path):
    """The harness: a page that is too wide, shows markup and a label, is caught."""
    (tmp_path / "bad.html").write_text(
        "<html><body><main><p>See {cite:t}`x` and eq:75 and (81d2a).</p>"
        "<div style='width:2000px'>wide</div></main></body></html>"
    )
    with serve(tmp_path) as server:
        page = open_pages(server, ["bad.html"])["pages"]["bad.html"]
    assert page["layout"][390]["scrollWidth"] > page["layout"][390]["clientWidth"]
    assert "{cite" in page["inner_text"]
    hits = {m.group(0) for _, p in _label_patterns() for m in p.finditer(page["inner_text"])}
    assert {"eq:75", "81d2a"} <= hits



# ---- the generated pages' text, without a browser ----------------------------------


@pytest.mark.parametrize(
    ("tex", "plain"),
    [
        (r"\omega_{0T}", "ω0T"),
        (r"k_{D}", "kD"),
        (r"10^{-3}", "10⁻³"),
        (r"\mathcal{A}", "A"),
        (r"\frac{\kappa}{k_F}", "κ/kF"),
        (r"\omega_0^\ast", "ω0*"),
        (r"\omega_0^*", "ω0*"),
        (r"k_D = \delta k_F", "kD = δkF"),
        (r"[\ln(2L/d) + 1/2]^{-1}", "[ln(2L/d) + 1/2]⁻¹"),
        (r"\frac{2L - 1}{L}", "(2L - 1)/L"),
        (r"a \times b", "a × b"),
    ],
)
def test_plain_math_leaves_no_tex(tex, plain):
    from nflag_book.pages import plain_math

    assert plain_math(tex) == plain


@pytest.mark.parametrize("markdown", [
    r"The onset spin $\omega_0^*$ of model (ii), *E. coli* and **bold**, {paper}`eq:75`.",
    "A [link](https://example.org) and `code`, a lone * star.",
])
def test_plain_text_is_the_same_when_applied_twice(markdown):
    """Titles are stored as plain text and converted again on the Figures page: a
    second pass must change nothing (it once dropped the star of omega_0^*)."""
    from nflag_book.pages import plain_text

    once = plain_text(markdown)
    assert "$" not in once and "\\" not in once and "**" not in once
    assert plain_text(once) == once


def test_figure_bibtex_has_a_short_plain_title_and_a_url():
    from nflag_book import pages as generated

    cite = generated.Citation.load(ROOT / "CITATION.cff")
    caption = ("Growth rate of the $\\omega_{0T}$ branch of {paper}`fig_mostunst` against "
               "*E. coli* lengths, " + "far beyond the paper's range, " * 6 + "as in eq:75. Rest.")
    fig = {"label": "x-y", "caption": caption, "chapter": "01_rft", "params_sha256": "0" * 64,
           "paper_figure": {"label": "fig_mostunst", "name": "Fig. 4"}}
    entry = generated.bibtex_for_figure(fig, cite, "9.9.9", "b" * 40, "2026",
                                    url=generated.figure_url("https://o.github.io/nflag/", "x-y"))
    title = re.search(r"title\s*=\s*\{\{(.*)\}\},", entry).group(1)
    assert len(title) <= generated.TITLE_LIMIT
    assert "$" not in title and "\\" not in title and "{" not in title, title
    assert title.startswith("Growth rate of the ω0T branch of Fig. 4 against E. coli lengths")
    assert re.search(r"url\s*=\s*\{https://o\.github\.io/nflag/figure-index\.html#figure-x-y\}",
                     entry)
    assert generated.reproduces(fig) == "Fig. 4"
    assert generated.reproduces({"paper_figure": {"label": "fig_Nflag", "panel": "a"}}) == (
        "Fig. 2(a)")
    assert generated.reproduces({"paper_figure": {"label": "no-such-label"}}) is None
    assert generated.reproduces({"label": "x"}) is None


def test_figure_names_are_read_from_the_glue_directives():
    from nflag_book.pages import figure_names

    text = ("```{glue:figure} a-b\n:name: fig-a-b\n:align: center\n\ncap\n```\n"
            "```{glue:figure} c-d\n:align: center\n\ncap\n```\n")
    assert figure_names(text) == {"a-b": "fig-a-b"}


def test_the_errata_page_names_equations_by_their_printed_numbers(seen):
    """Every equation an erratum is about appears on the Errata page under the number
    the paper prints for it (and its label nowhere: the label test above)."""
    from nflag.paper.errata import registry
    from nflag.paper.numbering import equation_name, paper_numbering

    table = paper_numbering()
    labels = {*table.equations, *table.unlabelled, *table.unnumbered}
    text = seen["chapters/91_errata.html"]["inner_text"]
    missing, checked = {}, 0
    for e in registry():
        for label in re.findall(r"(?:eq|Eq):[\w.]+(?:\+\d+)?", e.where):
            label = label.rstrip(".")
            if label in labels:
                checked += 1
                if equation_name(label) not in text:
                    missing[e.key] = (label, equation_name(label))
    assert checked > 10, f"only {checked} equations named by the errata's places"
    assert not missing, f"printed numbers missing from the Errata page: {missing}"
