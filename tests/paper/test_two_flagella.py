"""Section 3 (N = 2): the four blocks, the growth rates and their determinants, the critical
rates from the full Jacobian, the modes with and without K_F, and Fig. 4's contour.

The triangular structure of eq:81d itself is tested in tests/test_linear.py
(test_two_flagella_structure) and the r = 1 contour over (c, L) in
tests/test_closed_form.py; here the rest of the chapter's claims."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nflag.model.cell import Cell
from nflag.model.linear import jacobian
from nflag.model.rft import effective_normal_coefficient
from nflag.paper.errata.two_flagella import ERRATA
from nflag.paper.two_flagella import (
    block_modes,
    first_principles_blocks,
    growth_rates_printed,
    jacobian_critical_rates,
    printed_blocks,
)
from nflag.physical import presets
from nflag.polygon.closed_form import critical_rates, growth_rates
from nflag.polygon.rods import (
    UNITY_CONTOUR_PEAK,
    radius_window,
    ratio_r,
    slender_rod_prefactor,
    unity_contour_radius,
)
from nflag.validation import ParameterError
from tests.strategies import helices, kappas

ECOLI = presets.get("ecoli-complete").nondimensional()
F = ECOLI.flagellum.replace(k_D=0.0)
KAPPA = ECOLI.kappa
NU = 2 * math.pi  # rad/s per Hz


@settings(max_examples=25, deadline=None)
@given(f=helices, kappa=kappas, factor=st.floats(-3.0, 3.0))
def test_first_principles_system_is_the_four_printed_blocks(f, kappa, factor):
    """eq:81d01-eq:81d04: in (theta+-, phi+-) the 10-dim first-principles system is the
    four printed 2x2 blocks plus an undriven x pair (U_x = Omega_x = 0)."""
    f = f.replace(k_D=0.0)
    omega0 = factor * kappa * abs(f.k_C * f.k_F / (f.K_T * f.k_T))
    b = first_principles_blocks(Cell.polygon(2, f, kappa, omega0=omega0))
    assert b.leakage < 1e-10
    assert np.abs(b.x_rhs).max() < 1e-12 * np.abs(b.x_matrix).max()
    assert abs(np.linalg.det(b.x_matrix)) > 0
    for name, (M, G) in printed_blocks(f, kappa, omega0).items():
        Mf, Gf = b.blocks[name]
        scale = np.abs(M).max() + np.abs(G).max()
        np.testing.assert_allclose(Mf, M, atol=1e-10 * scale, err_msg=name)
        np.testing.assert_allclose(Gf, G, atol=1e-10 * scale, err_msg=name)


def test_blocks_need_the_achiral_flagellum():
    """With k_D != 0 (Section 5) the four blocks couple: the decomposition is Section 3's."""
    f = presets.get("ecoli-complete").nondimensional().flagellum
    assert f.k_D != 0
    assert first_principles_blocks(Cell.polygon(2, f, KAPPA, omega0=10.0)).leakage > 1e-6
    with pytest.raises(ParameterError, match="N = 2"):
        first_principles_blocks(Cell.polygon(3, F, KAPPA, omega0=1.0))


@settings(max_examples=25, deadline=None)
@given(f=helices, kappa=kappas, factor=st.floats(0.0, 3.0))
def test_growth_rates_with_the_block_determinant_are_the_eigenvalues(f, kappa, factor):
    """eq:81d2a-c with Delta_D = det(eq:81d01) = C_D' k_F - 2 k_T^2 are the Jacobian's."""
    f = f.replace(k_D=0.0)
    if f.K_T * f.k_T < 0:  # the printed absolute values assume the paper's sign convention
        f = f.replace(K_T=-f.K_T)
    omega0 = factor * kappa * abs(f.k_C * f.k_F / (f.K_T * f.k_T))
    g = growth_rates_printed(f, kappa, omega0)
    modes = {(m.name, m.axis): m for m in block_modes(Cell.polygon(2, f, kappa, omega0=omega0))}
    scale = abs(g["A_T"]) + abs(g["A_R"])
    for axis in ("y", "z"):
        assert modes[("A_T", axis)].eigenvalue == pytest.approx(g["A_T"], abs=1e-10 * scale)
        assert modes[("A_R", axis)].eigenvalue == pytest.approx(g["A_R"], abs=1e-10 * scale)
    ref = growth_rates(2, f, kappa, omega0)
    assert g["A_RT"] == pytest.approx(ref["A_RT3"], abs=1e-12 * scale + 1e-300)


def test_printed_determinant_is_wrong():
    """eq:81d2a prints Delta_D = C_D' k_F - 2 k_F^2: negative for E. coli, where it would
    make the resting cell unstable and the driven one stable."""
    printed = growth_rates_printed(F, KAPPA, 0.0, determinant="printed")
    assert printed["Delta_D"] < 0 < printed["A_T"]
    w = 100 * NU
    at = growth_rates_printed(F, KAPPA, w, determinant="printed")["A_T"]
    dense = np.linalg.eigvals(jacobian(Cell.polygon(2, F, KAPPA, omega0=w))).real
    assert at < 0 < dense.max()
    assert np.abs(dense - at).min() > 0.5 * abs(at)
    # For short flagella both forms are positive but still differ.
    short = presets.get("ecoli-complete").nondimensional().flagellum  # shape only for signs
    short = short.replace(k_C=-1.0, K_C=-0.7, k_T=-0.5, k_F=-0.33, K_F=0.0, k_D=0.0, K_T=-0.1)
    a, b = (growth_rates_printed(short, 1.0, 1.0, determinant=d)["Delta_D"]
            for d in ("printed", "corrected"))
    assert a > 0 and b > 0 and abs(a / b - 1) > 1e-3
    ev = {e.key: e for e in ERRATA}["eq81d2a-determinant"].evidence()
    assert ev["block-at"] == pytest.approx(
        ev["jacobian-at"], rel=1e-12)


@settings(max_examples=20, deadline=None)
@given(f=helices, kappa=kappas)
def test_critical_rates_are_the_zero_crossings_of_the_full_jacobian(f, kappa):
    """eq:81e1, eq:81e2 against det J(omega0) = 0 of the first-principles Jacobian, which
    is affine in omega0; each crossing is double (y and z blocks)."""
    f = f.replace(k_D=0.0)
    roots = jacobian_critical_rates(lambda w: Cell.polygon(2, f, kappa, omega0=w))
    r = critical_rates(2, f, kappa)
    expected = np.sort([r["omega0T"], r["omega0T"], r["omega0R"], r["omega0R"]])
    np.testing.assert_allclose(roots, expected, rtol=1e-9)


def test_pushers_only():
    """Section 3: the instabilities need pushing flagella, omega0 K_T < 0; with the
    paper's K_T < 0 that is omega0 > 0, and for the other handedness omega0 < 0."""
    for w in np.linspace(-5.0, -0.01, 6) * NU:  # pullers
        assert np.linalg.eigvals(jacobian(Cell.polygon(2, F, KAPPA, omega0=w))).real.max() < 0
    r = critical_rates(2, F, KAPPA)
    assert 0 < r["omega0T"] < r["omega0R"]
    flipped = F.replace(K_T=-F.K_T)
    rf = critical_rates(2, flipped, KAPPA)
    assert rf["omega0T"] == pytest.approx(-r["omega0T"]) and rf["omega0R"] < 0
    # Just above omega0T exactly two eigenvalues (the A_T pair) are unstable.
    ev = np.linalg.eigvals(jacobian(Cell.polygon(2, F, KAPPA, omega0=1.01 * r["omega0T"])))
    assert np.sum(ev.real > 0) == 2


@pytest.mark.parametrize("K_F", ["rft", 0.0])
def test_modes_with_and_without_KF(K_F):
    """Section 3: A_R modes are pure rotations (about z for theta+, about y for phi-);
    A_T modes translate (along y for theta-, z for phi+) and, only when K_F != 0, also
    rotate -- about the translation direction."""
    f = F if K_F == "rft" else F.replace(K_F=0.0)
    ms = block_modes(Cell.polygon(2, f, KAPPA, omega0=100 * NU))
    for m in ms:
        assert m.residual < 1e-12
        u, o = np.linalg.norm(m.U), np.linalg.norm(m.Omega)
        k = "yz".index(m.axis) + 1
        if m.name == "A_R":
            assert u < 1e-9 * o and abs(m.Omega[k]) == pytest.approx(o)
        else:
            assert abs(m.U[k]) == pytest.approx(u)
            if K_F == 0.0:
                assert o < 1e-9 * u
            else:
                assert o > 1e-3 * u
                assert np.linalg.norm(np.cross(m.U, m.Omega)) < 1e-9 * u * o


def test_rotation_outgrows_translation_at_the_motor_rate():
    """Translation goes unstable first (nu0T < nu0R), but above a rate of order 1 Hz the
    rotation mode grows faster: at the ~100 Hz of the Discussion A_R exceeds A_T several
    times (the N = 2 face of the erratum fastest-mode-at-motor-rate)."""
    r = critical_rates(2, F, KAPPA)
    g0, g1 = growth_rates(2, F, KAPPA, 0.0), growth_rates(2, F, KAPPA, 1.0)
    cross = (g0["A_T"] - g0["A_R"]) / ((g1["A_R"] - g0["A_R"]) - (g1["A_T"] - g0["A_T"]))
    assert r["omega0T"] < r["omega0R"] < cross < 10 * NU
    ev = np.sort(np.linalg.eigvals(jacobian(Cell.polygon(2, F, KAPPA, omega0=100 * NU))).real)
    g = growth_rates(2, F, KAPPA, 100 * NU)
    np.testing.assert_allclose(ev, np.sort([g["A_T"], g["A_T"], g["A_R"], g["A_R"]]), rtol=1e-10)
    assert g["A_R"] > 3 * g["A_T"] > 0


def test_ctf1_erratum_is_established():
    ev = {e.key: e for e in ERRATA}["eq75-CTF1-last-entry"].evidence()
    assert ev["read-difference"] == 0
    literal = ev["literal-difference"]
    assert literal == pytest.approx(2 * ev["last-entry"])
    assert ev["literal-shift"] > 0.01


# ---- Fig. 4 ------------------------------------------------------------------------


def test_unity_contour_over_radius_and_length():
    """Fig. 4(b): r = 1 on d*(L) = 2L exp(1/2 - 1/c*(L)); rotation first below it."""
    L = np.linspace(0.6, 6.0, 60)
    d = unity_contour_radius(L)
    np.testing.assert_allclose(ratio_r(slender_rod_prefactor(L, d), L), 1.0, rtol=1e-12)
    assert np.all(ratio_r(slender_rod_prefactor(L, 0.9 * d), L) > 1)
    assert np.all(ratio_r(slender_rod_prefactor(L, 1.1 * d), L) < 1)
    assert np.all(unity_contour_radius(np.array([0.1, 0.5])) == 0)


def test_radius_window_and_the_ecoli_cell():
    """At the E. coli radius d = 0.02 rotation is first only for L of order 1 (the paper:
    'if L ~ 1'), and at the E. coli length L = 10 translation is first."""
    lo, hi = radius_window(0.02)
    np.testing.assert_allclose(ratio_r(slender_rod_prefactor(np.array([lo, hi]), 0.02),
                                       np.array([lo, hi])), 1.0, rtol=1e-10)
    assert 0.5 < lo < 1.0 < hi < 3.0
    assert ratio_r(slender_rod_prefactor(10.0, 0.02), 10.0) < 1
    # "a robust range of flagellar radius": at L = 1 rotation is first up to d ~ 0.2.
    assert unity_contour_radius(1.0) == pytest.approx(2 * math.exp(0.5 - 8 / 3))
    assert radius_window(0.5) is None


def test_paper_values_of_section_3a():
    """c ~ 0.13 for d ~ 0.02, L ~ 10; c' ~ 0.13 for gamma ~ 0.7, Psi ~ 30 deg (eq:82b);
    the critical c ~ 0.4 (the contour's peak)."""
    c = float(slender_rod_prefactor(10.0, 0.02))
    assert round(c, 2) == pytest.approx(0.13, abs=0.011)  # 0.135: the paper's "c ~ 0.13"
    Cn_prime = effective_normal_coefficient(-4 * math.pi * c, 0.7, math.radians(30.0))
    c_prime = -Cn_prime / (4 * math.pi)
    assert c_prime == pytest.approx(c * (1 - 0.3 / 8), rel=1e-14)
    assert round(c_prime, 2) == 0.13
    assert round(UNITY_CONTOUR_PEAK["c"], 1) == 0.4


@pytest.mark.parametrize("c", [0.05, 0.13, 0.4, 1.0])
def test_ratio_limits_hold_for_every_c(c):
    """Section 3A's limits do not depend on c: r -> C_D/C_R = 3/4 and r L -> 2."""
    assert ratio_r(c, 1e-5) == pytest.approx(0.75, rel=1e-3)
    assert ratio_r(c, 1e5) * 1e5 == pytest.approx(2.0, rel=1e-3)


def test_the_plus_minus_transform_has_one_home():
    """theta+- = theta1 +- theta2, phi+- = phi1 +- phi2, in both stated orderings."""
    from nflag.paper.two_flagella import PM_NAMES, PM_TRANSFORM
    from nflag.paper.variables import pm_names, pm_transform

    q = np.array([0.3, -0.1, 0.7, 0.2])  # (theta1, theta2, phi1, phi2)
    values = {"theta+": 0.2, "theta-": 0.4, "phi+": 0.9, "phi-": 0.5}
    for ordering in ("eq81d", "pairs"):
        names = pm_names(ordering)
        np.testing.assert_allclose(pm_transform(ordering) @ q, [values[n] for n in names])
    assert PM_NAMES == pm_names("eq81d") == ("theta+", "phi+", "phi-", "theta-")
    np.testing.assert_array_equal(PM_TRANSFORM, pm_transform("eq81d"))
    with pytest.raises(ParameterError):
        pm_transform("other")


def test_the_plus_minus_inverse_is_exact_and_changes_variables():
    """P^-1 = P^T/2 with no inversion (P P^-1 is the identity bit for bit), and PJP^-1
    maps the dynamics dq/dt = Jq to dq'/dt = J'q'."""
    from nflag.paper.variables import pm_inverse, pm_similar, pm_transform

    rng = np.random.default_rng(7)
    J = rng.standard_normal((4, 4))
    q = rng.standard_normal(4)
    for ordering in ("eq81d", "pairs"):
        P, Pinv = pm_transform(ordering), pm_inverse(ordering)
        assert np.array_equal(P @ Pinv, np.eye(4)) and np.array_equal(Pinv @ P, np.eye(4))
        np.testing.assert_allclose(pm_similar(J, ordering) @ (P @ q), P @ (J @ q),
                                   rtol=0, atol=1e-14 * np.abs(J).max() * np.abs(q).max())
    with pytest.raises(ParameterError, match="ordering"):
        pm_inverse("other")
