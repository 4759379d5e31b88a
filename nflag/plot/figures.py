"""The book's matplotlib style and the one way to save a figure a paper can cite.

Every figure of the book goes through :func:`save`, which writes
``<label>.pdf``, ``<label>.svg`` and ``<label>.png`` plus a ``<label>.json`` sidecar
into one directory.  The files are deterministic (the same figure, drawn by the
same code in the same environment, gives byte-identical files) and each carries
its provenance in its own metadata: the nflag version, the git commit, the chapter
that drew it and the SHA-256 of that chapter's parameters.  The sidecar repeats
the provenance together with the caption and the hashes of the three files; the
book's build reads the sidecars to make the Figures page.

This module knows nothing about the book tooling (papermill, myst-nb, Jupyter
Book): gluing a figure into a page is the notebook's business.  The output
directory comes from ``outdir=`` or the environment variable
:data:`~nflag.plot.provenance.FIGURES_DIR_ENV`, which the book's runner sets so that
quick test builds never overwrite the book's figures.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import matplotlib as mpl

from nflag.plot import provenance
from nflag.plot.provenance import (
    FIGURES_DIR_ENV,
    FORMATS,
    git_commit,
    json_default,
    nflag_version,
    params_hash,
)
from nflag.validation import ParameterError, require_positive_scalar

__all__ = [
    "BRANCH_COLORS",
    "CLIP_TOLERANCE_PT",
    "COLUMN_WIDTH",
    "MAX_COLUMNS",
    "MIN_TEXT_PT",
    "PALETTE",
    "SCREEN_DPI",
    "STYLE",
    "SavedFigure",
    "TextSize",
    "attach_data",
    "branch_color",
    "clipped_text",
    "figsize",
    "save",
    "smallest_text",
    "style",
    "use_style",
]

COLUMN_WIDTH = 3.4
"""Width in inches of one column of a two-column journal page."""

CLIP_TOLERANCE_PT = 0.5
"""How far (points) a text's box may reach beyond the figure's edge before :func:`save`
refuses the figure: a glyph's box includes some empty bearing, half a point is none of
the text itself."""

MAX_COLUMNS = 2
"""The widest figure, in columns: the full width of a two-column page (6.8 in)."""

MIN_TEXT_PT = 8.0
r"""The smallest text of the style (tick labels, legends), in points.

8 pt is the floor journals set for printed figures.  On screen a figure of width
:math:`W` (in) shown :math:`D` CSS px wide draws :math:`s` pt text
:math:`s\,D/(72\,W)` px high.  On a 1366-px screen a figure image is at most
740.8 CSS px wide (sphinx-book-theme's article column, 820.8 px less its padding,
measured with headless chromium on the built site), so a full-width figure (6.8 in,
109 px/in) draws 8 pt as 12.1 px and a one-column figure (shown at
:data:`SCREEN_DPI`, 510 px) as 16.7 px: both above the 10 px floor of the site's
browser test (``tests/test_site_figures.py``).  In the full-size PNG (200 dpi) 8 pt
spans 22 px, enough to zoom it on a phone to 10 CSS px on a 2x display unblurred."""

SCREEN_DPI = 150
"""CSS pixels per inch at which a page shows a figure (never wider than the column).

The files keep their print resolution (``savefig.dpi``); the page displays the
same PNG scaled to this density, so a one-column figure is 510 px wide and a
two-column one fills the text column."""

# Okabe & Ito (2008), "Color universal design": distinguishable under the common
# colour-vision deficiencies.  Yellow comes last because it is faint on white.
PALETTE = (
    "#0072B2",  # blue
    "#D55E00",  # vermillion
    "#009E73",  # bluish green
    "#CC79A7",  # reddish purple
    "#E69F00",  # orange
    "#56B4E9",  # sky blue
    "#000000",  # black
    "#F0E442",  # yellow
)

#: One colour for each rigid-body branch, the same in every figure of the book: the
#: in-plane translation (:math:`A_T`, :math:`\omega_{0T}`), the normal translation
#: (:math:`A_{T3}`), the rotation about the normal (:math:`A_R`) and about an in-plane
#: axis (:math:`A_{R3}`) -- the order of the default colour cycle, so a figure that
#: plots the four in the paper's order (eqs. (74)-(75)) gets them without asking.
BRANCH_COLORS: dict[str, str] = {"T": PALETTE[0], "T3": PALETTE[1], "R": PALETTE[2],
                                 "R3": PALETTE[3]}

_BRANCH_PREFIXES = ("omega_0", "omega0", "nu_0", "nu0", "A_", "")


def branch_color(name: str) -> str:
    """The colour of the rigid-body branch ``name`` (:data:`BRANCH_COLORS`).

    Parameters
    ----------
    name : str
        The branch as the code names it: ``"T3"``, the growth rate ``"A_T3"``, the
        critical rate ``"omega0T3"`` or frequency ``"nu0T3"``.

    Returns
    -------
    str
        A colour of :data:`PALETTE`.

    Raises
    ------
    ValueError
        If ``name`` names no branch.
    """
    for prefix in _BRANCH_PREFIXES if isinstance(name, str) else ():
        if name.startswith(prefix) and name[len(prefix):] in BRANCH_COLORS:
            return BRANCH_COLORS[name[len(prefix):]]
    raise ValueError(f"branch_color: {name!r} names no rigid-body branch (one of "
                     f"{sorted(BRANCH_COLORS)}, e.g. 'A_T3', 'omega0T3', 'nu0T3')")

STYLE: dict[str, Any] = {
    # Text is 9 pt (labels, titles, annotations) and never below MIN_TEXT_PT (ticks,
    # legends) at the printed size; see MIN_TEXT_PT for what that gives on screen.
    # Every size is absolute: matplotlib's relative sizes ("small", the legend
    # title's default) would otherwise fall below the floor.
    "figure.figsize": (COLUMN_WIDTH, 0.75 * COLUMN_WIDTH),
    "figure.dpi": SCREEN_DPI,
    "figure.constrained_layout.use": True,
    "font.size": 9.0,
    "axes.titlesize": 9.0,
    "axes.labelsize": 9.0,
    "figure.titlesize": 9.0,
    "figure.labelsize": 9.0,
    "legend.fontsize": MIN_TEXT_PT,
    "legend.title_fontsize": MIN_TEXT_PT,
    "xtick.labelsize": MIN_TEXT_PT,
    "ytick.labelsize": MIN_TEXT_PT,
    # An opaque white ground in every file, so that a figure stays black-on-white
    # (readable) on the site's dark theme and wherever a reader pastes it.
    "figure.facecolor": "white",
    "savefig.facecolor": "white",
    "savefig.transparent": False,
    # STIX text and STIX mathtext look like LaTeX and both ship with matplotlib, so
    # labels such as "$k_C$" render the same on every machine without a TeX install.
    "font.family": "STIXGeneral",
    "mathtext.fontset": "stix",
    # Plain tick labels (with a true minus sign): mathtext ticks cost a pyparsing run
    # per label per format and dominated the book's build time.  Log axes still
    # write powers of ten with mathtext.
    "axes.formatter.use_mathtext": False,
    "axes.unicode_minus": True,
    "axes.prop_cycle": mpl.cycler(color=list(PALETTE)),
    "axes.spines.top": False,
    "axes.spines.right": False,
    "axes.linewidth": 0.8,
    "lines.linewidth": 1.5,
    "lines.markersize": 4.0,
    "legend.frameon": False,
    # 200 dpi is sharp at column width on screen and in print proofs; the layout is
    # already fitted by constrained layout, so no "tight" bounding box (which draws
    # every figure twice per format) is needed.
    "savefig.dpi": 200,
    "savefig.bbox": None,
    "savefig.pad_inches": 0.02,
    # Type 42 keeps text as text in the PDF (selectable, editable in a journal's tools).
    "pdf.fonttype": 42,
    "svg.fonttype": "path",
}
"""The rcParams of the book's style (see :func:`use_style`)."""

_LABEL_RE = re.compile(r"^[a-z0-9]+(?:-[a-z0-9]+)*$")
_CHAPTER_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


def use_style() -> None:
    """Apply :data:`STYLE` to the current matplotlib session.

    Before or after ``import matplotlib.pyplot``: IPython's inline backend has set no
    rcParams of its own since matplotlib-inline 0.1.4 (its ``InlineBackend.rc`` is empty).
    """
    mpl.rcParams.update(STYLE)


@contextmanager
def style() -> Iterator[None]:
    """Context manager applying :data:`STYLE` temporarily (for scripts and tests)."""
    with mpl.rc_context(STYLE):
        yield


def figsize(width: float = 1.0, aspect: float = 0.75) -> tuple[float, float]:
    """Figure size in inches: ``width`` in columns (at most :data:`MAX_COLUMNS`),
    height ``aspect * width``.

    A figure wider than two columns would be shrunk on the page below the text size
    :data:`MIN_TEXT_PT` promises; split it into two figures instead.

    Parameters
    ----------
    width : float, optional
        Width in columns of :data:`COLUMN_WIDTH` (3.4 in), in ``(0, MAX_COLUMNS]``
        (default 1, one column).  Any real number, numpy's included; not a boolean.
    aspect : float, optional
        Height over width, positive and finite (default 0.75).

    Returns
    -------
    tuple of (float, float)
        ``(width * COLUMN_WIDTH, aspect * width * COLUMN_WIDTH)``, width and height in
        inches, as ``matplotlib`` takes them (``plt.subplots(figsize=...)``).

    Raises
    ------
    ParameterError
        If ``width`` is not in ``(0, MAX_COLUMNS]`` or ``aspect`` is not a positive
        finite number.
    """
    # The package's rule for a positive scalar: numpy numbers are numbers, booleans not.
    width = require_positive_scalar("width", width)
    aspect = require_positive_scalar("aspect", aspect)
    if width > MAX_COLUMNS:
        raise ParameterError(
            f"figsize: width must be in (0, {MAX_COLUMNS}] columns, got {width!r}; a wider "
            "figure is shrunk on the page below the style's smallest text"
        )
    w = width * COLUMN_WIDTH
    return (w, aspect * w)


@dataclass(frozen=True)
class TextSize:
    """The smallest text a figure draws: its size in points and the text itself."""

    points: float
    text: str


@dataclass
class _DrawnText:
    """What one draw wrote: every non-blank string with its font size, and for each text
    artist how far (in points) its box reached beyond the canvas."""

    sizes: list[TextSize]
    overhang: dict[int, tuple[str, float]]

    def beyond(self) -> list[tuple[str, float]]:
        return list(self.overhang.values())


@contextmanager
def _recording_text() -> Iterator[_DrawnText]:
    """Record every string the Agg renderer draws while the block runs.

    The class's method is wrapped, not one renderer's, so that the renderer savefig
    makes for the PNG records too.  A text's box is measured as it is drawn, with
    that renderer at that dpi: a legend placed "best" is placed anew by each draw.
    """
    from matplotlib.backends.backend_agg import RendererAgg

    drawn = _DrawnText([], {})
    draw_text = RendererAgg.draw_text

    def record(self, gc, x, y, s, prop, angle, ismath=False, mtext=None):
        if s.strip():
            drawn.sizes.append(TextSize(float(prop.get_size_in_points()), s))
            if mtext is not None:
                box = mtext.get_window_extent(self)
                over = max(-box.x0, -box.y0, box.x1 - self.width, box.y1 - self.height)
                text = " ".join(mtext.get_text().split())
                drawn.overhang[id(mtext)] = (text, over * 72.0 / self.dpi)
        return draw_text(self, gc, x, y, s, prop, angle, ismath=ismath, mtext=mtext)

    RendererAgg.draw_text = record  # type: ignore[method-assign]
    try:
        yield drawn
    finally:
        RendererAgg.draw_text = draw_text  # type: ignore[method-assign]


def _drawn_text(fig: Any) -> tuple[list[TextSize], list[tuple[str, float]]]:
    """Draw ``fig`` once, off screen, recording every string drawn: its size, and for
    each text artist how far (in points) its box reaches beyond the figure's edge."""
    from matplotlib.backends.backend_agg import RendererAgg

    _require_figure(fig)
    with _recording_text() as drawn:
        fig.draw(RendererAgg(int(fig.bbox.width), int(fig.bbox.height), fig.dpi))
    return drawn.sizes, drawn.beyond()


def _require_figure(fig: Any) -> None:
    from matplotlib.figure import Figure

    if not isinstance(fig, Figure):
        raise TypeError(f"fig must be a matplotlib Figure, got {type(fig).__name__}")


def smallest_text(fig: Any) -> TextSize | None:
    """The smallest text ``fig`` actually draws (``None`` if it draws none).

    The figure is drawn once more, off screen, through a renderer that records every
    string it is asked to draw with the size of its font, so only text that appears
    counts: hidden axes, ticks outside the view limits, invisible or empty labels
    do not.  The size is the font's, which for mathtext is that of the base line
    (sub- and superscripts are drawn smaller by design).

    Raises
    ------
    TypeError
        If ``fig`` is not a matplotlib figure.
    """
    drawn, _ = _drawn_text(fig)
    return min(drawn, key=lambda t: t.points) if drawn else None


def clipped_text(fig: Any) -> list[str]:
    """The texts ``fig`` draws that reach beyond its edge (the saved files cut them).

    A text counts when its box sticks out by more than :data:`CLIP_TOLERANCE_PT`; what
    is drawn is decided as for :func:`smallest_text`.

    Returns
    -------
    list of str
        Each such text with how far it sticks out, e.g. ``"'A_T: ...' by 14.2 pt"``.

    Raises
    ------
    TypeError
        If ``fig`` is not a matplotlib figure.
    """
    return _cut(_drawn_text(fig)[1])


def _cut(beyond: list[tuple[str, float]]) -> list[str]:
    return [f"{text!r} by {over:.1f} pt" for text, over in beyond if over > CLIP_TOLERANCE_PT]


def _png_size(path: Path) -> list[int]:
    """Width and height in pixels of a PNG (its IHDR chunk, bytes 16-24)."""
    head = path.read_bytes()[:24]
    return [int.from_bytes(head[16:20], "big"), int.from_bytes(head[20:24], "big")]


@dataclass(frozen=True)
class SavedFigure:
    """What :func:`save` wrote: the label, the file paths by format, and provenance."""

    label: str
    files: dict[str, Path]
    sidecar: Path
    provenance: dict[str, str]


def _write_files(fig: Any, out: Path, label: str, metadata: Mapping[str, Any],
                 ) -> tuple[TextSize | None, dict[str, Path]]:
    """Fit the layout once, write ``fig`` in every format, and find its smallest text
    while the PNG is drawn."""
    engine = fig.get_layout_engine()
    # The layout is fitted once, as a figure's first draw would fit it (the same
    # renderer, at the figure's dpi), and then frozen, so that the three files share
    # one layout (each format's draw would otherwise re-fit it with its own text
    # metrics) and the costly fit (every text measured, a few passes) runs once.
    if engine is not None and fig.axes:
        try:
            engine.execute(fig)
        except ValueError:
            pass  # as Figure.draw does: the draw goes on with the layout as it was
    # No engine at all rather than "none": with any engine set, even matplotlib's
    # placeholder, savefig draws the figure once more before drawing it into the file.
    # Unset needs the rc's automatic layouts off, and they stay off while saving, since
    # savefig re-applies the figure's engine when it is done (unset would else turn
    # back into constrained layout, which the next format's save would run again).
    no_layout = {"figure.autolayout": False, "figure.constrained_layout.use": False}
    # The PNG first: its draw records the text (a separate off-screen draw would cost
    # a third of the saving), so that clipped text is refused before the other files.
    order = ("png", *(fmt for fmt in FORMATS if fmt != "png"))
    written: dict[str, Path] = {}
    # The hash salt fixes the ids matplotlib writes into SVGs (otherwise random).
    with mpl.rc_context({**no_layout, "svg.hashsalt": f"nflag:{label}"}):
        fig.set_layout_engine(None)
        try:
            for fmt in order:
                path = out / f"{label}.{fmt}"
                if fmt == "png":
                    with _recording_text() as drawn:
                        fig.savefig(path, format=fmt, metadata=metadata[fmt])
                    written[fmt] = path
                    _refuse_clipped(label, drawn.beyond(), written)
                else:
                    fig.savefig(path, format=fmt, metadata=metadata[fmt])
                    written[fmt] = path
        finally:
            # Still without the automatic layouts: a figure that had no engine keeps none.
            fig.set_layout_engine(engine)
    smallest = min(drawn.sizes, key=lambda t: t.points) if drawn.sizes else None
    return smallest, {fmt: written[fmt] for fmt in FORMATS}


def _refuse_clipped(label: str, beyond: list[tuple[str, float]], written: Mapping[str, Path]
                    ) -> None:
    """Raise (removing the files already written) if a text reaches beyond the edge."""
    cut = _cut(beyond)
    if cut:
        for path in written.values():
            path.unlink(missing_ok=True)
        raise ValueError(f"save: figure {label!r}: text reaches beyond the figure's edge, "
                         f"where the files would cut it: {'; '.join(cut)} (widen the figure, "
                         "or move, shorten or wrap the text)")


def save(
    fig: Any,
    label: str,
    *,
    caption: str,
    chapter: str,
    params: Mapping[str, Any],
    outdir: str | os.PathLike[str] | None = None,
    title: str | None = None,
    alt: str | None = None,
    paper_figure: str | None = None,
    paper_panel: str | None = None,
) -> SavedFigure:
    """Write ``fig`` as ``<label>.pdf``, ``.svg``, ``.png`` with provenance, plus a sidecar.

    The sidecar also records what a reader's screen needs to know: the figure's size
    in inches (``size_in``), the PNG's size in pixels (``png_px``) and the smallest
    text the figure draws (``min_text_pt``, ``min_text``; see :func:`smallest_text`),
    from which the site's browser test computes the text's height on the page.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure to save.  It is not closed (the caller may still display it).
    label : str
        Stable, human-readable name: lower-case letters, digits and single hyphens,
        e.g. ``"rft-constants-scaling"``.  It is the file name and the name a paper
        cites, so keep it when the figure's code changes.
    caption : str
        The figure's caption (MyST markdown; ``$...$`` math allowed).
    chapter : str
        Identifier of the chapter that draws the figure (the notebook's file stem).
    params : mapping
        The chapter's parameters; only their hash goes into the files' metadata,
        the values go into the sidecar.
    outdir : path-like, optional
        Output directory; defaults to the environment variable ``NFLAG_FIGURES_DIR``.
    title : str, optional
        A short plain-text title (the Figures page heads the entry with it).
    alt : str, optional
        Plain text saying what the figure shows, for a reader who cannot see it (the
        pages' alt text).
    paper_figure : str, optional
        Label of the paper's figure this one reproduces (a key of the ``figures``
        table of ``nflag/paper/data/numbering.json``, e.g. ``"fig_mostunst"``); the
        sidecar records it with the number the paper prints (``"Fig. 4"``).
    paper_panel : str, optional
        The panel of ``paper_figure`` reproduced, one lower-case letter as the paper
        prints it (``"a"`` for Fig. 2(a)); the sidecar records it as ``panel``.

    Returns
    -------
    SavedFigure

    Raises
    ------
    ValueError
        If the label, caption, chapter or title is malformed, no output directory is
        given, or a text reaches beyond the figure's edge (:func:`clipped_text`).
    ParameterError
        If ``paper_figure`` is not a figure of the paper, or ``paper_panel`` is not one
        lower-case letter or comes without ``paper_figure``.
    TypeError
        If ``fig`` is not a matplotlib figure or ``params`` cannot be hashed
        (see :func:`~nflag.plot.provenance.params_hash`).
    """
    _check_names(fig, label, caption, chapter)
    for name, value in (("title", title), ("alt", alt)):
        if value is not None and (not isinstance(value, str) or not value.strip()):
            raise ValueError(f"save: figure {label!r}: {name} must be a non-empty string or None")
    reproduces = provenance.paper_figure(paper_figure, paper_panel)
    phash = params_hash(params)
    out = _output_dir(outdir)
    prov = {
        "nflag_version": nflag_version(),
        "git_commit": git_commit(),
        "chapter": chapter,
        "params_sha256": phash,
    }
    metadata = _file_metadata(label, caption, prov)
    smallest, files = _write_files(fig, out, label, metadata)

    sidecar = out / f"{label}.json"
    record = {
        "label": label,
        "caption": caption,
        "params": json.loads(json.dumps(dict(params), default=json_default)),
        **prov,
        "files": {fmt: {"name": p.name, "sha256": _sha256(p)} for fmt, p in files.items()},
        "size_in": [round(float(v), 6) for v in fig.get_size_inches()],
        "png_px": _png_size(files["png"]),
        "min_text_pt": smallest.points if smallest else None,
        "min_text": smallest.text if smallest else None,
    }
    record.update({key: " ".join(text.split()) for key, text in (("title", title), ("alt", alt))
                   if text is not None})
    if reproduces is not None:
        record["paper_figure"] = reproduces
    sidecar.write_text(json.dumps(record, indent=2, sort_keys=True) + "\n", encoding="utf-8")
    return SavedFigure(label=label, files=files, sidecar=sidecar, provenance=prov)


def _check_names(fig: Any, label: Any, caption: Any, chapter: Any) -> None:
    """Refuse what :func:`save` cannot write or a paper could not cite."""
    from matplotlib.figure import Figure

    if not isinstance(fig, Figure):
        raise TypeError(f"save: fig must be a matplotlib Figure, got {type(fig).__name__}")
    if not isinstance(label, str) or not _LABEL_RE.match(label):
        raise ValueError(
            f"save: label {label!r} must be lower-case letters/digits joined by single "
            "hyphens, e.g. 'rft-constants-scaling'"
        )
    if not isinstance(caption, str) or not caption.strip():
        raise ValueError(f"save: figure {label!r} needs a non-empty caption")
    if not isinstance(chapter, str) or not _CHAPTER_RE.match(chapter):
        raise ValueError(f"save: chapter {chapter!r} must be a notebook stem such as '01_rft'")


def _output_dir(outdir: str | os.PathLike[str] | None) -> Path:
    """``outdir``, else :data:`~nflag.plot.provenance.FIGURES_DIR_ENV`, created if need be."""
    if outdir is None:
        outdir = os.environ.get(FIGURES_DIR_ENV)
        if not outdir:
            raise ValueError(
                f"save: no output directory; pass outdir= or set {FIGURES_DIR_ENV} "
                "(the book's runner sets it)"
            )
    out = Path(outdir)
    out.mkdir(parents=True, exist_ok=True)
    return out


def _file_metadata(label: str, caption: str, prov: dict[str, str]) -> dict[str, dict[str, Any]]:
    """The metadata each format carries: label, caption and provenance, no timestamp."""
    summary = "; ".join(f"{k}={v}" for k, v in prov.items())
    creator = f"nflag {prov['nflag_version']} (matplotlib {mpl.__version__})"
    return {
        # PDF accepts only its fixed Info keys; provenance goes into Subject/Keywords.
        # CreationDate=None is what makes the PDF byte-stable.
        "pdf": {
            "Title": label,
            "Subject": caption,
            "Keywords": summary,
            "Creator": creator,
            "CreationDate": None,
        },
        # SVG: Dublin Core fields; Date=None removes the timestamp.
        "svg": {
            "Title": label,
            "Description": caption,
            "Keywords": summary,
            "Creator": creator,
            "Date": None,
        },
        # PNG: free-form text chunks.
        "png": {
            "Title": label,
            "Description": caption,
            "Software": creator,
            **{f"nflag:{k}": v for k, v in prov.items()},
        },
    }


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def attach_data(saved: SavedFigure, data: Mapping[str, Any]) -> None:
    """Store the numbers a figure plots in its sidecar, under ``"data"``.

    ``data`` maps names to numbers, strings or (nested) arrays; numpy arrays and scalars
    become JSON lists and numbers.  JSON keeps 17 significant digits, so the values read
    back exactly, and the sidecar stays deterministic (sorted keys).  The figure files
    themselves and the hashes the sidecar holds of them are untouched.

    Parameters
    ----------
    saved : SavedFigure
        What :func:`save` returned for the figure; its ``sidecar`` file is rewritten.
    data : mapping of str to object
        The plotted numbers by name: numbers, strings, booleans, ``None``, lists and
        dicts of them, numpy arrays and scalars (anything JSON or ``tolist`` can
        write).

    Returns
    -------
    None
        The sidecar JSON gains the key ``"data"`` (written with two-space indents and
        sorted keys, as :func:`save` writes it); ``saved`` itself is unchanged.

    Raises
    ------
    TypeError
        If a value has no JSON form.
    ValueError
        If a value is NaN or infinite, or the sidecar already holds data.
    """
    record = json.loads(saved.sidecar.read_text(encoding="utf-8"))
    if "data" in record:
        raise ValueError(f"attach_data: figure {saved.label!r} already has data")
    try:
        record["data"] = json.loads(json.dumps(dict(data), allow_nan=False, default=json_default))
    except ValueError as exc:
        raise ValueError(f"attach_data: figure data must be finite: {exc}") from None
    saved.sidecar.write_text(json.dumps(record, indent=2, sort_keys=True) + "\n", encoding="utf-8")
