"""The book's one rule for writing numbers (nflag.plot.numbers)."""

import numpy as np
import pytest

from nflag.plot.numbers import number_latex, number_text, unit_text


@pytest.mark.parametrize(("x", "digits", "unit", "text"), [
    (0.00123, 3, "", "0.00123"),             # 10^-3 <= |x| < 10^4: fixed
    (0.000123, 2, "", "1.2 × 10⁻⁴"),
    (2.5, 3, "", "2.50"),                      # trailing zeros are significant digits
    (-0.52, 2, "", "\u22120.52"),              # a true minus sign
    (12345.0, 3, "1/s", "1.23 × 10⁴\u202fs⁻¹"),
    (9.996, 3, "", "10.0"),                    # rounding carries into the next decade
    (99960.0, 3, "", "1.00 × 10⁵"),
    (37, 3, "", "37"),                         # integers exactly
    (np.int64(123456), 3, "", "123456"),
    (0.0, 3, "um", "0\u202fµm"),
    (5.0e-21, 2, "N m", "5.0 × 10⁻²¹\u202fN·m"),
])
def test_number_text(x, digits, unit, text):
    assert number_text(x, digits, unit) == text


def test_no_e_notation_anywhere_in_range():
    import re

    for x in np.geomspace(1e-30, 1e30, 301):
        for s in (number_text(x), number_text(-x), number_latex(x)):
            assert not re.search(r"\d[eE][-+]?\d", s), s


def test_latex_matches_text():
    assert number_latex(0.000123) == "1.23\\times10^{-4}"
    assert number_latex(-1234.0, 2) == "-1200"
    assert unit_text("m^2") == "m²"


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), "1.0", True, 1j])
def test_bad_numbers_refused(bad):
    with pytest.raises((TypeError, ValueError)):
        number_text(bad)


@pytest.mark.parametrize("x", [3, 0.5])
@pytest.mark.parametrize("digits", [0, -1, 2.0, True])
def test_bad_digits_refused_for_integers_too(x, digits):
    """An integer prints all its digits, but a wrong ``digits`` is still a caller's error."""
    for show in (number_text, number_latex):
        with pytest.raises(ValueError, match="digits must be a positive integer"):
            show(x, digits)


def test_the_docstring_examples_are_what_it_prints():
    assert "``\"1.20 × 10⁻⁴ s⁻¹\"``" in number_text.__doc__
    # The docstring spells the thin no-break space before the unit as a space.
    assert number_text(1.2e-4, 3, "1/s") == "1.20 × 10⁻⁴\u202fs⁻¹"
    assert number_text(-0.52, 2) == "−0.52" and number_text(37) == "37"
    assert "``1.20\\times10^{-4}``" in number_latex.__doc__
    assert number_latex(1.2e-4) == "1.20\\times10^{-4}" and number_latex(-0.52, 2) == "-0.52"


def test_numpy_integer_digits_are_integers():
    assert number_text(5, np.int64(3)) == "5" and number_text(0.123456, np.int64(2)) == "0.12"
    assert number_latex(0.123456, np.int32(3)) == "0.123"
