"""The book pipeline: manifest, cache, failure handling, determinism.

Most tests build a *temporary copy* of the project (sources only, no outputs) with
the real runner, so nothing here touches the book's own chapters, figures or site.
They run the runner in this process (:func:`run_book`: the same ``build_book`` the
command line calls, without the ~2 s of starting Python and importing nflag each
time); the tests of the command line itself, of signals and of a killed build
start it as ``python -m nflag_book`` (:func:`run_cli`, :func:`_start_book`).

The determinism test compares a clean build of the real chapters in a copy with
the quick tree ``make test`` builds anyway (``book/_build/quick``; ``make test``
builds it before the package tests, and the test builds it when it is missing).
"""

from __future__ import annotations

import hashlib
import html as html_lib
import os
import re
import shutil
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "book" / "_tools"))

from nflag_book import manifest as mf  # noqa: E402
from nflag_book.project import Project  # noqa: E402

_COPY = [
    "_config.yml",
    "environment.lock",
    "pyproject.toml",
    "CITATION.cff",
    "README.md",
    "book",
    "notebooks",
    "nflag",
]
_GENERATED = {
    "_build",
    "chapters",
    "figures",
    "_generated",
    "_toc.yml",
    "figure-index.md",
    "execution-report.md",
    "__pycache__",
    ".ipynb_checkpoints",
}

NOTEBOOK_HEADER = """\
---
jupytext:
  text_representation:
    extension: .md
    format_name: myst
kernelspec:
  display_name: Python 3
  language: python
  name: python3
---
"""


_TINY = textwrap.dedent("""
    # Tiny chapter @ID@

    ```{code-cell} ipython3
    :tags: [parameters]
    @PARAMS@
    ```

    ```{code-cell} ipython3
    import matplotlib.pyplot as plt
    from nflag_book.chapter import Chapter
    ch = Chapter("@ID@", params=dict(n=n))
    ch.number("@ID@-n", n)
    fig, ax = plt.subplots()
    ax.plot(range(n), range(n))
    ch.figure(fig, "@LABEL@", caption="A line of $n$ points.")
    ```
    @BODY@
    There are {glue:text}`@ID@-n:d` points.

    ```{glue:figure} @LABEL@
    :name: fig-@ID@

    {glue:md}`@LABEL@-caption:myst`
    ```
    """)


def tiny_chapter(chapter_id: str, body: str = "", *, params: str = "n = 3") -> str:
    """A small real chapter: parameters cell, a glued number and a saved figure."""
    text = (
        _TINY.replace("@ID@", chapter_id)
        .replace("@LABEL@", chapter_id.replace("_", "-") + "-line")
        .replace("@PARAMS@", params)
        .replace("@BODY@", body)
    )
    return NOTEBOOK_HEADER + text


def copy_project(dest: Path) -> Path:
    def ignore(directory: str, names: list[str]) -> set[str]:
        here = Path(directory)
        if here == ROOT / "book":
            return {n for n in names if n in _GENERATED}
        return {n for n in names if n in {"__pycache__", ".ipynb_checkpoints", "_build"}}

    dest.mkdir(parents=True)
    for name in _COPY:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=ignore)
        else:
            shutil.copy2(src, dest / name)
    # The real book's landing page is a chapter; the test books have a plain root page.
    (dest / "book" / "index.md").write_text("# A test book\n", encoding="utf-8")
    return dest


def write_manifest(root: Path, chapters: list[dict]) -> None:
    data = {
        "root": "index",
        "parts": [
            {"caption": "Chapters", "entries": chapters},
            {
                "caption": "About this build",
                "entries": [{"generated": "figure-index"}, {"generated": "execution-report"}],
            },
        ],
    }
    (root / "book" / "manifest.yml").write_text(yaml.safe_dump(data, sort_keys=False))


def run_cli(root: Path, profile: str = "quick", *extra: str) -> subprocess.CompletedProcess:
    """``python -m nflag_book build`` in the copy at ``root``, as ``make`` runs it."""
    env = {**os.environ, "PYTHONPATH": str(root / "book" / "_tools")}
    return subprocess.run(
        [sys.executable, "-m", "nflag_book", "build", "--profile", profile, *extra],
        cwd=root,
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )


def run_book(root: Path, profile: str = "quick", *extra: str) -> subprocess.CompletedProcess:
    """The build of :func:`run_cli`, run by this process: its status and what it printed.

    ``extra`` takes the options ``--no-site`` and ``--force``.
    """
    import contextlib
    import io

    from nflag_book import runner

    unknown = set(extra) - {"--no-site", "--force"}
    assert not unknown, f"run_book: options {unknown} not supported; use run_cli"
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(out):
        status = runner.build_book(
            profile,
            jobs=2,
            force="--force" in extra,
            site_build="--no-site" not in extra,
            project=Project(root),
        )
    return subprocess.CompletedProcess(["build_book", profile, *extra], status, out.getvalue(), "")


def tree_digest(path: Path) -> dict[str, str]:
    return {
        p.relative_to(path).as_posix(): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(path.rglob("*"))
        if p.is_file()
    }


@pytest.fixture(scope="module")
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


def quick_html(root: Path) -> Path:
    return root / "book" / "_build" / "quick" / "_build" / "html"


# ---- the manifest ------------------------------------------------------------------


def test_the_real_manifest_is_valid_and_generates_the_toc():
    project = Project(ROOT)
    book = mf.load(project)
    assert book.chapters, "the manifest lists no chapter"
    toc = yaml.safe_load(book.toc_yaml())
    files = [c["file"] for part in toc["parts"] for c in part["chapters"]]
    # The root (the landing chapter) heads the toc and is not repeated in a part.
    assert toc["root"] == book.root and book.root not in files
    assert files == [e.docname for p in book.parts for e in p.entries if e.docname != book.root]
    assert {f"chapters/{c.id}" for c in book.chapters} <= {*files, book.root}
    assert {"figure-index", "execution-report"} <= set(files)
    for ch in book.chapters:
        assert set(ch.quick) <= set(ch.parameters)
        assert set(ch.parameters) == set(mf.notebook_parameters(project.notebook(ch.id)))


def test_every_chapter_notebook_is_in_the_manifest():
    listed = {c.id for c in mf.load(Project(ROOT)).chapters}
    on_disk = {p.stem for p in (ROOT / "notebooks").glob("*.md")}
    assert on_disk == listed, "a notebook is not listed in book/manifest.yml (or vice versa)"


@pytest.fixture
def bare_project(tmp_path):
    root = copy_project(tmp_path / "p")
    (root / "notebooks" / "t1.md").write_text(tiny_chapter("t1"))
    return root


@pytest.mark.parametrize(
    ("entry", "message"),
    [
        ({"chapter": "t1", "parameters": {}}, r"missing \['n'\]"),
        ({"chapter": "t1", "parameters": {"n": 1, "m": 2}}, r"not in the notebook \['m'\]"),
        (
            {"chapter": "t1", "parameters": {"n": 1}, "quick": {"k": 1}},
            r"unknown parameters \['k'\]",
        ),
        ({"chapter": "t1", "parameters": {"n": "1e-3"}}, "read as a string"),
        ({"chapter": "nope", "parameters": {}}, "no notebook notebooks/nope.md"),
        ({"chapter": "t1", "paramters": {"n": 1}}, r"unknown key\(s\) \['paramters'\]"),
        ({"page": "missing-page"}, "needs the file book/missing-page.md"),
        ({"generated": "errata"}, "generated page 'errata' unknown"),
        ({"chapter": "t1", "page": "index"}, "exactly one of"),
    ],
)
def test_manifest_errors_name_the_problem(bare_project, entry, message):
    write_manifest(bare_project, [entry])
    with pytest.raises(mf.ManifestError, match=message):
        mf.load(Project(bare_project))


def test_manifest_rejects_duplicates_and_bad_parameter_cells(bare_project):
    entry = {"chapter": "t1", "parameters": {"n": 1}}
    write_manifest(bare_project, [entry, entry])
    with pytest.raises(mf.ManifestError, match="already listed"):
        mf.load(Project(bare_project))
    (bare_project / "notebooks" / "t1.md").write_text(tiny_chapter("t1", params="n = 3\nprint(n)"))
    write_manifest(bare_project, [entry])
    with pytest.raises(mf.ManifestError, match="only contain 'name = value'"):
        mf.load(Project(bare_project))


# Each row: the manifest's chapter entries as YAML text (indented under `entries:`),
# and a regex the error must match.  The error names the entry, the key and what is
# allowed.  Notebooks: t1 has `n = 3`; t2 has `n = 3`, `scale = 1.0`,
# `evidence_digits = 4`, `label = "a"`.  Add a row to test a new rule.
_MANIFEST_VALUE_ERRORS = [
    # duplicate keys: YAML would silently keep the last one
    (
        "- chapter: t1\n  parameters:\n    n: 3\n    n: 4\n",
        r"entries\[0\] \(chapter t1\)\.parameters: key 'n' appears twice \(lines \d+ and \d+\)",
    ),
    (
        "- chapter: t1\n  parameters: {n: 3}\n  parameters: {n: 4}\n",
        r"\(chapter t1\): key 'parameters' appears twice",
    ),
    (
        "- chapter: t1\n  chapter: t2\n  parameters: {n: 3}\n",
        r"key 'chapter' appears twice",
    ),
    # out-of-range significant digits (the notebook would fail on a format error)
    (
        "- chapter: t2\n  parameters: {n: 3, scale: 1.0, evidence_digits: 0, label: a}\n",
        r"\(chapter t2\): parameters\.evidence_digits: 0 is out of range; allowed 1 to 17",
    ),
    (
        "- chapter: t2\n  parameters: {n: 3, scale: 1.0, evidence_digits: 4, label: a}\n"
        "  quick: {evidence_digits: 40}\n",
        r"\(chapter t2\): quick\.evidence_digits: 40 is out of range; allowed 1 to 17",
    ),
    # a value of another kind than the notebook's default
    (
        "- chapter: t2\n  parameters: {n: 3, scale: 1.0, evidence_digits: 2.5, label: a}\n",
        r"parameters\.evidence_digits: 2\.5 is a number, but the notebook's default \(4\) "
        r"is an integer",
    ),
    (
        "- chapter: t1\n  parameters: {n: three}\n",
        r"\(chapter t1\): parameters\.n: 'three' is a string.*allowed: an integer",
    ),
    (
        "- chapter: t1\n  parameters: {n: true}\n",
        r"parameters\.n: True is true/false",
    ),
    (
        "- chapter: t2\n  parameters: {n: 3, scale: 1.0, evidence_digits: 4, label: 7}\n",
        r"parameters\.label: 7 is an integer, but .* is a string",
    ),
    # limits declared in the entry
    (
        "- chapter: t1\n  parameters: {n: 0}\n  limits: {n: [1, null]}\n",
        r"\(chapter t1\): parameters\.n: 0 is out of range; allowed >= 1 \(set in 'limits'\)",
    ),
    (
        "- chapter: t1\n  parameters: {n: 5}\n  quick: {n: 50}\n  limits: {n: [1, 10]}\n",
        r"quick\.n: 50 is out of range; allowed 1 to 10",
    ),
    (
        "- chapter: t1\n  parameters: {n: 5}\n  limits: {m: [1, 10]}\n",
        r"limits\.m: not a parameter of the chapter",
    ),
    (
        "- chapter: t1\n  parameters: {n: 5}\n  limits: {n: [10, 1]}\n",
        r"limits\.n: low 10 is above high 1",
    ),
    (
        "- chapter: t1\n  parameters: {n: 5}\n  limits: {n: 3}\n",
        r"limits\.n: expected \[low, high\]",
    ),
    # timeouts
    ("- chapter: t1\n  parameters: {n: 3}\n  timeout: 0\n", r"'timeout' is 0; allowed: .* > 0"),
    ("- chapter: t1\n  parameters: {n: 3}\n  timeout: true\n", r"'timeout' is True"),
]


@pytest.mark.parametrize(("entries", "message"), _MANIFEST_VALUE_ERRORS)
def test_manifest_values_are_checked(bare_project, entries, message):
    (bare_project / "notebooks" / "t2.md").write_text(
        tiny_chapter("t2", params='n = 3\nscale = 1.0\nevidence_digits = 4\nlabel = "a"')
    )
    body = textwrap.indent(entries, " " * 6)
    (bare_project / "book" / "manifest.yml").write_text(
        f"root: index\nparts:\n  - caption: Chapters\n    entries:\n{body}"
    )
    with pytest.raises(mf.ManifestError, match=message) as info:
        mf.load(Project(bare_project))
    assert str(info.value).startswith("book/manifest.yml: "), info.value


def test_the_manifest_schema_is_a_valid_json_schema():
    import jsonschema
    from nflag_book import schema

    jsonschema.Draft202012Validator.check_schema(schema.SCHEMA)
    real = yaml.safe_load((ROOT / "book" / "manifest.yml").read_text())
    assert schema.first_problem(real) is None


def test_manifest_values_in_range_are_accepted(bare_project):
    (bare_project / "notebooks" / "t2.md").write_text(
        tiny_chapter("t2", params='n = 3\nscale = 1.0\nevidence_digits = 4\nlabel = "a"')
    )
    entries = [
        {"chapter": "t1", "parameters": {"n": 10}, "quick": {"n": 1}, "limits": {"n": [1, 10]}},
        # an integer where the notebook has a float is fine
        {"chapter": "t2", "parameters": {"n": 3, "scale": 2, "evidence_digits": 17, "label": "b"}},
    ]
    write_manifest(bare_project, entries)
    book = mf.load(Project(bare_project))
    assert book.chapters[0].params("quick") == {"n": 1}


def test_a_markdown_page_is_one_manifest_line(bare_project):
    (bare_project / "book" / "errata.md").write_text("# Errata\n\nNone known.\n")
    write_manifest(bare_project, [{"chapter": "t1", "parameters": {"n": 2}}, {"page": "errata"}])
    book = mf.load(Project(bare_project))
    assert [e.docname for e in book.parts[0].entries] == ["chapters/t1", "errata"]


def test_a_chapter_can_be_the_landing_page(bare_project):
    write_manifest(bare_project, [{"chapter": "t1", "parameters": {"n": 2}}])
    path = bare_project / "book" / "manifest.yml"
    data = yaml.safe_load(path.read_text())
    data["root"] = "t1"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    book = mf.load(Project(bare_project))
    toc = yaml.safe_load(book.toc_yaml())
    # The chapter heads the book (it executes like any chapter) and is not listed again;
    # its part, now empty, is dropped.
    assert toc["root"] == "chapters/t1" and [c.id for c in book.chapters] == ["t1"]
    assert [p["caption"] for p in toc["parts"]] == ["About this build"]
    data["root"] = "nonesuch"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    with pytest.raises(mf.ManifestError, match="root 'nonesuch' must name"):
        mf.load(Project(bare_project))


# ---- building, caching --------------------------------------------------------------


@pytest.mark.slow
def test_build_executes_then_reuses(tiny_project):
    root, first = tiny_project
    assert "[t1] executed" in first.stdout and "no previous run" in first.stdout
    assert (quick_html(root) / "chapters" / "t1.html").is_file()
    start = time.perf_counter()
    second = run_cli(root)  # what a user waits for, Python's start included
    elapsed = time.perf_counter() - start
    assert second.returncode == 0, second.stdout + second.stderr
    assert "[t1] reused" in second.stdout
    assert "site up to date" in second.stdout
    assert elapsed < 10, f"a no-op build took {elapsed:.1f} s"


@pytest.mark.slow
def test_a_damaged_site_is_detected_and_rebuilt(tiny_project, tmp_path):
    src_root, _ = tiny_project
    root = tmp_path / "p"
    shutil.copytree(src_root, root)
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
    assert "(full build)" in out, out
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
def test_a_run_record_of_the_old_format_is_stale_once(tiny_project, tmp_path):
    import json

    src_root, _ = tiny_project
    root = tmp_path / "p"
    shutil.copytree(src_root, root)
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
def test_failing_chapter_reports_cell_and_leaves_site_untouched(tiny_project, tmp_path):
    src_root, _ = tiny_project
    root = tmp_path / "p"
    shutil.copytree(src_root, root)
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
def test_sphinx_warning_fails_the_build_and_keeps_the_site(tiny_project, tmp_path):
    src_root, _ = tiny_project
    root = tmp_path / "p"
    shutil.copytree(src_root, root)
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
    makes it before the package tests (here it is only checked, every chapter
    reused), and this test makes it when it is missing or stale.  The other is a
    clean build of a copy of the project, recording the same git commit (figures
    carry it in their metadata), of a few real chapters that between them glue
    numbers and markdown, save figures, and include the landing chapter: what could
    make a build differ from the next (an unordered set, a time stamp, a path) is in
    the pipeline, which they all share, and a clean build of every chapter would
    double ``make test``'s longest step.
    """
    from nflag_book import runner

    from nflag.plot import figures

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
    monkeypatch.setattr(runner, "git_info", lambda *a, **k: figures.GitInfo(commit, None))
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


# ---- the chapters' prose --------------------------------------------------------------

_NUMBER_IN_PROSE = re.compile(r"(?<![\w.{-])(\d+\.\d+|\d+(\.\d+)?[eE][-+]?\d+|\d{3,})(?![\w}])")


_REFERENCE = re.compile(
    r"\b(eqs?|Eqs?|equations?|Equations?|Theorems?|Lemma|Corollary|Proposition|Sections?|Sec"
    r"|Figs?|Figures?|Tables?|Appendix|Ref)\.?\s*\(?\d[\w.]*?\)?(?=[\s,;:)]|\.\s|\.?$)",
    re.M,
)


def _prose(text: str) -> str:
    """Markdown cells only, without math, roles, directives' options, code and links."""
    import jupytext

    nb = jupytext.reads(text, fmt="md:myst")
    prose = "\n".join(c.source for c in nb.cells if c.cell_type == "markdown")
    prose = re.sub(r"```.*?```", " ", prose, flags=re.S)  # directives, code blocks
    prose = re.sub(r"\$\$.*?\$\$", " ", prose, flags=re.S)  # display math
    prose = re.sub(r"\$[^$]*\$", " ", prose)  # inline math
    prose = re.sub(r"\{[\w:-]+\}`[^`]*`", " ", prose)  # roles, glue included
    prose = re.sub(r"`[^`]*`", " ", prose)  # inline code
    prose = re.sub(r"\]\([^)]*\)", "]", prose)  # link targets
    prose = re.sub(r"\b(19|20)\d\d\b", " ", prose)  # years of cited papers
    # References into the paper: "eq. (81e1)", "Theorem 5.1", "Section 3A", "(90a1)".
    prose = re.sub(_REFERENCE, " ", prose)
    prose = re.sub(r"\(\d+[A-Za-z][\w-]*\)", " ", prose)
    return prose


@pytest.mark.parametrize(
    "notebook", sorted((ROOT / "notebooks").glob("*.md")), ids=lambda p: p.stem
)
def test_chapter_prose_has_no_hand_typed_numbers(notebook):
    """Decimals, powers of ten and long numbers in the prose must be glued, not typed."""
    hits = [m.group(0) for m in _NUMBER_IN_PROSE.finditer(_prose(notebook.read_text()))]
    assert not hits, f"{notebook.name}: numbers typed in the prose: {hits}; glue them"


def test_prose_check_catches_typed_numbers():
    sample = NOTEBOOK_HEADER + (
        "\n# T\n\nThe ratio is 0.013 and $k=2.5$ and {glue:text}`x:.3g`, "
        "1e-3 (Berg 2004) and 4500 cells, eq. (81e1), eq. 82b, Theorem 5.1, eq. (133) and 2e5.\n"
    )
    hits = [m.group(0) for m in _NUMBER_IN_PROSE.finditer(_prose(sample))]
    assert hits == ["0.013", "1e-3", "4500", "2e5"]


# ---- citations ------------------------------------------------------------------------


def test_figure_titles_stop_at_the_first_real_sentence_end():
    from nflag_book.pages import first_sentence

    assert first_sentence("Drag of an *E. coli*-like helix, eq. (82b). Left: rods.") == (
        "Drag of an *E. coli*-like helix, eq. (82b)."
    )
    assert first_sentence("Rates against $L$. $k_C$ is exact.") == "Rates against $L$."
    assert first_sentence("No full stop at all") == "No full stop at all"


def test_bibtex_escapes_text_but_keeps_math():
    from nflag_book.pages import bib_escape

    assert bib_escape("50% of *E. coli* & $k_{C}$ in_x") == (
        r"50\% of \textit{E. coli} \& $k_{C}$ in\_x"
    )


def test_citations_come_from_citation_cff():
    from nflag_book import pages

    cite = pages.Citation.load(ROOT / "CITATION.cff")
    book = pages.bibtex_for_book(cite, "9.9.9", "a" * 40 + "-dirty", "2026")
    assert re.search(r"version\s*=\s*\{9\.9\.9\}", book), book
    assert "aaaaaaaaaaaa-dirty" in book
    paper = pages.bibtex_for_paper(cite)
    assert paper and "Ishimoto, Kenta and Lauga, Eric" in paper and "1904.01374" in paper
    fig = {
        "label": "x-y",
        "caption": "A test. More.",
        "chapter": "01_rft",
        "params_sha256": "0" * 64,
    }
    entry = pages.bibtex_for_figure(fig, cite, "9.9.9", "b" * 40, "2026")
    assert entry.startswith("@misc{nflag-fig-x-y,")
    # A short plain title (no TeX), the label kept in the citation key and the note.
    assert re.search(r"title\s*=\s*\{\{A test\}\}", entry) and "9.9.9" in entry
    assert "x-y" in entry


# ---- interruption, temporary directories ---------------------------------------------

_SLOW_BODY = textwrap.dedent("""
    ```{code-cell} ipython3
    import pathlib, time
    pathlib.Path("../started-@ID@").touch()  # the kernel runs in notebooks/
    time.sleep(delay)
    ```
    """)


def _slow_project(root: Path, delay: float = 60.0) -> Path:
    """t1 quick, then t2-t4 that each sleep ``delay`` s; t4 waits in the queue (2 workers)."""
    copy_project(root)
    for stale in (root / "notebooks").glob("*.md"):
        stale.unlink()
    entries = []
    for cid in ("t1", "t2", "t3", "t4"):
        text = tiny_chapter(
            cid, body=_SLOW_BODY.replace("@ID@", cid), params="n = 3\ndelay = 0.0"
        ).replace("params=dict(n=n)", "params=dict(n=n, delay=delay)")
        (root / "notebooks" / f"{cid}.md").write_text(text)
        entries.append(
            {"chapter": cid, "parameters": {"n": 3, "delay": 0.0 if cid == "t1" else delay}}
        )
    write_manifest(root, entries)
    return root


def _start_book(root: Path, *extra: str) -> subprocess.Popen:
    env = {**os.environ, "PYTHONPATH": str(root / "book" / "_tools")}
    return subprocess.Popen(
        [sys.executable, "-m", "nflag_book", "build", "--profile", "quick", "--jobs", "2", *extra],
        cwd=root,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,  # its own process group, as a terminal's foreground job
    )


def _wait_for(condition, timeout: float, what: str, proc: subprocess.Popen) -> None:
    deadline = time.monotonic() + timeout
    while not condition():
        if proc.poll() is not None:
            pytest.fail(
                f"the build exited ({proc.returncode}) before {what}:\n{proc.stdout.read()}"
            )
        if time.monotonic() > deadline:
            proc.kill()
            pytest.fail(f"timed out waiting for {what}")
        time.sleep(0.1)


def _process_group(pgid: int) -> list[int]:
    """Live processes of process group ``pgid``."""
    out = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()
        except (OSError, IndexError):
            continue
        if int(fields[2]) == pgid and fields[0] != "Z":
            out.append(int(stat.parent.name))
    return out


@pytest.mark.slow
@pytest.mark.parametrize(
    ("signame", "to_group", "status"),
    [("SIGINT", True, 130), ("SIGTERM", False, 143)],
    ids=["ctrl-c-to-the-group", "sigterm-to-the-runner"],
)
def test_interrupt_stops_everything_and_keeps_the_cache_consistent(
    tmp_path, signame, to_group, status
):
    import signal

    from nflag_book import cleanup, runner

    root = _slow_project(tmp_path / "p")
    proc = _start_book(root, "--no-site")
    try:
        _wait_for(
            lambda: (root / "started-t2").exists() and (root / "started-t3").exists(),
            120,
            "t2 and t3 to be running",
            proc,
        )
        kernels = cleanup.owned_processes(proc.pid)
        assert len(kernels) >= 2, "the test cannot see the build's kernels"
        assert cleanup.owned_dirs(proc.pid), "no kernel directory while kernels run"
        sig = getattr(signal, signame)
        start = time.monotonic()
        os.killpg(proc.pid, sig) if to_group else os.kill(proc.pid, sig)
        out, _ = proc.communicate(timeout=30)
        elapsed = time.monotonic() - start
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
    assert proc.returncode == status, out
    assert elapsed < 5, f"the build took {elapsed:.1f} s to stop"
    assert f"INTERRUPTED by {signame}" in out, out
    assert "Traceback" not in out, out
    assert "[t1] executed" in out, out
    time.sleep(1.5)  # anything left running would have started t4 by now
    assert not cleanup.owned_processes(proc.pid), "kernels survived the build"
    assert not _process_group(proc.pid), "workers survived the build"
    assert not cleanup.owned_dirs(proc.pid), "kernel directories left behind"
    assert not (root / "started-t4").exists(), "a queued chapter ran after the interrupt"
    tree = Project(root).tree("quick")
    record = runner.read_json(tree.record("t1"))
    assert record is not None and runner.outputs_intact(tree, record) is None
    for cid in ("t2", "t3", "t4"):
        assert not tree.record(cid).exists(), f"interrupted {cid} recorded as done"
    assert not list(tree.chapters.glob("*.tmp")), "a half-written record"
    assert not (tree.work / "t2").exists()


@pytest.fixture
def private_tmpdir(monkeypatch):
    """``$TMPDIR`` of this test's own, for it and the builds it starts.

    Any build started meanwhile elsewhere (`make test` runs the browser checks beside
    these tests, and their fixture confirms the quick site with a build) rightly sweeps
    a killed runner's kernel directories from the shared one.  Short, for the sockets'
    107-byte path limit.
    """
    path = Path(tempfile.mkdtemp(prefix="nft-"))
    monkeypatch.setenv("TMPDIR", str(path))
    monkeypatch.setattr(tempfile, "tempdir", str(path))  # gettempdir() caches its answer
    yield path
    shutil.rmtree(path, ignore_errors=True)


@pytest.mark.slow
def test_sigkill_leaves_no_processes_and_the_next_build_sweeps_its_directories(
    tmp_path, private_tmpdir
):
    import signal

    from nflag_book import cleanup

    root = _slow_project(tmp_path / "p")
    proc = _start_book(root, "--no-site")
    try:
        _wait_for(lambda: (root / "started-t2").exists(), 120, "t2 to be running", proc)
        assert cleanup.owned_processes(proc.pid)
        os.kill(proc.pid, signal.SIGKILL)  # no cleanup possible in the runner
        proc.communicate(timeout=30)
        # Workers die with the runner; kernels notice within a second that they did.
        deadline = time.monotonic() + 10
        while (cleanup.owned_processes(proc.pid) or _process_group(proc.pid)) and (
            time.monotonic() < deadline
        ):
            time.sleep(0.2)
    finally:
        if _process_group(proc.pid):
            os.killpg(proc.pid, signal.SIGKILL)
    assert not cleanup.owned_processes(proc.pid), "kernels outlived a killed build"
    assert not _process_group(proc.pid), "workers outlived a killed build"
    stale = cleanup.owned_dirs(proc.pid)
    assert stale, "expected the killed build's kernel directories to be left"

    live = Path(tempfile.gettempdir()) / f"{cleanup.KERNEL_DIR_PREFIX}{os.getpid()}-test"
    live.mkdir()
    try:
        write_manifest(root, [{"chapter": "t1", "parameters": {"n": 3, "delay": 0.0}}])
        # Another process: the directory of this one stands for a live build's.
        result = run_cli(root, "quick", "--no-site")
        assert result.returncode == 0, result.stdout + result.stderr
        assert re.search(r"removed \d+ kernel director", result.stdout), result.stdout
        assert not any(p.exists() for p in stale), "stale kernel directories not swept"
        assert live.is_dir(), "the directory of a live build was removed"
    finally:
        shutil.rmtree(live, ignore_errors=True)


# ---- file-system errors ---------------------------------------------------------------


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


# ---- the environment (Makefile) -------------------------------------------------------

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


def test_another_blas_kernel_setting_runs_the_chapter_again(tiny_project, tmp_path):
    """Chapter outputs agree across OpenBLAS kernels only to round-off, so a run recorded
    under another OPENBLAS_CORETYPE is not reused.  (The variable is never set here: the
    record is edited to say it ran under another setting.)"""
    import json

    src_root, _ = tiny_project
    root = tmp_path / "p"
    shutil.copytree(src_root, root)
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
    outcome = execute.run(execute.Job("probe", notebook, {}, work, tmp_path, env))
    assert outcome.ok, outcome.failure
