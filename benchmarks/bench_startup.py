"""The main process's serial costs: command start-up, plugin discovery and a study's fixed cost, against a reference.

    python benchmarks/bench_startup.py [--reference REV] [--repeats N] [--full]

Rows, each run in a subprocess under this tree's interpreter and the reference's (built once by
``bench_speed.reference_python``), alternating, medians of ``--repeats``; CPU is the child's user +
system time (its children's included):

- ``evmdo plugins``: discovery with every plugin loaded;
- ``import evmdo_lapsim.simulator``: the lap simulator plugin's import;
- ``study --budget 8 --report``: the main job (``examples/studies/all_events_battery2.yaml``, 2 workers)
  cut to 8 evaluations: start-up, baseline, workers, and the report; what is left of the main job
  once its loop is taken out;
- with ``--full``, the main job itself (1 323 evaluations, ``--report``).

Bytecode is written and kept (``PYTHONDONTWRITEBYTECODE`` is dropped for the children), and one
run of each row per tree is discarded first, so neither tree compiles its modules in a timed run.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_speed import ROOT, reference_python  # noqa: E402

STUDY = "examples/studies/all_events_battery2.yaml"
ENVIRONMENT = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}


def timed(command: list[str], cwd: Path) -> tuple[float, float]:
    """(wall, CPU) seconds of one subprocess."""
    before = os.times()
    started = time.perf_counter()
    done = subprocess.run(command, cwd=cwd, capture_output=True, text=True, env=ENVIRONMENT)
    wall = time.perf_counter() - started
    after = os.times()
    if done.returncode:
        raise SystemExit(f"{' '.join(command)} failed in {cwd}:\n{done.stderr[-2000:]}")
    return wall, (after.children_user - before.children_user) + (after.children_system - before.children_system)


def commands(python: Path, run_dir: str) -> dict[str, list[str]]:
    evmdo = str(python.parent / "evmdo")
    study = [evmdo, "study", STUDY, "--workers", "2", "--run-dir", run_dir, "--overwrite", "--no-progress", "--report"]
    return {"evmdo plugins": [str(python), "-m", "evmdo.cli.main", "plugins"],
            "import evmdo_lapsim.simulator": [str(python), "-c", "import evmdo_lapsim.simulator"],
            "study --budget 8 --report": [*study, "--budget", "8"],
            "study --report (main job)": study}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", default="main")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--full", action="store_true", help="also the main job itself")
    args = parser.parse_args()
    old_python, new_python = reference_python(args.reference), Path(sys.executable)
    trees = {"reference": (old_python, old_python.parents[2] / "src"), "now": (new_python, ROOT)}
    rows = ["evmdo plugins", "import evmdo_lapsim.simulator", "study --budget 8 --report"]
    rows += ["study --report (main job)"] if args.full else []
    print(f"reference {args.reference}; medians of {args.repeats} alternating runs; load at start "
          f"{os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"| path | {args.reference} wall | now wall | ratio | {args.reference} CPU | now CPU |\n|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as scratch:
        for name in rows:
            results: dict[str, list[tuple[float, float]]] = {"reference": [], "now": []}
            for repeat in range(args.repeats + 1):
                for label, (python, tree) in trees.items():
                    measured = timed(commands(python, str(Path(scratch) / label))[name], tree)
                    if repeat:  # the first of each is discarded (bytecode, page cache)
                        results[label].append(measured)
            (old_wall, old_cpu), (new_wall, new_cpu) = (
                (statistics.median(w for w, _ in results[k]), statistics.median(c for _, c in results[k])) for k in trees)
            print(f"| {name} | {old_wall:.2f} s | {new_wall:.2f} s | {old_wall / new_wall:.2f}x | {old_cpu:.2f} s | "
                  f"{new_cpu:.2f} s |", flush=True)
    print(f"load at end {os.getloadavg()[0]:.1f}")


if __name__ == "__main__":
    main()
