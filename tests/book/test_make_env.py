"""``make env``: made, repaired, re-synced, serialised, cheap when whole."""

from __future__ import annotations

import os
import shutil
import subprocess
import time
from pathlib import Path

import pytest

from tests.book.support import (
    ROOT,
)

# Stands in for uv in a copy of the Makefile: records its calls, makes a real (empty)
# venv, and "installs" fakepkg, leaving metadata that a plain sync trusts, as uv does.
_FAKE_UV = """#!/bin/bash
echo "$*" >> "$FAKE_UV_LOG"
case "$1 $2" in
  "venv --quiet")
    sleep 1  # widen the window two unserialised makes would race in
    dir="${@: -1}"
    [ -e "$dir/bin/python" ] && { echo "virtual environment already exists" >&2; exit 1; }
    exec python3 -m venv --without-pip "$dir" ;;
  "pip sync")
    py=""; reinstall=0
    while [ $# -gt 0 ]; do
      case "$1" in --python) py="$2"; shift ;; --reinstall) reinstall=1 ;; esac; shift
    done
    site=$("$py" -c 'import sysconfig; print(sysconfig.get_paths()["purelib"])')
    if [ $reinstall = 1 ] || [ ! -e "$site/fakepkg.dist-info" ]; then
      mkdir -p "$site/fakepkg.dist-info"; echo "VALUE = 1" > "$site/fakepkg.py"
    fi ;;
  "pip install") ;;
  *) echo "fake uv: unexpected $*" >&2; exit 2 ;;
esac
"""


def _fake_uv_env(tmp: Path) -> dict[str, str]:
    env = {
        **os.environ,
        "PATH": f"{tmp / 'bin'}{os.pathsep}{os.environ['PATH']}",
        "FAKE_UV_LOG": str(tmp / "uv.log"),
    }
    env.pop("MAKEFLAGS", None)
    env.pop("MAKELEVEL", None)
    return env


def _make_env_in(tmp: Path) -> subprocess.Popen:
    return subprocess.Popen(
        ["make", "env", "ENV_IMPORTS=fakepkg"],
        cwd=tmp / "proj",
        env=_fake_uv_env(tmp),
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )


@pytest.fixture(scope="module")
def _made_env(tmp_path_factory):
    """A copy of the Makefile, a fake uv, and the .venv a first ``make env`` made with them."""
    if shutil.which("make") is None or shutil.which("flock") is None:
        pytest.skip("needs GNU make and flock(1)")
    tmp = tmp_path_factory.mktemp("make-env")
    root = tmp / "proj"
    root.mkdir()
    shutil.copy2(ROOT / "Makefile", root / "Makefile")
    (root / "environment.lock").write_text("# pinned\n")
    (root / "pyproject.toml").write_text("[project]\nname = 'x'\n")
    (tmp / "bin").mkdir()
    (tmp / "bin" / "uv").write_text(_FAKE_UV)
    (tmp / "bin" / "uv").chmod(0o755)
    proc = _make_env_in(tmp)
    out, _ = proc.communicate(timeout=120)
    assert proc.returncode == 0 and (root / ".venv" / "bin" / "python").exists(), out
    calls = (tmp / "uv.log").read_text().splitlines()
    assert [c.split()[0:2] for c in calls][:2] == [["venv", "--quiet"], ["pip", "sync"]]
    (tmp / "uv.log").unlink()
    return tmp


@pytest.fixture
def make_env(tmp_path, _made_env):
    """``make env`` in a copy of :func:`_made_env` (modification times kept); returns a runner."""
    shutil.copytree(_made_env, tmp_path, symlinks=True, dirs_exist_ok=True)
    root, log = tmp_path / "proj", tmp_path / "uv.log"

    def calls() -> list[str]:
        return log.read_text().splitlines() if log.exists() else []

    def start() -> subprocess.Popen:
        return _make_env_in(tmp_path)

    def run() -> tuple[int, str, float]:
        t = time.perf_counter()
        proc = start()
        out, _ = proc.communicate(timeout=120)
        return proc.returncode, out, time.perf_counter() - t

    run.root, run.calls, run.start, run.log = root, calls, start, log
    return run


def _site_packages(venv: Path) -> Path:
    return next((venv / "lib").glob("python3*/site-packages"))


def test_make_env_is_a_cheap_no_op_when_the_environment_is_whole(make_env):
    code, out, seconds = make_env()
    assert code == 0, out
    assert make_env.calls() == [], "uv ran although nothing was wrong"
    assert seconds < 1.0, f"the check took {seconds:.2f} s"


def test_make_env_recreates_a_venv_without_its_interpreter(make_env):
    (make_env.root / ".venv" / "bin" / "python").unlink()
    code, out, _ = make_env()
    assert code == 0, out
    assert "has no working Python 3.11" in out and "re-creating it" in out, out
    assert any(c.startswith("venv ") for c in make_env.calls())
    assert (make_env.root / ".venv" / "bin" / "python").exists()


def test_make_env_repairs_a_package_gone_behind_the_stamp(make_env):
    # The stamp is fresh and the metadata is there; only the files are gone.
    (_site_packages(make_env.root / ".venv") / "fakepkg.py").unlink()
    code, out, _ = make_env()
    assert code == 0, out
    assert "'import fakepkg' fails" in out and "reinstalling all" in out, out
    assert any("--reinstall" in c for c in make_env.calls()), make_env.calls()
    assert (_site_packages(make_env.root / ".venv") / "fakepkg.py").exists()


def test_a_module_of_the_project_directory_does_not_stand_in_for_the_installed_one(make_env):
    # `python -c` run from the project puts that directory on sys.path, where nflag's
    # sources are: the check must not take them for the editable install uv removed.
    (make_env.root / "fakepkg.py").write_text("VALUE = 1\n")
    (_site_packages(make_env.root / ".venv") / "fakepkg.py").unlink()
    code, out, _ = make_env()
    assert code == 0, out
    assert "'import fakepkg' fails" in out, out
    assert (_site_packages(make_env.root / ".venv") / "fakepkg.py").exists()


def test_make_env_syncs_when_the_lock_is_newer(make_env):
    lock = make_env.root / "environment.lock"
    future = time.time() + 5
    os.utime(lock, (future, future))
    code, out, _ = make_env()
    assert code == 0 and "syncing" in out, out
    assert [c.split()[:2] for c in make_env.calls()] == [["pip", "sync"], ["pip", "install"]]


def test_two_makes_at_once_create_the_environment_once(make_env):
    shutil.rmtree(make_env.root / ".venv")
    procs = [make_env.start() for _ in range(2)]
    outs = [p.communicate(timeout=120)[0] for p in procs]
    assert [p.returncode for p in procs] == [0, 0], outs
    venvs = [c for c in make_env.calls() if c.startswith("venv ")]
    assert len(venvs) == 1, (make_env.calls(), outs)
    assert (make_env.root / ".venv" / "bin" / "python").exists()


