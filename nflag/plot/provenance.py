"""Where a figure comes from: the chapter's parameters, the package version, the commit.

What :func:`nflag.plot.figures.save` records beside every figure, and what the book's
runner records for every chapter it runs.  Without matplotlib: the runner and the
chapters that draw nothing import it alone.
"""

from __future__ import annotations

import hashlib
import json
import os
import re
import subprocess
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from nflag.validation import ParameterError

__all__ = [
    "FIGURES_DIR_ENV",
    "FORMATS",
    "GIT_COMMIT_ENV",
    "GitInfo",
    "git_commit",
    "git_info",
    "json_default",
    "nflag_version",
    "paper_figure",
    "paper_figure_name",
    "params_hash",
]

FORMATS = ("pdf", "svg", "png")
"""The file formats :func:`nflag.plot.figures.save` writes, in this order."""

FIGURES_DIR_ENV = "NFLAG_FIGURES_DIR"
"""Environment variable naming the directory :func:`nflag.plot.figures.save` writes to."""

GIT_COMMIT_ENV = "NFLAG_GIT_COMMIT"
"""Environment variable that, when set, overrides the git commit recorded in figures.

The book's runner sets it once per build so that every kernel records the same
commit without each one asking git."""


def params_hash(params: Mapping[str, Any]) -> str:
    """SHA-256 (hex) of a chapter's parameters, independent of key order.

    The parameters are serialised as canonical JSON (sorted keys, no whitespace);
    numpy scalars and arrays are converted to Python numbers and lists first.

    Raises
    ------
    TypeError
        If ``params`` is not a mapping with string keys, or holds a value that has no
        JSON form (the hash must mean the same thing to every reader).
    ValueError
        If a value is NaN or infinite.
    """
    if not isinstance(params, Mapping):
        raise TypeError(f"params must be a mapping of parameter names to values, got {params!r}")
    bad = [k for k in params if not isinstance(k, str)]
    if bad:
        raise TypeError(f"parameter names must be strings, got {bad!r}")
    try:
        text = json.dumps(
            params, sort_keys=True, separators=(",", ":"), allow_nan=False, default=json_default
        )
    except ValueError as exc:
        raise ValueError(f"parameters must be finite numbers: {exc}") from None
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def json_default(value: Any) -> Any:
    """The JSON form of a numpy scalar or array, for ``json.dumps(..., default=...)``.

    Parameters
    ----------
    value : object
        A value ``json`` cannot serialise by itself.

    Returns
    -------
    object
        ``value.tolist()`` for a numpy value (a Python number or list).

    Raises
    ------
    TypeError
        For any other value: it has no JSON form that means the same to every reader.
    """
    # numpy is not imported here: a numpy value is recognised by its module.
    tolist = getattr(value, "tolist", None)
    if callable(tolist) and type(value).__module__ == "numpy":
        return tolist()
    raise TypeError(
        f"parameter value {value!r} of type {type(value).__name__} has no JSON form; "
        "use numbers, strings, booleans, lists or dicts"
    )


def nflag_version() -> str:
    """The installed nflag version (``"0+unknown"`` when run from an uninstalled tree)."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("nflag")
    except PackageNotFoundError:
        return "0+unknown"


@dataclass(frozen=True)
class GitInfo:
    """A work tree's commit (``-dirty`` appended if it has changes) and commit year."""

    commit: str
    year: str | None


def git_info(directory: str | os.PathLike[str], *, toplevel: bool = False) -> GitInfo:
    """Commit and commit year of the git work tree holding ``directory``.

    With ``toplevel=True`` the directory must be the top of its work tree (a copy of
    the project inside some other repository has no commit of its own).  Returns
    ``GitInfo("unknown", None)`` outside a git checkout or without git.  This is the
    one place the project asks git; the book's runner uses it too.
    """
    where = Path(directory)

    def git(*args: str) -> str:
        return subprocess.run(
            ["git", "-C", str(where), *args], capture_output=True, text=True, check=True, timeout=30
        ).stdout.strip()

    try:
        if toplevel and Path(git("rev-parse", "--show-toplevel")).resolve() != where.resolve():
            return GitInfo("unknown", None)
        commit = git("rev-parse", "HEAD")
        dirty = git("status", "--porcelain")
        year = git("log", "-1", "--format=%cs")[:4] or None
    except (OSError, subprocess.SubprocessError):
        return GitInfo("unknown", None)
    return GitInfo(commit + ("-dirty" if dirty else ""), year)


def git_commit() -> str:
    """The git commit of the nflag source tree, ``-dirty`` appended if it has changes.

    :data:`GIT_COMMIT_ENV` overrides the lookup.  Returns ``"unknown"`` outside a git
    checkout or without git.
    """
    return os.environ.get(GIT_COMMIT_ENV) or git_info(Path(__file__).resolve().parent).commit


def paper_figure(label: Any, panel: Any = None) -> dict[str, str] | None:
    """The paper's figure a figure reproduces, as its sidecar records it.

    Parameters
    ----------
    label : str or None
        The figure's LaTeX label in the paper (:func:`nflag.paper.numbering.paper_numbering`),
        or ``None`` for no figure of the paper.
    panel : str, optional
        The panel reproduced, one lower-case letter.

    Returns
    -------
    dict or None
        ``label``, ``name`` (the number the paper prints, ``"Fig. 2"``) and, if given,
        ``panel``; ``None`` for no figure.

    Raises
    ------
    ParameterError
        For a label that is not one of the paper's figures, a bad panel, or a panel
        without a figure.
    """
    from nflag.paper import numbering

    if label is None:
        if panel is not None:
            raise ParameterError("save: paper_panel needs paper_figure (the figure it is a "
                                 "panel of)")
        return None
    figures = numbering.paper_numbering().figures
    if not isinstance(label, str) or label not in figures:
        raise ParameterError(
            f"save: paper_figure must be one of the paper's figures {sorted(figures)}, "
            f"got {label!r}"
        )
    out = {"label": label, "name": numbering.name(label)}
    if panel is not None:
        if not (isinstance(panel, str) and re.fullmatch(r"[a-z]", panel)):
            raise ParameterError(f"save: paper_panel must be one lower-case letter, got {panel!r}")
        out["panel"] = panel
    return out


def paper_figure_name(label: str, panel: str | None = None) -> str:
    """What the paper prints for its figure ``label``, with the ``panel`` if one is named:
    ``"Fig. 4"``, ``"Fig. 2(a)"`` (the caption's "Reproduces the paper's ..." and the
    Figures page both say it so).

    Raises
    ------
    ParameterError
        As :func:`paper_figure`.
    """
    paper = paper_figure(label, panel)
    if paper is None:
        raise ParameterError("paper_figure_name: label must be one of the paper's figures, "
                             "got None")
    return paper["name"] + (f"({paper['panel']})" if "panel" in paper else "")
