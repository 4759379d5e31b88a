"""The figures on a reader's screen: the smallest text a figure draws is measured, the
style keeps it legible in the book's column, and the sidecar records what the site's
browser test (tests/test_site_figures.py) needs."""

from __future__ import annotations

import json

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from PIL import Image

from nflag.plot import drawing as dr
from nflag.plot import figures, provenance
from nflag.validation import ParameterError

# The sphinx-book-theme column a figure is shown in on a 1366-px screen, in CSS px
# (measured with headless chromium on the quick build: the figure image's width).
COLUMN_PX_AT_1366 = 740.8


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def test_smallest_text_counts_only_what_is_drawn():
    with figures.style():
        fig, (a, b) = plt.subplots(1, 2, figsize=figures.figsize(2, 0.4))
        a.plot([0, 1], [0, 1])
        a.set_xlabel("length")
        b.axis("off")  # its tick labels are never drawn
        hidden = a.text(0.5, 0.5, "hidden", fontsize=3)
        hidden.set_visible(False)
        a.text(0.2, 0.2, "   ", fontsize=2)  # blank: nothing to read
        assert figures.smallest_text(fig).points == figures.MIN_TEXT_PT
        b.text(0.5, 0.5, "tiny", fontsize=5.5)
        assert figures.smallest_text(fig) == figures.TextSize(5.5, "tiny")


def test_smallest_text_reads_mathtext_at_its_base_size():
    with figures.style():
        fig, ax = plt.subplots()
        ax.set_axis_off()
        ax.text(0.5, 0.5, r"$k_{C}^{2}$", fontsize=9)
        assert figures.smallest_text(fig).points == 9


def test_smallest_text_of_a_figure_without_text_is_none():
    with figures.style():
        fig, ax = plt.subplots()
        ax.set_axis_off()
        assert figures.smallest_text(fig) is None
    with pytest.raises(TypeError):
        figures.smallest_text("not a figure")


def test_style_draws_no_text_below_its_floor():
    """Titles, labels, ticks, legend and its title, colour bar, suptitle and drawing
    labels, all at the style's defaults: none smaller than MIN_TEXT_PT."""
    with figures.style():
        fig, (a, b) = plt.subplots(1, 2, figsize=figures.figsize(2, 0.42))
        a.plot([1, 2], [3, 4], label="a line")
        a.set(title="title", xlabel="x", ylabel="y")
        a.legend(title="legend title")
        cs = b.contour(np.arange(9.0).reshape(3, 3))
        b.clabel(cs)
        fig.colorbar(cs, ax=b, label="colour")
        fig.suptitle("suptitle")
        dr.draw_vector(b, [0, 0, 0], [1, 0, 0], dr.TOP, text="$U$")
        dr.annotate_polygon(b, dr.polygon_geometry(3), dr.TOP)
        smallest = figures.smallest_text(fig)
    assert smallest.points >= figures.MIN_TEXT_PT, smallest


def test_drawing_labels_take_the_style_size_unless_told():
    with figures.style():
        _, ax = plt.subplots()
        dr.draw_vector(ax, [0, 0, 0], [1, 0, 0], dr.TOP, text="a")
        dr.draw_rotation(ax, [0, 0, 0], [0, 0, 1], dr.TOP, text="b")
        dr.label(ax, [0, 1, 0], "c", dr.TOP, fontsize=11)
        sizes = {t.get_text(): t.get_fontsize() for t in ax.texts}
    assert sizes == {"a": figures.STYLE["font.size"], "b": figures.STYLE["font.size"], "c": 11}


def test_style_text_reads_10_css_px_in_the_column_at_1366():
    """A full-width figure fills the column; a narrower one is shown at SCREEN_DPI."""
    for columns in (1, 1.5, figures.MAX_COLUMNS):
        width_in = figures.figsize(columns)[0]
        shown = min(COLUMN_PX_AT_1366, width_in * figures.SCREEN_DPI)
        assert figures.MIN_TEXT_PT * shown / width_in / 72 >= 10, columns
    # and the full-size PNG draws it with 20 px or more (sharp when enlarged on a phone)
    assert figures.MIN_TEXT_PT * figures.STYLE["savefig.dpi"] / 72 >= 20


def test_figsize_refuses_figures_wider_than_the_page():
    assert figures.figsize(figures.MAX_COLUMNS)[0] == figures.MAX_COLUMNS * figures.COLUMN_WIDTH
    with pytest.raises(ParameterError, match="width"):
        figures.figsize(2.5)
    with pytest.raises(ParameterError, match="aspect"):
        figures.figsize(1, float("nan"))


def test_style_keeps_an_opaque_white_ground(tmp_path):
    """Dark mode: a figure with a transparent ground would draw black text on black."""
    with figures.style():
        fig, ax = plt.subplots()
        ax.plot([0, 1], [0, 1])
        saved = figures.save(fig, "ground", caption="A line.", chapter="t", params={},
                             outdir=tmp_path)
    with Image.open(saved.files["png"]) as png:
        img = png.convert("RGBA")
    assert img.getpixel((0, 0)) == (255, 255, 255, 255)
    assert np.asarray(img)[..., 3].min() == 255


def test_text_cut_by_the_figure_edge_is_found_and_refused(tmp_path):
    """A legend or label wider than its figure would be cut in every file (Fig. 9's
    legend was): save refuses it, naming the text; text inside the edge passes."""
    with figures.style():
        fig, ax = plt.subplots(figsize=figures.figsize(1, 0.6))
        ax.plot([0, 1], [0, 1], label="a line")
        ax.legend(loc="upper left")
        ax.set_xlabel("length")
        assert figures.clipped_text(fig) == []
        fig.text(0.9, 0.5, "a long note at the right edge")
        fig.text(0.5, -0.05, "below")
        cut = figures.clipped_text(fig)
        assert [c.split(" by ")[0] for c in cut] == ["'a long note at the right edge'",
                                                     "'below'"]
        over = float(cut[0].split(" by ")[1].removesuffix(" pt"))
        assert over > 10 * figures.CLIP_TOLERANCE_PT
        with pytest.raises(ValueError, match=r"beyond the figure's edge.*a long note"):
            figures.save(fig, "cut", caption="A line.", chapter="t", params={},
                         outdir=tmp_path)
    assert not list(tmp_path.iterdir()), "a refused figure wrote files"


def test_sidecar_records_sizes_and_smallest_text(tmp_path):
    with figures.style():
        fig, ax = plt.subplots(figsize=figures.figsize(2, 0.4))
        ax.plot([0, 1], [0, 1])
        ax.text(0.5, 0.5, "note", fontsize=7)
        saved = figures.save(fig, "sizes", caption="A line. With a note.", chapter="t",
                             params={}, outdir=tmp_path, title="A line.", alt="A rising line.")
    meta = json.loads(saved.sidecar.read_text())
    with Image.open(saved.files["png"]) as png:
        assert meta["png_px"] == list(png.size)
    assert meta["size_in"] == pytest.approx(list(fig.get_size_inches()))
    assert meta["png_px"][0] == round(meta["size_in"][0] * figures.STYLE["savefig.dpi"])
    assert (meta["min_text_pt"], meta["min_text"]) == (7, "note")
    assert (meta["title"], meta["alt"]) == ("A line.", "A rising line.")
    assert "paper_figure" not in meta


def test_sidecar_names_the_paper_figure_reproduced(tmp_path):
    from nflag.paper import numbering

    with figures.style():
        fig = plt.figure()
        saved = figures.save(fig, "paper", caption="Rates.", chapter="t", params={},
                             outdir=tmp_path, paper_figure="fig_mostunst")
        meta = json.loads(saved.sidecar.read_text())
        assert meta["paper_figure"] == {"label": "fig_mostunst",
                                        "name": numbering.name("fig_mostunst")}
        assert meta["paper_figure"]["name"] == "Fig. 4"  # the paper's \label{fig_mostunst}
        with pytest.raises(ParameterError, match="paper_figure"):
            figures.save(fig, "paper", caption="Rates.", chapter="t", params={},
                         outdir=tmp_path, paper_figure="fig:4")
        with pytest.raises(ValueError, match="alt"):
            figures.save(fig, "paper", caption="Rates.", chapter="t", params={},
                         outdir=tmp_path, alt=" ")
        # A panel of the paper's figure: Fig. 2(a).
        saved = figures.save(fig, "panel", caption="Polygon.", chapter="t", params={},
                             outdir=tmp_path, paper_figure="fig_Nflag", paper_panel="a")
        assert json.loads(saved.sidecar.read_text())["paper_figure"] == {
            "label": "fig_Nflag", "name": "Fig. 2", "panel": "a"}
        # The one way the caption and the Figures page name it.
        assert provenance.paper_figure_name("fig_Nflag", "a") == "Fig. 2(a)"
        assert provenance.paper_figure_name("fig_mostunst") == "Fig. 4"
        for bad in ("A", "ab", "(a)", 1):
            with pytest.raises(ParameterError, match="paper_panel must be one lower-case"):
                figures.save(fig, "panel", caption="Polygon.", chapter="t", params={},
                             outdir=tmp_path, paper_figure="fig_Nflag", paper_panel=bad)
        with pytest.raises(ParameterError, match="paper_panel needs paper_figure"):
            figures.save(fig, "panel", caption="Polygon.", chapter="t", params={},
                         outdir=tmp_path, paper_panel="a")


@pytest.mark.parametrize(
    "caption, plain",
    [
        (r"Rate $\lambda_{\max}$ against $L/R$.", "Rate λmax against L/R."),
        (r"The constants $k_C \propto L^3$ of eq. {paper}`eq:75`.",
         "The constants kC ∝ L³ of eq. (31)."),
        (r"**Bold**, *emphasis*, `code`, [a link](x.md) and $\frac{1}{2}\,\mathrm{Re}\,z$.",
         "Bold, emphasis, code, a link and 1/2 Re z."),
        (r"See {numref}`fig-x` and $\hat{\mathbf{e}}_z$.", "See fig-x and ez."),
    ],
)
def test_captions_read_as_plain_text_for_alt_and_titles(caption, plain):
    from nflag_book.pages import plain_text

    assert plain_text(caption) == plain


def test_each_branch_has_one_colour_under_every_name():
    """A branch keeps its colour from figure to figure, however the code names it; the
    four are distinct and follow the default cycle in the paper's order (eqs. (74)-(75))."""
    for branch, colour in figures.BRANCH_COLORS.items():
        assert {figures.branch_color(n) for n in
                (branch, f"A_{branch}", f"omega0{branch}", f"nu0{branch}")} == {colour}
    assert len(set(figures.BRANCH_COLORS.values())) == 4
    with figures.style():
        cycle = matplotlib.rcParams["axes.prop_cycle"].by_key()["color"]
    from nflag.polygon.closed_form import RATE_NAMES

    assert [figures.branch_color(k) for k in RATE_NAMES] == cycle[:4]
    for bad in ("A_TR3", "omega0X", "", None):
        with pytest.raises(ValueError, match="names no rigid-body branch"):
            figures.branch_color(bad)
