"""The wall resistances against the exact series and the asymptotics (nflag.physical.wall)."""

import math

import numpy as np
import pytest

from nflag.compare import relative_error
from nflag.constants import BodyDrag
from nflag.physical import wall
from nflag.validation import ParameterError

FACTORS = (wall.normal_translation, wall.parallel_translation, wall.parallel_rotation,
           wall.normal_rotation)


def _brenner_direct(alpha: float, n_terms: int = 80) -> float:
    """Brenner's eq. (2.19) summed term by term as printed (no rewriting): an
    independent transcription, good at moderate gaps where nothing cancels."""
    total = 0.0
    for n in range(1, n_terms):
        top = 2 * math.sinh((2 * n + 1) * alpha) + (2 * n + 1) * math.sinh(2 * alpha)
        bottom = 4 * math.sinh((n + 0.5) * alpha) ** 2 - ((2 * n + 1) * math.sinh(alpha)) ** 2
        total += n * (n + 1) / ((2 * n - 1) * (2 * n + 3)) * (top / bottom - 1)
    return 4 / 3 * math.sinh(alpha) * total


@pytest.mark.parametrize("h", [1.2, 1.5430806348, 3.0, 10.0])
def test_brenner_series_matches_a_direct_transcription(h):
    alpha = math.acosh(h)
    assert relative_error(wall.normal_translation(h - 1.0), _brenner_direct(alpha)) < 1e-12


def test_normal_translation_lubrication_to_its_order():
    # f = 1/eps + (1/5) ln(1/eps) + O(1): the remainder is bounded and converges.
    e = np.array([1e-2, 1e-3, 1e-4, 1e-5, 1e-6])
    rest = wall.normal_translation(e) - wall.normal_translation(e, "lubrication")
    assert np.all(np.abs(rest) < 1.0)
    assert abs(rest[-1] - rest[-2]) < 1e-4 * abs(rest[-1])
    # Without the log term the remainder would grow like ln(1/eps).
    assert abs((rest[-1] + 0.2 * math.log(1e-6)) - (rest[0] + 0.2 * math.log(1e-2))) > 1.0


@pytest.mark.parametrize("fun", [wall.normal_translation, wall.normal_rotation])
@pytest.mark.parametrize("gap", [3.0, 10.0, 100.0])
def test_exact_series_meet_the_reflections_to_their_order(fun, gap):
    x = 1 / (1 + gap)
    # Normal translation: Lorentz's form is exact to O(x^3), error O(x^4);
    # normal rotation: [1 - x^3/8]^-1 is exact to O(x^5) (Swan & Brady's mobility).
    order = 4 if fun is wall.normal_translation else 6
    assert relative_error(fun(gap), fun(gap, "reflections")) < 2 * x**order


def test_normal_rotation_at_contact_is_zeta3():
    contact = wall.normal_rotation(1e-9, "lubrication")
    assert relative_error(wall.normal_rotation(1e-9), contact) < 1e-6
    assert abs(wall.normal_rotation(1e-9, "lubrication") - 1.2020569031595942) < 1e-12


@pytest.mark.parametrize("name", list(wall.COEFFICIENTS))
def test_matched_forms_are_continuous_and_agree_in_their_overlap(name):
    em = wall.matching_gap(name)
    fun = getattr(wall, name)
    assert 0.01 < em < 0.5
    below, above = fun(em * (1 - 1e-9)), fun(em * (1 + 1e-9))
    assert abs(below - above) < 1e-6 * abs(below)
    # Over a factor sqrt(2) either side the two asymptotics stay within 10 % of the
    # larger drag (the accuracy the matched form claims there; no exact values found).
    scale = 1.0 if name == "rotation_coupling" else fun(em)
    for e in (em / math.sqrt(2), em * math.sqrt(2)):
        near, far = fun(e, "lubrication"), fun(e, "reflections")
        assert abs(near - far) < 0.1 * scale


@pytest.mark.parametrize("fun", FACTORS)
def test_monotone_and_bulk_limit(fun):
    e = np.logspace(-8, 3, 300)
    f = fun(e)
    assert np.all(np.diff(f) < 0)
    assert abs(f[-1] - 1) < 2 / (1 + e[-1])  # the slowest approach: (9/8) R/h
    assert np.all(f > 1)


def test_coupling_positive_decreasing_and_vanishing():
    e = np.logspace(-8, 3, 300)
    c = wall.rotation_coupling(e)
    assert np.all(c > 0) and np.all(np.diff(c) < 0) and c[-1] < 1e-10


@pytest.mark.parametrize("gap", [1e-8, 1e-4, 0.05, 1.0, 1e3])
def test_wall_body_is_a_symmetric_negative_definite_resistance(gap):
    body = wall.wall_body(gap)
    R = body.resistance
    assert np.array_equal(R, R.T)
    assert np.linalg.eigvalsh(R).max() < 0
    assert body.coupled
    # Force from rotation and torque from translation are transposes (reciprocity).
    assert R[0, 4] == R[4, 0] > 0


def test_wall_body_bulk_limit():
    far = wall.wall_body(1e4).resistance
    assert relative_error(far, BodyDrag().resistance) < 1e-4


@pytest.mark.parametrize("bad", [0.0, -1.0, math.nan, 1e-12])
def test_bad_gap(bad):
    with pytest.raises(ParameterError, match="gap"):
        wall.normal_translation(bad)


def test_bad_model_and_height():
    with pytest.raises(ParameterError, match="model"):
        wall.parallel_rotation(0.1, "exact")
    with pytest.raises(ParameterError, match="h_over_R"):
        wall.gap_from_height(0.5)
    assert wall.gap_from_height(3.0) == 2.0


def test_body_coupling_validation():
    with pytest.raises(ParameterError, match="negative definite"):
        BodyDrag(C_C=((0.0, 50.0, 0.0), (-50.0, 0.0, 0.0), (0.0, 0.0, 0.0)))
    with pytest.raises(ParameterError, match="3x3"):
        BodyDrag(C_C=((1.0, 2.0),))
    assert not BodyDrag().coupled and hash(wall.wall_body(0.1)) is not None



# Goldman, Cox & Brenner (1967), eqs. (2.65) and (3.13), as transcribed in
# mobilities/selfMobilityGoldman.py of RigidMultiblobsWall (module docstring): the slope
# of -ln(eps) and the constant of each near-wall form.
PUBLISHED = {"parallel_translation": (8 / 15, 0.9588), "parallel_rotation": (2 / 5, 0.3817),
             "rotation_coupling": (1 / 10, -0.1895)}


@pytest.mark.parametrize("name", sorted(PUBLISHED))
def test_the_near_wall_forms_are_the_published_ones_in_code_and_docs(name):
    import re

    slope, const = PUBLISHED[name]
    gaps = np.array([1e-4, 1e-3, 1e-2])
    expected = -slope * np.log(gaps) + const
    assert relative_error(getattr(wall, name)(gaps, model="lubrication"), expected) < 1e-15
    # The function's and the module's docstrings show the same form.
    form = re.compile(r"-\\tfrac\{(\d+)\}\{(\d+)\}\\ln\\epsilon ([+-]) ([0-9.]+)")
    for doc in (getattr(wall, name).__doc__, wall.__doc__):
        shown = [(int(a) / int(b), float(c) * (1 if sign == "+" else -1))
                 for a, b, sign, c in form.findall(doc)]
        assert any(abs(sl - slope) < 1e-15 and abs(c - const) < 1e-15 for sl, c in shown), \
            (name, shown)


def test_the_published_coupling_constants_are_reciprocal():
    # GCB give the coupling twice: the torque on a translating sphere (8 pi mu R^2 c U,
    # c ~ -ln(eps)/10 - 0.1895) and the force on a rotating one, 6 pi mu R^2
    # (-2/15 ln eps - 0.2526) Omega (their eq. 3.13, module docstring).  Reciprocity makes
    # them one coefficient: equal to the four digits published.
    slope, const = wall.COEFFICIENTS["rotation_coupling"]
    assert 6 * (2 / 15) == pytest.approx(8 * slope, rel=1e-15)
    assert 6 * 0.2526 == pytest.approx(-8 * const, rel=5e-4)
