"""The errata registry: unique keys, executable evidence that establishes each finding."""

from __future__ import annotations

import pytest

from nflag.paper.errata import registry

ENTRIES = {e.key: e for e in registry()}


def test_registry_is_well_formed():
    assert ENTRIES, "no errata registered"
    for e in ENTRIES.values():
        assert e.where and e.summary and e.printed and e.corrected and e.consequence


@pytest.mark.parametrize("key", sorted(ENTRIES))
def test_evidence_runs_and_returns_values(key):
    values = ENTRIES[key].evidence()
    assert values and all(isinstance(k, str) for k in values)


def test_frames_erratum_is_established():
    ev = ENTRIES["frames-eq90a0"].evidence()
    assert ev["printed-axis-error"] > 1.0
    assert ev["corrected-axis-error"] < 1e-14
    assert ev["corrected-expansion-error"] < 1e-9


def test_coupling_erratum_is_established():
    ev = ENTRIES["eq75-drops-KT-couplings"].evidence()
    assert ev["largest-entry-difference"] == pytest.approx(abs(ev["half-n-kt"]), rel=1e-9)
    assert ev["shift-omega0t"] != 0


def test_trace_identity_erratum_is_established():
    ev = ENTRIES["kD-not-independent"].evidence()
    assert ev["kd"] == pytest.approx(ev["minus-half-kt"], rel=1e-12)


def test_evidence_ids_are_short_and_labels_name_printed_numbers():
    from nflag.paper.numbering import cite

    for e in ENTRIES.values():
        ev = e.evidence()
        for r in ev.records():
            assert len(r.id) <= 40 and r.id == r.id.lower(), (e.key, r.id)
            assert ev[r.id] is r.value
            shown = cite(r.label)
            # every equation label becomes the number the paper prints
            assert "eq:" not in shown.lower(), (e.key, r.id, shown)
            assert shown.count("$") % 2 == 0, (e.key, r.id, shown)
            # rates in 1/s (the presets' time unit), frequencies in Hz, else pure numbers
            assert r.unit in ("", "1/s", "Hz"), (e.key, r.id, r.unit)


def test_evidence_refuses_bad_and_repeated_ids():
    from nflag.paper.errata import Evidence

    ev = Evidence().add("a-value", 1.0, "a value")
    with pytest.raises(ValueError, match="duplicate"):
        ev.add("a-value", 2.0, "again")
    with pytest.raises(ValueError, match="lower-case"):
        ev.add("A value", 2.0, "a sentence as an id")
    with pytest.raises(KeyError, match="a-value"):
        ev["missing"]


def test_reader_text_shows_printed_numbers_and_links_findings():
    from nflag.paper.errata import reader_text

    for e in ENTRIES.values():
        for text in (e.where, e.summary, e.consequence):
            shown = reader_text(text, links=False)
            assert "eq:" not in shown.lower() and "erratum:" not in shown, (e.key, shown)
            # erratum keys are anchors only, never visible text
            assert not any(k in shown for k in ENTRIES), (e.key, shown)
    linked = reader_text("see erratum:eqT14-assumptions")
    assert "<erratum-eqT14-assumptions>" in linked and "(110)" in linked
    with pytest.raises(ValueError, match="unknown erratum"):
        reader_text("erratum:no-such-finding")


def test_errata_quoting_the_ecoli_helix_use_one_preset():
    # one named cell (ecoli-rft) for every k_D/k_T of the E. coli helix the errata quote
    from nflag.physical import presets

    f = presets.get("ecoli-rft").nondimensional().flagellum
    quoted = [ENTRIES["kD-not-independent"].evidence()["kd-over-kt"],
              ENTRIES["sec5-delta-estimate"].evidence()["kd-over-kt"],
              ENTRIES["appB-no-chirality"].evidence()["ecoli-kd-over-kt"]]
    assert quoted == pytest.approx([f.k_D / f.k_T] * 3, rel=1e-12)


def test_dropped_couplings_are_of_order_delta_within_rft():
    # eq:75 drops couplings of relative size |K_T / k_F|; in RFT that is 2|delta|
    coup = ENTRIES["eq75-drops-KT-couplings"].evidence()
    delta = ENTRIES["sec5-delta-estimate"].evidence()["rft-delta"]
    assert coup["kt-over-kf"] == pytest.approx(-2 * delta, rel=1e-9)


# ---- the Errata page (nflag.paper.errata.page) ---------------------------------------


def test_the_page_orders_findings_by_the_first_ledger_entry_naming_them():
    from nflag.paper.errata import page
    from nflag.paper.ledger import snapshot

    records = snapshot.load()
    ordered = page.in_paper_order(registry(), records)
    assert sorted(e.key for e in ordered) == [e.key for e in registry()]  # a permutation
    position = {r.key: i for i, r in enumerate(records)}
    firsts = [min((position[r.key] for r in records if e.key in r.errata), default=len(records))
              for e in ordered]
    assert firsts == sorted(firsts)
    unnamed = [e.key for e, f in zip(ordered, firsts, strict=True) if f == len(records)]
    assert unnamed == sorted(unnamed)  # findings no entry names close the list, by key
    # The registry records every difference the ledger finds (the page says so).
    assert page.unrecorded(records, ordered) == []
    assert page.unrecorded_list([]).startswith("None: every difference")
    differs = [r for r in records if r.verdict == "differs"]
    assert page.unrecorded(records, []) == differs


def test_evidence_values_follow_the_number_rule():
    from nflag.paper.errata import Evidence, page

    assert page.evidence_value(True, 3) == "yes" and page.evidence_value(False, 3) == "no"
    assert page.evidence_value(1.5 - 0.25j, 2) == "1.5 − 0.25i"
    assert page.evidence_value(-0.001234, 2) == "−0.0012"
    assert page.evidence_value("hook", 2) == "hook"
    ev = Evidence().add("rate", 0.5, "a rate", "1/s").add("flag", True, "a flag", "1/s")
    table = page.evidence_table(ev, 3)
    assert table.splitlines()[2] == "| a rate | 0.500\u202fs⁻¹ |"  # the unit, in SI symbols
    assert table.splitlines()[3] == "| a flag | yes |"  # a boolean takes no unit


def test_a_finding_shows_every_part_of_its_record():
    from nflag.paper.errata import page
    from nflag.paper.ledger import snapshot

    records = snapshot.load()
    for e in registry():
        evidence = e.evidence()
        md = page.finding(e, evidence, records, 4)
        assert md.startswith(f"(erratum-{e.key})=\n```{{rubric}}")
        assert f"*{e.kind}.*" in md and "**What it changes.**" in md
        assert f"Evidence ({len(evidence)} values" in md
        assert md.count("| ") >= len(evidence) + 2  # header, rule, one row per value
        named = sum(e.key in r.errata for r in records)
        assert ("Equation ledger" in md) == (named > 0)
        assert ("Reference: " in md) == bool(e.reference)
    count, text = page.readings(records)
    assert count == sum(bool(r.reading) for r in records) == len(text.splitlines())


def _synthetic(printed: str, corrected: str, reference: str = ""):
    """A finding of known parts, for the page's layout (not a finding of the paper)."""
    from nflag.paper.errata import Erratum, Evidence

    evidence = Evidence().add("gap", 0.125, "the gap", "1/s").add("held", False, "held")
    erratum = Erratum(key="synthetic-key", where="eq:75", kind="typo",
                      summary="SUMMARY-TEXT", printed=printed, corrected=corrected,
                      consequence="CONSEQUENCE-TEXT", evidence=lambda: evidence,
                      reference=reference)
    return erratum, evidence


def test_a_finding_lays_out_its_parts_in_their_places():
    import dataclasses

    from nflag.paper.errata import page
    from nflag.paper.ledger import snapshot

    records = snapshot.load()
    erratum, evidence = _synthetic(r"a_{1} = 2", "the sign of phi", reference="A book.")
    # Three ledger entries name it: listed; five: folded into a dropdown.
    for named, folded in ((3, False), (5, True)):
        tagged = [dataclasses.replace(r, errata=(*r.errata, erratum.key))
                  if i < named else r for i, r in enumerate(records)]
        md = page.finding(erratum, evidence, tagged, 3)
        assert md.startswith("(erratum-synthetic-key)=\n```{rubric} (31)\n```")  # eq:75
        assert "*typo.*  SUMMARY-TEXT" in md
        printed_card = md.split(":::{grid-item-card} Printed\n")[1].split("\n:::")[0]
        corrected_card = md.split(":::{grid-item-card} Corrected\n")[1].split("\n:::")[0]
        assert printed_card == "$$\na_{1} = 2\n$$"  # LaTeX: display math
        assert corrected_card == "the sign of phi"  # prose: as text
        assert "**What it changes.** CONSEQUENCE-TEXT" in md
        table = md.split("Evidence (2 values, computed for this page)\n")[1].split("\n:::")[0]
        assert table.splitlines()[2:] == ["| the gap | 0.125\u202fs⁻¹ |", "| held | no |"]
        ledger = [line for line in md.splitlines() if line.startswith("* ")]
        assert len(ledger) == named
        assert all(line.rsplit(": ", 1)[1] in {f"{w} ({m})" for w in page.VERDICT_WORDS.values()
                                                for m in ("symbolic", "mpmath")}
                   for line in ledger)
        assert (":::{dropdown} Equation ledger (5 entries)" in md) == folded
        assert ("Equation ledger:\n" in md) == (not folded)
        assert md.rstrip().endswith("Reference: A book.")
    # A reading is shown with its equations named by their printed numbers.
    read = [dataclasses.replace(records[0], reading="eq:75 as typed")]
    assert page.readings(read) == (1, f"* {page.ref(read[0])}: (31) as typed")
