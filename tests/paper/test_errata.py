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
    assert ev["axis error of the printed composition (max over flagella)"] > 1.0
    assert ev["axis error of R(Theta+theta; e_z) B R(phi; e_y)"] < 1e-14
    assert ev["phi-derivative vs printed expansion, corrected composition"] < 1e-9


def test_coupling_erratum_is_established():
    ev = ENTRIES["eq75-drops-KT-couplings"].evidence()
    assert ev["largest |first principles - eq:75| entry (E. coli helix, N = 4)"] == pytest.approx(
        abs(ev["(N/2) K_T"]), rel=1e-9)
    assert ev["relative shift of omega0T (E. coli helix)"] != 0


def test_trace_identity_erratum_is_established():
    ev = ENTRIES["kD-not-independent"].evidence()
    assert ev["k_D (E. coli helix, RFT)"] == pytest.approx(ev["-K_T / 2"], rel=1e-12)
