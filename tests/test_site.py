"""The built site, opened page by page in a real headless browser.

The site under test is the quick build (``book/_build/quick/_build/html``, made by
``make test``) unless ``NFLAG_SITE_DIR`` names another one, e.g. the book itself::

    NFLAG_SITE_DIR=book/_build/html .venv/bin/python -m pytest -m site tests/test_site.py

It is served on 127.0.0.1; every request to any other host is aborted and recorded.
Debian's chromium is driven by the playwright package (never ``playwright install``).
"""

from __future__ import annotations

import html.parser
import json
import re
from pathlib import Path
from urllib.parse import unquote, urljoin, urlsplit

import pytest

from tests.site_support import (
    _RAW_TEX,
    QUICK_SITE,
    ROOT,
    SPHINX_PAGES,
    _parse,
    _toc,
    landing_page,
    open_pages,
    serve,
)

pytestmark = pytest.mark.site


def test_glued_numbers_match_the_snapshot(site_dir) -> None:
    """Every number the chapters glue equals the stored snapshot to 1e-12 (the proof that a
    refactoring changed no result; scripts/glue_snapshot.py writes it after an intended
    change).  The quick site is checked against the quick profile's snapshot, the book
    (NFLAG_SITE_DIR=book/_build/html) against the full one."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("glue_snapshot",
                                                  ROOT / "scripts" / "glue_snapshot.py")
    assert spec is not None and spec.loader is not None
    snap = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(snap)
    quick = site_dir == QUICK_SITE
    chapters = (ROOT / "book" / "_build" / "quick" / "src" / "chapters" if quick
                else ROOT / "book" / "chapters")
    stored = json.loads((ROOT / "tests" / "data" /
                         f"glue-{'quick' if quick else 'full'}.json").read_text())
    core = stored.get("_blas", {}).get("core")
    if core != snap.current_core():
        # Under another BLAS core the numbers agree only to round-off amplified by the
        # computation (fitted rates, error estimates: up to ~10 % of a 1e-4 fit error in
        # the quick profile); the snapshot proves refactorings on the core it was taken on.
        pytest.skip(f"glue snapshot taken under the OpenBLAS core {core}, this machine "
                    f"computes with {snap.current_core()} (compare by hand: "
                    "scripts/glue_snapshot.py check, cross-core tolerance)")
    now = snap.snapshot(chapters)
    assert sum(len(v) for k, v in stored.items() if not k.startswith("_")) > 300
    assert snap.differences(now, stored) == []


def test_every_page_loads_without_javascript_errors(browser_report):
    bad = {name: r["errors"] for name, r in browser_report["pages"].items() if r["errors"]}
    assert not bad


def test_no_request_leaves_loopback(browser_report):
    assert browser_report["offsite"] == []
    for name, r in browser_report["pages"].items():
        for url in r["requests"]:
            host = urlsplit(url).hostname
            assert url.startswith(("data:", "blob:")) or host in {"127.0.0.1", "localhost"}, (
                name,
                url,
            )


def test_math_is_typeset_on_every_page_that_has_math(browser_report, site_dir):
    pages_with_math = {n: r for n, r in browser_report["pages"].items() if r["math"]}
    assert landing_page(site_dir) in pages_with_math, "the landing page's $N$ is not math"
    assert any(n.startswith("chapters/") for n in pages_with_math)
    for name, r in pages_with_math.items():
        assert r["typeset"] == r["math"], (
            f"{name}: {r['math'] - r['typeset']} math element(s) not typeset"
        )




def test_no_page_shows_raw_tex(browser_report):
    for name, r in browser_report["pages"].items():
        found = _RAW_TEX.findall(r["text"])
        assert not found, f"{name} shows raw TeX: {found[:5]}"


def test_every_image_loads(browser_report):
    total = 0
    for name, r in browser_report["pages"].items():
        for img in r["images"]:
            total += 1
            assert img["ok"], f"{name}: image {img['src']} did not load"
    assert total >= 2, "the site should show at least the chapter figures"


def test_internal_links_resolve(site_dir, pages):
    parsed = {name: _parse(site_dir / name) for name in pages}
    checked = 0
    for name, links in parsed.items():
        for href in links.hrefs:
            target = urljoin(f"http://site/{name}", href)
            parts = urlsplit(target)
            if parts.netloc != "site" or parts.scheme != "http":
                continue  # a link to another site is not loaded, only offered
            rel = unquote(parts.path.lstrip("/")) or "index.html"
            path = site_dir / rel
            if path.is_dir():
                path, rel = path / "index.html", f"{rel.rstrip('/')}/index.html"
            assert path.is_file(), f"{name}: link {href!r} points to missing {rel}"
            if parts.fragment and rel.endswith(".html"):
                ids = parsed[rel].ids if rel in parsed else _parse(path).ids
                assert parts.fragment in ids, (
                    f"{name}: link {href!r}: no #{parts.fragment} in {rel}"
                )
            checked += 1
    assert checked > 20


def test_nothing_is_loaded_from_another_host_even_on_interaction(site_dir, pages):
    # The browser test sees what loads at page load; this catches resources that would
    # load later (scripts, styles, fonts) by scanning the HTML and the CSS.
    for name in pages:
        for url in _parse(site_dir / name).loads:
            assert not re.match(r"^(https?:)?//", url), f"{name} loads {url}"
    for css in site_dir.joinpath("_static").rglob("*.css"):
        for url in re.findall(r"url\(\s*['\"]?([^'\")]+)", css.read_text(errors="replace")):
            assert not re.match(r"^(https?:)?//", url), f"{css.name} loads {url}"


def test_pages_are_the_manifest_pages(site_dir, pages):
    toc = _toc(site_dir)
    docs = [toc["root"]] + [c["file"] for part in toc["parts"] for c in part["chapters"]]
    expected = {f"{d}.html" for d in docs}
    assert expected <= set(pages), expected - set(pages)
    assert set(pages) - expected <= SPHINX_PAGES, set(pages) - expected - SPHINX_PAGES
    # The landing page's navigation links every other page (relative to its directory).
    landing = landing_page(site_dir)
    nav = {urljoin(landing, h).split("#")[0] for h in _parse(site_dir / landing).hrefs}
    for d in docs[1:]:
        assert f"{d}.html" in nav, f"{d} is not in the navigation"


def _plain_text(path: Path) -> str:
    return html.unescape(re.sub(r"<[^>]+>", "", path.read_text(encoding="utf-8")))


def test_figures_page_offers_downloads_and_bibtex(site_dir):
    page = (site_dir / "figure-index.html").read_text()
    labels = re.findall(r'id="figure-([a-z0-9-]+)"', page)
    assert labels, "the Figures page lists no figure"
    text = _plain_text(site_dir / "figure-index.html")
    for label in labels:
        for ext in ("pdf", "svg", "png"):
            assert re.search(rf'href="_downloads/[0-9a-f]+/{label}\.{ext}"', page), (label, ext)
            assert any((site_dir / "_downloads").rglob(f"{label}.{ext}")), (label, ext)
        entry = re.search(r"@misc\{nflag-fig-" + re.escape(label) + r",(.*?)\n\}", text, re.S)
        assert entry, f"no BibTeX entry for {label}"
        assert label in entry.group(1) and "version" in entry.group(1)


def test_execution_report_lists_every_chapter(site_dir, pages):
    chapters = [p for p in pages if p.startswith("chapters/")]
    assert chapters
    links = _parse(site_dir / "execution-report.html").hrefs
    for ch in chapters:
        assert any(h.split("#")[0] == ch for h in links), f"{ch} missing from the report"
    text = _plain_text(site_dir / "execution-report.html")
    assert len(re.findall(r"\d+\.\d s", text)) >= len(chapters), "run times missing"
    assert len(re.findall(r"(executed|reused)", text)) >= len(chapters), "statuses missing"


def test_the_browser_checks_can_fail(tmp_path):
    """The harness itself: a page that breaks every rule must be caught on each count."""
    (tmp_path / "bad.html").write_text(
        "<html><body><main><p>Raw $x^2$ here.</p><span class='math'>\\(y\\)</span>"
        "<img src='http://offsite.invalid/pixel.png'><img src='missing.png'>"
        "<script>new WebSocket('ws://offsite.invalid/feed');</script>"
        "<script>notAFunction();</script></main></body></html>"
    )
    with serve(tmp_path) as server:
        report = open_pages(server, ["bad.html"])
    r = report["pages"]["bad.html"]
    assert sorted(report["offsite"]) == ["http://offsite.invalid/pixel.png",
                                         "ws://offsite.invalid/feed"]
    assert any("notAFunction" in e for e in r["errors"])
    assert (r["math"], r["typeset"]) == (1, 0)
    assert [i["ok"] for i in r["images"]] == [False, False]
    assert _RAW_TEX.findall(r["text"])
