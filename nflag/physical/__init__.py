"""Dimensional cells: SI units, named parameter sets and real bacteria.

``units``
    the scales of the nondimensionalisation (cell radius R, viscosity mu, time 1 s) and
    conversions;
``presets``
    the named E. coli parameter sets with their sources (the Discussion's estimate);
``provenance``
    how a value is known (measured, estimate, derived, assumption): the statuses of the
    presets and the species table;
``species``
    other bacteria from their measured geometry;
``spheroid``
    drag of a spheroidal body (the Discussion's extension);
``estimate``
    the Discussion's estimate of the critical frequencies in Hz;
``cellfile``
    your own cell: a bacterium described in a TOML file in physical units (``--cell``);
``notation``
    the paper's symbol for each named parameter, for tables and captions;
``wall``
    a sphere's resistance near a plane wall (Brenner's series, Jeffery's, near-wall
    asymptotics, far-field reflections), the body drag it makes and the polygon's
    critical rates against the gap;
``literature``
    published values set beside the book's nonlinear and random-cell results, each with
    its source.
"""

from nflag._lazy import submodules

__all__ = ["cellfile", "estimate", "literature", "notation", "presets", "provenance",
           "species", "spheroid", "units", "wall"]
__getattr__, __dir__ = submodules(__name__, __all__)
