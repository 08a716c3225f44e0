"""Aero plugin benchmarks: surrogate load, 1 000 predictions, one design's aero map.

Targets (issue): load <= 2 s, 1 000 predictions <= 0.2 s, map build <= 20 ms. Run with
``python benchmarks/bench_aero.py`` (medians of repeated runs; the load is timed both in a
fresh interpreter and as a rebuild inside a warm one).

The matrices are small (600 training points), so multi-threaded OpenBLAS only adds
synchronisation; on a shared, loaded machine it made every timing several times slower. The
script therefore runs BLAS single-threaded unless OPENBLAS_NUM_THREADS is already set.

Issue 13 (``--against REV``, default the commit before its aero/accumulator work, 72ab83c; ``--against
none`` skips it): the same probes run in subprocesses under REV's interpreter (built once by
``bench_speed.reference_python``) and this tree's, alternating, and print medians and ratios:

- ``map build``: one random design's aero map (surrogate over the grid, then the contract);
- ``evaluation``: one system evaluation of a study at random points, CPU; and ``rest``, the same minus
  the gear trains (``GeartrainSubsystem.solve/evaluate/vehicle_contribution``) and the lap simulation
  (``LapSim.simulate``), which other work owns: what the aero map, the accumulator, the protocol,
  the ATC loop, the contracts and the scoring cost. Goal: rest <= 0.5 ms.

``--lazy`` (also printed after the timings above): a random design's aero share of an evaluation,
its map and the lap simulator's ride-height table, with the eager map and with the lazy one (the
nodes the fixed point reads, nothing more), alternating in one probe. Goal: <= 0.3 ms.
"""

from __future__ import annotations

import argparse
import json
import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # before numpy is imported; see the docstring
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_speed import RANDOM_STUDY_POINTS, STUDY_PROBE_IMPORTS  # noqa: E402

MAP_PROBE = """
import os; os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import json, random, statistics, sys, time
from evmdo_aero.aeromap import build_aero_map
from evmdo_aero.surrogate import AeroSurrogate
surrogate, rng = AeroSurrogate.load(), random.Random(0)
designs = [{name: rng.uniform(-4.0, 4.0) for name in ("alpha_f3_deg", "alpha_r2_deg", "alpha_r3_deg")} for _ in range(int(sys.argv[1]))]
build_aero_map(surrogate, designs[0])
wall, cpu = [], []
for design in designs[1:]:
    w, c = time.perf_counter(), time.process_time()
    build_aero_map(surrogate, design)
    wall.append(time.perf_counter() - w); cpu.append(time.process_time() - c)
print(json.dumps({"wall_ms": 1e3 * statistics.median(wall), "cpu_ms": 1e3 * statistics.median(cpu)}))
"""

EVALUATION_REST_PROBE = STUDY_PROBE_IMPORTS + """
import evmdo_geartrain.subsystem as geartrain, evmdo_lapsim.simulator as lapsim
excluded, depth = [0.0], [0]
def timed(function):
    def wrapper(*args, **kwargs):  # the outermost call of an excluded method only
        depth[0] += 1
        started = time.process_time()
        try:
            return function(*args, **kwargs)
        finally:
            depth[0] -= 1
            if depth[0] == 0:
                excluded[0] += time.process_time() - started
    return wrapper
for owner, names in ((geartrain.GeartrainSubsystem, ("solve", "evaluate", "vehicle_contribution")), (lapsim.LapSim, ("simulate",))):
    for name in names:
        setattr(owner, name, timed(getattr(owner, name)))
""" + RANDOM_STUDY_POINTS + """
cpu, rest = [], []
for point in points[1:]:
    excluded[0] = 0.0
    c = time.process_time()
    coordinator.evaluate(point)
    cpu.append(time.process_time() - c); rest.append(cpu[-1] - excluded[0])
print(json.dumps({"cpu_ms": 1e3 * statistics.median(cpu), "rest_ms": 1e3 * statistics.median(rest)}))
"""

LAZY_PROBE = """
import os; os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import json, random, statistics, sys, time
import numpy as np
from evmdo_aero.aeromap import build_aero_map
from evmdo_aero.surrogate import AeroSurrogate
from evmdo_lapsim.aero import solve_aero_table
from evmdo_lapsim.parameters import chassis_parameters
surrogate, chassis, rng = AeroSurrogate.load(), chassis_parameters(), random.Random(1)
speeds = np.linspace(0.0, 1.05 * 30.514, 34)  # the baseline's table: 1 m/s steps to 105 % of its top speed
designs = [{name: rng.uniform(-4.0, 4.0) for name in ("alpha_f3_deg", "alpha_r2_deg", "alpha_r3_deg")} for _ in range(int(sys.argv[1]))]
for lazy in (False, True):  # compile and warm both
    solve_aero_table(build_aero_map(surrogate, designs[0], lazy=lazy), chassis, speeds, compiled=True)
times = {"eager_ms": [], "lazy_ms": [], "lazy_map_ms": []}
for design in designs[1:]:  # alternating: the same load for both
    for key, lazy in (("eager_ms", False), ("lazy_ms", True)):
        c = time.process_time()
        aero_map = build_aero_map(surrogate, design, lazy=lazy)
        built = time.process_time()
        solve_aero_table(aero_map, chassis, speeds, compiled=True)
        times[key].append(time.process_time() - c)
        if lazy:
            times["lazy_map_ms"].append(built - c)
print(json.dumps({key: 1e3 * statistics.median(values) for key, values in times.items()}))
"""
LAZY_GOAL_MS = 0.3

STUDIES = ("examples/studies/all_events_battery2.yaml", "examples/studies/vehicle_problem.yaml")
REST_GOAL_MS = 0.5

FRESH_LOAD = ("import time; t = time.perf_counter(); from evmdo_aero.surrogate import AeroSurrogate; "
              "AeroSurrogate.load(with_smt={with_smt}); print(time.perf_counter() - t)")


def median_time(function, repeats: int) -> float:
    return timings(function, repeats)[0]


def timings(function, repeats: int) -> tuple[float, float]:
    """(median, best) wall time of ``repeats`` calls; the best shows the cost on an idle machine."""
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        function()
        times.append(time.perf_counter() - started)
    return statistics.median(times), min(times)


def main(repeats: int = 7) -> dict:
    from evmdo_aero.aeromap import build_aero_map
    from evmdo_aero.doe import STANDIN_RANGES, latin_hypercube
    from evmdo_aero.surrogate import PACKAGED_JSON, AeroSurrogate, _load_cached

    def fresh_load(with_smt: bool) -> float:
        code = FRESH_LOAD.format(with_smt=with_smt)
        return statistics.median(float(subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                                                      check=True).stdout) for _ in range(3))

    fresh, fresh_smt = fresh_load(False), fresh_load(True)
    AeroSurrogate.load()  # warm: smt imported

    def rebuild():
        _load_cached.cache_clear()
        AeroSurrogate.load()

    warm = median_time(rebuild, 5)
    surrogate = AeroSurrogate.load()
    points = latin_hypercube(1000, STANDIN_RANGES, seed=0)
    predict, predict_best = timings(lambda: surrogate.predict(points), 3 * repeats)
    design = {"alpha_f3_deg": -1.0, "alpha_r2_deg": 2.0, "alpha_r3_deg": -3.0}
    aero_map = build_aero_map(surrogate, design)
    build, build_best = timings(lambda: build_aero_map(surrogate, design), 10 * repeats)
    shape = (len(aero_map.speed_mps), len(aero_map.ride_height_front_mm), len(aero_map.ride_height_rear_mm))
    holdout = json.loads(PACKAGED_JSON.read_text())["holdout"]["errors"]
    result = {"load_fresh_interpreter_s": fresh, "load_fresh_with_smt_s": fresh_smt, "load_rebuild_warm_s": warm, "predict_1000_s": predict,
              "predict_1000_best_s": predict_best, "map_build_s": build, "map_build_best_s": build_best, "map_shape": shape,
              "holdout_rmse_percent_of_range": {k: 100 * v["rmse_fraction_of_range"] for k, v in holdout.items()},
              "holdout_max_percent_of_range": {k: 100 * v["max_fraction_of_range"] for k, v in holdout.items()}}
    result["load_average"] = os.getloadavg()
    return result


def against(revision: str, repeats: int, calls: int) -> None:
    """Issue 13's rows: REV's interpreter and this one, alternating, medians of ``repeats`` probes each."""
    from pathlib import Path

    from bench_speed import ROOT, probe, reference_python

    old_python, new_python = reference_python(revision), Path(sys.executable)
    old_tree = old_python.parents[2] / "src"
    print(f"\nissue 13: this tree against {revision} ({old_python}); medians of {repeats} alternating probes of {calls} "
          f"calls (random points); load at start {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"| path | {revision} | now | ratio |\n|---|---|---|---|")

    def row(label: str, now: list[float], then: list[float], goal: str = "") -> None:
        new, old = statistics.median(now), statistics.median(then)
        print(f"| {label} | {old:.2f} ms | {new:.2f} ms | {old / new:.1f}x |{goal}")

    now, then = [], []
    for _ in range(repeats):
        then.append(probe(old_python, MAP_PROBE, str(calls)))
        now.append(probe(new_python, MAP_PROBE, str(calls)))
    row("aero map build (wall)", [r["wall_ms"] for r in now], [r["wall_ms"] for r in then])
    row("aero map build (CPU)", [r["cpu_ms"] for r in now], [r["cpu_ms"] for r in then])
    for study in STUDIES:
        now, then = [], []
        for _ in range(repeats):
            then.append(probe(old_python, EVALUATION_REST_PROBE, str(calls), str(old_tree / study), cwd=old_tree))
            now.append(probe(new_python, EVALUATION_REST_PROBE, str(calls), str(ROOT / study), cwd=ROOT))
        name = Path(study).stem
        row(f"{name}: evaluation (CPU)", [r["cpu_ms"] for r in now], [r["cpu_ms"] for r in then])
        rest = statistics.median(r["rest_ms"] for r in now)
        row(f"{name}: rest = evaluation - gear trains - lapsim (CPU)", [r["rest_ms"] for r in now],
            [r["rest_ms"] for r in then], f" goal <= {REST_GOAL_MS} ms: {'met' if rest <= REST_GOAL_MS else 'MISSED'}")
    print(f"load at end {os.getloadavg()[0]:.1f}")


def lazy_rows(repeats: int, calls: int) -> None:
    """Issue 13: a design's aero share of an evaluation, map + ride-height table, eager against lazy, in one probe."""
    from bench_speed import probe

    runs = [probe(Path(sys.executable), LAZY_PROBE, str(calls)) for _ in range(repeats)]
    eager, lazy = (statistics.median(run[key] for run in runs) for key in ("eager_ms", "lazy_ms"))
    built = statistics.median(run["lazy_map_ms"] for run in runs)
    print(f"\nissue 13, lazy aero map: map + ride-height table per random design, CPU, medians of {repeats} probes of "
          f"{calls} designs (eager and lazy alternating); load {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print("| path | eager map | lazy map | ratio |\n|---|---|---|---|")
    print(f"| map + table | {eager:.3f} ms | {lazy:.3f} ms | {eager / lazy:.1f}x | goal <= {LAZY_GOAL_MS} ms: "
          f"{'met' if lazy <= LAZY_GOAL_MS else 'MISSED'}")
    print(f"| of which building the lazy map | | {built:.3f} ms | |")


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--against", default="72ab83c", help="revision to compare with (issue 13), or 'none'")
    parser.add_argument("--repeats", type=int, default=3, help="probe pairs per row")
    parser.add_argument("--calls", type=int, default=60, help="maps or evaluations per probe")
    parser.add_argument("--only-against", action="store_true", help="skip the load/predict/map timings above")
    parser.add_argument("--lazy", action="store_true", help="only the lazy aero map's row (eager against lazy, this tree)")
    arguments = parser.parse_args()
    if arguments.lazy:
        lazy_rows(arguments.repeats, arguments.calls)
        raise SystemExit(0)
    if arguments.only_against:
        against(arguments.against, arguments.repeats, arguments.calls)
        raise SystemExit(0)
    outcome = main()
    print(f"load (fresh interpreter, numpy rebuild):        {outcome['load_fresh_interpreter_s']:.3f} s   target <= 2 s")
    print(f"load (fresh interpreter, smt KRG rebuild):      {outcome['load_fresh_with_smt_s']:.3f} s")
    print(f"load (numpy rebuild in a warm interpreter):     {outcome['load_rebuild_warm_s']:.3f} s")
    print(f"1 000 predictions (3 outputs):                  {1000 * outcome['predict_1000_s']:.1f} ms median, "
          f"{1000 * outcome['predict_1000_best_s']:.1f} ms best  target <= 200 ms")
    print(f"aero map {outcome['map_shape']} for one design:    {1000 * outcome['map_build_s']:.2f} ms median, "
          f"{1000 * outcome['map_build_best_s']:.2f} ms best  target <= 20 ms")
    print(f"machine load average during the run: {outcome['load_average']}, "
          f"OPENBLAS_NUM_THREADS={os.environ['OPENBLAS_NUM_THREADS']}")
    for name in outcome["holdout_rmse_percent_of_range"]:
        print(f"hold-out {name:24s} rms {outcome['holdout_rmse_percent_of_range'][name]:.3f} %  "
              f"max {outcome['holdout_max_percent_of_range'][name]:.3f} % of range  target <= 1 %")
    lazy_rows(arguments.repeats, arguments.calls)
    if arguments.against != "none":
        against(arguments.against, arguments.repeats, arguments.calls)
