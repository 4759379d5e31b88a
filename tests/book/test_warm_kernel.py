"""A kernel forked from a worker's zygote is a kernel started afresh, with the same
results (nflag_book.warm_kernel)."""

from __future__ import annotations

import json
import os
import textwrap

import pytest

from tests.book.support import NOTEBOOK_HEADER, ROOT

# What a chapter could depend on, besides its code: written by the kernel to a file.
_PROBE = textwrap.dedent("""
    ```{code-cell} ipython3
    import json, os, signal, sys
    import matplotlib
    import matplotlib.pyplot as plt
    import numpy as np
    from nflag.polygon import closed_form
    state = {
        "path": sys.path, "hash": hash("nflag"), "set": list({"kappa", "omega", "N", "L"}),
        "cwd": os.getcwd(), "argv0": os.path.basename(sys.argv[0]),
        "backend": matplotlib.get_backend(), "dont_write_bytecode": sys.dont_write_bytecode,
        "sigint": repr(signal.getsignal(signal.SIGINT)),
        "sigterm": repr(signal.getsignal(signal.SIGTERM)),
        "sigchld": repr(signal.getsignal(signal.SIGCHLD)),
        "own_session": os.getsid(0) == os.getpid(),
        "environ": {k: v for k, v in os.environ.items()
                    if k not in ("IPYTHONDIR", "JPY_PARENT_PID", "NFLAG_FIGURES_DIR")},
        "nflag_modules": sorted(m for m in sys.modules if m.split(".")[0] == "nflag"),
        "closed_form": closed_form.__file__,
        "blas_sum": float(np.ones(1001) @ np.linspace(0.1, 0.9, 1001)),
        "cmdline": open("/proc/self/cmdline", "rb").read().decode().split("\\0"),
        "pid": os.getpid(), "sympy_loaded_before": "sympy" in sys.modules,
    }
    with open(os.environ["NFLAG_FIGURES_DIR"] + "-state.json", "w") as fh:
        json.dump(state, fh, sort_keys=True)
    print(sorted(state["set"]))
    ```
    """)


def _run(tmp_path, name: str, warm: bool, monkeypatch, keep: bool = False
         ) -> tuple[dict, dict]:
    """Run the probe in a kernel, forked (warm) or started; its state and notebook."""
    import jupyter_client.provisioning.local_provisioner as local
    from jupyter_client import launcher
    from nflag_book import execute, warm_kernel

    notebook = tmp_path / "probe.md"
    notebook.write_text(NOTEBOOK_HEADER + _PROBE, encoding="utf-8")
    figures = tmp_path / name / "figures"
    env = execute.kernel_environment(dict(os.environ), {
        "NFLAG_FIGURES_DIR": str(figures),
        "PYTHONPATH": os.pathsep.join([str(ROOT), str(ROOT / "book" / "_tools")])})
    work = tmp_path / name / "work"
    work.mkdir(parents=True)
    # jupyter_client's own launcher, unless the run installs the zygote's (as an earlier
    # test's run in this process may have left installed); put back afterwards.
    monkeypatch.setattr(local, "launch_kernel", launcher.launch_kernel)
    if not warm:
        monkeypatch.setattr(warm_kernel, "install", lambda: None)
    saved = dict(os.environ)  # execute.run replaces its process's environment
    try:
        outcome = execute.run(execute.Job("probe", notebook, {}, work, ROOT / "notebooks",
                                          env, package=ROOT / "nflag"))
    finally:
        os.environ.clear()
        os.environ.update(saved)
        if not keep:
            warm_kernel.shutdown()
        monkeypatch.undo()
    assert outcome.ok, outcome.failure
    state = json.loads((tmp_path / name / "figures-state.json").read_text(encoding="utf-8"))
    return state, json.loads(outcome.notebook.read_text(encoding="utf-8"))


@pytest.mark.slow
def test_a_forked_kernel_starts_as_a_started_one_and_computes_the_same(tmp_path,
                                                                        monkeypatch):
    # A zygote's first kernel, and its second.
    first, first_nb = _run(tmp_path, "first", True, monkeypatch, keep=True)
    second, second_nb = _run(tmp_path, "second", True, monkeypatch)
    started, started_nb = _run(tmp_path, "started", False, monkeypatch)
    # Two were forked from a zygote, one started (a process's command line is the one it
    # was exec-ed with), and nothing else tells them apart.
    assert "nflag_book.warm_kernel" in first.pop("cmdline") == second.pop("cmdline")
    assert "ipykernel_launcher" in " ".join(started.pop("cmdline"))
    assert first["pid"] != second["pid"]
    # The one thing a chapter could see: what is already imported (SymPy, here, which
    # the probe does not import itself).
    assert [s["sympy_loaded_before"] for s in (first, second, started)] == [
        True, True, False]
    for state in (first, second, started):
        state.pop("pid")
        state.pop("sympy_loaded_before")
    assert first == second == started
    assert first_nb == second_nb == started_nb  # outputs included
    # What the comparison rests on holds in both.
    assert started["own_session"] and started["backend"].endswith("backend_inline")
    assert started["hash"] == hash_with_seed_zero("nflag")
    assert started["nflag_modules"][0] == "nflag" and "nflag.polygon.closed_form" in (
        started["nflag_modules"])
    assert started["closed_form"].startswith(str(ROOT / "nflag"))


def hash_with_seed_zero(text: str) -> int:
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-c", f"print(hash({text!r}))"], check=True,
                         capture_output=True, text=True, env={**os.environ,
                                                              "PYTHONHASHSEED": "0"})
    return int(out.stdout)


def test_a_zygote_is_started_anew_when_what_it_fixes_changes():
    import sys

    from nflag_book import execute, warm_kernel

    env = execute.kernel_environment({"PATH": "/bin", "LANG": "C.UTF-8"}, {"PYTHONPATH": "/a"})
    key = warm_kernel._startup_key(env, "/nb")
    # A chapter's own directories change nothing; a path, a locale, a directory do.
    assert warm_kernel._startup_key({**env, "NFLAG_FIGURES_DIR": "/x",
                                     "IPYTHONDIR": "/y"}, "/nb") == key
    assert warm_kernel._startup_key({**env, "PYTHONPATH": "/b"}, "/nb") != key
    assert warm_kernel._startup_key({**env, "LANG": "de_DE.UTF-8"}, "/nb") != key
    assert warm_kernel._startup_key(env, "/other") != key
    # Forked only for this interpreter's launcher and the startup values of every kernel.
    cmd = [sys.executable, "-m", "ipykernel_launcher", "-f", "k.json"]
    assert warm_kernel._forkable(cmd, env)
    assert not warm_kernel._forkable(["/usr/bin/python3", *cmd[1:]], env)
    assert not warm_kernel._forkable([sys.executable, "-X", "dev", *cmd[1:]], env)
    assert not warm_kernel._forkable(cmd, {**env, "PYTHONHASHSEED": "1"})
    assert not warm_kernel._forkable(cmd, {**env, "MPLBACKEND": "Agg"})


@pytest.mark.slow
def test_a_kernel_ends_when_its_zygote_is_killed(tmp_path):
    """The chain that stops everything when a runner is SIGKILLed: worker -> zygote by
    PR_SET_PDEATHSIG, zygote -> kernel by ipykernel's parent poller."""
    import signal
    import sys

    from nflag_book import execute, warm_kernel

    env = execute.kernel_environment(dict(os.environ), {"PYTHONPATH": os.pathsep.join(
        [str(ROOT), str(ROOT / "book" / "_tools")])})
    cmd = [sys.executable, "-m", "ipykernel_launcher", "-f", str(tmp_path / "k.json"),
           "--IPKernelApp.log_level=CRITICAL"]
    try:
        kernel = warm_kernel.launch(cmd, env=env, cwd=str(tmp_path))
        zygote = warm_kernel._ZYGOTE[1]
        assert os.getsid(kernel.pid) == kernel.pid != zygote.pid
        assert kernel.poll() is None
        os.kill(zygote.pid, signal.SIGKILL)
        returncode = kernel.wait(timeout=10)  # the poller looks once a second
        assert returncode == 0 and kernel.poll() == 0
    finally:
        warm_kernel.shutdown()
