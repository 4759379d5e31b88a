"""Figure references and citations resolve with one lookup a build, to the same site
(nflag_book.repeated_lookups)."""

from __future__ import annotations

import collections
import io
import shutil
from pathlib import Path

import pytest

from tests.book.support import tree_digest

_PAGES = ("figs", "one", "two", "three")
_BIB = """@book{berg2003,
  author = {Berg, Howard C.},
  title = {E. coli in Motion},
  publisher = {Springer},
  year = {2003},
}
"""


def _project(src: Path) -> None:
    """Four pages: a figure (referenced on its own page too) and three that refer to it
    and cite a book; a bibliography on the last."""
    src.mkdir(parents=True)
    shutil.copy(Path(__file__).resolve().parents[2] / "book" / "_static" / "favicon.svg",
                src / "f.svg")
    (src / "refs.bib").write_text(_BIB, encoding="utf-8")
    (src / "index.rst").write_text(
        "Book\n====\n\n.. toctree::\n\n" + "".join(f"   {p}\n" for p in _PAGES),
        encoding="utf-8")
    (src / "figs.rst").write_text(
        "Figures\n=======\n\n.. _fig-x:\n\n.. figure:: f.svg\n\n   A caption.\n\n"
        "As :numref:`fig-x` shows.\n", encoding="utf-8")
    for page in _PAGES[1:]:
        tail = "\n.. bibliography::\n" if page == _PAGES[-1] else ""
        (src / f"{page}.rst").write_text(
            f"{page.title()}\n{'=' * len(page)}\n\nSee :numref:`fig-x` and "
            f":cite:t:`berg2003`.\n{tail}", encoding="utf-8")


def _build(src: Path, out: Path, extensions: list[str]) -> tuple[dict[str, str], str]:
    from sphinx.application import Sphinx
    from sphinx.util.docutils import docutils_namespace

    conf = {"extensions": ["sphinxcontrib.bibtex", *extensions], "numfig": True,
            "bibtex_bibfiles": ["refs.bib"], "bibtex_reference_style": "author_year",
            "html_theme": "basic"}
    warnings = io.StringIO()
    # Each build with docutils' registries as they were (two apps in one process).
    with docutils_namespace():
        app = Sphinx(str(src), None, str(out / "html"), str(out / "doctrees"), "html",
                     confoverrides=conf, status=None, warning=warnings, freshenv=True)
        app.build()
    # Sphinx pickles the environment and writes each page from a fresh reading: the
    # shared reading must not outlive the lookups.
    assert "get_doctree" not in vars(app.env)
    return tree_digest(out / "html"), warnings.getvalue()


@pytest.mark.slow
def test_figure_references_and_citations_look_up_once_and_build_the_same_site(
        tmp_path, monkeypatch):
    import pybtex.plugin
    from sphinx.environment import BuildEnvironment
    from sphinx.search.en import SearchEnglish

    src = tmp_path / "src"
    _project(src)
    reads: collections.Counter[str] = collections.Counter()
    backend_lookups = []
    stems: list[str] = []
    get_doctree = BuildEnvironment.get_doctree
    entry_points = pybtex.plugin.entry_points
    stem = SearchEnglish.stem

    def counted_stem(self, word):
        stems.append(word)
        return stem(self, word)

    def counted_get_doctree(self, docname):
        reads[docname] += 1
        return get_doctree(self, docname)

    def counted_entry_points(**kw):
        if kw == {"group": "pybtex.backends", "name": "plaintext"}:
            backend_lookups.append(kw)
        return entry_points(**kw)

    monkeypatch.setattr(BuildEnvironment, "get_doctree", counted_get_doctree)
    monkeypatch.setattr(pybtex.plugin, "entry_points", counted_entry_points)
    monkeypatch.setattr(SearchEnglish, "stem", counted_stem)
    # The plain-text backend registered by the second build stays registered.
    monkeypatch.setattr(pybtex.plugin, "_RUNTIME_PLUGINS",
                        {k: dict(v) for k, v in pybtex.plugin._RUNTIME_PLUGINS.items()})

    plain, plain_warnings = _build(src, tmp_path / "plain", [])
    plain_reads, plain_lookups, plain_stems = dict(reads), len(backend_lookups), list(stems)
    reads.clear()
    backend_lookups.clear()
    stems.clear()
    once, once_warnings = _build(src, tmp_path / "once", ["nflag_book.repeated_lookups"])

    assert plain_warnings == once_warnings == ""
    assert len(plain) > 10 and plain == once  # every file byte for byte
    html = (tmp_path / "once" / "html" / "two.html").read_text(encoding="utf-8")
    assert "Fig. 1" in html and "Berg" in html and "2003" in html
    # Four references to the figure: a reading of its page's doctree each; then none,
    # as the reading that numbered the figures serves them.
    assert plain_reads["figs"] - reads["figs"] == 4
    assert {d: n for d, n in plain_reads.items() if d != "figs"} == {
        d: n for d, n in reads.items() if d != "figs"}
    # Three citations: a search of the entry points for the backend each; then only the
    # two of the extension's setup (finding the class; pybtex's check as it registers it).
    assert plain_lookups == 3 and len(backend_lookups) == 2
    # The search index: a word stemmed once a page, then once a build.
    assert len(plain_stems) > len(set(plain_stems)) == len(stems) == len(set(stems))
