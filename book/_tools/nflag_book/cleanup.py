"""Stopping a build cleanly: signals, worker and kernel processes, temporary directories.

A build runs chapters in worker processes (forked from the runner), and each worker
has a Jupyter kernel forked, in a *new session*, by a zygote of its own
(:mod:`nflag_book.warm_kernel`; jupyter_client wants the session so that it can
interrupt the kernel's whole process group).  Ctrl-C in a terminal therefore
reaches the runner and its workers but never a kernel, and ``kill <runner>``
reaches only the runner.  The runner is the one place that can stop everything, so:

* the runner turns SIGINT and SIGTERM into :class:`BuildInterrupted`, except inside
  :meth:`Signals.critical` sections (moving a chapter's outputs into the tree,
  swapping in a new site), which finish first so the tree is never half-written;
* workers and their zygotes ignore SIGINT (the runner decides) and die with the runner
  even when it is SIGKILLed (``PR_SET_PDEATHSIG``, the runner's for a worker, the
  worker's for its zygote); kernels notice their parent is gone and exit within a
  second (ipykernel's parent poller);
* every kernel carries ``NFLAG_BUILD_OWNER=<runner pid>`` in its environment, which
  is how the runner finds and kills kernels (and anything they started) that it
  did not start itself;
* a kernel's socket directory and Jupyter runtime files live in
  ``$TMPDIR/nflag-kernel-<runner pid>-*``: the runner removes its own on every exit,
  and a build removes those of runners that no longer exist (killed with SIGKILL,
  which no process can clean up after).
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import re
import shutil
import signal
import tempfile
import time
from collections.abc import Iterable, Iterator
from pathlib import Path

OWNER_ENV = "NFLAG_BUILD_OWNER"
KERNEL_DIR_PREFIX = "nflag-kernel-"
_OWNED_DIR_RE = re.compile(rf"^{re.escape(KERNEL_DIR_PREFIX)}(\d+)-")
_PR_SET_PDEATHSIG = 1


class BuildInterrupted(BaseException):
    """SIGINT or SIGTERM arrived.

    A ``BaseException``, like ``KeyboardInterrupt``, so that the ``except Exception``
    clauses that turn chapter errors into reports do not swallow it.
    """

    def __init__(self, signum: int) -> None:
        super().__init__(signum)
        self.signum = signum

    @property
    def name(self) -> str:
        return signal.Signals(self.signum).name

    @property
    def exit_status(self) -> int:
        """The shell's convention: 128 + signal number (130 for SIGINT, 143 for SIGTERM)."""
        return 128 + self.signum


class Signals:
    """Turn SIGINT/SIGTERM into :class:`BuildInterrupted` while the context is active.

    Only the main thread can install handlers; elsewhere (a build driven from a
    thread of a test, say) this is a no-op and the signals keep their meaning.
    """

    HANDLED = (signal.SIGINT, signal.SIGTERM)

    def __init__(self) -> None:
        self._saved: dict[int, object] = {}
        self._depth = 0
        self._pending: int | None = None

    def __enter__(self) -> Signals:
        with contextlib.suppress(ValueError):  # not the main thread
            for signum in self.HANDLED:
                self._saved[signum] = signal.signal(signum, self._handle)
        return self

    def __exit__(self, *exc: object) -> None:
        for signum, handler in self._saved.items():
            signal.signal(signum, handler)  # type: ignore[arg-type]
        self._saved.clear()

    def _handle(self, signum: int, frame: object) -> None:
        if self._depth:
            self._pending = self._pending or signum
            return
        raise BuildInterrupted(signum)

    def hold(self) -> None:
        """From now on only note signals: the build is already stopping or cleaning up."""
        self._depth += 1
        self._pending = None

    @contextlib.contextmanager
    def critical(self) -> Iterator[None]:
        """Defer a signal until the block is done (it is raised right after)."""
        self._depth += 1
        try:
            yield
        finally:
            self._depth -= 1
        if not self._depth and self._pending is not None:
            signum, self._pending = self._pending, None
            raise BuildInterrupted(signum)


def worker_init(owner: int) -> None:
    """Initializer of the runner's worker processes (see the module docstring)."""
    # A Python-level no-op handler rather than SIG_IGN: ignored signals stay ignored
    # across exec, and the kernel this worker starts must receive SIGINT normally.
    signal.signal(signal.SIGINT, lambda signum, frame: None)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    die_with_parent()
    # The runner may have died between fork and prctl; then nobody would kill us.
    if os.getppid() != owner:
        os._exit(1)


def die_with_parent() -> None:
    """Have the system SIGKILL this process when its parent ends (``PR_SET_PDEATHSIG``;
    where there is no such call, nothing)."""
    with contextlib.suppress(OSError, AttributeError):
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)


def kernel_dir(owner: int) -> Path:
    """A new private directory for one kernel's sockets and runtime files."""
    return Path(tempfile.mkdtemp(prefix=f"{KERNEL_DIR_PREFIX}{owner}-"))


def owned_dirs(owner: int | None = None) -> list[Path]:
    """Kernel directories in ``$TMPDIR``: all of them, or those of runner ``owner``."""
    out = []
    for path in sorted(Path(tempfile.gettempdir()).glob(f"{KERNEL_DIR_PREFIX}*")):
        match = _OWNED_DIR_RE.match(path.name)
        if match and (owner is None or int(match.group(1)) == owner):
            out.append(path)
    return out


def remove_owned_dirs(owner: int) -> None:
    for path in owned_dirs(owner):
        shutil.rmtree(path, ignore_errors=True)


def sweep_stale_dirs() -> list[Path]:
    """Remove kernel directories whose runner no longer exists; returns them."""
    removed = []
    for path in owned_dirs():
        match = _OWNED_DIR_RE.match(path.name)
        assert match is not None
        if not pid_alive(int(match.group(1))):
            shutil.rmtree(path, ignore_errors=True)
            removed.append(path)
    return removed


def pid_alive(pid: int) -> bool:
    """True if ``pid`` is a live (not zombie) process."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True  # someone else's process: alive
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return True  # no /proc: trust kill(0)
    return stat.rsplit(")", 1)[-1].split()[0] != "Z"


def owned_processes(owner: int) -> list[int]:
    """Live processes whose environment says they belong to runner ``owner``.

    These are the kernels and whatever they started; the forked workers do not show
    up here (``/proc/<pid>/environ`` is the environment a process was *exec*-ed with).
    """
    marker = f"{OWNER_ENV}={owner}".encode()
    me = os.getpid()
    found = []
    for entry in Path("/proc").glob("[0-9]*"):
        pid = int(entry.name)
        if pid == me:
            continue
        try:
            environ = (entry / "environ").read_bytes()
        except OSError:
            continue
        if marker in environ.split(b"\0") and pid_alive(pid):
            found.append(pid)
    return found


def group_processes(pgid: int, marker: bytes) -> list[int]:
    """Live processes of process group ``pgid`` whose command line contains ``marker``.

    The marker guards against a process group id the system has since given to
    something else.

    Parameters
    ----------
    pgid : int
        A process group id.
    marker : bytes
        Part of the command line (its arguments joined by NUL bytes) to look for.

    Returns
    -------
    list of int
        Their pids, empty when the group is gone (or without ``/proc``).
    """
    found = []
    for entry in Path("/proc").glob("[0-9]*"):
        try:
            stat = (entry / "stat").read_text()
            cmdline = (entry / "cmdline").read_bytes()
        except OSError:
            continue
        fields = stat.rsplit(")", 1)[-1].split()
        # After the command's name: state, parent pid, process group.
        if int(fields[2]) == pgid and fields[0] != "Z" and marker in cmdline:
            found.append(int(entry.name))
    return found


def kill(pids: Iterable[int], *, timeout: float = 3.0) -> list[int]:
    """SIGKILL ``pids`` (and the process groups they lead); returns those still alive.

    SIGKILL, not SIGTERM: their results are being thrown away, and nothing in a
    worker or a kernel needs to run on the way out (the runner removes their files).
    """
    pids = [p for p in set(pids) if p > 0 and p != os.getpid()]
    for pid in pids:
        with contextlib.suppress(OSError):
            # A kernel leads its own session; its children are in its group.
            if os.getpgid(pid) == pid:
                os.killpg(pid, signal.SIGKILL)
        with contextlib.suppress(OSError):
            os.kill(pid, signal.SIGKILL)
    deadline = time.monotonic() + timeout
    while True:
        for pid in pids:  # reap our own children, or they stay as zombies
            with contextlib.suppress(ChildProcessError, OSError):
                os.waitpid(pid, os.WNOHANG)
        alive = [p for p in pids if pid_alive(p)]
        if not alive or time.monotonic() > deadline:
            return alive
        time.sleep(0.05)
