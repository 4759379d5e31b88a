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

    The signature shown by :func:`inspect.signature` (and the annotations) are
    ``source``'s with the body's return annotation.  The docstring is the body's, with
    ``source``'s ``Parameters`` entries in the order of the signature (an entry of the
    body's own ``Parameters`` section replaces ``source``'s of the same name: a stage
    that accepts less, such as scalars only) and, if the body has none, ``source``'s
    ``Raises`` section: the stage raises what ``source`` raises.

    Raises
    ------
    ValueError
        If ``source`` has no ``Parameters`` section, the body documents a parameter
        that ``source`` does not take, or a parameter is documented by neither.
    """
    signature = inspect.signature(source)

    def decorate(step: Callable[[R, Mapping[str, Any]], S]) -> Callable[P, S]:
        @functools.wraps(step)
        def derived(*args: P.args, **kwargs: P.kwargs) -> S:
            try:
                bound = signature.bind(*args, **kwargs)
            except TypeError as exc:  # as Python words it, with the caller's name
                raise TypeError(f"{step.__name__}() {exc}") from None
            bound.apply_defaults()
            return step(source(*bound.args, **bound.kwargs), bound.arguments)

        # The signature callers use is source's: inspect must not unwrap to the body's.
        del derived.__wrapped__
        returns = inspect.signature(step).return_annotation
        derived.__signature__ = signature.replace(return_annotation=returns)  # type: ignore[attr-defined]
        derived.__annotations__ = {
            **{k: v for k, v in source.__annotations__.items() if k != "return"},
            **({"return": returns} if returns is not inspect.Signature.empty else {}),
        }
        if source.__doc__ is not None:  # None under python -OO
            derived.__doc__ = _merged_doc(step, source, list(signature.parameters))
        return derived

    return decorate


def _sections(doc: str) -> list[tuple[str, int, int]]:
    """``(title, heading start, body start)`` of each numpydoc section of ``doc``."""
    return [(m["title"], m.start(), m.end()) for m in _HEADING.finditer(doc)]


def _section(doc: str, title: str) -> tuple[int, int] | None:
    """The span of the whole section ``title`` of ``doc`` (heading to next heading)."""
    sections = _sections(doc)
    for i, (name, start, _) in enumerate(sections):
        if name == title:
            return start, sections[i + 1][1] if i + 1 < len(sections) else len(doc)
    return None


def _parameter_entries(doc: str) -> tuple[dict[str, str], str | None, tuple[int, int] | None]:
    """The ``Parameters`` entries of ``doc`` by name (dedented; ``a, b : float`` under
    both names), the section's indent and its span, or ``({}, None, None)``."""
    span = _section(doc, "Parameters")
    if span is None:
        return {}, None, None
    heading = _HEADING.match(doc, span[0])
    assert heading is not None
    entries: dict[str, str] = {}
    names: list[str] = []
    for line in textwrap.dedent(doc[heading.end():span[1]]).rstrip().splitlines():
        if line and not line[0].isspace():
            names = [n.strip().lstrip("*") for n in line.split(" : ")[0].split(",")]
            for name in names:
                entries[name] = line
        else:
            for name in names:
                entries[name] += "\n" + line
    return entries, heading["indent"], span


#: Sections that numpydoc places after ``Raises``: a merged ``Raises`` goes before them.
_AFTER_RAISES = ("Warns", "Warnings", "See Also", "Notes", "References", "Examples")


def _merged_doc(step: Callable, source: Callable, order: list[str]) -> str:
    source_doc = source.__doc__ or ""
    inherited, indent, _ = _parameter_entries(source_doc)
    if indent is None:
        raise ValueError(f"{source.__qualname__} has no Parameters section to share")
    doc = (step.__doc__ or "").rstrip() + "\n" + indent
    own, own_indent, span = _parameter_entries(doc)
    unknown = set(own) - set(order)
    if unknown:
        raise ValueError(f"{step.__qualname__} documents {sorted(unknown)}, which "
                         f"{source.__qualname__} does not take")
    entries = {**inherited, **own}
    missing = [n for n in order if n not in entries]
    if missing:
        raise ValueError(f"{step.__qualname__}: no entry for {missing} in the Parameters "
                         f"of {source.__qualname__} or its own")
    # One entry per block ("a, b : float" stands once), in the order of the signature.
    body = "\n".join(dict.fromkeys(entries[n].rstrip() for n in order))
    sections = _sections(doc)
    if span is None:  # before the body's first section, or at its end
        at = sections[0][1] if sections else len(doc) - len(indent)
        span, own_indent = (at, at), indent
        if not sections and doc.strip():
            doc = doc[:at] + "\n"
            span = (at + 1, at + 1)
    block = textwrap.indent(f"Parameters\n----------\n{body}\n", own_indent or "")
    doc = doc[: span[0]] + block + "\n" + doc[span[1]:]
    raises = _section(source_doc, "Raises")
    if raises is not None and _section(doc, "Raises") is None:
        text = textwrap.indent(textwrap.dedent(source_doc[raises[0]:raises[1]]).strip(), indent)
        later = [start for title, start, _ in _sections(doc) if title in _AFTER_RAISES]
        at = later[0] if later else len(doc.rstrip()) + 1
        doc = doc[:at].rstrip() + "\n\n" + text + "\n\n" + (doc[at:] if later else indent)
    return doc.lstrip("\n") if not (step.__doc__ or "").strip() else doc
