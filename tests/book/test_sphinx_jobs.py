"""Sphinx on two cores builds the same site as on one (nflag_book.parallel_build)."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time

import pytest

from tests.book.support import (
    copy_project,
    run_book,
    tiny_chapter,
    tree_digest,
    write_manifest,
)

# Sphinx reads in parallel only when more than five documents are out of date.
_PAGES = 6


@pytest.mark.slow
def test_two_sphinx_jobs_build_the_same_site_as_one(tmp_path):
    from nflag_book.project import Project

    root = copy_project(tmp_path / "p")
    (root / "notebooks" / "t1.md").write_text(tiny_chapter("t1"))
    for k in range(_PAGES):
        # Math, a cross-reference to the chapter's figure, and a citation on every
        # page: what Sphinx resolves after merging what its workers read.
        (root / "book" / f"page{k}.md").write_text(
            f"# Page {k}\n\nSee {{numref}}`fig-t1` and {{cite:t}}`berg2003`; "
            f"$x^{k}$.\n\n$$\\int_0^{k} x\\,dx$$\n", encoding="utf-8")
    write_manifest(root, [{"chapter": "t1", "parameters": {"n": 3}},
                          *({"page": f"page{k}"} for k in range(_PAGES)),
                          {"page": "references"}])  # the bibliography the pages cite
    laid_out = run_book(root, "quick", "--no-site")  # the chapter run, the sources laid out
    assert laid_out.returncode == 0, laid_out.stdout
    src = Project(root).tree("quick").src
    # The one page a build without its site does not write.
    (src / "execution-report.md").write_text("# Execution report\n", encoding="utf-8")
    env = {**os.environ, "PYTHONPATH": str(root / "book" / "_tools")}

    def build(jobs: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [sys.executable, "-m", "nflag_book.parallel_build", jobs, "build", str(src),
             "--path-output", str(tmp_path / f"jobs{jobs}"), "-W", "--keep-going", "--all"],
            cwd=root, env=env, capture_output=True, text=True, timeout=300)

    outputs = {}
    for jobs in ("1", "2"):
        proc = build(jobs)
        assert proc.returncode == 0, proc.stdout + proc.stderr
        outputs[jobs] = proc.stdout
    # Two jobs did read in parallel (chunks "a .. b"), where one job reads one by one.
    reading = [line for line in outputs["2"].splitlines() if "reading sources" in line]
    assert any(" .. " in line for line in reading), outputs["2"]
    assert not any(" .. " in line for line in outputs["1"].splitlines()
                   if "reading sources" in line)
    one, two = (tree_digest(tmp_path / f"jobs{jobs}" / "_build" / "html") for jobs in "12")
    assert len(one) > 20 and one.keys() == two.keys()
    assert sorted(k for k in one if one[k] != two[k]) == []
    # A warning a worker meets while reading still fails the build, and names its place.
    page = src / "page3.md"
    page.write_text(page.read_text(encoding="utf-8") + "\n```{nosuchdirective}\nx\n```\n",
                    encoding="utf-8")
    failed = build("2")
    assert failed.returncode != 0
    assert re.search(r"page3\.md:\d+: WARNING: Unknown directive type: 'nosuchdirective'",
                     failed.stdout + failed.stderr), failed.stdout + failed.stderr


def test_bad_job_counts_are_refused_with_the_usage(capsys):
    from nflag_book import parallel_build

    for argv in ([], ["0", "build"], ["two", "build"], ["\u00b2", "build"], ["-1"]):
        assert parallel_build.main(argv) == 2
        assert "JOBS: a positive integer" in capsys.readouterr().err


def test_only_undeclared_extensions_are_declared_safe():
    from types import SimpleNamespace

    from nflag_book import parallel_build

    silent = SimpleNamespace(parallel_read_safe=None, parallel_write_safe=None)
    unsafe = SimpleNamespace(parallel_read_safe=False, parallel_write_safe=None)
    other = SimpleNamespace(parallel_read_safe=None, parallel_write_safe=None)
    names = parallel_build.DECLARED_SAFE
    app = SimpleNamespace(extensions={names[0]: silent, names[1]: unsafe, "other": other})
    parallel_build._declare(app)
    assert (silent.parallel_read_safe, silent.parallel_write_safe) == (True, True)
    assert (unsafe.parallel_read_safe, unsafe.parallel_write_safe) == (False, True)
    assert (other.parallel_read_safe, other.parallel_write_safe) == (None, None)


def test_an_interrupted_command_is_killed_with_its_children(tmp_path):
    """The site build's forked workers die with it when the runner is interrupted."""
    from nflag_book import cleanup, site

    pid_file = tmp_path / "child"
    # The command starts a child of its own (as Sphinx forks its workers) and waits.
    script = f"sleep 60 & echo $! > {pid_file}; wait"

    def interrupt(signum, frame):
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGALRM, interrupt)
    signal.setitimer(signal.ITIMER_REAL, 1.0)
    try:
        with pytest.raises(KeyboardInterrupt):
            site.run_group(["bash", "-c", script], cwd=tmp_path, capture=True)
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
    child = int(pid_file.read_text())
    deadline = time.monotonic() + 5
    while cleanup.pid_alive(child) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not cleanup.pid_alive(child), "the command's child outlived the interruption"



def test_the_sphinx_of_a_killed_build_is_stopped_by_the_next(tmp_path):
    """What a SIGKILLed runner leaves running is killed before staging is cleared."""
    from nflag_book import cleanup, site

    staging = tmp_path / "staging"
    staging.mkdir()
    marker = "nflag_book.parallel_build"
    # A stand-in for the orphaned Sphinx, in a group of its own, with a forked worker.
    child = ("import subprocess, sys, time; subprocess.Popen([sys.executable, '-c', "
             f"'import time; time.sleep(60)', '{marker}']); time.sleep(60)")
    orphan = subprocess.Popen([sys.executable, "-c", child, marker], start_new_session=True)
    stranger = subprocess.Popen(["sleep", "60"], start_new_session=True)
    try:
        deadline = time.monotonic() + 10
        while (len(cleanup.group_processes(orphan.pid, marker.encode())) < 2
               and time.monotonic() < deadline):
            time.sleep(0.05)
        assert len(cleanup.group_processes(orphan.pid, marker.encode())) == 2
        # A group whose processes are not a Sphinx of ours is left alone.
        (staging / site.SPHINX_GROUP_FILE).write_text(f"{stranger.pid}\n")
        assert site.stop_orphaned_sphinx(staging) == []
        assert stranger.poll() is None
        (staging / site.SPHINX_GROUP_FILE).write_text(f"{orphan.pid}\n")
        assert len(site.stop_orphaned_sphinx(staging)) == 2
        orphan.wait(timeout=5)  # (reaped already by the kill, which waits for it)
        assert not cleanup.pid_alive(orphan.pid)
        assert cleanup.group_processes(orphan.pid, marker.encode()) == []
        assert site.stop_orphaned_sphinx(staging) == []  # nothing left: nothing to do
    finally:
        for proc in (orphan, stranger):
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
