"""The public API: every name in each module's __all__ exists, is documented, and nflag
never imports book tooling."""

from __future__ import annotations

import importlib
import os
import pkgutil
import subprocess
import sys
import typing
from pathlib import Path

import pytest

import nflag

MODULES = sorted(
    m.name for m in pkgutil.walk_packages(nflag.__path__, "nflag.")
    if not m.name.endswith("__main__")
)


@pytest.mark.parametrize("name", MODULES)
def test_all_names_exist_and_are_documented(name):
    module = importlib.import_module(name)
    assert module.__doc__ and module.__doc__.strip(), f"{name} has no module docstring"
    exported = getattr(module, "__all__", None)
    assert exported is not None, f"{name} has no __all__"
    assert len(set(exported)) == len(exported)
    for attr in exported:
        obj = getattr(module, attr)  # raises if missing
        if callable(obj) and not isinstance(obj, type(sys)) and typing.get_origin(obj) is None:
            assert getattr(obj, "__doc__", None), f"{name}.{attr} has no docstring"


def test_top_level_all():
    assert sorted(nflag.__all__) == list(nflag.__all__)
    for attr in nflag.__all__:
        getattr(nflag, attr)
    assert nflag.__version__


def test_nflag_never_imports_book_tooling():
    """The package stays free of papermill / jupyter-book / myst-nb (one-way data flow)."""
    code = (
        "import sys, importlib, pkgutil, nflag\n"
        "for m in pkgutil.walk_packages(nflag.__path__, 'nflag.'):\n"
        "    if not m.name.endswith('__main__'): importlib.import_module(m.name)\n"
        "bad = [k for k in sys.modules if k.split('.')[0] in "
        "('papermill', 'jupyter_book', 'myst_nb', 'nbformat', 'IPython', 'sphinx')]\n"
        "print(','.join(bad))\n"
    )
    root = str(Path(nflag.__file__).resolve().parents[1])
    env = dict(os.environ, PYTHONPATH=root + os.pathsep + os.environ.get("PYTHONPATH", ""))
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True, env=env)
    assert out.stdout.strip() == ""


def test_shared_parameter_descriptions_are_inserted():
    """nflag._docs writes the recurring polygon parameters once; the decorator puts them
    at the top of a Parameters section, in the order named."""
    from nflag._docs import PARAMETERS, shared_parameters
    from nflag.polygon import closed_form, symmetry

    @shared_parameters("N", "kappa")
    def f(N, kappa, extra):
        """Summary.

        Parameters
        ----------
        extra : int
            Something else.
        """

    doc = f.__doc__
    assert doc.index("N : int") < doc.index("kappa : float") < doc.index("extra : int")
    assert "        Hook stiffness" in doc  # indented like the section's own entries
    def g():
        """No sections."""

    with pytest.raises(ValueError, match="no Parameters section"):
        shared_parameters("N")(g)
    for func in (closed_form.growth_rates, symmetry.reduced_matrices):
        for name in ("N", "flagellum", "kappa", "omega0", "body"):
            first_line = PARAMETERS[name].splitlines()[0]
            assert func.__doc__.count(first_line) == 1, (func.__name__, name)


def _chapter_imports() -> dict[str, set[str]]:
    """The nflag functions each chapter imports, ``{"module.name": {chapters}}``."""
    import ast

    import jupytext

    found: dict[str, set[str]] = {}
    for path in sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.md")):
        notebook = jupytext.read(path, fmt="md:myst")
        for cell in notebook.cells:
            if cell.cell_type != "code":
                continue
            # IPython magics and shell lines are not Python.
            lines = cell.source.splitlines()
            source = "\n".join(x for x in lines if not x.lstrip().startswith(("%", "!")))
            for node in ast.walk(ast.parse(source)):
                if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("nflag."):
                    for alias in node.names:
                        found.setdefault(f"{node.module}.{alias.name}", set()).add(path.stem)
    return found


def test_every_function_a_chapter_calls_has_numpydoc_parameters_and_returns():
    """The reader of a chapter can look up each call: what it takes and what it gives."""
    import inspect

    lacking = []
    for qualified, chapters in sorted(_chapter_imports().items()):
        module_name, attr = qualified.rsplit(".", 1)
        try:
            obj = getattr(importlib.import_module(module_name), attr)
        except AttributeError:  # a submodule, not yet imported by its package
            obj = importlib.import_module(qualified)
        if not inspect.isfunction(obj):  # classes document their attributes; data, modules
            continue
        doc = inspect.getdoc(obj) or ""
        takes = bool(inspect.signature(obj).parameters)
        gaps = [section for section, needed in (("Parameters", takes), ("Returns", True))
                if needed and f"\n{section}\n---" not in f"\n{doc}"]
        if gaps:
            lacking.append(f"{qualified} ({', '.join(gaps)}; called in {min(chapters)})")
    assert not lacking, "\n".join(lacking)
