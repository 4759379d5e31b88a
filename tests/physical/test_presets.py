"""The named E. coli parameter sets: the paper's Discussion numbers and what changes them."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nflag import ParameterError
from nflag.model import rft
from nflag.physical import presets
from nflag.physical.presets import K_C_REGULARISATION, PRINTED_FREQUENCIES, Value
from nflag.polygon import closed_form


def _printed_precision(value: float) -> float:
    """The printed numbers have two decimals."""
    return round(value, 2)


def _paper_formulas_with_KC_zero() -> dict[str, float]:
    """eq:153a, eq:153b typed by hand, with K_C = 0, K_F = 0 exactly (no regularisation).

    kappa = 5e-21 N m / (mu R^3) = 5 /s, |K_T| = 7e-16 N s / (mu R^2) = 0.7, C_n' = -4 pi c'.
    """
    Cn, L, N, kappa, KT = -4 * math.pi * 0.13, 10.0, 4, 5.0, 0.7
    kC, kT, kF = Cn * L, Cn * L**2 / 2, Cn * L**3 / 3
    CD, CR = -6 * math.pi, -8 * math.pi
    CD1 = CD + N / 2 * (0.0 + kC)  # eq:96b with K_C = 0
    CD3 = CD + N * kC
    CR1 = CR + N / 2 * (kC + 2 * kT + kF + 0.0)  # eq:96d with K_F = 0
    CR3 = CR + N * (kC + 2 * kT + kF)
    rates = {
        "nu0T": kappa * abs(CD1) / (N / 2 * abs(KT * kT)),
        "nu0T3": kappa * abs(CD3) / (N * abs(KT * kT)),
        "nu0R": kappa * abs(CR3) / (N * abs(KT * (kT + kF))),
        "nu0R3": kappa * abs(CR1) / (N / 2 * abs(KT * (kT + kF))),
    }
    return {k: v / (2 * math.pi) for k, v in rates.items()}


def test_ecoli_paper_reproduces_the_printed_frequencies() -> None:
    """Discussion: nu0T ~ 0.36, nu0T3 ~ 0.29, nu0R ~ 1.33, nu0R3 ~ 1.34 Hz.

    Assumptions of the preset (stated by it, checked here): rod-like RFT with c' = 0.13,
    K_C = 0 (unstated in the paper), K_F = 0, k_D = 0, the paper's closed forms.
    """
    p = presets.get("ecoli-paper")
    nu = p.critical_frequencies(model="paper")
    assert {k: _printed_precision(v) for k, v in nu.items()} == PRINTED_FREQUENCIES
    assert p.printed == PRINTED_FREQUENCIES
    for symbol in ("K_C", "K_F", "k_D"):
        entry = p.entry(symbol)
        assert entry.value == 0.0
        assert entry.status == "assumption"
    assert "unstated" in " ".join(p.assumptions)
    # The first-principles crossings agree at the printed precision too.
    exact = p.critical_frequencies(model="exact")
    assert {k: _printed_precision(v) for k, v in exact.items()} == PRINTED_FREQUENCIES


def test_KC_regularisation_is_invisible() -> None:
    """K_C = 0 is passed as -1e-12 |k_C|; the result equals the exact K_C = 0 formulas."""
    p = presets.get("ecoli-paper")
    nd = p.nondimensional()
    assert nd.regularised == ("K_C",)
    assert nd.flagellum.K_C == pytest.approx(-K_C_REGULARISATION * abs(nd.flagellum.k_C))
    nu = p.critical_frequencies(model="paper")
    for name, value in _paper_formulas_with_KC_zero().items():
        assert nu[name] == pytest.approx(value, rel=1e-11)


def test_printed_nu0T_needs_KC_zero() -> None:
    """With the axial drag of a rod, K_C = gamma k_C, nu0T no longer rounds to 0.36 Hz.

    nu0T is affine in gamma through C_D1 = C_D + (N/2)(1 + gamma) k_C (eq:96b); it stays
    within the printed 0.36 only for gamma < 0.03, far from the gamma ~ 0.7 of Section 3A.
    """
    nd = presets.get("ecoli-paper").nondimensional()
    f = nd.flagellum

    def nu0T(gamma: float) -> float:
        rates = closed_form.critical_rates(4, f.replace(K_C=gamma * f.k_C), nd.kappa, nd.body)
        return float(rates["omega0T"]) / (2 * math.pi)

    assert _printed_precision(nu0T(0.7)) == 0.52
    assert _printed_precision(nu0T(0.03)) == 0.37
    assert _printed_precision(nu0T(0.02)) == 0.36


def test_ecoli_complete_raises_nu0T_and_leaves_the_normal_thresholds() -> None:
    paper = presets.get("ecoli-paper")
    complete = presets.get("ecoli-complete")
    a = paper.critical_frequencies("paper")
    b = complete.critical_frequencies("paper")
    # nu0T rises by the factor C_D1(K_C = gamma k_C) / C_D1(K_C = 0), gamma = 0.7 (eq:153a).
    f = complete.nondimensional().flagellum
    CD = -6 * math.pi
    factor = (CD + 2 * (f.K_C + f.k_C)) / (CD + 2 * f.k_C)
    assert b["nu0T"] > a["nu0T"]
    assert b["nu0T"] / a["nu0T"] == pytest.approx(factor, rel=1e-10)
    assert b["nu0T"] == pytest.approx(0.5177, abs=1e-4)
    # nu0T3 and nu0R involve neither K_C nor K_F (eq:96b, eq:96d): unchanged.
    assert b["nu0T3"] == pytest.approx(a["nu0T3"], rel=1e-12)
    assert b["nu0R"] == pytest.approx(a["nu0R"], rel=1e-12)
    # nu0R3 grows through K_F in C_R1, by about 0.1 %.
    assert 0 < b["nu0R3"] - a["nu0R3"] < 0.002
    # Chirality (k_D) and the K_T couplings move the exact crossings by < 0.1 %.
    exact = complete.critical_frequencies("exact")
    for name in b:
        assert exact[name] == pytest.approx(b[name], rel=1e-3)
    # The translation modes stay the most unstable (Section 4D).
    rates = closed_form.critical_rates(4, f, 5.0, model="exact")
    assert str(closed_form.most_unstable(rates)) == "omega0T3"


def test_rft_makes_K_TF_traceless() -> None:
    """tr(C . A~) = 0 pointwise (C symmetric, A~ antisymmetric), so 2 k_D + K_T = 0."""
    geometry = {"length": 10.0, "pitch": 2.22, "radius": 0.2}
    lighthill = rft.DragCoefficients.lighthill(2.22, 0.01, math.atan(2 * math.pi * 0.2 / 2.22))
    for handedness in (-1, 1):
        for drag in (rft.DragCoefficients(-1.7, -1.2), lighthill):
            line = rft.helix(handedness=handedness, **geometry)
            f = rft.flagellum_constants(line, drag)
            assert abs(presets.rft_trace_identity(f)) < 1e-12 * abs(f.K_T)
            raw = rft.flagellum_tensors(line, drag)
            assert abs(np.trace(raw.K_TF)) < 1e-12 * np.abs(raw.K_TF).max()
    c = presets.get("ecoli-complete")
    assert c.value("k_D") == pytest.approx(-0.5 * c.value("K_T"), rel=1e-15)
    r = presets.get("ecoli-rft")
    assert r.value("k_D") == pytest.approx(-0.5 * r.value("K_T"), rel=1e-12)


def test_ecoli_complete_KF_matches_the_helix_in_closed_form() -> None:
    """Spinning a helix of radius a about its axis: K_F = L a^2 (C_n cos^2 Psi + C_t sin^2 Psi)."""
    p = presets.get("ecoli-complete")
    L, a, pitch = p.value("L") / 1e-6, p.value("helix_radius") / 1e-6, p.value("pitch") / 1e-6
    psi = math.atan(2 * math.pi * a / pitch)
    assert p.value("helix_angle") == pytest.approx(psi)
    gamma = p.value("gamma")
    Cn = -4 * math.pi * 0.13 / (1 - 0.5 * (1 - gamma) * math.sin(psi) ** 2)
    expected = L * a**2 * (Cn * math.cos(psi) ** 2 + gamma * Cn * math.sin(psi) ** 2)
    assert p.nondimensional().flagellum.K_F == pytest.approx(expected, rel=1e-9)
    # The filament coefficients invert eq:82b: the helix's own transverse drag is C_n' L.
    drag = rft.DragCoefficients(Cn, gamma * Cn)
    helix_f = rft.flagellum_constants(rft.helix(L, pitch, a), drag)
    assert helix_f.k_C == pytest.approx(p.nondimensional().flagellum.k_C, rel=1e-9)
    assert p.value("K_C") == pytest.approx(gamma * p.value("k_C"))


def test_ecoli_rft_is_a_pusher_of_the_right_magnitude() -> None:
    p = presets.get("ecoli-rft")
    f = p.nondimensional().flagellum
    # A left-handed normal filament pushes at omega0 > 0: the paper's sign K_T k_T > 0.
    assert f.K_T < 0 and f.K_T * f.k_T > 0
    # RFT propulsion is within a factor 2 of the 7.0e-16 N s the paper takes from Riley.
    assert 0.5 < p.value("K_T") / -7.0e-16 < 2.0
    assert all(p.entry(s).status == "derived" for s in presets.FLAGELLUM_SYMBOLS)
    nu = p.critical_frequencies("exact")
    assert nu["nu0T3"] < nu["nu0T"] < nu["nu0R"] < nu["nu0R3"]


@pytest.mark.parametrize("name", presets.names())
def test_every_preset_is_sourced_and_consistent(name: str) -> None:
    p = presets.get(name)
    assert p.name == name and p.description and p.assumptions
    for v in p.values:
        assert v.source.strip(), v.symbol
        assert v.status in ("measured", "estimate", "derived", "assumption")
    nd = p.nondimensional()
    assert nd.N == 4
    assert nd.kappa == pytest.approx(5.0)
    assert float(nd.body.C_D) == pytest.approx(-6 * math.pi)
    assert float(nd.body.C_R) == pytest.approx(-8 * math.pi)
    assert nd.flagellum.k_C == pytest.approx(p.value("k_C") / (1e-3 * 1e-6))
    d = p.as_dict()
    assert {v["symbol"] for v in d["values"]} >= set(presets.FLAGELLUM_SYMBOLS)
    # Every critical rate is real and positive (pushers): nothing is NaN.
    for model in ("paper", "exact"):
        assert all(v > 0 and math.isfinite(v) for v in p.critical_frequencies(model).values())


def test_presets_are_frozen_and_validated() -> None:
    p = presets.get("ecoli-paper")
    with pytest.raises(AttributeError):
        p.N = 5  # type: ignore[misc]
    with pytest.raises(ParameterError, match="unknown preset 'ecoli'"):
        presets.get("ecoli")
    with pytest.raises(ParameterError, match="k_F must be given in SI"):
        Value("k_F", -5e-19, "N s", "derived", "wrong unit")
    with pytest.raises(ParameterError, match="kappa must be given in SI"):
        Value("kappa", 5.0, "pN nm", "estimate", "a non-SI unit")
    with pytest.raises(ParameterError, match="must be finite"):
        Value("R", float("nan"), "m", "estimate", "x")
    with pytest.raises(ParameterError, match="has no value"):
        p.value("pitch")


def test_variant_rederives_what_depends_on_the_override():
    from nflag.physical import presets

    base = presets.get("ecoli-complete")
    half = presets.variant("ecoli-complete", gamma=0.5)
    # K_C = gamma k_C is derived again; k_C does not depend on gamma.
    assert half.value("K_C") == pytest.approx(0.5 * base.value("k_C"), rel=1e-15)
    assert half.value("k_C") == base.value("k_C")
    assert half.entry("gamma").status == "assumption" and not half.printed
    # The identity override reproduces the preset exactly.
    same = presets.variant("ecoli-complete", gamma=base.value("gamma"))
    assert same.critical_frequencies() == base.critical_frequencies()


@pytest.mark.parametrize(("kwargs", "match"), [
    (dict(gammma=0.5), "no value 'gammma'"),
    (dict(gamma=float("nan")), "gamma"),
])
def test_variant_refuses_bad_overrides(kwargs, match):
    from nflag.physical import presets
    from nflag.validation import ParameterError

    with pytest.raises(ParameterError, match=match):
        presets.variant("ecoli-complete", **kwargs)


def test_every_preset_has_its_own_plain_title():
    """The prose and the links name cells by their titles: one each, plain text."""
    titles = [presets.get(n).title for n in presets.names()]
    assert all(titles) and len(set(titles)) == len(titles)
    assert not any(c in t for t in titles for c in "*_$`")
    assert presets.variant("ecoli-paper", K_C=-1.0).title.startswith("a variant of ")
