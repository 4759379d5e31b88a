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


#: The packages whose functions a chapter's reader looks up (re-exports of numpy,
#: sympy, pathlib ... are not theirs to document).
_OURS = ("nflag", "nflag_book")
#: The objects chapters hold and call methods on (``ch = Chapter(...)``; a polygon cell):
#: every public method of these classes is checked, called in a chapter or not, since a
#: chapter can reach one through a name the parse does not follow.
_HELD = ("nflag_book.chapter.Chapter", "nflag.polygon_cell.PolygonCell")
#: Functions a chapter calls that may lack sections for now: ``{"module.qualname":
#: (missing sections, ...)}``.  Empty: the last gaps (``nflag/plot/drawing.py`` and
#: ``all_entries``) are written.  An entry may only go: one that is no longer a gap, or
#: that no chapter calls, fails the test until it is removed here.
_KNOWN_GAPS: dict[str, tuple[str, ...]] = {}


def _ours(obj: object) -> bool:
    """Whether ``obj`` (a module, class or function) is defined in nflag or nflag_book."""
    import inspect

    name = obj.__name__ if inspect.ismodule(obj) else getattr(obj, "__module__", None)
    return isinstance(name, str) and name.split(".")[0] in _OURS


def _function(obj: object):
    """The plain function behind ``obj`` (a cached function, a bound classmethod), or None."""
    import inspect

    obj = getattr(obj, "__func__", obj)  # a classmethod got from its class
    obj = inspect.unwrap(obj) if callable(obj) else obj  # functools.cache and the like
    return obj if inspect.isfunction(obj) and _ours(obj) else None


def _chapter_trees() -> dict[str, list]:
    """Each chapter's code cells, parsed (``{stem: [ast.Module, ...]}``, in page order)."""
    import ast

    import jupytext

    trees: dict[str, list] = {}
    for path in sorted((Path(__file__).resolve().parents[1] / "notebooks").glob("*.md")):
        notebook = jupytext.read(path, fmt="md:myst")
        for cell in notebook.cells:
            if cell.cell_type != "code":
                continue
            # IPython magics and shell lines are not Python.
            lines = cell.source.splitlines()
            source = "\n".join(x for x in lines if not x.lstrip().startswith(("%", "!")))
            trees.setdefault(path.stem, []).append(ast.parse(source))
    return trees


class _Chapter:
    """What one chapter's code names: its imports of nflag and nflag_book, the objects of
    :data:`_HELD` it assigns to names, and every function it reaches through them."""

    def __init__(self, trees: list, held: tuple[type, ...]) -> None:
        import ast

        self.held = held
        self.names: dict[str, object] = {}  # imported name -> module, class or function
        self.instances: dict[str, type] = {}  # name -> the held class of its object
        self.nodes = [node for tree in trees for node in ast.walk(tree)]
        for node in self.nodes:
            if isinstance(node, ast.Import):
                for alias in node.names:
                    if alias.name.split(".")[0] in _OURS:
                        module = importlib.import_module(alias.name)
                        top = alias.name.split(".")[0]
                        self.names[alias.asname or top] = (
                            module if alias.asname else importlib.import_module(top))
            elif isinstance(node, ast.ImportFrom) and not node.level and (
                    (node.module or "").split(".")[0] in _OURS):
                for alias in node.names:
                    self.names[alias.asname or alias.name] = self._member(
                        importlib.import_module(node.module), alias.name)
        # Names bound to a held object, followed through chains (q = p.with_drive(...)).
        assigned = [(target.id, node.value) for node in self.nodes
                    if isinstance(node, ast.Assign | ast.AnnAssign | ast.NamedExpr)
                    and node.value is not None
                    for target in (node.targets if isinstance(node, ast.Assign)
                                   else [node.target])
                    if isinstance(target, ast.Name)]
        while True:
            found = {name: cls for name, value in assigned
                     if (cls := self.held_class(value)) is not None}
            if found.items() <= self.instances.items():
                break
            self.instances.update(found)

    @staticmethod
    def _member(base: object, attr: str) -> object:
        """``base.attr``, importing a submodule its package has not imported."""
        import inspect

        try:
            return getattr(base, attr)
        except AttributeError:
            if inspect.ismodule(base):
                try:
                    return importlib.import_module(f"{base.__name__}.{attr}")
                except ImportError:
                    pass
            return None

    def resolve(self, node) -> object:
        """The module, class or function an expression ``a``, ``a.b.c`` names, or None."""
        import ast
        import inspect

        if isinstance(node, ast.Name):
            return self.names.get(node.id)
        if isinstance(node, ast.Attribute):
            base = self.resolve(node.value)
            if (inspect.ismodule(base) or inspect.isclass(base)) and _ours(base):
                return self._member(base, node.attr)
        return None

    def held_class(self, node) -> type | None:
        """The held class of the object an expression evaluates to, if it is one."""
        import ast
        import inspect

        if isinstance(node, ast.Name):
            return self.instances.get(node.id)
        if not isinstance(node, ast.Call):
            return None
        func = self.resolve(node.func)
        if func in self.held:
            return func
        if func is None and isinstance(node.func, ast.Attribute):
            owner = self.held_class(node.func.value)
            func = getattr(owner, node.func.attr, None) if owner else None
        func = _function(func)
        if func is not None:  # a function or method that returns a held object
            returns = inspect.signature(func).return_annotation
            return next((c for c in self.held if returns in (c, c.__name__)), None)
        return None

    def functions(self):
        """``(qualified name, function)`` of every function the chapter names: imported,
        an attribute of an imported module or class, or a method of a held object."""
        import ast

        for obj in self.names.values():
            if (func := _function(obj)) is not None:
                yield f"{func.__module__}.{func.__qualname__}", func
        for node in self.nodes:
            if not isinstance(node, ast.Attribute):
                continue
            owner = self.held_class(node.value)
            obj = getattr(owner, node.attr, None) if owner else self.resolve(node)
            if (func := _function(obj)) is not None:
                yield f"{func.__module__}.{func.__qualname__}", func


def _chapter_calls() -> dict[str, tuple[object, set[str]]]:
    """The nflag and nflag_book functions the chapters name, by where they are defined:
    ``{"module.qualname": (function, {chapters})}``; a method of a held class (:data:`_HELD`)
    that no chapter names comes with no chapters."""
    import inspect

    held = tuple(getattr(importlib.import_module(q.rsplit(".", 1)[0]), q.rsplit(".", 1)[1])
                 for q in _HELD)
    found: dict[str, tuple[object, set[str]]] = {}
    for cls in held:
        for attr, member in vars(cls).items():
            if not attr.startswith("_") and inspect.isfunction(member):
                found[f"{cls.__module__}.{cls.__qualname__}.{attr}"] = (member, set())
    for stem, trees in _chapter_trees().items():
        for qualified, func in _Chapter(trees, held).functions():
            found.setdefault(qualified, (func, set()))[1].add(stem)
    return found


def _gaps(func) -> list[str]:
    """The numpydoc sections ``func`` lacks: Parameters (if it takes an argument besides
    ``self`` or ``cls``) and Returns."""
    import inspect

    doc = inspect.getdoc(func) or ""
    params = list(inspect.signature(func).parameters)
    is_method = "." in func.__qualname__.replace(".<locals>.", "")
    takes = bool(params[1:] if is_method and params[:1] in (["self"], ["cls"]) else params)
    return [section for section, needed in (("Parameters", takes), ("Returns", True))
            if needed and f"\n{section}\n---" not in f"\n{doc}"]


def test_every_function_a_chapter_calls_has_numpydoc_parameters_and_returns():
    """The reader of a chapter can look up each call: what it takes and what it gives.

    Covered: every name a chapter imports from nflag or nflag_book, every attribute of
    an imported module or class that names one of their functions (``page.overview``,
    ``Cell.polygon``), the methods called on a held object (``ch.number``), and every
    public method of the held classes."""
    calls = _chapter_calls()
    lacking = []
    stale = [f"{q}: no chapter calls it" for q in sorted(set(_KNOWN_GAPS) - set(calls))]
    for qualified, (func, chapters) in sorted(calls.items()):
        gaps = _gaps(func)
        if qualified in _KNOWN_GAPS:
            if tuple(gaps) != _KNOWN_GAPS[qualified] or not chapters:
                stale.append(f"{qualified}: lacks {gaps or 'nothing'}, listed as lacking "
                             f"{list(_KNOWN_GAPS[qualified])}")
            continue
        if gaps:
            where = f"called in {min(chapters)}" if chapters else "a method of a held object"
            lacking.append(f"{qualified} ({', '.join(gaps)}; {where})")
    assert not lacking, "\n".join(lacking)
    assert not stale, "update _KNOWN_GAPS:\n" + "\n".join(stale)


def test_the_chapter_parse_follows_modules_classes_and_held_objects():
    """The parse finds calls of each kind (so a gap in one cannot hide from the test)."""
    import ast

    from nflag_book.chapter import Chapter

    from nflag.polygon_cell import PolygonCell

    source = (
        "import nflag.polygon.closed_form\n"
        "import nflag.plot.figures as figs\n"
        "from nflag.paper.ledger import page\n"
        "from nflag.model.cell import Cell\n"
        "from nflag_book.chapter import Chapter\n"
        "from nflag.plot.numbers import number_latex as latex\n"
        "from nflag import PolygonCell\n"
        "ch = Chapter('x', params={})\n"
        "p = PolygonCell(3, f, 1.0).with_drive(omega0=1.0)\n"
        "q = p.with_drive(M0=2.0)\n"
        "figs.figsize(1.0); page.overview(r); Cell.polygon(2, f, 1.0, omega0=1.0)\n"
        "nflag.polygon.closed_form.onset_rates(3, f, 1.0); figs.np.zeros(3)\n"
        "ch.number('k', 1); ch.id; q.first_onset(); latex(0.5)\n"
    )
    names = {q for q, _ in _Chapter([ast.parse(source)], (Chapter, PolygonCell)).functions()}
    assert names == {
        "nflag.plot.figures.figsize", "nflag.paper.ledger.page.overview",
        "nflag.model.cell.Cell.polygon", "nflag.polygon.closed_form.onset_rates",
        "nflag_book.chapter.Chapter.number", "nflag.plot.numbers.number_latex",
        "nflag.polygon_cell.PolygonCell.with_drive", "nflag.polygon_cell.PolygonCell.first_onset",
    }
    calls = _chapter_calls()
    assert {"nflag.paper.ledger.page.overview", "nflag_book.chapter.Chapter.figure",
            "nflag.model.cell.Cell.polygon", "nflag.cli.main"} <= set(calls)
    assert "90_verification" in calls["nflag.paper.ledger.page.overview"][1]

    def undocumented(x):
        """No sections."""

    assert _gaps(undocumented) == ["Parameters", "Returns"]
