r"""Tick labels as plain text: "0.1", "10", "−2" rather than mathtext powers of ten.

Matplotlib labels logarithmic axes with mathtext (:math:`10^{-1}`), and every mathtext
label costs a parse for each of the three files a figure is saved as (PDF, SVG, PNG).
Where the ticks are a few round numbers, :func:`plain_ticks` writes them as the
numbers themselves, with a true minus sign (U+2212) as the book's number rule asks
(:mod:`nflag.plot.numbers`).
"""

from __future__ import annotations

from typing import Any

from matplotlib.ticker import FuncFormatter, NullFormatter

from nflag.plot.numbers import MINUS

__all__ = ["plain_text", "plain_ticks"]


def plain_text(value: float, _pos: Any = None) -> str:
    """A tick value as plain text: its shortest ``%g`` form with a true minus sign.

    >>> plain_text(-2.0), plain_text(0.1), plain_text(100.0)
    ('−2', '0.1', '100')
    """
    return f"{value:g}".replace("-", MINUS)


def plain_ticks(*axes: Any) -> None:
    """Label the major ticks of both axes of each of ``axes`` with :func:`plain_text`
    and hide the labels of the minor ticks (a log axis would otherwise label some).

    Parameters
    ----------
    *axes : matplotlib.axes.Axes
        Including colorbar axes.

    Returns
    -------
    None
        The formatters of each axis are replaced in place.
    """
    for ax in axes:
        for axis in (ax.xaxis, ax.yaxis):
            axis.set_major_formatter(FuncFormatter(plain_text))
            axis.set_minor_formatter(NullFormatter())
