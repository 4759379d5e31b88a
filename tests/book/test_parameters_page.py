"""The parameters page describes the cells the chapters actually run with.

Its `model_helix` and `chapter_cells` parameters restate what other chapters' entries
in book/manifest.yml hold; these tests make the two agree, so the page cannot go stale.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from nflag_book import manifest as mf
from nflag_book.project import Project

from nflag.physical import presets

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def chapters():
    return {c.id: c for c in mf.load(Project(ROOT)).chapters}


def test_every_chapter_is_assigned_a_cell(chapters):
    cells = chapters["08_parameters"].parameters["chapter_cells"]
    paper_chapters = {c for c in chapters if 0 < int(c[:2]) < 90} - {"08_parameters"}
    assert set(cells) == paper_chapters
    assert set(cells.values()) <= {*presets.names(), "model-helix"}


def test_assigned_presets_are_the_ones_the_chapters_run(chapters):
    cells = chapters["08_parameters"].parameters["chapter_cells"]
    for chapter, cell in cells.items():
        preset = chapters[chapter].parameters.get("preset")
        if preset is not None:
            assert preset == cell, chapter
        elif cell == "model-helix":
            helix = chapters["08_parameters"].parameters["model_helix"]
            run = chapters[chapter].parameters
            shared = {k: run[k] for k in helix if k in run}
            # Chapter 1 varies the helix (its own length and radius sweeps) but starts
            # from the same shape.
            assert shared, chapter
            assert all(shared[k] == helix[k] for k in shared), (chapter, shared)


def test_every_model_helix_parameter_is_the_pages(chapters):
    """A chapter that states the model helix as one dict (the landing page's findings)
    states the parameters page's."""
    helix = chapters["08_parameters"].parameters["model_helix"]
    stating = {c: ch.parameters["model_helix"] for c, ch in chapters.items()
               if c != "08_parameters" and "model_helix" in ch.parameters}
    assert "00_findings" in stating
    assert all(h == helix for h in stating.values()), stating
