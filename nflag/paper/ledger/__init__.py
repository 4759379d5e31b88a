"""The equation ledger: every printed equation from eq:75 on, re-derived symbolically.

Three layers:

* :mod:`nflag.paper.ledger.symbolic` derives, with SymPy, the linearised balance of Section
  2 from the model alone (flagellum tensors of eq:90a1, the frames of eq:90a0, the
  balances eq:m04, eq:10, eq:20), for a given N with exact trigonometric values or for
  a symbolic N through polygon sums;
* :mod:`nflag.paper.ledger.printed` holds the paper's printed forms, typed once from its LaTeX;
* :mod:`nflag.paper.ledger.entries` pairs them, one :class:`~nflag.paper.ledger.entries.Entry` per
  printed equation (or named quantity).

:func:`ledger` decides every entry (:func:`verify`) and returns one :class:`Result` each,
with one of three verdicts:

* ``"verified"``: the printed form equals the derivation within the section's model
  (e.g. :math:`k_D = 0` in Sections 3-4);
* ``"verified-approx"``: it equals the derivation only under a named approximation
  (:data:`~nflag.paper.ledger.approximations.APPROXIMATIONS`), which the entry states;
* ``"differs"``: it equals neither; the entry then carries the simplest correct form,
  itself checked against the derivation, and the key of the erratum that records it.

and the method that decided: ``"symbolic"`` (the difference brought to a canonical form
that is zero, or provably nonzero) or ``"mpmath"`` (SymPy could not settle it and a
50-digit evaluation at random admissible parameters did; see :mod:`nflag.paper.ledger.check`).

For chapter authors: every entry has a stable anchor ``ledger-<key>`` on the
Verification page (``{ref}`ledger-eq-151c``` in a chapter), and every erratum an anchor
``erratum-<key>`` on the Errata page.  To have the Verification table link back to a
chapter that uses an equation, add the chapter id to the entry's ``used_in``.
"""

from __future__ import annotations

from nflag._lazy import attributes

# Imported on first use: the pages that show the stored ledger (snapshot, page) need
# neither SymPy nor the derivations, and a chapter's cache key lists what it imported.
_API = {
    "APPROXIMATIONS": "approximations",
    "Entry": "entries",
    "all_entries": "entries",
    "VERDICTS": "decide",
    "LedgerError": "decide",
    "Result": "decide",
    "ledger": "decide",
    "verify": "decide",
}
__all__ = sorted(_API)
__getattr__, __dir__ = attributes(__name__, _API)
