"""Figures: the house style, saving with provenance, and drawings of cells and modes.

``figures``
    style, and saving each figure as PDF, SVG and PNG with its provenance;
``drawing``
    projections and drawings of cells, flagella and modes.
"""

from nflag._lazy import submodules

__all__ = ["drawing", "figures"]
__getattr__, __dir__ = submodules(__name__, __all__)
