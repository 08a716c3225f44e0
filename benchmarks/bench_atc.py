"""Augmented-Lagrangian ATC on the Kim (2001) geometric program: accuracy, iterations, wall time.

Target (core issue): |f - f*|/f* <= 1e-3 with max |c| <= 1e-4, f* = 17.58871. Prints the
median over ``--repeats`` runs with the default settings, and with ``--sweep`` a small
beta x gamma table showing where the alternating passes freeze at consistent, wrong points.
Needs ``pip install -e tests/atc_benchmark``. Run: ``python benchmarks/bench_atc.py [--json]``.
"""

from __future__ import annotations

import argparse
import json
import statistics

from evmdo.atc.al_contracts import ALSettings
from evmdo_atc_benchmark.coordination import benchmark_coordinator
from evmdo_atc_benchmark.geometric_program import problem_data

F_STAR = problem_data()["known_optimum"]["objective"]
SWEEP = [(1.0, 0.9), (1.1, 0.25), (1.3, 0.9), (1.5, 0.9), (1.5, 0.5), (2.0, 0.5), (3.0, 0.5)]


def run(settings: ALSettings) -> dict:
    result = benchmark_coordinator(settings).solve()
    return {"converged": result.converged, "objective": result.objective,
            "relative_error": abs(result.objective - F_STAR) / F_STAR, "max_inconsistency": result.max_inconsistency,
            "iterations": result.iterations, "evaluations": result.evaluations, "wall_time_s": result.wall_time_s,
            "meets_target": abs(result.objective - F_STAR) / F_STAR <= 1e-3 and result.max_inconsistency <= 1e-4}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--sweep", action="store_true", help="also tabulate beta x gamma (slow: ~2 min)")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    runs = [run(ALSettings()) for _ in range(args.repeats)]
    summary = {"settings": ALSettings().model_dump(), "f_star": F_STAR, "runs": len(runs),
               **{key: runs[0][key] for key in ("converged", "objective", "relative_error", "max_inconsistency",
                                                "iterations", "evaluations", "meets_target")},
               "median_wall_time_s": statistics.median(r["wall_time_s"] for r in runs)}
    if args.sweep:
        summary["sweep"] = [{"beta": beta, "gamma": gamma, **run(ALSettings(beta=beta, gamma=gamma, max_iterations=60))}
                            for beta, gamma in SWEEP]
    if args.json:
        print(json.dumps(summary, indent=2))
        return
    print(f"AL-ATC, Kim (2001) GP, defaults beta={ALSettings().beta} gamma={ALSettings().gamma} "
          f"w0={ALSettings().initial_weight} v0={ALSettings().initial_multiplier}")
    print(f"  f = {summary['objective']:.5f} (f* = {F_STAR}, rel. error {summary['relative_error']:.1e}), "
          f"max|c| = {summary['max_inconsistency']:.1e}, iterations = {summary['iterations']}, "
          f"evaluations = {summary['evaluations']}, median wall time = {summary['median_wall_time_s']:.2f} s "
          f"over {len(runs)} runs, target met: {summary['meets_target']}")
    for row in summary.get("sweep", []):
        print(f"  beta={row['beta']:<4} gamma={row['gamma']:<5} converged={row['converged']!s:<5} "
              f"f={row['objective']:.5f} err={row['relative_error']:.1e} max|c|={row['max_inconsistency']:.1e} "
              f"it={row['iterations']:<3} wall={row['wall_time_s']:.2f} s")


if __name__ == "__main__":
    main()
