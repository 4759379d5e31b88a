"""The manifest (book/manifest.yml): its schema, its errors, the toc it makes."""

from __future__ import annotations

import textwrap

import pytest
import yaml
from nflag_book import manifest as mf
from nflag_book.project import Project

from tests.book.support import (
    ROOT,
    tiny_chapter,
    write_manifest,
)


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


