"""The nonlinear force/torque balance of Section 2."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from nflag.constants import BodyDrag
from nflag.model.balance import assemble, contributions, elastic_torque, solve
from nflag.model.cell import Cell
from nflag.model.frames import polygon_frames, rotation
from nflag.model.rft import DragCoefficients, flagellum_constants, helix
from nflag.validation import ParameterError
from tests.strategies import helices, kappas

ECOLI = flagellum_constants(helix(10, 2.22, 0.2, -1), DragCoefficients.from_prefactor(0.13, 0.7))


@settings(max_examples=25, deadline=None)
@given(f=helices, N=st.integers(2, 12), kappa=kappas, omega0=st.floats(-50, 50),
       chiral=st.booleans())
def test_regular_polygon_is_an_equilibrium(f, N, kappa, omega0, chiral):
    """Section 2C: U = Omega = 0 and no bending at the regular polygon."""
    f = f if chiral else f.replace(k_D=0.0)
    cell = Cell.polygon(N, f, kappa, omega0=omega0)
    m = solve(cell, cell.rest_frames)
    scale = abs(omega0) + kappa
    assert np.abs(m.U).max() < 1e-12 * scale
    assert np.abs(m.Omega).max() < 1e-12 * scale
    assert np.abs(m.w[:, :2]).max() < 1e-12 * scale
    np.testing.assert_allclose(m.w[:, 2], omega0)


def random_configuration(rng, N, size=0.4):
    return polygon_frames(N, rng.normal(size=N) * size, rng.normal(size=N) * size)


@pytest.mark.parametrize("N", [2, 3, 7])
@pytest.mark.parametrize("drive", ["rotation", "axis", "normal"])
def test_schur_solution_solves_the_dense_system(N, drive):
    rng = np.random.default_rng(N)
    kw = {"omega0": 3.0} if drive == "rotation" else {"M0": 2.0, "torque_model": drive}
    cell = Cell.polygon(N, ECOLI, 1.3, **kw)
    frames = random_configuration(rng, N)
    a, b = solve(cell, frames), solve(cell, frames, method="dense")
    np.testing.assert_allclose(a.w, b.w, rtol=1e-11, atol=1e-12)
    np.testing.assert_allclose(np.r_[a.U, a.Omega], np.r_[b.U, b.Omega], atol=1e-12)
    # And the solution satisfies each balance law of Section 2A.
    F, M, T = contributions(cell, frames, a.U, a.Omega, a.w)
    scale = np.abs(F).max() + np.abs(M).max() + 1.0
    assert np.abs(cell.body.translation @ a.U + F.sum(0)).max() < 1e-11 * scale  # eq:06
    assert np.abs(cell.body.rotation @ a.Omega + M.sum(0)).max() < 1e-11 * scale  # eq:11
    m = 2 if drive == "rotation" else 3
    assert np.abs(T[:, :m]).max() < 1e-11 * scale  # eq:21a / eq:T01


def test_balance_is_covariant_under_rigid_rotation():
    """Rotating the whole cell rotates U and Omega and leaves flagellar rates unchanged."""
    rng = np.random.default_rng(1)
    N = 5
    cell = Cell.polygon(N, ECOLI, 0.7, omega0=4.0)
    frames = random_configuration(rng, N)
    Q = rotation(np.array([0.3, -0.5, 0.81]) / np.linalg.norm([0.3, -0.5, 0.81]), 1.1)
    turned = Cell(attachments=cell.attachments @ Q.T, rest_frames=Q @ cell.rest_frames,
                  flagella=cell.flagella, kappa=cell.kappa, drive=cell.drive, body=cell.body)
    a, b = solve(cell, frames), solve(turned, Q @ frames)
    np.testing.assert_allclose(b.U, Q @ a.U, atol=1e-12)
    np.testing.assert_allclose(b.Omega, Q @ a.Omega, atol=1e-12)
    np.testing.assert_allclose(b.w, a.w, atol=1e-11)


def test_torque_drive_spin_rate():
    """eq:T09: omega_0 = M_0 / |K_F| at the equilibrium, for both motor models."""
    for model in ("axis", "normal"):
        cell = Cell.polygon(4, ECOLI, 1.0, M0=0.8, torque_model=model)
        m = solve(cell, cell.rest_frames)
        np.testing.assert_allclose(m.w[:, 2], 0.8 / abs(ECOLI.K_F), rtol=1e-12)
        assert np.abs(np.r_[m.U, m.Omega, m.w[:, :2].ravel()]).max() < 1e-12


def test_elastic_torque_restores_and_is_smooth_at_zero():
    e0 = np.array([[1.0, 0.0, 0.0]])
    for angle in (1e-9, 0.3, 2.0):
        e = np.array([[np.cos(angle), np.sin(angle), 0.0]])
        T = elastic_torque(e0, e, np.array([2.0]))
        np.testing.assert_allclose(T[0], [0, 0, -2.0 * angle], rtol=1e-12)
    np.testing.assert_allclose(elastic_torque(e0, e0, np.array([1.0])), 0.0)
    with pytest.raises(ParameterError, match="bent by pi"):
        elastic_torque(e0, -e0, np.array([1.0]))


def test_bad_configurations_are_rejected():
    cell = Cell.polygon(3, ECOLI, 1.0, omega0=1.0)
    with pytest.raises(ParameterError, match="shape"):
        assemble(cell, np.zeros((2, 3, 3)))
    with pytest.raises(ParameterError, match="rotation"):
        assemble(cell, 2.0 * cell.rest_frames)
    with pytest.raises(ParameterError, match="method"):
        solve(cell, cell.rest_frames, method="lu")  # type: ignore[arg-type]


@pytest.mark.parametrize(
    "kwargs, match",
    [
        ({"N": 1}, "N must be an integer >= 2"),
        ({"N": 3.5}, "N must be an integer >= 2"),
        ({"kappa": 0.0}, "kappa must be > 0"),
        ({"kappa": float("inf")}, "kappa must be finite"),
        ({"omega0": float("nan")}, "omega0 must be finite"),
        ({"body": None, "C_D": 1.0}, "C_D must be < 0"),
    ],
)
def test_bad_cell_parameters_are_rejected(kwargs, match):
    args = {"N": 3, "kappa": 1.0, "omega0": 1.0}
    if "C_D" in kwargs:
        with pytest.raises(ParameterError, match=match):
            BodyDrag(C_D=kwargs["C_D"])
        return
    args.update(kwargs)
    with pytest.raises(ParameterError, match=match):
        Cell.polygon(args.pop("N"), ECOLI, args.pop("kappa"), **args)


def test_torque_drive_needs_axial_drag():
    with pytest.raises(ParameterError, match="K_F < 0"):
        Cell.polygon(2, ECOLI.replace(K_F=0.0, K_T=-0.1, k_D=0.0), 1.0, M0=1.0)
