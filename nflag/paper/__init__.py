r"""What the paper prints, and where the two routes meet it.

``numbering``
    the numbers the paper prints (equations, figures, sections, theorems), counted from
    its LaTeX as LaTeX counts them: the label ``eq:75`` is the paper's eq. (31);
``ledger``
    every printed equation as SymPy (the one source of its numeric and LaTeX forms),
    checked against both routes;
``errata``
    each finding where the print and the executed evidence differ, with its evidence;
``polygon_blocks``
    the printed 2x2 blocks of Sections 4A-4C against the symmetry blocks and the dense
    Jacobian;
``pair_comparison``
    each printed pair of Sections IV A–IV C against the first-principles system in the
    paper's variables;
``pair_tables``
    the reader's tables of those comparisons;
``two_flagella``
    Section 3 (N = 2) as printed, against both routes;
``variables``
    the paper's variables: the :math:`\pm` transform of N = 2, with its two orderings.
"""

from nflag._lazy import submodules

__all__ = [
    "errata",
    "ledger",
    "numbering",
    "pair_comparison",
    "pair_tables",
    "polygon_blocks",
    "two_flagella",
    "variables",
]
__getattr__, __dir__ = submodules(__name__, __all__)
