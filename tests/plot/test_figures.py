"""nflag.plot.figures: the book's style and the save-with-provenance helper."""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt
import numpy as np
import pytest
from PIL import Image

from nflag.plot import figures, provenance
from nflag.validation import ParameterError

PARAMS = {"n_per_panel": 32, "pitch": 2.22, "shapes": ["rod", "helix"]}


@pytest.fixture
def fig():
    with figures.style():
        f, ax = plt.subplots(figsize=figures.figsize())
        ax.loglog([1, 2, 4], [1, 4, 16], label=r"$k_F \propto L^3$")
        ax.set_xlabel(r"$L/R$")
        ax.legend()
    yield f
    plt.close(f)


def save(fig, outdir, **kw):
    args = {
        "caption": "Resistance of a rod, $k_C$ against $L$.",
        "chapter": "01_rft",
        "params": PARAMS,
        "outdir": outdir,
    }
    args.update(kw)
    return figures.save(fig, "rft-test-figure", **args)


def test_save_writes_three_formats_and_a_sidecar(fig, tmp_path):
    saved = save(fig, tmp_path)
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == [f"rft-test-figure.{ext}" for ext in ("json", "pdf", "png", "svg")]
    assert saved.files == {
        fmt: tmp_path / f"rft-test-figure.{fmt}" for fmt in ("pdf", "svg", "png")
    }
    assert tmp_path.joinpath("rft-test-figure.pdf").read_bytes().startswith(b"%PDF")
    assert tmp_path.joinpath("rft-test-figure.png").read_bytes().startswith(b"\x89PNG")
    ET.parse(tmp_path / "rft-test-figure.svg")  # well-formed XML


def test_save_leaves_the_figure_with_its_own_layout_engine(fig, tmp_path):
    # The files are written with no engine at all; afterwards each figure has the one
    # it had: constrained layout (the style's), or none when it was made without.
    engine = fig.get_layout_engine()
    save(fig, tmp_path)
    assert fig.get_layout_engine() is engine
    with figures.style():
        bare, _ = plt.subplots(layout="none")
        assert bare.get_layout_engine() is None
        save(bare, tmp_path)
        assert bare.get_layout_engine() is None
    plt.close(bare)


def test_sidecar_describes_the_files(fig, tmp_path):
    import hashlib

    saved = save(fig, tmp_path)
    meta = json.loads(saved.sidecar.read_text())
    assert meta["label"] == "rft-test-figure"
    assert meta["chapter"] == "01_rft"
    assert meta["params"] == PARAMS
    assert meta["params_sha256"] == provenance.params_hash(PARAMS)
    assert meta["nflag_version"] == provenance.nflag_version()
    for info in meta["files"].values():
        assert hashlib.sha256((tmp_path / info["name"]).read_bytes()).hexdigest() == info["sha256"]


def test_every_file_carries_its_provenance(fig, tmp_path, monkeypatch):
    monkeypatch.setenv(provenance.GIT_COMMIT_ENV, "0123456789abcdef")
    save(fig, tmp_path)
    phash = provenance.params_hash(PARAMS)

    png = Image.open(tmp_path / "rft-test-figure.png").text
    assert png["nflag:git_commit"] == "0123456789abcdef"
    assert png["nflag:chapter"] == "01_rft"
    assert png["nflag:params_sha256"] == phash
    assert png["nflag:nflag_version"] == provenance.nflag_version()

    pdf = (tmp_path / "rft-test-figure.pdf").read_bytes()
    keywords = re.search(rb"/Keywords \((.*?)\)\n", pdf).group(1).decode()
    assert "git_commit=0123456789abcdef" in keywords
    assert f"params_sha256={phash}" in keywords
    assert "chapter=01_rft" in keywords
    assert f"nflag_version={provenance.nflag_version()}" in keywords

    svg = (tmp_path / "rft-test-figure.svg").read_text()
    assert f"params_sha256={phash}" in svg and "git_commit=0123456789abcdef" in svg


def test_outputs_have_no_timestamps(fig, tmp_path):
    save(fig, tmp_path)
    assert b"/CreationDate" not in (tmp_path / "rft-test-figure.pdf").read_bytes()
    assert "<dc:date>" not in (tmp_path / "rft-test-figure.svg").read_text()


_DRAW = textwrap.dedent("""
    import sys
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np
    from nflag.plot import figures
    figures.use_style()
    fig, ax = plt.subplots()
    L = np.geomspace(0.1, 100, 50)
    for p, name in ((1, "k_C"), (2, "k_T"), (3, "k_F")):
        ax.loglog(L, L**p, label=f"${name}$")
    ax.set_xlabel("$L/R$ (µm)")
    ax.legend()
    figures.save(fig, "determinism-check", caption="Slopes $L$, $L^2$, $L^3$.",
                 chapter="01_rft", params={"n": 3}, outdir=sys.argv[1])
""")


@pytest.mark.slow
def test_two_clean_processes_give_byte_identical_files(tmp_path):
    # Separate interpreters with different hash seeds: what two clean builds do.
    outs = []
    for seed in ("1", "2"):
        out = tmp_path / f"run{seed}"
        env = {**os.environ, "PYTHONHASHSEED": seed, provenance.GIT_COMMIT_ENV: "abc"}
        subprocess.run([sys.executable, "-c", _DRAW, str(out)], check=True, env=env)
        outs.append(out)
    files = sorted(p.name for p in outs[0].iterdir())
    assert len(files) == 4
    for name in files:
        assert (outs[0] / name).read_bytes() == (outs[1] / name).read_bytes(), name


def test_params_hash_ignores_order_and_numpy_types():
    a = provenance.params_hash({"n": 3, "L": 10.0, "shapes": ["rod"]})
    b = provenance.params_hash({"shapes": ["rod"], "L": np.float64(10.0), "n": np.int64(3)})
    assert a == b
    assert a != provenance.params_hash({"n": 4, "L": 10.0, "shapes": ["rod"]})


@pytest.mark.parametrize(
    ("params", "error"),
    [
        ({"x": float("nan")}, ValueError),
        ({"x": object()}, TypeError),
        ([1, 2], TypeError),
        ({1: 2}, TypeError),
    ],
)
def test_params_hash_rejects_unhashable_parameters(params, error):
    with pytest.raises(error):
        provenance.params_hash(params)


@pytest.mark.parametrize("label", ["Rft", "rft_scaling", "rft--x", "-rft", "rft-", "", "a b"])
def test_save_rejects_unstable_labels(fig, tmp_path, label):
    with pytest.raises(ValueError, match="label"):
        figures.save(fig, label, caption="c", chapter="01_rft", params={}, outdir=tmp_path)


def test_save_rejects_bad_arguments(fig, tmp_path, monkeypatch):
    with pytest.raises(ValueError, match="caption"):
        save(fig, tmp_path, caption="  ")
    with pytest.raises(ValueError, match="chapter"):
        save(fig, tmp_path, chapter="")
    with pytest.raises(TypeError, match="Figure"):
        figures.save("not a figure", "x", caption="c", chapter="c", params={}, outdir=tmp_path)
    monkeypatch.delenv(provenance.FIGURES_DIR_ENV, raising=False)
    with pytest.raises(ValueError, match=provenance.FIGURES_DIR_ENV):
        save(fig, None)
    assert not any(tmp_path.iterdir())


def test_output_directory_comes_from_the_environment(fig, tmp_path, monkeypatch):
    target = tmp_path / "from-env"
    monkeypatch.setenv(provenance.FIGURES_DIR_ENV, str(target))
    save(fig, None)
    assert (target / "rft-test-figure.png").is_file()


def test_style_is_colour_blind_safe_and_uses_mathtext():
    with figures.style():
        colours = [c["color"] for c in matplotlib.rcParams["axes.prop_cycle"]]
        assert colours == [c.lower() for c in figures.PALETTE] or colours == list(figures.PALETTE)
        assert matplotlib.rcParams["mathtext.fontset"] == "stix"
        assert matplotlib.rcParams["text.usetex"] is False
        assert 8 <= matplotlib.rcParams["font.size"] <= 10
    # Okabe-Ito: the eight colours of the colour-universal-design palette.
    assert {c.upper() for c in figures.PALETTE} == {
        "#E69F00",
        "#56B4E9",
        "#009E73",
        "#F0E442",
        "#0072B2",
        "#D55E00",
        "#CC79A7",
        "#000000",
    }


def test_figsize_is_in_columns():
    assert figures.figsize(1) == (figures.COLUMN_WIDTH, 0.75 * figures.COLUMN_WIDTH)
    assert figures.figsize(2, 0.5)[0] == 2 * figures.COLUMN_WIDTH
    with pytest.raises(ValueError):
        figures.figsize(0)
    # numpy numbers are numbers (a chapter's parameters arrive as them); booleans are not.
    import numpy as np

    assert figures.figsize(np.int64(2), np.float64(0.5)) == figures.figsize(2, 0.5)
    for bad in ({"width": True}, {"aspect": float("inf")}, {"width": "1"}):
        with pytest.raises(ParameterError, match=next(iter(bad))):
            figures.figsize(**{"width": 1, "aspect": 0.5, **bad})


def test_figures_module_never_imports_book_tooling():
    code = (
        "import sys, nflag.plot.figures; bad = [m for m in ('papermill', 'myst_nb', "
        "'jupyter_book', 'nflag_book') if m in sys.modules]; print(bad)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"


def test_git_commit_marks_a_dirty_tree(monkeypatch):
    monkeypatch.delenv(provenance.GIT_COMMIT_ENV, raising=False)
    commit = provenance.git_commit()
    assert commit == "unknown" or re.fullmatch(r"[0-9a-f]{40}(-dirty)?", commit)
    monkeypatch.setenv(provenance.GIT_COMMIT_ENV, "feedface")
    assert provenance.git_commit() == "feedface"


def test_git_info_is_the_one_git_lookup(tmp_path):
    """The book's runner asks git through nflag.plot.figures, not a copy of its own."""
    sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "book" / "_tools"))
    from nflag_book import runner

    assert runner.git_info is provenance.git_info
    # Not a work tree, or not the top of one: no commit of its own.
    assert provenance.git_info(tmp_path) == provenance.GitInfo("unknown", None)
    inner = Path(figures.__file__).resolve().parent
    assert provenance.git_info(inner, toplevel=True) == provenance.GitInfo("unknown", None)
    info = provenance.git_info(inner)
    assert info.commit == "unknown" or re.fullmatch(r"[0-9a-f]{40}(-dirty)?", info.commit)


def test_saved_paths_are_inside_outdir(fig, tmp_path):
    saved = save(fig, tmp_path / "nested" / "dir")
    assert all(Path(p).parent == tmp_path / "nested" / "dir" for p in saved.files.values())


def test_attach_data_stores_the_plotted_numbers_in_the_sidecar(fig, tmp_path):
    saved = save(fig, tmp_path)
    before = {fmt: p.read_bytes() for fmt, p in saved.files.items()}
    x = np.linspace(0.0, 1.0, 7) ** 3
    figures.attach_data(saved, {"x": x, "n": np.int64(3), "label": "rod"})
    record = json.loads(saved.sidecar.read_text(encoding="utf-8"))
    assert np.array_equal(np.array(record["data"]["x"]), x)  # exact round trip
    assert record["data"]["n"] == 3 and record["label"] == "rft-test-figure"
    assert {fmt: p.read_bytes() for fmt, p in saved.files.items()} == before
    with pytest.raises(ValueError, match="already has data"):
        figures.attach_data(saved, {"x": [1.0]})
    other = save(fig, tmp_path / "b")
    with pytest.raises(ValueError, match="finite"):
        figures.attach_data(other, {"x": [float("nan")]})
