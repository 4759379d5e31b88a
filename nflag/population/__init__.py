"""Random cells (non-symmetric configurations, the Discussion's open case) and sweeps.

``random_cells``
    draw a random peritrichous cell, run it to its end state, describe the outcome;
``sweeps``
    populations of such runs in parallel (joblib, or a Dask cluster), saved with their
    parameters; ``data/random_cells.json`` is the cached sweep the book reads.
"""

from nflag._lazy import submodules

__all__ = ["random_cells", "sweeps"]
__getattr__, __dir__ = submodules(__name__, __all__)
