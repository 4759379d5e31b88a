"""The first onset of instability (nflag.polygon.onset) against the dense first-principles spectrum.

The onset is found from the exact roots of each 2x2 block's trace and determinant; the
check here is independent: the eigenvalues of the full 2N x 2N Jacobian of the
first-principles balance (nflag.model.linear), just below and just above the onset, and on a
scan below it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import assume, event, example, given, settings
from hypothesis import strategies as st

from nflag.constants import FlagellumConstants
from nflag.model.cell import Cell
from nflag.model.linear import linear_system
from nflag.polygon.closed_form import onset_rates
from nflag.polygon.onset import first_onset
from nflag.polygon.symmetry import reduced_matrices
from nflag.validation import ParameterError

#: Relative step either side of the onset at which the sign of the growth rate is read:
#: small, because another root of the block's trace or determinant can follow closely
#: (an oscillatory onset whose pair splits on the real axis 0.5 % later is one example).
STEP = 1e-4


def dense_spectrum(N, f, kappa, omega0):
    return np.linalg.eigvals(linear_system(Cell.polygon(N, f, kappa, omega0=omega0)).jacobian())


def leading(values):
    return values[np.argmax(values.real)]


@st.composite
def admissible(draw):
    """Constants FlagellumConstants admits with K_F < 0, every sign combination: negative
    k_C, K_C, k_F, K_F over four decades; k_T and k_D of either sign (k_D also 0) inside
    k_T^2 + k_D^2 < k_C k_F; K_T of either sign inside K_T^2 < K_C K_F (negative
    definiteness, eq:90a1).  Couplings at least 1 % of their bound: weaker ones put the
    onset at omega0 ~ 1/k_T, beyond what a dense spectrum resolves in double precision
    (test_onset_scales_exactly_with_kappa covers extreme rates)."""
    mag = st.floats(-1.0, 3.0)
    k_C, K_C, k_F, K_F = (-(10.0 ** draw(mag)) for _ in range(4))
    sign = st.sampled_from([-1.0, 1.0])
    s_T = draw(st.floats(0.01, 0.9))
    s_D = draw(st.sampled_from([0.0, 1.0])) * draw(st.floats(0.0, 0.99 * math.sqrt(0.98 - s_T**2)))
    bound = math.sqrt(k_C * k_F)
    K_T = draw(sign) * draw(st.floats(0.01, 0.98)) * math.sqrt(K_C * K_F)
    return FlagellumConstants(k_C=k_C, K_C=K_C, k_T=draw(sign) * s_T * bound, K_T=K_T,
                              k_D=draw(sign) * s_D * bound, k_F=k_F, K_F=K_F)


# An oscillatory onset found by a random search (normal block, complex pair), a real one
# (the E. coli-like constants of the README) and one that never goes unstable for
# omega0 > 0 (K_T > 0: the flagella pull at omega0 > 0).
OSCILLATORY = FlagellumConstants(k_C=-166.0425263495577, K_C=-715.6216836045744,
                                 k_T=-2.9116884116991497, K_T=-388.3683697317312,
                                 k_D=-1.8350604995250623, k_F=-0.40003622623758595,
                                 K_F=-233.50445626352473)
README = FlagellumConstants(k_C=-27.5, K_C=-19.5, k_T=-119.7, K_T=-1.08, k_D=0.54,
                            k_F=-694.9, K_F=-1.04)


def check_against_dense(N, f, kappa):
    onset = first_onset(N, f, kappa)
    J0 = reduced_matrices(N, f, kappa, 0.0)["z"]
    J1 = reduced_matrices(N, f, kappa, 1.0)["z"] - J0
    if onset.omega0 is None:
        # Stable for every omega0 > 0: scan six decades around the block's own rate scale.
        scale = float(np.linalg.norm(J0) / np.linalg.norm(J1))
        for w in scale * np.geomspace(1e-3, 1e3, 13):
            values = dense_spectrum(N, f, kappa, w)
            assert values.real.max() < 0, (w, leading(values))
        return onset
    w = onset.omega0
    below = dense_spectrum(N, f, kappa, (1 - STEP) * w)
    above = dense_spectrum(N, f, kappa, (1 + STEP) * w)
    radius = float(np.abs(above).max())
    assert below.real.max() < 0, leading(below)
    assert above.real.max() > 0, leading(above)
    for s in (0.1, 0.3, 0.6, 0.9):
        assert dense_spectrum(N, f, kappa, s * w).real.max() < 0, s
    grow = above[above.real > 0]
    if onset.kind == "real":
        assert onset.frequency == 0.0
        assert np.all(np.abs(grow.imag) <= 1e-9 * radius), grow
    else:
        assert onset.kind == "oscillatory" and onset.frequency > 0
        # A conjugate pair grows, with the imaginary part the onset predicts (up to its
        # change over the step, and round-off relative to the spectral radius).
        # (N = 2: the in-plane and normal blocks coincide, two equal pairs.)
        assert len(grow) == (4 if N == 2 else 2), grow
        np.testing.assert_allclose(np.sort(grow.imag)[::-1][: len(grow) // 2],
                                   -np.sort(grow.imag)[: len(grow) // 2], atol=1e-9 * radius)
        assert np.all(np.abs(np.abs(grow.imag) - onset.frequency)
                      <= 1e-2 * onset.frequency + 1e-9 * radius), grow
    return onset


@pytest.mark.parametrize(("N", "f", "kind"), [(5, OSCILLATORY, "oscillatory"),
                                                (4, README, "real"),
                                                (3, README.replace(K_T=1.08), None)])
def test_known_onsets(N, f, kind):
    onset = check_against_dense(N, f, 2.0)
    assert onset.kind == kind
    if kind == "oscillatory":
        assert onset.block == "normal" and onset.branch == "omega0R/omega0T3"
    if kind == "real":
        assert onset.branch == "omega0T3" and onset.eigenvalue_branch == "A_T3"


@settings(max_examples=150)
@given(f=admissible(), N=st.integers(2, 6), kappa=st.floats(0.1, 10.0))
@example(f=OSCILLATORY, N=5, kappa=1.0)
def test_onset_matches_dense_spectrum(f, N, kappa):
    onset = check_against_dense(N, f, kappa)
    event(f"onset: {onset.kind}")  # pytest --hypothesis-show-statistics shows the mix


@settings(max_examples=60)
@given(f=admissible(), N=st.integers(2, 8))
def test_onset_agrees_with_the_block_onsets_of_closed_form(f, N):
    """Two derivations: closed_form.onset_rates takes the first determinant root and the
    trace root of each block separately; they must give the same first onset when the
    flagella push at omega0 > 0 (K_T < 0)."""
    assume(f.K_T < 0)
    onset = first_onset(N, f, 1.0)
    r = onset_rates(N, f, 1.0)
    other = min(float(r["in_plane"]), float(r["normal"]))
    if onset.omega0 is None:
        assert math.isinf(other)
    else:
        np.testing.assert_allclose(onset.omega0, other, rtol=1e-6)


def test_onset_scales_exactly_with_kappa():
    """J(kappa, omega0) = kappa J(1, omega0/kappa): the onset is linear in kappa, also
    where building the blocks at that kappa would underflow or overflow."""
    base = first_onset(4, README, 1.0)
    for kappa in (1e-200, 1e-30, 7.5, 1e30, 1e300):
        np.testing.assert_allclose(first_onset(4, README, kappa).omega0, kappa * base.omega0,
                                   rtol=1e-14)


def test_onset_refuses_an_undriven_instability():
    """K_F = 0 admits any K_T (the spin is prescribed), but the first-principles couplings
    of a large K_T make the cell unstable without any drive: no onset for omega0 > 0."""
    f = FlagellumConstants(k_C=-16.8, K_C=-4.93, k_T=9.8, K_T=-45.9, k_D=16.96,
                           k_F=-467.7, K_F=0.0)
    assert dense_spectrum(4, f, 1.0, 1e-9).real.max() > 0
    with pytest.raises(ParameterError, match=r"already unstable at omega0 = 0.*K_T"):
        first_onset(4, f, 1.0)


@pytest.mark.parametrize(("kwargs", "name"), [
    ({"N": 1}, "N"), ({"N": 2.5}, "N"), ({"kappa": 0.0}, "kappa"),
    ({"kappa": math.nan}, "kappa"), ({"kappa": 1e308 * 10}, "kappa"),
])
def test_onset_bad_input_names_the_parameter(kwargs, name):
    args = {"N": 4, "kappa": 1.0, **kwargs}
    with pytest.raises(ParameterError, match=name):
        first_onset(args["N"], README, args["kappa"])


def test_a_double_root_of_the_determinant_is_no_onset():
    """J(s) = [[0, s-1], [-(s-1), -1]]: tr = -1 and det = (s-1)^2 >= 0, touching zero at
    s = 1 without any eigenvalue entering Re > 0: stable for every drive."""
    from nflag.polygon.affine import affine_onset

    J1 = np.array([[0.0, 1.0], [-1.0, 0.0]])
    for J0, direction in ((np.array([[0.0, -1.0], [1.0, -1.0]]), 1.0),
                          (np.array([[0.0, -3.0], [3.0, -1.0]]), 1.0),
                          (np.array([[0.0, -1.0], [1.0, -1.0]]), -1.0)):
        found = affine_onset(J0, J1, direction)
        assert np.isinf(found.drive) and np.sign(found.drive) == direction
    # A simple root is still found: det = (s - 1)(s - 2) < 0 between 1 and 2.
    found = affine_onset(np.array([[-1.0, 0.0], [0.0, -2.0]]), np.array([[1.0, 0.0], [0.0, 1.0]]))
    assert float(found.drive) == 1.0 and not found.oscillatory


def test_affine_onset_refuses_what_it_cannot_search():
    from nflag.polygon.affine import affine_onset

    J = np.eye(2)
    with pytest.raises(ParameterError, match="finite"):
        affine_onset(np.full((2, 2), np.nan), J)
    with pytest.raises(ParameterError, match="direction"):
        affine_onset(-J, J, 0.0)


@pytest.mark.parametrize("kappa", [1e-160, 1e-30, 1e30, 1e160])
def test_vectorised_onsets_scale_exactly_with_kappa(kappa):
    """onset_rates and onset_torques build the blocks at kappa = 1 and scale: exact at
    stiffnesses where the determinant at that kappa under- or overflows."""
    from nflag.polygon.closed_form import onset_rates
    from nflag.polygon.torque import onset_torques

    for N in (2, 4):
        base, far = onset_rates(N, README, 1.0), onset_rates(N, README, kappa)
        for key in ("in_plane", "normal"):
            np.testing.assert_allclose(far[key], kappa * base[key], rtol=1e-13, atol=0.0)
            assert far[key + "_oscillatory"] == base[key + "_oscillatory"]
        tb, tf = onset_torques(N, README, 1.0), onset_torques(N, README, kappa)
        np.testing.assert_allclose(tf["onset"], kappa * tb["onset"], rtol=1e-13, atol=0.0)


def test_vectorised_onsets_refuse_no_propulsion():
    from nflag.polygon.closed_form import onset_rates

    f = {**README.as_dict(), "K_T": np.array([-1.08, 0.0, 1.08])}
    with pytest.raises(ParameterError, match="K_T"):
        onset_rates(4, f, 1.0)
