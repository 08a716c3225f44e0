"""Benchmark: the lap simulation's share of a study's system evaluation, against a reference tree, one invocation.

    python benchmarks/bench_lapsim_evaluation.py [--reference REV] [--evaluations N] [--repeats R]

Evaluates random points of ``examples/studies/all_events_battery2.yaml`` (the EVALUATION_PROBE
of ``bench_speed.py``) with ``LapSim.simulate`` timed from inside (its vehicle tables, the five
events, results and loads: everything the lap simulator does for one evaluation), in this tree
and in the reference (default v0.1.0; ``bench_speed.reference_python`` builds its venv once),
alternating subprocesses, and prints medians of wall and CPU time per evaluation and the ratio.
Issue 13's goal for the lap simulation's share: <= 2 ms.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_speed import RANDOM_STUDY_POINTS, ROOT, STUDY_PROBE_IMPORTS, probe, reference_python  # noqa: E402

SHARE_PROBE = STUDY_PROBE_IMPORTS + """
from evmdo_lapsim import simulator as lapsim
spent = []
original = lapsim.LapSim.simulate
def timed(self, *args, **kwargs):
    wall, cpu = time.perf_counter(), time.process_time()
    try:
        return original(self, *args, **kwargs)
    finally:
        spent.append((time.perf_counter() - wall, time.process_time() - cpu))
lapsim.LapSim.simulate = timed
""" + RANDOM_STUDY_POINTS + """
lap_wall, lap_cpu, evaluation_wall = [], [], []
for point in points[1:]:
    before, started = len(spent), time.perf_counter()
    coordinator.evaluate(point)
    evaluation_wall.append(time.perf_counter() - started)
    lap_wall.append(sum(w for w, _ in spent[before:])); lap_cpu.append(sum(c for _, c in spent[before:]))
print(json.dumps({"lap_wall_ms": 1e3 * statistics.median(lap_wall), "lap_cpu_ms": 1e3 * statistics.median(lap_cpu),
                  "evaluation_wall_ms": 1e3 * statistics.median(evaluation_wall),
                  "calls_per_evaluation": (len(spent) - 1) / (len(points) - 1)}))
"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", default="v0.1.0")
    parser.add_argument("--evaluations", type=int, default=60)
    parser.add_argument("--repeats", type=int, default=3, help="subprocess pairs (medians over them)")
    args = parser.parse_args()
    old_python = reference_python(args.reference)
    old_tree = old_python.parents[2] / "src"
    study = "examples/studies/all_events_battery2.yaml"
    now, then = [], []
    for _ in range(args.repeats):
        then.append(probe(old_python, SHARE_PROBE, str(args.evaluations), str(old_tree / study), cwd=old_tree))
        now.append(probe(Path(sys.executable), SHARE_PROBE, str(args.evaluations), str(ROOT / study), cwd=ROOT))
    print(f"reference {args.reference}; {args.evaluations} random points x {args.repeats} alternating runs; "
          f"load at end {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"| per evaluation (median) | {args.reference} | now | ratio |\n|---|---|---|---|")
    for key, label in (("lap_wall_ms", "lap simulation (LapSim.simulate), wall"), ("lap_cpu_ms", "the same, CPU"),
                       ("evaluation_wall_ms", "whole system evaluation, wall")):
        old, new = statistics.median(r[key] for r in then), statistics.median(r[key] for r in now)
        print(f"| {label} | {old:.2f} ms | {new:.2f} ms | {old / new:.1f}x |")
    print(f"LapSim.simulate calls per evaluation: {now[0]['calls_per_evaluation']:.2f} (reference "
          f"{then[0]['calls_per_evaluation']:.2f})")


if __name__ == "__main__":
    main()
