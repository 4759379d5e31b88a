"""Interruption and a killed build: no process, directory or half record left."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

import pytest
from nflag_book.project import Project

from tests.book.support import (
    copy_project,
    run_cli,
    tiny_chapter,
    write_manifest,
)

_SLOW_BODY = textwrap.dedent("""
    ```{code-cell} ipython3
    import pathlib, time
    pathlib.Path("../started-@ID@").touch()  # the kernel runs in notebooks/
    time.sleep(delay)
    ```
    """)


def _slow_project(root: Path, delay: float = 60.0) -> Path:
    """t1 quick, then t2-t4 that each sleep ``delay`` s; t4 waits in the queue (2 workers)."""
    copy_project(root)
    for stale in (root / "notebooks").glob("*.md"):
        stale.unlink()
    entries = []
    for cid in ("t1", "t2", "t3", "t4"):
        text = tiny_chapter(
            cid, body=_SLOW_BODY.replace("@ID@", cid), params="n = 3\ndelay = 0.0"
        ).replace("params=dict(n=n)", "params=dict(n=n, delay=delay)")
        (root / "notebooks" / f"{cid}.md").write_text(text)
        entries.append(
            {"chapter": cid, "parameters": {"n": 3, "delay": 0.0 if cid == "t1" else delay}}
        )
    write_manifest(root, entries)
    return root


def _start_book(root: Path, *extra: str) -> subprocess.Popen:
    env = {**os.environ, "PYTHONPATH": str(root / "book" / "_tools")}
    return subprocess.Popen(
        [sys.executable, "-m", "nflag_book", "build", "--profile", "quick", "--jobs", "2", *extra],
        cwd=root,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,  # its own process group, as a terminal's foreground job
    )


def _wait_for(condition, timeout: float, what: str, proc: subprocess.Popen) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        if proc.poll() is not None:
            pytest.fail(
                f"the build exited ({proc.returncode}) before {what}:\n{proc.stdout.read()}"
            )
        if time.monotonic() > deadline:
            proc.kill()
            pytest.fail(f"timed out waiting for {what}")
        time.sleep(0.1)


def _process_group(pgid: int) -> list[int]:
    """Live processes of process group ``pgid``."""
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except (OSError, IndexError):
            continue
        if int(fields[2]) == pgid and fields[0] != "Z":
            out.append(int(stat.parent.name))
    return out


@pytest.fixture
def private_tmpdir(monkeypatch):
    """``$TMPDIR`` of this test's own, for it and the builds it starts.

    Any build started meanwhile elsewhere (`make test` runs the browser checks and the
    other tests of the book's tooling beside these, and they build) rightly sweeps a
    killed runner's kernel directories from the shared one, which would hide those
    an interrupted build failed to remove and remove those a killed one must leave.
    Short, for the sockets' 107-byte path limit.
    """
    path = Path(tempfile.mkdtemp(prefix="nft-"))
    monkeypatch.setenv("TMPDIR", str(path))
    monkeypatch.setattr(tempfile, "tempdir", str(path))  # gettempdir() caches its answer
    yield path
    shutil.rmtree(path, ignore_errors=True)


@pytest.mark.slow
@pytest.mark.parametrize(
    ("signame", "to_group", "status"),
    [("SIGINT", True, 130), ("SIGTERM", False, 143)],
    ids=["ctrl-c-to-the-group", "sigterm-to-the-runner"],
)
def test_interrupt_stops_everything_and_keeps_the_cache_consistent(
    tmp_path, private_tmpdir, signame, to_group, status
):
    import signal

    from nflag_book import cleanup, runner

    root = _slow_project(tmp_path / "p")
    proc = _start_book(root, "--no-site")
    try:
        _wait_for(
            lambda: (root / "started-t2").exists() and (root / "started-t3").exists(),
            120,
            "t2 and t3 to be running",
            proc,
        )
        kernels = cleanup.owned_processes(proc.pid)
        assert len(kernels) >= 2, "the test cannot see the build's kernels"
        assert cleanup.owned_dirs(proc.pid), "no kernel directory while kernels run"
        sig = getattr(signal, signame)
        start = time.monotonic()
        os.killpg(proc.pid, sig) if to_group else os.kill(proc.pid, sig)
        out, _ = proc.communicate(timeout=30)
        elapsed = time.monotonic() - start
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == status, out
    assert elapsed < 5, f"the build took {elapsed:.1f} s to stop"
    assert f"INTERRUPTED by {signame}" in out, out
    assert "Traceback" not in out, out
    assert "[t1] executed" in out, out
    time.sleep(1.5)  # anything left running would have started t4 by now
    assert not cleanup.owned_processes(proc.pid), "kernels survived the build"
    assert not _process_group(proc.pid), "workers survived the build"
    assert not cleanup.owned_dirs(proc.pid), "kernel directories left behind"
    assert not (root / "started-t4").exists(), "a queued chapter ran after the interrupt"
    tree = Project(root).tree("quick")
    record = runner.read_json(tree.record("t1"))
    assert record is not None and runner.outputs_intact(tree, record) is None
    for cid in ("t2", "t3", "t4"):
        assert not tree.record(cid).exists(), f"interrupted {cid} recorded as done"
    assert not list(tree.chapters.glob("*.tmp")), "a half-written record"
    assert not (tree.work / "t2").exists()


@pytest.mark.slow
def test_sigkill_leaves_no_processes_and_the_next_build_sweeps_its_directories(
    tmp_path, private_tmpdir
):
    import signal

    from nflag_book import cleanup

    root = _slow_project(tmp_path / "p")
    proc = _start_book(root, "--no-site")
    try:
        _wait_for(lambda: (root / "started-t2").exists(), 120, "t2 to be running", proc)
        assert cleanup.owned_processes(proc.pid)
        os.kill(proc.pid, signal.SIGKILL)  # no cleanup possible in the runner
        proc.communicate(timeout=30)
        # Workers die with the runner; kernels notice within a second that they did.
        deadline = time.monotonic() + 10
        while (cleanup.owned_processes(proc.pid) or _process_group(proc.pid)) and (
            time.monotonic() < deadline
        ):
            time.sleep(0.2)
    finally:
        if _process_group(proc.pid):
            os.killpg(proc.pid, signal.SIGKILL)
    assert not cleanup.owned_processes(proc.pid), "kernels outlived a killed build"
    assert not _process_group(proc.pid), "workers outlived a killed build"
    stale = cleanup.owned_dirs(proc.pid)
    assert stale, "expected the killed build's kernel directories to be left"

    live = Path(tempfile.gettempdir()) / f"{cleanup.KERNEL_DIR_PREFIX}{os.getpid()}-test"
    live.mkdir()
    try:
        write_manifest(root, [{"chapter": "t1", "parameters": {"n": 3, "delay": 0.0}}])
        # Another process: the directory of this one stands for a live build's.
        result = run_cli(root, "quick", "--no-site")
        assert result.returncode == 0, result.stdout + result.stderr
        assert re.search(r"removed \d+ kernel director", result.stdout), result.stdout
        assert not any(p.exists() for p in stale), "stale kernel directories not swept"
        assert live.is_dir(), "the directory of a live build was removed"
    finally:
        shutil.rmtree(live, ignore_errors=True)


