"""``python -m nflag.paper.ledger``: re-derive the ledger and store it for the book's pages."""

from __future__ import annotations

import collections
import time

from nflag.paper.ledger import snapshot


def main() -> None:
    start = time.perf_counter()
    recs = snapshot.write()
    counts = collections.Counter(r.verdict for r in recs)
    summary = ", ".join(f"{counts[v]} {v}" for v in ("verified", "verified-approx", "differs"))
    print(f"{len(recs)} entries ({summary}) in {time.perf_counter() - start:.1f} s "
          f"-> {snapshot.PATH}")


if __name__ == "__main__":
    main()
