"""Test-suite configuration shared by every test module.

Hypothesis runs derandomised by default, so that `make test` and CI draw the same
examples on every run (a red CI is then reproducible, never a coin flip); run
``pytest --hypothesis-profile=explore`` to search with fresh random examples.
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import settings

from tests.site_support import QUICK_SITE, ROOT, is_redirect, open_pages, serve

settings.register_profile("default", derandomize=True, deadline=None, print_blob=True)
settings.register_profile("explore", derandomize=False, deadline=None, max_examples=300)
settings.load_profile("default")


# ---- the built site, for the browser checks (tests/test_site*.py) ------------------
# Defined here, once, so that every browser test module shares one session: each page
# of the site is opened and measured once per run.

@pytest.fixture(scope="session")
def site_dir() -> Path:
    env = os.environ.get("NFLAG_SITE_DIR")
    if env:
        path = Path(env).resolve()
        assert (path / "index.html").is_file(), f"NFLAG_SITE_DIR={env} holds no index.html"
        return path
    # Build (or confirm up to date: a no-op takes about a second) the quick site.
    result = subprocess.run(
        [sys.executable, "-m", "nflag_book", "build", "--profile", "quick"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        env={**os.environ, "PYTHONPATH": str(ROOT / "book" / "_tools")},
    )
    assert result.returncode == 0, result.stdout + result.stderr
    return QUICK_SITE


@pytest.fixture(scope="session")
def pages(site_dir) -> list[str]:
    found = sorted(
        p.relative_to(site_dir).as_posix()
        for p in site_dir.rglob("*.html")
        if "_static" not in p.parts
    )
    assert "index.html" in found
    return found


@pytest.fixture(scope="session")
def browser_report(site_dir, pages):
    """Every page of the site, opened once (not Jupyter Book's redirect to the landing
    chapter, which navigates away before it can be inspected), and the search page's
    results for a word one chapter is about (tests/test_site_pages.py)."""
    with serve(site_dir) as server:
        return open_pages(server, [p for p in pages if not is_redirect(site_dir / p)],
                          search="chirality")
