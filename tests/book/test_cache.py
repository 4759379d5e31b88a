"""Building and caching: what a build executes, reuses and says, and determinism.

The determinism test compares a clean build of real chapters in a copy with the quick
tree ``make test`` builds anyway (``book/_build/quick``; ``make test`` builds it
before these tests, and the test builds it when it is missing).
"""

from __future__ import annotations

import html as html_lib
import re
import textwrap
import time
from pathlib import Path

import pytest
import yaml
from nflag_book import manifest as mf
from nflag_book.project import Project

from tests.book.support import (
    ROOT,
    copy_project,
    quick_html,
    run_book,
    run_cli,
    tiny_chapter,
    tree_digest,
    write_manifest,
)


@pytest.mark.slow
def test_build_executes_then_reuses(tiny_project):
    from nflag_book.runner import available_cores

    root, first = tiny_project
    assert "[t1] executed" in first.stdout and "no previous run" in first.stdout
    # The command's default: Sphinx on as many processes as chapters, one a core.
    cores = available_cores()
    assert f"Sphinx on {cores} process{'es' if cores > 1 else ''})" in first.stdout
    assert (quick_html(root) / "chapters" / "t1.html").is_file()
    start = time.perf_counter()
    second = run_cli(root)  # what a user waits for, Python's start included
    elapsed = time.perf_counter() - start
    assert second.returncode == 0, second.stdout + second.stderr
    assert "[t1] reused" in second.stdout
    assert "site up to date" in second.stdout
    assert elapsed < 10, f"a no-op build took {elapsed:.1f} s"


@pytest.mark.slow
def test_a_damaged_site_is_detected_and_rebuilt(tiny_copy):
    root = tiny_copy
    html = quick_html(root)
    page = html / "chapters" / "t1.html"
    originals = {p: p.read_bytes() for p in (page, html / "index.html", html / "genindex.html")}
    page.unlink()  # deleted
    with (html / "index.html").open("r+b") as fh:  # truncated
        fh.truncate(100)
    with (html / "genindex.html").open("ab") as fh:  # garbage appended
        fh.write(b"\0garbage")
    (html / "stray.html").write_text("not built by Sphinx")  # garbage added

    result = run_book(root)
    assert result.returncode == 0, result.stdout + result.stderr
    out = result.stdout
    assert "site damaged:" in out and "rebuilding it from scratch" in out, out
    rel = "book/_build/quick/_build/html"
    for name, why in [
        ("chapters/t1.html", "missing"),
        ("index.html", "changed since it was built"),
        ("genindex.html", "changed since it was built"),
        ("stray.html", "not part of the built site"),
    ]:
        assert f"{rel}/{name} ({why})" in out, (name, out)
    assert "(full build," in out, out
    for path, data in originals.items():
        assert path.read_bytes() == data, f"{path.name} not restored"
    assert not (html / "stray.html").exists()

    start = time.perf_counter()
    again = run_book(root)
    elapsed = time.perf_counter() - start
    assert "site up to date" in again.stdout and "site damaged" not in again.stdout, again.stdout
    assert elapsed < 10, f"a no-op build took {elapsed:.1f} s"


@pytest.mark.slow
def test_quick_build_never_touches_the_full_tree(tiny_project):
    root, _ = tiny_project
    for name in ("chapters", "figures", "_toc.yml", "figure-index.md"):
        assert not (root / "book" / name).exists(), name
    assert not (root / "book" / "_build" / "html").exists()
    quick = root / "book" / "_build" / "quick" / "src"
    assert (quick / "figures" / "t1-line.pdf").is_file()


@pytest.mark.slow
def test_page_shows_glued_numbers_and_the_run_parameters(tiny_project):
    root, _ = tiny_project
    html = (quick_html(root) / "chapters" / "t1.html").read_text()
    assert re.search(r"There are\s*<span[^>]*>3</span>\s*points", html), "quick value n=3 not glued"
    report = html_lib.unescape(
        re.sub(r"<[^>]+>", "", (quick_html(root) / "execution-report.html").read_text())
    )
    assert "n = 3" in report and "t1" in report
    figs = (quick_html(root) / "figure-index.html").read_text()
    assert "@misc{nflag-fig-t1-line" in html_lib.unescape(re.sub(r"<[^>]+>", "", figs))
    for ext in ("pdf", "svg", "png"):
        assert re.search(rf'href="_downloads/[0-9a-f]+/t1-line\.{ext}"', figs), ext


_HELPER_BODY = textwrap.dedent("""
    ```{code-cell} ipython3
    from nflag import tiny_helper
    assert tiny_helper.VALUE == 1
    ```
    """)


def test_used_files_are_the_imported_modules_and_their_packages_data():
    from nflag_book import cachekey

    files = {
        name: "h"
        for name in (
            "nflag/__init__.py",
            "nflag/rft.py",
            "nflag/cli.py",
            "nflag/data/random_cells.json",
            "nflag/ledger/__init__.py",
            "nflag/ledger/snapshot.py",
            "nflag/ledger/snapshot.json",
        )
    }
    used = cachekey.used_files(["nflag/__init__.py", "nflag/rft.py"], files)
    assert used == ["nflag/__init__.py", "nflag/data/random_cells.json", "nflag/rft.py"]
    used = cachekey.used_files(["nflag/__init__.py", "nflag/ledger/__init__.py"], files)
    assert "nflag/ledger/snapshot.json" in used and "nflag/ledger/snapshot.py" not in used


def _outcomes(out: str) -> dict[str, str]:
    """Chapter id -> "reused", or the reason it executed, from a build's output."""
    found = {}
    for line in out.splitlines():
        if m := re.match(r"\s*\[(\w+)\] reused ", line):
            found[m.group(1)] = "reused"
        elif m := re.match(r"\s*\[(\w+)\] executed in [\d.]+ s -- (.*)$", line):
            found[m.group(1)] = m.group(2)
    return found


@pytest.mark.slow
def test_changes_re_execute_with_the_reason_and_only_what_they_touch(tmp_path):
    """Each change runs exactly the chapters it concerns, and the build says why.

    The notebook, the parameters, an nflag module only t1 imported, one every chapter
    imported, a data file of the package, a figure deleted; and changes that concern
    no chapter: a module nobody imported, a new module.  Several changes share a
    build; each chapter's reason names exactly its own.
    """
    import json

    root = copy_project(tmp_path / "p")
    for stale in (root / "notebooks").glob("*.md"):
        stale.unlink()
    (root / "nflag" / "tiny_helper.py").write_text("VALUE = 1\n")
    (root / "nflag" / "tiny_table.json").write_text("[1]\n")  # data of the top package
    (root / "notebooks" / "t1.md").write_text(tiny_chapter("t1", body=_HELPER_BODY))
    (root / "notebooks" / "t2.md").write_text(tiny_chapter("t2"))
    entries = [{"chapter": "t1", "parameters": {"n": 3}}, {"chapter": "t2", "parameters": {"n": 3}}]
    write_manifest(root, entries)
    first = run_book(root, "quick", "--no-site")
    assert first.returncode == 0, first.stdout + first.stderr
    assert _outcomes(first.stdout) == {"t1": "no previous run", "t2": "no previous run"}

    tree = Project(root).tree("quick")
    modules = json.loads(tree.record("t1").read_text())["cache_key"]["nflag_modules"]
    for name in ("nflag/__init__.py", "nflag/tiny_helper.py", "nflag/tiny_table.json"):
        assert name in modules, (name, sorted(modules))
    # Neither the CLI nor the data of a subpackage the chapter never imported.
    assert "nflag/cli.py" not in modules, sorted(modules)
    assert "nflag/population/data/random_cells.json" not in modules, sorted(modules)
    t2_modules = json.loads(tree.record("t2").read_text())["cache_key"]["nflag_modules"]
    assert "nflag/tiny_helper.py" not in t2_modules

    def build() -> dict[str, str]:
        result = run_book(root, "quick", "--no-site")
        assert result.returncode == 0, result.stdout
        return _outcomes(result.stdout)

    # t1's notebook; a module no chapter imported; a module that is new.
    nb = root / "notebooks" / "t1.md"
    nb.write_text(nb.read_text().replace("points.", "points in all."))
    with (root / "nflag" / "cli.py").open("a") as fh:
        fh.write("\n# touched by a test\n")
    (root / "nflag" / "brand_new.py").write_text("X = 1\n")
    assert build() == {"t1": "notebooks/t1.md changed", "t2": "reused"}

    # A module only t1 imported; t2's parameters.
    (root / "nflag" / "tiny_helper.py").write_text("VALUE = 1  # edited\n")
    entries[1]["parameters"]["n"] = 4
    write_manifest(root, entries)
    assert build() == {"t1": "nflag/tiny_helper.py changed", "t2": "parameters changed"}

    # A module every chapter imported (nflag/__init__.py imports nflag.constants) and a
    # data file of the package: both chapters, each naming both files.
    with (root / "nflag" / "constants.py").open("a") as fh:
        fh.write("\n# touched by a test\n")
    (root / "nflag" / "tiny_table.json").write_text("[2]\n")
    both = "nflag/constants.py changed, nflag/tiny_table.json changed"
    assert build() == {"t1": both, "t2": both}

    (tree.figures / "t1-line.png").unlink()
    assert build() == {"t1": "figure file t1-line.png missing", "t2": "reused"}


@pytest.mark.slow
def test_a_run_record_of_the_old_format_is_stale_once(tiny_copy):
    import json

    root = tiny_copy
    record_path = Project(root).tree("quick").record("t1")
    record = json.loads(record_path.read_text())
    key = record["cache_key"]
    # What the previous runner wrote: the whole package hashed, no module list.
    record["cache_key"] = {
        "digest": key["digest"],
        "components": {**key["components"], "nflag": "0" * 64},
        "nflag_files": {"nflag/__init__.py": "0" * 64},
    }
    record_path.write_text(json.dumps(record, indent=2, sort_keys=True) + "\n")
    out = run_book(root, "quick", "--no-site").stdout
    assert re.search(r"\[t1\] executed .*older runner", out), out
    out = run_book(root, "quick", "--no-site").stdout
    assert "[t1] reused" in out, out


@pytest.mark.slow
def test_failing_chapter_reports_cell_and_leaves_site_untouched(tiny_copy):
    root = tiny_copy
    html = quick_html(root)
    before = tree_digest(html)
    before_figs = tree_digest(root / "book" / "_build" / "quick" / "src" / "figures")
    body = textwrap.dedent("""
        ```{code-cell} ipython3
        values = [1, 2, 3]
        raise ValueError(f"deliberate failure with {len(values)} values")
        ```
        """)
    (root / "notebooks" / "t1.md").write_text(tiny_chapter("t1", body=body))
    result = run_book(root)
    assert result.returncode != 0
    out = result.stdout
    assert "chapter t1 failed in the cell at notebooks/t1.md:" in out
    assert re.search(r"notebooks/t1\.md:\d+", out), out
    assert 'raise ValueError(f"deliberate failure' in out  # the cell's code
    assert "ValueError: deliberate failure with 3 values" in out  # the error
    assert "left untouched" in out
    assert tree_digest(html) == before
    assert tree_digest(root / "book" / "_build" / "quick" / "src" / "figures") == before_figs


@pytest.mark.slow
def test_sphinx_warning_fails_the_build_and_keeps_the_site(tiny_copy):
    root = tiny_copy
    before = tree_digest(quick_html(root))
    index = root / "book" / "index.md"
    index.write_text(index.read_text() + "\nSee {doc}`no-such-page`.\n")
    result = run_book(root)
    assert result.returncode != 0
    assert "no-such-page" in result.stdout
    assert tree_digest(quick_html(root)) == before


@pytest.mark.slow
def test_figure_saved_with_other_parameters_is_rejected(tmp_path):
    root = copy_project(tmp_path / "p")
    for stale in (root / "notebooks").glob("*.md"):
        stale.unlink()
    text = tiny_chapter("t1").replace("params=dict(n=n)", "params=dict(n=n + 1)")
    (root / "notebooks" / "t1.md").write_text(text)
    write_manifest(root, [{"chapter": "t1", "parameters": {"n": 3}}])
    result = run_book(root)
    assert result.returncode != 0
    assert "not the ones the chapter ran with" in result.stdout


def _outputs(src: Path) -> dict[str, str]:
    """SHA-256 of a tree's executed notebooks and of every figure file, by path."""
    return {
        **{f"figures/{k}": v for k, v in tree_digest(src / "figures").items()},
        **{
            f"chapters/{k}": v
            for k, v in tree_digest(src / "chapters").items()
            if k.endswith(".ipynb")
        },
    }


@pytest.mark.slow
def test_a_clean_build_of_the_real_chapters_is_identical_to_the_quick_tree(tmp_path, monkeypatch):
    """Executed notebooks and every figure file: byte-identical across clean builds.

    One build is the project's own quick tree, ``book/_build/quick``: ``make test``
    makes it before this test runs (here it is only checked, every chapter
    reused), and this test makes it when it is missing or stale.  The other is a
    clean build of a copy of the project, recording the same git commit (figures
    carry it in their metadata), of a few real chapters that between them glue
    numbers and markdown, save figures, and include the landing chapter: what could
    make a build differ from the next (an unordered set, a time stamp, a path) is in
    the pipeline, which they all share, and a clean build of every chapter would
    double ``make test``'s longest step.
    """
    from nflag_book import runner

    from nflag.plot import provenance

    project = Project(ROOT)
    tree = project.tree("quick")
    chapters = [ch.id for ch in mf.load(project).chapters]

    def commits() -> set[str]:
        return {runner.read_json(tree.record(cid))["git_commit"] for cid in chapters}

    made = run_book(ROOT, "quick", "--no-site")
    assert made.returncode == 0, made.stdout
    if len(commits()) != 1:  # chapters reused from builds at different commits
        made = run_book(ROOT, "quick", "--no-site", "--force")
        assert made.returncode == 0, made.stdout
    (commit,) = commits()
    expected = _outputs(tree.src)
    keys = {cid: runner.read_json(tree.record(cid))["cache_key"]["digest"] for cid in chapters}

    root = copy_project(tmp_path / "copy")
    subset = {"00_findings", "01_rft", "08_parameters"}
    path = root / "book" / "manifest.yml"
    data = yaml.safe_load(path.read_text(encoding="utf-8"))
    for part in data["parts"]:
        part["entries"] = [e for e in part["entries"]
                           if "chapter" not in e or e["chapter"] in subset]
    data["parts"] = [p for p in data["parts"] if p["entries"]]
    path.write_text(yaml.safe_dump(data, sort_keys=False), encoding="utf-8")
    for notebook in (root / "notebooks").glob("*.md"):
        if notebook.stem not in subset:
            notebook.unlink()
    chapters = sorted(subset)
    expected = {k: v for k, v in expected.items()
                if k.removeprefix("chapters/").removesuffix(".ipynb") in subset
                or k.startswith("figures/")}
    monkeypatch.setattr(runner, "git_info", lambda *a, **k: provenance.GitInfo(commit, None))
    result = run_book(root, "quick", "--no-site")
    assert result.returncode == 0, result.stdout
    assert "reused" not in result.stdout, result.stdout
    copy = Project(root).tree("quick")
    copy_keys = {cid: runner.read_json(copy.record(cid))["cache_key"]["digest"] for cid in chapters}
    # Equal keys: the same inputs (and a key that does not depend on where the project is).
    changed = sorted(cid for cid in chapters if keys[cid] != copy_keys[cid])
    assert not changed, f"inputs of {changed} changed during the test (or the key has a path)"
    actual = _outputs(copy.src)
    assert actual, "the build produced nothing"
    assert any(k.endswith(".pdf") for k in actual)
    assert all(f"chapters/{cid}.ipynb" in actual for cid in chapters)
    # Every file of the subset's build, byte for byte as in the full quick tree.
    differing = sorted(k for k in actual if expected.get(k) != actual[k])
    assert not differing, differing



def test_another_blas_kernel_setting_runs_the_chapter_again(tiny_copy):
    """Chapter outputs agree across OpenBLAS kernels only to round-off, so a run recorded
    under another OPENBLAS_CORETYPE is not reused.  (The variable is never set here: the
    record is edited to say it ran under another setting.)"""
    import json

    root = tiny_copy
    record = Project(root).tree("quick").record("t1")
    data = json.loads(record.read_text())
    assert "blas" in data["cache_key"]["components"]
    data["cache_key"]["components"]["blas"] = "OPENBLAS_CORETYPE=SomeOtherKernel"
    record.write_text(json.dumps(data))
    changed = run_book(root, "quick", "--no-site")
    assert re.search(r"\[t1\] executed .*the BLAS kernel setting changed "
                     r"\(OPENBLAS_CORETYPE=SomeOtherKernel -> ", changed.stdout), changed.stdout
    again = run_book(root, "quick", "--no-site")
    assert "[t1] reused" in again.stdout, again.stdout


