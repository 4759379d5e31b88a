"""Lazy submodule and attribute access for the subpackages (PEP 562).

``nflag.model.rft`` works after ``import nflag.model`` without importing every module of
the subpackage up front: importing one module stays cheap, and a chapter's cache key
(which lists the modules its kernel imported) stays specific.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable, Iterable, Mapping
from types import ModuleType

__all__ = ["attributes", "submodules"]


def submodules(package: str, names: list[str]) -> tuple[Callable[[str], ModuleType],
                                                         Callable[[], list[str]]]:
    """``__getattr__`` and ``__dir__`` for ``package`` that import ``names`` on first use."""
    return attributes(package, {}, modules=names)


def attributes(package: str, homes: Mapping[str, str], *, modules: Iterable[str] = (),
               ) -> tuple[Callable[[str], object], Callable[[], list[str]]]:
    """``__getattr__`` and ``__dir__`` for ``package`` whose names live in submodules.

    Parameters
    ----------
    package : str
        The package's ``__name__``.
    homes : mapping of str to str
        Each public name and the submodule (relative to ``package``) that defines it;
        the submodule is imported when the name is first asked for.
    modules : iterable of str, optional
        Submodules that are themselves attributes of the package, imported on first use.

    Returns
    -------
    tuple
        The module-level ``__getattr__`` (which raises ``AttributeError`` for any other
        name) and ``__dir__`` (the names of ``homes`` and ``modules``, sorted).
    """
    homes, modules = dict(homes), set(modules)

    def __getattr__(name: str) -> object:
        if name in homes:
            return getattr(importlib.import_module(f"{package}.{homes[name]}"), name)
        if name in modules:
            return importlib.import_module(f"{package}.{name}")
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__() -> list[str]:
        return sorted(set(homes) | modules)

    return __getattr__, __dir__
