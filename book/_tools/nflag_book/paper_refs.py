r"""Sphinx extension: the paper's own numbers for its labels, in prose.

In a chapter (or in glued MyST), ``eq. {paper}`eq:75``` renders as "eq. (31)", the
number the paper prints, with the LaTeX label kept as the hover title; the same role
names figures (``{paper}`fig_mostunst``` -> "Fig. 4"), sections ("Section IV",
"Appendix B") and theorems ("Theorem IV.1").  The table is :mod:`nflag.paper.numbering`,
read from the paper's source; an unknown label is an error, which fails the build
(Jupyter Book runs with ``-W``).
"""

from __future__ import annotations

from typing import Any

from docutils import nodes

from nflag.paper.numbering import name, source_name

__all__ = ["paper_role", "setup"]


def paper_role(role: str, rawtext: str, text: str, lineno: int, inliner: Any,
               options: dict | None = None, content: list | None = None):
    """The role ``{paper}`LABEL```: the paper's name for LABEL as an abbreviation node."""
    label = text.strip()
    try:
        shown = name(label)
    except KeyError:
        msg = inliner.reporter.error(
            f"{{paper}}: the paper has no label {label!r} (see nflag/paper/data/numbering.json)",
            line=lineno)
        return [inliner.problematic(rawtext, rawtext, msg)], [msg]
    node = nodes.abbreviation(shown, shown, explanation=source_name(label))
    node["classes"].append("paper-ref")
    return [node], []


def setup(app: Any) -> dict[str, Any]:
    app.add_role("paper", paper_role)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
