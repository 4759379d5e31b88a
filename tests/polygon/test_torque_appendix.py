"""Appendix B (torque-driven motors) from nflag.polygon.torque against the first-principles
engine."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import linear_sum_assignment

from nflag.constants import BodyDrag
from nflag.model.balance import solve
from nflag.model.cell import Cell
from nflag.model.linear import angle_frames, jacobian, linearise
from nflag.model.modes import cell_modes
from nflag.model.rft import DragCoefficients, flagellum_constants, helix
from nflag.paper.variables import pm_transform
from nflag.physical import presets
from nflag.polygon.appendix_b import (
    appendix_b_matrix,
    appendix_b_systems,
    torque_onset_bracket,
)
from nflag.polygon.closed_form import critical_rates
from nflag.polygon.helices import sample_helices
from nflag.polygon.torque import (
    MODELS,
    critical_torque,
    model_i_critical_rates,
    onset_torques,
    torque_spectrum,
)
from nflag.polygon_cell import PolygonCell

ND = presets.get("ecoli-rft").nondimensional()
ECOLI, KAPPA = ND.flagellum, ND.kappa
FAT = flagellum_constants(helix(0.5, 2.0, 0.25, -1), DragCoefficients.from_prefactor(0.5, 0.5))
# (theta1, theta2, phi1, phi2) -> (theta+, phi+, theta-, phi-)
PM = pm_transform("pairs")


def matched(a, b):
    cost = np.abs(np.asarray(a)[:, None] - np.asarray(b)[None, :])
    r, c = linear_sum_assignment(cost)
    return float(cost[r, c].max())


@pytest.mark.parametrize("N", [2, 3, 5])
@pytest.mark.parametrize("model", MODELS)
def test_structured_spectrum_equals_dense(N, model):
    for f in (ECOLI, ECOLI.replace(k_D=0.0)):
        for M0 in (0.9, -0.4):
            cell = Cell.polygon(N, f, KAPPA, M0=M0, torque_model=model)
            dense = np.linalg.eigvals(jacobian(cell))
            structured = torque_spectrum(N, f, KAPPA, M0, model=model)
            assert matched(dense, structured) < 1e-12 * np.abs(dense).max()


def test_hook_modes_of_model_ii_are_complex_pairs():
    N, M0 = 6, 1.3
    ms = cell_modes(Cell.polygon(N, ECOLI, KAPPA, M0=M0, torque_model="normal"))
    hook = [m for m in ms if m.kind == "none"]
    assert len(hook) == 2 * N - 6
    values = np.array([m.eigenvalue for m in hook])
    np.testing.assert_allclose(np.sort(np.abs(values.imag)),
                               np.full(2 * N - 6, abs(M0 / ECOLI.k_F)))
    np.testing.assert_allclose(values.real, KAPPA / ECOLI.k_F)


@pytest.mark.parametrize("M0", [0.8, -0.5])
def test_appendix_b_systems_against_first_principles(M0):
    """eq:T10a1-T10b2 as derived reproduce the Jacobian and the body motion; as printed,
    the motor terms have the wrong sign and eq:T10a2's torque row swaps theta+, phi+."""
    f = ECOLI.replace(k_D=0.0)
    J, response = linearise(Cell.polygon(2, f, KAPPA, M0=M0, torque_model="normal"))
    Jp, Rp = PM @ J @ np.linalg.inv(PM), response @ np.linalg.inv(PM)
    # (system, velocity row of the response, angle-rate row of Jp, angle columns)
    layout = {"T10a1": (2, 1, [0, 1]), "T10a2": (5, 0, [0, 1]),
              "T10b1": (1, 2, [2, 3]), "T10b2": (4, 3, [2, 3])}
    verified = appendix_b_systems(f, KAPPA, M0)
    printed = appendix_b_systems(f, KAPPA, M0, printed=True)
    for key, (u, rate, cols) in layout.items():
        X = np.linalg.solve(*verified[key])
        scale = np.abs(Jp).max()
        np.testing.assert_allclose(X[0], Rp[u, cols], atol=1e-12 * np.abs(Rp).max())
        np.testing.assert_allclose(X[1], Jp[rate, cols], atol=1e-12 * scale)
        Xp = np.linalg.solve(*printed[key])
        assert np.abs(Xp[1] - Jp[rate, cols]).max() > 1e-3 * scale, key
    # Flipping only the motor sign of the printed T10a1, T10b1, T10b2 makes them right.
    for key in ("T10a1", "T10b1", "T10b2"):
        A, B = printed[key]
        np.testing.assert_allclose(A, verified[key][0])
        assert np.count_nonzero(np.abs(B - verified[key][1]) > 0) == 1


@pytest.mark.parametrize("M0", [0.8, -0.5, 3.0])
def test_eq_T11b_entries(M0):
    """The 2x2 matrix eq:T11b: diagonal eq:T12a, eq:T12b as printed; off-diagonal as
    derived (not eq:T13a, eq:T13b as printed)."""
    f = ECOLI.replace(k_D=0.0)
    J = jacobian(Cell.polygon(2, f, KAPPA, M0=M0, torque_model="normal"))
    block = (PM @ J @ np.linalg.inv(PM))[:2, :2]
    ok = appendix_b_matrix(f, KAPPA, M0)
    pr = appendix_b_matrix(f, KAPPA, M0, printed=True)
    np.testing.assert_allclose(ok["matrix"], block, atol=1e-12 * np.abs(block).max())
    assert pr["A_T"] == pytest.approx(ok["A_T"], rel=1e-12)
    assert pr["A_R"] == pytest.approx(ok["A_R"], rel=1e-12)
    assert pr["A_TR"] == pytest.approx(-ok["A_TR"], rel=1e-12)  # eq:T13b: sign
    assert abs(pr["A_RT"] - ok["A_RT"]) > 0.1 * abs(ok["A_RT"])  # eq:T13a
    # Pullers (M0 < 0): A_RT > 0 and A_TR < 0 -- the opposite of Appendix B's prose.
    if M0 < 0:
        assert ok["A_RT"] > 0 and ok["A_TR"] < 0


def test_spin_equation_carries_K_T():
    """eq:T06-T07: the spin responds to the body motion along the flagellum through
    K_T (e.U), not K_F, at first order in the angles (N = 3, where e.U != 0)."""
    # K_F made five times K_T so that the two readings are far apart (for the RFT
    # E. coli helix they happen to be close).
    f = ECOLI.replace(K_F=5.0 * ECOLI.K_T)
    cell = Cell.polygon(3, f, KAPPA, M0=1.0, torque_model="axis")
    w0 = 1.0 / abs(f.K_F)
    residual = {}
    for eps in (1e-4, 2e-4):
        q = np.zeros((3, 2))
        q[:, 0] = eps * np.array([0.3, -1.0, 0.5])
        frames = angle_frames(cell, q)
        m = solve(cell, frames)
        e = frames[:, :, 2]
        dw = m.w[:, 2] - w0
        for coeff in ("K_T", "K_F"):
            r = f.K_F * dw + getattr(f, coeff) * (e @ m.U) + f.K_F * (e @ m.Omega)
            residual[coeff, eps] = np.abs(r).max() / np.abs(f.K_F * dw).max()
    assert residual["K_T", 1e-4] < 1e-3 and residual["K_T", 2e-4] / residual["K_T", 1e-4] > 1.8
    assert residual["K_F", 1e-4] > 0.1


def test_onset_closed_form_equals_root_finding():
    for N, f, model in ((2, ECOLI.replace(k_D=0.0), "normal"), (2, FAT.replace(k_D=0.0), "normal"),
                        (2, FAT, "normal"), (3, ECOLI, "axis"), (4, FAT, "normal")):
        on = onset_torques(N, f, KAPPA, model=model)
        M_star, ev = critical_torque(PolygonCell(N, f, KAPPA, torque_model=model),
                                     M_max=2.0 * abs(float(on["onset"])))
        assert M_star == pytest.approx(float(on["onset"]), rel=1e-9)
        assert bool(on["oscillatory"]) == (abs(ev.imag) > 1e-6 * abs(ev))


def test_root_finding_takes_the_body_and_sense_and_ignores_the_cell_s_drive():
    """The dense check reads the body, model and sense from its cell: a heavier body
    moves the onset, a rotation drive the cell carries is replaced by each torque, and
    pulling flagella (stable at every torque, as the closed forms say) find none."""
    body = BodyDrag(C_D=-20.0, C_R=-30.0)
    on = onset_torques(3, ECOLI, KAPPA, body, model="normal")
    bare = onset_torques(3, ECOLI, KAPPA, model="normal")
    assert abs(float(on["onset"]) / float(bare["onset"]) - 1) > 1e-3
    cell = PolygonCell(3, ECOLI, KAPPA, omega0=3.0, body=body, torque_model="normal")
    M_max = 2.0 * abs(float(on["onset"]))
    M_star, _ = critical_torque(cell, M_max=M_max)
    assert M_star == pytest.approx(float(on["onset"]), rel=1e-9)
    assert np.isneginf(onset_torques(3, ECOLI, KAPPA, body, model="normal",
                                     direction="pull")["onset"])
    M_pull, ev = critical_torque(cell, M_max=M_max, direction="pull")
    assert M_pull == float("inf") and np.isnan(ev)


def test_E_coli_onset_real_short_thick_helix_oscillatory():
    e = torque_onset_bracket(ECOLI.replace(k_D=0.0), KAPPA)
    fat = torque_onset_bracket(FAT.replace(k_D=0.0), KAPPA)
    assert not e["oscillatory"] and fat["oscillatory"]
    assert e["holds"] and fat["holds"] and e["theorem"] and fat["theorem"]


def test_T14_is_a_theorem_without_chirality():
    """Over a wide sample of helices with k_D = 0: the hypotheses hold, pullers are stable,
    the onset lies in [min, max] of eq:81e1-81e2, and it is oscillatory exactly when
    p M_h^2 > A_T(omega_h)^2 (the criterion of nflag.polygon.torque)."""
    arr, _ = sample_helices(128)
    arr["k_D"] = 0.0 * arr["k_D"]
    res = torque_onset_bracket(arr, 1.0)
    assert res["theorem"].all() and res["pullers_stable"].all() and res["holds"].all()
    assert 0 < res["oscillatory"].sum() < len(res["oscillatory"])
    # The oscillatory onset happens at the trace zero omega_h, where det > 0 is needed:
    # p M_h^2 > A_T(omega_h)^2; when that holds but the onset is real, det vanished earlier.
    a0, a1 = appendix_b_matrix(arr, 1.0, 0.0), appendix_b_matrix(arr, 1.0, 1.0)
    tr0 = a0["A_T"] + a0["A_R"]
    M_h = -tr0 / ((a1["A_T"] + a1["A_R"]) - tr0)
    h = appendix_b_matrix(arr, 1.0, M_h)
    det_positive = -h["A_RT"] * h["A_TR"] > h["A_T"] ** 2
    osc = res["oscillatory"]
    assert det_positive[osc].all()
    M_star = res["omega_star"] * np.abs(arr["K_F"])
    np.testing.assert_allclose(M_star[osc], M_h[osc], rtol=1e-9)
    assert (M_star[~osc] < M_h[~osc] * (1 + 1e-12)).all()


def test_T14_fails_with_the_RFT_chirality_of_short_thick_helices():
    """With k_D = -K_T/2 (RFT) the onset can fall outside the k_D = 0 bounds of eq:T14,
    while it stays within the first-principles rotation-given rates of the same constants."""
    arr, _ = sample_helices(128)
    res = torque_onset_bracket(arr, 1.0)
    assert not res["theorem"].any()
    assert (~res["holds"]).sum() > 0 and res["holds_exact"].all() and res["pullers_stable"].all()
    fat = torque_onset_bracket(FAT, KAPPA)
    assert not fat["holds"] and fat["holds_exact"]
    assert torque_onset_bracket(ECOLI, KAPPA)["holds"]


def test_model_i_coincides_with_rotation_drive_only_for_two_flagella():
    for N in (2, 3, 4):
        M0 = 2.0
        Jt = jacobian(Cell.polygon(N, ECOLI, KAPPA, M0=M0, torque_model="axis"))
        Jr = jacobian(Cell.polygon(N, ECOLI, KAPPA, omega0=M0 / abs(ECOLI.K_F)))
        diff = matched(np.linalg.eigvals(Jt), np.linalg.eigvals(Jr)) / np.abs(Jr).max()
        assert (diff < 1e-12) == (N == 2)


@pytest.mark.parametrize("N", [2, 3, 4, 8])
def test_model_i_closed_form_rates_are_exact(N):
    f = ECOLI.replace(k_D=0.0)
    rates = model_i_critical_rates(N, f, KAPPA)
    on = onset_torques(N, f, KAPPA, model="axis")
    in_plane = min(rates["omega0T"], rates["omega0R3"])
    normal = min(rates["omega0T3"], rates["omega0R"])
    assert abs(on["in_plane"]) / abs(f.K_F) == pytest.approx(in_plane, rel=1e-10)
    assert abs(on["normal"]) / abs(f.K_F) == pytest.approx(normal, rel=1e-10)
    if N == 2:
        paper = critical_rates(2, f, KAPPA)
        for k in rates:
            assert rates[k] == pytest.approx(paper[k], rel=1e-12)


@pytest.mark.parametrize("N", [2, 3, 4])
def test_pure_rotation_modes(N):
    """Model (ii) has no pure rotation mode (Appendix B, and beyond it for N >= 3);
    model (i) keeps them when k_D = 0 -- in the plane too for N >= 3, since the spin
    elimination cancels the K_T coupling that spoils them under the rotation drive."""
    f = ECOLI.replace(k_D=0.0)
    M0 = 2.0
    kinds = {model: [m.kind for m in cell_modes(Cell.polygon(N, f, KAPPA, M0=M0,
                                                             torque_model=model))
                     if m.kind != "none"] for model in MODELS}
    assert "rotation" not in kinds["normal"]
    rot = [m for m in cell_modes(Cell.polygon(N, f, KAPPA, M0=M0, torque_model="axis"))
           if m.kind == "rotation"]
    assert {m.axis for m in rot} == {"z", "in-plane"}
    chiral = [m.kind for m in cell_modes(Cell.polygon(N, ECOLI, KAPPA, M0=M0, torque_model="axis"))]
    assert "rotation" not in chiral


def test_errata_evidence_establishes_the_findings():
    from nflag.paper.errata import registry

    ev = {e.key: e.evidence() for e in registry()
          if e.key.startswith(("eqT", "appB-"))}
    t07 = ev["eqT07-KF-for-KT"]
    assert t07["n3-residual-kt"] < 1e-3
    assert t07["n3-residual-kf"] > 1e-2
    t10 = ev["eqT10a1-motor-sign"]
    for key in ("T10a1", "T10a2", "T10b1", "T10b2"):
        assert t10[f"{key.lower()}-derived"] < 1e-12
        assert t10[f"{key.lower()}-printed"] > 1e-3
    t13 = ev["eqT13a-entries"]
    assert t13["art-derived"] == pytest.approx(t13["art-jacobian"], rel=1e-9)
    assert t13["atr-printed"] == pytest.approx(-t13["atr-derived"])
    assert t13["puller-signs"] == "+1, -1"
    t14e = ev["eqT14-assumptions"]
    n = t14e["sampled"]
    assert t14e["kd0-holds"] == n == t14e["kd0-hypotheses"]
    assert t14e["rft-holds"] < n
    assert t14e["rft-holds-exact"] == n
    mi = ev["appB-model-i-general-N"]
    assert mi["n2-spectrum-difference"] < 1e-12
    assert mi["n3-spectrum-difference"] > 1e-3
    assert mi["n4-onset-ratio"] == pytest.approx(1.0, rel=1e-10)
