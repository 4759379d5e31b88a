"""Resistive-force theory: rod limits, shape-independent identities, phase averaging."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nflag.model.frames import rotation
from nflag.model.rft import (
    DragCoefficients,
    effective_normal_coefficient,
    flagellum_constants,
    flagellum_tensors,
    helix,
    normal_drag,
    rod,
    rod_constants,
    rotation_average,
    slender_prefactor,
)
from nflag.validation import ParameterError

DRAG = DragCoefficients.from_prefactor(0.13, 0.7)


@pytest.mark.parametrize("L", [0.1, 1.0, 10.0, 37.5])
def test_rod_quadrature_matches_closed_forms(L):
    """Section 3A: k_C = C_n L, K_C = C_t L, k_T = C_n L^2/2, k_F = C_n L^3/3, k_D = 0."""
    q = flagellum_constants(rod(L), DRAG, per_panel=8)
    Cn, Ct = DRAG.C_n, DRAG.C_t
    expected = dict(k_C=Cn * L, K_C=Ct * L, k_T=Cn * L**2 / 2, K_T=0.0, k_D=0.0,
                    k_F=Cn * L**3 / 3, K_F=0.0)
    for name, value in expected.items():
        assert getattr(q, name) == pytest.approx(value, rel=1e-13, abs=1e-13 * abs(Cn) * L**3)
    assert q.as_dict() == pytest.approx(rod_constants(L, DRAG).as_dict(), rel=1e-13, abs=1e-12)


helix_args = dict(
    L=st.floats(0.5, 25.0), pitch=st.floats(0.3, 5.0), radius=st.floats(0.01, 0.6),
    hand=st.sampled_from([-1, 1]),
)


@settings(max_examples=30, deadline=None)
@given(**helix_args)
def test_shape_independent_identities(L, pitch, radius, hand):
    """Identities that hold for every centreline within RFT.

    * tr K_C = (2 C_n + C_t) L, since tr C = C_t + 2 C_n pointwise;
    * tr K_TF = 0, i.e. 2 k_D + K_T = 0, since C is symmetric and A~ antisymmetric;
    * K_C, K_FF symmetric; the 6x6 resistance negative definite.
    """
    line = helix(L, pitch, radius, hand)
    raw = flagellum_tensors(line, DRAG)
    assert line.length() == pytest.approx(L, rel=1e-12)
    assert np.trace(raw.K_C) == pytest.approx((2 * DRAG.C_n + DRAG.C_t) * L, rel=1e-12)
    assert abs(np.trace(raw.K_TF)) <= 1e-12 * np.abs(raw.K_TF).max()
    np.testing.assert_allclose(raw.K_FF, raw.K_FF.T, atol=1e-12 * np.abs(raw.K_FF).max())
    f = flagellum_constants(line, DRAG)
    assert 2 * f.k_D + f.K_T == pytest.approx(0.0, abs=1e-12 * abs(f.k_T))
    assert np.linalg.eigvalsh(f.resistance).max() < 0


def test_rotation_average_equals_phase_average():
    """The closed-form average equals the mean over rotated copies of the helix (Section 2B)."""
    raw = flagellum_tensors(helix(7.0, 2.0, 0.3, -1), DRAG).K_TF
    ez = np.array([0.0, 0.0, 1.0])
    alphas = np.linspace(0, 2 * np.pi, 7, endpoint=False)  # exact for second harmonics
    R = rotation(np.broadcast_to(ez, (7, 3)), alphas)
    mean = np.mean(R @ raw @ np.swapaxes(R, 1, 2), axis=0)
    np.testing.assert_allclose(rotation_average(raw), mean, atol=1e-12 * np.abs(raw).max())


def test_handedness_mirrors_propulsion_only():
    """Mirror images: K_T and k_D change sign, the dissipative constants do not."""
    left = flagellum_constants(helix(10, 2.22, 0.2, -1), DRAG)
    right = flagellum_constants(helix(10, 2.22, 0.2, +1), DRAG)
    for name in ("k_C", "K_C", "k_T", "k_F", "K_F"):
        assert getattr(left, name) == pytest.approx(getattr(right, name), rel=1e-12)
    assert left.K_T == pytest.approx(-right.K_T, rel=1e-12)
    assert left.k_D == pytest.approx(-right.k_D, rel=1e-12)
    # Left-handed E. coli filament turned counter-clockwise (omega > 0) pushes: K_T < 0.
    assert left.K_T < 0


def test_quadrature_converges():
    coarse = flagellum_constants(helix(10, 2.22, 0.2, -1), DRAG, per_panel=8).as_dict()
    fine = flagellum_constants(helix(10, 2.22, 0.2, -1), DRAG, per_panel=48).as_dict()
    for name in coarse:
        assert coarse[name] == pytest.approx(fine[name], rel=1e-10, abs=1e-12)


def test_taper_starts_at_base():
    """With a taper the centreline starts on the axis, xi(0) = 0 as in eq:m03."""
    line = helix(10, 2.22, 0.2, -1, taper=0.5)
    xi0 = line.position(np.array([0.0]))[0]
    np.testing.assert_allclose(xi0, 0.0, atol=1e-15)
    assert line.length() == pytest.approx(10.0, rel=1e-10)


@pytest.mark.parametrize("gamma,psi", [(0.7, math.radians(30)), (0.5, 0.9), (0.9, 0.2)])
def test_effective_normal_coefficient_is_the_beta_average(gamma, psi):
    """eq:82b is the average over beta of eq:82a."""
    Cn = -4 * math.pi * 0.13
    beta = np.linspace(0, 2 * np.pi, 64, endpoint=False)
    local = Cn * (1 - (1 - gamma) * math.sin(psi) ** 2 * np.sin(beta) ** 2)
    assert effective_normal_coefficient(Cn, gamma, psi) == pytest.approx(local.mean(), rel=1e-14)


def test_effective_coefficient_matches_helix_drag():
    """k_C of an RFT helix is C'_n L, with C'_n of eq:82b (exact up to end effects)."""
    pitch, radius = 2.22, 0.2
    psi = math.atan(2 * math.pi * radius / pitch)
    turns = 5
    L = turns * math.hypot(pitch, 2 * math.pi * radius)
    f = flagellum_constants(helix(L, pitch, radius, -1), DRAG)
    Cn_eff = effective_normal_coefficient(DRAG.C_n, DRAG.gamma, psi)
    assert f.k_C == pytest.approx(Cn_eff * L, rel=1e-12)


def test_drag_models():
    gh = DragCoefficients.gray_hancock(2.22, 0.01)
    assert gh.C_n == pytest.approx(-4 * math.pi / (math.log(2 * 2.22 / 0.01) + 0.5))
    assert 0.5 < gh.gamma < 1
    li = DragCoefficients.lighthill(2.22, 0.01, math.radians(30))
    wavelength = 2.22 / math.cos(math.radians(30))
    assert li.C_t == pytest.approx(-2 * math.pi / math.log(2 * 0.09 * wavelength / 0.01))
    rod_c = DragCoefficients.slender_rod(10.0, 0.02)
    # Section 3A: c = (log(2L/d) + 0.5)^-1
    assert rod_c.c == pytest.approx(1 / (math.log(1000) + 0.5))


def test_one_log_law_for_rods_helices_and_fig4():
    """Section 3A's c = [ln(2l/a) + 1/2]^-1 is written once: the slender rod's and Gray &
    Hancock's C_n are -4 pi c of it, and Fig. 4's rods take the same c."""
    from nflag.polygon.rods import slender_rod_prefactor

    lengths, radii = np.array([10.0, 2.22, 50.0]), np.array([0.02, 0.01, 0.05])
    c = slender_prefactor(lengths, radii)
    np.testing.assert_allclose(c, 1 / (np.log(2 * lengths / radii) + 0.5), rtol=1e-15)
    for i, (ell, a) in enumerate(zip(lengths, radii, strict=True)):
        assert DragCoefficients.slender_rod(ell, a).C_n == normal_drag(c[i])
        assert DragCoefficients.gray_hancock(ell, a).C_n == normal_drag(c[i])
    np.testing.assert_array_equal(slender_rod_prefactor(lengths, radii), c)
    with pytest.raises(ParameterError, match="not slender"):
        slender_prefactor(1.0, 5.0)
    with pytest.raises(ParameterError, match="d must be > 0"):
        slender_rod_prefactor(1.0, -5.0)


@pytest.mark.parametrize(
    "call",
    [
        lambda: DragCoefficients(C_n=0.1, C_t=-1.0),
        lambda: DragCoefficients(C_n=-1.0, C_t=float("nan")),
        lambda: helix(-1.0, 2.0, 0.2),
        lambda: helix(10.0, 2.0, 0.2, handedness=2),
        lambda: rod(0.0),
        lambda: DragCoefficients.slender_rod(1.0, 5.0),
        lambda: DragCoefficients.from_prefactor(-0.1),
    ],
)
def test_bad_input_is_rejected(call):
    with pytest.raises(ParameterError):
        call()


def test_helix_angle_is_the_tangent_s_angle_to_the_axis():
    """Psi from its formula against the sampled centreline's own tangent, and a bad input."""
    from nflag.model.rft import helix, helix_angle
    from nflag.validation import ParameterError

    pitch, radius = 2.22, 0.2
    # The angle of the centreline's own unit tangents to the helix axis (z).
    _, tangents, _ = helix(10.0, pitch, radius, -1).nodes(8)
    angles = np.arccos(np.clip(tangents[:, 2], -1.0, 1.0))
    assert np.allclose(angles, helix_angle(pitch, radius), rtol=1e-9)
    assert helix_angle(2.22, 0.2) == pytest.approx(math.radians(29.5), abs=math.radians(0.1))
    with pytest.raises(ParameterError, match="pitch"):
        helix_angle(0.0, 0.2)
