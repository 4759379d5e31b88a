"""The decided ledger, stored: what the book's pages read instead of re-deriving it.

Deriving the whole ledger takes several seconds, more than a page of the book may
spend; the pages therefore read :data:`PATH`, the rendered records of
:func:`nflag.paper.ledger.ledger`.  The file cannot go stale unnoticed: the test suite
re-derives every entry and fails unless the fresh records equal the stored ones (and the
verdicts equal its frozen table).  Regenerate it with ``python -m nflag.paper.ledger``.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

from nflag.paper.ledger.record import Record

__all__ = ["PATH", "dumps", "load", "matches", "write"]

PATH = Path(__file__).with_name("snapshot.json")


def dumps(recs: list[Record]) -> str:
    """The JSON text of a list of records (stable: sorted keys, one entry per record)."""
    import sympy as sp  # only to record its version: loading needs no SymPy

    doc = {"sympy": sp.__version__, "entries": [r.as_dict() for r in recs]}
    return json.dumps(doc, indent=1, sort_keys=True, ensure_ascii=False) + "\n"


def write(path: Path = PATH, recs: list[Record] | None = None) -> list[Record]:
    """Decide and render the ledger (unless ``recs`` are given) and store it at ``path``."""
    if recs is None:
        from nflag.paper.ledger.decide import ledger
        from nflag.paper.ledger.render import records

        recs = records(ledger())
    tmp = path.with_suffix(".tmp")
    tmp.write_text(dumps(recs), encoding="utf-8")
    tmp.replace(path)
    return recs


def load(path: Path = PATH) -> list[Record]:
    """The stored records, in the ledger's order.

    Parameters
    ----------
    path : pathlib.Path, optional
        A file written by :func:`write` (the JSON of :func:`dumps`); default
        :data:`PATH`, the ``snapshot.json`` shipped beside this module.  A
        :class:`~pathlib.Path` (its ``read_text`` is used), not a ``str``.

    Returns
    -------
    list of Record
        One :class:`~nflag.paper.ledger.record.Record` per ledger entry, in the order
        stored (the ledger's, which is the paper's), ``errata`` and ``used_in`` as
        tuples.  The SymPy version the file records is not compared with the running
        one.
    """
    doc = json.loads(path.read_text(encoding="utf-8"))
    return [Record.from_dict(d) for d in doc["entries"]]


def matches(a: Record, b: Record, rel: float = 1e-9) -> bool:
    """Whether two records agree (residuals to ``rel``; everything else exactly).

    Parameters
    ----------
    a, b : Record
        Two records of one entry, e.g. a fresh one
        (:func:`~nflag.paper.ledger.render.record`) and the stored one (:func:`load`).
    rel : float, optional
        Relative tolerance on the ``residual`` fields (:func:`math.isclose`, with an
        absolute tolerance of 1e-300; default 1e-9).

    Returns
    -------
    bool
        True if both residuals are ``None`` or both are numbers equal to within
        ``rel``, and every other field is equal (a list and a tuple of the same items count as
        equal, as JSON stores tuples as lists).
    """
    da, db = a.as_dict(), b.as_dict()
    ra, rb = da.pop("residual"), db.pop("residual")
    if (ra is None) != (rb is None):
        return False
    close = ra is None or math.isclose(ra, rb, rel_tol=rel, abs_tol=1e-300)
    return close and _same(da, db)


def _same(a: dict[str, Any], b: dict[str, Any]) -> bool:
    return {k: (tuple(v) if isinstance(v, list) else v) for k, v in a.items()} == {
        k: (tuple(v) if isinstance(v, list) else v) for k, v in b.items()}
