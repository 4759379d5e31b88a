"""The API's indexes agree with the tree: the README's module table and layout, each
subpackage's ``__all__`` and docstring, and the top-level ``nflag`` index.

``import nflag`` is held to the exact list of modules it loads, because the book's cache
records which ``nflag`` modules each chapter's kernel imported: a new eager import in
``nflag/__init__.py`` would change every chapter's cache key."""

from __future__ import annotations

import importlib
import json
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

import nflag

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "nflag"
README = (ROOT / "README.md").read_text(encoding="utf-8")

#: The subpackages whose ``__init__.py`` is an index only (docstring, ``__all__``, lazy
#: ``__getattr__``): described in the README's layout block, not in its module table.
SUBPACKAGES = ["model", "paper", "physical", "plot", "polygon", "population", "stokeslets"]

#: What ``import nflag`` loads, and why each is there: the top-level names
#: (``BodyDrag``, ``FlagellumConstants`` from ``constants``; ``ParameterError`` from
#: ``validation``; ``PolygonCell`` from ``polygon_cell``; the RFT helpers ``helix``,
#: ``rod``, ... from ``model.rft``, which needs ``model`` (whose index uses ``_lazy``),
#: ``model.frames`` and ``_docs``).  Everything else loads on first use.
IMPORTED_BY_NFLAG = [
    "nflag",
    "nflag._docs",
    "nflag._lazy",
    "nflag.constants",
    "nflag.model",
    "nflag.model.frames",
    "nflag.model.rft",
    "nflag.polygon_cell",
    "nflag.validation",
]


def _run(code: str) -> str:
    """Run ``code`` in a fresh interpreter on this source tree; its stdout."""
    env = dict(os.environ, PYTHONPATH=str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, env=env, cwd=ROOT)
    return out.stdout


def _module_name(path: Path) -> str:
    """``nflag/paper/ledger/check.py`` -> ``paper.ledger.check``; a package's
    ``__init__.py`` -> the package (``""`` for ``nflag`` itself)."""
    parts = list(path.relative_to(PACKAGE).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts = parts[:-1]
    return ".".join(parts)


def _module_files() -> list[str]:
    return sorted(_module_name(p) for p in PACKAGE.rglob("*.py")
                  if "__pycache__" not in p.parts)


def _table_modules() -> list[str]:
    """The modules the README's module table names, in order, one entry per mention.

    The first cell of a row holds the modules in backticks; ``.presets`` after
    ``physical.units`` is ``physical.presets`` (the first name's package)."""
    lines = README.splitlines()
    start = lines.index("| module | models | paper |")
    names = []
    for line in lines[start + 2:]:
        if not line.startswith("|"):
            break
        cell = line.split("|")[1]
        tokens = re.findall(r"`([^`]+)`", cell)
        assert tokens, f"a row of the module table names no module: {line}"
        package = tokens[0].rpartition(".")[0]
        for token in tokens:
            names.append(f"{package}.{token[1:]}" if token.startswith(".") else token)
    return names


def _layout_block() -> str:
    """The README's ``nflag/`` layout block (the code block that starts with ``nflag/``)."""
    match = re.search(r"^```\nnflag/\n(.*?)^```$", README, flags=re.M | re.S)
    assert match, "the README has no nflag/ layout block"
    return match.group(1)


def _public_modules(subpackage: str) -> list[str]:
    """The direct modules and packages of ``nflag.<subpackage>`` without a leading
    underscore (none of the subpackages has a private one now; one would be left out)."""
    folder = PACKAGE / subpackage
    names = [p.stem for p in folder.glob("*.py") if not p.name.startswith("_")]
    names += [p.name for p in folder.iterdir()
              if p.is_dir() and (p / "__init__.py").exists() and not p.name.startswith("_")]
    return sorted(names)


def test_every_module_file_is_in_the_readme_table_once():
    listed = _table_modules()
    duplicates = sorted({n for n in listed if listed.count(n) > 1})
    assert not duplicates, f"listed more than once in the README's module table: {duplicates}"
    indexes = {"", *SUBPACKAGES}  # nflag/__init__.py and the subpackage indexes
    files = {m for m in _module_files() if m not in indexes}
    assert sorted(files - set(listed)) == [], "modules missing from the README's table"
    assert sorted(set(listed) - files) == [], "the README's table names modules that do not exist"


def test_the_readme_layout_names_every_module_and_subpackage():
    block = _layout_block()
    top = sorted(p.name for p in PACKAGE.glob("*.py"))
    assert [f for f in top if f not in block] == [], "top-level files missing from the layout"
    for subpackage in SUBPACKAGES:
        paragraph = re.search(rf"^  {subpackage}/(.*?)(?=^  \S|\Z)", block, flags=re.M | re.S)
        assert paragraph, f"{subpackage}/ is missing from the README's layout"
        words = set(re.findall(r"[a-z_]+", paragraph.group(1)))
        missing = [m for m in _public_modules(subpackage) if m not in words]
        assert not missing, f"{subpackage}/: modules missing from the layout: {missing}"
    named = set(re.findall(r"^  ([a-z_]+)/", block, flags=re.M))
    real = {p.name for p in PACKAGE.iterdir() if (p / "__init__.py").exists()}
    assert named == real


@pytest.mark.parametrize("subpackage", SUBPACKAGES)
def test_every_public_module_is_in_the_index_and_resolves_lazily(subpackage):
    package = importlib.import_module(f"nflag.{subpackage}")
    modules = _public_modules(subpackage)
    assert [m for m in modules if m not in package.__all__] == [], "missing from __all__"
    for name in modules:
        assert re.search(rf"^``{name}``$", package.__doc__, flags=re.M), (
            f"nflag.{subpackage}'s docstring does not list ``{name}``")
        # The package's own PEP 562 hook, even when the module is already loaded.
        assert package.__getattr__(name) is importlib.import_module(f"nflag.{subpackage}.{name}")
        assert name in dir(package)
    # An entry of __all__ that is a module is one of the package's own public modules.
    exported = [n for n in package.__all__ if isinstance(getattr(package, n), type(sys))]
    assert sorted(exported) == modules


def test_importing_a_subpackage_imports_none_of_its_modules():
    code = (
        "import json, sys, nflag\n"
        "before = set(sys.modules)\n"
        f"for name in {SUBPACKAGES!r}:\n"
        "    __import__('nflag.' + name)\n"
        "print(json.dumps(sorted(m for m in set(sys.modules) - before if m.startswith('nflag'))))\n"
    )
    loaded = json.loads(_run(code))
    assert loaded == sorted(f"nflag.{s}" for s in SUBPACKAGES if s != "model")


def test_import_nflag_imports_exactly_the_listed_modules():
    code = ("import json, sys, nflag\n"
            "print(json.dumps(sorted(m for m in sys.modules if m.startswith('nflag'))))\n")
    assert json.loads(_run(code)) == IMPORTED_BY_NFLAG


def test_every_top_level_name_resolves_in_a_fresh_interpreter():
    """Through ``nflag.__getattr__`` for the lazy ones: a subpackage or module is imported
    on first access, and is the module ``import nflag.<name>`` gives."""
    code = (
        "import json, sys, types, importlib, nflag\n"
        "out = {}\n"
        "for name in nflag.__all__:\n"
        "    obj = getattr(nflag, name)\n"
        "    lazy = isinstance(obj, types.ModuleType)\n"
        "    out[name] = lazy and obj is importlib.import_module('nflag.' + name)\n"
        "    assert name in dir(nflag), name\n"
        "print(json.dumps(out))\n"
    )
    resolved = json.loads(_run(code))
    assert sorted(resolved) == sorted(nflag.__all__)
    modules = sorted(n for n, is_module in resolved.items() if is_module)
    assert modules == sorted(n for n in nflag.__all__ if (PACKAGE / n / "__init__.py").exists()
                             or (PACKAGE / f"{n}.py").exists())
    with pytest.raises(AttributeError, match="no attribute 'no_such_name'"):
        nflag.no_such_name  # noqa: B018


def _resolve(target: str):
    """The object a docstring's cross-reference names (``nflag.model.cell.Cell``, or a
    bare top-level name such as ``PolygonCell``)."""
    if not target.startswith("nflag"):
        return getattr(nflag, target)
    parts = target.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:cut]))
        except ModuleNotFoundError:
            continue
        for attr in parts[cut:]:
            obj = getattr(obj, attr)
        return obj
    raise LookupError(target)


def test_the_top_level_docstring_names_real_entry_points():
    doc = nflag.__doc__
    for heading in ("Two routes", "Where they meet", "Entry points"):
        assert f"\n{heading}\n" in doc
    for subpackage in SUBPACKAGES:
        assert f":mod:`nflag.{subpackage}`" in doc, subpackage
    references = re.findall(r":(?:func|class|mod|meth):`~?(?:[^`<]*<)?([\w.]+)>?`", doc)
    assert len(references) > 40
    for target in references:
        _resolve(target)  # raises if the name is gone
