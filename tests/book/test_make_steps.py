"""``make test``'s steps: between them they run every test file, and each only once.

The steps name what they run by paths and ``--ignore`` options (the Makefile's
``UNITS_A``, ``BOOK_CACHE``); a new test folder or a changed list could drop a file
from every step, or run it twice.  The commands are read from ``make -n``, as make
expands them.  (``-n`` prints the recipes without running them, except lines that
call ``$(MAKE)``: the environment check runs, and at worst prints that it would
re-create ``.venv``.)
"""

from __future__ import annotations

import os
import re
import shlex
import shutil
import subprocess
from pathlib import Path

import pytest

from tests.book.support import ROOT

# The steps of `make test` that run pytest (the fifth, the quick build, runs none).
STEPS = ("_test-units-a", "_test-units-b", "_test-cache-on-book", "test-site")
# pytest's default python_files.
PATTERNS = ("test_*.py", "*_test.py")


def _pytest_command(make: str, target: str) -> list[str]:
    # Not the MAKEFLAGS of a make this test may run under (its jobserver, its -k).
    env = {k: v for k, v in os.environ.items() if k not in ("MAKEFLAGS", "MFLAGS", "MAKELEVEL")}
    out = subprocess.run([make, "-n", "--no-print-directory", target], cwd=ROOT,
                         capture_output=True, text=True, check=True, env=env).stdout
    lines = [line for line in out.replace("\\\n", " ").splitlines() if " -m pytest " in line]
    assert len(lines) == 1, f"{target}: expected one pytest command, got {lines}"
    words = shlex.split(lines[0].split("||")[0])
    return words[words.index("pytest") + 1:]


def _selected(args: list[str], files: list[Path]) -> set[Path]:
    """The test files a pytest command collects (by path; markers aside)."""
    paths, ignores, it = [], [], iter(args)
    for word in it:
        if word in ("-m", "-o"):
            next(it)
        elif word.startswith("--ignore="):
            ignores.append(ROOT / word.split("=", 1)[1])
        elif not word.startswith("-"):
            paths.append(ROOT / word)
    roots = paths or [ROOT / "tests"]

    def under(f: Path, p: Path) -> bool:
        return f == p or p in f.parents

    return {f for f in files
            if any(under(f, p) for p in roots) and not any(under(f, p) for p in ignores)}


def _test_files() -> list[Path]:
    return sorted({f for pattern in PATTERNS for f in (ROOT / "tests").rglob(pattern)})


def _misplaced(steps: dict[str, list[str]], files: list[Path]) -> dict[str, list[str]]:
    """Each test file run by no step or by more than one, with the steps that run it."""
    marked = re.compile(r"^pytestmark = pytest\.mark\.site$", re.M)
    site = {f for f in files if marked.search(f.read_text(encoding="utf-8"))}
    assert site, "no file of browser checks found"
    runs: dict[Path, list[str]] = {f: [] for f in files}
    for target, args in steps.items():
        marker = args[args.index("-m") + 1] if "-m" in args else ""
        for f in _selected(args, files):
            # A file of browser checks collected by a "not site" step is deselected
            # there, as every other file is by the site step's "-m site".
            if (f in site) == (marker == "site"):
                runs[f].append(target)
    return {f.relative_to(ROOT).as_posix(): t for f, t in runs.items() if len(t) != 1}


@pytest.fixture(scope="module")
def steps() -> dict[str, list[str]]:
    make = shutil.which("make")
    if make is None:
        pytest.skip("needs GNU make")
    return {target: _pytest_command(make, target) for target in STEPS}


def test_every_test_file_runs_in_exactly_one_step(steps):
    files = _test_files()
    assert len(files) > 50
    wrong = _misplaced(steps, files)
    assert not wrong, f"test files run by no step or by several: {wrong}"


def test_the_check_sees_a_file_dropped_or_run_twice(steps):
    files = _test_files()
    units_a = {f.relative_to(ROOT).as_posix() for f in _selected(steps["_test-units-a"], files)}
    dropped = _misplaced({t: a for t, a in steps.items() if t != "_test-units-a"}, files)
    assert set(dropped) == units_a and all(t == [] for t in dropped.values())
    twice = _misplaced({**steps, "again": steps["_test-cache-on-book"]}, files)
    assert set(twice) == {"tests/book/test_cache.py", "tests/book/test_sphinx_jobs.py"}
