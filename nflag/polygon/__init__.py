r"""The analytic route: the regular N-polygon by its symmetry, in O(N).

``symmetry``
    the symmetry-adapted angles (eq. (150a)-(150b)) that split the problem into three
    4x4 axis blocks and the :math:`2N-6` hook modes at :math:`\kappa/k_F` (Theorems 4.1,
    5.1), the reduced 2x2 matrices and the labelled spectrum;
``closed_form``
    the growth rates and critical rates in closed form (eq. (151c)-(153b), N = 2:
    eq. (81d2a)-(81e2)), the ratio r of Fig. 4 and its unity contour;
``affine``
    where a 2x2 block affine in its drive (rotation rate or motor torque) first loses
    stability, real or oscillatory;
``onset``
    the first loss of stability for :math:`\omega_0 > 0`, real or oscillatory;
``perturbation``
    the chirality :math:`k_D` to first order (Section 5);
``torque``
    the torque-driven cell (Appendix B's two motor models) for any N, derived from the
    balance;
``appendix_b``
    Appendix B's printed N = 2 reduction (eq. (T10a1)-(T14)) beside the derived one;
``helices``
    a quasi-random spread of helical flagella for testing the closed forms away from
    E. coli;
``block_modes``
    how much a mode of a symmetry block translates per unit rotation;
``torque_branches``
    the four branches of the torque-driven N = 2 cell, followed in the motor torque;
``mode_names``
    the paper's symbol for each mode label (:math:`A_T`, :math:`A_{R3}`, ...);
``rods``
    rod-like flagella (Section 3A): the ratio r of Fig. 4, its r = 1 contours in the
    prefactor and the filament radius, and how N moves them (Section 4D);
``wall``
    the polygon with a wall's body drag, which couples translation to rotation: the x and
    y blocks tied into one in-plane system, the z block apart, and the exact thresholds
    (oscillatory in the plane once the wall couples and :math:`k_D \ne 0`).

Nothing here uses the first-principles balance, except where a docstring says a dense
check is made; the two routes are compared in :mod:`nflag.paper`.
"""

from nflag._lazy import submodules

__all__ = [
    "affine",
    "appendix_b",
    "block_modes",
    "closed_form",
    "helices",
    "mode_names",
    "onset",
    "perturbation",
    "rods",
    "symmetry",
    "torque",
    "torque_branches",
    "wall",
]
__getattr__, __dir__ = submodules(__name__, __all__)
