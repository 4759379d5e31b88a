"""File-system errors: one clear message each, never a traceback."""

from __future__ import annotations

import os
import re

import pytest
from nflag_book.project import Project

from tests.book.support import (
    run_book,
    write_manifest,
)


def test_a_file_where_the_build_directory_belongs_is_one_clear_error(bare_project):
    write_manifest(bare_project, [{"chapter": "t1", "parameters": {"n": 3}}])
    (bare_project / "book" / "_build").write_text("not a directory\n")
    result = run_book(bare_project, "quick", "--no-site")
    out = result.stdout + result.stderr
    assert result.returncode == 1, out
    assert "Traceback" not in out, out
    assert re.search(r"ERROR: cannot create book/_build/quick\S*: book/_build is a file", out), out
    assert "move or delete it" in out, out


@pytest.mark.parametrize(
    ("code", "advice"),
    [
        ("EROFS", "the file system is read-only; build in a writable copy"),
        ("EACCES", "permission denied; make it writable for you"),
        ("ENOSPC", "the disk is full"),
    ],
)
def test_unwritable_files_are_one_clear_error(bare_project, monkeypatch, capsys, code, advice):
    """Read-only trees and permissions, simulated: tests run as root, who may write anyway."""
    import errno

    from nflag_book import runner, site

    write_manifest(bare_project, [{"chapter": "t1", "parameters": {"n": 3}}])

    def refuse(path, text):
        number = getattr(errno, code)
        raise OSError(number, os.strerror(number), str(path))

    monkeypatch.setattr(site, "write_if_changed", refuse)
    status = runner.build_book("quick", site_build=False, project=Project(bare_project))
    out = capsys.readouterr().out
    assert status == 1, out
    assert re.search(rf"ERROR: cannot write book/_build/quick/src/_toc\.yml: {advice}", out), out


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes to read-only directories anyway")
def test_a_read_only_build_directory_is_one_clear_error(bare_project):
    write_manifest(bare_project, [{"chapter": "t1", "parameters": {"n": 3}}])
    build = bare_project / "book" / "_build"
    build.mkdir()
    build.chmod(0o555)
    try:
        result = run_book(bare_project, "quick", "--no-site")
    finally:
        build.chmod(0o755)
    out = result.stdout + result.stderr
    assert result.returncode == 1 and "Traceback" not in out, out
    assert "ERROR: cannot write book/_build" in out and "permission denied" in out, out


def test_other_os_errors_keep_their_traceback(bare_project):
    import errno

    from nflag_book import runner

    assert (
        runner.file_system_error(Project(bare_project), OSError(errno.EIO, "I/O error", "x"))
        is None
    )
    assert runner.file_system_error(Project(bare_project), OSError(errno.EROFS, "ro")) is None


