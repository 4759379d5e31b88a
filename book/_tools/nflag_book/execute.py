"""Execute one chapter with papermill and make the result reproducible.

:func:`run` is called in a worker process (the runner uses two at a time).  It
converts the MyST text notebook to ``.ipynb`` in memory, runs it with the chapter's
parameters in a fresh kernel (forked from the worker's zygote,
:mod:`nflag_book.warm_kernel`), strips what differs from run to run (papermill's
timings, random cell ids), and writes the notebook and the chapter's figures into
a scratch directory.  Only the runner moves them into the book, and only if the
run succeeded.

After the chapter's last cell, one more cell (removed again before the notebook is
saved) lists the files of the ``nflag`` package among the kernel's ``sys.modules``:
the modules the chapter's cache key covers (see :mod:`nflag_book.cachekey`).
"""

from __future__ import annotations

import json
import logging
import os
import re
import shutil
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from nflag_book import warm_kernel
from nflag_book.cleanup import OWNER_ENV, kernel_dir

_ANSI_RE = re.compile(r"\x1b\[[0-9;]*[A-Za-z]")

_MODULES_MARK = "nflag-book-imported-modules:"
# Runs in the chapter's kernel after its last cell; leaves no name behind.
_MODULES_CELL = """\
def _nflag_book_modules(package):
    import json, os, sys
    package = os.path.realpath(package)
    found = set()
    for module in list(sys.modules.values()):
        path = getattr(module, "__file__", None)
        if isinstance(path, str):
            path = os.path.realpath(path)
            if path.startswith(package + os.sep):
                found.add(os.path.relpath(path, os.path.dirname(package)).replace(os.sep, "/"))
    print(@MARK@ + json.dumps(sorted(found)))
_nflag_book_modules(@PACKAGE@)
del _nflag_book_modules
"""


@dataclass(frozen=True)
class Job:
    chapter_id: str
    notebook: Path
    params: dict[str, Any]
    work: Path
    cwd: Path
    env: dict[str, str]
    timeout: float | None = None
    # The nflag package whose imported modules are listed after the run.
    package: Path | None = None


@dataclass
class Failure:
    """Where and why a chapter failed."""

    summary: str
    cell_index: int | None = None
    cell_source: str = ""
    source_line: int | None = None
    error: str = ""
    traceback: str = ""


@dataclass
class Outcome:
    chapter_id: str
    ok: bool
    seconds: float
    notebook: Path
    figures: Path
    failure: Failure | None = None
    log: list[str] = field(default_factory=list)
    # Files of the package the kernel had imported, relative to the package's parent.
    modules: list[str] = field(default_factory=list)


#: Variables no kernel has: this machine sets PYTHONDONTWRITEBYTECODE, and a kernel that
#: cannot cache bytecode re-compiles numpy/scipy/matplotlib imports on every start (2-3x
#: slower); without MPLBACKEND a kernel has the inline backend, which glue needs to
#: capture images.
KERNEL_UNSET = ("PYTHONDONTWRITEBYTECODE", "MPLBACKEND")
#: Values every kernel has: one BLAS thread (two kernels share two cores, and a fixed
#: thread count keeps floating-point reductions, hence printed digits, reproducible)
#: and a fixed hash seed.
KERNEL_FIXED = {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1", "MKL_NUM_THREADS": "1",
                "PYTHONHASHSEED": "0"}


def kernel_environment(base: dict[str, str], extra: dict[str, str]) -> dict[str, str]:
    """The environment a chapter's kernel runs in: ``base`` and ``extra``, without
    :data:`KERNEL_UNSET`, with :data:`KERNEL_FIXED`."""
    env = {k: v for k, v in {**base, **extra}.items() if k not in KERNEL_UNSET}
    env.update(KERNEL_FIXED)
    return env


def run(job: Job) -> Outcome:
    """Execute ``job`` and return its outcome (never raises for chapter errors).

    It replaces the environment of the process it runs in with ``job.env`` (and the
    kernel's own IPython directory): the runner calls it in a worker process of its own.
    """
    import jupytext
    import nbformat
    import papermill
    from papermill.exceptions import PapermillExecutionError
    from traitlets.config import Config

    warm_kernel.install()
    # papermill re-parses the parameters cell with a regex that trips on comments
    # containing "=" and then warns, although it injects the values all the same;
    # the manifest check (nflag_book.manifest, with ast) is the authority here.
    logging.getLogger("papermill").setLevel(logging.ERROR)
    out_nb = job.work / f"{job.chapter_id}.ipynb"
    figures = Path(job.env["NFLAG_FIGURES_DIR"])
    figures.mkdir(parents=True, exist_ok=True)
    os.environ.clear()
    os.environ.update(job.env)
    text = job.notebook.read_text(encoding="utf-8")
    nb = jupytext.reads(text, fmt="md:myst")
    if job.package is not None:
        nb.cells.append(_modules_cell(job.package))
    # Talk to the kernel over Unix sockets, not TCP on localhost: nothing listens on a
    # port, and ipykernel has no reason to warn about unencrypted TCP.  A short
    # directory under /tmp keeps socket paths below the 107-byte limit.  It is named
    # after the runner, and holds the connection file too (else a mkstemp file in
    # /tmp), so that the runner can remove everything the kernel leaves behind if
    # this worker is killed.
    sockets = kernel_dir(int(job.env.get(OWNER_ENV) or os.getppid()))
    # An empty IPython profile of the kernel's own: a reader's startup files or kernel
    # config (an InlineBackend.rc, say) must not change what a chapter computes or draws.
    os.environ["IPYTHONDIR"] = str(sockets / "ipython")
    config = Config()
    config.KernelManager.transport = "ipc"
    config.KernelManager.ip = str(sockets / "k")
    config.KernelManager.connection_file = str(sockets / "kernel.json")
    start = time.perf_counter()
    try:
        executed = papermill.execute_notebook(
            nb,
            str(out_nb),
            parameters=job.params,
            kernel_name="python3",
            progress_bar=False,
            log_output=False,
            request_save_on_cell_execute=False,
            start_timeout=120,
            execution_timeout=job.timeout,
            cwd=str(job.cwd),
            config=config,
            # Every output is in hand when the last cell returns (figures are written
            # by the cells themselves), so the kernel is killed rather than asked to
            # stop: a polite shutdown waits on matplotlib's and IPython's exit hooks,
            # ~0.3 s a chapter.
            shutdown_kernel="immediate",
            # jupyter_client interrupts a kernel before stopping it, and ipykernel logs
            # that as "ERROR | KeyboardInterrupt caught in kernel" on every good build.
            # A cell's error reaches the runner as the cell's output, not via this log.
            extra_arguments=["--IPKernelApp.log_level=CRITICAL"],
        )
    except PapermillExecutionError as exc:
        seconds = time.perf_counter() - start
        failure = Failure(
            summary=f"{exc.ename}: {exc.evalue}",
            cell_index=exc.cell_index,
            cell_source=exc.source,
            source_line=_line_in_source(text, exc.source),
            error=f"{exc.ename}: {exc.evalue}",
            traceback=_ANSI_RE.sub("", "\n".join(exc.traceback)),
        )
        return Outcome(job.chapter_id, False, seconds, out_nb, figures, failure)
    except Exception as exc:  # kernel died, timed out, could not start...
        seconds = time.perf_counter() - start
        failure = Failure(
            summary=f"{type(exc).__name__}: {_ANSI_RE.sub('', str(exc)).strip()[:2000]}",
            traceback=_ANSI_RE.sub("", traceback.format_exc()),
        )
        return Outcome(job.chapter_id, False, seconds, out_nb, figures, failure)
    finally:
        shutil.rmtree(sockets, ignore_errors=True)
    seconds = time.perf_counter() - start
    modules: list[str] = []
    if job.package is not None:
        listed = _imported_modules(executed.cells.pop())
        if listed is None:
            failure = Failure(
                summary="the kernel did not list the nflag modules it imported "
                "(the chapter's last cell changed sys.stdout or sys.modules?)"
            )
            return Outcome(job.chapter_id, False, seconds, out_nb, figures, failure)
        modules = listed
    normalize(executed, job.chapter_id)
    nbformat.write(executed, str(out_nb))
    return Outcome(job.chapter_id, True, seconds, out_nb, figures, modules=modules)


def _modules_cell(package: Path) -> Any:
    """The cell that lists, after the chapter's last, the modules of ``package`` imported."""
    import nbformat

    source = _MODULES_CELL.replace("@MARK@", repr(_MODULES_MARK)).replace(
        "@PACKAGE@", repr(str(package)))
    return nbformat.v4.new_code_cell(source, metadata={"tags": ["remove-cell"]})


def _imported_modules(cell: Any) -> list[str] | None:
    """The module list the appended cell printed, or None if it is not there."""
    for output in cell.get("outputs", []):
        if output.get("output_type") == "stream" and output.get("name") == "stdout":
            for line in output.get("text", "").splitlines():
                if line.startswith(_MODULES_MARK):
                    try:
                        names = json.loads(line[len(_MODULES_MARK) :])
                    except json.JSONDecodeError:
                        return None
                    if isinstance(names, list) and all(isinstance(n, str) for n in names):
                        return names
    return None


def normalize(nb: Any, chapter_id: str) -> None:
    """Remove everything from an executed notebook that changes between identical runs."""
    nb.metadata.pop("papermill", None)
    # jupytext's header records the jupytext version and the text format: noise here.
    nb.metadata.pop("jupytext", None)
    nb.metadata["nflag_book"] = {"chapter": chapter_id}
    nb.nbformat, nb.nbformat_minor = 4, 5
    injected = False
    for index, cell in enumerate(nb.cells):
        cell["id"] = f"cell-{index}"
        cell.metadata.pop("papermill", None)
        cell.metadata.pop("execution", None)
        tags = cell.metadata.get("tags", [])
        if "injected-parameters" in tags:
            injected = True
            cell.source = cell.source.replace(
                "# Parameters", "# Parameters of this build (from book/manifest.yml)", 1
            )
            # Folded like every code cell: the prose says in words which cell a chapter
            # computes with; the values are one click away.
            if "hide-input" not in tags:
                cell.metadata["tags"] = [*tags, "hide-input"]
    if injected:
        # The page shows the parameters it was computed with, once: the notebook's own
        # defaults (for interactive use) would only confuse a reader.
        for cell in nb.cells:
            tags = cell.metadata.get("tags", [])
            if "parameters" in tags and "remove-cell" not in tags:
                cell.metadata["tags"] = [*tags, "remove-cell"]


def _line_in_source(text: str, cell_source: str) -> int | None:
    """1-based line of the notebook text where a failing cell's code starts."""
    lines = [ln for ln in cell_source.splitlines() if ln.strip()]
    if not lines:
        return None
    pos = text.find(cell_source.strip())
    if pos < 0:
        pos = text.find(lines[0])
    return None if pos < 0 else text.count("\n", 0, pos) + 1


def format_failure(outcome: Outcome, rel) -> str:
    """The message ``make book`` prints for a failed chapter."""
    f = outcome.failure
    assert f is not None
    where = f"notebooks/{outcome.chapter_id}.md"
    lines = [f"ERROR: chapter {outcome.chapter_id} failed"]
    if f.cell_index is not None:
        loc = f"{where}:{f.source_line}" if f.source_line else where
        lines[0] += f" in the cell at {loc} (cell {f.cell_index} of the executed notebook)"
        lines.append("  the cell:")
        src = f.cell_source.splitlines()
        lines += [f"    | {ln}" for ln in src[:15]]
        if len(src) > 15:
            lines.append(f"    | ... ({len(src) - 15} more lines)")
    lines.append(f"  the error: {f.summary}")
    if f.traceback:
        tb = f.traceback.strip().splitlines()
        lines.append("  traceback (last lines):")
        lines += [f"    {ln}" for ln in tb[-12:]]
    if outcome.notebook.exists():
        lines.append(f"  partly executed notebook: {rel(outcome.notebook)}")
    return "\n".join(lines)
