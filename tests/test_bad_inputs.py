"""Bad input is refused by name; extreme but valid input gives finite, correct answers.

How to add a case: append one ``case(...)`` row to ``CASES``::

    case("short-id", callable, dict(keyword=arguments), "parameter", "message fragment")

The test calls ``callable(**arguments)`` and requires a
:class:`nflag.validation.ParameterError` whose message contains both the parameter's
name and the fragment (typically the allowed range or the shape expected).
"""

from __future__ import annotations

import numpy as np
import pytest

from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model import linear
from nflag.model.balance import contributions, elastic_torque, solve
from nflag.model.cell import Cell
from nflag.model.frames import polygon_frames, rotation, skew
from nflag.paper import polygon_blocks
from nflag.paper import two_flagella as two
from nflag.polygon import (
    appendix_b,
    closed_form,
    helices,
    perturbation,
    rods,
    symmetry,
    torque,
)
from nflag.polygon_cell import PolygonCell
from nflag.validation import ParameterError

#: A valid flagellum with propulsion, chirality off and axial rotational drag.
F = FlagellumConstants(k_C=-10.0, K_C=-5.0, k_T=-2.0, K_T=-1.0, k_D=0.0, k_F=-3.0, K_F=-0.5)
#: Valid, but eq:153a divides by K_T k_T = 0.
F_KT0 = F.replace(k_T=0.0)
#: Valid (k_T^2 = 1 < k_C k_F = 2), but eq:153b divides by K_T (k_T + k_F) = 0.
F_KF = FlagellumConstants(k_C=-2.0, K_C=-1.0, k_T=1.0, K_T=-1.0, k_D=0.0, k_F=-1.0, K_F=0.0)
#: Valid, with |K_T| > 1 so that omega0 K_T overflows before omega0 does.
F_BIG = FlagellumConstants(k_C=-10.0, K_C=-5.0, k_T=-2.0, K_T=-3.0, k_D=0.0, k_F=-3.0, K_F=-2.0)
#: The same constants as a mapping (the form used for grids).
D = F.as_dict()


def mapping(**changes):
    """The constants of ``F`` as a mapping, with some entries changed."""
    return {**D, **changes}


def cell3(**changes):
    """The arguments of a valid three-flagella polygon cell, with some changed."""
    c = Cell.polygon(3, F, 1.0, omega0=1.0)
    args = dict(attachments=c.attachments, rest_frames=c.rest_frames, flagella=c.flagella,
                kappa=c.kappa, drive=c.drive)
    return {**args, **changes}


CELL = Cell.polygon(3, F, 1.0, omega0=1.0)
NAN_FRAMES = CELL.rest_frames.copy()
NAN_FRAMES[1, 2, 0] = np.nan
OFF_SPHERE = CELL.attachments.copy()
OFF_SPHERE[1] = [0.0, 2.0, 0.0]


def case(id, fn, kwargs, param, fragment):
    return pytest.param(fn, kwargs, param, fragment, id=id)


POLY = dict(N=4, flagellum=F, kappa=5.0, omega0=1.0)

CASES = [
    # --- the critical rates divide by K_T k_T and K_T (k_T + k_F) (eq:153a, eq:153b) ---
    case("crit-kT0", closed_form.critical_rates, dict(N=4, flagellum=F_KT0, kappa=5.0),
         "k_T", "must be nonzero"),
    case("crit-kT+kF=0", closed_form.critical_rates, dict(N=4, flagellum=F_KF, kappa=5.0),
         "k_T + k_F", "must be nonzero"),
    case("crit-exact-kT0", closed_form.critical_rates,
         dict(N=4, flagellum=F_KT0, kappa=5.0, model="exact"), "k_T", "nonzero"),
    case("crit-KT0", closed_form.critical_rates, dict(N=4, flagellum=F.replace(K_T=0.0),
                                                      kappa=1.0), "K_T", "nonzero"),
    case("crit-model", closed_form.critical_rates, dict(N=4, flagellum=F, kappa=1.0,
                                                        model="Paper"), "model", "'paper'"),
    case("crit-grid-kT0", closed_form.critical_rates,
         dict(N=4, flagellum=mapping(k_T=np.array([-2.0, 0.0])), kappa=1.0),
         "k_T", "at index 1"),
    # --- NaN, inf and complex numbers ---
    case("growth-omega0-nan", closed_form.growth_rates, {**POLY, "omega0": np.nan},
         "omega0", "must be finite"),
    case("growth-omega0-inf", closed_form.growth_rates, {**POLY, "omega0": -np.inf},
         "omega0", "must be finite"),
    case("growth-kappa-nan", closed_form.growth_rates, {**POLY, "kappa": np.nan},
         "kappa", "must be finite"),
    case("growth-omega0-complex", closed_form.growth_rates, {**POLY, "omega0": 1 + 1j},
         "omega0", "must be real"),
    case("growth-omega0-complex-array", closed_form.growth_rates,
         {**POLY, "omega0": np.array([1.0, 2 + 1j])}, "omega0", "must be real"),
    case("growth-omega0-nan-entry", closed_form.growth_rates,
         {**POLY, "omega0": np.array([1.0, 2.0, np.nan])}, "omega0[2]", "finite"),
    case("growth-omega0-string", closed_form.growth_rates, {**POLY, "omega0": "1"},
         "omega0", "real number"),
    case("growth-omega0-bool", closed_form.growth_rates, {**POLY, "omega0": True},
         "omega0", "boolean"),
    case("labelled-omega0-nan", symmetry.labelled_spectrum, {**POLY, "omega0": np.nan},
         "omega0", "finite"),
    case("labelled-omega0-complex", symmetry.labelled_spectrum, {**POLY, "omega0": 2j},
         "omega0", "must be real"),
    case("reduced-omega0-nan", symmetry.reduced_matrices, {**POLY, "omega0": np.nan},
         "omega0", "finite"),
    case("reduced-kappa-inf", symmetry.reduced_matrices, {**POLY, "kappa": np.inf},
         "kappa", "finite"),
    case("printed-rhs-kappa-nan", linear.printed_rhs,
         dict(N=4, flagellum=F, kappa=np.nan, omega0=1.0), "kappa", "finite"),
    case("printed-rhs-omega0-nan", linear.printed_rhs,
         dict(N=4, flagellum=F, kappa=1.0, omega0=np.nan), "omega0", "finite"),
    case("solve-nan-frames", solve, dict(cell=CELL, frames=NAN_FRAMES),
         "frames[1, 2, 0]", "finite"),
    case("normal-block-omega0-nan", perturbation.normal_block_first_order,
         {**POLY, "omega0": np.nan}, "omega0", "finite"),
    case("chiral-delta-nan", perturbation.chiral_blocks, {**POLY, "delta": np.nan},
         "delta", "finite"),
    case("torque-spectrum-M0-nan", torque.torque_spectrum,
         dict(N=4, flagellum=F, kappa=1.0, M0=np.nan), "M0", "finite"),
    case("torque-blocks-M0-complex", torque.torque_blocks,
         dict(N=4, flagellum=F, kappa=1.0, M0=1j), "M0", "real"),
    case("appendix-b-M0-nan", appendix_b.appendix_b_matrix, dict(flagellum=F, kappa=1.0, M0=np.nan),
         "M0", "finite"),
    case("printed-growth-omega0-nan", two.growth_rates_printed,
         dict(flagellum=F, kappa=1.0, omega0=np.nan), "omega0", "finite"),
    case("constants-complex", FlagellumConstants, {**D, "k_C": -1 + 0j}, "k_C", "real"),
    # --- kappa > 0 ---
    case("labelled-kappa-negative", symmetry.labelled_spectrum, {**POLY, "kappa": -1.0},
         "kappa", "must be > 0"),
    case("structured-kappa-zero", symmetry.structured_spectrum, {**POLY, "kappa": 0.0},
         "kappa", "must be > 0"),
    case("blocks-kappa-entry", symmetry.block_systems,
         {**POLY, "kappa": np.array([1.0, 0.0])}, "kappa[1]", "> 0"),
    case("printed-pairs-kappa", polygon_blocks.printed_pairs,
         dict(N=4, f=F, kappa=-1.0, omega0=1.0), "kappa", "> 0"),
    case("printed-blocks-kappa", two.printed_blocks, dict(flagellum=F, kappa=0.0, omega0=1.0),
         "kappa", "> 0"),
    case("first-order-not-a-cell", perturbation.first_order, dict(polygon=POLY),
         "polygon", "PolygonCell"),
    case("first-order-no-drive", perturbation.first_order,
         dict(polygon=PolygonCell(4, F, 5.0)), "omega0", "rotation drive"),
    case("first-order-torque-drive", perturbation.first_order,
         dict(polygon=PolygonCell(4, F, 5.0, M0=1.0)), "omega0", "not M0"),
    case("critical-torque-m-max", torque.critical_torque,
         dict(polygon=PolygonCell(4, F, 5.0), M_max=0.0), "M_max", "> 0"),
    case("critical-torque-not-a-cell", torque.critical_torque,
         dict(polygon=POLY, M_max=1.0), "polygon", "PolygonCell"),
    case("critical-torque-direction", torque.critical_torque,
         dict(polygon=PolygonCell(4, F, 5.0), M_max=1.0, direction="up"), "direction",
         "'push' or 'pull'"),
    case("onset-torques-direction", torque.onset_torques,
         dict(N=4, flagellum=F, kappa=5.0, direction="up"), "direction", "'push' or 'pull'"),
    # Without propulsion neither sense exists: refused, not a scan of M0 = 0 only.
    case("critical-torque-no-propulsion", torque.critical_torque,
         dict(polygon=PolygonCell(4, F.replace(K_T=0.0), 5.0), M_max=1.0), "K_T",
         "nonzero"),
    case("onset-torques-no-propulsion", torque.onset_torques,
         dict(N=4, flagellum=F.replace(K_T=0.0), kappa=5.0), "K_T", "nonzero"),
    case("polygon-kappa", Cell.polygon, dict(N=3, flagellum=F, kappa=np.nan, omega0=1.0),
         "kappa", "finite"),
    # --- constants given as a mapping: the rules of FlagellumConstants, entrywise ---
    case("map-kC-positive", symmetry.as_arrays, dict(flagellum=mapping(k_C=1.0)),
         "k_C", "must be < 0"),
    case("map-KF-positive", closed_form.growth_rates, {**POLY, "flagellum": mapping(K_F=0.1)},
         "K_F", "must be <= 0"),
    case("map-kF-entry", closed_form.critical_rates,
         dict(N=4, flagellum=mapping(k_F=np.array([-3.0, -3.0, 0.0])), kappa=1.0),
         "k_F[2]", "< 0"),
    case("map-nan-entry", symmetry.as_arrays,
         dict(flagellum=mapping(k_T=np.array([-2.0, np.nan]))), "k_T[1]", "finite"),
    case("map-transverse", symmetry.as_arrays,
         dict(flagellum=mapping(k_T=np.array([-2.0, -6.0]))), "k_T^2 + k_D^2 < k_C*k_F",
         "at index 1"),
    case("map-axial", symmetry.as_arrays, dict(flagellum=mapping(K_T=-2.0)),
         "K_T^2 < K_C*K_F", "negative definite"),
    case("map-missing", symmetry.as_arrays, dict(flagellum={"k_C": -1.0}), "K_F", "missing"),
    case("map-unknown", symmetry.as_arrays, dict(flagellum=mapping(k_X=1.0)), "k_X", "unknown"),
    case("map-shapes", symmetry.as_arrays,
         dict(flagellum=mapping(k_C=-np.ones(2), K_C=-np.ones(3))), "K_C: (3,)", "broadcast"),
    case("map-complex", symmetry.as_arrays, dict(flagellum=mapping(k_D=0.1j)), "k_D", "real"),
    case("map-to-scalar-fn", symmetry.labelled_spectrum,
         {**POLY, "flagellum": mapping(k_C=-np.ones(2) * 10)}, "flagellum", "one set"),
    case("flagellum-none", symmetry.labelled_spectrum, {**POLY, "flagellum": None},
         "flagellum", "FlagellumConstants or a mapping"),
    case("body-not-bodydrag", symmetry.labelled_spectrum, {**POLY, "body": 3},
         "body", "BodyDrag"),
    case("body-printed-matrix", linear.printed_matrix, dict(N=3, flagellum=F, body="sphere"),
         "body", "BodyDrag"),
    # --- N is an integer >= 2 ---
    case("N-fraction", closed_form.growth_rates, {**POLY, "N": 2.5}, "N", "integer >= 2"),
    case("N-one", symmetry.labelled_spectrum, {**POLY, "N": 1}, "N", "integer >= 2"),
    case("N-string", symmetry.labelled_spectrum, {**POLY, "N": "4"}, "N", "integer >= 2"),
    case("N-bool", symmetry.block_systems, {**POLY, "N": True}, "N", "integer >= 2"),
    case("N-array", closed_form.critical_rates,
         dict(N=np.array([2, 3.5]), flagellum=F, kappa=1.0), "N", "integers >= 2"),
    case("N-window", rods.rotation_window, dict(c=0.1, N=2.5), "N", "integer >= 2"),
    case("N-torque", torque.torque_spectrum, dict(N=0, flagellum=F, kappa=1.0, M0=1.0),
         "N", "integer >= 2"),
    # --- shapes: the parameter, the shape expected and the one received ---
    case("helices-skip", helices.sample_helices, dict(n=2, skip=-1), "skip", ">= 0"),
    case("helices-skip-float", helices.sample_helices, dict(n=2, skip=1.5), "skip", ">= 0"),
    case("rod-bound-c-array", rods.rotation_bound, dict(c=np.array([1.0, 2.0])), "c",
         "got shape (2,)"),
    case("rod-bound-d-array", rods.rotation_bound_fixed_radius, dict(d=[0.1, 0.2]), "d",
         "got shape (2,)"),
    case("rod-closing-bound-array", rods.window_closing_N, dict(bound=np.ones(2)), "bound",
         "got shape (2,)"),
    case("blocks-broadcast", symmetry.block_systems,
         {**POLY, "kappa": np.ones(3), "omega0": np.ones(4)}, "kappa has shape (3,)",
         "omega0 has shape (4,)"),
    case("labelled-kappa-array", symmetry.labelled_spectrum, {**POLY, "kappa": np.ones(2)},
         "kappa", "got shape (2,)"),
    case("solve-frames-shape", solve, dict(cell=CELL, frames=np.eye(3)),
         "frames", "shape (3, 3, 3), got shape (3, 3)"),
    case("angle-frames-q", linear.angle_frames, dict(cell=CELL, q=np.zeros((2, 2))),
         "q", "shape (3, 2), got shape (2, 2)"),
    case("contributions-U", contributions,
         dict(cell=CELL, frames=CELL.rest_frames, U=np.zeros(2), Omega=np.zeros(3),
              w=np.zeros((3, 3))), "U", "shape (3,), got shape (2,)"),
    case("elastic-kappa", elastic_torque,
         dict(rest_axes=np.eye(3), axes=np.eye(3), kappa=np.ones(2)), "kappa", "shape (3,)"),
    case("jacobian-from-system", linear.jacobian_from_system,
         dict(A=np.eye(10), B=np.zeros((10, 3))), "B", "shape (10, 4), got shape (10, 3)"),
    case("eig2-shape", symmetry.eig2, dict(M=np.eye(3)), "M", "(..., 2, 2)"),
    case("polygon-frames-theta", polygon_frames, dict(N=3, theta=np.zeros(2)),
         "theta", "shape (3,), got shape (2,)"),
    case("skew-shape", skew, dict(v=np.zeros(2)), "v", "shape (..., 3)"),
    case("rotation-axis-unit", rotation, dict(axis=[2.0, 0.0, 0.0], angle=0.1),
         "axis", "unit vector"),
    case("block-modes-G", polygon_blocks.block_modes, dict(A=np.eye(4), G=np.eye(4)),
         "G", "shape (4, 2), got shape (4, 4)"),
    case("track-shape", perturbation.track, dict(exact=np.zeros(3), predicted=np.zeros(3)),
         "exact", "(..., 2)"),
    case("most-unstable-keys", closed_form.most_unstable, dict(rates={"omega0T": 1.0}),
         "rates", "omega0R"),
    # --- the cell ---
    case("cell-off-sphere", Cell, cell3(attachments=OFF_SPHERE), "attachments[1]",
         "unit sphere (|x| = 1 within 1e-09, lengths in cell radii), got |x| = 2.0"),
    case("cell-kappa-shape", Cell, cell3(kappa=np.ones(2)), "kappa", "shape (3,)"),
    case("cell-nan-rest-frames", Cell, cell3(rest_frames=NAN_FRAMES), "rest_frames", "finite"),
    case("cell-body", Cell, cell3(body=None), "body", "BodyDrag"),
    case("polygon-omega0-complex", Cell.polygon,
         dict(N=3, flagellum=F, kappa=1.0, omega0=1 + 2j), "omega0", "must be real"),
    case("two-not-a-cell", two.pm_jacobian, dict(cell="cell"), "cell", "must be a Cell"),
    # --- extreme but valid: refused, naming the quantity and the parameter ---
    case("growth-overflow", closed_form.growth_rates, {**POLY, "omega0": 1e307},
         "omega0 = 1e+307", "overflow"),
    case("labelled-overflow", symmetry.labelled_spectrum,
         {**POLY, "flagellum": F_BIG, "omega0": 1e308}, "omega0 = 1e+308", "overflow"),
    case("crit-overflow", closed_form.critical_rates, dict(N=4, flagellum=F, kappa=1e308),
         "kappa", "overflow"),
    case("rhs-overflow", linear.printed_rhs,
         dict(N=3, flagellum=F_BIG, kappa=1.0, omega0=-1e308), "omega0", "overflow"),
    case("torque-overflow", torque.torque_blocks, dict(N=3, flagellum=F, kappa=1.0, M0=1e308),
         "M0", "overflow"),
]


@pytest.mark.parametrize(("fn", "kwargs", "param", "fragment"), CASES)
def test_bad_input_is_refused_by_name(fn, kwargs, param, fragment):
    with pytest.raises(ParameterError) as info:
        fn(**kwargs)
    message = str(info.value)
    assert param in message, message
    assert fragment in message, message


def test_parameter_error_is_a_value_error():
    assert issubclass(ParameterError, ValueError)


# --- extreme but valid input: finite and correct --------------------------------------


def _values(spectrum):
    return np.array([value for value, _, _ in spectrum])


@pytest.mark.parametrize("N", [2, 3, 4, 7])
@pytest.mark.parametrize("s", [1e-200, 1e150, 1e200, 1e250])
def test_spectrum_scales_linearly_in_kappa_and_omega0(N, s):
    """J(s kappa, s omega0) = s J(kappa, omega0): G is linear in (kappa, omega0) jointly
    and A does not depend on them, so every eigenvalue scales by s."""
    kappa, omega0 = 2.0, 1.5
    ref = symmetry.labelled_spectrum(N, F, kappa, omega0)
    big = symmetry.labelled_spectrum(N, F, s * kappa, s * omega0)
    values = _values(big)
    assert np.all(np.isfinite(values))
    radius = s * np.abs(_values(ref)).max()
    np.testing.assert_allclose(values, s * _values(ref), rtol=0, atol=1e-12 * radius)
    assert sorted(name for _, name, _ in big) == sorted(name for _, name, _ in ref)


@pytest.mark.parametrize("s", [1e-200, 1e200])
def test_torque_spectrum_scales_linearly_in_kappa_and_M0(s):
    for model in ("axis", "normal"):
        ref = torque.torque_spectrum(5, F, 2.0, 1.5, model=model)
        big = torque.torque_spectrum(5, F, s * 2.0, s * 1.5, model=model)
        assert np.all(np.isfinite(big))
        # Matched as sets: a conjugate pair with equal real parts may come in either order.
        tol = 1e-12 * s * np.abs(ref).max()
        gap = np.abs(big[:, None] - s * ref[None, :])
        assert gap.min(axis=1).max() <= tol and gap.min(axis=0).max() <= tol


@pytest.mark.parametrize("s", [1e-250, 1e250])
def test_growth_rates_scale_linearly(s):
    ref = closed_form.growth_rates(np.array([2, 3, 6]), F, 2.0, 1.5)
    big = closed_form.growth_rates(np.array([2, 3, 6]), F, s * 2.0, s * 1.5)
    for name in ("A_T", "A_R3", "A_T3", "A_R", "A_TR3", "A_RT3"):
        assert np.all(np.isfinite(big[name]))
        np.testing.assert_allclose(big[name], s * ref[name], rtol=1e-13)


@pytest.mark.parametrize("model", ["paper", "exact"])
def test_critical_rates_at_extreme_kappa(model):
    """The critical rates are linear in kappa: kappa = 1e300 is finite and exact."""
    ref = closed_form.critical_rates(4, F, 1.0, model=model)
    big = closed_form.critical_rates(4, F, 1e300, model=model)
    for name in closed_form.RATE_NAMES:
        assert np.all(np.isfinite(big[name]))
        np.testing.assert_allclose(big[name], 1e300 * np.asarray(ref[name]), rtol=1e-12)


def test_kappa_1e300_gives_finite_spectrum():
    spectrum = symmetry.structured_spectrum(5, F, 1e300, 1.0)
    assert np.all(np.isfinite(spectrum))
    # The hook modes are exactly kappa / k_F.
    assert np.sum(spectrum == 1e300 / F.k_F) == 2 * 5 - 6


def test_omega0_1e160_gives_the_scaled_spectrum():
    ref = symmetry.structured_spectrum(4, F, 1e-160, 1.0)
    big = symmetry.structured_spectrum(4, F, 1.0, 1e160)
    np.testing.assert_allclose(big, 1e160 * ref, rtol=0, atol=1e-12 * np.abs(big).max())


def test_eig2_extreme_magnitudes_match_the_scaled_matrix():
    M = np.array([[[1.0, 2.0], [-3.0, 0.5]], [[0.1, 0.0], [4.0, -2.0]]])
    for s in (1e-300, 1e300):
        first, second = symmetry.eig2(s * M)
        r1, r2 = symmetry.eig2(M)
        np.testing.assert_allclose(first, s * r1, rtol=1e-14)
        np.testing.assert_allclose(second, s * r2, rtol=1e-14)


def test_eig2_entries_are_the_eigenvalues_ordered_by_continuity():
    # Against LAPACK (an independent computation) for real and complex matrices, given
    # entry by entry with broadcasting, as eig2 gives them for the stacked matrices.
    rng = np.random.default_rng(3)
    M = rng.normal(size=(50, 2, 2))
    for case in (M, M + 1j * rng.normal(size=M.shape)):
        first, second = symmetry.eig2_entries(case[:, 0, 0], case[:, 0, 1], case[:, 1, 0],
                                              case[:, 1, 1])
        ref = np.linalg.eigvals(case)
        scale = np.abs(case).max(axis=(-2, -1))
        for got in (first, second):
            assert np.all(np.abs(ref - got[:, None]).min(axis=1) <= 1e-12 * scale)
        assert np.all(np.abs(first - case[:, 0, 0]) <= np.abs(second - case[:, 0, 0]))
        for a, b in zip((first, second), symmetry.eig2(case), strict=True):
            assert np.array_equal(a, b)
    first, second = symmetry.eig2_entries(2.0, 0.0, np.arange(3.0), -1.0)
    assert np.array_equal(first, np.full(3, 2.0)) and np.array_equal(second, np.full(3, -1.0))
    with pytest.raises(ParameterError, match="entries a, b, c, d must be numeric"):
        symmetry.eig2_entries("a", 0.0, 0.0, 1.0)


@pytest.mark.parametrize("bad", [np.nan, np.inf])
@pytest.mark.parametrize("where", [0, 1, 3])
def test_a_non_finite_matrix_leaves_the_extreme_ones_beside_it_exact(bad, where):
    # A batch of a matrix with a NaN or infinite entry (anywhere in it) and one of
    # magnitude 2^600: the second is still rescaled exactly, and nothing recurses.
    entries = [np.array([1.0, 2.0**600]), np.array([0.0, 0.0]), np.array([0.0, 0.0]),
               np.array([1.0, 2.0**599])]
    entries[where] = entries[where].copy()
    entries[where][0] = bad
    with np.errstate(invalid="ignore"):  # inf - inf in the infinite matrix, as numpy warns
        first, second = symmetry.eig2_entries(*entries)
    assert (first[1], second[1]) == (2.0**600, 2.0**599)


# --- valid input is unchanged ---------------------------------------------------------


def test_mapping_and_dataclass_give_identical_results():
    a = closed_form.growth_rates(5, F, 2.0, 1.5)
    b = closed_form.growth_rates(5, dict(D), 2.0, 1.5)
    for name in a:
        assert np.array_equal(a[name], b[name])
    assert symmetry.labelled_spectrum(5, D, 2.0, 1.5) == symmetry.labelled_spectrum(5, F, 2.0, 1.5)


def test_grids_of_valid_constants_pass_entrywise_checks():
    L = np.linspace(0.5, 5.0, 50)[:, None]
    c = np.linspace(0.1, 0.6, 40)[None, :]
    rates = closed_form.critical_rates(2, rods.rod_arrays(c, L), 1.0)
    assert rates["omega0T"].shape == (50, 40)
    assert np.all(np.isfinite(rates["omega0T"]))


def test_unit_sphere_tolerance_admits_round_off():
    x = CELL.attachments * (1.0 + 1e-12)
    Cell(**cell3(attachments=x))


def test_default_body_is_the_unit_sphere():
    assert symmetry.drag_sums(3, F, None) == symmetry.drag_sums(3, F, BodyDrag())
