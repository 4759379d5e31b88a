"""Fixtures of the book tooling's tests: a built one-chapter copy, and a bare one."""

from __future__ import annotations

import shutil

import pytest

from tests.book.support import copy_project, run_cli, tiny_chapter, write_manifest


@pytest.fixture(scope="session")
def tiny_project(tmp_path_factory):
    """A copy of the project whose manifest lists one tiny chapter, built once (quick)."""
    root = copy_project(tmp_path_factory.mktemp("tiny") / "project")
    for stale in (root / "notebooks").glob("*.md"):
        stale.unlink()
    (root / "notebooks" / "t1.md").write_text(tiny_chapter("t1"))
    write_manifest(root, [{"chapter": "t1", "parameters": {"n": 5}, "quick": {"n": 3}}])
    first = run_cli(root)
    assert first.returncode == 0, first.stdout + first.stderr
    return root, first


@pytest.fixture
def tiny_copy(tiny_project, tmp_path):
    """A copy of :func:`tiny_project`, built, for a test to change (its root)."""
    root = tmp_path / "p"
    shutil.copytree(tiny_project[0], root)
    return root


@pytest.fixture
def bare_project(tmp_path):
    root = copy_project(tmp_path / "p")
    (root / "notebooks" / "t1.md").write_text(tiny_chapter("t1"))
    return root


@pytest.fixture(autouse=True)
def _no_zygote_left():
    """A test that ran a chapter in this process leaves no kernel zygote behind (in a
    build, a zygote ends with its worker)."""
    yield
    import sys

    warm_kernel = sys.modules.get("nflag_book.warm_kernel")
    if warm_kernel is not None:
        warm_kernel.shutdown()
