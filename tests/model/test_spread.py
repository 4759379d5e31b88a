"""Spreads of hook stiffness, length and motor rate on the regular polygon (nflag.model.spread)."""

from __future__ import annotations

from functools import cache

import numpy as np
import pytest

from nflag.model.rft import DragCoefficients, flagellum_constants, helix
from nflag.model.spread import (
    hook_crossings,
    spread_cell,
    spread_onset,
    spread_pattern,
    steady_branch,
)
from nflag.model.unequal import thresholds
from nflag.polygon.closed_form import critical_rates
from nflag.validation import ParameterError

DRAG = DragCoefficients.from_prefactor(0.13, 0.7)


@cache
def model_helix(L: float):
    """The model helix of chapter 80 (E. coli-like, units of R)."""
    return flagellum_constants(helix(L, 2.22, 0.2, -1), DRAG)


def test_pattern_runs_evenly_between_the_two_ends():
    assert spread_pattern(4) == pytest.approx([-1, -1 / 3, 1 / 3, 1], abs=1e-15)
    assert np.array_equal(spread_pattern(4.0), spread_pattern(4))  # an integral float is N
    for bad in (1, 2.5, True):
        with pytest.raises(ParameterError, match="N must be an integer >= 2"):
            spread_pattern(bad)


@pytest.mark.parametrize("N", [4, 6])
def test_zero_hook_spread_gives_the_identical_cell(N):
    """Zero spread: the pencil crossings are the polygon's exact critical rates (the
    analytic 4x4 blocks of Section IV), to a tolerance relative to each rate."""
    f = model_helix(10.0).replace(k_D=0.0)
    exact = {k: complex(v).real for k, v in critical_rates(N, f, 1.0, None,
                                                            model="exact").items()}
    expected = np.sort([exact["omega0T3"], exact["omega0R"], *[exact["omega0T"]] * 2,
                        *[exact["omega0R3"]] * 2])
    assert hook_crossings(0.0, N, f) == pytest.approx(expected, rel=1e-9)


@pytest.mark.parametrize("kind", ["length", "motor"])
def test_zero_spread_of_lengths_or_motors_stays_at_rest_up_to_the_onset(kind):
    """At zero spread the followed branch is the rest state (no motion, no tilt) and it
    loses stability at the pencil's onset: two derivations of one threshold."""
    from nflag.model.spread import loss_of_stability

    onset = thresholds(spread_cell("hook", 0.0, 4, model_helix, 10.0)).onset
    # No grid point on the onset itself, where the steady state is ill-conditioned.
    top = 1.3 * onset
    b = steady_branch(spread_cell(kind, 0.0, 4, model_helix, 10.0), top, n_steps=5)
    # "At rest": speeds small against the speed scale of the drive, omega0 |K_T| / 6 pi R.
    speed_scale = top * abs(model_helix(10.0).K_T) / (6 * np.pi)
    assert max(b.normal_speed.max(), b.plane_speed.max()) < 1e-9 * speed_scale
    assert b.tilt.max() < 1e-9
    # The linear interpolation of the least stable eigenvalue between two steps converges
    # to the pencil's onset as the step shrinks (the eigenvalue is smooth, not linear, in
    # omega0: its error here is a few 1e-6 for a step of a tenth of the onset).
    fine = steady_branch(spread_cell(kind, 0.0, 4, model_helix, 10.0), top, n_steps=10)
    coarse_error = abs(loss_of_stability(b) / onset - 1)
    fine_error = abs(loss_of_stability(fine) / onset - 1)
    assert fine_error < 1e-5 and fine_error < coarse_error


def test_the_identical_cell_crosses_in_the_papers_order():
    """Section IV: the normal translation first, then the in-plane translations, then the
    rotations (translation-led: |U| > R|Omega| for the first three, rotation-led after)."""
    from nflag.model.spread import crossing_modes

    f = model_helix(10.0)
    ms = crossing_modes(spread_cell("hook", 0.0, 4, model_helix, 10.0),
                        hook_crossings(0.0, 4, f))
    assert [m.axis for m in ms[:3]] == ["z", "in-plane", "in-plane"]
    assert all(m.translation_per_rotation > 1 for m in ms[:3])
    assert all(m.translation_per_rotation < 1 for m in ms[3:])


def test_uniform_factors_are_a_rescaling():
    """Hand-checkable: the velocities are linear in (omega0, kappa) jointly, so hooks
    all stiffer by a factor k move every crossing by k."""
    f = model_helix(10.0)
    base = hook_crossings(0.0, 4, f)
    assert hook_crossings(0.0, 4, f, kappa=1.3) == pytest.approx(1.3 * base, rel=1e-9)


def test_hook_spread_is_continuous_and_even():
    """Small spreads move the onset continuously; reversing the pattern is a relabelling
    of the mirror-image cell, so the shift is even in s: quadratic at small s."""
    f = model_helix(10.0).replace(k_D=0.0)
    s = np.array([0.0, 0.01, 0.02])
    on = spread_onset("hook", s, 4, lambda L: f, 10.0)
    shift = on[1:] / on[0] - 1
    assert 0 < abs(shift[0]) < abs(shift[1]) < 1e-2
    assert shift[1] / shift[0] == pytest.approx(4.0, rel=0.02)


def test_bad_spreads_are_refused():
    with pytest.raises(ParameterError, match="kind"):
        spread_cell("colour", 0.1, 4, model_helix, 10.0)
    with pytest.raises(ParameterError, match=r"s \(the spread\)"):
        spread_cell("hook", 1.2, 4, model_helix, 10.0)


def test_the_shipped_branches_match_the_code():
    """Recompute the cheapest branch of nflag/population/data/unequal_branches.json."""
    from nflag.model.spread import load_branches

    meta, branches = load_branches()
    cell = meta["cell"]
    assert cell["L"] == 10.0 and cell["c"] == 0.13 and cell["gamma"] == 0.7
    key = min(branches, key=lambda k: len(branches[k].omega0))
    N, kind, s = key.split(":")
    base = thresholds(spread_cell("hook", 0.0, int(N), model_helix, cell["L"])).onset
    b = steady_branch(spread_cell(kind, float(s), int(N), model_helix, cell["L"]),
                      meta["reach"] * base, meta["steps"], meta["max_turn"])
    stored = branches[key]
    np.testing.assert_allclose(b.omega0, stored.omega0, rtol=1e-12)
    # Speeds relative to the largest on the branch (a speed that is zero by symmetry
    # would be round-off of either sign otherwise).
    for f in ("normal_speed", "plane_speed"):
        ref = getattr(stored, f)
        assert np.abs(getattr(b, f) - ref).max() <= 1e-6 * np.abs(ref).max()


def test_lengths_make_the_transition_imperfect():
    """Unequal lengths: the branch from rest stays stable, and its normal speed catches
    up with the in-plane drift close to the identical cell's threshold, later the
    larger the spread (from the shipped branches)."""
    from nflag.model.spread import crossover, load_branches, loss_of_stability

    _, branches = load_branches()
    onset = thresholds(spread_cell("hook", 0.0, 4, model_helix, 10.0)).onset
    spreads = (0.1, 0.2, 0.3)
    xs = [crossover(branches[f"4:length:{s:g}"]) / onset for s in spreads]
    assert all(branches[f"4:length:{s:g}"].stable for s in spreads)
    assert all(np.isnan(loss_of_stability(branches[f"4:length:{s:g}"])) for s in spreads)
    assert 1 < xs[0] < xs[1] < xs[2] < 1.5


def test_unequal_motors_tilt_even_achiral_flagella_out_of_the_plane():
    """The reflection through the polygon's plane is not a symmetry of an unequal cell:
    with k_D = 0 the steady axes below the onset still leave the plane (the net motor
    torque turns the body about an in-plane axis)."""
    achiral = lambda L: model_helix(L).replace(k_D=0.0)  # noqa: E731
    onset = thresholds(spread_cell("hook", 0.0, 4, achiral, 10.0)).onset
    b = steady_branch(spread_cell("motor", 0.1, 4, achiral, 10.0), 0.5 * onset, n_steps=2)
    assert b.tilt[-1] > 1e-3 and b.stable
