"""``make test``'s steps: between them they run every test file, and each only once.

The steps name what they run by paths and ``--ignore`` options (the Makefile's
``UNITS_A``, ``BOOK_CACHE``); a new test folder or a changed list could drop a file
from every step, or run it twice.  The commands are read from ``make -n`` (which runs
nothing), so this checks the Makefile as make expands it.
"""

from __future__ import annotations

import re
import shlex
import shutil
import subprocess
from pathlib import Path

import pytest

from tests.book.support import ROOT

# The steps of `make test` that run pytest (the fifth, the quick build, runs none).
STEPS = ("_test-units-a", "_test-units-b", "_test-cache-on-book", "test-site")


def _pytest_command(target: str) -> list[str]:
    out = subprocess.run(
        ["make", "-n", "--no-print-directory", target],
        cwd=ROOT, capture_output=True, text=True, check=True,
        env={"PATH": "/usr/bin:/bin", "HOME": str(Path.home())},
    ).stdout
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


@pytest.fixture(scope="module")
def steps() -> dict[str, list[str]]:
    if shutil.which("make") is None:
        pytest.skip("needs GNU make")
    return {target: _pytest_command(target) for target in STEPS}


def test_every_test_file_runs_in_exactly_one_step(steps):
    files = sorted((ROOT / "tests").rglob("test_*.py"))
    marked = re.compile(r"^pytestmark = pytest\.mark\.site$", re.M)
    site = {f for f in files if marked.search(f.read_text())}
    assert site, "no file of browser checks found"
    runs: dict[Path, list[str]] = {f: [] for f in files}
    for target, args in steps.items():
        marker = args[args.index("-m") + 1] if "-m" in args else ""
        for f in _selected(args, files):
            # A file of browser checks collected by a "not site" step is deselected
            # there, as every other file is by the site step's "-m site".
            if (f in site) == (marker == "site"):
                runs[f].append(target)
    wrong = {f.relative_to(ROOT).as_posix(): t for f, t in runs.items() if len(t) != 1}
    assert not wrong, f"test files run by no step or by several: {wrong}"


def test_the_check_sees_a_dropped_folder(steps):
    files = sorted((ROOT / "tests").rglob("test_*.py"))
    units_a = _selected(steps["_test-units-a"], files)
    assert units_a and all("tests/book" not in f.as_posix() for f in units_a)
    # Without the first half, its folders are run by no step: the test above would fail.
    rest = set().union(*(_selected(a, files) for t, a in steps.items() if t != "_test-units-a"))
    assert units_a - rest == units_a
