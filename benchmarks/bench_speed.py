"""Issue 13's speed table: this tree against v0.1.0, measured in one invocation.

    python benchmarks/bench_speed.py [--rows lapsim,evaluation,study,sweep,chapter5,tests,startup] [--repeats N] [--reference REV]

The reference (default the tag ``v0.1.0``, commit a9f5fea) is exported with ``git archive`` and
installed once into a cached virtual environment (``$EVMDO_BENCH_CACHE``, default
``/tmp/evmdo-bench``). Every row runs the same probe, in a subprocess, under both interpreters,
alternating, and prints medians and the ratio (absolute times on a shared machine are noisy;
the ratio is what to read). Rows:

- ``lapsim``: the five events of the baseline, vehicle tables rebuilt per call, endurance at 0.5 m;
- ``evaluation``: one system evaluation of a study (subsystems + lapsim + scoring), 1 worker;
- ``study``: ``evmdo study examples/studies/all_events_battery2.yaml --workers 2 --report`` wall time
  (what ``bash scripts/main.sh`` runs after its install);
- ``sweep``: the relaxed sweep (``all_events_relaxed.yaml``, 50 members x 400 evaluations, 2 workers),
  REDUCED to its first ``--sweep-members`` and half as many members, extrapolated per member beyond
  the sweep's fixed cost to the 50 (printed so);
- ``chapter5``: ``examples/reproduce_chapter5.py --skip-relaxed`` at ``--chapter5-budget-scale`` of the
  budgets and at the 20-evaluation floor, extrapolated per evaluation beyond the per-study cost to the
  full budgets, plus the sweep row's 50-member estimate (printed so);
- ``tests``: ``python -m pytest -q`` in each tree (``bash scripts/test.sh`` minus its install; the
  reference venv gets its ``[test]`` extra once);
- ``startup``: ``evmdo plugins`` and ``evmdo study --help`` (as ``python -m evmdo.cli.main``), wall
  and CPU (the child's user + system time), ``--repeats`` x 3 alternating pairs each.

Rows run in the order given; the default is the three fast rows.

The compiled kernel's first call in a fresh process (cache warm) and its compile time (cache
cold) are printed separately.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PLUGINS = ("aero", "accumulator", "geartrain", "lapsim")
GOALS_MS = {"lapsim": 2.0, "evaluation": 3.0, "study": 6000.0, "sweep": 90_000.0, "chapter5": 300_000.0,
            "tests": 60_000.0, "startup": 500.0}
STARTUP_COMMANDS = (("plugins",), ("study", "--help"))
SWEEP_MEMBERS = 50

LAPSIM_PROBE = """
import json, statistics, sys, time
from evmdo_lapsim.baseline import baseline_assembly
from evmdo_lapsim.simulator import LapSim
simulator, assembly = LapSim(), baseline_assembly()
started = time.perf_counter(); simulator.simulate(assembly); first = time.perf_counter() - started
wall, cpu = [], []
for _ in range(int(sys.argv[1])):
    w, c = time.perf_counter(), time.process_time()
    simulator.simulate(assembly)
    wall.append(time.perf_counter() - w); cpu.append(time.process_time() - c)
print(json.dumps({"wall_ms": 1e3 * statistics.median(wall), "cpu_ms": 1e3 * statistics.median(cpu), "first_s": first}))
"""

#: What every per-evaluation probe starts with (this file's and bench_aero / bench_geartrain /
#: bench_lapsim_evaluation's): the imports, then ``argv[1]`` random decoded points of the study
#: ``argv[2]``, seed 0, the first evaluated once to warm up. Plain code, so it runs in any tree.
STUDY_PROBE_IMPORTS = """
import os; os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import json, random, statistics, sys, time
from evmdo.plugins import get_plugin_manager
from evmdo.study.config import load_study
from evmdo.study.problem import build_problem
"""
RANDOM_STUDY_POINTS = """
config, _ = load_study(sys.argv[2])
coordinator = build_problem(config, get_plugin_manager())
rng = random.Random(0)
lower, upper, _ = coordinator.bounds()
points = [coordinator.decode([rng.uniform(lo, hi) for lo, hi in zip(lower, upper)]) for _ in range(int(sys.argv[1]))]
coordinator.evaluate(points[0])
"""

EVALUATION_PROBE = STUDY_PROBE_IMPORTS + RANDOM_STUDY_POINTS + """
wall, cpu = [], []
for point in points[1:]:
    w, c = time.perf_counter(), time.process_time()
    coordinator.evaluate(point)
    wall.append(time.perf_counter() - w); cpu.append(time.process_time() - c)
print(json.dumps({"wall_ms": 1e3 * statistics.median(wall), "cpu_ms": 1e3 * statistics.median(cpu)}))
"""


def reference_python(revision: str) -> Path:
    """The reference tree's interpreter, building its venv once (git archive + pip install)."""
    cache = Path(os.environ.get("EVMDO_BENCH_CACHE", "/tmp/evmdo-bench")) / revision
    python = cache / "venv" / "bin" / "python"
    if python.exists() and (cache / "installed").exists():
        return python
    source = cache / "src"
    source.mkdir(parents=True, exist_ok=True)
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", revision], check=True, capture_output=True).stdout
    subprocess.run(["tar", "-x", "-C", str(source)], input=archive, check=True)
    subprocess.run([sys.executable, "-m", "venv", str(cache / "venv")], check=True)
    # editable, as its scripts/install.sh does: v0.1.0 reads data files that its wheel does not package
    packages = [item for path in [source, *(source / "plugins" / name for name in PLUGINS)] for item in ("-e", str(path))]
    print(f"installing {revision} into {cache / 'venv'} ...", file=sys.stderr)
    subprocess.run([str(python), "-m", "pip", "install", "--quiet", *packages], check=True)
    (cache / "installed").write_text(revision)
    return python


def probe(python: Path, code: str, *args: str, env: dict | None = None, cwd: Path | None = None) -> dict:
    done = subprocess.run([str(python), "-c", code, *args], capture_output=True, text=True, env=env, cwd=cwd)
    if done.returncode:
        raise SystemExit(f"probe failed under {python}:\n{done.stderr[-2000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def study_seconds(python: Path, tree: Path, workers: int, study: str = "examples/studies/all_events_battery2.yaml") -> float:
    return study_run(python, tree, workers, study)[0]


def study_run(python: Path, tree: Path, workers: int, study: str = "examples/studies/all_events_battery2.yaml") -> tuple[float, float]:
    """(wall, CPU) seconds of ``evmdo study STUDY --report``; CPU is the study's processes' user + system time."""
    evmdo = python.parent / "evmdo"
    with tempfile.TemporaryDirectory() as run_dir:
        before = os.times()
        started = time.perf_counter()
        done = subprocess.run([str(evmdo), "study", study, "--workers", str(workers),
                               "--run-dir", run_dir, "--no-progress", "--report", "--json"], cwd=tree, capture_output=True, text=True)
        elapsed = time.perf_counter() - started
        after = os.times()
    if done.returncode:
        raise SystemExit(f"study failed under {python}:\n{done.stderr[-2000:]}")
    return elapsed, (after.children_user - before.children_user) + (after.children_system - before.children_system)


def reduced_sweep(tree: Path, members: int, folder: Path) -> str:
    """The relaxed sweep cut to its first ``members`` designs, written into ``folder`` (a temporary one, not
    examples/studies, where a test run at the same time would collect it); the file names it gives relative
    to its own folder (the study it extends, its reference) are made absolute so they still name the same files."""
    import yaml

    studies = tree / "examples" / "studies"
    document = yaml.safe_load((studies / "all_events_relaxed.yaml").read_text())
    sweep = document["sweep"]
    sweep["designs"] = sweep["designs"][:members]
    if sweep.get("labels"):
        sweep["labels"] = sweep["labels"][:members]
    document["extends"] = str((studies / document["extends"]).resolve())
    if isinstance(document.get("reference"), dict) and "path" in document["reference"]:
        document["reference"]["path"] = str((studies / document["reference"]["path"]).resolve())
    path = folder / f"bench_relaxed_{members}.yaml"
    path.write_text(yaml.safe_dump(document, sort_keys=False))
    return str(path)


def sweep_seconds(python: Path, tree: Path, members: int) -> float:
    """The whole sweep's wall time on 2 workers, from reduced sweeps of ``members // 2`` and ``members`` members.

    A sweep's fixed cost (process start-up, imports, plugin discovery) is paid once, not per
    member: the time per member is the difference of the two reduced sweeps, and the whole
    sweep the larger one plus the members it lacks at that rate. (Scaling the reduced sweep's
    whole time per member, as this row did before, counted the fixed cost 50 / members times.)
    """
    smaller = max(1, members // 2)
    times = {}
    with tempfile.TemporaryDirectory(prefix="evmdo-bench-sweep-") as folder:
        for count in (smaller, members):
            times[count] = study_seconds(python, tree, 2, reduced_sweep(tree, count, Path(folder)))
    per_member = max(0.0, times[members] - times[smaller]) / (members - smaller)
    return times[members] + per_member * (SWEEP_MEMBERS - members)


def _chapter5_run(python: Path, tree: Path, scale: float) -> tuple[float, int]:
    """Wall time and evaluations of ``reproduce_chapter5.py --skip-relaxed`` at ``scale`` of the budgets."""
    with tempfile.TemporaryDirectory() as runs:
        started = time.perf_counter()
        done = subprocess.run([str(python), "examples/reproduce_chapter5.py", "--runs", runs, "--budget-scale", str(scale),
                               "--skip-relaxed"], cwd=tree, capture_output=True, text=True)
        elapsed = time.perf_counter() - started
    if done.returncode:
        raise SystemExit(f"chapter 5 failed under {python}:\n{done.stderr[-2000:]}")
    evaluations = sum(int(m) for m in re.findall(r"<!-- .*?: (\d+) evaluations", done.stdout))
    return elapsed, evaluations


def chapter5_budget(tree: Path) -> int:
    """Evaluations of every chapter-5 study (not the relaxed sweep) at its full budget."""
    from evmdo.study.config import load_study

    names = [f"{event}_battery{b}" for event in ("acceleration", "skidpad", "autocross", "endurance", "efficiency",
                                                "all_events") for b in (1, 2)]
    return sum(load_study(tree / "examples" / "studies" / f"{name}.yaml")[0].budget for name in names)


def chapter5_seconds(python: Path, tree: Path, scale: float) -> float:
    """``reproduce_chapter5.py --skip-relaxed`` at full budgets, from runs at ``scale`` and at the 20-evaluation minimum.

    Time = per-study fixed cost (baseline, problem, report) + evaluations x cost per evaluation:
    the two runs give both, and the full budgets' evaluations give the estimate. (Dividing the
    scaled run's whole time by ``scale``, as this row did before, multiplied the fixed costs too.)
    """
    floor_time, floor_evaluations = _chapter5_run(python, tree, 0.0)
    scaled_time, scaled_evaluations = _chapter5_run(python, tree, scale)
    per_evaluation = max(0.0, scaled_time - floor_time) / max(1, scaled_evaluations - floor_evaluations)
    return floor_time + per_evaluation * (chapter5_budget(ROOT) - floor_evaluations)  # the same budgets for both trees


def tests_seconds(python: Path, tree: Path) -> float:
    if subprocess.run([str(python), "-c", "import pytest, evmdo_atc_benchmark"], capture_output=True).returncode:
        # the test extra and the test-only ATC plugins, as the tree's scripts/install.sh --tests installs them
        extras = ["-e", str(tree / "tests" / "atc_benchmark")] if (tree / "tests" / "atc_benchmark").is_dir() else []
        subprocess.run([str(python), "-m", "pip", "install", "--quiet", "-e", f"{tree}[test]", *extras], check=True)
    # as each tree's scripts/test.sh runs it: one worker per core where the tree has pytest-xdist
    parallel = ["-n", "auto", "--dist", "loadfile"] if "pytest-xdist" in (tree / "pyproject.toml").read_text() else []
    if (tree / "tests" / "evmdo_test_support" / "scheduling.py").exists():  # the longest files first, as test.sh asks
        parallel += ["-p", "evmdo_test_support.scheduling"]
    started = time.perf_counter()
    environment = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}  # bytecode kept, as test.sh keeps it
    done = subprocess.run([str(python), "-m", "pytest", "-q", "-x", *parallel], cwd=tree, capture_output=True, text=True,
                          env=environment)
    elapsed = time.perf_counter() - started
    if done.returncode:
        raise SystemExit(f"tests failed under {python}:\n{done.stdout[-2000:]}")
    return elapsed


def startup_ms(python: Path, words: tuple[str, ...]) -> tuple[float, float]:
    """(wall, CPU) of one ``evmdo WORDS`` process in ms; CPU is the child's user + system time."""
    before = os.times()
    started = time.perf_counter()
    subprocess.run([str(python), "-m", "evmdo.cli.main", *words], capture_output=True, check=True)
    wall = time.perf_counter() - started
    after = os.times()
    return 1e3 * wall, 1e3 * ((after.children_user - before.children_user) + (after.children_system - before.children_system))


def row(name: str, now: list[float], then: list[float], note: str = "") -> None:
    new, old = statistics.median(now), statistics.median(then)
    goal = GOALS_MS.get(name.split()[0]) if name.split()[-1] != "CPU" else None
    met = "" if goal is None else ("yes" if new <= goal else "no")
    seconds = goal is not None and goal >= 1000 or new >= 1000
    show = (lambda ms: f"{ms / 1e3:.1f} s") if seconds else (lambda ms: f"{ms:.2f} ms")
    print(f"| {name}{note} | {show(old)} | {show(new)} | {old / new:.1f}x | {'' if goal is None else show(goal)} | {met} |",
          flush=True)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", default="lapsim,evaluation,study")
    parser.add_argument("--repeats", type=int, default=3, help="subprocess pairs per row (medians over them)")
    parser.add_argument("--calls", type=int, default=40, help="simulations or evaluations per probe")
    parser.add_argument("--reference", default="v0.1.0")
    parser.add_argument("--sweep-members", type=int, default=4, help="members of the reduced relaxed sweep")
    parser.add_argument("--chapter5-budget-scale", type=float, default=0.2)
    args = parser.parse_args()
    rows = args.rows.split(",")
    old_python, new_python = reference_python(args.reference), Path(sys.executable)
    old_tree = old_python.parents[2] / "src"
    study_file = str(ROOT / "examples/studies/all_events_battery2.yaml")
    old_study = str(old_tree / "examples/studies/all_events_battery2.yaml")
    print(f"reference {args.reference} ({old_python}); medians of {args.repeats} alternating runs; CPU = process time; "
          f"load at start {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"| path | {args.reference} | now | ratio | goal | met |\n|---|---|---|---|---|---|")  # the column names the reference
    if "lapsim" in rows:
        now, then = [], []
        for _ in range(args.repeats):
            then.append(probe(old_python, LAPSIM_PROBE, str(args.calls)))
            now.append(probe(new_python, LAPSIM_PROBE, str(args.calls)))
        row("lapsim", [r["wall_ms"] for r in now], [r["wall_ms"] for r in then])
        row("lapsim CPU", [r["cpu_ms"] for r in now], [r["cpu_ms"] for r in then])
        cold = tempfile.mkdtemp(prefix="numba-cold-")
        compile_run = probe(new_python, LAPSIM_PROBE, "1", env={**os.environ, "NUMBA_CACHE_DIR": cold})
        print(f"kernel first call in a fresh process: {statistics.median(r['first_s'] for r in now):.2f} s with the cache warm, "
              f"{compile_run['first_s']:.1f} s compiling (cache cold); {args.reference} first call "
              f"{statistics.median(r['first_s'] for r in then):.2f} s")
    if "evaluation" in rows:
        now, then = [], []
        for _ in range(args.repeats):
            then.append(probe(old_python, EVALUATION_PROBE, str(args.calls), old_study, cwd=old_tree))
            now.append(probe(new_python, EVALUATION_PROBE, str(args.calls), study_file, cwd=ROOT))
        row("evaluation", [r["wall_ms"] for r in now], [r["wall_ms"] for r in then])
        row("evaluation CPU", [r["cpu_ms"] for r in now], [r["cpu_ms"] for r in then])
    if "study" in rows:
        now, then = [], []
        for _ in range(args.repeats):
            then.append(study_run(old_python, old_tree, 2))
            now.append(study_run(new_python, ROOT, 2))
        row("study", [1e3 * wall for wall, _ in now], [1e3 * wall for wall, _ in then])
        row("study CPU", [1e3 * cpu for _, cpu in now], [1e3 * cpu for _, cpu in then])
    if "sweep" in rows:  # long: one pair
        then, now = [1e3 * sweep_seconds(old_python, old_tree, args.sweep_members)], [1e3 * sweep_seconds(new_python, ROOT, args.sweep_members)]
        row("sweep", now, then, f" (first {args.sweep_members // 2} and {args.sweep_members} of {SWEEP_MEMBERS} members, "
            "extrapolated per member beyond the fixed cost)")
        sweep_estimate = (then[0], now[0])
    if "chapter5" in rows:
        scale = args.chapter5_budget_scale
        then, now = [1e3 * chapter5_seconds(old_python, old_tree, scale)], [1e3 * chapter5_seconds(new_python, ROOT, scale)]
        if "sweep" in rows:
            then, now = [then[0] + sweep_estimate[0]], [now[0] + sweep_estimate[1]]
        row("chapter5", now, then, f" (budgets x {scale:g} and x 0, extrapolated per evaluation beyond the per-study cost"
            + ("; + the sweep row's estimate)" if "sweep" in rows else "; relaxed sweep NOT included: add the sweep row)"))
    if "tests" in rows:
        then, now = [1e3 * tests_seconds(old_python, old_tree)], [1e3 * tests_seconds(new_python, ROOT)]
        row("tests", now, then, " (pytest after install)")
    if "startup" in rows:
        for words in STARTUP_COMMANDS:
            now, then = [], []
            for _ in range(3 * args.repeats):
                then.append(startup_ms(old_python, words))
                now.append(startup_ms(new_python, words))
            label = f"startup `evmdo {' '.join(words)}`"
            row(label, [wall for wall, _ in now], [wall for wall, _ in then])
            row(f"{label} CPU", [cpu for _, cpu in now], [cpu for _, cpu in then])


if __name__ == "__main__":
    main()
