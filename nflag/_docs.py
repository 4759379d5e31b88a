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
}


def shared_parameters(*names: str) -> Callable[[F], F]:
    """Insert the :data:`PARAMETERS` entries ``names``, in that order, at the top of the
    decorated function's ``Parameters`` section (after its dashed underline).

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
        underline_end = doc.index("\n", head + len("Parameters\n")) + 1
        block = "".join(textwrap.indent(e, indent) + "\n" for e in entries)
        func.__doc__ = doc[:underline_end] + block + doc[underline_end:]
        return func

    return decorate
