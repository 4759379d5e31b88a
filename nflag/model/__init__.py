r"""The first-principles route: a cell of N flagella on elastic hooks, from resistive-force
theory to the linear spectrum, with no use of the polygon's symmetry.

Data flow, each module importing only those before it:

``frames``
    rotations and the flagellum frames :math:`\mathsf{R}_i` (eq. (50a), Fig. 2b);
``rft``
    resistive-force theory of one flagellum (eq. (1)-(5)): helices, rods, drag laws, and
    the seven constants of eq. (90a1) by integration and phase averaging;
``cell``
    a cell: body drag, attachments, rest frames, hooks, the drive (rotation or torque);
``balance``
    the force and torque balance (eq. (6)-(20), (30a)) solved for the motion;
``linear``
    its linearisation about the rest state (the matrix of eq. (90c)) and the paper's
    printed matrices for comparison;
``modes``
    eigenmodes and the rigid-body motion each carries;
``dynamics``
    the nonlinear motion in time and its steady states;
``equilibrium``
    the rest state: whether a cell held with unbent hooks moves (Section II B);
``system_comparison``
    comparing two linearised systems entry by entry and by their spectra;
``mode_census``
    counting the modes of pure rotation of a cell;
``unequal``
    unequal flagella, hooks or motors on the polygon: thresholds by the exact pencil or
    by continuation of the steady branch (the Discussion's open case);
``spread``
    how the polygon's thresholds move when one parameter (hook stiffness, length or
    motor rate) is spread evenly over its flagella: hook crossings by the pencil, the
    steady branch followed from rest for lengths and motors, where it turns to swimming.
"""

from nflag._lazy import submodules

__all__ = [
    "balance",
    "cell",
    "dynamics",
    "equilibrium",
    "frames",
    "linear",
    "mode_census",
    "modes",
    "rft",
    "spread",
    "system_comparison",
    "unequal",
]
__getattr__, __dir__ = submodules(__name__, __all__)
