"""The torque-driven variant of Appendix B, from the same first-principles balance."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from nflag.model.cell import Cell
from nflag.model.linear import jacobian
from nflag.model.modes import cell_modes
from nflag.model.rft import DragCoefficients, flagellum_constants, helix
from nflag.polygon.closed_form import critical_rates

ECOLI = flagellum_constants(helix(10, 2.22, 0.2, -1), DragCoefficients.from_prefactor(0.13, 0.7))


def spectrum(J):
    ev = np.linalg.eigvals(J)
    return ev[np.lexsort((-ev.imag, -ev.real))]


@pytest.mark.parametrize("M0", [-2.0, 0.3, 1.5])
def test_model_i_equals_rotation_drive_for_two_flagella(M0):
    """Appendix B: with M_motor = M0 e and N = 2 the problem coincides with the
    rotation-given one at omega0 = M0 / |K_F| (eq:T09)."""
    omega0 = M0 / abs(ECOLI.K_F)
    Jr = jacobian(Cell.polygon(2, ECOLI, 1.0, omega0=omega0))
    Ji = jacobian(Cell.polygon(2, ECOLI, 1.0, M0=M0, torque_model="axis"))
    np.testing.assert_allclose(spectrum(Ji), spectrum(Jr), atol=1e-12 * np.abs(Jr).max())


def test_model_i_differs_from_rotation_drive_for_three_flagella():
    """Beyond Appendix B: for N >= 3 the in-plane modes change the spin rates at first
    order (the terms eq:T07 that vanish only for N = 2), so the spectra differ."""
    M0 = 1.5
    Jr = jacobian(Cell.polygon(3, ECOLI, 1.0, omega0=M0 / abs(ECOLI.K_F)))
    Ji = jacobian(Cell.polygon(3, ECOLI, 1.0, M0=M0, torque_model="axis"))
    assert np.abs(spectrum(Ji) - spectrum(Jr)).max() > 1e-6 * np.abs(Jr).max()


@pytest.mark.parametrize("model", ["axis", "normal"])
@pytest.mark.parametrize("N", [2, 3, 4])
def test_pullers_are_stable(model, N):
    """Appendix B: M0 < 0 (pulling flagella) is linearly stable."""
    for M0 in (-0.1, -1.0, -10.0):
        ev = spectrum(jacobian(Cell.polygon(N, ECOLI, 1.0, M0=M0, torque_model=model)))
        assert ev.real.max() < 0


def test_model_ii_onset_lies_between_the_rotation_given_rates():
    """eq:T14 for the paper's setting (k_D = 0, E. coli-like helix): the critical rate
    omega0* = M0*/|K_F| of model (ii) lies between omega0T and omega0R; unstable
    modes all translate (no pure rotation mode)."""
    f = ECOLI.replace(k_D=0.0)

    def growth(M0):
        J = jacobian(Cell.polygon(2, f, 1.0, M0=M0, torque_model="normal"))
        return spectrum(J).real.max()

    r = critical_rates(2, f, 1.0)
    lo, hi = sorted([r["omega0T"], r["omega0R"]])
    M_star = brentq(growth, 0.5 * lo * abs(f.K_F), 2 * hi * abs(f.K_F), xtol=1e-12)
    w_star = M_star / abs(f.K_F)
    assert lo <= w_star <= hi
    # Above onset, no unstable mode of model (ii) is a pure rotation, while the
    # rotation-given problem at the same spin has one (A_R with k_D = 0).
    M0 = 2.5 * hi * abs(f.K_F)
    unstable = [m for m in cell_modes(Cell.polygon(2, f, 1.0, M0=M0, torque_model="normal"))
                if m.eigenvalue.real > 0]
    assert unstable and all(m.kind == "translation+rotation" for m in unstable)
    given = cell_modes(Cell.polygon(2, f, 1.0, omega0=M0 / abs(f.K_F)))
    assert any(m.kind == "rotation" and m.eigenvalue.real > 0 for m in given)
