"""The package's shape: the two routes (``nflag.model``, first principles; ``nflag.polygon``,
the regular polygon analytically) stay independent, and what they borrow from each other
and from ``nflag.paper`` is the short list the README states, each with its reason.

Imports are read from the source (every ``import`` and ``from ... import``, at module level
and inside functions), so an import added anywhere in a route shows up here."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "nflag"

#: What every route may use: the shared vocabulary and helpers of the top level.
SHARED = {"nflag.constants", "nflag.validation", "nflag.compare", "nflag._docs",
          "nflag._derived", "nflag._lazy", "nflag.pencil", "nflag.polygon_cell"}

#: Imports across the routes and into nflag.paper, with the reason each is there.
BORROWED = {
    "nflag.model": {
        # The printed matrix and right-hand side of eq. (31) and (77) (labels eq:75,
        # Eq:ch02; eq:90c2) are evaluated from their one SymPy source.
        "nflag.paper.ledger",
    },
    "nflag.polygon": {
        "nflag.model.frames",   # the polygon angles
        "nflag.model.rft",      # C_n = -4 pi c, the slender-rod prefactor
        "nflag.model.cell",     # the dense checks of the torque drive (critical_torque)
        "nflag.model.linear",
        "nflag.paper.ledger",   # Appendix B as printed (eq:T10a1-...), the one SymPy source
    },
}


def _imports(path: Path) -> set[str]:
    names = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module)
        elif isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
    return {n for n in names if n == "nflag" or n.startswith("nflag.")}


@pytest.mark.parametrize("route", sorted(BORROWED))
def test_a_route_imports_only_the_shared_modules_and_what_it_borrows(route):
    folder = PACKAGE / route.split(".")[1]
    allowed = SHARED | BORROWED[route]
    stray = {}
    for path in sorted(folder.rglob("*.py")):
        outside = {n for n in _imports(path) if not (n == route or n.startswith(route + "."))}
        extra = sorted(n for n in outside if n not in allowed)
        if extra:
            stray[str(path.relative_to(PACKAGE))] = extra
    assert not stray, f"imports not in the README's list: {stray}"


def test_first_principles_never_use_the_polygon_theory():
    """The comparison of the two routes means something only if neither is built on the
    other: the first-principles model takes nothing from nflag.polygon."""
    for path in sorted((PACKAGE / "model").rglob("*.py")):
        theory = [n for n in _imports(path) if n.split(".")[:2] == ["nflag", "polygon"]]
        assert not theory, (path, theory)


def test_every_borrowed_import_is_still_used():
    """The list is the truth, not a ceiling: an entry no module needs any more goes."""
    for route, borrowed in BORROWED.items():
        used = set().union(*(_imports(p) for p in (PACKAGE / route.split(".")[1]).rglob("*.py")))
        assert borrowed <= used, f"{route}: {sorted(borrowed - used)} no longer imported"
