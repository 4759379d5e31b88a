r"""The paper's symbol for each named parameter, for tables and captions.

Parameter names in code are ASCII (``"kappa"``, ``"c_prime"``, ``"K_T"``); a reader sees
the paper's symbols (:math:`\kappa`, :math:`c'`, :math:`K_T`).  One table here, used by
every page that lists parameters.
"""

from __future__ import annotations

__all__ = ["DESCRIPTIONS", "SYMBOLS", "symbol_latex"]

#: Name in code -> the paper's symbol (LaTeX, math mode without delimiters).
SYMBOLS: dict[str, str] = {
    "R": "R", "mu": r"\mu", "L": "L", "kappa": r"\kappa", "C_D": "C_D", "C_R": "C_R",
    "c_prime": "c'", "C_n": "C_n", "C_t": "C_t", "gamma": r"\gamma",
    "pitch": r"\lambda", "helix_radius": "b/2", "helix_angle": r"\Psi", "filament_radius": "a",
    "k_C": "k_C", "K_C": "K_C", "k_T": "k_T", "K_T": "K_T", "k_D": "k_D", "k_F": "k_F",
    "K_F": "K_F", "N": "N",
}

#: Name in code -> what the parameter is, in a few words.
DESCRIPTIONS: dict[str, str] = {
    "R": "body radius", "mu": "viscosity", "L": "flagellum length (arc length of a helix)",
    "kappa": "hook bending stiffness", "C_D": "body translational drag",
    "C_R": "body rotational drag", "c_prime": "slender-rod drag prefactor",
    "C_n": "normal drag coefficient per length", "C_t": "tangential drag coefficient per length",
    "gamma": "drag anisotropy C_t/C_n", "pitch": "helix pitch", "helix_radius": "helix radius",
    "helix_angle": "helix pitch angle", "filament_radius": "filament radius",
    "k_C": "transverse drag", "K_C": "axial drag", "k_T": "transverse force–rotation coupling",
    "K_T": "propulsion (axial force–spin coupling)", "k_D": "chirality coupling",
    "k_F": "transverse rotational drag", "K_F": "axial rotational drag",
}


def symbol_latex(name: str) -> str:
    r"""The paper's symbol for parameter ``name``, in math mode (``"\kappa"``).

    Raises
    ------
    KeyError
        For a name without a symbol in :data:`SYMBOLS`.
    """
    try:
        return SYMBOLS[name]
    except KeyError:
        raise KeyError(f"no symbol for parameter {name!r}; add it to SYMBOLS") from None
