"""What the tests of the book's tooling share: a project copy, tiny chapters, runs.

Most tests build a *temporary copy* of the project (sources only, no outputs) with
the real runner, so nothing here touches the book's own chapters, figures or site.
They run the runner in the test's process (:func:`run_book`: the same ``build_book``
the command line calls, without the ~2 s of starting Python and importing nflag each
time); the tests of the command line itself, of signals and of a killed build start
it as ``python -m nflag_book`` (:func:`run_cli`).
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "book" / "_tools"))

from nflag_book.project import Project  # noqa: E402

_COPY = [
    "_config.yml",
    "environment.lock",
    "pyproject.toml",
    "CITATION.cff",
    "README.md",
    "book",
    "notebooks",
    "nflag",
]
_GENERATED = {
    "_build",
    "chapters",
    "figures",
    "_generated",
    "_toc.yml",
    "figure-index.md",
    "execution-report.md",
    "__pycache__",
    ".ipynb_checkpoints",
}

NOTEBOOK_HEADER = """\
---
jupytext:
  text_representation:
    extension: .md
    format_name: myst
kernelspec:
  display_name: Python 3
  language: python
  name: python3
---
"""


_TINY = textwrap.dedent("""
    # Tiny chapter @ID@

    ```{code-cell} ipython3
    :tags: [parameters]
    @PARAMS@
    ```

    ```{code-cell} ipython3
    import matplotlib.pyplot as plt
    from nflag_book.chapter import Chapter
    ch = Chapter("@ID@", params=dict(n=n))
    ch.number("@ID@-n", n)
    fig, ax = plt.subplots()
    ax.plot(range(n), range(n))
    ch.figure(fig, "@LABEL@", caption="A line of $n$ points.")
    ```
    @BODY@
    There are {glue:text}`@ID@-n:d` points.

    ```{glue:figure} @LABEL@
    :name: fig-@ID@

    {glue:md}`@LABEL@-caption:myst`
    ```
    """)


def tiny_chapter(chapter_id: str, body: str = "", *, params: str = "n = 3") -> str:
    """A small real chapter: parameters cell, a glued number and a saved figure."""
    text = (
        _TINY.replace("@ID@", chapter_id)
        .replace("@LABEL@", chapter_id.replace("_", "-") + "-line")
        .replace("@PARAMS@", params)
        .replace("@BODY@", body)
    )
    return NOTEBOOK_HEADER + text


def copy_project(dest: Path) -> Path:
    def ignore(directory: str, names: list[str]) -> set[str]:
        here = Path(directory)
        if here == ROOT / "book":
            return {n for n in names if n in _GENERATED}
        return {n for n in names if n in {"__pycache__", ".ipynb_checkpoints", "_build"}}

    dest.mkdir(parents=True)
    for name in _COPY:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=ignore)
        else:
            shutil.copy2(src, dest / name)
    # The real book's landing page is a chapter; the test books have a plain root page.
    (dest / "book" / "index.md").write_text("# A test book\n", encoding="utf-8")
    return dest


def write_manifest(root: Path, chapters: list[dict]) -> None:
    data = {
        "root": "index",
        "parts": [
            {"caption": "Chapters", "entries": chapters},
            {
                "caption": "About this build",
                "entries": [{"generated": "figure-index"}, {"generated": "execution-report"}],
            },
        ],
    }
    (root / "book" / "manifest.yml").write_text(yaml.safe_dump(data, sort_keys=False))


def run_cli(root: Path, profile: str = "quick", *extra: str) -> subprocess.CompletedProcess:
    """``python -m nflag_book build`` in the copy at ``root``, as ``make`` runs it."""
    env = {**os.environ, "PYTHONPATH": str(root / "book" / "_tools")}
    return subprocess.run(
        [sys.executable, "-m", "nflag_book", "build", "--profile", profile, *extra],
        cwd=root,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )


def run_book(root: Path, profile: str = "quick", *extra: str) -> subprocess.CompletedProcess:
    """The build of :func:`run_cli`, run by this process: its status and what it printed.

    ``extra`` takes the options ``--no-site`` and ``--force``.
    """
    import contextlib
    import io

    from nflag_book import runner

    unknown = set(extra) - {"--no-site", "--force"}
    assert not unknown, f"run_book: options {unknown} not supported; use run_cli"
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
        status = runner.build_book(
            profile,
            jobs=2,
            force="--force" in extra,
            site_build="--no-site" not in extra,
            project=Project(root),
        )
    return subprocess.CompletedProcess(["build_book", profile, *extra], status, out.getvalue(), "")


def tree_digest(path: Path) -> dict[str, str]:
    return {
        p.relative_to(path).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(path.rglob("*"))
        if p.is_file()
    }



def quick_html(root: Path) -> Path:
    return root / "book" / "_build" / "quick" / "_build" / "html"

