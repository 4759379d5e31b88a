r"""The comparisons of Section IV's pairs as the reader sees them: MyST markdown.

Built from :mod:`nflag.paper.pair_comparison`; equations by the numbers the paper prints
(:func:`nflag.paper.numbering.name`), printed and verified forms generated from the
ledger (:func:`nflag.paper.pair_comparison.pair_latex`), numbers by the book's one rule
(:mod:`nflag.plot.numbers`).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from nflag._docs import shared_parameters
from nflag.paper.numbering import name
from nflag.paper.pair_comparison import PairCheck, pair_latex, phi_sign
from nflag.plot.agreement import ROUND_OFF
from nflag.plot.numbers import number_text
from nflag.validation import ParameterError

__all__ = ["difference_text", "display", "pair_checks_markdown", "pair_forms_markdown",
           "phi_sign_markdown"]

#: The rigid-body unknown and angle rate of each pair, as the paper writes them.
UNKNOWNS = {"Tx": r"$U_x$, $\dot{\tilde\theta}_1$", "Rx": r"$\Omega_x$, $\dot{\tilde\phi}_1$",
            "Tz": r"$U_z$, $\dot{\tilde\phi}_3$", "Rz": r"$\Omega_z$, $\dot{\tilde\theta}_3$"}

_SIGN_WORDS = {"+z": r"$+z$ (as in the model)", "-z": r"$-z$", "either": "either (no $\\phi$)",
               "neither": "neither"}


def difference_text(x: float) -> str:
    """A relative difference in a table cell: ``"round-off"`` below
    :data:`nflag.plot.agreement.ROUND_OFF`, else two significant digits."""
    if not x >= 0:
        raise ParameterError(f"a difference must be >= 0, got {x!r}")
    return "round-off" if x < ROUND_OFF else number_text(float(x), 2)


def display(equation: str) -> str:
    r"""A matrix equation :math:`\mathsf M x = \mathsf b` as a display over two lines,
    :math:`\mathsf M x` and :math:`= \mathsf b`, so that it fits a phone's width.

    Parameters
    ----------
    equation : str
        LaTeX of the equation without math delimiters, its sides separated by
        ``" = "`` (spaces included), as :func:`nflag.paper.pair_comparison.pair_latex`
        writes it.

    Returns
    -------
    str
        Markdown display math between ``$$`` lines: an ``aligned`` environment with the
        left-hand side on the first line and ``\qquad =`` and the right-hand side on the
        second, split at the first ``" = "``; an equation without one is displayed on a
        single line, unchanged.
    """
    lhs, sep, rhs = equation.partition(" = ")
    if not sep:
        return f"$$\n{equation}\n$$"
    return f"$$\n\\begin{{aligned}}\n&{lhs} \\\\\n&\\qquad = {rhs}\n\\end{{aligned}}\n$$"


def pair_forms_markdown(labels: Iterable[str]) -> str:
    r"""Each pair as printed and, where the print is wrong, as verified: a list, one item
    per pair, its equations displayed (they are too wide for a table cell).

    Parameters
    ----------
    labels : iterable of str
        The paper's labels of Section IV pairs (``"eq:130a"`` ... ``"eq:132b"``,
        ``"eq:151a"`` ... ``"eq:152b"``), e.g. the ``label`` of each
        :class:`~nflag.paper.pair_comparison.PairCheck`; the items keep their order.

    Returns
    -------
    str
        A markdown list, one item per label: ``Eq. (56), printed and verified:``
        followed by the printed equation (:func:`display`) where the print is right,
        else ``Eq. (57), printed:`` with the printed equation and ``verified:`` with the
        verified one; the forms are generated from the ledger
        (:func:`~nflag.paper.pair_comparison.pair_latex`), the numbers as printed
        (:func:`nflag.paper.numbering.name`).

    Raises
    ------
    ParameterError
        If a label is not one of the pairs of Section IV.
    """
    items = []
    for label in labels:
        printed, verified = pair_latex(label)
        head = f"* Eq. {name(label)}, printed"
        shown = [display(t).replace("\n", "\n  ") for t in (printed, verified) if t]
        if verified is None:
            items.append(f"{head} and verified:\n\n  {shown[0]}")
        else:
            items.append(f"{head}:\n\n  {shown[0]}\n\n  verified:\n\n  {shown[1]}")
    return "\n".join(items)


@shared_parameters("raises:difference")
def pair_checks_markdown(checks: Mapping[str, PairCheck]) -> str:
    r"""One row per printed pair: its unknowns, its difference from the first-principles
    pair with :math:`\phi` towards :math:`+z` and towards :math:`-z`, and the growth rate
    it implies against the first-principles one (s⁻¹).

    Parameters
    ----------
    checks : mapping of str to PairCheck
        The comparisons of :func:`nflag.paper.pair_comparison.check_pairs`, keyed by
        pair (``"Tx"``, ``"Rx"``, ``"Tz"``, ``"Rz"``: the keys of :data:`UNKNOWNS`).

    Returns
    -------
    str
        A markdown table, one row per check in the mapping's order: the printed
        equation number, the pair's unknowns, the two differences
        (:func:`difference_text`: ``"round-off"`` or two significant digits) and the
        printed and first-principles growth rates to three significant digits.  The
        rates are shown as computed, in the inverse time unit of the ``kappa`` and
        ``omega0`` given to ``check_pairs``; the header's s⁻¹ holds for the time unit
        1 s of the book's cells.

    Raises
    ------
    KeyError
        For a key that is not a pair.
    %(raises:difference)s
    """
    rows = ["| eq. | unknowns | difference | with $\\phi$ reversed "
            "| growth rate (s⁻¹), printed / first principles |",
            "|---|---|---:|---:|---:|"]
    for key, c in checks.items():
        rows.append(f"| {name(c.label)} | {UNKNOWNS[key]} | {difference_text(c.difference)} | "
                    f"{difference_text(c.difference_reversed)} | "
                    f"{number_text(c.printed_rate, 3)} / {number_text(c.rate, 3)} |")
    return "\n".join(rows)


@shared_parameters("raises:difference")
def phi_sign_markdown(rows: Iterable[tuple[str, float, float]]) -> str:
    r"""The sign of :math:`\phi` each printed equation is written for: rows
    ``(label, difference, difference_reversed)`` (:func:`nflag.paper.pair_comparison.phi_sign`).

    Parameters
    ----------
    rows : iterable of tuple of (str, float, float)
        For each printed equation its label in the paper's source (``"eq:130a"``,
        ``"eq:131a"``, ...) and its differences from the first-principles form with
        :math:`\phi` towards :math:`+z` (as in the model) and towards :math:`-z`: the
        ``difference`` and ``difference_reversed`` of a
        :class:`~nflag.paper.pair_comparison.PairCheck` or a value of
        :func:`~nflag.paper.pair_comparison.reduced_differences`; non-negative.

    Returns
    -------
    str
        A markdown table, one row per item in order: the printed equation number, the
        sign of :math:`\phi` it is written for (``phi_sign`` at its default tolerance
        :data:`~nflag.paper.pair_comparison.SIGN_TOLERANCE`: :math:`+z`, :math:`-z`,
        either or neither) and the two differences (:func:`difference_text`).

    Raises
    ------
    KeyError
        For a label the paper does not have.
    %(raises:difference)s
    """
    out = ["| equation | $\\phi$ measured towards | difference, $+z$ | difference, $-z$ |",
           "|---|---|---:|---:|"]
    for label, m, mr in rows:
        out.append(f"| {name(label)} | {_SIGN_WORDS[phi_sign(m, mr)]} | {difference_text(m)} | "
                   f"{difference_text(mr)} |")
    return "\n".join(out)
