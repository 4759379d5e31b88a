"""Cache keys: when must a chapter run again?

A chapter is reused only when everything its executed notebook and figures
depend on is unchanged:

* ``source``  -- the notebook text (``notebooks/<id>.md``);
* ``params``  -- the parameters it runs with in this profile;
* ``lock``    -- ``environment.lock`` (the versions of everything else);
* ``tooling`` -- the parts of this package that run inside the kernel or shape the
  saved notebook (:mod:`nflag_book.chapter`, :mod:`nflag_book.execute`);
* ``nflag_modules`` -- the files of the ``nflag`` package the chapter's kernel
  actually used when it last ran, each with its sha256: every module in
  ``sys.modules`` whose file lies in the package (listed by the kernel after the
  last cell, see :mod:`nflag_book.execute`), plus, conservatively, every data file
  (anything but Python source) of a package it imported --
  ``nflag/population/data/*.json`` belongs to ``nflag.population``, so it counts for
  the chapters that import that subpackage.

The first four are known before a run (:func:`chapter_key`); the module list only
after it, so it is stored in the run record (:func:`record_key`) and checked
against the files on disk on the next build (:func:`stale_reasons`).  Editing a
module a chapter never imported, or adding a new one, leaves the chapter alone.
"""

from __future__ import annotations

import functools
import hashlib
import json
import os
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path, PurePosixPath
from typing import Any

from nflag.plot.provenance import params_hash
from nflag_book.project import Project

_TOOLING = ("chapter.py", "execute.py")
# The record format: a record without it (older runners hashed the whole package)
# is stale and runs again once.
FORMAT = 2


@dataclass(frozen=True)
class CacheKey:
    """The part of a chapter's key that is known before it runs."""

    components: dict[str, str]


def sha256_file(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def package_files(package: Path) -> dict[str, str]:
    """Hash of each file of the package, by path relative to the package's parent.

    Bytecode caches are skipped: kernels write them (we let them, for speed) and
    they carry no information the sources don't.
    """
    out = {}
    for path in sorted(package.rglob("*")):
        if not path.is_file() or "__pycache__" in path.parts or path.suffix in {".pyc", ".pyo"}:
            continue
        out[path.relative_to(package.parent).as_posix()] = sha256_file(path)
    if not out:
        raise FileNotFoundError(f"no files in the nflag package at {package}")
    return out


def chapter_key(project: Project, chapter_id: str, params: dict[str, Any]) -> CacheKey:
    tools = project.tools / "nflag_book"
    components = {
        "source": sha256_file(project.notebook(chapter_id)),
        "params": params_hash(params),
        "lock": sha256_file(project.lock),
        "tooling": _digest({name: sha256_file(tools / name) for name in _TOOLING}),
        "blas": blas_setting(),
    }
    return CacheKey(components)


#: The variables by which a machine selects its OpenBLAS kernel.  Results agree across
#: kernels only to round-off (a glued 1.0000000000000002 becomes ...04), so a chapter run
#: under another setting is run again rather than reused; they are read, never set.
BLAS_VARIABLES = ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")


def blas_setting() -> str:
    """The OpenBLAS kernel NumPy runs with here, e.g. ``"core=SkylakeX"`` (what the machine
    picks by default or ``OPENBLAS_CORETYPE`` selects), with ``OPENBLAS_L2_SIZE`` if set."""
    parts = [f"core={blas_core()}"]
    parts += [f"{v}={os.environ[v]}" for v in BLAS_VARIABLES[1:] if v in os.environ]
    return " ".join(parts)


@functools.cache
def blas_core() -> str:
    """The name of the OpenBLAS core NumPy's BLAS uses in this process.

    Asked once (the core is chosen when the library loads); ``OPENBLAS_CORETYPE``, or
    ``"unknown"``, stands in when the library cannot be asked (e.g. another BLAS).
    """
    import ctypes
    import re

    import numpy  # noqa: F401  (loads the BLAS library this asks)

    try:
        maps = Path("/proc/self/maps").read_text()
    except OSError:
        maps = ""
    for lib in sorted(set(re.findall(r"(/\S*openblas\S*\.so\S*)", maps))):
        try:
            handle = ctypes.CDLL(lib)
        except OSError:
            continue
        for name in ("scipy_openblas_get_corename64_", "scipy_openblas_get_corename",
                     "openblas_get_corename64_", "openblas_get_corename"):
            func = getattr(handle, name, None)
            if func is not None:
                func.restype = ctypes.c_char_p
                return func().decode()
    return os.environ.get("OPENBLAS_CORETYPE", "unknown")


def used_files(imported: Iterable[str], files: dict[str, str]) -> list[str]:
    """The package files a run depends on, given the module files it imported.

    ``imported`` are module files relative to the package's parent (as in ``files``,
    the :func:`package_files` of the package).  A data file (not ``.py``) counts when
    the package it belongs to -- the nearest directory above it with an
    ``__init__.py`` -- was imported.
    """
    used = set(imported)
    packages = {str(PurePosixPath(p).parent) for p in used if p.endswith("/__init__.py")}
    for name in files:
        if name.endswith(".py") or name in used:
            continue
        parent = PurePosixPath(name).parent
        while str(parent) not in (".", "") and f"{parent}/__init__.py" not in files:
            parent = parent.parent
        if str(parent) in packages:
            used.add(name)
    return sorted(used)


def record_key(key: CacheKey, imported: Iterable[str], files: dict[str, str]) -> dict[str, Any]:
    """The ``cache_key`` of a run record: the key plus the files the run used.

    Hashes come from ``files``, taken when the build started, before the kernel
    imported anything: a module edited during the run is then seen as changed by
    the next build.  A file the run used that did not exist then gets no hash, so
    the next build runs the chapter again.
    """
    modules = {name: files.get(name, "") for name in used_files(imported, files)}
    return {
        "format": FORMAT,
        "digest": _digest({**key.components, "nflag_modules": _digest(modules)}),
        "components": key.components,
        "nflag_modules": modules,
    }


def _digest(mapping: dict[str, str]) -> str:
    text = json.dumps(mapping, sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def stale_reasons(
    project: Project,
    chapter_id: str,
    old: dict[str, Any] | None,
    new: CacheKey,
    files: dict[str, str],
) -> list[str]:
    """Why the recorded key ``old`` no longer holds; empty when the chapter can be reused.

    ``files`` is :func:`package_files` of the package now.
    """
    if not old:
        return ["no previous run"]
    if old.get("format") != FORMAT or not isinstance(old.get("nflag_modules"), dict):
        return ["run record from an older runner (no list of the nflag modules it imported)"]
    reasons = []
    oc = old.get("components", {})
    if oc.get("source") != new.components["source"]:
        reasons.append(f"{project.rel(project.notebook(chapter_id))} changed")
    if oc.get("params") != new.components["params"]:
        reasons.append("parameters changed")
    changed = []
    for name, digest in sorted(old["nflag_modules"].items()):
        now = files.get(name)
        if now is None:
            changed.append(f"{name} removed")
        elif now != digest:
            changed.append(f"{name} changed")
    if changed:
        reasons.append(
            ", ".join(changed[:4]) + (f" and {len(changed) - 4} more" if len(changed) > 4 else "")
        )
    if oc.get("lock") != new.components["lock"]:
        reasons.append("environment.lock changed")
    if oc.get("tooling") != new.components["tooling"]:
        reasons.append("book tooling changed (nflag_book.chapter/execute)")
    if "blas" in oc and oc["blas"] != new.components["blas"]:
        reasons.append(f"the BLAS kernel setting changed ({oc['blas'] or 'machine default'}"
                       f" -> {new.components['blas'] or 'machine default'})")
    if not reasons and set(oc) != set(new.components):
        reasons.append("cache key changed")
    return reasons
