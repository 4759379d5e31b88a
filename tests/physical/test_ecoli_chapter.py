"""What chapter 07 (E. coli in physical units) claims, asserted."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from nflag.constants import BodyDrag
from nflag.model.cell import Cell
from nflag.model.linear import linear_system
from nflag.paper.errata import registry
from nflag.physical import estimate, presets
from nflag.physical.spheroid import Spheroid, body_drag
from nflag.polygon.symmetry import drag_sums

NU = ("nu0T", "nu0T3", "nu0R", "nu0R3")
N = 4
W_MOTOR = 2 * math.pi * estimate.MOTOR_HZ


def test_paper_assumptions_reproduce_the_printed_frequencies():
    p = presets.get("ecoli-paper")
    nu = p.critical_frequencies("paper")
    for k in NU:
        assert round(nu[k], presets.PRINTED_DECIMALS) == pytest.approx(
            presets.PRINTED_FREQUENCIES[k], abs=1e-12), k


def test_axial_drag_moves_only_nu0T():
    steps = {s.key: s.frequencies for s in estimate.ladder()}
    a, b = steps["paper"], steps["axial-drag"]
    assert b["nu0T"] / a["nu0T"] - 1 == pytest.approx(0.444, abs=0.01)
    for k in ("nu0T3", "nu0R", "nu0R3"):
        assert b[k] == pytest.approx(a[k], rel=1e-12)
    # The printed value is incompatible with the axial drag of a rod.
    assert round(b["nu0T"], presets.PRINTED_DECIMALS) != presets.PRINTED_FREQUENCIES["nu0T"]


def test_ladder_ends_at_the_presets():
    steps = {s.key: s for s in estimate.ladder()}
    for key, name in (("chirality", "ecoli-complete"), ("lighthill", "ecoli-rft")):
        ref = presets.get(name).critical_frequencies("exact")
        for k in NU:
            assert steps[key].frequencies[k] == pytest.approx(ref[k], rel=1e-10)
    # Spin drag and the couplings are small corrections (below 1 %).
    steps_in_order = ("axial-drag", "spin-drag", "couplings", "chirality")
    for a, b in itertools.pairwise(steps_in_order):
        for k in NU:
            assert steps[b].frequencies[k] == pytest.approx(steps[a].frequencies[k], rel=1e-2)


def test_frequencies_are_linear_in_kappa_in_both_models():
    f, k = estimate.preset_constants("ecoli-complete")
    for model in ("paper", "exact"):
        one = estimate.frequencies(N, f, k, model=model)
        two = estimate.frequencies(N, f, 2 * k, model=model)
        for name in NU:
            assert two[name] == pytest.approx(2 * one[name], rel=1e-12)


def test_drag_choice_spread():
    rows = {r["name"]: r for r in estimate.drag_sensitivity()}
    assert set(rows) == set(estimate.DRAG_SETS)
    # The paper's own filament drag reproduces the paper's c' and the ecoli-paper numbers.
    paper = rows["paper"]
    assert paper["c_prime"] == pytest.approx(0.13, rel=1e-12)
    ref = presets.get("ecoli-paper").critical_frequencies("paper")
    for k in NU:
        assert paper["rod"][k] == pytest.approx(ref[k], rel=1e-9)
    rod = [r["rod"]["nu0T3"] for r in rows.values()]
    helix = [r["helix"]["nu0T3"] for r in rows.values()]
    assert max(rod) / min(rod) < 1.2 < max(helix) / min(helix)
    # Whatever the choice, every threshold stays far below the motor rate.
    highest = max(r[p][k] for k in NU for r in rows.values() for p in ("rod", "helix"))
    assert highest < 0.05 * estimate.MOTOR_HZ


def test_growth_rates_at_the_motor_rate_match_the_dense_jacobian():
    f, k = estimate.preset_constants("ecoli-complete")
    branches = estimate.fastest_mode(N, f, k, W_MOTOR)
    J = linear_system(Cell.polygon(N, f, k, omega0=W_MOTOR)).jacobian()
    dense = np.sort(np.linalg.eigvals(J).real)[::-1]
    # In-plane branches are doubly degenerate for N >= 3.
    expected = np.sort([branches["A_R"], branches["A_R3"], branches["A_R3"], branches["A_T3"],
                        branches["A_T"], branches["A_T"]])[::-1]
    assert np.allclose(dense[:6], expected, rtol=1e-9)
    # The hook modes (kappa/k_F < 0) never lead: the largest branch is the spectrum's.
    assert max(float(v) for v in branches.values()) == pytest.approx(dense[0], rel=1e-9)
    # The fastest-growing mode is the rotation about the normal, not the lowest-threshold
    # translation.
    assert max(branches, key=lambda b: float(branches[b])) == "A_R"
    assert float(branches["A_R"]) > 5 * float(branches["A_T3"])


def test_growth_crossover_is_just_above_the_rotation_threshold():
    f, k = estimate.preset_constants("ecoli-paper")
    w = estimate.growth_crossover(N, f, k)
    g = estimate.fastest_mode(N, f, k, w)
    assert float(g["A_R"]) == pytest.approx(float(g["A_T3"]), rel=1e-6)
    nu = estimate.frequencies(N, f, k)
    assert nu["nu0R"] < w / (2 * math.pi) < 2 * nu["nu0R"]


def test_time_scale_separation():
    f, k = estimate.preset_constants("ecoli-complete")
    g = {b: float(v) for b, v in estimate.fastest_mode(N, f, k, W_MOTOR).items()}
    cell = 2 * math.pi * estimate.CELL_ROTATION_HZ
    assert W_MOTOR / g["A_R"] > 10          # flagellar rotation >> growth (time average safe)
    assert cell / g["A_T3"] > 5             # cell rotation >> growth of the translation mode
    assert cell / g["A_R"] < 2              # ... but not of the fastest mode
    # Counter-rotation of the aligned bundle: ~10 Hz, the paper's order of magnitude.
    assert 5 < float(estimate.counter_rotation(N, f, W_MOTOR)) / (2 * math.pi) < 20
    f0, _ = estimate.preset_constants("ecoli-paper")
    assert float(estimate.counter_rotation(N, f0, W_MOTOR)) == 0.0  # K_F = 0: no torque


def _ecoli_spheroid():
    shape = Spheroid.from_rod(2.5e-6, 0.88e-6)
    return shape, body_drag(shape, length_unit=shape.equatorial, viscosity=1e-3)


def test_spheroid_keeps_the_ordering_and_the_printed_ratio_fails():
    shape, body = _ecoli_spheroid()
    f, k = estimate.preset_constants("ecoli-complete", length=shape.equatorial)
    o = estimate.ordering(N, f, k, body)
    assert not o.printed_condition
    assert o.CD3_CD1 < 2 and o.CR3_CR1 < 2
    assert o.translation_paper and o.rotation_paper
    assert o.translation_exact and o.rotation_exact
    fs, ks = estimate.preset_constants("ecoli-complete")
    assert not estimate.ordering(N, fs, ks).printed_condition  # nor for the sphere


def test_the_ordering_condition_is_CD3_over_CD1_below_two():
    """A body hard to push along z (C_D3 large) breaks omega0T3 < omega0T exactly at CD3/CD1 = 2."""
    f, k = estimate.preset_constants("ecoli-paper")
    base = drag_sums(N, f)
    for target, expected in ((1.9, True), (2.1, False)):
        # Choose the body's z drag so that C_D3 / C_D1 = target.
        CD3_body = target * float(base["C_D1"]) - N * f.k_C
        body = BodyDrag(C_D=(-6 * math.pi, -6 * math.pi, CD3_body), C_R=-8 * math.pi)
        o = estimate.ordering(N, f, k, body)
        assert o.CD3_CD1 == pytest.approx(target, rel=1e-12)
        assert o.translation_paper is expected


def test_spheroid_body_tends_to_the_sphere():
    f, k = estimate.preset_constants("ecoli-complete")
    near = body_drag(Spheroid(1.0 + 1e-7, 1.0), length_unit=1.0)
    a = estimate.frequencies(N, f, k, near, model="exact")
    b = estimate.frequencies(N, f, k, BodyDrag(), model="exact")
    for name in NU:
        assert a[name] == pytest.approx(b[name], rel=1e-6)


def test_errata_of_the_chapter_are_registered_and_established():
    entries = {e.key: e for e in registry()}
    ev = entries["ecoli-nu0T-needs-KC0"].evidence()
    assert round(ev["nu0t-kc0"], presets.PRINTED_DECIMALS) == ev["printed-nu0t"]
    assert ev["nu0t-kc-gamma"] > 1.4 * ev["printed-nu0t"]
    assert ev["others-unchanged"] is True
    ev = entries["spheroid-drag-ratio"].evidence()
    assert ev["sphere-printed-condition"] is False
    assert ev["spheroid-printed-condition"] is False
    assert ev["spheroid-translation-order"] and ev["spheroid-rotation-order"]
    assert ev["spheroid-body-ratio"] > 1
    ev = entries["fastest-mode-at-motor-rate"].evidence()
    assert ev["lowest-threshold"] == r"$\nu_{0T3}$" and ev["fastest-branch"] == "$A_{R}$"
