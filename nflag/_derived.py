r"""One home for a parameter list that a chain of computations shares.

The polygon's analytic route builds its results in stages: the :math:`4\times4` block
systems, the :math:`2\times2` reduced matrices :math:`J_j` from them, the spectrum from
those.  Each stage is a public function of the *cell's* parameters, not of the stage
before it, so that a chapter asks for what it wants in one call.  Written out, every
stage would repeat the first one's signature, its validation and its ``Parameters``
section; :func:`computed_from` keeps all three in the first stage alone.
"""

from __future__ import annotations

import functools
import inspect
import re
import textwrap
from collections.abc import Callable, Mapping
from typing import Any, ParamSpec, TypeVar

__all__ = ["computed_from"]

P = ParamSpec("P")
R = TypeVar("R")
S = TypeVar("S")

#: A numpydoc section heading: its title line and the dashed line under it.
_HEADING = re.compile(r"^(?P<indent>[ ]*)(?P<title>[A-Z][A-Za-z ]*)\n(?P=indent)-{3,}\n", re.M)


def computed_from(
    source: Callable[P, R],
) -> Callable[[Callable[[R, Mapping[str, Any]], S]], Callable[P, S]]:
    r"""Decorator: a function of ``source``'s result that takes ``source``'s parameters.

    ``@computed_from(block_systems)`` on ``def reduced_matrices(blocks, inputs)`` makes
    ``reduced_matrices(N, flagellum, kappa, omega0, body=None, *, couplings=True)``:
    it calls ``block_systems`` with those arguments (which validates them) and returns
    ``reduced_matrices``'s body applied to the result and to the arguments by name,
    defaults filled in.

    The signature shown by :func:`inspect.signature` is ``source``'s with the body's
    return annotation.  The docstring is the body's, with ``source``'s ``Parameters``
    entries in the order of the signature; an entry of the body's own ``Parameters``
    section replaces ``source``'s of the same name (a stage that accepts less, such as
    scalars only).

    Raises
    ------
    ValueError
        If ``source`` has no ``Parameters`` section, or the body documents a parameter
        that ``source`` does not take.
    """
    signature = inspect.signature(source)

    def decorate(step: Callable[[R, Mapping[str, Any]], S]) -> Callable[P, S]:
        @functools.wraps(step)
        def derived(*args: P.args, **kwargs: P.kwargs) -> S:
            bound = signature.bind(*args, **kwargs)
            bound.apply_defaults()
            return step(source(*bound.args, **bound.kwargs), bound.arguments)

        # The signature callers use is source's: inspect must not unwrap to the body's.
        del derived.__wrapped__
        returns = inspect.signature(step).return_annotation
        derived.__signature__ = signature.replace(return_annotation=returns)  # type: ignore[attr-defined]
        if source.__doc__ is not None:  # None under python -OO
            derived.__doc__ = _merged_doc(step, source, list(signature.parameters))
        return derived

    return decorate


def _sections(doc: str) -> list[tuple[str, int, int]]:
    """``(title, heading start, body start)`` of each numpydoc section of ``doc``."""
    return [(m["title"], m.start(), m.end()) for m in _HEADING.finditer(doc)]


def _parameter_entries(doc: str) -> tuple[dict[str, str], str | None, tuple[int, int] | None]:
    """The ``Parameters`` entries of ``doc`` by name (dedented), the section's indent
    and the span of the whole section, or ``({}, None, None)`` if it has none."""
    sections = _sections(doc)
    for i, (title, start, body) in enumerate(sections):
        if title != "Parameters":
            continue
        end = sections[i + 1][1] if i + 1 < len(sections) else len(doc)
        indent = _HEADING.match(doc, start)["indent"]  # type: ignore[index]
        entries: dict[str, str] = {}
        name = None
        for line in textwrap.dedent(doc[body:end]).rstrip().splitlines():
            if line and not line[0].isspace():
                name = line.split(" : ")[0].strip().lstrip("*")
                entries[name] = line
            elif name is not None:
                entries[name] += "\n" + line
        return entries, indent, (start, end)
    return {}, None, None


def _merged_doc(step: Callable, source: Callable, order: list[str]) -> str:
    inherited, indent, _ = _parameter_entries(source.__doc__ or "")
    if indent is None:
        raise ValueError(f"{source.__qualname__} has no Parameters section to share")
    doc = step.__doc__ or ""
    own, own_indent, span = _parameter_entries(doc)
    unknown = set(own) - set(order)
    if unknown:
        raise ValueError(f"{step.__qualname__} documents {sorted(unknown)}, which "
                         f"{source.__qualname__} does not take")
    entries = {**inherited, **own}
    body = "\n".join(entries[n].rstrip() for n in order if n in entries)
    sections = _sections(doc)
    if span is None and not sections:  # a summary only: the section goes at the end
        return doc.rstrip() + "\n\n" + textwrap.indent(f"Parameters\n----------\n{body}\n", indent)
    if span is None:  # before the body's first section
        span = (sections[0][1], sections[0][1])
        own_indent = _HEADING.match(doc, span[0])["indent"]  # type: ignore[index]
    block = textwrap.indent(f"Parameters\n----------\n{body}\n", own_indent)
    return doc[: span[0]] + block + "\n" + doc[span[1]:]
