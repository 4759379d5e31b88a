"""The equation ledger: frozen verdicts, the derivation cross-checked, the stored records.

``ledger()`` re-derives every entry here (once per test session); the verdicts must
equal :data:`EXPECTED`, so a regression of the derivation or a mistyped printed form
changes a verdict and fails.  The symbolic derivation is checked against the
independent numerical first-principles linearisation of :mod:`nflag.model.linear` (and the
torque-driven one), and the stored records the book's pages read must equal a fresh
rendering.
"""

from __future__ import annotations

import re
import time
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
import yaml

from nflag.constants import BodyDrag, FlagellumConstants
from nflag.model.cell import Cell
from nflag.model.linear import jacobian, linear_system
from nflag.paper.errata import registry
from nflag.paper.ledger import LedgerError, all_entries, ledger, snapshot, verify
from nflag.paper.ledger import symbolic as S
from nflag.paper.ledger.check import Claim, Outcome, Sampler, compare, prove
from nflag.paper.ledger.entries import USED_IN
from nflag.paper.ledger.render import records
from nflag.polygon.symmetry import block_systems

ROOT = Path(__file__).resolve().parents[2]

#: (verdict, method) of every entry, reviewed against the paper; change only with a reason.
EXPECTED = {
    "eq-90a0-composition": ("differs", "symbolic"),
    "eq-90a0-expansion": ("verified", "symbolic"),
    "eq-90a": ("verified", "symbolic"),
    "eq-90b1": ("verified", "symbolic"),
    "eq-90c2": ("verified", "symbolic"),
    "eq-75-n-2": ("verified-approx", "symbolic"),
    "eq-75-n-3": ("verified-approx", "symbolic"),
    "eq-75-n-4": ("verified-approx", "symbolic"),
    "eq-75-vectors": ("verified", "symbolic"),
    "eq-75-c-tf1-as-printed": ("differs", "symbolic"),
    "eq-76a": ("verified", "symbolic"),
    "eq-76a2": ("verified", "symbolic"),
    "eq-76b": ("verified", "symbolic"),
    "eq-76c": ("verified", "symbolic"),
    "eq-76c2": ("verified", "symbolic"),
    "eq-76d": ("verified", "symbolic"),
    "eq-ch02-n-2": ("verified", "symbolic"),
    "eq-ch02-n-3": ("verified", "symbolic"),
    "eq-ch02-n-4": ("verified", "symbolic"),
    "eq-ch03a": ("verified", "symbolic"),
    "eq-ch03b": ("verified", "symbolic"),
    "eq-81d01": ("verified", "symbolic"),
    "eq-81d02": ("verified", "symbolic"),
    "eq-81d03": ("verified", "symbolic"),
    "eq-81d04": ("verified", "symbolic"),
    "eq-81d": ("verified", "symbolic"),
    "eq-81d2a": ("verified", "symbolic"),
    "eq-81d2b": ("verified", "symbolic"),
    "eq-81d2c": ("verified", "symbolic"),
    "eq-81d2c-delta-d": ("differs", "symbolic"),
    "eq-81d2c-delta-r": ("verified", "symbolic"),
    "eq-81d2c-positivity": ("verified", "symbolic"),
    "eq-81e1": ("verified", "symbolic"),
    "eq-81e2": ("verified", "symbolic"),
    "eq-82a": ("verified", "symbolic"),
    "eq-82b": ("verified", "symbolic"),
    "sec-3a-rod-constants": ("verified", "symbolic"),
    "sec-3a-ratio-limits": ("verified", "symbolic"),
    "eq-79a": ("verified", "symbolic"),
    "eq-96b": ("verified", "symbolic"),
    "eq-96d": ("verified", "symbolic"),
    "eq-130a": ("verified-approx", "symbolic"),
    "eq-130b": ("differs", "symbolic"),
    "eq-131a": ("verified-approx", "symbolic"),
    "eq-131a-a-t": ("verified-approx", "symbolic"),
    "eq-131a-a-r3": ("verified-approx", "symbolic"),
    "eq-131a-a-tr3": ("differs", "symbolic"),
    "eq-131a-delta-t": ("verified", "symbolic"),
    "eq-131a-delta-r3": ("verified", "symbolic"),
    "eq-131b": ("verified-approx", "symbolic"),
    "eq-132a": ("differs", "symbolic"),
    "eq-132b": ("differs", "symbolic"),
    "eq-133": ("verified", "symbolic"),
    "eq-133-a-t3": ("verified", "symbolic"),
    "eq-133-a-r": ("differs", "symbolic"),
    "eq-133-coupling": ("differs", "symbolic"),
    "eq-133-delta-t3": ("verified", "symbolic"),
    "eq-133-delta-r": ("verified", "symbolic"),
    "sec-4b-theta3": ("differs", "symbolic"),
    "sec-4b-a-t": ("verified-approx", "symbolic"),
    "sec-4b-a-r3": ("verified-approx", "symbolic"),
    "sec-4b-a-tr3": ("differs", "symbolic"),
    "sec-4b-delta-t": ("verified", "symbolic"),
    "sec-4b-delta-r3": ("verified", "symbolic"),
    "sec-4b-a-t3": ("verified", "symbolic"),
    "sec-4b-a-r": ("differs", "symbolic"),
    "sec-4b-coupling": ("differs", "symbolic"),
    "sec-4b-delta-t3": ("verified", "symbolic"),
    "sec-4b-delta-r": ("verified", "symbolic"),
    "eq-140": ("verified", "symbolic"),
    "eq-151a": ("verified-approx", "symbolic"),
    "eq-151b": ("verified-approx", "symbolic"),
    "eq-151c": ("verified-approx", "symbolic"),
    "eq-151d": ("verified-approx", "symbolic"),
    "eq-151d-determinants": ("verified", "symbolic"),
    "eq-151d-positivity": ("verified", "symbolic"),
    "eq-152a": ("differs", "symbolic"),
    "eq-152b": ("differs", "symbolic"),
    "eq-152c": ("verified", "symbolic"),
    "eq-152d": ("verified", "symbolic"),
    "eq-152d-determinants": ("differs", "symbolic"),
    "eq-153a-omega0t": ("verified-approx", "symbolic"),
    "eq-153a-omega0t3": ("verified", "symbolic"),
    "eq-153b-omega0r": ("verified", "symbolic"),
    "eq-153b-omega0r3": ("verified-approx", "symbolic"),
    "eq-153c": ("verified-approx", "symbolic"),
    "sec-4d-n-2-scaling": ("verified", "symbolic"),
    "t2-n-4": ("verified", "symbolic"),
    "t2-n-6": ("verified", "symbolic"),
    "t3-n-4": ("verified", "symbolic"),
    "t3-n-6": ("verified", "symbolic"),
    "sec-5-x-block": ("differs", "symbolic"),
    "5-9": ("verified-approx", "symbolic"),
    "eq-71a": ("verified", "symbolic"),
    "eq-72a": ("verified", "symbolic"),
    "eq-72b": ("verified", "symbolic"),
    "eq-73a": ("verified", "symbolic"),
    "eq-73b": ("verified", "symbolic"),
    "eq-73c": ("differs", "symbolic"),
    "eq-73d": ("verified", "symbolic"),
    "app-a-sums": ("verified", "symbolic"),
    "eq-t07": ("differs", "symbolic"),
    "eq-t07-rotation-term": ("verified", "symbolic"),
    "eq-t09": ("verified", "symbolic"),
    "app-b-motor-ii": ("verified", "symbolic"),
    "app-b-motor-i": ("verified", "symbolic"),
    "app-b-model-i": ("verified", "symbolic"),
    "eq-t10a1": ("differs", "symbolic"),
    "eq-t10a2": ("differs", "symbolic"),
    "eq-t10b1": ("differs", "symbolic"),
    "eq-t10b2": ("differs", "symbolic"),
    "eq-t11b": ("verified-approx", "symbolic"),
    "eq-t12a": ("verified-approx", "symbolic"),
    "eq-t12b": ("verified-approx", "symbolic"),
    "eq-t13a": ("differs", "symbolic"),
    "eq-t13b": ("differs", "symbolic"),
    "app-b-pullers": ("differs", "mpmath"),
    "eq-t14": ("verified-approx", "symbolic"),
}

#: The equations the issue asks the ledger to cover (eq. (75) on).
REQUIRED_LABELS = {
    "eq:75", "Eq:ch02", "eq:76a", "eq:76a2", "eq:76b", "eq:76c", "eq:76c2", "eq:76d",
    "eq:81d01", "eq:81d02", "eq:81d03", "eq:81d04", "eq:81d2a", "eq:81d2b", "eq:81d2c",
    "eq:130a", "eq:130b", "eq:131a", "eq:131b", "eq:132a", "eq:132b", "eq:133",
    "eq:151a", "eq:151b", "eq:151c", "eq:151d", "eq:152a", "eq:152b", "eq:152c", "eq:152d",
    "eq:81e1", "eq:81e2", "eq:153a", "eq:153b", "Eq:ch03a", "Eq:ch03b", "Sec. 5", "5.9",
    "eq:71a", "eq:72a", "eq:72b", "eq:73a", "eq:73b", "eq:73c", "eq:73d",
    "eq:T07", "eq:T09", "eq:T10a1", "eq:T10a2", "eq:T10b1", "eq:T10b2", "eq:T11b",
    "eq:T12a", "eq:T12b", "eq:T13a", "eq:T13b", "eq:T14",
}


@pytest.fixture(scope="module")
def decided():
    start = time.perf_counter()
    results = ledger()
    seconds = time.perf_counter() - start
    print(f"ledger: {len(results)} entries re-derived in {seconds:.1f} s")
    return {r.key: r for r in results}, seconds


def test_every_verdict_is_the_frozen_one(decided):
    results, _ = decided
    got = {k: (r.verdict, r.method) for k, r in results.items()}
    changed = {k: (EXPECTED.get(k), got.get(k)) for k in set(got) | set(EXPECTED)
               if EXPECTED.get(k) != got.get(k)}
    assert not changed, f"verdicts changed (expected, got): {changed}"


def test_the_ledger_covers_every_listed_equation():
    labels = {e.label for e in all_entries()}
    assert REQUIRED_LABELS <= labels, REQUIRED_LABELS - labels


def test_every_difference_and_flawed_approximation_is_a_registered_erratum(decided):
    results, _ = decided
    keys = {e.key for e in registry()}
    for key, r in results.items():
        assert set(r.entry.errata) <= keys, (key, set(r.entry.errata) - keys)
        if r.verdict == "differs":
            assert r.entry.errata, f"{key} differs but names no erratum"
            assert r.corrected is not None


def test_the_stored_records_are_the_fresh_ledger(decided):
    """The pages read nflag/paper/ledger/snapshot.json; regenerate it with
    python -m nflag.paper.ledger."""
    results, _ = decided
    fresh = records(results.values())
    stored = snapshot.load()
    assert [r.key for r in stored] == [r.key for r in fresh], (
        "regenerate: python -m nflag.paper.ledger")
    stale = [a.key for a, b in zip(stored, fresh, strict=True) if not snapshot.matches(a, b)]
    assert not stale, f"stale records {stale}: regenerate with python -m nflag.paper.ledger"


def test_the_ledger_re_derives_quickly(decided):
    _, seconds = decided
    assert seconds < 120  # about ten seconds on an idle two-core machine


# ---------------------------------------------------------------------------------
# The symbolic derivation against the independent numerical linearisation

def random_flagellum(seed: int) -> FlagellumConstants:
    """Random admissible constants: the signs of eq:90a1, negative-definite resistance."""
    rng = np.random.default_rng(seed)
    kC, kF = -rng.uniform(0.5, 5.0), -rng.uniform(0.5, 50.0)
    kT = -rng.uniform(0.1, 0.9) * np.sqrt(kC * kF)
    kD = rng.uniform(-0.9, 0.9) * np.sqrt(kC * kF - kT**2)
    KC, KF = -rng.uniform(0.5, 5.0), -rng.uniform(0.05, 5.0)
    KT = -rng.uniform(0.1, 0.9) * np.sqrt(KC * KF)
    return FlagellumConstants(k_C=kC, K_C=KC, k_T=kT, K_T=KT, k_D=kD, k_F=kF, K_F=KF)


SEEDS = (1, 2)


def _values(f: FlagellumConstants, kappa: float, omega0: float, M0: float = 0.0) -> dict:
    body = BodyDrag()
    return {S.k_C: f.k_C, S.K_C: f.K_C, S.k_T: f.k_T, S.K_T: f.K_T, S.k_D: f.k_D,
            S.k_F: f.k_F, S.K_F: f.K_F, S.C_D: body.C_D, S.C_R: body.C_R, S.kappa: kappa,
            S.omega0: omega0, S.M0: M0}


def _numeric(system: S.SymbolicSystem, values: dict) -> tuple[np.ndarray, np.ndarray]:
    A = np.array(system.A.xreplace(values).evalf(), dtype=float)
    B = np.array([[float(sp.expand(r).coeff(a).xreplace(values)) for a in system.angles]
                  for r in system.rhs])
    return A, B


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("n", [2, 3, 4, 6])
def test_symbolic_system_is_the_numerical_first_principles_system(n, seed):
    F = random_flagellum(seed)
    ls = linear_system(Cell.polygon(n, F, 1.7, omega0=2.3))
    A, B = _numeric(S.polygon_system(n), _values(F, 1.7, 2.3))
    assert np.abs(A - ls.A).max() <= 1e-12 * np.abs(ls.A).max()
    assert np.abs(B - ls.B).max() <= 1e-12 * np.abs(ls.B).max()


@pytest.mark.parametrize("seed", SEEDS)
@pytest.mark.parametrize("model", ["axis", "normal"])
@pytest.mark.parametrize("n", [2, 3])
def test_symbolic_torque_drive_is_the_numerical_one(model, n, seed):
    """Appendix B: the first-principles torque-driven Jacobian is the numerical reference."""
    F = random_flagellum(seed)
    M0 = 1.9
    values = _values(F, 1.7, -M0 / F.K_F, M0)  # eq:T09
    A, B = _numeric(S.polygon_system(n, model), values)
    J = np.linalg.solve(A, B)[6:6 + 2 * n]
    ref = jacobian(Cell.polygon(n, F, 1.7, M0=M0, torque_model=model))
    assert np.abs(J - ref).max() <= 1e-12 * np.abs(ref).max()


@pytest.mark.parametrize("n", [3, 5, 8])
@pytest.mark.parametrize("axis", ["x", "y", "z"])
def test_general_N_blocks_are_the_numerical_blocks(n, axis):
    """The symbolic-N block (polygon sums) at N = n is nflag.polygon.symmetry's block."""
    F = random_flagellum(n)
    block, k_max = S.general_block(axis)
    assert k_max < 3  # so the block holds for every N >= 3
    values = {**_values(F, 1.7, 2.3), S.N: n}
    A_ref, G_ref = block_systems(n, F, 1.7, 2.3)[axis]
    A = np.array(block.matrix.xreplace(values).evalf(), dtype=float)
    G = np.array([[float(sp.expand(r).coeff(a).xreplace(values)) for a in block.angles]
                  for r in block.rhs])
    assert np.abs(A - A_ref).max() <= 1e-12 * np.abs(A_ref).max()
    assert np.abs(G - G_ref).max() <= 1e-12 * np.abs(G_ref).max()
    assert all(sp.sympify(x).xreplace(values) == 0 for x in block.leak)


def test_KT_enters_the_matrix_only_through_the_couplings():
    """The approximation 'no-couplings' (K_T -> 0 in the matrix) drops C_C1, C_C2 only."""
    for n in (3, 4):
        full, cut = S.polygon_system(n), S.polygon_system(n, couplings=False)
        diff = (full.A - cut.A).applyfunc(sp.expand)
        nonzero = {(i, j) for i in range(diff.rows) for j in range(diff.cols) if diff[i, j] != 0}
        assert nonzero == {(0, 3), (3, 0), (1, 4), (4, 1)}


# ---------------------------------------------------------------------------------
# The checking machinery


def test_a_mistyped_printed_form_changes_the_verdict():
    entry = next(e for e in all_entries() if e.key == "eq-81d2a")
    assert verify(entry).verdict == "verified"
    typo = replace(entry, printed=lambda: entry.printed().subs(S.k_T, S.k_F))
    with pytest.raises(LedgerError, match="differs"):
        verify(typo)


def test_mpmath_decides_what_sympy_leaves_open():
    x = S.k_T
    out = compare(sp.cos(x) ** 2 + sp.sin(x) ** 2, sp.S.One)
    assert out == Outcome(True, "mpmath", out.residual) and out.residual < 1e-40
    wrong = compare(sp.cos(x) ** 2, sp.S.One)
    assert not wrong.holds and wrong.method == "mpmath"
    assert compare(x**2 - 1, (x - 1) * (x + 1)) == Outcome(True, "symbolic")


def test_claims_prove_positivity_from_the_sign_conventions():
    assert prove(Claim("", positive=(S.C_D * S.k_F + S.k_C * S.k_F - S.k_T**2,))).holds
    assert not prove(Claim("", positive=(S.k_T,))).holds


def test_admissible_samples_are_negative_definite():
    sampler = Sampler(seed=1)
    for _ in range(20):
        p = sampler.point([])
        assert p[S.k_T] ** 2 + p[S.k_D] ** 2 < p[S.k_C] * p[S.k_F]
        assert p[S.K_T] ** 2 < p[S.K_C] * p[S.K_F]


# ---------------------------------------------------------------------------------
# Links to the chapters


def _manifest_chapters() -> set[str]:
    doc = yaml.safe_load((ROOT / "book" / "manifest.yml").read_text())
    return {e["chapter"] for part in doc["parts"] for e in part["entries"] if "chapter" in e}


def _mention(label: str) -> re.Pattern:
    # A chapter names a theorem by the paper's {paper} role (or in words, by its
    # printed number), an equation by its label inside the role or in code.
    if label in ("T2", "T3"):
        printed = {"T2": r"IV\.1", "T3": r"V\.1"}[label]
        return re.compile(rf"\{{paper\}}`{label}`|Theorem {printed}")
    tag = label.split(":", 1)[-1]
    return re.compile(re.escape(tag), re.IGNORECASE)


def test_used_in_names_chapters_that_use_the_equation():
    chapters = _manifest_chapters()
    for label, ids in USED_IN.items():
        for cid in ids:
            assert cid in chapters, f"{label}: {cid} is not a chapter of book/manifest.yml"
            text = (ROOT / "notebooks" / f"{cid}.md").read_text(encoding="utf-8")
            assert _mention(label).search(text), f"{cid} does not mention {label}"


# ---------------------------------------------------------------------------------
# The printed forms are the one source of their numeric and LaTeX forms


def test_numeric_forms_are_compiled_once():
    from nflag.paper.ledger import printed as P

    assert P.numeric("eq81d01") is P.numeric("eq81d01")
    assert P.numeric("eqT10a1", sign=-1, order=(1, 0)) is P.numeric("eqT10a1", sign=-1,
                                                                    order=(1, 0))
    with pytest.raises(TypeError, match="missing the value"):
        P.numeric("eq81d2a")(kappa=1.0)


def test_printed_matrix_is_the_sympy_eq75_evaluated():
    """printed_matrix is the SymPy eq:75 / Eq:ch02 (and printed_rhs eq:90c2) evaluated."""
    from nflag.model.linear import printed_matrix, printed_rhs
    from nflag.paper.ledger import printed as P
    from nflag.physical import presets

    f = presets.get("ecoli-rft").nondimensional().flagellum
    body = BodyDrag()
    CD = np.broadcast_to(np.asarray(body.C_D, dtype=float), (3,))
    CR = np.broadcast_to(np.asarray(body.C_R, dtype=float), (3,))
    consts = {getattr(S, k): v for k, v in f.as_dict().items()}
    for n in (3, 4):
        for chirality in (False, True):
            ctx = {P.named(k): v.xreplace({S.C_D: CD[int(k[-1]) - 1] if k[2] == "D" else 0,
                                           S.C_R: CR[int(k[-1]) - 1] if k[2] == "R" else 0})
                   for k, v in ((str(s), e) for s, e in P.polygon_coefficients(n).items())}
            form = P.eq_ch02(n) if chirality else P.eq75(n)
            expected = np.array(form.xreplace(ctx).xreplace(consts).evalf(), dtype=float)
            np.testing.assert_allclose(printed_matrix(n, f, body, chirality=chirality),
                                       expected, rtol=1e-13, atol=1e-13 * np.abs(expected).max())
    B = printed_rhs(2, f, 2.0, 3.0)
    th, ph = sp.symbols("theta phi", real=True)
    share = P.eq90c2_summand().jacobian([th, ph]).xreplace(
        {**consts, S.kappa: 2.0, S.omega0: 3.0, P.Theta: sp.pi})
    expected = np.array(share.evalf(), dtype=float)  # flagellum 2 (Theta = pi), theta_2
    np.testing.assert_allclose(B[[0, 1, 2, 3, 4, 5, 7], 1], expected[:7, 0], atol=1e-12)


def test_latex_of_a_printed_form():
    from nflag.paper.ledger import printed as P

    assert P.latex("eq81d2_determinants", part=0, lhs=r"\Delta_D") == (
        r"\Delta_D = C'_{D} k_{F} - 2 k_{F}^{2}")
    assert P.latex("eq81d2_determinants", part=0, corrected=True) == r"C'_{D} k_{F} - 2 k_{T}^{2}"
    assert P.latex("eq81d01").startswith(r"\left[\begin{matrix}C'_{D} & k_{T}")
    assert r"\frac{d}{dt}" in P.latex("eq81d")
    assert P.latex("eq132a", part="matrix") == (
        r"\left[\begin{matrix}C_{D3} & - k_{T}\\- k_{T} & k_{F}\end{matrix}\right]")


def test_a_display_of_printed_forms_aligns_them_one_row_a_line():
    from nflag.paper.ledger import printed as P

    rows = [P.latex("eq81d2_determinants", part=i, lhs=lhs)
            for i, lhs in enumerate((r"\Delta_D", r"\Delta_R"))]
    shown = P.display(rows, align=True)
    assert shown.splitlines() == ["$$", r"\begin{aligned}", rows[0].replace(" = ", " &= ", 1)
                                  + r" \\", rows[1].replace(" = ", " &= ", 1),
                                  r"\end{aligned}", "$$"]
    assert P.display(["a = b"]) == "$$\n\\begin{aligned}\na = b\n\\end{aligned}\n$$"


def test_the_corrected_spin_term_is_the_printed_one_with_K_T():
    """eq:T07's corrected form (K_T for K_F), which chapter 06 shows, is the one the
    ledger decides the entry with, and differs from the print."""
    from nflag.paper.ledger import printed as P

    printed = P.eqT07()
    K = {s.name: s for s in printed.free_symbols | P.eqT07(corrected=True).free_symbols}
    assert P.eqT07(corrected=True) == printed.subs(K["K_F"], K["K_T"]) != printed
    entry = next(e for e in all_entries() if "eqT07-KF-for-KT" in e.errata)
    assert entry.corrected() == P.eqT07(corrected=True)


def test_signed_is_the_sign_convention():
    from nflag.paper.ledger import printed as P

    assert sp.simplify(P.signed(P.eqT13b()) - P.named("C'_D") * S.M0 / P.named("Delta_D")) == 0
    assert sp.simplify(P.signed(P.ab(S.K_T * S.k_T)) - S.K_T * S.k_T) == 0


def test_verification_pages_show_every_entry_by_printed_number():
    from nflag.paper.ledger import page

    records = snapshot.load()
    page.check_sections(records)  # every ledger section has a page
    shown = []
    for p in page.PARTS:
        table = page.part_table(p.chapter, records)
        assert "eq:" not in table.replace("<ledger-eq", "").replace("<erratum-", "")
        shown += [r.key for r in records if f"<{r.anchor}>" in table]
    assert sorted(shown) == sorted(r.key for r in records)


def test_long_entry_lists_are_set_one_entry_a_line():
    from nflag.paper.ledger import page

    entries = ",\\ ".join(f"({i},{i}): \\frac{{{i}}}{{2}}k_T" for i in range(1, 9))
    latex = f"12\\times12:\\ \\text{{nonzero entries }}{entries}"
    wrapped = page.wrap(latex, width=40)
    assert wrapped.startswith(r"\begin{aligned}") and wrapped.count(r"\\ ") == 8
    for i in range(1, 9):
        assert f"({i},{i}): \\frac{{{i}}}{{2}}k_T" in wrapped
    # separators inside a bracket are not split
    inner = r"\left(a,\ b\right),\ c"
    assert page.wrap(inner, width=1) == r"\begin{aligned}&\left(a,\ b\right)\\ &c\end{aligned}"
    assert page.wrap("x + y", width=1) == "x + y"


def test_the_stored_ledger_loads_without_sympy_and_the_package_names_resolve():
    """The pages read the stored records and render every Verification page from them,
    links to errata included; SymPy is imported only to derive."""
    import subprocess
    import sys

    code = ("import sys\n"
            "from nflag.paper.ledger import approximations, page, snapshot\n"
            "records = snapshot.load()\n"
            "n = sum(len(page.part_summary(p.chapter, records) + page.part_table(p.chapter, "
            "records) + ''.join(page.part_forms(s, records) for s, _ in p.sections)) "
            "for p in page.PARTS)\n"
            "print(len(records), 'sympy' in sys.modules, n)\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.split()
    assert int(out[0]) == len(snapshot.load()) > 50 and out[1] == "False"
    assert int(out[2]) > 10_000  # the pages were rendered, not skipped
    import nflag.paper.ledger as package
    from nflag.paper.ledger import decide, entries
    from nflag.paper.ledger.approximations import APPROXIMATIONS

    assert package.ledger is decide.ledger and package.all_entries is entries.all_entries
    assert package.APPROXIMATIONS is APPROXIMATIONS
    assert set(package.__all__) == set(dir(package))
    with pytest.raises(AttributeError, match="no attribute 'nonexistent'"):
        package.nonexistent  # noqa: B018
