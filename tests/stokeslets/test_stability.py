"""The interacting linear stability of the polygon cell (nflag.stokeslets.stability)."""

from functools import cache

import numpy as np
import pytest

from nflag.compare import relative_error
from nflag.constants import BodyDrag
from nflag.model.cell import Cell, RotationDrive
from nflag.model.frames import polygon_frames
from nflag.model.linear import jacobian as first_principles_jacobian
from nflag.polygon import closed_form
from nflag.stokeslets.helix import helix_constants
from nflag.stokeslets.stability import (
    SYMMETRY_TOL,
    critical_rates,
    ecoli_cell,
    first_onset,
    hook_modes,
    jacobian,
    linearise,
    shipped_run,
    shipped_runs,
)
from nflag.validation import ParameterError

# Coarse resolution: the properties tested hold at any resolution.
COARSE = dict(body_points=200, per_turn=8, phases=2)
KAPPA, OMEGA0 = 0.7, 1.3


@cache
def interacting(N, step=1e-3):
    return linearise(ecoli_cell(N, **COARSE), step)


def isolated_cell(N):
    # gap 0 so that the bases lie on the unit sphere, as the first-principles Cell needs.
    return ecoli_cell(N, **COARSE, gap=0.0, interactions=False, body=BodyDrag().resistance)


def isolated_constants(cell):
    """The seven constants of the cell's isolated Stokeslet helix, at its discretisation."""
    return helix_constants(cell.length, cell.pitch, cell.helix_radius, cell.filament_radius,
                           segments=cell.segments)


@pytest.mark.parametrize("N", [2, 3])
def test_without_interactions_equals_first_principles_route(N):
    # (a) Self blocks only: the Stokeslet Jacobian is the RFT-route Jacobian built with the
    # isolated helix's Stokeslet constants, to the finite differences' O(h^2) truncation.
    cell = isolated_cell(N)
    lin = linearise(cell)
    f = isolated_constants(cell)
    model = Cell(attachments=polygon_frames(N)[:, :, 2], rest_frames=polygon_frames(N),
                 flagella=(f,) * N, kappa=np.full(N, KAPPA),
                 drive=RotationDrive(np.full(N, OMEGA0)), body=BodyDrag())
    assert relative_error(lin.jacobian(KAPPA, OMEGA0), first_principles_jacobian(model)) < 1e-5
    assert lin.equilibrium_defect < 1e-12


def test_without_interactions_thresholds_match_closed_form():
    # The pencil's crossings of the isolated cell are the closed-form "exact" rates.
    N = 3
    cell = isolated_cell(N)
    lin = linearise(cell)
    f = isolated_constants(cell)
    exact = closed_form.critical_rates(N, f, KAPPA, BodyDrag(), model="exact")
    got = {}
    for c in critical_rates(lin, KAPPA):
        got.setdefault(c.label, c.omega0)
    assert set(got) == {"T", "T3", "R", "R3"}
    for label, value in got.items():
        assert relative_error(value, float(np.real(exact["omega0" + label]))) < 1e-5


def test_eigenvalues_independent_of_step():
    # (b) Two steps a factor 3 apart: the O(h^2) truncation changes the spectrum by
    # far less than 1e-4 of the spectral radius.
    N = 2
    lam = [np.sort_complex(np.linalg.eigvals(interacting(N, h).jacobian(KAPPA, OMEGA0)))
           for h in (1e-3, 3e-3)]
    assert np.abs(lam[0] - lam[1]).max() < 1e-4 * np.abs(lam[0]).max()


def test_in_plane_pairs_degenerate():
    # (c) N = 3: the in-plane crossings come in pairs (the C_3 symmetry), to the
    # discretisation's symmetry defect (Fibonacci points, finite phase average).
    lin = interacting(3)
    assert lin.equilibrium_defect < 1e-3
    rates = critical_rates(lin, KAPPA)
    labels = [c.label for c in rates]
    for label in ("T", "R3"):  # the in-plane ones (paper names: R3 is in-plane)
        pair = [c.omega0 for c in rates if c.label == label]
        assert len(pair) == 2
        assert abs(pair[0] - pair[1]) < 1e-3 * max(c.omega0 for c in rates)
    assert labels.count("T3") == 1 and labels.count("R") == 1
    # In the spectrum itself at a generic rate: the eigenvalues pair up likewise.
    lam = np.sort_complex(np.linalg.eigvals(lin.jacobian(KAPPA, OMEGA0)))
    rho = np.abs(lam).max()
    gaps = np.abs(lam[:, None] - lam[None, :]) + np.eye(len(lam)) * rho
    assert np.sum(gaps.min(axis=1) < 1e-3 * rho) >= 4


def test_interactions_change_thresholds():
    # The interaction blocks are not small: the thresholds move by more than 1 %.
    N = 3
    with_i = {c.label: c.omega0 for c in critical_rates(interacting(N), KAPPA)}
    without = {c.label: c.omega0 for c in critical_rates(
        linearise(ecoli_cell(N, **COARSE, interactions=False)), KAPPA)}
    assert all(relative_error(with_i[k], without[k]) > 1e-2 for k in ("T", "R", "R3"))


def test_bad_input():
    with pytest.raises(ParameterError, match="step"):
        linearise(isolated_cell(2), step=0.5)
    with pytest.raises(ParameterError, match="kappa"):
        jacobian(2, -1.0, 1.0, **COARSE)
    with pytest.raises(ParameterError, match="N"):
        ecoli_cell(1)


def test_four_rates_named_once_for_two_flagella():
    # N = 2 has no degenerate pair: four crossings, each of the paper's rates once, the
    # translational ones the more translating (even though interactions mix them).
    rates = critical_rates(interacting(2), KAPPA)
    assert sorted(c.label for c in rates) == ["R", "R3", "T", "T3"]
    share = {c.label: c.translation_share for c in rates}
    assert min(share["T"], share["T3"]) > max(share["R"], share["R3"])


def test_hook_modes_without_interactions_are_kappa_over_kF():
    # Theorem IV.1 in the Stokeslet structure without interactions: the 2N - 6 sector
    # modes all decay at kappa/k_F of the isolated helix, at any drive.
    N = 5
    cell = isolated_cell(N)
    lin = linearise(cell)
    f = isolated_constants(cell)
    for omega0 in (0.0, OMEGA0):
        modes = hook_modes(lin, KAPPA, omega0)
        assert len(modes.eigenvalues) == 2 * N - 6
        assert sorted(modes.wavenumbers) == [2, 2, 2, 2]
        assert np.abs(modes.eigenvalues / (KAPPA / f.k_F) - 1).max() < 1e-5
        assert modes.invariance_defect < 1e-8


def test_hook_modes_with_interactions():
    # N = 4: the one sector m = 2 carries 2N - 6 = 2 modes; the sector stays invariant to
    # the discretisation's symmetry defect, and the modes decay.
    lin = interacting(4)
    modes = hook_modes(lin, KAPPA, OMEGA0)
    assert list(modes.wavenumbers) == [2, 2]
    assert modes.invariance_defect < 1e-3
    assert modes.eigenvalues.real.max() < 0
    assert hook_modes(interacting(3), KAPPA, OMEGA0).eigenvalues.size == 0


def test_first_onset_is_lowest_real_crossing():
    lin = interacting(2)
    onset = first_onset(lin, KAPPA)
    rates = critical_rates(lin, KAPPA)
    assert not onset.oscillatory
    assert relative_error(onset.omega0, rates[0].omega0) < 1e-9
    assert onset.label == rates[0].label
    # Just below the onset the cell is stable, just above one mode grows.
    for factor, growing in ((0.999, 0), (1.001, 1)):
        lam = np.linalg.eigvals(lin.jacobian(KAPPA, factor * onset.omega0))
        assert int(np.sum(lam.real > 0)) == growing


def test_shipped_runs():
    # scripts/stokeslet_thresholds.py: the run without interactions at the chapter's
    # resolution and the interacting one at half of it are recomputed in full; the
    # interacting Jacobians at three times the step agree (O(h^2) truncation).
    runs = shipped_runs()
    assert {r.name for r in runs} >= {"chapter", "step"}
    chapter = shipped_run("chapter", 2)
    again = linearise(ecoli_cell(2, **chapter.resolution, interactions=False), chapter.step)
    assert relative_error(again.J_kappa, chapter.isolated.J_kappa) < 1e-9
    assert relative_error(again.J_omega, chapter.isolated.J_omega) < 1e-9
    # One interacting point recomputed: the cheapest shipped run (half the resolution).
    coarse = shipped_run("coarse", 2)
    again = linearise(ecoli_cell(2, **coarse.resolution), coarse.step)
    for part in ("J_kappa", "J_omega", "response_kappa", "response_omega"):
        assert relative_error(getattr(again, part), getattr(coarse.interacting, part)) < 1e-9
    step = shipped_run("step", 2)
    assert step.step == 3 * chapter.step and step.resolution == chapter.resolution
    for part in ("J_kappa", "J_omega"):
        assert relative_error(getattr(step.interacting, part),
                              getattr(chapter.interacting, part)) < 1e-4
    for run in runs:
        assert run.interacting.equilibrium_defect < 1e-3
        assert run.interacting.J_kappa.shape == (2 * run.N, 2 * run.N)
    with pytest.raises(ParameterError, match="no shipped Stokeslet run"):
        shipped_run("chapter", 99)
    # Two base gaps were run for N = 2: the name alone is ambiguous, the gap decides.
    with pytest.raises(ParameterError, match="2 shipped Stokeslet runs 'gap'"):
        shipped_run("gap", 2)
    gaps = sorted(r.resolution["gap"] for r in runs if r.name == "gap" and r.N == 2)
    assert [shipped_run("gap", 2, gap=g).resolution["gap"] for g in gaps] == gaps


def test_hook_sector_crossing_is_a_pencil_crossing():
    # With interactions a hook mode (sector m = 2, no body motion) crosses zero as the
    # spin grows: the pencil's crossing classified as moving no body is a zero of the
    # sector's own eigenvalues (two computations: QZ of the full pencil, eig of B^T J B).
    lin = interacting(4)
    kappa = 5.0  # the ecoli-rft preset's hook stiffness (nondimensional)
    free = [c.omega0 for c in critical_rates(lin, kappa) if c.axis is None]
    assert free
    modes = hook_modes(lin, kappa, free[0])
    # The sector is invariant up to the discretisation's symmetry defect, which moves its
    # eigenvalue at second order: zero to far below SYMMETRY_TOL of the hook modes' scale.
    assert modes.invariance_defect < SYMMETRY_TOL
    scale = np.abs(hook_modes(lin, kappa, 0.0).eigenvalues).max()
    assert np.abs(modes.eigenvalues.real).min() < SYMMETRY_TOL * scale


def test_a_double_root_gets_one_mode_of_each_class():
    # N = 2 is, spin-averaged, symmetric about the flagellar axis, so its normal and
    # in-plane rotational crossings pair up; in the shipped run with the base gap halved
    # they coincide to round-off.  The null space of the double root is split by symmetry
    # class (an orthonormal basis), not read off one arbitrary eigenvector.
    run = shipped_run("gap", 2, gap=0.05)
    rates = critical_rates(run.interacting, 5.0)
    assert sorted(c.label for c in rates) == ["R", "R3", "T", "T3"]
    R, R3 = (next(c for c in rates if c.label == k) for k in ("R", "R3"))
    assert abs(R.omega0 - R3.omega0) < 1e-8 * R.omega0
    assert (R.axis, R3.axis) == ("z", "in-plane")
