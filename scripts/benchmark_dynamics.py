#!/usr/bin/env python3
"""Wall time of the nonlinear integration (nflag.model.dynamics) for N = 2, 4, 8, 16.

For each N the cell is the regular polygon of the chapter "Beyond linear stability":
*E. coli*-like RFT helices (length 10, pitch 2.22, radius 0.2, left-handed,
:math:`c = 0.13`, :math:`\\gamma = 0.7`), :math:`\\kappa = 1`, spin three times the onset
rate of the normal mode (:func:`nflag.polygon.closed_form.onset_rates`).  It starts on the most
unstable eigenvector with amplitude 1e-4 and is integrated with the default tolerances
(DOP853, rtol 1e-8) to ``--efoldings`` (default 16) e-folding times :math:`1/\\sigma`:
onset (amplitude of order one) comes after :math:`\\ln 10^4 \\approx 9.2` of them, the
rest is saturation.  Reported per N: wall time of the run, balance evaluations, the
hook angle reached against the polished steady state's, and the wall time per unit of
simulated time -- nondimensional (:math:`\\mu R^3/\\kappa`), per e-folding, and per
simulated second for the *E. coli* scales of the ``ecoli-paper`` preset
(:math:`R = 1` um, :math:`\\mu = 1` mPa s, :math:`\\kappa = 5\\times10^{-21}` N m, so that
:math:`\\mu R^3/\\kappa` = 0.2 s).

Goal (exit status 1 if missed): N = 4 to saturation in under 10 s.

Usage::

    .venv/bin/python scripts/benchmark_dynamics.py [--sizes 2 4 8 16] [--efoldings 16] [--json]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys

import numpy as np

from nflag.model import dynamics
from nflag.model.cell import Cell
from nflag.model.rft import DragCoefficients, flagellum_constants, helix
from nflag.physical import presets
from nflag.polygon import closed_form

GOAL_S = 10.0
GOAL_N = 4
AMPLITUDE = 1e-4
SPIN_FACTOR = 3.0


def time_unit_seconds() -> float:
    """:math:`\\mu R^3/\\kappa` of the ecoli-paper preset, in seconds."""
    p = presets.get("ecoli-paper")
    return p.value("mu") * p.value("R") ** 3 / p.value("kappa")


def bench(N: int, efoldings: float) -> dict:
    flagellum = flagellum_constants(helix(10.0, 2.22, 0.2, -1),
                                    DragCoefficients.from_prefactor(0.13, 0.7))
    onset = float(closed_form.onset_rates(N, flagellum, 1.0)["normal"])
    cell = Cell.polygon(N, flagellum, 1.0, omega0=SPIN_FACTOR * onset)
    sigma, v = dynamics.leading_mode(cell)
    t_end = efoldings / sigma.real
    traj = dynamics.simulate(cell, dynamics.mode_frames(cell, v, AMPLITUDE), t_end)
    end = dynamics.steady_state(cell, traj.frames[-1])
    bend_end = float(traj.hook_angles[-1].max())
    bend_steady = float(np.arccos(np.clip(np.einsum(
        "ni,ni->n", end.frames[:, :, 2], cell.rest_frames[:, :, 2]), -1, 1)).max())
    unit = time_unit_seconds()
    return {
        "N": N,
        "growth_rate": sigma.real,
        "t_end": t_end,
        "wall_s": traj.wall_time,
        "nfev": traj.nfev,
        "steps": len(traj.t) - 1,
        "hook_deg_end": float(np.degrees(bend_end)),
        "hook_deg_steady": float(np.degrees(bend_steady)),
        "wall_per_time_unit_s": traj.wall_time / t_end,
        "wall_per_efolding_s": traj.wall_time / efoldings,
        "wall_per_simulated_second_s": traj.wall_time / (t_end * unit),
        "max_residual": float(traj.residual.max()),
        "max_quaternion_drift": float(traj.quaternion_drift.max()),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[2, 4, 8, 16])
    parser.add_argument("--efoldings", type=float, default=16.0)
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    args = parser.parse_args(argv)
    rows = [bench(N, args.efoldings) for N in args.sizes]
    goal = next((r["wall_s"] < GOAL_S for r in rows if r["N"] == GOAL_N), None)
    machine = {"python": platform.python_version(), "machine": platform.machine(),
               "cpus": os.cpu_count(), "load_1min": os.getloadavg()[0]}
    if args.json:
        print(json.dumps({"machine": machine, "rows": rows, "goal_met": goal}, indent=2))
    else:
        print(f"nflag.model.dynamics benchmark ({machine}); {args.efoldings:g} e-foldings from "
              f"amplitude {AMPLITUDE:g}; E. coli time unit mu R^3/kappa = "
              f"{time_unit_seconds():g} s")
        print(f"{'N':>3} {'sigma':>9} {'wall s':>7} {'nfev':>6} {'steps':>5} "
              f"{'hook deg':>9} {'steady':>7} {'s/unit':>7} {'s/e-fold':>8} {'s/sim s':>7} "
              f"{'residual':>8} {'|q|-1':>8}")
        for r in rows:
            print(f"{r['N']:>3} {r['growth_rate']:>9.3e} {r['wall_s']:>7.2f} {r['nfev']:>6} "
                  f"{r['steps']:>5} {r['hook_deg_end']:>9.2f} {r['hook_deg_steady']:>7.2f} "
                  f"{r['wall_per_time_unit_s']:>7.4f} {r['wall_per_efolding_s']:>8.3f} "
                  f"{r['wall_per_simulated_second_s']:>7.4f} {r['max_residual']:>8.1e} "
                  f"{r['max_quaternion_drift']:>8.1e}")
        if goal is not None:
            print(f"goal: N = {GOAL_N} to saturation in < {GOAL_S:g} s: "
                  f"{'met' if goal else 'MISSED'}")
    return 0 if goal in (True, None) else 1


if __name__ == "__main__":
    sys.exit(main())
