r"""Pictures of a block-structured matrix, such as the :math:`(2N+6)\times(2N+6)` matrix
:math:`\mathcal A` of the linear problem (eq. (31), label eq:75; eq. (77), label Eq:ch02).

:func:`draw_blocks` frames an image of the matrix drawn with ``imshow``: lines between
the blocks, one tick per block row and column named by what it holds (force, torque,
hook balances; :math:`U`, :math:`\Omega`, the angle rates), the column names on top as
in a printed matrix.  :func:`round_off_zeroed` blanks the entries that vanish in exact
arithmetic but not in floating point (e.g. :math:`k_T\sin\pi`).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from typing import Any

import numpy as np

from nflag.validation import ParameterError

__all__ = ["draw_blocks", "round_off_zeroed"]


def round_off_zeroed(M: Any, rtol: float = 1e-10) -> np.ndarray:
    r"""``M`` with every entry below ``rtol`` times its largest magnitude set to zero.

    Parameters
    ----------
    M : array_like
        The matrix, real or complex (any shape).
    rtol : float, optional
        The threshold relative to :math:`\max|M_{ij}|`, in (0, 1) (default
        :math:`10^{-10}`).

    Returns
    -------
    numpy.ndarray
        The shape of ``M``: each entry with :math:`|M_{ij}| \le` ``rtol`` times
        :math:`\max|M_{ij}|` replaced by 0, the others unchanged (a float array, complex
        for complex ``M``; an all-zero ``M`` stays zero).

    Raises
    ------
    ParameterError
        If ``rtol`` is not in (0, 1).
    """
    if not (isinstance(rtol, float | int) and 0 < rtol < 1):
        raise ParameterError(f"rtol must be in (0, 1), got {rtol!r}")
    M = np.asarray(M)
    return np.where(np.abs(M) > rtol * np.abs(M).max(initial=0.0), M, 0.0)


def draw_blocks(ax: Any, edges: Sequence[int], columns: Sequence[str], rows: Sequence[str],
                title: str, *, italic_columns: int = 0) -> None:
    r"""Frame a matrix image on ``ax`` by its blocks.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Holding an ``imshow`` of the matrix (pixel centres at integers).
    edges : sequence of int
        Block boundaries, ``0 = e_0 < e_1 < ... < e_k`` = size.
    columns, rows : sequence of str
        One name per block (``k`` each); columns are labelled on top.
    title : str
        The axes title, set 14 points above the axes (clear of the column names).
    italic_columns : int, optional
        How many of the first column names to set in italics (plain-text symbols such
        as "U" that stand for a vector); default 0.

    Returns
    -------
    None
        ``ax`` is changed in place: lines, ticks, tick labels, title and spines.

    Raises
    ------
    ParameterError
        If the edges do not increase from 0 or the names do not match the blocks.
    """
    edges = list(edges)
    if len(edges) < 2 or edges[0] != 0 or any(b <= a for a, b in itertools.pairwise(edges)):
        raise ParameterError(f"edges must increase from 0, got {edges!r}")
    k = len(edges) - 1
    if len(columns) != k or len(rows) != k:
        raise ParameterError(
            f"columns and rows need {k} names each, got {len(columns)}, {len(rows)}"
        )
    for e in edges[1:-1]:
        ax.axhline(e - 0.5, color="0.3", lw=0.6)
        ax.axvline(e - 0.5, color="0.3", lw=0.6)
    mids = [0.5 * (a + b) - 0.5 for a, b in itertools.pairwise(edges)]
    ax.set_xticks(mids, list(columns))
    ax.set_yticks(mids, list(rows))
    ax.tick_params(length=0)
    ax.xaxis.tick_top()
    # Both label sets of a tick: on top the visible one is label2.
    for tick in ax.xaxis.get_major_ticks()[:italic_columns]:
        tick.label1.set_fontstyle("italic")
        tick.label2.set_fontstyle("italic")
    ax.set_title(title, pad=14)
    for s in ax.spines.values():
        s.set_visible(True)
        s.set_linewidth(0.6)
