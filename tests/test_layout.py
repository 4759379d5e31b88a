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
        "nflag.model.rft",      # RFT of a helix (the sampled helices), C_n = -4 pi c, c of a rod
        "nflag.model.linear",   # the dense check of the torque drive (critical_torque)
        "nflag.paper.ledger",   # Appendix B as printed (eq:T10a1-...), the one SymPy source
    },
}


def _module_name(path: Path) -> str:
    parts = ["nflag", *path.relative_to(PACKAGE).with_suffix("").parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path: Path) -> set[str]:
    """Every module ``path`` imports, relative imports resolved against its package."""
    package = _module_name(path).split(".")
    if path.name != "__init__.py":
        package = package[:-1]
    names = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            base = package[: len(package) - node.level + 1] if node.level else []
            module = ".".join([*base, *([node.module] if node.module else [])])
            if module != "nflag":  # a bare "nflag" stands for "import nflag" only
                names.add(module)
            # "from nflag import polygon" imports the subpackage itself.
            names.update(f"{module}.{alias.name}" for alias in node.names)
        elif isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
    return {n for n in names if n == "nflag" or n.startswith("nflag.")}


def _imported_by_name(path: Path) -> bool:
    """True if ``path`` imports a module by a string (importlib, __import__), which the
    import statements above would not show."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in ast.walk(tree):
        if isinstance(node, ast.Call):
            f = node.func
            name = f.attr if isinstance(f, ast.Attribute) else getattr(f, "id", "")
            if name in {"import_module", "__import__"}:
                return True
    return False


@pytest.mark.parametrize("route", sorted(BORROWED))
def test_a_route_imports_only_the_shared_modules_and_what_it_borrows(route):
    folder = PACKAGE / route.split(".")[1]
    allowed = SHARED | BORROWED[route]
    stray = {}
    for path in sorted(folder.rglob("*.py")):
        assert not _imported_by_name(path), f"{path}: a module imported by name"
        outside = {n for n in _imports(path) if not (n == route or n.startswith(route + "."))}
        # "from nflag.constants import BodyDrag" reads as nflag.constants.BodyDrag too:
        # a name is allowed when it is, or lies in, an allowed module.
        extra = sorted(n for n in outside
                       if not any(n == a or n.startswith(a + ".") for a in allowed))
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


def test_first_principles_use_the_polygon_cell_only_to_validate_their_arguments():
    """nflag.model takes PolygonCell from the top level for one thing: checking a polygon's
    parameters (and reading them back, validated).  Its methods run the analytic route,
    so calling one from nflag.model would build the model on the theory it is checked
    against."""
    import dataclasses

    from nflag.polygon_cell import PolygonCell

    fields = {f.name for f in dataclasses.fields(PolygonCell)}
    for path in sorted((PACKAGE / "model").rglob("*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))

        def is_cell(node):
            return isinstance(node, ast.Call) and getattr(node.func, "id", "") == "PolygonCell"

        bound = {t.id for node in ast.walk(tree) if isinstance(node, ast.Assign)
                 and is_cell(node.value) for t in node.targets if isinstance(t, ast.Name)}
        for node in ast.walk(tree):
            if isinstance(node, ast.Attribute) and (
                    is_cell(node.value)
                    or (isinstance(node.value, ast.Name) and node.value.id in bound)):
                assert node.attr in fields, f"{path}:{node.lineno} uses PolygonCell.{node.attr}"
