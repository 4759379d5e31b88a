"""Lazy submodule access for the subpackages (PEP 562).

``nflag.model.rft`` works after ``import nflag.model`` without importing every module of
the subpackage up front: importing one module stays cheap, and a chapter's cache key
(which lists the modules its kernel imported) stays specific.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from types import ModuleType

__all__ = ["submodules"]


def submodules(package: str, names: list[str]) -> tuple[Callable[[str], ModuleType],
                                                         Callable[[], list[str]]]:
    """``__getattr__`` and ``__dir__`` for ``package`` that import ``names`` on first use."""

    def __getattr__(name: str) -> ModuleType:
        if name in names:
            return importlib.import_module(f"{package}.{name}")
        raise AttributeError(f"module {package!r} has no attribute {name!r}")

    def __dir__() -> list[str]:
        return sorted(names)

    return __getattr__, __dir__
