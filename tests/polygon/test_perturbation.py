"""Section 5: chirality as a perturbation (nflag.polygon.perturbation) against the full problem."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from nflag.model.cell import Cell
from nflag.model.linear import linear_system, printed_matrix
from nflag.model.modes import cell_modes
from nflag.model.rft import DragCoefficients, flagellum_constants, helix
from nflag.physical import presets
from nflag.polygon.closed_form import critical_rates
from nflag.polygon.perturbation import (
    chiral_blocks,
    chiral_spectrum,
    chirality_derivative,
    first_order,
    normal_block_first_order,
    track,
)
from nflag.polygon.symmetry import block_systems
from nflag.polygon_cell import PolygonCell

ND = presets.get("ecoli-rft").nondimensional()
F, KAPPA, BODY = ND.flagellum, ND.kappa, ND.body


def omega_half(N, f=F):
    rates = critical_rates(N, f.replace(k_D=0.0), KAPPA, BODY, model="exact")
    return 0.5 * min(float(np.real(v)) for v in rates.values())


def matched(a, b):
    cost = np.abs(np.asarray(a)[:, None] - np.asarray(b)[None, :])
    r, c = linear_sum_assignment(cost)
    return float(cost[r, c].max())


@pytest.mark.parametrize("N", [2, 3, 6])
def test_derivative_matrices_are_those_of_the_blocks(N):
    """A_j is affine in k_D with the slope of chirality_derivative (exactly)."""
    base = F.replace(k_D=0.0).as_dict()
    for kD in (0.3, -2.0):
        shifted = dict(base, k_D=kD)
        b0, b1 = block_systems(N, base, KAPPA, 1.0), block_systems(N, shifted, KAPPA, 1.0)
        D = chirality_derivative(N)
        for axis in "xyz":
            np.testing.assert_allclose(b1[axis][0] - b0[axis][0], kD * D[axis], atol=1e-12)
            np.testing.assert_array_equal(b1[axis][1], b0[axis][1])


@pytest.mark.parametrize("N", [3, 6])
def test_chiral_matrix_is_eq_ch02_and_spectrum_obeys_theorem_5_1(N):
    """Eq:ch02 equals the first-principles matrix at k_D = delta k_F, and the dense
    spectrum is six block eigenvalues plus 2N - 6 at kappa/k_F (Theorem 5.1)."""
    omega0 = omega_half(N)
    for delta in (1e-3, 2e-2):
        f = F.replace(k_D=delta * F.k_F)
        ls = linear_system(Cell.polygon(N, f, KAPPA, omega0=omega0, body=BODY))
        A = printed_matrix(N, f, BODY, chirality=True)
        assert np.abs(ls.A - A).max() < 1e-12 * np.abs(A).max()
        dense = np.linalg.eigvals(ls.jacobian())
        blocks = chiral_spectrum(N, F, KAPPA, omega0, delta, BODY)
        structured = np.concatenate([blocks[a] for a in "xyz"]
                                    + [np.full(2 * N - 6, KAPPA / F.k_F)])
        assert matched(dense, structured) < 1e-10 * np.abs(dense).max()
        hook = np.abs(dense - KAPPA / F.k_F) < 1e-10 * abs(KAPPA / F.k_F)
        assert hook.sum() == 2 * N - 6


@pytest.mark.parametrize("kt_couplings", [True, False])
def test_first_order_error_falls_as_delta_squared(kt_couplings):
    """The error of lambda(0) + delta lambda'(0) falls as delta^2 on every branch
    (the expansion after eq:5.9), while the shift itself is first order."""
    N = 6
    omega0 = omega_half(N)
    fo = first_order(PolygonCell(N, F, KAPPA, omega0=omega0, body=BODY), kt_couplings=kt_couplings)
    deltas = -np.geomspace(1e-5, 1e-2, 16)
    exact = chiral_spectrum(N, F, KAPPA, omega0, deltas, BODY, kt_couplings=kt_couplings)
    for axis in "xz":
        pred = fo[axis].predicted(deltas)
        err = np.abs(track(exact[axis], pred) - pred)
        for i in range(2):
            slope = np.polyfit(np.log(-deltas), np.log(err[:, i]), 1)[0]
            assert slope == pytest.approx(2.0, abs=0.02), (axis, i)


def test_first_order_slopes_equal_finite_differences():
    N, h = 4, 1e-6
    omega0 = omega_half(N)
    fo = first_order(PolygonCell(N, F, KAPPA, omega0=omega0, body=BODY))
    plus = chiral_spectrum(N, F, KAPPA, omega0, h, BODY)
    minus = chiral_spectrum(N, F, KAPPA, omega0, -h, BODY)
    for axis in "xyz":
        lam = fo[axis].eigenvalues
        fd = (track(plus[axis], lam) - track(minus[axis], lam)) / (2 * h)
        np.testing.assert_allclose(fd.real, fo[axis].slopes, rtol=1e-6, atol=1e-12)
    # The analytic second derivative against a second difference (larger step: round-off).
    h2 = 1e-4
    plus = chiral_spectrum(N, F, KAPPA, omega0, h2, BODY)
    minus = chiral_spectrum(N, F, KAPPA, omega0, -h2, BODY)
    for axis in "xyz":
        lam = fo[axis].eigenvalues
        fd2 = (track(plus[axis], lam) + track(minus[axis], lam) - 2 * lam) / h2**2
        np.testing.assert_allclose(fd2.real, fo[axis].curvatures, rtol=1e-4)


@pytest.mark.parametrize("N", [2, 4, 7])
def test_normal_block_closed_form_equals_general_formula(N):
    omega0 = omega_half(N)
    fo = first_order(PolygonCell(N, F, KAPPA, omega0=omega0, body=BODY))["z"]
    cf = normal_block_first_order(N, F, KAPPA, omega0, BODY)
    assert fo.names == ("A_R", "A_T3")
    np.testing.assert_allclose(fo.eigenvalues, [cf["A_R"], cf["A_T3"]], rtol=1e-12)
    np.testing.assert_allclose(fo.slopes, [cf["dA_R"], cf["dA_T3"]], rtol=1e-9)
    # Translation per rotation of the former pure rotation: |delta * slope| at first order.
    assert fo.translation_per_rotation(1e-3)[0] == pytest.approx(
        abs(1e-3 * cf["translation_slope"]), rel=1e-5)
    assert fo.translation_per_rotation(0.0)[0] == 0.0


def test_normal_block_shift_is_second_order_without_axial_drag():
    """With K_F = 0 the normal-block perturbation is purely off-diagonal: no first-order
    shift of A_R, A_T3 (they move as delta^2), but the rotation mode translates at O(delta)."""
    f = F.replace(K_F=0.0)
    N = 6
    omega0 = omega_half(N, f)
    cf = normal_block_first_order(N, f, KAPPA, omega0, BODY)
    assert cf["dA_R"] == 0.0 and cf["dA_T3"] == 0.0
    deltas = -np.geomspace(1e-4, 1e-2, 8)
    ex = track(chiral_spectrum(N, f, KAPPA, omega0, deltas, BODY)["z"],
               np.array([cf["A_R"], cf["A_T3"]]))
    shift = np.abs(ex[:, 0] - cf["A_R"])
    assert np.polyfit(np.log(-deltas), np.log(shift), 1)[0] == pytest.approx(2.0, abs=0.02)
    assert abs(cf["translation_slope"]) > 0.1


def test_translation_per_rotation_against_dense_modes():
    """The first-order translation of the former pure-rotation modes agrees with the
    modes of the full Jacobian; in the plane it is already nonzero at delta = 0 because
    of the K_T couplings of Eq:ch02 (eq75-drops-KT-couplings)."""
    N = 6
    omega0 = omega_half(N)
    fo = first_order(PolygonCell(N, F, KAPPA, omega0=omega0, body=BODY))
    paper = first_order(PolygonCell(N, F, KAPPA, omega0=omega0, body=BODY), kt_couplings=False)
    for delta in (0.0, 1e-4, 1e-3):
        f = F.replace(k_D=delta * F.k_F)
        ms = cell_modes(Cell.polygon(N, f, KAPPA, omega0=omega0, body=BODY))
        for axis, i in (("z", 0), ("x", 1)):
            target = fo[axis].predicted(delta)[i]
            m = min(ms, key=lambda m: abs(m.eigenvalue - target))
            expect = fo[axis].translation_per_rotation(delta)[i]
            tol = 1e-9 if delta == 0 else 5e-3 * expect + 1e-12
            assert m.translation_per_rotation == pytest.approx(expect, abs=tol)
        z_rot = min(ms, key=lambda m: abs(m.eigenvalue - fo["z"].eigenvalues[0]))
        assert (z_rot.kind == "rotation") == (delta == 0.0)
    assert fo["x"].translation_per_rotation(0.0)[1] > 1e-2
    assert paper["x"].translation_per_rotation(0.0)[1] < 1e-12


def test_expansion_coupling_is_not_order_delta_with_kt_couplings():
    """eq:5.9's R3T entry is O(delta) only without the K_T coupling C_C1."""
    N = 6
    omega0 = omega_half(N)
    for kt, zero in ((True, False), (False, True)):
        A, G = chiral_blocks(N, F, KAPPA, omega0, 0.0, BODY, kt_couplings=kt)["x"]
        J = np.linalg.solve(A, G)[2:]
        assert (abs(J[0, 1]) < 1e-15 * np.abs(J).max()) == zero


def test_rft_ties_kD_to_KT_for_any_shape():
    """2 k_D + K_T = 0 for helices of any geometry, handedness and drag law."""
    shapes = ((10.0, 2.22, 0.2, -1, None), (0.7, 1.0, 0.3, 1, None), (5.0, 3.0, 0.1, -1, 0.5))
    for length, pitch, radius, hand, taper in shapes:
        for drag in (DragCoefficients.from_prefactor(0.2, 0.6),
                     DragCoefficients.gray_hancock(pitch, 0.01)):
            f = flagellum_constants(helix(length, pitch, radius, hand, taper=taper), drag)
            assert abs(2 * f.k_D + f.K_T) < 1e-12 * abs(f.K_T)


def test_errata_evidence_establishes_the_findings():
    from nflag.paper.errata import registry

    ev = {e.key: e.evidence() for e in registry()
          if e.key in ("eq5_9-R3T-zeroth-order", "sec5-delta-estimate")}
    e59 = ev["eq5_9-R3T-zeroth-order"]
    assert e59["r3t-delta0-no-kt"] == 0.0
    at0 = e59["r3t-delta0"]
    change = e59["r3t-rft-delta"] - at0
    assert abs(at0) > 3 * abs(change)  # the K_T part dominates the chirality at the RFT delta
    d = ev["sec5-delta-estimate"]
    assert d["paper-over-rft"] > 10


def test_a_block_with_a_double_eigenvalue_is_refused_before_any_division(monkeypatch):
    """First-order theory divides by the eigenvalue gap; a block with a double eigenvalue
    (here J0 = c I, every vector an eigenvector) is refused by name, with no warning of a
    division by zero first and no LinAlgError from the singular eigenvector matrix."""
    import warnings

    from nflag.polygon import perturbation
    from nflag.validation import ParameterError

    c = -0.3
    A0 = np.eye(4)
    G = np.array([[0.0, 0.0], [0.0, 0.0], [c, 0.0], [0.0, c]])
    monkeypatch.setattr(perturbation, "chiral_blocks",
                        lambda *a, **k: {axis: (A0, G) for axis in ("x", "y", "z")})
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(ParameterError, match="double eigenvalue"):
            first_order(PolygonCell(3, F.replace(k_D=0.0), KAPPA, omega0=omega_half(3), body=BODY))
