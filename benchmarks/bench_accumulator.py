"""Accumulator solver timings: exhaustive per call after the first (target <= 50 ms), NOMAD per call.

Run: python benchmarks/bench_accumulator.py [--repeat 30] [--nomad-repeat 5] [--random 200]
Prints the median and quartiles of each; exits non-zero when the exhaustive median exceeds 50 ms.
Issue 13: the exhaustive solver (target-free tables) against its reference (every design compared),
in this process, alternating, on ``--random`` random targets of vehicle_problem.yaml's ranges under
its options (thesis reading), with the share of them that is feasible; the optima are checked equal.
"""

from __future__ import annotations

import argparse
import os
import statistics
import time

import numpy as np

from evmdo.contracts import Targets
from evmdo.protocol import LocalProblem
from evmdo_accumulator.design_space import design_space
from evmdo_accumulator.exhaustive import solve_exhaustive, solve_exhaustive_reference
from evmdo_accumulator.subsystem import AccumulatorSubsystem

EXHAUSTIVE_TARGET_S = 0.050


def timed(subsystem, targets: Targets) -> float:
    started = time.perf_counter()
    subsystem.optimize(targets)
    return time.perf_counter() - started


def summary(times: list[float]) -> str:
    q = statistics.quantiles(times, n=4) if len(times) > 1 else times * 3
    return f"median {1e3 * statistics.median(times):.1f} ms (quartiles {1e3 * q[0]:.1f}-{1e3 * q[2]:.1f} ms, n={len(times)})"


def against_reference(subsystem, count: int) -> None:
    """Fast and reference exhaustive solver on the same random targets (vehicle_problem.yaml's ranges)."""
    space, rng = design_space(subsystem.cells), np.random.default_rng(0)
    fast, reference, feasible = [], [], 0
    for _ in range(count):
        values = {"voltage_target_V": 600.0, "energy_target_Wh": float(rng.uniform(3000.0, 8000.0)),
                  "min_charge_power_W": float(rng.uniform(0.0, 120000.0))}
        problem = LocalProblem(subsystem, Targets(values=values, options={"rules": "none", "include_non_cell_mass": False}))
        started = time.perf_counter()
        answer = solve_exhaustive(space, problem)
        fast.append(time.perf_counter() - started)
        started = time.perf_counter()
        expected = solve_exhaustive_reference(space, problem)
        reference.append(time.perf_counter() - started)
        if answer != expected:
            raise SystemExit(f"optima differ for {values}: {answer} != {expected}")
        feasible += bool(expected.feasible_count)
    print(f"exhaustive solver alone, {count} random targets ({feasible} feasible), same optima: "
          f"reference {summary(reference)}; now {summary(fast[1:])}; "
          f"ratio {statistics.median(reference) / statistics.median(fast[1:]):.0f}x (first call, tables built: {1e3 * fast[0]:.0f} ms)")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--repeat", type=int, default=30)
    parser.add_argument("--nomad-repeat", type=int, default=5)
    parser.add_argument("--nomad-budget", type=int, default=1000)
    parser.add_argument("--random", type=int, default=200, help="random targets, fast solver against the reference")
    args = parser.parse_args()
    subsystem = AccumulatorSubsystem()
    print(f"load average at start {os.getloadavg()[0]:.1f}")
    feasible = {"voltage_target_V": 600.0, "energy_target_Wh": 6300.0, "min_charge_power_W": 30000.0}
    infeasible = {"voltage_target_V": 600.0, "energy_target_Wh": 9000.0}
    first = timed(subsystem, Targets(values=feasible))  # tabulates the space
    print(f"exhaustive, first call (tabulates 518 400 designs): {1e3 * first:.0f} ms")
    results = {}
    for label, values in (("feasible targets", feasible), ("impossible targets", infeasible)):
        times = [timed(subsystem, Targets(values={**values, "energy_target_Wh": values["energy_target_Wh"] + k}))
                 for k in range(args.repeat)]
        results[label] = statistics.median(times)
        print(f"exhaustive, {label}: {summary(times)}")
    relaxed = {"voltage_slack_V": 100.0, "max_length_in": 28.8, "max_width_in": 18.0}
    times = [timed(subsystem, Targets(values=feasible, options=relaxed)) for _ in range(args.repeat)]
    print(f"exhaustive, relaxed limits (screen cached after the first): {summary(times)}")
    times = [timed(subsystem, Targets(values=feasible, solver="nomad", budget=args.nomad_budget, seed=seed))
             for seed in range(args.nomad_repeat)]
    print(f"NOMAD, budget {args.nomad_budget}, 10 restarts: {summary(times)}")
    if args.random:
        against_reference(subsystem, args.random)
    worst = max(results.values())
    print(f"exhaustive target {1e3 * EXHAUSTIVE_TARGET_S:.0f} ms: {'met' if worst <= EXHAUSTIVE_TARGET_S else 'MISSED'}")
    return 0 if worst <= EXHAUSTIVE_TARGET_S else 1


if __name__ == "__main__":
    raise SystemExit(main())
