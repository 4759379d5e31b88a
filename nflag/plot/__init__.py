"""Figures: the house style, saving with provenance, and drawings of cells and modes.

``figures``
    style, and saving each figure as PDF, SVG and PNG with its provenance;
``provenance``
    what that provenance is (parameter hash, version, commit, the paper's figure),
    without matplotlib;
``drawing``
    projections and drawings of cells, flagella and modes;
``block_matrix``
    a linear system drawn as a matrix of blocks;
``ticks``
    tick labels in plain numbers with a true minus;
``numbers``
    the book's one rule for writing a number (×10ⁿ, SI symbols);
``agreement``
    a residual said in words ("exactly", "to round-off").
"""

from nflag._lazy import submodules

__all__ = ["agreement", "block_matrix", "drawing", "figures", "numbers", "provenance", "ticks"]
__getattr__, __dir__ = submodules(__name__, __all__)
