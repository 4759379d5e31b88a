r"""One home for the descriptions of the parameters that many functions share.

The polygon's functions all take some of ``(N, flagellum, kappa, omega0, body)``; their
meaning, units and ranges are written once here and inserted into each docstring's
``Parameters`` section by :func:`shared_parameters` (as scipy's ``doccer`` does), so a
correction reaches every function at once.
"""

from __future__ import annotations

import textwrap
from collections.abc import Callable
from typing import TypeVar

__all__ = ["PARAMETERS", "shared_parameters"]

F = TypeVar("F", bound=Callable)

#: The shared entries, numpydoc style, without indentation.
PARAMETERS: dict[str, str] = {
    "N": r"""N : int or array_like of int
    Number of flagella on the regular polygon, :math:`N \ge 2` (broadcasts).""",
    "flagellum": r"""flagellum : FlagellumConstants or mapping of str to array_like
    The seven constants :math:`k_C, K_C, k_T, K_T, k_D, k_F, K_F` of one flagellum
    (nondimensional, :math:`R = \mu = 1`); a mapping of arrays broadcasts over a
    grid, and a missing ``k_D`` means zero chirality (validated by
    :func:`~nflag.polygon.symmetry.as_arrays`).""",
    "kappa": r"""kappa : float or array_like
    Hook stiffness :math:`\kappa > 0` (nondimensional).""",
    "omega0": r"""omega0 : float or array_like
    Signed flagellar rotation rate :math:`\omega_0` relative to the body
    (nondimensional); pushing flagella have :math:`\omega_0 K_T < 0`.""",
    "body": r"""body : BodyDrag or None, optional
    Body drag :math:`C_D, C_R`; ``None`` is the Stokes sphere of unit radius,
    :math:`C_D = -6\pi`, :math:`C_R = -8\pi`.""",
    # One polygon, scalars only (the functions that label modes or integrate).
    "N:scalar": r"""N : int
    Number of flagella, :math:`N \ge 2`.""",
    "flagellum:scalar": r"""flagellum : FlagellumConstants
    The constants of one flagellum (nondimensional, :math:`R = \mu = 1`).""",
    "kappa:scalar": r"""kappa : float
    Hook stiffness :math:`\kappa > 0`.""",
    "omega0:scalar": r"""omega0 : float
    Signed rotation rate :math:`\omega_0`.""",
    # The polygon near a wall (nflag.polygon.wall): the in-plane blocks couple.
    "N:in-plane": r"""N : int
    Number of flagella, :math:`N \ge 3` (for N = 2 the x combinations vanish).""",
    "body:wall": r"""body : BodyDrag or None, optional
    Body drag, with or without a coupling ``C_C`` in the flagellar plane (row and
    column z zero); ``None`` is the unit Stokes sphere.""",
    # The Discussion's estimate works in the time unit 1 s (nflag.physical.estimate).
    "N:polygon": r"""N : int
    Number of flagella on the regular polygon, :math:`N \ge 2`.""",
    "body:sphere": r"""body : BodyDrag or None, optional
    Body drag; ``None`` is the unit Stokes sphere (:math:`C_D = -6\pi`, :math:`C_R = -8\pi`).""",
    "kappa:seconds": r"""kappa : float
    Hook stiffness :math:`\kappa > 0` (nondimensional, time unit 1 s).""",
    "omega0:seconds": r"""omega0 : float or array_like
    Signed rotation rate :math:`\omega_0` (nondimensional: rad/s with time unit 1 s).
    Broadcasts.""",
    # A cell of nflag.model and the state of its flagella.
    "cell": r"""cell : Cell
    The cell: geometry, flagellum tensors, hooks, drive and body drag
    (nondimensional, :math:`R = \mu = 1`).""",
    "frames": r"""frames : numpy.ndarray, shape (N, 3, 3)
    Current flagellum frames :math:`R_i` in the body frame (rotations, checked to
    1e-8); column 2 is the flagellum axis :math:`e^{(i)}`.""",
    "theta": r"""theta : float or array_like of shape (N,), optional
    In-plane angles :math:`\theta_i` (radians; a scalar applies to every flagellum;
    default 0).""",
    "phi": r"""phi : float or array_like of shape (N,), optional
    Out-of-plane angles :math:`\phi_i` (radians; default 0).""",
    "labels": r"""labels : list of tuple of (complex, str, str or None), optional
    The labelled spectrum of :func:`nflag.polygon.symmetry.labelled_spectrum`
    (one entry per mode); each mode takes the name of the nearest labelled
    eigenvalue, each label used once, ties between degenerate branches broken by
    axis.  ``None`` (default) leaves ``label`` unset.""",
    # The linearised Stokeslet cell of nflag.stokeslets.stability.
    "lin": r"""lin : Linearisation
    The Jacobians :math:`J = \kappa J_\kappa + \omega_0 J_\omega` of a Stokeslet cell
    (:func:`~nflag.stokeslets.stability.linearise`, or a shipped run's).""",
    # A random cell of nflag.population.
    "population": r"""population : Population
    How the cell is drawn.""",
    "N:population": r"""N : int
    Number of flagella, :math:`N \ge 1`.""",
    "index": r"""index : int
    The cell's number within the population (any integer; seeds the stream).""",
    "seed": r"""seed : int, optional
    The sweep's seed (default 0); the random stream is seeded by ``(seed, N, index)``.""",
    # The quadrature of nflag.model.rft.
    "drag": r"""drag : DragCoefficients
    The resistive-force coefficients :math:`C_n, C_t`.""",
    "per_panel": r"""per_panel : int, optional
    Gauss-Legendre nodes per panel of the centreline (:math:`\ge 2`; default 32).""",
    # A Returns entry, for the drag laws of nflag.model.rft.DragCoefficients.
    "returns:drag": r"""DragCoefficients
    The coefficients :math:`C_n, C_t` (negative; drag per unit length in units of
    the viscosity, :math:`\mu = 1`) with ``source`` naming the law.""",
    # Both sections of the two logarithmic drag laws (slender rod, Gray & Hancock).
    "sections:log_law": r"""Returns
-------
DragCoefficients
    The coefficients :math:`C_n, C_t` (negative; drag per unit length in units of
    the viscosity, :math:`\mu = 1`) with ``source`` naming the law.

Raises
------
ParameterError
    If a length is not positive or the filament is not slender: the logarithm
    :math:`\ln(2\ell/a)` of twice the length over the radius must exceed 1/2.""",
    # The torque drive of Appendix B (nflag.polygon.torque, nflag.polygon.appendix_b).
    "M0": r"""M0 : float or array_like
    Signed motor torque :math:`M_0` (nondimensional, in the units of :math:`\kappa`);
    the spin it sets is :math:`\omega_0 = M_0/|K_F|` (eq:T09), which needs
    :math:`K_F < 0`.  Broadcasts.""",
    "flagellum:appendix-b": r"""flagellum : FlagellumConstants or mapping of str to array_like
    The constants of one flagellum (nondimensional, :math:`R = \mu = 1`; a mapping of
    arrays broadcasts over a grid); :math:`K_F < 0` is required (the spin
    :math:`\omega_0 = M_0/|K_F|`, eq:T09).  Its :math:`k_D` is not used: Appendix B's
    forms are those of :math:`k_D = 0`.""",
    # Section IV's tables of differences (nflag.paper.pair_tables).
    "raises:difference": r"""ParameterError
    If a difference is negative or NaN (:func:`difference_text`).""",
    # Section 3's printed forms (nflag.paper.two_flagella).
    "flagellum:section3": r"""flagellum : FlagellumConstants or mapping of str to float
    The constants of one flagellum (nondimensional, :math:`R = \mu = 1`).  The
    printed forms involve :math:`k_C, k_T, k_F, K_T, K_F` only: the chirality
    :math:`k_D` (neglected in Section 3) and :math:`K_C` are ignored.""",
    "body:section3": r"""body : BodyDrag or None, optional
    Body drag with :math:`C_D` and :math:`C_R` equal along y and z; those values
    enter :math:`C_D' = C_D + 2k_C` and :math:`C_R' = C_R + 2k_C + 4k_T + 2k_F`
    (the x values and a coupling ``C_C`` do not).  ``None`` (default) is the unit
    Stokes sphere, :math:`C_D = -6\pi`, :math:`C_R = -8\pi`.""",
    # Raises entries of the linearisation (nflag.model.linear) and of Section 3's cell.
    "raises:equilibrium": r"""ParameterError
    If ``cell`` is not a :class:`~nflag.model.cell.Cell`, or its rest configuration is
    not an equilibrium (:math:`U`, :math:`\Omega` or a bending rate there exceeds
    1e-9 times the largest drive value, or 1e-9 if that is below one).""",
    "raises:two-flagella": r"""ParameterError
    If ``cell`` is not a :class:`~nflag.model.cell.Cell` with :math:`N = 2`, is
    torque-driven, or its rest configuration is not an equilibrium.""",
    # A number printed by the book's rule (nflag.plot.numbers).
    "x:number": r"""x : real number
    Finite; integers (``int``, numpy integers) print exactly, all digits.""",
    "digits:number": r"""digits : int, optional
    Significant digits of a non-integer, trailing zeros kept (an integer, Python or
    numpy, :math:`\ge 1`, checked also for integer ``x``; default 3).""",
    # A sphere near a plane wall (nflag.physical.wall).
    "gap": r"""gap : float or array_like
    The gap between sphere and wall in sphere radii, :math:`\epsilon = h/R - 1 > 0`
    (:math:`h`: the centre's distance from the wall).""",
    # A followed steady branch (nflag.model.spread).
    "branch": r"""branch : Branch
    A followed branch (:func:`~nflag.model.spread.steady_branch`).""",
    # Physical quantities (nflag.physical).
    "quantity": r"""name : str
    A key of :data:`QUANTITIES` (``"C_D"``, ``"k_F"``, ``"kappa"``, ``"omega"``,
    ``"length"``, ...).""",
    "scales": r"""scales : Scales
    The SI sizes of :math:`R`, :math:`\mu` and :math:`T`.""",
    "raises:unit": r"""ParameterError
    If ``name`` is unknown, ``value`` not finite, or ``unit`` of the wrong dimension.""",
    "symbol": r"""symbol : str
    The preset's name for the quantity (``"R"``, ``"mu"``, ``"kappa"``, ``"C_D"``,
    ``"C_R"``, a flagellum constant such as ``"k_F"``, ...).""",
    # Drawings of a cell (nflag.plot.drawing).
    "ax:drawn": r"""ax : matplotlib.axes.Axes
    The axes to draw on.""",
    "zorder:drawn": r"""zorder : float, optional
    Drawing layer.""",
    "fontsize:label": r"""fontsize : float or None, optional
    Font size of the label, points (default: the style's ``font.size``).""",
    "view": r"""view : View, optional
    The camera (default :data:`OBLIQUE`).""",
    "length:drawn": r"""length : float, optional
    Flagellum length, cell radii (default 2.2).""",
    "shape:drawn": r"""shape : {"rod", "helix"}, optional
    Draw each flagellum as a straight rod (default) or a helix about its axis
    (:func:`flagellum_points`).""",
    "colors:drawn": r"""colors : str or sequence of str or None, optional
    One colour for every flagellum, or N colours; ``None``: the default blue.""",
}


def shared_parameters(*names: str) -> Callable[[F], F]:
    """Insert the :data:`PARAMETERS` entries ``names`` into the decorated function's
    ``Parameters`` section.

    An entry goes where the docstring has a line ``%(name)s`` (as in scipy's
    ``doccer``), so that the section keeps the order of the signature; the others, in
    the order given, at the top of the section (after its dashed underline).  A key may
    carry a variant after a colon (``"N:scalar"``); the entry names the parameter.

    Raises
    ------
    KeyError
        For a name that has no shared entry.
    ValueError
        If the docstring has no ``Parameters`` section.
    """
    entries = [PARAMETERS[n] for n in names]

    def decorate(func: F) -> F:
        doc = func.__doc__
        if doc is None:  # python -OO
            return func
        head = doc.find("Parameters\n")
        if head < 0:
            raise ValueError(f"{func.__qualname__} has no Parameters section")
        line_start = doc.rfind("\n", 0, head) + 1
        indent = doc[line_start:head]
        top = []
        for name, entry in zip(names, entries, strict=True):
            marker = f"{indent}%({name})s\n"
            if marker in doc:
                doc = doc.replace(marker, textwrap.indent(entry, indent) + "\n", 1)
            else:
                top.append(entry)
        underline_end = doc.index("\n", head + len("Parameters\n")) + 1
        block = "".join(textwrap.indent(e, indent) + "\n" for e in top)
        func.__doc__ = doc[:underline_end] + block + doc[underline_end:]
        return func

    return decorate
