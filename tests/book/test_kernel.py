"""What a chapter's kernel starts with: none of the reader's IPython profile."""

from __future__ import annotations

import os
import textwrap

from tests.book.support import (
    NOTEBOOK_HEADER,
)


def test_a_chapter_kernel_reads_no_ipython_profile_of_the_readers(tmp_path):
    """A reader's IPython startup files and kernel config do not reach a chapter, and the
    book's style, applied before pyplot is imported (as Chapter does), is what the
    figures get under the inline backend."""
    from nflag_book import execute

    profile = tmp_path / "ipython" / "profile_default"
    (profile / "startup").mkdir(parents=True)
    (profile / "startup" / "00-poison.py").write_text("poisoned = True\n")
    (profile / "ipython_kernel_config.py").write_text(
        "c.InlineBackend.rc = {'lines.linewidth': 9.0, 'font.size': 31.0}\n")
    notebook = tmp_path / "probe.md"
    notebook.write_text(NOTEBOOK_HEADER + textwrap.dedent("""
        ```{code-cell} ipython3
        assert "poisoned" not in globals(), "a startup file of the reader's profile ran"
        import matplotlib as mpl
        from nflag.plot import figures
        figures.use_style()
        styled = dict(mpl.rcParams)
        import matplotlib.pyplot as plt
        changed = sorted(k for k in styled if mpl.rcParams[k] != styled[k])
        assert set(changed) <= {"interactive", "backend"}, changed
        assert mpl.rcParams["backend"].endswith("backend_inline"), mpl.rcParams["backend"]
        ```
        """))
    env = execute.kernel_environment(dict(os.environ), {
        "NFLAG_FIGURES_DIR": str(tmp_path / "figures"), "IPYTHONDIR": str(tmp_path / "ipython")})
    work = tmp_path / "work"
    work.mkdir()
    # execute.run replaces the environment of the process it runs in (a worker of its
    # own in a build); here that is pytest's, which later tests need back as it was.
    saved = dict(os.environ)
    try:
        outcome = execute.run(execute.Job("probe", notebook, {}, work, tmp_path, env))
    finally:
        os.environ.clear()
        os.environ.update(saved)
    assert outcome.ok, outcome.failure
