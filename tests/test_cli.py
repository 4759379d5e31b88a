"""The ``nflag`` command line, run in-process through ``nflag.cli.main(argv)``; a few smoke
tests (``--help``, ``--version``, a closed pipe) run ``python -m nflag`` in a subprocess."""

from __future__ import annotations

import contextlib
import io
import json
import math
import os
import subprocess
import sys
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest

from nflag.cli import main
from nflag.physical import presets
from nflag.polygon import closed_form, rods, symmetry

ROOT = Path(__file__).resolve().parents[1]
COMMANDS = ("eigen", "critical", "ratio", "presets")


@dataclass(frozen=True)
class Run:
    """What a run of the command line returned and printed."""

    returncode: int
    stdout: str
    stderr: str


def nflag(*args: str) -> Run:
    """Run ``nflag ARGS`` in this process, capturing its output and exit status
    (argparse's own errors exit through SystemExit, as they do from the shell)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = main(list(args))
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else 1
    return Run(code, out.getvalue(), err.getvalue())


def nflag_subprocess(*args: str) -> subprocess.CompletedProcess[str]:
    """``python -m nflag ARGS`` in a subprocess: the entry point as a user runs it."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    return subprocess.run([sys.executable, "-m", "nflag", *args], capture_output=True,
                          text=True, env=env, timeout=300, check=False)


def nflag_json(*args: str) -> dict:
    """Run with --json and check the stdout contract: exactly one JSON object."""
    proc = nflag(*args, "--json")
    assert proc.returncode == 0, proc.stderr
    assert len(proc.stdout.strip().splitlines()) == 1
    assert "NaN" not in proc.stdout and "Infinity" not in proc.stdout
    payload = json.loads(proc.stdout)
    assert isinstance(payload, dict)
    return payload


def constant_args(f) -> list[str]:
    names = {"kC": "k_C", "KC": "K_C", "kT": "k_T", "KT": "K_T", "kD": "k_D", "kF": "k_F",
             "KF": "K_F"}
    out = []
    for option, name in names.items():
        out += [f"--{option}", repr(getattr(f, name))]
    return out


# An E. coli-like RFT helix with chirality and K_F != 0, nondimensional.
HELIX = presets.get("ecoli-rft").nondimensional()
HELIX_ARGS = constant_args(HELIX.flagellum)
ROD_ARGS = ["--kC", "-16.3", "--KC", "-11.4", "--kT", "-81.7", "--KT", "-0.7", "--kD", "0",
            "--kF", "-544.5", "--KF", "0"]


def match(a: np.ndarray, b: np.ndarray) -> float:
    """Largest relative distance after pairing each of ``b`` with the nearest unused ``a``.

    Plain sorting would pair a conjugate with the wrong partner when two real parts agree
    to round-off (the degenerate x and y blocks).
    """
    a = np.asarray(a, dtype=complex)
    used = np.zeros(len(a), dtype=bool)
    worst = 0.0
    for value in np.asarray(b, dtype=complex):
        d = np.where(used, np.inf, np.abs(a - value))
        j = int(np.argmin(d))
        used[j] = True
        worst = max(worst, d[j] / abs(value))
    return worst


@pytest.mark.parametrize("command", [None, *COMMANDS])
def test_help(command: str | None) -> None:
    proc = nflag_subprocess(*([command] if command else []), "--help")
    assert proc.returncode == 0
    assert proc.stdout.startswith(f"usage: nflag{' ' + command if command else ''}")
    expected = {None: COMMANDS, "eigen": ("--omega0", "--M0", "--preset", "--kD", "--json"),
                "critical": ("--model", "--kappa", "--preset"), "ratio": ("--c", "--L", "--N"),
                "presets": ("--name", "--json")}[command]
    for word in expected:
        assert word in proc.stdout


def test_version() -> None:
    proc = nflag_subprocess("--version")
    assert proc.returncode == 0 and proc.stdout.startswith("nflag ")


@pytest.mark.parametrize("N", [2, 5])
def test_eigen_agrees_with_the_structured_spectrum(N: int) -> None:
    f, kappa = HELIX.flagellum, HELIX.kappa
    rates = closed_form.critical_rates(N, f, kappa, model="exact")
    omega0 = 3.0 * min(float(np.real(v)) for v in rates.values() if np.real(v) > 0)
    out = nflag_json("eigen", "--N", str(N), *HELIX_ARGS, "--kappa", repr(kappa),
                     "--omega0", repr(omega0))
    values = out["eigenvalues"]
    assert out["N"] == N and out["drive"] == {"type": "rotation", "omega0": omega0}
    assert out["method"] == "dense"
    assert len(values) == 2 * N
    assert set(values[0]) == {"real", "imag", "label", "kind", "axis"}
    reals = [v["real"] for v in values]
    assert reals == sorted(reals, reverse=True)
    dense = np.array([v["real"] + 1j * v["imag"] for v in values])
    structured = symmetry.structured_spectrum(N, f, kappa, omega0)
    assert match(dense, structured) < 1e-9
    # The labels are the paper's branches, each with the right multiplicity.
    expected = Counter(label for _, label, _ in symmetry.labelled_spectrum(N, f, kappa, omega0))
    assert Counter(v["label"] for v in values) == expected
    for v in values:
        if v["label"] == symmetry.HOOK:
            assert v["kind"] == "none" and v["axis"] is None
        else:
            # With chirality every rigid-body mode both translates and rotates (Section 5).
            assert v["kind"] == "translation+rotation"
            if N >= 3:  # for N = 2, A_T = A_T3 and any direction in the y-z plane will do
                assert v["axis"] == ("z" if v["label"] in ("A_T3", "A_R") else "in-plane")
    assert out["max_real"] == reals[0] > 0 and out["stable"] is False
    assert out["unstable_count"] == sum(r > 0 for r in reals)
    # The O(N) route gives the same numbers.
    fast = nflag_json("eigen", "--N", str(N), *HELIX_ARGS, "--kappa", repr(kappa),
                      "--omega0", repr(omega0), "--method", "structured")
    assert match([v["real"] + 1j * v["imag"] for v in fast["eigenvalues"]], dense) < 1e-9


def test_eigen_stable_below_threshold_and_pure_modes_for_rods() -> None:
    out = nflag_json("eigen", "--N", "4", *ROD_ARGS, "--kappa", "5", "--omega0", "1.0")
    assert out["stable"] is True and out["unstable_count"] == 0
    kinds = {v["label"]: v["kind"] for v in out["eigenvalues"]}
    # K_F = k_D = 0: the normal block is pure (A_R rotates, A_T3 translates, Section 4);
    # in plane the K_T couplings C_C1, C_C2 of Eq:ch03a, which eq:75 drops, mix them.
    assert kinds["A_R"] == "rotation" and kinds["A_T3"] == "translation"
    assert kinds["A_R3"] == kinds["A_T"] == "translation+rotation"


def test_eigen_with_preset_units() -> None:
    a = nflag_json("eigen", "--preset", "ecoli-paper", "--nu0", "1.0")
    b = nflag_json("eigen", "--preset", "ecoli-paper", "--omega0", repr(2 * math.pi))
    assert a["preset"] == "ecoli-paper" and a["regularised"] == ["K_C"]
    assert a["N"] == 4 and a["kappa"] == pytest.approx(5.0)
    assert a["drive"]["omega0"] == pytest.approx(2 * math.pi)
    assert [v["real"] for v in a["eigenvalues"]] == pytest.approx(
        [v["real"] for v in b["eigenvalues"]], rel=1e-12)
    # 1 Hz lies between nu0T3 = 0.29 Hz and nu0R = 1.33 Hz: only the translations grow.
    growing = {v["label"] for v in a["eigenvalues"] if v["real"] > 0}
    assert growing == {"A_T", "A_T3"}
    n6 = nflag_json("eigen", "--preset", "ecoli-paper", "--nu0", "1.0", "--N", "6")
    assert n6["N"] == 6 and len(n6["eigenvalues"]) == 12


def test_eigen_torque_drive() -> None:
    out = nflag_json("eigen", "--preset", "ecoli-complete", "--M0", "5e-21")
    assert out["drive"]["type"] == "torque" and out["drive"]["torque_model"] == "axis"
    assert out["drive"]["M0"] == pytest.approx(5.0)
    # Spin balance M0 + K_F omega = 0 at the unbent equilibrium (eq:T09).
    K_F = presets.get("ecoli-complete").nondimensional().flagellum.K_F
    assert out["drive"]["equilibrium_spin"] == pytest.approx(-5.0 / K_F, rel=1e-9)
    assert len(out["eigenvalues"]) == 8
    # The 2N - 6 = 2 hook modes carry no motion; every mode is classified by its motion.
    kinds = Counter(v["kind"] for v in out["eigenvalues"])
    assert kinds["none"] == 2 and sum(kinds.values()) == 8
    assert all(v["label"] is None for v in out["eigenvalues"])
    normal = nflag_json("eigen", "--preset", "ecoli-complete", "--M0", "5e-21",
                        "--torque-model", "normal")
    assert normal["drive"]["torque_model"] == "normal"


def test_critical_json_schema_and_paper_values() -> None:
    out = nflag_json("critical", "--preset", "ecoli-paper")
    for key in (*closed_form.RATE_NAMES, "most_unstable", "nu0T", "nu0T3", "nu0R", "nu0R3"):
        assert key in out
    assert out["model"] == "paper" and out["most_unstable"] == "omega0T3"
    assert out["printed_frequencies_Hz"] == dict(presets.PRINTED_FREQUENCIES)
    for name, printed in presets.PRINTED_FREQUENCIES.items():
        assert round(out[name], presets.PRINTED_DECIMALS) == printed
        assert out[name] == pytest.approx(out["omega" + name[2:]] / (2 * math.pi))
    # Nondimensional input: the same numbers, no frequencies.
    f = presets.get("ecoli-paper").nondimensional().flagellum
    nd = nflag_json("critical", "--N", "4", *constant_args(f), "--kappa", "5")
    assert "nu0T" not in nd and nd["preset"] is None
    for name in closed_form.RATE_NAMES:
        assert nd[name] == pytest.approx(out[name], rel=1e-12)


def test_critical_exact_with_complex_rates_is_explicit() -> None:
    """A strongly chiral flagellum whose in-plane exact crossings are complex: null + warning."""
    args = ["--N", "4", "--kC", "-3.95", "--KC", "-25.35", "--kT", "-32.1", "--KT", "-8.58",
            "--kD", "-35.14", "--kF", "-976.95", "--KF", "-39.26", "--kappa", "5",
            "--model", "exact"]
    proc = nflag("critical", *args, "--json")
    assert proc.returncode == 0
    out = json.loads(proc.stdout)
    assert out["omega0T"] is None and out["omega0R3"] is None
    assert out["omega0T3"] > 0 and out["omega0R"] > out["omega0T3"]
    assert out["most_unstable"] == "omega0T3"
    assert len(out["warnings"]) == 2 and all("complex" in w for w in out["warnings"])
    assert proc.stderr.count("no real critical rate") == 2
    assert "NaN" not in proc.stdout
    text = nflag("critical", *args)
    assert text.returncode == 0 and text.stdout.count("no real value") == 2
    # The paper's closed forms are real for the same flagellum.
    paper = nflag_json("critical", *args[:-2])
    assert all(isinstance(paper[name], float) for name in closed_form.RATE_NAMES)


def test_critical_pullers_have_no_positive_threshold() -> None:
    rod = [a if a != "-0.7" else "0.7" for a in ROD_ARGS]
    out = nflag_json("critical", "--N", "4", *rod, "--kappa", "5")
    assert out["most_unstable"] is None
    assert all(out[name] < 0 for name in closed_form.RATE_NAMES)


def test_ratio() -> None:
    out = nflag_json("ratio", "--c", "0.13", "--L", "10")
    assert out["r"] == pytest.approx(float(rods.ratio_r(0.13, 10.0, 2)), rel=1e-14)
    assert out["N"] == 2 and out["first_unstable"] == "translation"
    # Short flagella: r -> C_D / C_R = 3/4 (Section 3A).
    assert nflag_json("ratio", "--c", "0.13", "--L", "1e-4")["r"] == pytest.approx(0.75, rel=1e-3)
    # N >= 3: the N = 2 ratio with c -> (N/2) c (Section 4D).
    n4 = nflag_json("ratio", "--c", "0.1", "--L", "1.5", "--N", "4")["r"]
    assert n4 == pytest.approx(nflag_json("ratio", "--c", "0.2", "--L", "1.5")["r"], rel=1e-12)


def test_presets_listing() -> None:
    out = nflag_json("presets")
    assert [p["name"] for p in out["presets"]] == list(presets.names())
    for p in out["presets"]:
        assert p["assumptions"] and all(v["source"] for v in p["values"])
    paper = out["presets"][0]
    KC = next(v for v in paper["values"] if v["symbol"] == "K_C")
    assert KC["value"] == 0.0 and KC["status"] == "assumption"
    text = nflag("presets")
    assert text.returncode == 0
    for name in presets.names():
        assert f"{name}:" in text.stdout
    assert "Riley" in text.stdout and "assumptions:" in text.stdout
    one = nflag_json("presets", "--name", "ecoli-rft")
    assert [p["name"] for p in one["presets"]] == ["ecoli-rft"]


def test_text_output_is_readable() -> None:
    proc = nflag("critical", "--preset", "ecoli-paper")
    assert proc.returncode == 0
    assert "nu0T" in proc.stdout and "(printed 0.36)" in proc.stdout
    proc = nflag("eigen", "--preset", "ecoli-paper", "--nu0", "1")
    assert "A_T3" in proc.stdout and "UNSTABLE" in proc.stdout


GOOD = [*ROD_ARGS, "--kappa", "5"]
BAD_INPUT = [
    (["eigen", "--N", "2.5", *GOOD, "--omega0", "3"], r"--N: must be an integer >= 2"),
    (["eigen", "--N", "1", *GOOD, "--omega0", "3"], r"--N: must be an integer >= 2"),
    (["critical", "--N", "four", *GOOD], r"--N: must be an integer >= 2"),
    (["eigen", "--N", "4", *ROD_ARGS, "--kappa", "0", "--omega0", "3"],
     r"kappa must be > 0 \(allowed range \(0, inf\)\)"),
    (["critical", "--N", "4", *ROD_ARGS, "--kappa", "-5"], r"kappa must be > 0"),
    (["eigen", "--N", "4", *ROD_ARGS, "--kappa", "nan", "--omega0", "3"],
     r"--kappa: must be finite"),
    (["eigen", "--N", "4", *GOOD, "--omega0", "inf"], r"--omega0: must be finite"),
    (["critical", "--N", "4", *GOOD, "--KT", "-inf"], r"--KT: must be finite"),
    (["ratio", "--c", "nan", "--L", "1"], r"--c: must be finite"),
    (["eigen", "--N", "4", *GOOD, "--omega0", "3", "--CD", "1"], r"C_D must be < 0"),
    (["critical", "--N", "4", *GOOD, "--CR", "0"], r"C_R must be < 0"),
    (["eigen", "--N", "4", "--kC", "-1", "--KC", "-1", "--kT", "-5", "--KT", "-0.7", "--kD", "0",
      "--kF", "-1", "--KF", "0", "--kappa", "5", "--omega0", "3"], r"must be negative definite"),
    (["critical", "--N", "4", *ROD_ARGS[:-1], "0.5", "--kappa", "5"], r"K_F must be <= 0"),
    (["critical", "--N", "4", *[a if a != "-16.3" else "16.3" for a in ROD_ARGS], "--kappa", "5"],
     r"k_C must be < 0"),
    (["eigen", "--preset", "nope", "--omega0", "3"], r"unknown preset 'nope'; choose one of"),
    (["presets", "--name", "nope"], r"unknown preset 'nope'"),
    (["critical", "--preset", "ecoli-paper", "--kC", "-3"], r"inconsistent units: --kC"),
    (["eigen", "--preset", "ecoli-paper", "--kappa", "5", "--omega0", "1"],
     r"inconsistent units: --kappa"),
    (["eigen", "--N", "4", *GOOD, "--nu0", "1"], r"inconsistent units: --nu0 is in Hz"),
    (["eigen", "--N", "4", "--kC", "-1", "--kappa", "5", "--omega0", "3"], r"missing --KC"),
    (["eigen", "--N", "4", *GOOD], r"exactly one of --omega0"),
    (["eigen", "--N", "4", *GOOD, "--omega0", "1", "--M0", "1"], r"exactly one of --omega0"),
    (["eigen", "--preset", "ecoli-paper", "--M0", "1e-20"], r"torque drive needs K_F < 0"),
    (["critical", "--N", "4", *[a if a != "-81.7" else "0" for a in ROD_ARGS], "--kappa", "5"],
     r"k_T must be nonzero"),
    (["critical", "--N", "4", *[a if a != "-0.7" else "0" for a in ROD_ARGS], "--kappa", "5"],
     r"K_T must be nonzero"),
    (["critical", "--N", "4", *GOOD, "--model", "best"], r"--model: invalid choice"),
    (["ratio", "--c", "0", "--L", "10"], r"c must be > 0"),
    (["ratio", "--c", "0.1", "--L", "-2"], r"L must be > 0"),
    (["bogus"], r"invalid choice: 'bogus'"),
    # Valid but beyond what the method or double precision can do: refused by name.
    (["eigen", "--N", "501", *GOOD, "--omega0", "3"], r"--N 501 is too large.*--method structured"),
    (["eigen", "--N", "1000000", *GOOD, "--M0", "1"], r"too large.*no structured method"),
    (["eigen", "--N", "4", *GOOD, "--omega0", "1e160"], r"cannot resolve.*--method structured"),
    (["eigen", "--N", "4", *HELIX_ARGS, "--kappa", "1", "--M0", "1e12"],
     r"cannot resolve the motion-free eigenvalues.*M0 = 1e\+12"),
    (["eigen", "--N", "4", *GOOD, "--omega0", "1e300"], r"--omega0 = 1e\+300 is more than 1e290"),
    (["eigen", "--preset", "ecoli-complete", "--M0", "1e300"], r"--M0 = 1e\+300 N m is beyond"),
    (["ratio", "--c", "0.1", "--L", "1e-300"], r"L = 1e-300 is outside \[1e-50, 1e\+50\]"),
    (["ratio", "--c", "1e60", "--L", "10"], r"c = 1e\+60 is outside"),
]


@pytest.mark.parametrize(("args", "message"), BAD_INPUT,
                         ids=[" ".join(a[:1] + a[-2:]) for a, _ in BAD_INPUT])
def test_bad_input_is_rejected_with_a_message(args: list[str], message: str) -> None:
    for extra in ([], ["--json"]):
        proc = nflag(*args, *extra)
        assert proc.returncode == 2
        assert proc.stdout == ""
        assert "Traceback" not in proc.stderr
        assert __import__("re").search(message, proc.stderr), proc.stderr


# Found by a random search over admissible constants: the normal block loses stability
# through a complex pair before any real critical rate (nflag.polygon.onset).
OSCILLATORY_ARGS = ["--kC", "-166.0425263495577", "--KC", "-715.6216836045744",
                    "--kT", "-2.9116884116991497", "--KT", "-388.3683697317312",
                    "--kD", "-1.8350604995250623", "--kF", "-0.40003622623758595",
                    "--KF", "-233.50445626352473"]


def test_critical_exact_reports_an_oscillatory_onset() -> None:
    """The first onset is a complex pair: onset_* says so, most_unstable names the pair's
    block, and the dense spectrum of `nflag eigen` just above it has a growing pair."""
    out = nflag_json("critical", "--N", "5", *OSCILLATORY_ARGS, "--kappa", "2",
                     "--model", "exact")
    assert out["onset_kind"] == "oscillatory" and out["onset_block"] == "normal"
    assert out["most_unstable"] == out["onset_branch"] == "omega0R/omega0T3"
    assert out["onset_frequency"] > 0 and out["onset_omega0"] > 0
    real = [out[n] for n in closed_form.RATE_NAMES if out[n] is not None and out[n] > 0]
    assert all(out["onset_omega0"] < r for r in real)
    assert any("oscillatory" in w for w in out["warnings"])
    assert not any("no instability" in w for w in out["warnings"])
    for factor, growing in ((0.999, 0), (1.001, 2)):
        spec = nflag_json("eigen", "--N", "5", *OSCILLATORY_ARGS, "--kappa", "2",
                          "--omega0", repr(factor * out["onset_omega0"]))
        assert spec["unstable_count"] == growing
        if growing:
            top = spec["eigenvalues"][0]
            assert abs(top["imag"]) == pytest.approx(out["onset_frequency"], rel=1e-2)


def test_critical_onset_fields_for_both_models() -> None:
    for model in ("paper", "exact"):
        out = nflag_json("critical", "--preset", "ecoli-paper", "--model", model)
        assert out["onset_kind"] == "real" and out["onset_frequency"] == 0.0
        assert out["most_unstable"] == out["onset_branch"] == "omega0T3"
        assert out["onset_omega0"] == pytest.approx(out["omega0T3"], rel=1e-12)
        assert out["onset_nu0_Hz"] == pytest.approx(out["nu0T3"], rel=1e-12)
        assert "no upper bound" in out["onset_search"] or "closed forms" in out["onset_search"]
    rod = [a if a != "-0.7" else "0.7" for a in ROD_ARGS]  # pullers at omega0 > 0
    out = nflag_json("critical", "--N", "4", *rod, "--kappa", "5", "--model", "exact")
    assert out["onset_omega0"] is None and out["most_unstable"] is None
    assert any("no instability for any omega0 > 0" in w for w in out["warnings"])


@pytest.mark.parametrize("scale", [1e-200, 1e-30, 1e30, 1e300])
def test_extreme_kappa_and_drive_scale_exactly(scale: float) -> None:
    """Rates are linear in kappa, eigenvalues homogeneous in (kappa, omega0): extreme but
    valid values give the scaled answer, not a collapse (kappa = 1e-200 used to give
    omega0T3 = omega0R) or a 'singular' refusal (kappa = 1e300)."""
    args = ["--N", "4", *HELIX_ARGS]
    base = nflag_json("critical", *args, "--kappa", "1", "--model", "exact")
    far = nflag_json("critical", *args, "--kappa", repr(scale), "--model", "exact")
    for name in (*closed_form.RATE_NAMES, "onset_omega0"):
        assert far[name] == pytest.approx(scale * base[name], rel=1e-12, abs=0.0), name
    assert abs(far["omega0T3"] - far["omega0R"]) > 0.5 * far["omega0T3"]
    spec = nflag_json("eigen", *args, "--kappa", "1", "--omega0", "100")
    spec_far = nflag_json("eigen", *args, "--kappa", repr(scale), "--omega0", repr(100 * scale))
    a = np.array([complex(e["real"], e["imag"]) for e in spec["eigenvalues"]])
    b = np.array([complex(e["real"], e["imag"]) for e in spec_far["eigenvalues"]])
    assert match(b / scale, a) <= 1e-9


def test_closed_pipe_exits_quietly() -> None:
    """`nflag ... --json | head -c 10`: no BrokenPipeError traceback, status 141."""
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    proc = subprocess.Popen([sys.executable, "-m", "nflag", "eigen", "--N", "400", *GOOD,
                             "--omega0", "3", "--method", "structured", "--json"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env)
    assert proc.stdout is not None and proc.stderr is not None
    assert proc.stdout.read(10) == b'{"command"'
    proc.stdout.close()  # the reader goes away with ~100 kB still to come
    err = proc.stderr.read().decode()
    proc.stderr.close()
    assert proc.wait(timeout=120) == 141
    assert err == ""


def test_dense_spectrum_near_an_onset_is_answered() -> None:
    """An eigenvalue near zero at a threshold is no resolution problem (only the
    motion-free eigenvalues are held to the eigensolver's round-off)."""
    crit = nflag_json("critical", "--preset", "ecoli-paper")
    for factor, growing in ((1 - 1e-9, 0), (1 + 1e-9, 1)):
        out = nflag_json("eigen", "--preset", "ecoli-paper",
                         "--omega0", repr(factor * crit["onset_omega0"]))
        assert out["unstable_count"] == growing
    # A degenerate real eigenvalue is reported real, not with a round-off imaginary part.
    readme = ["--kC", "-27.5", "--KC", "-19.5", "--kT", "-119.7", "--KT", "-1.08",
              "--kD", "0.54", "--kF", "-694.9", "--KF", "-1.04"]
    spec = nflag_json("eigen", "--N", "4", *readme, "--kappa", "1", "--omega0", "3")
    structured = symmetry.labelled_spectrum(4, dict(zip(
        ("k_C", "K_C", "k_T", "K_T", "k_D", "k_F", "K_F"), map(float, readme[1::2]), strict=True)),
        1.0, 3.0)
    assert all(v.imag == 0 for v, _, _ in structured)  # every eigenvalue real here
    assert all(e["imag"] == 0.0 for e in spec["eigenvalues"]), spec["eigenvalues"]


def test_exact_critical_rates_do_not_need_k_T() -> None:
    """eq:153a divides by K_T k_T; the exact crossings need only k_T (k_T + k_F) + k_D^2."""
    options = dict(zip(ROD_ARGS[::2], ROD_ARGS[1::2], strict=True))
    options.update({"--kT": "0", "--kD": "0.5"})  # k_T (k_T + k_F) + k_D^2 = 0.25
    with_chirality = [x for pair in options.items() for x in pair]
    out = nflag_json("critical", "--N", "4", *with_chirality, "--kappa", "5", "--model", "exact")
    assert out["model"] == "exact" and "onset_kind" in out
    proc = nflag("critical", "--N", "4", *with_chirality, "--kappa", "5")
    assert proc.returncode == 2 and "k_T must be nonzero" in proc.stderr
