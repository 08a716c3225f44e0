"""System-level throughput: evaluations per second of a chapter-5 study, 1 worker against 2.

    python benchmarks/bench_study.py [STUDY.yaml] [--points N]
    python benchmarks/bench_study.py [STUDY.yaml] --machinery [--cost-ms 3] [--budget 1500] [--against TREE]
    python benchmarks/bench_study.py [SWEEP.yaml] --member [--budget 400]

Evaluates the same N random points of the study's vehicle problem in process, then in the
studies' isolated pool with one forked worker (the isolation's cost) and with two, and prints
the median time per evaluation and the speed-up. Subsystem response caches are cleared between
passes so both passes do the same work.

``--machinery`` measures the study's own machinery (NOMAD, the pool, the journal and recorder,
the baseline and the final best) around a synthetic evaluation that burns ``--cost-ms`` of CPU
and returns the start point's real evaluation with an analytic objective: whole ``run_single``
runs on 1 and 2 workers, alternating, in fresh processes, and the 2-worker speed-up. With
``--against TREE`` the same runs use ``TREE/core``'s evmdo (e.g. a worktree of main) in the same
invocation, for before/after ratios.

``--member`` runs one member study of a sweep (the relaxed sweep's first design) as the sweep runs
it, evaluating in its own process and, alternating, through one forked worker (as before), and
prints wall time, the CPU time of all its processes, and each way's best score (the same).
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")  # as the evmdo CLI does

import argparse  # noqa: E402
import json  # noqa: E402
import random  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

from evmdo.plugins import get_plugin_manager  # noqa: E402
from evmdo.study.config import load_study  # noqa: E402
from evmdo.study.parallel import IsolatedPool  # noqa: E402
from evmdo.study.problem import build_problem  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def random_points(coordinator, count: int, seed: int = 0) -> list[dict]:
    rng = random.Random(seed)
    lower, upper, _ = coordinator.bounds()
    return [coordinator.decode([rng.uniform(lo, hi) for lo, hi in zip(lower, upper)]) for _ in range(count)]


class InProcess:
    """The reference: every evaluation in this process, one after the other."""

    def __init__(self, function):
        self.function = function

    def map(self, items):
        return [self.function(item) for item in items]


def time_pass(executor, points) -> float:
    started = time.perf_counter()
    results = executor.map(points)
    elapsed = time.perf_counter() - started
    failures = [r.error for r in results if r.error]
    if failures:
        raise SystemExit(f"{len(failures)} evaluations failed, first: {failures[0]}")
    return elapsed


MACHINERY_PROBE = """
import os; os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import dataclasses, json, math, sys, time
from evmdo.plugins import get_plugin_manager
from evmdo.study import runner
from evmdo.study.config import load_study
study, budget, workers, cost_ms, run_dir = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]), sys.argv[5]
config, baseline = load_study(study, [f"budget={budget}"])
real_build = runner.build_problem
def build(*args, **kwargs):
    coordinator = real_build(*args, **kwargs)
    template = coordinator.evaluate({**coordinator.constants, **runner.start_point(config)})  # a real row's size
    lower, upper, _ = coordinator.bounds()
    names = [v.name for v in coordinator.variables]
    def synthetic(x):
        until = time.process_time() + cost_ms / 1e3
        while time.process_time() < until:  # the model's CPU cost
            pass
        u = [(float(x[n]) - lo) / (hi - lo) for n, lo, hi in zip(names, lower, upper)]
        f = sum((v - 0.3) ** 2 for v in u) + 0.1 * sum(math.sin(5 * v) for v in u)
        constraints = dict(template.constraints)
        constraints[next(iter(constraints))] = u[0] + u[1] - 1.5
        return dataclasses.replace(template, x={**coordinator.constants, **x}, objective=f - 600, constraints=constraints)
    coordinator.evaluate = synthetic
    return coordinator
runner.build_problem = build
manager = get_plugin_manager()
started, cpu = time.perf_counter(), time.process_time()
outcome = runner.run_single(config, baseline, manager, run_dir, workers=workers, progress=False)
print(json.dumps({"wall_s": time.perf_counter() - started, "main_cpu_s": time.process_time() - cpu,
                  "evaluations": outcome.evaluations}))
"""


MEMBER_PROBE = """
import os; os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import json, resource, sys, time
from evmdo.plugins import get_plugin_manager
from evmdo.study import runner
from evmdo.study.config import load_study
from evmdo.study.outcome import evaluate_baseline
study, budget, in_process, run_dir = sys.argv[1], int(sys.argv[2]), sys.argv[3] == "1", sys.argv[4]
config, baseline_path = load_study(study, [f"budget={budget}"])
member = config.model_copy(update={"sweep": None, "workers": 1})
manager = get_plugin_manager()
scored = evaluate_baseline(member, baseline_path, manager, with_result=True)  # as the sweep does, before its members
started, cpu = time.perf_counter(), time.process_time()
options = {"in_process": True} if in_process else {}  # a tree without the option runs its forked worker
outcome = runner.run_single(member, baseline_path, manager, run_dir, workers=1, progress=False, scored_baseline=scored,
                            fixed={config.sweep.role: config.sweep.designs[0]}, **options)
children = resource.getrusage(resource.RUSAGE_CHILDREN)
print(json.dumps({"wall_s": time.perf_counter() - started, "main_cpu_s": time.process_time() - cpu,
                  "children_cpu_s": children.ru_utime + children.ru_stime, "evaluations": outcome.evaluations,
                  "best": outcome.best["objective_score"] if outcome.best else None}))
"""


def member(study: str, budget: int, repeats: int) -> None:
    """One member study of a sweep (its first design), as the sweep runs it: evaluating in its own process
    against evaluating through one forked worker, alternating in fresh processes."""
    runs: dict[bool, list[dict]] = {False: [], True: []}
    for _ in range(repeats):
        for in_process in (False, True):
            with tempfile.TemporaryDirectory() as run_dir:
                done = subprocess.run([sys.executable, "-c", MEMBER_PROBE, study, str(budget), str(int(in_process)),
                                       str(Path(run_dir) / "run")], capture_output=True, text=True)
            if done.returncode:
                raise SystemExit(f"member probe failed:\n{done.stderr[-2000:]}")
            runs[in_process].append(json.loads(done.stdout.strip().splitlines()[-1]))
    print(f"sweep member, {Path(study).stem} (first design): budget {budget}, medians of {repeats}; "
          f"load at end {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print("| member evaluates | wall | CPU, all processes | ms per evaluation | best |\n|---|---|---|---|---|")
    for in_process, label in ((False, "in a forked worker"), (True, "in its own process")):
        wall = statistics.median(r["wall_s"] for r in runs[in_process])
        cpu = statistics.median(r["main_cpu_s"] + r["children_cpu_s"] for r in runs[in_process])
        bests = sorted({r["best"] for r in runs[in_process]})
        print(f"| {label} | {wall:.2f} s | {cpu:.2f} s | {1e3 * wall / runs[in_process][0]['evaluations']:.2f} | {bests} |")


def machinery(study: str, budget: int, cost_ms: float, repeats: int, against: str | None) -> None:
    trees = {"this tree": None, **({f"against {against}": str(Path(against) / "core")} if against else {})}
    runs: dict[tuple[str, int], list[dict]] = {(tree, w): [] for tree in trees for w in (1, 2)}
    def study_of(core: str | None) -> str:
        """The other checkout's own study file when it has one (its evmdo may not know this one's keys)."""
        theirs = Path(core).parent / Path(study).resolve().relative_to(ROOT) if core else None
        return str(theirs) if theirs is not None and theirs.is_file() else study

    for _ in range(repeats):
        for tree, core in trees.items():
            for workers in (1, 2):
                env = {**os.environ, **({"PYTHONPATH": core} if core else {})}
                with tempfile.TemporaryDirectory() as run_dir:
                    done = subprocess.run([sys.executable, "-c", MACHINERY_PROBE, study_of(core), str(budget), str(workers),
                                           str(cost_ms), str(Path(run_dir) / "run")], capture_output=True, text=True, env=env)
                if done.returncode:
                    raise SystemExit(f"machinery probe failed ({tree}):\n{done.stderr[-2000:]}")
                runs[tree, workers].append(json.loads(done.stdout.strip().splitlines()[-1]))
    print(f"study machinery, {Path(study).stem}: budget {budget}, synthetic evaluation of {cost_ms:g} ms CPU, "
          f"medians of {repeats}; load at end {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print("| tree | 1 worker | 2 workers | speed-up | main CPU (2 workers) | ms per evaluation (2 workers) |\n|---|---|---|---|---|---|")
    for tree in trees:
        one, two = (statistics.median(r["wall_s"] for r in runs[tree, w]) for w in (1, 2))
        cpu = statistics.median(r["main_cpu_s"] for r in runs[tree, 2])
        evaluations = runs[tree, 2][0]["evaluations"]
        print(f"| {tree} | {one:.2f} s | {two:.2f} s | {one / two:.2f}x | {cpu:.2f} s | {1e3 * two / evaluations:.2f} |")


def main() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("study", nargs="?", default=str(ROOT / "examples/studies/all_events_battery2.yaml"))
    parser.add_argument("--points", type=int, default=80)
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--machinery", action="store_true", help="the study machinery around a synthetic evaluation")
    parser.add_argument("--cost-ms", type=float, default=3.0, help="CPU per synthetic evaluation (--machinery)")
    parser.add_argument("--budget", type=int, default=1500, help="evaluations per run (--machinery)")
    parser.add_argument("--against", help="another checkout whose core/ to measure in the same invocation (--machinery)")
    parser.add_argument("--member", action="store_true",
                        help="one member study of a sweep (default all_events_relaxed.yaml, --budget 400): in its own "
                             "process against through a forked worker")
    args = parser.parse_args()
    if args.member:
        study = args.study if args.study != parser.get_default("study") else str(ROOT / "examples/studies/all_events_relaxed.yaml")
        member(study, args.budget if args.budget != parser.get_default("budget") else 400, args.repeats)
        return
    if args.machinery:
        machinery(args.study, args.budget, args.cost_ms, args.repeats, args.against)
        return
    config, _ = load_study(args.study)
    manager = get_plugin_manager()
    points = random_points(build_problem(config, manager), args.points)
    serial, isolated, parallel = [], [], []
    for _ in range(args.repeats):
        coordinator = build_problem(config, manager)  # fresh caches
        serial.append(time_pass(InProcess(coordinator.evaluate), points))
        for workers, times in ((1, isolated), (2, parallel)):
            coordinator = build_problem(config, manager)
            pool = IsolatedPool(coordinator.evaluate, workers)
            pool.map(points[:workers])  # the workers' first calls outside the timing
            times.append(time_pass(pool, points))
            pool.close()
    one, alone, two = statistics.median(serial), statistics.median(isolated), statistics.median(parallel)
    print(f"study {config.name}: {args.points} evaluations, median of {args.repeats}")
    print(f"  in process: {one:.2f} s  -> {args.points / one:.1f} evaluations/s ({1000 * one / args.points:.1f} ms each)")
    print(f"  1 worker  : {alone:.2f} s  -> {args.points / alone:.1f} evaluations/s (isolation costs "
          f"{1000 * (alone - one) / args.points:+.1f} ms each)")
    print(f"  2 workers : {two:.2f} s  -> {args.points / two:.1f} evaluations/s")
    print(f"  speed-up : {one / two:.2f}x")


if __name__ == "__main__":
    main()
