"""Kernels forked from a warm process instead of started afresh.

Every chapter runs in a kernel of its own.  Started as jupyter_client starts one (a new
``python -m ipykernel_launcher``), each kernel spent ~0.35 s of CPU importing the
kernel machinery, and most chapters another ~0.5 s importing numpy, scipy, SymPy and
myst-nb's glue before their first line ran.  Instead, each of the runner's workers
starts one *zygote* (``python -m nflag_book.warm_kernel``), which imports those once
(:data:`PRELOAD`) and forks a kernel whenever the worker asks;
:func:`install` puts :func:`launch` in the place of jupyter_client's ``launch_kernel``
in the worker.

The zygote starts with its first kernel's environment and working directory, so that
what an interpreter reads only as it starts (the hash seed, one BLAS thread, no
``MPLBACKEND``, bytecode written, ``PYTHONPATH``; :func:`nflag_book.execute.kernel_environment`
sets them for every kernel) is what its kernels' would be; a kernel whose environment
differs in anything but its own directories gets a new zygote, and one that asks for
another interpreter or other startup values is started as jupyter_client starts it.  A
forked kernel is what a started one is: in a session of its own (its process group is
what jupyter_client signals and kills), with the chapter's environment and working
directory, ``sys.argv`` and ``sys.path`` as the launcher leaves them, the signal
handlers of a new interpreter, and no module of ``nflag`` or ``nflag_book`` imported (the
modules a chapter imports, which its cache key covers, are those its own code
imports); the preloaded modules are in ``sys.modules`` already, which a chapter could
see but none looks at.  matplotlib is not preloaded: it reads ``MPLBACKEND``, which ipykernel sets,
as it is imported.  The notebooks and figures of every chapter are byte for byte those
of kernels started afresh (``tests/book/test_warm_kernel.py``).

The zygote dies with its worker (``PR_SET_PDEATHSIG``, and the end of its request
pipe); a kernel whose zygote is gone ends itself (ipykernel's parent poller).  The
zygote's environment carries the runner's mark (``NFLAG_BUILD_OWNER``), and so does
every kernel's ``/proc/<pid>/environ``, which is how the runner finds what to stop.
"""

from __future__ import annotations

import contextlib
import importlib
import importlib.util
import json
import os
import select
import signal
import subprocess
import sys
from collections.abc import Mapping
from typing import Any

__all__ = ["PRELOAD", "WarmKernel", "install", "launch", "shutdown"]

#: Imported by each worker's zygote before its first kernel.  (Importing SciPy and
#: SymPy only once a worker has run one chapter spared the test suite's one-chapter
#: books, but measured no better in the book's full build, in slow spells only.)
PRELOAD = ("numpy", "scipy.linalg", "scipy.optimize", "sympy", "IPython",
           "ipykernel.kernelapp", "ipykernel.ipkernel", "zmq", "myst_nb.ext.glue")



# ---- the worker's side --------------------------------------------------------------


class WarmKernel:
    """A forked kernel, with the part of :class:`subprocess.Popen` jupyter_client uses.

    It is the zygote's child, not the worker's: its end is seen through a pidfd, and
    its exit status is not (``returncode`` is minus the signal this handle sent, else 0;
    jupyter_client only asks whether it has one).
    """

    def __init__(self, pid: int) -> None:
        self.pid = pid
        self.returncode: int | None = None
        self.stdin = self.stdout = self.stderr = None
        self._signalled = 0
        try:
            self._fd: int | None = os.pidfd_open(pid)
        except ProcessLookupError:  # ended already
            self._fd = None
            self.returncode = 1

    def _ended(self, timeout: float | None) -> bool:
        if self.returncode is not None:
            return True
        assert self._fd is not None
        waiting = select.poll()
        waiting.register(self._fd, select.POLLIN)
        if waiting.poll(None if timeout is None else int(timeout * 1000)):
            os.close(self._fd)
            self._fd = None
            self.returncode = -self._signalled if self._signalled else 0
            return True
        return False

    def poll(self) -> int | None:
        self._ended(0)
        return self.returncode

    def wait(self, timeout: float | None = None) -> int:
        if not self._ended(timeout):
            raise subprocess.TimeoutExpired(f"kernel {self.pid}", timeout or 0)
        assert self.returncode is not None
        return self.returncode

    def send_signal(self, signum: int) -> None:
        if self.poll() is None:
            self._signalled = signum
            with contextlib.suppress(ProcessLookupError):
                os.kill(self.pid, signum)

    def kill(self) -> None:
        self.send_signal(signal.SIGKILL)

    def terminate(self) -> None:
        self.send_signal(signal.SIGTERM)


class _Zygote:
    """The worker's zygote: started on the first kernel, asked for one kernel a line."""

    def __init__(self, env: Mapping[str, str], cwd: str | None) -> None:
        reply_r, reply_w = os.pipe()
        # Started where its kernels run, so that its sys.path begins as theirs would.
        self._proc = subprocess.Popen(
            [sys.executable, "-m", "nflag_book.warm_kernel", str(reply_w)],
            env=dict(env), cwd=cwd, stdin=subprocess.PIPE, pass_fds=(reply_w,), text=True)
        os.close(reply_w)
        self._replies = os.fdopen(reply_r, "r")
        self.pid = self._proc.pid

    def alive(self) -> bool:
        return self._proc.poll() is None

    def fork(self, argv: list[str], env: Mapping[str, str], cwd: str | None) -> int:
        assert self._proc.stdin is not None
        self._proc.stdin.write(json.dumps({"argv": argv, "env": dict(env), "cwd": cwd}) + "\n")
        self._proc.stdin.flush()
        waiting = select.poll()
        waiting.register(self._replies.fileno(), select.POLLIN)
        # Its first reply waits for its imports; papermill's start timeout is 120 s.
        line = self._replies.readline() if waiting.poll(120_000) else ""
        if not line.strip().isdigit():
            raise RuntimeError(f"the kernel zygote did not start a kernel in 120 s (it said "
                               f"{line!r}; exit status {self._proc.poll()})")
        return int(line)

    def close(self) -> None:
        """End the zygote: it exits when its requests end."""
        if self._proc.stdin is not None:
            with contextlib.suppress(OSError):  # a zygote already gone
                self._proc.stdin.close()
        self._replies.close()
        try:
            self._proc.wait(timeout=5)
        except subprocess.TimeoutExpired:
            self._proc.kill()
            self._proc.wait()


# This process's zygote, with what it was started with (see _startup_key).
_ZYGOTE: tuple[tuple[Any, ...], _Zygote] | None = None


# What differs from one kernel of a build to the next (a chapter's own directories, the
# kernel's parent); any other variable may be read as an interpreter starts or as a
# preloaded module is imported (LANG, HOME, SYMPY_GROUND_TYPES, NPY_*, ...).
_PER_KERNEL = ("NFLAG_FIGURES_DIR", "IPYTHONDIR", "JPY_PARENT_PID", "JPY_SESSION_NAME")


def _startup_key(env: Mapping[str, str], cwd: str | None) -> tuple[Any, ...]:
    """What a zygote fixes for its kernels: its directory and its environment, but
    what differs from kernel to kernel."""
    return (cwd, *sorted((k, v) for k, v in env.items() if k not in _PER_KERNEL))


def _forkable(cmd: list[str], env: Mapping[str, str]) -> bool:
    """Whether a zygote can give the kernel ``cmd`` and ``env`` ask for: this
    interpreter's ipykernel launcher, and the startup values every zygote has."""
    # Imported here: execute imports this module.
    from nflag_book.execute import KERNEL_FIXED, KERNEL_UNSET

    return (len(cmd) > 2 and cmd[1:3] == ["-m", "ipykernel_launcher"]
            and os.path.realpath(cmd[0]) == os.path.realpath(sys.executable)
            and all(env.get(k) == v for k, v in KERNEL_FIXED.items())
            and not any(k in env for k in KERNEL_UNSET))


def shutdown() -> None:
    """Stop this process's zygote, if it has one (its kernels end within a second, by
    ipykernel's parent poller)."""
    global _ZYGOTE
    if _ZYGOTE is not None:
        _ZYGOTE[1].close()
        _ZYGOTE = None


def launch(cmd: list[str], stdin: Any = None, stdout: Any = None, stderr: Any = None,
           env: Mapping[str, str] | None = None, independent: bool = False,
           cwd: str | None = None, **kw: Any) -> WarmKernel:
    """jupyter_client's ``launch_kernel`` for ``python -m ipykernel_launcher ...``: the
    worker's zygote forks the kernel.

    Parameters
    ----------
    cmd : list of str
        The kernel's command line; what follows ``ipykernel_launcher`` is its argv.
    stdin, stdout, stderr : optional
        Ignored: the kernel reads ``/dev/null`` and writes where the worker does.
    env : mapping, optional
        The kernel's environment (default: this process's).
    independent : bool
        False: the kernel ends itself when its zygote, which dies with this worker, is
        gone (``JPY_PARENT_PID`` names the zygote).
    cwd : str, optional
        The kernel's working directory.

    Returns
    -------
    WarmKernel
        Once the kernel has a session of its own, so that jupyter_client reads its
        own process group.
    """
    global _ZYGOTE
    env = dict(os.environ if env is None else env)
    if not _forkable(cmd, env):
        from jupyter_client.launcher import launch_kernel

        return launch_kernel(cmd, stdin=stdin, stdout=stdout, stderr=stderr, env=env,
                             independent=independent, cwd=cwd, **kw)
    key = _startup_key(env, cwd)
    if _ZYGOTE is None or _ZYGOTE[0] != key or not _ZYGOTE[1].alive():
        shutdown()
        _ZYGOTE = (key, _Zygote(env, cwd))
    zygote = _ZYGOTE[1]
    if not independent:
        # The kernel's parent: ipykernel ends the kernel when its parent changes.
        env["JPY_PARENT_PID"] = str(zygote.pid)
    argv = list(cmd[3:])
    try:
        return WarmKernel(zygote.fork(argv, env, cwd))
    except BaseException:
        shutdown()  # the next chapter gets a new zygote
        raise


def _forget_zygote() -> None:
    global _ZYGOTE
    _ZYGOTE = None  # a forked process's pipes to it are its parent's


os.register_at_fork(after_in_child=_forget_zygote)


def install() -> None:
    """Make jupyter_client in this process start kernels with :func:`launch`.

    Where the system gives no pidfds (Linux before 5.3, some sandboxes), kernels are
    started as jupyter_client starts them.
    """
    import jupyter_client.provisioning.local_provisioner as local

    try:
        os.close(os.pidfd_open(os.getpid()))
    except (AttributeError, OSError):
        return
    local.launch_kernel = launch


# ---- the zygote's side --------------------------------------------------------------


def _serve(reply_fd: int) -> None:  # pragma: no cover - runs in the zygote
    from nflag_book.cleanup import die_with_parent

    die_with_parent()
    # Ctrl-C reaches the worker's whole process group: the runner decides, not us.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    # Kernels are reaped as they end (the worker watches them through pidfds).
    signal.signal(signal.SIGCHLD, signal.SIG_IGN)
    # As ipykernel_launcher, before any import: without the directory it started in
    # (the kernels' working directory), so that no file there shadows a module.
    if sys.path and sys.path[0] in ("", os.getcwd()):
        del sys.path[0]
    for name in PRELOAD:
        importlib.import_module(name)
    replies = os.fdopen(reply_fd, "w")
    for line in sys.stdin:
        request = json.loads(line)
        replies.write(f"{_fork(request, reply_fd)}\n")
        replies.flush()


def _fork(request: dict[str, Any], reply_fd: int) -> int:  # pragma: no cover - zygote
    ready_r, ready_w = os.pipe()
    pid = os.fork()
    if pid == 0:
        os.close(ready_r)
        _become_kernel(request["argv"], request["env"], request["cwd"], ready_w, reply_fd)
    os.close(ready_w)
    os.read(ready_r, 1)
    os.close(ready_r)
    return pid


def _become_kernel(argv: list[str], env: dict[str, str], cwd: str | None, ready: int,
                   reply_fd: int) -> None:  # pragma: no cover - runs in the kernel
    code = 1
    try:
        os.setsid()
        os.write(ready, b"1")
        os.close(ready)
        os.close(reply_fd)
        null = os.open(os.devnull, os.O_RDONLY)
        os.dup2(null, 0)
        os.close(null)
        signal.signal(signal.SIGINT, signal.default_int_handler)
        signal.signal(signal.SIGCHLD, signal.SIG_DFL)
        if cwd:
            os.chdir(cwd)
        os.environ.clear()
        os.environ.update(env)
        for name in [m for m in sys.modules if m.split(".")[0] in ("nflag", "nflag_book")]:
            del sys.modules[name]
        _reseed()
        spec = importlib.util.find_spec("ipykernel_launcher")
        sys.argv = [spec.origin if spec and spec.origin else "ipykernel_launcher", *argv]
        from ipykernel import kernelapp

        # Its default was read from the zygote's environment as kernelapp was imported.
        parent = int(env.get("JPY_PARENT_PID") or 0)
        kernelapp.launch_new_instance(argv=argv, parent_handle=parent)
        code = 0
    except SystemExit as exc:
        code = 0 if exc.code is None else exc.code if isinstance(exc.code, int) else 1
    except BaseException:
        import traceback

        traceback.print_exc()
    finally:
        # Not the interpreter's exit: that would run the zygote's handlers and close its
        # files too.  Builds kill their kernels; a kernel that ends itself flushes first.
        for stream in (sys.stdout, sys.stderr):
            with contextlib.suppress(Exception):
                stream.flush()
        os._exit(code)


def _reseed() -> None:  # pragma: no cover - runs in the kernel
    """Give the kernel its own stream of SymPy's random numbers, as an import would
    (Python's ``random`` and numpy reseed themselves after a fork)."""
    sympy_random = sys.modules.get("sympy.core.random")
    for name in ("rng", "_assumptions_rng"):
        generator = getattr(sympy_random, name, None)
        if generator is not None:
            generator.seed()


if __name__ == "__main__":
    _serve(int(sys.argv[1]))
