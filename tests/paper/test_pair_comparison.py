"""Section IV's printed pairs against the first-principles system (nflag.paper.pair_comparison)
and their tables (nflag.paper.pair_tables): the verdicts the chapter states, checked
independently of its glue."""

from __future__ import annotations

import math

import numpy as np
import pytest

from nflag.paper.pair_comparison import (
    adapted_system,
    check_pairs,
    pair_difference,
    pair_latex,
    phi_sign,
    reduced_differences,
)
from nflag.paper.pair_tables import difference_text, pair_checks_markdown, pair_forms_markdown
from nflag.paper.polygon_blocks import Pair, verified_pairs
from nflag.physical import presets
from nflag.validation import ParameterError


@pytest.fixture(scope="module")
def cell():
    cp = presets.get("ecoli-complete").nondimensional()
    f = cp.flagellum.replace(k_D=0.0)
    return f, cp.kappa, 2 * math.pi * 2.0 * cp.scales.time, cp.body


@pytest.mark.parametrize("N", [3, 5, 8])
def test_verified_pairs_are_the_first_principles_ones(cell, N):
    # two derivations: the hand-typed verified pairs and the transformed linear system
    f, kappa, omega0, body = cell
    system = adapted_system(N, f, kappa, omega0, body)
    from nflag.paper.polygon_blocks import pair

    for name, p in verified_pairs(N, f, kappa, omega0, body).items():
        assert pair_difference(p, pair(system, name)) < 1e-10


def test_verdicts_of_section_iv(cell):
    f, kappa, omega0, body = cell
    three = check_pairs(3, f, kappa, omega0, body, adapted_system(3, f, kappa, omega0, body))
    five = check_pairs(5, f, kappa, omega0, body, adapted_system(5, f, kappa, omega0, body))
    sign3 = {k: phi_sign(c.difference, c.difference_reversed) for k, c in three.items()}
    sign5 = {k: phi_sign(c.difference, c.difference_reversed) for k, c in five.items()}
    # eq:130a right, the other three N = 3 pairs wrong beyond a sign (the errata)
    assert sign3 == {"Tx": "either", "Rx": "neither", "Tz": "neither", "Rz": "neither"}
    # eq:151b written for phi towards +z, eq:152a-b for phi towards -z
    assert sign5 == {"Tx": "either", "Rx": "+z", "Tz": "-z", "Rz": "-z"}
    # a wrong pair implies a negative growth rate for pushers; the right ones agree
    assert all(three[k].printed_rate < 0 < three[k].rate for k in ("Rx", "Tz", "Rz"))
    assert all(math.isclose(c.printed_rate, c.rate, rel_tol=1e-10) for c in five.values())
    # the x pairs couple to each other only through C_C1 = (N/2) K_T (Eq:ch03a)
    assert three["Tx"].outside_coupling > 0 and three["Tz"].outside_coupling < 1e-12


def test_reduced_matrices_use_the_reversed_phi(cell):
    f, kappa, omega0, body = cell
    for N in (3, 4, 7):
        d = reduced_differences(N, f, kappa, omega0, body)
        for m, mr in d.values():
            assert m > 1 and mr < 1e-12


def test_pair_latex_from_the_ledger():
    printed, verified = pair_latex("eq:130b")
    assert verified is not None and printed != verified
    # the verified pair differs from the print only in the signs of its off-diagonal
    flip = {"- \\frac{\\sqrt{3}": "\\frac{\\sqrt{3}", "\\\\- \\sqrt{3}": "\\\\\\sqrt{3}"}
    matrix = printed.split(" = ")[0]
    for a, b in flip.items():
        matrix = matrix.replace(a, b, 1)
    assert verified == matrix + " = " + printed.split(" = ")[1]
    assert pair_latex("eq:151a")[1] is None
    with pytest.raises(ParameterError, match="label"):
        pair_latex("eq:75")


def test_tables_show_paper_numbers_and_no_e_notation(cell):
    f, kappa, omega0, body = cell
    checks = check_pairs(3, f, kappa, omega0, body, adapted_system(3, f, kappa, omega0, body))
    text = pair_checks_markdown(checks) + pair_forms_markdown(c.label for c in checks.values())
    assert "(57)" in text and "eq:" not in text and "e-" not in text
    assert difference_text(0.0) == "round-off" and difference_text(0.6) == "0.60"
    with pytest.raises(ParameterError):
        difference_text(float("nan"))


def test_pair_difference_is_symmetric():
    a = Pair(np.eye(2), np.ones((2, 2)), 0.0)
    b = Pair(2 * np.eye(2), np.ones((2, 2)), 0.0)
    assert pair_difference(a, b) == pair_difference(b, a) == 0.5


def test_display_splits_a_matrix_equation_at_its_equals_sign():
    from nflag.paper.pair_tables import display

    text = display("M x = b")
    assert text.startswith("$$") and "&M x \\\\" in text and "&\\qquad = b" in text
    assert display("a + b") == "$$\na + b\n$$"


def test_check_pairs_takes_constants_as_a_mapping_and_refuses_another_cell(cell):
    f, kappa, omega0, body = cell
    system = adapted_system(4, f, kappa, omega0, body)
    as_objects = check_pairs(4, f, kappa, omega0, body, system)
    as_mapping = check_pairs(4, f.as_dict(), kappa, omega0, body, system)
    assert as_mapping == as_objects
    with pytest.raises(ParameterError, match=r"system must be the cell's with N = 3"):
        check_pairs(3, f, kappa, omega0, body, system)
