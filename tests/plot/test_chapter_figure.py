"""Chapter.figure (the book's glue for figures): what the page and the sidecar get."""

from __future__ import annotations

import json

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import pytest

from nflag.plot import figures, provenance


@pytest.fixture
def chapter(tmp_path, monkeypatch):
    from nflag_book.chapter import Chapter

    monkeypatch.setenv(provenance.FIGURES_DIR_ENV, str(tmp_path))
    return Chapter("04_general_n", params={"N_max": 4})


def _figure():
    fig, ax = plt.subplots(figsize=figures.figsize(2, 0.4))
    ax.plot([0, 1], [0, 1])
    return fig


def test_figure_names_the_paper_figure_it_reproduces(chapter, capsys):
    chapter.figure(_figure(), "rates", caption=r"Growth rates $\lambda$ against $N$. Dashed: fit.",
                   reproduces="fig_mostunst")
    meta = json.loads(chapter.saved[-1].sidecar.read_text())
    assert meta["caption"].endswith("Dashed: fit. Reproduces the paper's Fig. 4.")
    assert meta["paper_figure"] == {"label": "fig_mostunst", "name": "Fig. 4"}
    assert meta["title"] == meta["alt"] == "Growth rates λ against N."


def test_figure_names_the_panel_it_reproduces(chapter, capsys):
    chapter.figure(_figure(), "polygon", caption="The polygon.", reproduces="fig_Nflag",
                   panel="a")
    meta = json.loads(chapter.saved[-1].sidecar.read_text())
    assert meta["caption"] == "The polygon. Reproduces the paper's Fig. 2(a)."
    assert meta["paper_figure"]["panel"] == "a"


def test_figure_alt_and_title_can_be_given(chapter, capsys):
    chapter.figure(_figure(), "line", caption="A line.", alt="A straight rising line.",
                   title="Line")
    meta = json.loads(chapter.saved[-1].sidecar.read_text())
    assert (meta["alt"], meta["title"], meta["caption"]) == ("A straight rising line.", "Line",
                                                             "A line.")
    assert "paper_figure" not in meta


def test_figure_refuses_a_label_that_is_not_a_paper_figure(chapter):
    with pytest.raises(ValueError, match="reproduces"):
        chapter.figure(_figure(), "bad", caption="A line.", reproduces="eq:75")


def test_image_is_shown_at_the_screen_density_and_linked_files_are_named_by_label():
    from nflag_book.chapter import _file_links, _image_markdown

    fig = _figure()
    md = _image_markdown(fig, "rates", "Growth rates.")
    assert md.splitlines() == ["```{image} ../figures/rates.png", ":alt: Growth rates.",
                               f":width: {round(2 * figures.COLUMN_WIDTH * figures.SCREEN_DPI)}px",
                               "```"]
    assert _file_links("rates") == ("Files: {download}`PNG <../figures/rates.png>` · "
                                    "{download}`PDF <../figures/rates.pdf>` · "
                                    "{download}`SVG <../figures/rates.svg>`.")


def test_a_page_that_draws_nothing_imports_no_matplotlib_and_refuses_a_figure(tmp_path):
    import subprocess
    import sys

    code = ("import sys\n"
            "from nflag_book.chapter import Chapter\n"
            "ch = Chapter('90_verification', params={'spot_checks': 3}, draws=False)\n"
            "ch.number('n', 3)\n"
            "print('matplotlib' in sys.modules)\n")
    env = {"NFLAG_FIGURES_DIR": str(tmp_path), "PATH": "/usr/bin:/bin"}
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, env=env).stdout.split()
    assert out[-1] == "False"

    from nflag_book.chapter import Chapter

    page = Chapter("90_verification", params={"spot_checks": 3}, draws=False)
    with pytest.raises(ValueError, match="draws=False"):
        page.figure(_figure(), "rates", caption="Growth rates.")
    assert page.saved == [] and not list(tmp_path.iterdir())
