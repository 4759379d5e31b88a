"""What a chapter notebook imports to put numbers and figures into its page.

Usage in a chapter (after the ``parameters`` cell)::

    from nflag_book.chapter import Chapter

    ch = Chapter("01_rft", params=dict(n_per_panel=n_per_panel, L_min=L_min))
    ch.number("kC-rod", kC)              # prose:  {glue:text}`kC-rod:.3g`
    ch.quantity("rate", 12.3, unit="1/s")  # prose: {glue:md}`rate:myst`  ->  12.3 s⁻¹
    ch.scientific("ratio", 1.2e-4)       # prose:  {glue:md}`ratio:myst`  ->  1.2 × 10⁻⁴
    ch.markdown("table", md_table)       # block:  ```{glue:md} table  /  :format: myst
    ch.figure(fig, "rft-scaling", caption="...", reproduces="fig_mostunst")  # Chapter.figure

Every number a reader sees in the prose must come through one of these calls:
nothing is typed by hand.  :meth:`Chapter.figure` saves the figure with
provenance through :func:`nflag.plot.figures.save`, glues it for ``{glue:figure}``
(an image with alt text, linked to its full-size PNG), glues its caption (ending
with links to the PNG, PDF and SVG files), and closes it.

This module imports myst-nb (it runs in the kernel); :mod:`nflag` never imports it.
"""

from __future__ import annotations

import json
import math
import numbers
import os
import re
from pathlib import Path
from typing import TYPE_CHECKING, Any

from nflag.paper import numbering
from nflag.plot import provenance
from nflag.plot.numbers import number_text
from nflag_book.pages import first_sentence, plain_text
from nflag_book.project import FIGURES_DIR

if TYPE_CHECKING:  # the figures module imports matplotlib, which a page may not need
    from nflag.plot.figures import SavedFigure

__all__ = ["Chapter"]

_KEY_RE = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_-]*$")
# Interactive runs (no runner) write here, never into book/figures.
_SCRATCH_FIGURES = Path(__file__).resolve().parents[2] / "_build" / "scratch" / "figures"


class Chapter:
    """Glue helper bound to one chapter and its parameters.

    Parameters
    ----------
    chapter_id : str
        The notebook's file stem, e.g. ``"01_rft"`` (as listed in ``book/manifest.yml``).
    params : dict
        Every parameter of the chapter, as injected by papermill.  The runner checks
        that the hash of this dict matches the parameters it ran the chapter with,
        so the figures' provenance can be trusted.
    draws : bool, optional
        Whether the chapter draws figures (default ``True``).  ``False`` for a page of
        text and tables: it then never imports matplotlib (nor do the figure code's
        changes re-run it), and :meth:`figure` refuses.

    Notes
    -----
    Constructing a :class:`Chapter` that draws applies the book's matplotlib style
    (:func:`nflag.plot.figures.use_style`).  It does not import pyplot: a chapter
    without a figure would pay ~0.4 s for it, and the inline backend
    (matplotlib-inline 0.1.4 and later) no longer sets rcParams when pyplot is imported
    after the style.
    """

    def __init__(self, chapter_id: str, params: dict[str, Any], *, draws: bool = True) -> None:
        if not isinstance(chapter_id, str) or not _KEY_RE.match(chapter_id):
            raise ValueError(
                f"Chapter: chapter id {chapter_id!r} must be a notebook stem like '01_rft'"
            )
        self.id = chapter_id
        self.params = dict(params)
        self.params_sha256 = provenance.params_hash(self.params)
        self.keys: set[str] = set()
        self.saved: list[SavedFigure] = []
        self.draws = bool(draws)
        if self.draws:
            from nflag.plot import figures

            figures.use_style()
        if not os.environ.get(provenance.FIGURES_DIR_ENV):
            os.environ[provenance.FIGURES_DIR_ENV] = str(_SCRATCH_FIGURES)

    def _claim(self, key: str) -> str:
        if not isinstance(key, str) or not _KEY_RE.match(key):
            raise ValueError(f"glue key {key!r} must be letters, digits, '-' or '_'")
        if key in self.keys:
            raise ValueError(f"glue key {key!r} used twice in chapter {self.id}")
        self.keys.add(key)
        return key

    def number(self, key: str, value: Any) -> None:
        """Glue a number for ``{glue:text}`key:.3g``` (any format spec works).

        numpy scalars are converted to Python numbers first: their text form in numpy 2
        (``np.float64(0.5)``) cannot be formatted by myst-nb.

        Parameters
        ----------
        key : str
            The glue key: letters, digits, ``-`` and ``_``, starting with a letter or a
            digit, used once in the chapter (by any of the glue methods).
        value : real number
            A finite Python or numpy number; an integer is glued as an ``int`` (any
            format spec of the page applies to it), anything else as a ``float``.

        Returns
        -------
        None
            The number is glued under ``key`` (not displayed), and ``key`` is taken.

        Raises
        ------
        TypeError
            If ``value`` is not a real number (booleans included: they are a bug here).
        ValueError
            If ``value`` is NaN or infinite: a page must not print those; or if ``key``
            is malformed or already used in this chapter.
        """
        from myst_nb import glue

        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise TypeError(f"number {key!r}: expected a real number, got {value!r}")
        plain: float | int = int(value) if isinstance(value, numbers.Integral) else float(value)
        if isinstance(plain, float) and not math.isfinite(plain):
            raise ValueError(f"number {key!r} is {plain}; refusing to print it in the book")
        glue(self._claim(key), plain, display=False)

    def quantity(self, key: str, value: Any, digits: int = 3, unit: str = "") -> None:
        r"""Glue ``value`` written by the book's one rule (:mod:`nflag.plot.numbers`):
        ``digits`` significant digits, :math:`\times10^n` outside
        :math:`10^{-3} \le |x| < 10^4`, SI unit symbols.  In the page:
        ``{glue:md}`key:myst```.  The glued value's plain-text form is the number itself,
        so snapshots and tests still read it.

        Parameters
        ----------
        key : str
            The glue key, as for :meth:`number`.
        value : real number
            Finite; an integer (Python or numpy) prints all its digits, in fixed
            notation whatever its size (:func:`~nflag.plot.numbers.number_text`).
        digits : int, optional
            Significant digits of a non-integer, trailing zeros kept (default 3).
        unit : str, optional
            The unit in its code spelling (``"1/s"``, ``"um"``, ``"Hz"``), written in SI
            symbols after a thin no-break space (:func:`~nflag.plot.numbers.unit_text`);
            default none.

        Returns
        -------
        None
            Glued under ``key`` (not displayed): the text of
            :func:`~nflag.plot.numbers.number_text` as markdown (true minus sign,
            ``m × 10ⁿ`` with a superscript exponent), with ``float(value)`` as its
            plain-text form; ``key`` is taken.

        Raises
        ------
        TypeError, ValueError
            For a value that is not a finite real number, or ``digits < 1``; a
            ValueError also for a malformed or already used ``key``.
        """
        self._glue_formatted(key, value, number_text(value, digits, unit))

    def scientific(self, key: str, value: Any, digits: int = 2) -> None:
        r"""Glue ``value`` as :meth:`quantity` does, with ``digits`` significant digits.

        Parameters
        ----------
        key : str
            The glue key, as for :meth:`number`.
        value : real number
            Finite; an integer prints all its digits.
        digits : int, optional
            Significant digits of a non-integer, trailing zeros kept (default 2).

        Returns
        -------
        None
            Glued under ``key`` as :meth:`quantity` glues, without a unit.  The rule is
            the book's one, not always scientific notation: :math:`m\times10^n` only
            outside :math:`10^{-3} \le |x| < 10^4` (``1.2e-3`` prints ``0.0012``).

        Raises
        ------
        TypeError, ValueError
            As :meth:`quantity`.
        """
        self._glue_formatted(key, value, number_text(value, digits))

    def _glue_formatted(self, key: str, value: Any, text: str) -> None:
        from myst_nb import glue

        glue(self._claim(key), _Formatted(float(value), text), display=False)

    def markdown(self, key: str, text: str) -> None:
        """Glue MyST markdown (inline via ``{glue:md}`key:myst```, or the block directive).

        Parameters
        ----------
        key : str
            The glue key, as for :meth:`number`.
        text : str
            MyST markdown: an inline fragment (math, a link, a word) or blocks (a
            table, a list, display math).

        Returns
        -------
        None
            ``text`` is glued under ``key`` as :class:`IPython.display.Markdown` (not
            displayed), and ``key`` is taken.

        Raises
        ------
        TypeError
            If ``text`` is not a string.
        ValueError
            If ``key`` is malformed or already used in this chapter.
        """
        from IPython.display import Markdown
        from myst_nb import glue

        if not isinstance(text, str):
            raise TypeError(f"markdown {key!r}: expected a string")
        glue(self._claim(key), Markdown(text), display=False)

    def figure(
        self,
        fig: Any,
        label: str,
        *,
        caption: str,
        data: dict[str, Any] | None = None,
        alt: str | None = None,
        title: str | None = None,
        reproduces: str | None = None,
        panel: str | None = None,
    ) -> None:
        """Save, glue and close a figure.

        Writes ``<label>.pdf/.svg/.png`` with provenance (:func:`nflag.plot.figures.save`),
        glues under ``label`` that PNG as an image (shown :data:`~nflag.plot.figures.SCREEN_DPI`
        px per inch, never wider than the text column, linked to the full-size file) and
        under ``<label>-caption`` the caption, ending with links to the figure's PNG, PDF
        and SVG.  In the page::

            ```{glue:figure} rft-scaling
            :name: fig-rft-scaling

            {glue:md}`rft-scaling-caption:myst`
            ```

        Parameters
        ----------
        fig : matplotlib.figure.Figure
            The figure.
        label : str
            Its stable label (the files' name; see :func:`nflag.plot.figures.save`).
        caption : str
            MyST markdown, ``$...$`` math allowed.
        data : dict, optional
            The numbers the figure plots, stored in its sidecar
            (:func:`nflag.plot.figures.attach_data`).
        alt : str, optional
            What the image shows, for a reader who cannot see it; by default the
            caption's first sentence as plain text (markup and math spelled out).
        title : str, optional
            A short plain title for the Figures page; by default the caption's first
            sentence as plain text.
        reproduces : str, optional
            Label of the paper's figure this one reproduces (e.g. ``"fig_mostunst"``);
            the caption then ends "Reproduces the paper's Fig. 4." and the sidecar
            records it.
        panel : str, optional
            The panel of ``reproduces`` this figure is (``"a"``: "Reproduces the
            paper's Fig. 2(a).").

        Returns
        -------
        None
            The figure's files and sidecar are written, ``label`` and
            ``<label>-caption`` are glued and taken as keys, the figure is closed, and
            its :class:`~nflag.plot.figures.SavedFigure` is appended to ``self.saved``
            (``self.saved[-1]``).

        Raises
        ------
        ValueError
            If ``reproduces`` is not a figure of the paper, or a glue key is
            malformed or already used.
        TypeError, ValueError, ParameterError
            From :func:`nflag.plot.figures.save` and
            :func:`nflag.plot.figures.attach_data`: for a malformed figure, label,
            caption, title or alt text, and for data without a finite JSON form.
        """
        if not self.draws:
            raise ValueError(f"figure {label!r}: chapter {self.id} was made with "
                             "draws=False, so the book's style was never applied; make it "
                             "with draws=True (the default)")
        import matplotlib.pyplot as plt
        from IPython.display import Markdown
        from myst_nb import glue

        from nflag.plot import figures

        if reproduces is not None:
            caption = _reproducing(caption, label, reproduces, panel)
        summary = plain_text(first_sentence(caption)) if isinstance(caption, str) else None
        saved = figures.save(
            fig, label, caption=caption, chapter=self.id, params=self.params,
            title=summary if title is None else title, alt=summary if alt is None else alt,
            paper_figure=reproduces, paper_panel=panel,
        )
        if data is not None:
            figures.attach_data(saved, data)
        record = json.loads(saved.sidecar.read_text(encoding="utf-8"))
        glue(self._claim(label), Markdown(_image_markdown(fig, label, record["alt"])),
             display=False)
        glue(self._claim(f"{label}-caption"), Markdown(f"{caption} {_file_links(label)}"),
             display=False)
        plt.close(fig)
        self.saved.append(saved)


def _figure_path(label: str, fmt: str) -> str:
    """A figure file as the chapter's page refers to it (pages live in ``chapters/``)."""
    return f"../{FIGURES_DIR}/{label}.{fmt}"


def _reproducing(caption: str, label: str, reproduces: str, panel: str | None) -> str:
    """``caption`` ending "Reproduces the paper's Fig. 2(a).", for ``Chapter.figure``'s
    ``reproduces`` (refused by that name, not by the sidecar's ``paper_figure``)."""
    figures = numbering.paper_numbering().figures
    if reproduces not in figures:
        raise ValueError(f"figure {label!r}: reproduces={reproduces!r} is not a figure of "
                         f"the paper; choose one of {sorted(figures)}")
    shown = provenance.paper_figure_name(reproduces, panel)
    return f"{caption.rstrip()} Reproduces the paper's {shown}."


def _image_markdown(fig: Any, label: str, alt: str) -> str:
    """The figure's image: the very PNG a reader downloads and cites, with alt text.

    Its width is the figure's on screen (``SCREEN_DPI`` px per inch), not the print
    resolution of the file; the theme caps it at the column.  A scaled image is linked
    by Sphinx to its full-size file, which keeps the label as its name.
    """
    from nflag.plot.figures import SCREEN_DPI

    width = round(fig.get_figwidth() * SCREEN_DPI)
    return f"```{{image}} {_figure_path(label, 'png')}\n:alt: {alt}\n:width: {width}px\n```\n"


def _file_links(label: str) -> str:
    """"PNG · PDF · SVG", each a download of the figure's file named by its label."""
    links = " · ".join(
        f"{{download}}`{fmt.upper()} <{_figure_path(label, fmt)}>`" for fmt in ("png", "pdf", "svg")
    )
    return f"Files: {links}."


class _Formatted:
    """A number shown as formatted markdown whose plain text is the number itself."""

    def __init__(self, value: float, text: str) -> None:
        self.value, self.text = value, text

    def _repr_markdown_(self) -> str:
        return self.text

    def __repr__(self) -> str:
        return repr(self.value)
