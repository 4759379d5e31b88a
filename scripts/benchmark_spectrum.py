#!/usr/bin/env python3
"""Dense vs structured spectrum of the regular polygon, and the closed forms on a grid.

For each N (default 8, 64, 512, 2048) the script times

* dense: the first-principles Jacobian :func:`nflag.model.linear.jacobian` (implicit-function
  theorem on the nonlinear balance, eq:90c) followed by :func:`numpy.linalg.eigvals`,
  :math:`O(N^3)`;
* structured: :func:`nflag.polygon.symmetry.structured_spectrum`, the three 4x4 blocks of
  eq:150a-eq:150b plus the :math:`2N-6` hook modes :math:`\\kappa/k_F` (Theorem 5.1),

and compares the two spectra: eigenvalues are paired with multiplicity (each structured
value with the nearest unused dense one) and the largest relative distance
:math:`|\\lambda_d - \\lambda_s|/|\\lambda_s|` is reported, together with the largest
difference of the sorted real parts relative to the spectral radius.  Then it times
:func:`nflag.polygon.closed_form.critical_rates` (eq:153a, eq:153b) on a 1000 x 1000 grid of the
rod parameters (c, L) of Section 3A.

The flagellum is the E. coli-like RFT helix of the ``ecoli-rft`` preset (nondimensional,
chiral, :math:`K_F \\ne 0`) and the spin is three times the lowest positive critical rate
of each N: above the translation thresholds, below the rotation ones, so three modes grow.

Goals (exit status 1 if one is missed): structured at least 100 times faster than dense at
N = 512, agreement within 1e-9 at every N, the 10^6-point grid within 1 s for the paper's
closed forms, and the exact (first-principles) rates on it within 10 times that.

Usage::

    PYTHONPATH=. python3 scripts/benchmark_spectrum.py [--sizes 8 64 512 2048] [--json]
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import time
from collections.abc import Callable
from typing import Any

import numpy as np

from nflag.model import linear
from nflag.model.cell import Cell
from nflag.physical import presets
from nflag.polygon import closed_form, rods, symmetry

SPEEDUP_GOAL = 100.0
SPEEDUP_AT = 512
AGREEMENT_GOAL = 1e-9
GRID_GOAL_S = 1.0
#: The exact rates on the grid, at most this many times the paper's closed forms.
EXACT_FACTOR_GOAL = 10.0
GRID_SIZE = 1000
SPIN_FACTOR = 3.0


def best_time(
    fn: Callable[[], Any], budget_s: float = 1.0, max_repeats: int = 20
) -> tuple[float, Any]:
    """Best wall time of ``fn`` over repeats that fit in ``budget_s`` (at least one)."""
    start = time.perf_counter()
    t0 = time.perf_counter()
    result = fn()
    best = time.perf_counter() - t0
    repeats = 1
    while repeats < max_repeats and time.perf_counter() - start + best < budget_s:
        t0 = time.perf_counter()
        result = fn()
        best = min(best, time.perf_counter() - t0)
        repeats += 1
    return best, result


def best_times_alternating(
    fns: tuple[Callable[[], Any], ...], repeats: int
) -> list[tuple[float, Any]]:
    """Best wall time of each of ``fns``, called in turn ``repeats`` times each."""
    best = [np.inf] * len(fns)
    results: list[Any] = [None] * len(fns)
    for _ in range(repeats):
        for i, fn in enumerate(fns):
            t0 = time.perf_counter()
            results[i] = fn()
            best[i] = min(best[i], time.perf_counter() - t0)
    return list(zip(best, results, strict=True))


def matched_relative_difference(dense: np.ndarray, structured: np.ndarray) -> float:
    """Largest :math:`|\\lambda_d - \\lambda_s|/|\\lambda_s|` after pairing with multiplicity.

    Greedy nearest-unused pairing; sorting alone is not enough, because degenerate
    branches (the x and y blocks for N >= 3) come out of LAPACK with real parts that
    differ by round-off, which interleaves conjugate partners.
    """
    dense = np.asarray(dense, dtype=complex)
    used = np.zeros(dense.size, dtype=bool)
    worst = 0.0
    # Non-degenerate values first, so that the 2N-6 equal hook values take what is left.
    structured = np.asarray(structured, dtype=complex)
    values, counts = np.unique(structured, return_counts=True)
    for value, count in sorted(zip(values, counts, strict=True), key=lambda vc: vc[1]):
        for _ in range(count):
            d = np.where(used, np.inf, np.abs(dense - value))
            j = int(np.argmin(d))
            used[j] = True
            worst = max(worst, float(d[j] / abs(value)))
    return worst


def sorted_real_difference(dense: np.ndarray, structured: np.ndarray) -> float:
    """Largest difference of the sorted real parts, relative to the spectral radius."""
    a = np.sort(np.real(dense))
    b = np.sort(np.real(structured))
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


def spectrum_row(N: int, flagellum, kappa: float, body) -> dict[str, Any]:
    rates = closed_form.critical_rates(N, flagellum, kappa, body, model="exact")
    lowest = min(float(np.real(v)) for v in rates.values()
                 if np.isreal(v) and float(np.real(v)) > 0)
    omega0 = SPIN_FACTOR * lowest
    cell = Cell.polygon(N, flagellum, kappa, omega0=omega0, body=body)

    def dense() -> np.ndarray:
        return np.linalg.eigvals(linear.jacobian(cell))

    def structured() -> np.ndarray:
        return symmetry.structured_spectrum(N, flagellum, kappa, omega0, body)

    budget = 3.0 if N <= 128 else 0.0  # repeat only the cheap dense runs
    t_dense, ev_dense = best_time(dense, budget_s=budget)
    t_struct, ev_struct = best_time(structured, budget_s=0.5)
    return {
        "N": N,
        "omega0": omega0,
        "dense_s": t_dense,
        "structured_s": t_struct,
        "speedup": t_dense / t_struct,
        "matched_rel_diff": matched_relative_difference(ev_dense, ev_struct),
        "sorted_real_rel_diff": sorted_real_difference(ev_dense, ev_struct),
        "max_real": float(np.max(np.real(ev_struct))),
        "growing_modes": int(np.sum(np.real(ev_struct) > 0)),
    }


def grid_row() -> dict[str, Any]:
    c = np.linspace(0.05, 0.5, GRID_SIZE)[:, None]
    L = np.logspace(-1, 2, GRID_SIZE)[None, :]

    def paper() -> dict[str, np.ndarray]:
        return closed_form.critical_rates(4, rods.rod_arrays(c, L), 1.0)

    def exact() -> dict[str, np.ndarray]:
        return closed_form.critical_rates(4, rods.rod_arrays(c, L), 1.0, model="exact")

    # Alternately, a fixed number of times each: a machine whose load changes during the
    # run slows both alike, and neither is left with one (first, cold) repeat.
    (t_paper, rates), (t_exact, exact_rates) = best_times_alternating((paper, exact), 7)
    finite = all(np.all(np.isfinite(v)) for v in rates.values())
    return {
        "points": int(rates["omega0T"].size),
        "paper_s": t_paper,
        "exact_s": t_exact,
        "all_finite": bool(finite),
        "exact_complex_points": int(sum(np.count_nonzero(np.imag(v)) for v in
                                        exact_rates.values())),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[8, 64, 512, 2048],
                        help="numbers of flagella (default 8 64 512 2048)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args(argv)
    if any(N < 2 for N in args.sizes):
        parser.error("--sizes: every N must be an integer >= 2")

    p = presets.get("ecoli-rft").nondimensional()
    rows = [spectrum_row(N, p.flagellum, p.kappa, p.body) for N in args.sizes]
    grid = grid_row()
    at = next((r for r in rows if r["N"] == SPEEDUP_AT), None)
    goals = {
        f"speedup_at_N{SPEEDUP_AT}>={SPEEDUP_GOAL:g}": None if at is None else
        bool(at["speedup"] >= SPEEDUP_GOAL),
        f"agreement<={AGREEMENT_GOAL:g}": bool(all(r["matched_rel_diff"] <= AGREEMENT_GOAL
                                                   for r in rows)),
        f"grid<={GRID_GOAL_S:g}s": bool(grid["paper_s"] <= GRID_GOAL_S),
        f"exact<={EXACT_FACTOR_GOAL:g}x_paper": bool(
            grid["exact_s"] <= EXACT_FACTOR_GOAL * grid["paper_s"]),
    }
    report = {
        "flagellum": p.flagellum.as_dict(),
        "kappa": p.kappa,
        "spin": f"{SPIN_FACTOR:g} x the lowest positive exact critical rate of each N",
        "spectrum": rows,
        "grid": grid,
        "goals": goals,
        "machine": {"python": platform.python_version(), "numpy": np.__version__,
                    "processor": platform.machine()},
    }
    if args.json:
        print(json.dumps(report, allow_nan=False))
    else:
        print("flagellum (ecoli-rft, nondimensional): " + ", ".join(
            f"{k} = {v:.6g}" for k, v in p.flagellum.as_dict().items()) + f", kappa = {p.kappa:g}")
        print(f"spin omega0 = {report['spin']}\n")
        print(f"{'N':>6} {'omega0':>9} {'dense [s]':>11} {'structured [s]':>15} {'speedup':>10} "
              f"{'matched rel diff':>17} {'sorted Re diff':>15} {'growing':>8}")
        for r in rows:
            print(f"{r['N']:>6} {r['omega0']:>9.4g} {r['dense_s']:>11.4g} "
                  f"{r['structured_s']:>15.3e} {r['speedup']:>10.4g} "
                  f"{r['matched_rel_diff']:>17.3e} {r['sorted_real_rel_diff']:>15.3e} "
                  f"{r['growing_modes']:>8}")
        print(f"\nclosed-form critical rates on a {GRID_SIZE} x {GRID_SIZE} (c, L) grid, N = 4: "
              f"paper {grid['paper_s']:.4g} s, exact {grid['exact_s']:.4g} s "
              f"({grid['points']} points, all finite: {grid['all_finite']}, "
              f"complex exact points: {grid['exact_complex_points']})")
        print("\ngoals: " + ", ".join(
            f"{k}: {'n/a' if v is None else ('PASS' if v else 'FAIL')}" for k, v in goals.items()))
    return 0 if all(v is not False for v in goals.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
