"""How a value is known: the one status vocabulary of the presets and the species table.

* ``"measured"``: an experimental value, from the cited work;
* ``"estimate"``: a literature or order-of-magnitude estimate, not a direct measurement of
  this quantity (a typical value quoted by a review, or the paper's own choice in its
  Discussion);
* ``"derived"``: computed from stated values by the formula the entry gives (from other
  values of a preset, or from numbers the cited work states);
* ``"assumption"``: a modelling choice that nobody measured (e.g. :math:`K_F = 0`).

The species table adds ``"not found"`` (:data:`nflag.physical.species.STATUSES`) for a
quantity with no value pinned to a published source.
"""

from __future__ import annotations

from typing import Literal, get_args

__all__ = ["SOURCED", "STATUSES", "Status"]

Status = Literal["measured", "estimate", "derived", "assumption"]
STATUSES: tuple[Status, ...] = get_args(Status)
#: The statuses that need a source (an assumption has none).
SOURCED: tuple[Status, ...] = ("measured", "estimate", "derived")
