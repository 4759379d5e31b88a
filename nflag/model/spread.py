r"""How the thresholds of the regular polygon move when its flagella differ.

A *spread* :math:`s` gives flagellum :math:`i` of the regular polygon (Section II C) the
factor :math:`1 + s\,p_i` on one of its parameters, with the fixed pattern
:math:`p_i = -1 + 2(i-1)/(N-1)` (evenly from :math:`1-s` to :math:`1+s` around the
polygon): the hook stiffness :math:`\kappa_i`, the length :math:`L_i` (which changes all
seven constants of eq. (25)) or the motor rate :math:`\omega_0 r_i`.

* **Hooks** leave the symmetric rest state an equilibrium, so all real crossings are the
  finite real eigenvalues of a matrix pencil (:func:`nflag.model.unequal.thresholds`).
* **Lengths and motor rates** unbalance the propulsion: the cell already swims and
  turns below any threshold, and the state to follow is the steady branch that starts
  at rest.  The net torque of unequal motors is not along the normal, so the body turns
  about an in-plane axis and that branch leaves the plane of the flagella (its axes
  tilt out of it): the reflection through that plane is no longer a symmetry, and the
  bifurcation of the normal mode becomes *imperfect*.  The branch connected to rest
  then need not lose stability at all: it turns, continuously, from slow in-plane
  drift into swimming along the normal.  :func:`steady_branch` follows it with a step
  that is halved whenever the flagellar axes would move by more than a set angle in
  one step (near the identical cell's onset the branch turns fast, and a large step
  lands on a neighbouring branch); :func:`crossover` is the spin rate at which the
  speed along the normal first equals the speed in the plane, the natural onset of
  an imperfect transition, which tends to the identical cell's threshold as the spread
  goes to zero.

Units: cell radius :math:`R = 1`, viscosity :math:`\mu = 1`.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from nflag._docs import shared_parameters
from nflag.constants import FlagellumConstants
from nflag.model.cell import Cell
from nflag.model.dynamics import steady_state
from nflag.model.linear import linear_system
from nflag.model.modes import Mode, modes
from nflag.model.unequal import thresholds, unequal_polygon
from nflag.validation import (
    ParameterError,
    require_integer,
    require_positive,
    require_real_scalar,
)

__all__ = ["BRANCH_DATA", "KINDS", "Branch", "crossing_modes", "crossover", "hook_crossings",
           "load_branches", "loss_of_stability", "save_branches", "spread_cell", "spread_onset",
           "spread_pattern", "steady_branch"]

#: The followed branches the chapter "Unequal flagella" reads, made by
#: ``scripts/unequal_branches.py`` (each takes seconds; the chapter recomputes some).  It
#: lives with the other shipped sweeps in ``nflag/population/data``: a data file counts
#: in the cache key of every chapter that imports its package, and far fewer chapters
#: import :mod:`nflag.population` than :mod:`nflag.model`.
BRANCH_DATA = (Path(__file__).resolve().parents[1] / "population" / "data"
               / "unequal_branches.json")

#: The parameters a spread can act on.
KINDS = ("hook", "length", "motor")

def spread_pattern(N: int) -> np.ndarray:
    r"""The pattern :math:`p_i = -1 + 2(i-1)/(N-1)`, :math:`i = 1..N` (ends at :math:`\pm1`).

    Parameters
    ----------
    N : int
        Number of flagella (:math:`\ge 2`).

    Returns
    -------
    numpy.ndarray, shape (N,)
        The :math:`p_i`, from -1 to 1 in equal steps.

    Raises
    ------
    ParameterError
        If ``N`` is not an integer :math:`\ge 2`.
    """
    return np.linspace(-1.0, 1.0, require_integer("N", N, 2))


def spread_cell(kind: str, s: float, N: int, flagellum_of: Callable[[float], FlagellumConstants],
                length: float, kappa: float = 1.0) -> Callable[[float], Cell]:
    r"""``cell_at(omega0)`` of the polygon whose flagella carry the spread ``s`` of ``kind``.

    Parameters
    ----------
    kind : {"hook", "length", "motor"}
        Which parameter carries the factors :math:`1 + s p_i` (:func:`spread_pattern`).
    s : float
        The spread, :math:`0 \le s < 1`.
    N : int
        Number of flagella (:math:`\ge 2`).
    flagellum_of : callable
        ``flagellum_of(L)``: the constants of a flagellum of length ``L``.
    length, kappa : float
        The mean length and hook stiffness.

    Returns
    -------
    callable
        ``omega0 -> Cell`` (:func:`nflag.model.unequal.unequal_polygon`).
    """
    if kind not in KINDS:
        raise ParameterError(f"kind must be one of {KINDS}, got {kind!r}")
    s = require_real_scalar("s", s)
    if not 0.0 <= s < 1.0:
        raise ParameterError(f"s (the spread) must be in [0, 1), got {s!r}")
    factors = 1.0 + s * spread_pattern(N)
    mean = flagellum_of(length)
    if kind == "hook":
        return lambda w: unequal_polygon([mean] * N, kappa * factors, w)
    if kind == "motor":
        return lambda w: unequal_polygon([mean] * N, kappa, w, rate_factors=factors)
    flagella = [flagellum_of(length * f) for f in factors]
    return lambda w: unequal_polygon(flagella, kappa, w)


@dataclass(frozen=True)
class Branch:
    r"""The steady branch of a cell followed in :math:`\omega_0` (:func:`steady_branch`).

    Attributes
    ----------
    omega0 : numpy.ndarray, shape (n,)
        The spin-rate scales of the steady states, ascending from 0 (the rest state).
    normal_speed, plane_speed : numpy.ndarray, shape (n,)
        :math:`|U_z|` and :math:`(U_x^2 + U_y^2)^{1/2}`: swimming along the normal of
        the polygon and in its plane.
    top : numpy.ndarray, shape (n,)
        The largest real part of the eigenvalues there (negative: stable); ``-inf`` at
        the rest state (the first), where :func:`steady_branch` computes none.
    tilt : numpy.ndarray, shape (n,)
        The largest out-of-plane component of a flagellar axis.
    """

    omega0: np.ndarray
    normal_speed: np.ndarray
    plane_speed: np.ndarray
    top: np.ndarray
    tilt: np.ndarray

    @property
    def stable(self) -> bool:
        """Whether every state of the branch is linearly stable."""
        return bool(np.all(self.top[1:] < 0))


def steady_branch(cell_at: Callable[[float], Cell], omega_max: float, n_steps: int = 10,
                  max_turn: float = 0.05) -> Branch:
    r"""Follow the steady state that starts at rest from :math:`\omega_0 = 0` to ``omega_max``.

    Parameters
    ----------
    cell_at : callable
        ``omega0 -> Cell``.
    omega_max : float
        End of the branch (> 0).
    n_steps : int
        Nominal equal steps (default 10); a step is halved (down to a thousandth of the
        nominal one) while the root finder fails or the axes move by more than
        ``max_turn``.
    max_turn : float
        Largest change of a flagellar axis per step, radians (default 0.05).

    Returns
    -------
    Branch

    Raises
    ------
    ParameterError
        If a steady state cannot be followed even with the smallest step.
    """
    omega_max = require_positive("omega_max", require_real_scalar("omega_max", omega_max))
    frames = cell_at(0.0).rest_frames
    h0 = omega_max / n_steps
    rows = [(0.0, 0.0, 0.0, -np.inf, 0.0)]
    w, h = 0.0, h0
    while w < omega_max * (1 - 1e-12):
        step = min(h, omega_max - w)
        state = steady_state(cell_at(w + step), frames)
        turn = float(np.abs(state.frames[:, :, 2] - frames[:, :, 2]).max())
        if not state.converged or turn > max_turn:
            if step < 1e-3 * h0:
                raise ParameterError(f"cannot follow the steady branch past omega0 = {w:.6g}")
            h = step / 2
            continue
        w, frames = w + step, state.frames
        U = state.motion.U
        rows.append((w, abs(float(U[2])), float(np.hypot(U[0], U[1])),
                     float(state.eigenvalues.real.max()), float(np.abs(frames[:, 2, 2]).max())))
        h = min(2 * h, h0)
    cols = np.array(rows).T
    return Branch(*cols)


@shared_parameters("branch")
def crossover(branch: Branch) -> float:
    r"""The first :math:`\omega_0` at which the normal speed equals the in-plane speed.

    Linear interpolation of :math:`|U_z| - |U_\parallel|` between the two states of the
    branch that bracket its first change of sign.

    Parameters
    ----------

    Returns
    -------
    float
        The crossover spin-rate scale; ``nan`` if the normal speed never catches up
        within the branch.
    """
    d = branch.normal_speed - branch.plane_speed
    return _first_rise(branch.omega0, d, (d[:-1] <= 0) & (d[1:] > 0))


@shared_parameters("branch")
def loss_of_stability(branch: Branch) -> float:
    r"""The first :math:`\omega_0` at which the branch's least stable eigenvalue crosses
    zero (linear interpolation between the bracketing states); ``nan`` if it stays stable.

    Parameters
    ----------

    Returns
    -------
    float
    """
    top = branch.top
    rises = np.zeros(len(top) - 1, dtype=bool)
    rises[1:] = (top[1:-1] < 0) & (top[2:] >= 0)
    return _first_rise(branch.omega0, top, rises)


def _first_rise(omega0: np.ndarray, y: np.ndarray, rises: np.ndarray) -> float:
    """Where ``y`` first crosses zero upwards, by linear interpolation in ``omega0``.

    ``rises[k]`` marks a crossing between states ``k`` and ``k + 1``; the crossing from
    the first state (the branch's start) does not count.  ``nan`` if there is none.
    """
    up = np.flatnonzero(rises)
    up = up[up > 0]
    if up.size == 0:
        return float("nan")
    k = int(up[0])
    w0, w1 = omega0[k], omega0[k + 1]
    return float(w0 + (w1 - w0) * (-y[k]) / (y[k + 1] - y[k]))


def save_branches(path: str | Path, branches: dict[str, Branch], **meta) -> None:
    """Write followed branches as deterministic JSON (shortest round-trip floats, sorted keys).

    Each float is written as Python's ``repr`` writes it: the shortest decimal that reads
    back as the same double, so the file loads bit for bit.  Every non-finite value of
    every field (NaN, +inf, -inf) is written as the stand-in -1e300; :func:`load_branches`
    turns it back into ``-inf`` only in ``top``.

    Parameters
    ----------
    path : str or pathlib.Path
        The file (overwritten), UTF-8, ending in a newline.
    branches : dict of str to Branch
        Keyed as the caller chooses; ``scripts/unequal_branches.py`` uses
        ``"N:kind:spread"``, e.g. ``"4:length:0.05"``.
    **meta
        Stored alongside under ``"meta"`` as given (the cell, the command that made it);
        it must be JSON-serialisable.

    Returns
    -------
    None
        ``path`` holds ``{"branches": {key: {field: [float, ...]}}, "meta": meta}``,
        indented by one space, keys sorted at every level.
    """
    record = {"meta": meta,
              "branches": {k: {f: np.where(np.isfinite(v), v, -1e300).tolist()
                               for f, v in asdict(b).items()}
                           for k, b in branches.items()}}
    Path(path).write_text(json.dumps(record, indent=1, sort_keys=True) + "\n",
                          encoding="utf-8")


def load_branches(path: str | Path = BRANCH_DATA) -> tuple[dict, dict[str, Branch]]:
    """Read branches written by :func:`save_branches`: (meta, branches).

    Parameters
    ----------
    path : str or pathlib.Path, optional
        A file written by :func:`save_branches`; default :data:`BRANCH_DATA`, the
        branches shipped for the chapter "Unequal flagella".

    Returns
    -------
    meta : dict
        The keywords stored with the branches (for the shipped file: ``N``, ``cell``,
        ``command``, ``max_turn``, ``reach``, ``spreads``, ``steps``).
    branches : dict of str to Branch
        The branches by their stored keys (the shipped file's are ``"N:kind:spread"``,
        e.g. ``"4:length:0.05"``), every field a float array, shape (n,).  In ``top``
        the stand-in -1e300 that :func:`save_branches` writes for a non-finite value
        (and anything below it) is read as ``-inf``, so a NaN or ``+inf`` saved there
        also comes back as ``-inf``; the other fields are read as stored, so a
        non-finite value saved there comes back as -1e300.
    """
    record = json.loads(Path(path).read_text(encoding="utf-8"))
    branches = {}
    for k, v in record["branches"].items():
        cols = {f: np.asarray(x, dtype=float) for f, x in v.items()}
        cols["top"] = np.where(cols["top"] <= -1e300, -np.inf, cols["top"])
        branches[k] = Branch(**cols)
    return record["meta"], branches


def spread_onset(kind: str, spreads: Sequence[float], N: int,
                 flagellum_of: Callable[[float], FlagellumConstants], length: float,
                 kappa: float = 1.0, n_steps: int = 10, reach: float = 1.5) -> np.ndarray:
    r"""The onset of the normal (odd) mode against the spread, one value per ``spreads``.

    Hooks by the pencil (:func:`nflag.model.unequal.thresholds`, its first crossing),
    lengths and motors by the :func:`crossover` of their :func:`steady_branch`,
    followed up to ``reach`` times the identical cell's onset (``nan`` where the
    normal speed has not caught up by then).

    Parameters
    ----------
    kind : {"hook", "length", "motor"}
        Which parameter carries the spread (:func:`spread_cell`).
    spreads : sequence of float
        The spreads :math:`s`.
    N : int
        Number of flagella.
    flagellum_of : callable
        ``flagellum_of(L)``: the constants of a flagellum of length ``L``.
    length, kappa : float
        The mean length and hook stiffness.
    n_steps : int
        Nominal continuation steps of :func:`steady_branch`.
    reach : float
        End of the branches, in units of the identical cell's onset.

    Returns
    -------
    numpy.ndarray
        The onsets :math:`\omega_0` (nondimensional rates, :math:`\kappa/\mu R^3`).
    """
    base = thresholds(spread_cell("hook", 0.0, N, flagellum_of, length, kappa)).onset
    out = []
    for s in spreads:
        cell_at = spread_cell(kind, s, N, flagellum_of, length, kappa)
        if kind == "hook" or s == 0.0:
            out.append(thresholds(cell_at).onset)
        else:
            out.append(crossover(steady_branch(cell_at, reach * base, n_steps)))
    return np.array(out)


@shared_parameters("N:scalar")
def hook_crossings(s: float, N: int, flagellum: FlagellumConstants,
                   kappa: float = 1.0) -> np.ndarray:
    r"""All real crossings :math:`\omega_0 > 0` of the polygon with hooks :math:`\kappa(1 + s p_i)`.

    The finite real eigenvalues of the pencil of the affine Jacobian
    (:func:`nflag.model.unequal.thresholds`); at :math:`s = 0` they are the identical
    cell's :math:`\omega_{0T3}, \omega_{0T}` (twice), :math:`\omega_{0R}` and
    :math:`\omega_{0R3}` (twice): the four critical rates of Section IV.

    Parameters
    ----------
    s : float
        The spread of the hook stiffnesses, :math:`0 \le s < 1`: hook :math:`i` has
        :math:`\kappa(1 + s p_i)`, :math:`p_i` of :func:`spread_pattern`.
    %(N:scalar)s
    flagellum : FlagellumConstants
        The constants shared by every flagellum (nondimensional, :math:`R = \mu = 1`).
    kappa : float, optional
        The mean hook stiffness :math:`\kappa > 0` (nondimensional; default 1).

    Returns
    -------
    numpy.ndarray
        The crossings, ascending: the spin rates :math:`\omega_0 > 0` at which a real
        eigenvalue of the rest state's Jacobian is zero, a degenerate one repeated
        (nondimensional, proportional to ``kappa``).  At :math:`s = 0` these are the exact
        rates of the 4x4 axis blocks (:func:`nflag.polygon.closed_form.critical_rates`
        with ``model="exact"``) that are positive: all six for :math:`N \ge 3` and all
        four for :math:`N = 2` (where :math:`\omega_{0T3} = \omega_{0T}` and
        :math:`\omega_{0R} = \omega_{0R3}`, each twice) for the book's flagella; a
        negative rate (a pulling drive's) is not a crossing at :math:`\omega_0 > 0`.

    Raises
    ------
    ParameterError
        If ``s`` is outside :math:`[0, 1)`, ``N < 2``, ``kappa`` is not positive, or
        :func:`~nflag.model.unequal.thresholds` finds no real crossing, a cell unstable
        without spin, or an oscillatory onset before the first real crossing.
    """
    return thresholds(spread_cell("hook", s, N, lambda L: flagellum, 1.0, kappa)).crossings


def crossing_modes(cell_at: Callable[[float], Cell], crossings: Sequence[float]) -> list[Mode]:
    r"""The mode that crosses zero at each crossing: the eigenvector of the first-principles
    Jacobian at that :math:`\omega_0` whose eigenvalue is nearest zero, with the rigid-body
    motion it drives (:func:`nflag.model.modes.modes`).

    Parameters
    ----------
    cell_at : callable
        ``omega0 -> Cell``.
    crossings : sequence of float
        Spin-rate scales at which an eigenvalue is zero (e.g. :func:`hook_crossings`).

    Returns
    -------
    list of Mode
        One per crossing; ``axis`` says whether the motion is along the normal (``"z"``)
        or in the plane, ``translation_per_rotation`` whether it is translation-led.
    """
    out = []
    for w in crossings:
        ms = modes(linear_system(cell_at(float(w))))
        out.append(min(ms, key=lambda m: abs(m.eigenvalue)))
    return out
