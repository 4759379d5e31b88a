"""Dimensional analysis and SI round trips of nflag.physical.units."""

from __future__ import annotations

import math
import zlib

import numpy as np
import pytest

from nflag import FlagellumConstants, ParameterError
from nflag.physical.units import (
    QUANTITIES,
    Dimension,
    Scales,
    body_from_si,
    flagellum_from_si,
    flagellum_to_si,
    frequency_from_rate,
    parse_unit,
    rate_from_frequency,
    stokes_sphere_si,
    to_nondimensional,
    to_si,
)

ECOLI = Scales(length=1e-6, viscosity=1e-3)
SCALES = [ECOLI, Scales(2.5e-6, 8.9e-4), Scales(1e-3, 1.0, time=0.01), Scales(3.0, 7.0, 2.0)]
VISCOSITY = Dimension(1, -1, -1)


@pytest.mark.parametrize("scales", SCALES)
def test_stokes_sphere_is_minus_6pi_and_minus_8pi(scales: Scales) -> None:
    C_D, C_R = stokes_sphere_si(scales)
    assert to_nondimensional("C_D", C_D, scales) == pytest.approx(-6 * math.pi, rel=1e-15)
    assert to_nondimensional("C_R", C_R, scales) == pytest.approx(-8 * math.pi, rel=1e-15)
    body = body_from_si(C_D, C_R, scales)
    assert body.C_D == pytest.approx(-6 * math.pi, rel=1e-15)
    assert body.C_R == pytest.approx(-8 * math.pi, rel=1e-15)


def test_paper_discussion_values() -> None:
    """kappa = 5e-21 N m and K_T = 7e-16 N s at R = 1 um, mu = 1e-3 Pa s (Discussion)."""
    assert to_nondimensional("kappa", 5e-21, ECOLI) == pytest.approx(5.0, rel=1e-14)
    assert to_nondimensional("K_T", 7e-16, ECOLI) == pytest.approx(0.7, rel=1e-14)
    # A length of 10 um is L = 10 cell radii; C_n = -4 pi mu c is -4 pi c.
    assert to_nondimensional("length", 10.0, ECOLI, unit="um") == pytest.approx(10.0)
    assert to_nondimensional("C_n", -4 * math.pi * 1e-3 * 0.13, ECOLI) == pytest.approx(
        -4 * math.pi * 0.13
    )
    # A rate of 2 pi rad/s is 1 Hz when the time unit is one second.
    assert frequency_from_rate(2 * math.pi, ECOLI) == pytest.approx(1.0)


@pytest.mark.parametrize("name", sorted(QUANTITIES))
def test_unit_has_the_quantity_dimension(name: str) -> None:
    """mu^m R^(l+m) T^(t+m) has dimension M^m L^l T^t: checked by exponent arithmetic."""
    dim = QUANTITIES[name].dimension
    built = VISCOSITY**dim.mass * Dimension(0, 1, 0) ** (dim.length + dim.mass) * Dimension(
        0, 0, 1
    ) ** (dim.time + dim.mass)
    assert built == dim
    # and numerically: scaling R, mu, T by 2, 3, 5 scales the unit accordingly
    a, b = Scales(1.0, 1.0, 1.0), Scales(2.0, 3.0, 5.0)
    expected = 3.0**dim.mass * 2.0 ** (dim.length + dim.mass) * 5.0 ** (dim.time + dim.mass)
    assert b.unit(dim) / a.unit(dim) == pytest.approx(expected, rel=1e-14)


def test_scales_of_eq90a1_constants() -> None:
    """The scales stated in the brief: muR, muR^2, muR^3, muR^3/T."""
    s = Scales(2e-6, 3e-3, time=0.5)
    mu, R, T = s.viscosity, s.length, s.time
    for name in ("C_D", "k_C", "K_C"):
        assert s.unit_of(name) == pytest.approx(mu * R)
    for name in ("k_T", "K_T", "k_D"):
        assert s.unit_of(name) == pytest.approx(mu * R**2)
    for name in ("k_F", "K_F", "C_R"):
        assert s.unit_of(name) == pytest.approx(mu * R**3)
    assert s.unit_of("kappa") == pytest.approx(mu * R**3 / T)
    assert s.unit_of("omega") == pytest.approx(1 / T)
    # kappa / k_F is a rate (the hook relaxation of Theorem 4.1)
    assert s.unit_of("kappa") / s.unit_of("k_F") == pytest.approx(s.unit_of("omega"))


@pytest.mark.parametrize("scales", SCALES)
@pytest.mark.parametrize("name", sorted(QUANTITIES))
def test_round_trip(scales: Scales, name: str) -> None:
    rng = np.random.default_rng(zlib.crc32(name.encode()))
    for value in rng.normal(size=5) * 10.0 ** rng.integers(-20, 5, size=5):
        nd = to_nondimensional(name, value, scales)
        assert to_si(name, nd, scales) == pytest.approx(value, rel=1e-14)
        assert to_nondimensional(name, to_si(name, value, scales), scales) == pytest.approx(
            value, rel=1e-14
        )


def test_frequency_round_trip_and_time_unit() -> None:
    s = Scales(1e-6, 1e-3, time=2.0)
    assert frequency_from_rate(2 * math.pi, s) == pytest.approx(0.5)
    for nu in (0.29, 1.33, 100.0):
        assert frequency_from_rate(rate_from_frequency(nu, s), s) == pytest.approx(nu)


def test_flagellum_round_trip() -> None:
    f = FlagellumConstants(k_C=-16.3, K_C=-11.4, k_T=-81.7, K_T=-0.7, k_D=0.35, k_F=-544.5,
                           K_F=-0.63)
    si = flagellum_to_si(f, ECOLI)
    assert si["k_T"] == pytest.approx(-81.7e-15)
    assert si["k_F"] == pytest.approx(-544.5e-21)
    assert si["K_C"] == pytest.approx(-11.4e-9)
    back = flagellum_from_si(si, ECOLI)
    for name, value in f.as_dict().items():
        assert getattr(back, name) == pytest.approx(value, rel=1e-14)


def test_units_are_parsed_with_prefixes() -> None:
    assert parse_unit("um") == (pytest.approx(1e-6), Dimension(0, 1, 0))
    assert parse_unit("mPa s") == (pytest.approx(1e-3), VISCOSITY)
    assert parse_unit("N m s")[1] == QUANTITIES["k_F"].dimension
    assert parse_unit("N*s/m")[1] == QUANTITIES["C_D"].dimension
    assert parse_unit("rad/s")[1] == parse_unit("s^-1")[1] == Dimension(0, 0, -1)
    assert parse_unit("kg m^2 s^-2")[1] == QUANTITIES["kappa"].dimension
    assert to_nondimensional("kappa", 5.0, ECOLI, unit="pN nm") == pytest.approx(5e-21 / 1e-21)


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"length": 0.0, "viscosity": 1e-3}, "length"),
        ({"length": -1e-6, "viscosity": 1e-3}, "length"),
        ({"length": 1e-6, "viscosity": 0.0}, "viscosity"),
        ({"length": 1e-6, "viscosity": float("nan")}, "viscosity"),
        ({"length": float("inf"), "viscosity": 1e-3}, "length"),
        ({"length": 1e-6, "viscosity": 1e-3, "time": -1.0}, "time"),
        ({"length": True, "viscosity": 1e-3}, "length"),
    ],
)
def test_bad_scales_are_rejected_by_name(kwargs: dict, name: str) -> None:
    with pytest.raises(ParameterError, match=name):
        Scales(**kwargs)


def test_inconsistent_units_are_rejected() -> None:
    with pytest.raises(ParameterError, match=r"k_F has dimension .*inconsistent"):
        to_nondimensional("k_F", 1e-21, ECOLI, unit="N s")
    with pytest.raises(ParameterError, match="kappa has dimension"):
        to_nondimensional("kappa", 5e-21, ECOLI, unit="N s/m")
    with pytest.raises(ParameterError, match="Hz"):
        to_nondimensional("omega", 1.0, ECOLI, unit="Hz")
    with pytest.raises(ParameterError, match="unknown symbol"):
        parse_unit("furlong")
    with pytest.raises(ParameterError, match="unknown quantity"):
        to_nondimensional("K_X", 1.0, ECOLI)
    with pytest.raises(ParameterError, match="must be finite"):
        to_nondimensional("kappa", float("nan"), ECOLI)


def test_flagellum_from_si_needs_all_seven_and_validates() -> None:
    si = flagellum_to_si(
        FlagellumConstants(k_C=-16.3, K_C=-11.4, k_T=-81.7, K_T=-0.7, k_D=0.0, k_F=-544.5,
                           K_F=0.0),
        ECOLI,
    )
    partial = {k: v for k, v in si.items() if k != "k_D"}
    with pytest.raises(ParameterError, match=r"missing \['k_D'\]"):
        flagellum_from_si(partial, ECOLI)
    with pytest.raises(ParameterError, match="k_C must be < 0"):
        flagellum_from_si({**si, "k_C": 1e-9}, ECOLI)
    with pytest.raises(ParameterError, match="C_D must be < 0"):
        body_from_si(6 * math.pi * 1e-9, -8 * math.pi * 1e-21, ECOLI)
