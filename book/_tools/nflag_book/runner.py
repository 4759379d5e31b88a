"""The build: manifest -> executed chapters -> generated pages -> site.

:func:`build_book` is what ``make book`` (profile ``full``) and ``make test``
(profile ``quick``) run.  It prints, chapter by chapter, whether the chapter was
executed or reused and why, and returns the process exit status.

Under the tree's lock a build has three steps, each a function of its own:
:func:`plan_build` decides for every chapter whether it is reused or runs, and
why (a :class:`Plan`); :func:`execute_plan` runs the planned chapters in worker
processes and accepts their outputs (:class:`Results`); :func:`publish` writes the
generated pages and builds the site.

Ctrl-C (SIGINT) or SIGTERM stops it within a second or two, workers and kernels
included (see :mod:`nflag_book.cleanup`): a chapter is recorded as done only once
its outputs are in place, so an interrupted build leaves the cache and the site as
a consistent earlier state, and the next build runs what did not finish.
"""

from __future__ import annotations

import concurrent.futures as cf
import errno
import fcntl
import hashlib
import json
import math
import multiprocessing
import os
import shutil
import time
from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from nflag.plot.provenance import (
    FIGURES_DIR_ENV,
    FORMATS,
    GIT_COMMIT_ENV,
    GitInfo,
    git_info,
    nflag_version,
    params_hash,
)
from nflag_book import buttons, cachekey, cleanup, execute, links, manifest, pages, site
from nflag_book.project import GENERATED_INCLUDES_DIR, Project, Tree


def say(message: str) -> None:
    print(message, flush=True)


def read_json(path: Path) -> dict[str, Any] | None:
    try:
        return json.loads(path.read_text(encoding="utf-8"))
    except (FileNotFoundError, json.JSONDecodeError):
        return None


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def outputs_intact(tree: Tree, record: dict[str, Any]) -> str | None:
    """None when the recorded outputs are on disk unchanged, else what is wrong."""
    nb = tree.executed(record["chapter"])
    if not nb.is_file():
        return f"executed notebook {nb.name} missing"
    if sha256(nb) != record.get("notebook_sha256"):
        return f"executed notebook {nb.name} modified"
    for label, files in record.get("figures", {}).items():
        for fmt, digest in files.items():
            path = tree.figures / f"{label}.{fmt}"
            if not path.is_file():
                return f"figure file {path.name} missing"
            if sha256(path) != digest:
                return f"figure file {path.name} modified"
    return None


def chapter_title(path: Path) -> str:
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("# "):
            return line[2:].strip()
    return path.stem


def available_cores() -> int:
    """The cores this process may run on (its CPU affinity; not a cgroup's CPU quota).

    Returns
    -------
    int
        At least 1.
    """
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1


def build_book(
    profile: str,
    *,
    jobs: int | None = None,
    force: bool = False,
    verbose: bool = False,
    site_build: bool = True,
    project: Project | None = None,
) -> int:
    """Build ``profile``'s tree and return the exit status.

    Parameters
    ----------
    profile : str
        ``"full"`` (the book) or ``"quick"`` (the test build).
    jobs : int, optional
        Chapters executed at once; default one more than the cores
        (:func:`available_cores`).  Sphinx then reads and writes the site on as many
        processes, at most one a core.
    force : bool
        Execute every chapter, ignoring the cache.
    verbose : bool
        Show Jupyter Book's own output.
    site_build : bool
        Build the site after the chapters (``False``: ``--no-site``).
    project : Project, optional
        The project; default the one this process runs in.

    Returns
    -------
    int
        0 done; 1 a chapter or the site build failed, or a file could not be
        written (read-only, permission, a file in the way); 2 the manifest is invalid;
        130 or 143 interrupted by SIGINT or SIGTERM (128 + the signal number).
    """
    project = project or Project.locate()
    # One chapter more than cores: a kernel's start and stop leave its core idle for
    # ~0.3 s a chapter (an empty notebook: 0.68 s of wall time, 0.39 s of CPU), which
    # the extra chapter fills.  Measured here on 2 cores, alternating runs of every
    # chapter of the full book, 3 workers against 2 took 6-7 % less time on average
    # (five pairs in one session; four in the next, 37.3 s against 39.6 s, three of them
    # faster), inside the machine's own spread of 15 %.  `make test` asks for one a core:
    # its other step fills those gaps.
    jobs = available_cores() + 1 if jobs is None else jobs
    tree = project.tree(profile)
    owner = os.getpid()
    with cleanup.Signals() as signals:
        try:
            stale = cleanup.sweep_stale_dirs()
            if stale:
                say(
                    f"  removed {len(stale)} kernel director(ies) left in "
                    f"{stale[0].parent} by a build that was killed"
                )
            tree.build.mkdir(parents=True, exist_ok=True)
            # Two builds of the same tree at once (two terminals, an editor's hook) would
            # delete each other's staging and scratch directories: the second one waits.
            with open(tree.build / ".build.lock", "w") as lock:
                try:
                    fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
                except BlockingIOError:
                    say(f"waiting for another build of {project.rel(tree.build)} to finish...")
                    fcntl.flock(lock, fcntl.LOCK_EX)
                return _build_locked(
                    project, tree, profile, jobs, force, verbose, site_build, signals
                )
        except cleanup.BuildInterrupted as exc:
            signals.hold()
            say(
                f"INTERRUPTED by {exc.name}: build stopped. Chapters that did not finish "
                "are not recorded and run again next time; the cache and the site at "
                f"{project.rel(tree.html)} are as the last finished step left them."
            )
            return exc.exit_status
        except OSError as exc:
            message = file_system_error(project, exc)
            if message is None:
                raise
            say(message)
            return 1
        finally:
            # Every exit path: no kernel of this build may outlive it, nor its files.
            signals.hold()
            cleanup.kill(cleanup.owned_processes(owner))
            cleanup.remove_owned_dirs(owner)


# What to do about the file-system errors a user can fix; anything else is a bug
# and keeps its traceback.
_FS_ADVICE = {
    errno.EROFS: "the file system is read-only; build in a writable copy of the project",
    errno.EACCES: "permission denied; make it writable for you (see ls -ld) or build as its owner",
    errno.EPERM: "not permitted; make it writable for you (see ls -ld) or build as its owner",
    errno.ENOSPC: "the disk is full; free some space and build again",
    errno.EDQUOT: "the disk quota is exceeded; free some space and build again",
    errno.EISDIR: "a directory is where the build writes a file; remove the directory",
}
_IN_THE_WAY = (errno.ENOTDIR, errno.EEXIST)


def file_system_error(project: Project, exc: OSError) -> str | None:
    """One line naming the path and what to do, or None if ``exc`` is not such an error."""
    if exc.filename is None or exc.errno not in (*_FS_ADVICE, *_IN_THE_WAY):
        return None
    path = Path(os.fsdecode(exc.filename))
    if exc.errno in _IN_THE_WAY:
        # The error names the path being created; the culprit is the first part of it
        # that exists and is not a directory.
        culprit = next(
            (p for p in [*reversed(path.parents), path] if p.exists() and not p.is_dir()), None
        )
        if culprit is None:
            return None
        return (
            f"ERROR: cannot create {project.rel(path)}: {project.rel(culprit)} is a file where "
            f"the build needs a directory; move or delete it (make clean removes all "
            f"build output) and build again"
        )
    return f"ERROR: cannot write {project.rel(path)}: {_FS_ADVICE[exc.errno]} ({exc.strerror})"


@dataclass(frozen=True)
class Context:
    """What every step of one build reads: the tree, the profile, the code it runs."""

    project: Project
    tree: Tree
    profile: str
    book: manifest.Manifest
    git: GitInfo
    version: str
    # Hashed before any chapter runs: a module edited during the build is recorded
    # with its old hash, so the next build sees the change.
    nflag_files: dict[str, str]


@dataclass(frozen=True)
class Run:
    """A chapter the plan executes, with its cache key and the reason it runs."""

    chapter: manifest.Chapter
    key: cachekey.CacheKey
    reason: str


@dataclass(frozen=True)
class Plan:
    """What the build does with each chapter of the manifest, and why.

    ``reused`` holds the run records of the chapters whose cache key and outputs are
    unchanged, in manifest order; ``runs`` the chapters to execute, longest first (by
    the last run's time, unknown counts as long): with two workers this keeps one
    long chapter from starting last and finishing alone.
    """

    reused: dict[str, dict[str, Any]]
    runs: list[Run]


@dataclass
class Results:
    """Where the chapters stand after :func:`execute_plan`."""

    # Run record of every chapter that is done (reused or executed), by id.
    records: dict[str, dict[str, Any]]
    # ("reused" or "executed", the reason it ran) by chapter id.
    statuses: dict[str, tuple[str, str]]
    failures: list[str] = field(default_factory=list)


def _build_locked(
    project: Project,
    tree: Tree,
    profile: str,
    jobs: int,
    force: bool,
    verbose: bool,
    site_build: bool,
    signals: cleanup.Signals,
) -> int:
    """The build proper, under the tree's lock: plan, execute, publish."""
    t0 = time.perf_counter()
    try:
        book = manifest.load(project)
    except manifest.ManifestError as exc:
        say(f"ERROR: {exc}")
        return 2
    ctx = _prepare(project, tree, profile, book)
    plan = plan_build(ctx, force=force)
    results = execute_plan(ctx, plan, jobs, signals)
    if results.failures:
        say(
            f"FAILED: {len(results.failures)} chapter(s) failed: "
            f"{', '.join(sorted(results.failures))}. "
            f"The site at {project.rel(tree.html)} was left untouched."
        )
        return 1
    _remove_orphans(project, tree, book, results.records)
    return publish(ctx, results, site_build=site_build, verbose=verbose, signals=signals, t0=t0,
                   jobs=jobs)


def _prepare(project: Project, tree: Tree, profile: str, book: manifest.Manifest) -> Context:
    """Lay out the tree's sources and table of contents; fix what the build runs."""
    site.mirror_sources(project, tree)
    site.write_if_changed(tree.toc, book.toc_yaml())
    tree.chapters.mkdir(parents=True, exist_ok=True)
    tree.figures.mkdir(parents=True, exist_ok=True)
    ctx = Context(
        project=project,
        tree=tree,
        profile=profile,
        book=book,
        git=git_info(project.root, toplevel=True),
        version=nflag_version(),
        nflag_files=cachekey.package_files(project.package),
    )
    say(
        f"nflag book [{profile}]: {len(book.chapters)} chapter(s); nflag {ctx.version}, "
        f"commit {pages.short_commit(ctx.git.commit)}"
    )
    return ctx


# ---- plan ------------------------------------------------------------------------------


def plan_build(ctx: Context, *, force: bool = False) -> Plan:
    """Decide, chapter by chapter, whether to reuse it or run it (and say which)."""
    reused: dict[str, dict[str, Any]] = {}
    runs: list[tuple[float, int, Run]] = []
    for ch in ctx.book.chapters:
        key = cachekey.chapter_key(ctx.project, ch.id, ch.params(ctx.profile))
        record = read_json(ctx.tree.record(ch.id))
        reasons = ["--force"] if force else _stale_reasons(ctx, ch, key, record)
        if reasons:
            last = float(record["seconds"]) if record else math.inf
            size = ctx.project.notebook(ch.id).stat().st_size
            runs.append((last, size, Run(ch, key, "; ".join(reasons))))
            continue
        reused[ch.id] = record
        ran = pages.short_commit(record["git_commit"])
        digest = record["cache_key"]["digest"]
        say(
            f"  [{ch.id}] reused   -- cache key {digest[:12]} unchanged "
            f"(ran {record['seconds']:.1f} s at commit {ran})"
        )
    # Longest first, so that no worker is left alone with a long chapter at the end: by
    # the last run's time, and chapters never run (a fresh clone) first, longest source
    # first (here that order ends the chapters 0.7 s sooner than the manifest's).
    runs.sort(key=lambda item: (-item[0], -item[1]))
    return Plan(reused=reused, runs=[run for _, _, run in runs])


def _stale_reasons(
    ctx: Context, ch: manifest.Chapter, key: cachekey.CacheKey, record: dict[str, Any] | None
) -> list[str]:
    """Why the chapter must run again; empty when its record and outputs still hold."""
    reasons = cachekey.stale_reasons(
        ctx.project, ch.id, record and record.get("cache_key"), key, ctx.nflag_files
    )
    if reasons:
        return reasons
    broken = outputs_intact(ctx.tree, record)
    return [] if broken is None else [broken]


# ---- execute ---------------------------------------------------------------------------


def execute_plan(ctx: Context, plan: Plan, jobs: int, signals: cleanup.Signals) -> Results:
    """Run the planned chapters in worker processes; accept each one's outputs as it ends."""
    results = Results(
        records=dict(plan.reused), statuses={cid: ("reused", "") for cid in plan.reused}
    )
    if not plan.runs:
        return results
    workers = max(1, min(jobs, len(plan.runs)))
    say(f"  executing {len(plan.runs)} chapter(s) with {workers} worker(s)...")
    base_env = {**os.environ, cleanup.OWNER_ENV: str(os.getpid())}
    pending: dict[cf.Future, Run] = {}
    pool = cf.ProcessPoolExecutor(
        max_workers=workers,
        mp_context=multiprocessing.get_context("fork"),
        initializer=cleanup.worker_init,
        initargs=(os.getpid(),),
    )
    try:
        for run in plan.runs:
            pending[pool.submit(execute.run, _job(ctx, run.chapter, base_env))] = run
        for fut in cf.as_completed(pending):
            _collect(ctx, pending[fut], fut, results, signals)
    except BaseException:
        signals.hold()
        _stop_pool(pool)
        _discard_unfinished(ctx.tree, pending.values(), results)
        raise
    pool.shutdown(wait=True)
    return results


def _job(ctx: Context, ch: manifest.Chapter, base_env: dict[str, str]) -> execute.Job:
    """A chapter's execution, in a fresh scratch directory of its own."""
    work = ctx.tree.work / ch.id
    shutil.rmtree(work, ignore_errors=True)
    work.mkdir(parents=True)
    pythonpath = os.pathsep.join(
        [str(ctx.project.root), str(ctx.project.tools)]
        + ([base_env["PYTHONPATH"]] if base_env.get("PYTHONPATH") else [])
    )
    env = execute.kernel_environment(
        base_env,
        {
            FIGURES_DIR_ENV: str(work / "figures"),
            GIT_COMMIT_ENV: ctx.git.commit,
            # The project's own nflag first: the code hashed is the code run.
            "PYTHONPATH": pythonpath,
        },
    )
    return execute.Job(
        ch.id,
        ctx.project.notebook(ch.id),
        ch.params(ctx.profile),
        work,
        cwd=ctx.project.notebooks,
        env=env,
        timeout=ch.timeout or 600,
        package=ctx.project.package,
    )


def _collect(
    ctx: Context, run: Run, fut: cf.Future, results: Results, signals: cleanup.Signals
) -> None:
    """Record a finished chapter: its outputs moved into the tree, or its failure."""
    ch = run.chapter
    try:
        outcome = fut.result()
    except Exception as exc:  # the worker process itself died
        results.failures.append(ch.id)
        say(f"ERROR: chapter {ch.id}: its worker process failed: {exc!r}")
        return
    if not outcome.ok:
        results.failures.append(ch.id)
        say(execute.format_failure(outcome, ctx.project.rel))
        return
    # Moving outputs and writing the record finish even if a signal arrives: a
    # record is written last and always describes files that are in place.
    with signals.critical():
        cache_key = cachekey.record_key(run.key, outcome.modules, ctx.nflag_files)
        problem = _accept(ctx, ch, cache_key, outcome, results.records)
    if problem is not None:
        results.failures.append(ch.id)
        say(f"ERROR: chapter {ch.id}: {problem}")
        return
    results.records[ch.id] = read_json(ctx.tree.record(ch.id))
    results.statuses[ch.id] = ("executed", run.reason)
    say(f"  [{ch.id}] executed in {outcome.seconds:.1f} s -- {run.reason}")


def _discard_unfinished(tree: Tree, runs: Iterable[Run], results: Results) -> None:
    """After an interrupt: remove the scratch directories of chapters that did not end."""
    finished = set(results.statuses) | set(results.failures)
    unfinished = sorted(run.chapter.id for run in runs if run.chapter.id not in finished)
    for ch_id in unfinished:
        shutil.rmtree(tree.work / ch_id, ignore_errors=True)
    if unfinished:
        say(f"  stopped {len(unfinished)} unfinished chapter(s): {', '.join(unfinished)}")


# ---- publish ---------------------------------------------------------------------------


def publish(
    ctx: Context,
    results: Results,
    *,
    site_build: bool,
    verbose: bool,
    signals: cleanup.Signals,
    t0: float,
    jobs: int = 1,
) -> int:
    """Write the generated pages and build the site unless it is current (or not wanted).

    Sphinx reads and writes the pages on ``jobs`` processes, at most one a core (it
    waits on nothing, so more would only share them).
    """
    project, tree = ctx.project, ctx.tree
    _write_pages(ctx, results.records)
    if not site_build:
        say(f"  site not built (--no-site); done in {time.perf_counter() - t0:.1f} s")
        return 0
    extra = {
        ch.id: [results.records[ch.id]["cache_key"]["digest"], results.records[ch.id]["git_commit"]]
        for ch in ctx.book.chapters
    }
    extra["__build_commit__"] = [ctx.git.commit]
    content_fp, config_fp = site.fingerprint(project, tree, extra)
    index = tree.html / "index.html"
    # The built files themselves are checked, not only the inputs: a site someone
    # edited, truncated or half-deleted must not be reported as up to date.
    damaged = site.damage(project, tree)
    if damaged is None and site.is_current(tree, content_fp):
        say("  site up to date (nothing changed since it was built) -- not rebuilt")
        say(f"done in {time.perf_counter() - t0:.1f} s; site: {index}")
        return 0
    if damaged is not None:
        say(f"  site damaged: {damaged} -- rebuilding it from scratch")
    _write_report(ctx, results)

    say("  building the site with Jupyter Book (-W)...")
    sphinx_jobs = min(jobs, available_cores())
    result = site.build(
        project,
        tree,
        content_fp,
        config_fp,
        verbose=verbose,
        fresh=damaged is not None,
        critical=signals.critical,
        jobs=sphinx_jobs,
    )
    if result.stopped:
        say(f"  stopped the Sphinx of a killed build (pids {', '.join(map(str, result.stopped))})")
    if not result.ok:
        say("ERROR: the Jupyter Book build failed (warnings count as errors):")
        say(site.sphinx_errors(result.output))
        say(
            f"FAILED: site not updated; the previous site at {project.rel(tree.html)} is untouched."
        )
        return 1
    kind = "full" if result.fresh else "incremental"
    processes = "1 process" if sphinx_jobs == 1 else f"{sphinx_jobs} processes"
    say(f"  site built in {result.seconds:.1f} s ({kind} build, Sphinx on {processes})")
    say(f"done in {time.perf_counter() - t0:.1f} s; site: {index}")
    return 0


def _write_pages(ctx: Context, records: dict[str, dict[str, Any]]) -> None:
    """The Figures page, its BibTeX, the citation include and the notebooks' sources."""
    project, tree, git = ctx.project, ctx.tree, ctx.git
    cite = pages.Citation.load(project.citation)
    figs = _figures_in_order(tree, ctx.book, records)
    sources = {ch.id: project.notebook(ch.id).read_text(encoding="utf-8")
               for ch in ctx.book.chapters}
    titles = {cid: chapter_title(project.notebook(cid)) for cid in sources}
    names = {label: name for text in sources.values()
             for label, name in pages.figure_names(text).items()}
    cite = replace(cite, url=cite.url or links.repository_url(project.config))
    fig_md, fig_bib = pages.figure_index(
        figs, titles, cite, git.year, names=names, site_url=links.site_url(project.config),
        numbers=pages.figure_numbers(list(sources.values())),
    )
    gen = tree.src / GENERATED_INCLUDES_DIR
    site.write_if_changed(tree.src / "figure-index.md", fig_md)
    site.write_if_changed(gen / "figures.bib", fig_bib)
    site.write_if_changed(
        gen / "citation.md", pages.citation_include(cite, ctx.version, git.commit, git.year)
    )
    _write_notebook_sources(gen / NOTEBOOK_SITE_SOURCES, sources)


# Copied into the site root by Sphinx (html_extra_path in _config.yml), so that a
# chapter's download menu can offer notebooks/<chapter>.md (nflag_book.buttons).
NOTEBOOK_SITE_SOURCES = Path("sources") / buttons.NOTEBOOK_SOURCES


def _write_notebook_sources(directory: Path, sources: dict[str, str]) -> None:
    """``directory/<chapter>.md`` for every chapter, and nothing else."""
    for cid, text in sources.items():
        site.write_if_changed(directory / f"{cid}.md", text)
    for path in sorted(directory.glob("*")):
        if path.stem not in sources or path.suffix != ".md":
            path.unlink()


def _write_report(ctx: Context, results: Results) -> None:
    """The execution report: each chapter's parameters, status, time and provenance."""
    rows = []
    for ch in ctx.book.chapters:
        r = results.records[ch.id]
        status, reason = results.statuses[ch.id]
        rows.append(
            {
                "chapter": ch.id,
                "params": r["params"],
                "status": status,
                "reason": reason,
                "seconds": r["seconds"],
                "cache_key": r["cache_key"]["digest"],
                "nflag_version": r["nflag_version"],
                "git_commit": r["git_commit"],
            }
        )
    site.write_if_changed(
        ctx.tree.src / "execution-report.md",
        pages.execution_report(rows, ctx.profile, ctx.git.commit),
    )


def _accept(
    ctx: Context,
    ch: manifest.Chapter,
    cache_key: dict[str, Any],
    outcome: execute.Outcome,
    records: dict[str, dict],
) -> str | None:
    """Check a successful run's figures and move its outputs into the tree.

    Returns a description of what is wrong, or None once the outputs are in place.
    """
    tree = ctx.tree
    params = ch.params(ctx.profile)
    problem, new_figs = _check_figures(ch, params, outcome, records)
    if problem is not None:
        return problem
    old = read_json(tree.record(ch.id)) or {}
    # The old record goes first: from here until the new one is written, the chapter
    # has no record, so a crash in between means "run again", never "reuse".
    tree.record(ch.id).unlink(missing_ok=True)
    for label, files in old.get("figures", {}).items():
        for fmt in files:
            (tree.figures / f"{label}.{fmt}").unlink(missing_ok=True)
    for label, files in new_figs.items():
        for fmt in files:
            shutil.move(outcome.figures / f"{label}.{fmt}", tree.figures / f"{label}.{fmt}")
    target = tree.executed(ch.id)
    shutil.move(outcome.notebook, target)
    record = {
        "chapter": ch.id,
        "profile": ctx.profile,
        "params": params,
        "cache_key": cache_key,
        "seconds": round(outcome.seconds, 3),
        "nflag_version": ctx.version,
        "git_commit": ctx.git.commit,
        "notebook_sha256": sha256(target),
        "figures": new_figs,
    }
    # Atomically (temporary file, then rename): a record is complete or absent.
    site.write_if_changed(tree.record(ch.id), json.dumps(record, indent=2, sort_keys=True) + "\n")
    shutil.rmtree(outcome.notebook.parent, ignore_errors=True)
    return None


def _check_figures(
    ch: manifest.Chapter,
    params: dict[str, Any],
    outcome: execute.Outcome,
    records: dict[str, dict],
) -> tuple[str | None, dict[str, dict[str, str]]]:
    """What is wrong with the figures a run saved (or None), and their files' hashes."""
    expected = params_hash(params)
    new_figs: dict[str, dict[str, str]] = {}
    for sidecar in sorted(outcome.figures.glob("*.json")):
        meta = pages.read_sidecar(sidecar)
        label = meta.get("label")
        if meta.get("chapter") != ch.id:
            return (
                f"figure {label!r} says it belongs to chapter {meta.get('chapter')!r}; "
                f"pass Chapter({ch.id!r}, ...) in the notebook"
            ), {}
        if meta.get("params_sha256") != expected:
            return (
                f"figure {label!r} was saved with parameters {meta.get('params')} that are not "
                f"the ones the chapter ran with ({params}); build Chapter(..., params=...) from "
                "every variable of the parameters cell, unchanged"
            ), {}
        for other, rec in records.items():
            if other != ch.id and label in rec.get("figures", {}):
                return f"figure label {label!r} is already used by chapter {other}", {}
        files = {}
        for fmt in FORMATS:
            path = outcome.figures / f"{label}.{fmt}"
            if not path.is_file() or sha256(path) != meta["files"][fmt]["sha256"]:
                return (
                    f"figure {label!r}: {path.name} missing or not the file its sidecar describes"
                ), {}
            files[fmt] = meta["files"][fmt]["sha256"]
        files["json"] = sha256(sidecar)
        new_figs[label] = files
    return None, new_figs


def _stop_pool(pool: cf.ProcessPoolExecutor) -> None:
    """Cancel queued chapters and kill the running ones: workers, kernels and all."""
    workers = list(getattr(pool, "_processes", None) or {})
    pool.shutdown(wait=False, cancel_futures=True)
    left = cleanup.kill(workers + cleanup.owned_processes(os.getpid()))
    if left:
        pids = " ".join(map(str, left))
        say(f"  WARNING: processes {pids} did not stop; stop them with: kill -9 {pids}")


def _figures_in_order(tree: Tree, book: manifest.Manifest, records: dict[str, dict]) -> list[dict]:
    """Sidecars of all figures, by chapter order, then in the order each chapter glued them."""
    out = []
    for ch in book.chapters:
        labels = list(records[ch.id].get("figures", {}))
        nb = json.loads(tree.executed(ch.id).read_text(encoding="utf-8"))
        glued = []
        for cell in nb.get("cells", []):
            for output in cell.get("outputs", []):
                name = output.get("metadata", {}).get("scrapbook", {}).get("name")
                if name in labels and name not in glued:
                    glued.append(name)
        ordered = glued + sorted(set(labels) - set(glued))
        out += [pages.read_sidecar(tree.figures / f"{label}.json") for label in ordered]
    return out


def _remove_orphans(
    project: Project, tree: Tree, book: manifest.Manifest, records: dict[str, dict]
) -> None:
    """Delete outputs that no chapter of the manifest owns any more."""
    ids = {ch.id for ch in book.chapters}
    for path in sorted(tree.chapters.iterdir()):
        stem = path.name.removesuffix(".run.json").removesuffix(".ipynb")
        if stem not in ids:
            say(f"  removing {project.rel(path)} (not a chapter of the manifest)")
            path.unlink() if path.is_file() else shutil.rmtree(path)
    owned = {
        f"{label}.{fmt}"
        for rec in records.values()
        for label, files in rec["figures"].items()
        for fmt in files
    }
    for path in sorted(tree.figures.iterdir()):
        if path.name not in owned:
            say(f"  removing {project.rel(path)} (no chapter saves it)")
            path.unlink() if path.is_file() else shutil.rmtree(path)
