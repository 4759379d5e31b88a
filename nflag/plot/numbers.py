r"""How the book writes a number: one rule for prose, tables, captions and evidence.

* ``digits`` significant digits, trailing zeros kept (2.50 means three digits);
* a power of ten as :math:`m \times 10^{n}` outside :math:`10^{-3} \le |x| < 10^{4}`, never
  e-notation;
* a true minus sign (U+2212), a thin no-break space before the unit, units in SI
  symbols (``"1/s"`` -> s⁻¹, ``"um"`` -> µm, ``"N m"`` -> N·m).

:func:`number_text` gives Unicode text (no MathJax needed, searchable);
:func:`number_latex` the same number inside math.  Integers print exactly.
"""

from __future__ import annotations

import math
import numbers
import re

from nflag._docs import shared_parameters

__all__ = ["number_latex", "number_text", "unit_text"]

_SUPERSCRIPT = str.maketrans("0123456789-+", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻⁺")
MINUS = "\u2212"
THIN_NBSP = "\u202f"
#: Unit spellings of code -> SI symbols.
_UNITS = {"um": "µm", "1/s": "s⁻¹", "rad/s": "rad s⁻¹", "Hz": "Hz", "N m": "N·m",
          "pN nm": "pN·nm", "Pa s": "Pa·s", "N s": "N·s", "N s/m": "N·s/m", "N s m": "N·s·m",
          "N m s": "N·m·s", "deg": "°", "percent": "%", "%": "%"}


def _check_digits(digits: object) -> None:
    if not (isinstance(digits, numbers.Integral) and not isinstance(digits, bool)
            and digits >= 1):
        raise ValueError(f"digits must be a positive integer, got {digits!r}")


def _check(x: object) -> float:
    if isinstance(x, bool) or not isinstance(x, numbers.Real):
        raise TypeError(f"a number to print must be real, got {x!r}")
    value = float(x)
    if not math.isfinite(value):
        raise ValueError(f"refusing to print {value} in the book")
    return value


def _parts(x: float, digits: int) -> tuple[str, int | None]:
    """(mantissa or fixed text, exponent or None), before signs are typeset."""
    if x == 0:
        return "0", None
    exponent = math.floor(math.log10(abs(x)))
    mantissa = round(x / 10.0**exponent, digits - 1)
    if abs(mantissa) >= 10:  # rounding carried into the next decade
        mantissa /= 10
        exponent += 1
    if -3 <= exponent <= 3:
        decimals = max(digits - 1 - exponent, 0)
        return f"{round(x, digits - 1 - exponent):.{decimals}f}", None
    return f"{mantissa:.{digits - 1}f}", exponent


def unit_text(unit: str) -> str:
    """A unit as SI symbols: ``"1/s"`` -> ``"s⁻¹"``, ``"m^2"`` -> ``"m²"``.

    Parameters
    ----------
    unit : str
        The code spelling: a spelling of the module's table (``"um"``, ``"1/s"``,
        ``"rad/s"``, ``"N m"``, ``"pN nm"``, ``"Pa s"``, ``"deg"``, ``"percent"``, ...),
        or any other text, in which each ``^n`` (an integer, possibly negative) becomes
        a superscript.

    Returns
    -------
    str
        The unit in SI symbols (``"µm"``, ``"s⁻¹"``, ``"N·m"``, ``"°"``, ``"%"``); other
        text is returned with its powers as superscripts and otherwise unchanged.
    """
    if unit in _UNITS:
        return _UNITS[unit]
    return re.sub(r"\^(-?\d+)", lambda m: m.group(1).translate(_SUPERSCRIPT), unit)


@shared_parameters("x:number", "digits:number")
def number_text(x: object, digits: int = 3, unit: str = "") -> str:
    r"""``x`` as text by the book's rule, e.g. ``"1.20 × 10⁻⁴ s⁻¹"``, ``"−0.52"``, ``"37"``.

    Parameters
    ----------
    %(x:number)s
    %(digits:number)s
    unit : str, optional
        Code spelling of the unit (``"1/s"``, ``"um"``, ``"N m"``), or empty (default).

    Returns
    -------
    str
        The number with a true minus sign (U+2212), in fixed notation for
        :math:`10^{-3} \le |x| < 10^{4}` (after rounding) and as ``m × 10ⁿ`` with a
        superscript exponent outside; then, for a non-empty ``unit``, a thin no-break
        space (U+202F) and the unit in SI symbols (:func:`unit_text`).  Zero is ``"0"``.

    Raises
    ------
    TypeError, ValueError
        For a non-real ``x``, NaN or infinity, or ``digits`` not an integer
        :math:`\ge 1`.
    """
    _check_digits(digits)  # also when x is an integer, which prints all its digits
    if isinstance(x, numbers.Integral) and not isinstance(x, bool):
        text = f"{int(x):d}"
    else:
        body, exponent = _parts(_check(x), digits)
        text = body if exponent is None else (
            f"{body} × 10{str(exponent).translate(_SUPERSCRIPT)}")
    text = text.replace("-", MINUS, 1) if text.startswith("-") else text
    if unit == "%":
        return text + THIN_NBSP + "%"
    return f"{text}{THIN_NBSP}{unit_text(unit)}" if unit else text


@shared_parameters("x:number", "digits:number")
def number_latex(x: object, digits: int = 3) -> str:
    r"""``x`` by the same rule as LaTeX for math: ``1.20\times10^{-4}``, ``-0.52``.

    Parameters
    ----------
    %(x:number)s
    %(digits:number)s

    Returns
    -------
    str
        LaTeX for math mode, without the ``$`` delimiters: fixed notation for
        :math:`10^{-3} \le |x| < 10^{4}` (after rounding), else ``m\times10^{n}``; the
        sign is an ASCII ``-``, which math mode sets as a minus.  Zero is ``"0"``.

    Raises
    ------
    TypeError, ValueError
        For a non-real ``x`` (a ``bool`` included), NaN or infinity, or ``digits`` not
        an integer :math:`\ge 1`.
    """
    _check_digits(digits)
    if isinstance(x, numbers.Integral) and not isinstance(x, bool):
        return f"{int(x):d}"
    body, exponent = _parts(_check(x), digits)
    return body if exponent is None else f"{body}\\times10^{{{exponent}}}"
