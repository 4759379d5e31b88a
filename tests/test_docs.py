"""nflag._docs: shared docstring entries land where their %(name)s markers stand, and no
marker is left unreplaced anywhere in the package; docstrings that hold TeX are raw."""

from __future__ import annotations

import ast
import importlib
import inspect
import io
import pkgutil
import re
import tokenize
from pathlib import Path

import nflag
from nflag._docs import PARAMETERS, shared_parameters

MARKER = re.compile(r"%\([\w:]+\)s")


def test_marker_keeps_the_signature_order():
    @shared_parameters("N:scalar", "scales")
    def f(name, scales, N):
        """Summary.

        Parameters
        ----------
        name : str
            First.
        %(scales)s
        """

    doc = f.__doc__
    # The marked entry stands where it was written, the unmarked one goes to the top.
    assert doc.index("N : int") < doc.index("name : str") < doc.index("scales : Scales")
    assert not MARKER.search(doc)


def test_no_marker_is_left_in_the_package():
    left = []
    for info in pkgutil.walk_packages(nflag.__path__, "nflag."):
        if info.name.endswith("__main__") or info.name == "nflag._docs":
            continue
        module = importlib.import_module(info.name)
        for name, obj in vars(module).items():
            if getattr(obj, "__module__", None) != module.__name__:
                continue
            members = [obj, *vars(obj).values()] if inspect.isclass(obj) else [obj]
            for member in members:
                doc = getattr(inspect.unwrap(member) if callable(member) else member,
                              "__doc__", None)
                if isinstance(doc, str) and MARKER.search(doc):
                    left.append(f"{info.name}.{name}")
    assert not left


def test_every_entry_names_its_parameter_or_section():
    for key, entry in PARAMETERS.items():
        head = entry.splitlines()[0]
        if key.startswith(("returns:", "raises:", "sections:")):
            continue
        assert head.startswith(key.split(":")[0] + " : ") or key == "quantity", key


ROOT = Path(__file__).resolve().parents[1]


def _escaped_docstrings(source: str) -> list[int]:
    """Lines of the docstrings in ``source`` that hold a backslash but are not raw."""
    starts = set()
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.Module, ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            first = node.body[0] if node.body else None
            if (isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant)
                    and isinstance(first.value.value, str)):
                starts.add((first.value.lineno, first.value.col_offset))
    found = []
    for tok in tokenize.generate_tokens(io.StringIO(source).readline):
        if tok.type == tokenize.STRING and tok.start in starts and "\\" in tok.string:
            prefix = tok.string[: len(tok.string) - len(tok.string.lstrip("rRbBuU"))]
            if "r" not in prefix.lower():
                found.append(tok.start[0])
    return found


def test_docstrings_that_hold_tex_are_raw():
    r"""A TeX docstring written with doubled backslashes reads wrongly in the source and
    breaks on the first single one (``"\theta"`` is a tab and "heta")."""
    files = [*sorted((ROOT / "nflag").rglob("*.py")),
             *sorted((ROOT / "book" / "_tools").rglob("*.py"))]
    assert len(files) > 50
    escaped = {f.relative_to(ROOT).as_posix(): lines for f in files
               if (lines := _escaped_docstrings(f.read_text(encoding="utf-8")))}
    assert not escaped, f"docstrings with a backslash but no r prefix: {escaped}"


def test_the_raw_docstring_check_can_fail():
    source = 'def f():\n    """:math:`\\\\theta`."""\n\n\ndef g():\n    r""":math:`\\theta`."""\n'
    assert _escaped_docstrings(source) == [2]
