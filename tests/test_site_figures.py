"""The book's figures on the built site: legible in the text column, linked to their
files under their labels, described by their alt text, readable in dark mode.

Like ``tests/test_site.py`` (whose fixtures and server this module reuses) it checks
the quick build unless ``NFLAG_SITE_DIR`` names another site.  Each figure's smallest
text and size come from its sidecar (written by :func:`nflag.plot.figures.save`); the
width the figure is shown at comes from the browser.
"""

from __future__ import annotations

import html
import io
import json
import re
from pathlib import Path
from urllib.parse import unquote, urljoin, urlsplit

import pytest

from tests.site_support import (
    _FIGURES,
    _LOAD_IMAGES,
    CHROMIUM,
    CHROMIUM_ARGS,
    ROOT,
    WIDTHS,
    serve,
)

pytestmark = pytest.mark.site

# The screen the requirement names (a common laptop) and the smallest text on it.
SCREEN = {"width": WIDTHS[0], "height": 900}
MIN_CSS_PX = 10.0
# The full-size PNG a reader opens on a phone: zoomed until its smallest text reads
# 10 CSS px on a 2x display, that text must span 20 of the file's own pixels, or
# the phone shows it upscaled (blurred).
MIN_PNG_PX = 20.0


def _figures_dir(site: Path) -> Path:
    """Where the built site's figures and sidecars are (quick tree or the book)."""
    quick = site.parents[1] / "src" / "figures"
    return quick if quick.is_dir() else ROOT / "book" / "figures"


def _open_dark(site: Path, names: list[str]) -> dict:
    """Each chapter page at 1366 px in the theme's dark mode: its figures, each with a
    screenshot of the image as painted."""
    if not CHROMIUM.exists():
        pytest.fail(f"{CHROMIUM} not found: install Debian's chromium (apt-get install chromium)")
    from playwright.sync_api import sync_playwright

    out: dict[str, list[dict]] = {}
    with serve(site) as server, sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=str(CHROMIUM), args=CHROMIUM_ARGS)
        context = browser.new_context(viewport=SCREEN, color_scheme="dark")
        # Nothing measured here depends on typeset math (images, their widths, caption
        # links and words), and typesetting a chapter costs a core for a second or two.
        context.route(re.compile("mathjax", re.IGNORECASE), lambda route: route.abort())
        # The theme's own switch: pydata-sphinx-theme reads the mode from here.
        context.add_init_script("localStorage.setItem('mode', 'dark');"
                                "localStorage.setItem('theme', 'dark');")
        for name in names:
            page = context.new_page()
            page.goto(server + name, wait_until="domcontentloaded", timeout=120_000)
            page.evaluate(_LOAD_IMAGES)
            figs = page.evaluate(_FIGURES)
            assert page.evaluate("document.documentElement.dataset.theme") == "dark", name
            for fig, img in zip(figs, page.locator("main figure img").all(), strict=True):
                img.scroll_into_view_if_needed()
                fig["shot"] = img.screenshot()
            out[name] = figs
            page.close()
        context.close()
        browser.close()
    return out


@pytest.fixture(scope="session")
def chapter_pages(site_dir) -> list[str]:
    """The chapter pages that show figures (by the chapters the sidecars name): the
    others have nothing for these checks to measure."""
    with_figures = {json.loads(p.read_text(encoding="utf-8")).get("chapter")
                    for p in _figures_dir(site_dir).glob("*.json")}
    names = sorted(p.relative_to(site_dir).as_posix()
                   for p in (site_dir / "chapters").glob("*.html") if p.stem in with_figures)
    assert names, "the site has no chapter pages with figures"
    return names


@pytest.fixture(scope="session")
def figures_shown(chapter_pages, browser_report) -> dict[str, list[dict]]:
    # Measured at 1366 px in the one pass that opens every page (tests/conftest.py).
    shown = {name: browser_report["pages"][name]["figures"] for name in chapter_pages}
    assert sum(map(len, shown.values())) >= 2, "the chapters should show figures"
    return shown


def _label(src: str) -> str:
    """The figure's label from its image's file name (``_images/<label>.png``)."""
    return Path(unquote(urlsplit(src).path)).stem


def _sidecar(site: Path, label: str) -> dict:
    path = _figures_dir(site) / f"{label}.json"
    assert path.is_file(), f"figure image {label}.png has no sidecar {path} (not a saved figure)"
    return json.loads(path.read_text(encoding="utf-8"))


def _each(figures_shown):
    for page, figs in figures_shown.items():
        for fig in figs:
            yield page, fig


def test_every_figure_text_is_at_least_10_css_px_at_1366(site_dir, figures_shown):
    """min_pt x (shown px / width in) / 72 >= 10 for every figure, named when it fails."""
    small = []
    for page, fig in _each(figures_shown):
        meta = _sidecar(site_dir, _label(fig["src"]))
        assert meta.get("min_text_pt"), f"{page}: figure {meta['label']} records no text size"
        px = meta["min_text_pt"] * fig["shown"] / meta["size_in"][0] / 72.0
        if px < MIN_CSS_PX:
            small.append(f"{page}: figure {meta['label']}: {meta['min_text']!r} at "
                         f"{meta['min_text_pt']:g} pt is {px:.1f} px, shown {fig['shown']:.0f} px "
                         f"wide for {meta['size_in'][0]:g} in")
    assert not small, "text below 10 CSS px at 1366 px:\n" + "\n".join(small)


def test_full_size_png_stays_sharp_when_enlarged_on_a_phone(site_dir, figures_shown):
    """A two-panel figure is ~360 px wide on a 390-px phone: the reader taps it open and
    zooms; the file must then have the pixels for its smallest text (MIN_PNG_PX)."""
    blurred = []
    for page, fig in _each(figures_shown):
        meta = _sidecar(site_dir, _label(fig["src"]))
        px = meta["min_text_pt"] * meta["png_px"][0] / meta["size_in"][0] / 72.0
        if px < MIN_PNG_PX:
            blurred.append(f"{page}: figure {meta['label']}: {meta['min_text']!r} at "
                           f"{meta['min_text_pt']:g} pt spans {px:.1f} px of the PNG")
    assert not blurred, "smallest text under 20 px in the full-size PNG:\n" + "\n".join(blurred)


def test_every_figure_image_links_to_its_full_size_png(site_dir, figures_shown):
    for page, fig in _each(figures_shown):
        label = _label(fig["src"])
        assert fig["href"], f"{page}: figure {label} is not a link"
        target = site_dir / unquote(urlsplit(urljoin(page, fig["href"])).path)
        original = _figures_dir(site_dir) / f"{label}.png"
        assert Path(target).name == f"{label}.png", (page, fig["href"])
        assert target.read_bytes() == original.read_bytes(), (page, label)
        assert fig["natural"] == _sidecar(site_dir, label)["png_px"][0], (page, label)


def test_every_caption_offers_png_pdf_svg_under_the_label(site_dir, figures_shown):
    for page, fig in _each(figures_shown):
        label = _label(fig["src"])
        assert re.search(r"Files: PNG · PDF · SVG\.\s*$", fig["caption"]), (page, fig["caption"])
        for fmt in ("png", "pdf", "svg"):
            hits = [h for h in fig["files"] if Path(unquote(urlsplit(h).path)).name
                    == f"{label}.{fmt}"]
            assert hits, f"{page}: figure {label}: no {fmt.upper()} link in its caption"
            target = site_dir / unquote(urlsplit(urljoin(page, hits[0])).path)
            assert target.read_bytes() == (_figures_dir(site_dir) / f"{label}.{fmt}").read_bytes()


def test_alt_text_says_what_the_figure_shows(site_dir, figures_shown):
    for page, fig in _each(figures_shown):
        label, alt = _label(fig["src"]), fig["alt"] or ""
        assert len(alt.split()) >= 3, f"{page}: figure {label}: alt text {alt!r}"
        # Never a file name, a hash or TeX/MyST markup.
        assert not re.search(r"\.(png|svg|pdf)\b|[0-9a-f]{16}|[$\\{}`]", alt), (page, label, alt)
        # The same words the Figures page (and anyone reading the sidecar) gets.
        assert alt == _sidecar(site_dir, label)["alt"], (page, label)


def test_caption_names_the_paper_figure_it_reproduces(site_dir, figures_shown):
    from nflag.paper import numbering

    for page, fig in _each(figures_shown):
        meta = _sidecar(site_dir, _label(fig["src"]))
        paper = meta.get("paper_figure")
        # Sphinx typesets the apostrophe as a right single quote.
        caption = fig["caption"].replace("\u2019", "'")
        if paper:
            assert paper["name"] == numbering.name(paper["label"])
            panel = f"({paper['panel']})" if "panel" in paper else ""
            said = f"Reproduces the paper's {paper['name']}{panel}."
            assert said in caption, (page, meta["label"])
        else:
            assert "Reproduces the paper's" not in caption, (page, meta["label"])


def test_figures_page_says_which_paper_figure_each_reproduces(site_dir):
    """Every figure whose sidecar names a figure of the paper is headed on the Figures page
    by that figure's printed number (the page had read a key no sidecar has, and said it of
    none)."""
    from nflag_book.pages import reproduces

    page = (site_dir / "figure-index.html").read_text(encoding="utf-8")
    # Sphinx typesets the apostrophe as a right single quote.
    text = " ".join(html.unescape(re.sub(r"<[^>]+>", " ", page)).split()).replace("\u2019", "'")
    sidecars = [json.loads(p.read_text()) for p in sorted(_figures_dir(site_dir).glob("*.json"))]
    said = [reproduces(m) for m in sidecars if m.get("paper_figure")]
    assert len(said) >= 4, said
    for name in said:
        assert f"reproduces the paper's {name}" in text, name


def _luminance(rgb):
    """WCAG relative luminance of sRGB pixels (array ``(..., 3)`` of 0-255)."""
    import numpy as np

    c = np.asarray(rgb, dtype=float) / 255.0
    lin = np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)
    return lin @ np.array([0.2126, 0.7152, 0.0722])


def test_figures_are_readable_in_dark_mode(site_dir, chapter_pages):
    """In the theme's dark mode each figure, as the browser paints it, keeps the text
    contrast WCAG asks of body text (4.5:1) between its ink and its ground."""
    import numpy as np
    from PIL import Image

    # The ground and ink come from the one style: two pages with several figures each
    # stand for all (each page costs a screenshot per figure).
    shown = _open_dark(site_dir, chapter_pages[:2])
    checked = 0
    for page, fig in _each(shown):
        with Image.open(io.BytesIO(fig["shot"])) as shot:
            lum = np.sort(_luminance(np.asarray(shot.convert("RGB"))).ravel())
        # Most of a plot is its ground; its darkest half-percent is the ink of its text.
        ground, ink = lum[lum.size // 2], lum[lum.size // 200]
        contrast = (max(ground, ink) + 0.05) / (min(ground, ink) + 0.05)
        assert contrast >= 4.5, f"{page}: figure {_label(fig['src'])}: contrast {contrast:.1f}"
        checked += 1
    assert checked >= 2
