r"""Stokes flow around the cell by the method of regularised Stokeslets.

Method: Cortez, Fauci & Medovikov (2005).  Forces spread over the blob
:math:`\phi_\varepsilon = 15\varepsilon^4/[8\pi(r^2+\varepsilon^2)^{7/2}]` sit on the
body surface (points) and along each flagellum (straight segments with a uniform force,
the kernel integrated in closed form along each); the no-slip condition at the
collocation points gives the grand resistance matrix of the sphere and the :math:`N`
rigid flagella (:mod:`~nflag.stokeslets.resistance`), with the sign convention of
:mod:`nflag.constants`.

Settings (each justified in its module and tested in ``tests/stokeslets``):

* body: spherical Fibonacci points, :math:`\varepsilon = h/3` of the spacing
  :math:`h = \sqrt{4\pi R^2/n}` (calibrated here), 800 points by default: translational
  and rotational drag within 1 % of :math:`-6\pi\mu R`, :math:`-8\pi\mu R^3`;
* flagella: :math:`\varepsilon = \sqrt e\,a` for filament radius :math:`a` (the
  slender-body match derived in :mod:`~nflag.stokeslets.filaments`), 32 segments per
  helical turn;
* solver: dense LU (scipy) for the sizes here, matrix-free GMRES (scipy) for larger
  ones; an FMM (``fmm3dpy``) would replace the matrix-free product beyond about
  :math:`10^4` unknowns.

Public API: :func:`helix_constants` (the seven constants of eq. (25), label eq:90a1,
spin-averaged, a drop-in for :func:`nflag.model.rft.flagellum_constants`) and
:func:`cell_resistance` (the spin-averaged grand resistance matrix of a whole cell);
:mod:`~nflag.stokeslets.interactions` measures the interaction blocks of the
regular-polygon cell and its rigid drags with and without them (chapter 84 of the book,
with the cells of :math:`N` = 2, 4, 6 shipped in ``data/``).
:mod:`~nflag.stokeslets.stability` (imported on its own) linearises the polygon cell
with the interacting resistance (central differences in the hook angles) and finds its
critical rates, first onset and hook modes from matrix pencils; its Jacobians for
:math:`N` = 2, 3, 4, 6 at the chapter's resolution, and at half and twice it, with other
spin phases, steps and base gaps, are shipped in ``data/``
(``scripts/stokeslet_thresholds.py``); :mod:`~nflag.stokeslets.defaults` holds the
discretisation the command line and chapter 84 use.

Modules
-------
``kernel``
    the regularised Stokeslet of a point force and of a uniform force on a straight
    segment (integrated in closed form);
``surfaces``
    the body: regularised point forces on the spherical Fibonacci points,
    :math:`\varepsilon = h/3`;
``filaments``
    a flagellum as a chain of straight segments, :math:`\varepsilon = \sqrt e\,a`;
``resistance``
    the grand resistance matrix of rigid bodies from the no-slip collocation;
``helix``
    the seven constants of one rigid helix alone in the fluid, spin-averaged;
``cell``
    the spin-averaged grand resistance matrix of a sphere with :math:`N` helices;
``interactions``
    how strongly the bodies of a cell interact (its off-diagonal blocks), for the
    regular-polygon cells shipped in ``data/``;
``stability``
    the polygon linearised with the interacting resistance: critical rates, first onset,
    hook modes, and the shipped runs;
``defaults``
    the discretisation of the command line and chapter 84 (imports no linear algebra).

References
----------
(``cortez2005`` and ``zhao2021`` in ``book/references.bib``; the bibliographic data are
as listed by public implementations and publishers' pages, not checked against the
articles.)

* R. Cortez, L. Fauci and A. Medovikov, "The method of regularized Stokeslets in three
  dimensions: analysis, validation, and application to helical swimming", Phys. Fluids
  17, 031504 (2005).
* B. Zhao and L. Koens, "Regularized Stokeslets lines suitable for slender bodies in
  viscous flow", Fluids 6, 335 (2021), doi:10.3390/fluids6090335 (regularisation
  proportional to the filament radius; the constant was not checked).
"""

from nflag._lazy import attributes

#: The curated API and the module each name lives in: imported on first use (PEP 562), so
#: that ``import nflag.stokeslets`` (the command line does) loads no solver.
_API = {
    "Filament": "filaments", "filament": "filaments", "regularisation_for_radius": "filaments",
    "GrandResistance": "resistance", "mobility_matrix": "resistance",
    "resistance_matrix": "resistance", "SphereSurface": "surfaces",
    "sphere_surface": "surfaces", "blob": "kernel", "point_block": "kernel",
    "segment_block": "kernel", "stokeslet": "kernel", "cell_resistance": "cell",
    "helix_constants": "helix", "helix_resistance": "helix",
}
_MODULES = ["cell", "defaults", "filaments", "helix", "interactions", "kernel", "resistance",
            "stability", "surfaces"]
#: The curated names, then the modules (each resolved lazily, as the names are).
__all__ = [*sorted(_API), *_MODULES]
__getattr__, __dir__ = attributes(__name__, _API, modules=_MODULES)
