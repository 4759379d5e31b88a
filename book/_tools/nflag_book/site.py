"""Build the site with Jupyter Book, atomically and only when something changed.

A new site is built in ``_build/.staging`` (seeded with the last good site and
doctrees, so Sphinx only re-reads what changed) and replaces ``_build/html`` only
when ``jupyter-book build -W`` succeeds: a failed build leaves the published site
exactly as it was.  A fingerprint of every input of the build is stored next to
the site, with the sha256 of every file of the built site; when the inputs are
unchanged *and* the site's files are exactly the ones built, the build is skipped
altogether.  A damaged site (a file deleted, truncated, edited or added) is
rebuilt from scratch: an incremental build would copy the damage into the new site.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from collections.abc import Callable
from contextlib import AbstractContextManager
from dataclasses import dataclass, field
from pathlib import Path

from nflag_book import cleanup
from nflag_book.project import (
    BUILD_DIR,
    CHAPTERS_DIR,
    FIGURES_DIR,
    GENERATED_INCLUDES_DIR,
    GENERATED_PAGES,
    TOC_FILE,
    TOOLS_DIR,
    Project,
    Tree,
)

# The staging directory's record of the Sphinx building into it (its process group),
# and what that Sphinx's command line holds (see stop_orphaned_sphinx).
SPHINX_GROUP_FILE = "sphinx.pgid"
_SPHINX_MARKER = b"nflag_book.parallel_build"

# Names in book/ that are not hand-written sources (never mirrored, never committed).
_NOT_SOURCES = {
    BUILD_DIR,
    TOOLS_DIR,
    CHAPTERS_DIR,
    FIGURES_DIR,
    GENERATED_INCLUDES_DIR,
    TOC_FILE,
    *GENERATED_PAGES,
    "__pycache__",
    ".ipynb_checkpoints",
}


def write_if_changed(path: Path, text: str) -> bool:
    """Write ``text`` unless the file already holds it (keeps mtimes for Sphinx)."""
    data = text.encode("utf-8")
    if path.is_file() and path.read_bytes() == data:
        return False
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    tmp.write_bytes(data)
    tmp.replace(path)
    return True


def mirror_sources(project: Project, tree: Tree) -> None:
    """Make ``tree.src`` hold the hand-written sources of ``book/`` (quick tree only)."""
    if not tree.mirrored:
        return
    tree.src.mkdir(parents=True, exist_ok=True)
    wanted: set[Path] = set()
    for path in _source_files(project.book):
        rel = path.relative_to(project.book)
        dst = tree.src / rel
        wanted.add(dst)
        if dst.is_file() and dst.read_bytes() == path.read_bytes():
            continue
        dst.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy2(path, dst)
    for path in _source_files(tree.src):
        if path not in wanted:
            path.unlink()


def _source_files(book: Path) -> list[Path]:
    out = []
    for child in sorted(book.iterdir()):
        if child.name in _NOT_SOURCES:
            continue
        if child.is_dir():
            out += [
                p for p in sorted(child.rglob("*")) if p.is_file() and "__pycache__" not in p.parts
            ]
        elif child.is_file():
            out.append(child)
    return out


def fingerprint(project: Project, tree: Tree, extra: dict[str, str]) -> tuple[str, str]:
    """(content fingerprint, configuration fingerprint) of the site's inputs.

    ``extra`` adds facts that are not files (e.g. each chapter's cache key), so the
    execution report is rebuilt when a chapter ran again with identical output.
    The execution report itself is left out: it is written only when the site is
    rebuilt anyway.
    """
    from nflag.paper import numbering

    # The book's Sphinx extensions shape every page: the {paper} role (its code and the
    # paper's numbers) and the header buttons.
    here = Path(__file__).parent
    config_files = [project.config, project.lock, tree.toc, here / "paper_refs.py",
                    here / "buttons.py", Path(numbering.__file__), numbering.DATA]
    h_config = hashlib.sha256()
    for path in config_files:
        h_config.update(path.name.encode() + b"\0" + (path.read_bytes() if path.exists() else b""))
    static = tree.src / "_static"
    if static.is_dir():
        for path in sorted(static.rglob("*")):
            if path.is_file():
                h_config.update(
                    str(path.relative_to(tree.src)).encode() + b"\0" + path.read_bytes()
                )
    h = hashlib.sha256(h_config.hexdigest().encode())
    for path in sorted(tree.src.rglob("*")):
        rel = path.relative_to(tree.src)
        if (
            not path.is_file()
            or rel.parts[0] in {BUILD_DIR, TOOLS_DIR}
            or "__pycache__" in rel.parts
        ):
            continue
        if rel.as_posix() == "execution-report.md" or path.name.endswith(".run.json"):
            continue
        h.update(rel.as_posix().encode() + b"\0" + hashlib.sha256(path.read_bytes()).digest())
    h.update(json.dumps(extra, sort_keys=True).encode())
    return h.hexdigest(), h_config.hexdigest()


def load_state(tree: Tree) -> dict:
    try:
        return json.loads(tree.site_state.read_text(encoding="utf-8"))
    except (FileNotFoundError, json.JSONDecodeError):
        return {}


def is_current(tree: Tree, content_fp: str) -> bool:
    """True when the site was built from inputs with fingerprint ``content_fp``.

    Says nothing about the built files themselves; see :func:`damage`.
    """
    state = load_state(tree)
    return state.get("fingerprint") == content_fp and (tree.html / "index.html").is_file()


def site_files(html: Path) -> dict[str, str]:
    """sha256 of every file of the site at ``html``, by path relative to it."""
    out = {}
    for path in sorted(html.rglob("*")):
        if path.is_file() or path.is_symlink():
            out[path.relative_to(html).as_posix()] = hashlib.sha256(path.read_bytes()).hexdigest()
    return out


def damage(project: Project, tree: Tree, limit: int = 5) -> str | None:
    """What differs between the built site on disk and the files recorded for it.

    None when every recorded file is there with its recorded content and nothing else
    is; otherwise a description naming up to ``limit`` paths.  A site without a
    recorded file list (none built yet, or built before the list was kept) counts as
    damaged only if it exists.
    """
    if not tree.html.is_dir():
        return None
    recorded = load_state(tree).get("files")
    if not isinstance(recorded, dict):
        return f"{project.rel(tree.html)} has no record of its files"
    problems = []
    on_disk = set()
    for path in sorted(tree.html.rglob("*")):
        if not (path.is_file() or path.is_symlink()):
            continue
        rel = path.relative_to(tree.html).as_posix()
        on_disk.add(rel)
        if rel not in recorded:
            problems.append(f"{project.rel(path)} (not part of the built site)")
            continue
        try:
            digest = hashlib.sha256(path.read_bytes()).hexdigest()
        except OSError as exc:
            problems.append(f"{project.rel(path)} (unreadable: {exc.strerror})")
            continue
        if digest != recorded[rel]:
            problems.append(f"{project.rel(path)} (changed since it was built)")
    problems += [
        f"{project.rel(tree.html / rel)} (missing)" for rel in sorted(set(recorded) - on_disk)
    ]
    if not problems:
        return None
    more = f" and {len(problems) - limit} more" if len(problems) > limit else ""
    return "; ".join(problems[:limit]) + more


@dataclass
class BuildResult:
    ok: bool
    seconds: float
    fresh: bool
    output: str
    # Pids of a killed build's Sphinx that this build stopped (stop_orphaned_sphinx).
    stopped: list[int] = field(default_factory=list)


def build(
    project: Project,
    tree: Tree,
    content_fp: str,
    config_fp: str,
    *,
    verbose: bool = False,
    fresh: bool = False,
    critical: Callable[[], AbstractContextManager] = contextlib.nullcontext,
    jobs: int = 1,
) -> BuildResult:
    """``jupyter-book build -W`` into staging; swap into place on success.

    Parameters
    ----------
    fresh
        Build from scratch even if the last site could seed an incremental build
        (it is damaged).
    critical
        Context manager that holds off interruptions while the new site is swapped in
        and its state recorded (:meth:`nflag_book.cleanup.Signals.critical`).
    jobs
        Cores Sphinx reads and writes on (:mod:`nflag_book.parallel_build`); the
        site is the same for any number.
    """
    state = load_state(tree)
    staging_build = tree.staging / BUILD_DIR
    stopped = stop_orphaned_sphinx(tree.staging)
    shutil.rmtree(tree.staging, ignore_errors=True)
    staging_build.mkdir(parents=True)
    # Incremental only when the configuration is the one the last good site was
    # built with; Sphinx would otherwise keep stale pages around the new config.
    fresh = fresh or not (
        state.get("config_fingerprint") == config_fp
        and tree.html.is_dir()
        and tree.doctrees.is_dir()
    )
    if not fresh:
        shutil.copytree(tree.html, staging_build / "html", symlinks=True)
        shutil.copytree(tree.doctrees, staging_build / ".doctrees", symlinks=True)
    cmd = [
        sys.executable,
        "-m",
        "nflag_book.parallel_build",
        str(jobs),
        "build",
        str(tree.src),
        "--path-output",
        str(tree.staging),
        "-W",
        "--keep-going",
    ]
    if fresh:
        cmd.append("--all")
    start = time.perf_counter()
    proc = run_group(cmd, cwd=project.root, capture=not verbose,
                     group_file=tree.staging / SPHINX_GROUP_FILE)
    seconds = time.perf_counter() - start
    output = "" if verbose else (proc.stdout + proc.stderr)
    if proc.returncode != 0 or not (staging_build / "html" / "index.html").is_file():
        return BuildResult(False, seconds, fresh, output, stopped)
    with critical():
        _swap(tree, staging_build)
        state = {
            "fingerprint": content_fp,
            "config_fingerprint": config_fp,
            "files": site_files(tree.html),
        }
        write_if_changed(tree.site_state, json.dumps(state, indent=2, sort_keys=True) + "\n")
    return BuildResult(True, seconds, fresh, output, stopped)


def run_group(cmd: list[str], *, cwd: Path, capture: bool,
              group_file: Path | None = None) -> subprocess.CompletedProcess:
    """Run ``cmd`` in a process group of its own, and leave nothing of it running.

    Sphinx reading and writing in parallel works in forked children: killing only the
    process started would leave them writing into the staging directory.  In a group of
    its own, the command does not see the terminal's Ctrl-C either: the runner's
    handler decides (:class:`nflag_book.cleanup.Signals`), and this function kills.
    A SIGKILL of the runner itself kills nothing else, here as for the kernels' workers.

    Parameters
    ----------
    cmd : list of str
        The command.
    cwd : pathlib.Path
        Its working directory.
    capture : bool
        Collect its standard output and error (else they go to this process's).
    group_file : pathlib.Path, optional
        Where to write the command's process group id while it runs (for
        :func:`stop_orphaned_sphinx`).

    Returns
    -------
    subprocess.CompletedProcess
        Its exit status and, when captured, its output (else empty strings).

    Raises
    ------
    BaseException
        Whatever interrupted the wait (``KeyboardInterrupt``, the runner's
        ``BuildInterrupted``), after the whole group has been killed and reaped.
    """
    pipe = subprocess.PIPE if capture else None
    with subprocess.Popen(cmd, cwd=cwd, stdout=pipe, stderr=pipe, text=True,
                          start_new_session=True) as proc:  # its exit closes the pipes
        if group_file is not None:
            group_file.write_text(f"{proc.pid}\n", encoding="utf-8")
        try:
            stdout, stderr = proc.communicate()
        except BaseException:
            with contextlib.suppress(OSError):
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()  # reaped here: on a KeyboardInterrupt Popen's exit waits only briefly
            raise
    # A child the command left behind (none should) would outlive the build.
    with contextlib.suppress(OSError):
        os.killpg(proc.pid, signal.SIGKILL)
    return subprocess.CompletedProcess(cmd, proc.returncode, stdout or "", stderr or "")


def stop_orphaned_sphinx(staging: Path) -> list[int]:
    """Kill what still runs of the Sphinx build a killed runner started in ``staging``.

    A runner killed outright (SIGKILL) cannot stop the Sphinx it started, which then
    runs on, writing into the staging directory; the next build calls this before it
    clears that directory, so that nothing writes into its own.

    Parameters
    ----------
    staging : pathlib.Path
        The tree's staging directory (:attr:`nflag_book.project.Tree.staging`).

    Returns
    -------
    list of int
        The pids killed (none when the last build ended or was stopped properly).
    """
    try:
        pgid = int((staging / SPHINX_GROUP_FILE).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return []
    orphans = cleanup.group_processes(pgid, _SPHINX_MARKER)
    cleanup.kill(orphans)
    return orphans


def _swap(tree: Tree, staging_build: Path) -> None:
    previous = tree.build / ".previous"
    shutil.rmtree(previous, ignore_errors=True)
    previous.mkdir(parents=True)
    for name in ("html", ".doctrees"):
        if (tree.build / name).exists():
            (tree.build / name).rename(previous / name)
    for name in ("html", ".doctrees"):
        (staging_build / name).rename(tree.build / name)
    shutil.rmtree(previous, ignore_errors=True)
    shutil.rmtree(tree.staging, ignore_errors=True)


def sphinx_errors(output: str, limit: int = 40) -> str:
    """The warning/error lines of a failed Jupyter Book run, without the noise."""
    keep = []
    for line in output.splitlines():
        low = line.lower()
        if (
            ("warning" in low or "error" in low or "exception" in low)
            and "MdParserConfig" not in line
            and "NbParserConfig" not in line
        ):
            keep.append(line.rstrip())
    if not keep:
        keep = output.strip().splitlines()[-limit:]
    return "\n".join(keep[:limit])
