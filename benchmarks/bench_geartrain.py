"""Gear-train local optimizer timings, this tree against a reference revision of the plugin, in one run.

Rows (CPU medians, ms; a shared machine makes CPU time less noisy than wall time):
* first call: one optimization in a fresh interpreter (imports timed apart), median of ``--first-runs``;
* new target: 80 random thesis-option targets in 5..20 after a first call, each new to the process
  (median, slowest: the one-off warm-up of the exact search falls on one of them, and the total);
* repeated: the same targets again (the core's response cache);
* gear-train share: per system evaluation of the EVALUATION_PROBE of bench_speed.py (random decoded
  points of examples/studies/all_events_battery2.yaml), the CPU spent in the two gear-train roles'
  ``solve`` and ``evaluate`` (margins included): median, mean and slowest over the points (the
  slowest holds the per-process warm-up, see evmdo_geartrain.warmup);
* ``--warm-up`` (these rows only): the CPU of the one-off warm-up (``GeartrainSubsystem._warm``) in a fresh
  interpreter, with the main job's options (thesis factors, slack 0.5), median of ``--first-runs``: the
  reference, this tree with its on-disk cache empty (cold: computed and written) and then full (warm:
  read), each run in its own empty ``EVMDO_CACHE_DIR``; and the whole process's CPU for the ten calls.

The reference is the plugin's source at ``--reference`` (git archive into a temporary folder, put
first on PYTHONPATH, so the same interpreter and core run both). Run:
    python benchmarks/bench_geartrain.py [--reference 72ab83c] [--first-runs 5] [--points 40] [--warm-up]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tarfile
import tempfile
from io import BytesIO
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_speed import RANDOM_STUDY_POINTS, STUDY_PROBE_IMPORTS  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FIRST_TARGET = 13.947

FIRST_CALL = f"""
import json, time
started = time.perf_counter()
from evmdo.contracts import Targets
from evmdo_geartrain.subsystem import GeartrainSubsystem
imported, cpu = time.perf_counter(), time.process_time()
GeartrainSubsystem().optimize(Targets(values={{"gear_ratio_target": {FIRST_TARGET}}}))
done, cpu = time.perf_counter(), time.process_time() - cpu
print(json.dumps({{"import_ms": 1e3 * (imported - started), "first_call_ms": 1e3 * (done - imported), "first_call_cpu_ms": 1e3 * cpu}}))
"""

IN_PROCESS = f"""
import json, random, statistics, time
from evmdo.contracts import Targets
from evmdo_geartrain.options import GearTrainOptions
from evmdo_geartrain.subsystem import GeartrainSubsystem
subsystem, options = GeartrainSubsystem(), GearTrainOptions.thesis().model_dump()
subsystem.optimize(Targets(values={{"gear_ratio_target": {FIRST_TARGET}}}, options=options))
rng = random.Random(1)
targets = [rng.uniform(5.0, 20.0) for _ in range(80)]
def cpu_ms(target):
    started = time.process_time()
    subsystem.optimize(Targets(values={{"gear_ratio_target": target}}, options=options))
    return 1e3 * (time.process_time() - started)
new = [cpu_ms(t) for t in targets]
repeated = [cpu_ms(t) for t in targets]
print(json.dumps({{"new_target_median_ms": statistics.median(new), "new_target_slowest_ms": max(new),
                   "new_targets_total_ms": sum(new), "repeated_median_ms": statistics.median(repeated)}}))
"""

SHARE = STUDY_PROBE_IMPORTS + """
from evmdo_geartrain.subsystem import GeartrainSubsystem
spent = [0.0]
def timed(method):
    def wrapper(*args, **kwargs):
        started = time.process_time()
        try:
            return method(*args, **kwargs)
        finally:
            spent[0] += time.process_time() - started
    return wrapper
GeartrainSubsystem.solve, GeartrainSubsystem.evaluate = timed(GeartrainSubsystem.solve), timed(GeartrainSubsystem.evaluate)
""" + RANDOM_STUDY_POINTS + """
share, total = [], []
for point in points[1:]:
    spent[0], started = 0.0, time.process_time()
    coordinator.evaluate(point)
    total.append(1e3 * (time.process_time() - started)); share.append(1e3 * spent[0])
print(json.dumps({"geartrain_share_median_ms": statistics.median(share), "geartrain_share_mean_ms": statistics.mean(share),
                  "geartrain_share_slowest_ms": max(share), "evaluation_median_ms": statistics.median(total)}))
"""


WARM_UP = """
import json, time
started = time.process_time()
from evmdo.contracts import Targets
from evmdo_geartrain.options import GearTrainOptions
from evmdo_geartrain.subsystem import WARM_AFTER_CALLS, GeartrainSubsystem
spent, original = [], GeartrainSubsystem._warm
def timed(self, *args):
    cpu = time.process_time()
    original(self, *args)
    spent.append(time.process_time() - cpu)
GeartrainSubsystem._warm = timed
subsystem, options = GeartrainSubsystem(), GearTrainOptions.thesis().model_dump()  # the main job's gear options
for k in range(WARM_AFTER_CALLS + 2):
    subsystem.optimize(Targets(values={"gear_ratio_target": 6.0 + 1.3 * k}, options=options))
print(json.dumps({"warm_up_cpu_ms": 1e3 * max(spent), "process_cpu_ms": 1e3 * (time.process_time() - started)}))
"""


def reference_tree(revision: str, folder: Path) -> Path:
    """The geartrain plugin's package at ``revision``, extracted under ``folder``; the folder to put on PYTHONPATH."""
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", "--format=tar", revision, "plugins/geartrain/evmdo_geartrain"],
                             check=True, capture_output=True).stdout
    with tarfile.open(fileobj=BytesIO(archive)) as tar:
        tar.extractall(folder, filter="data")
    return folder / "plugins" / "geartrain"


def probe(code: str, *args: str, path: Path | None = None, cache: Path | None = None) -> dict:
    env = dict(os.environ)
    if cache is not None:
        env["EVMDO_CACHE_DIR"] = str(cache)
    if path is not None:
        env["PYTHONPATH"] = os.pathsep.join([str(path), env.get("PYTHONPATH", "")])
    done = subprocess.run([sys.executable, "-c", code, *args], capture_output=True, text=True, env=env, cwd=ROOT)
    if done.returncode:
        raise SystemExit(f"probe failed:\n{done.stderr[-2000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def measure(path: Path | None, first_runs: int, points: int) -> dict:
    """Every row for one tree (``path``: the reference plugin's folder, None for this tree)."""
    firsts = [probe(FIRST_CALL, path=path) for _ in range(first_runs)]
    return {
        "first_call_cpu_median_ms": statistics.median(r["first_call_cpu_ms"] for r in firsts),
        "first_call_wall_median_ms": statistics.median(r["first_call_ms"] for r in firsts),
        **probe(IN_PROCESS, path=path),
        **probe(SHARE, str(points + 1), "examples/studies/all_events_battery2.yaml", path=path),
    }


def measure_warm_up(reference: Path, runs: int, folder: Path) -> dict[str, dict[str, float]]:
    """The warm-up rows, alternating the reference, this tree cold and this tree warm, ``runs`` times."""
    samples: dict[str, list[dict]] = {"reference": [], "cold": [], "warm": []}
    for run in range(runs):
        cache = folder / f"cache{run}"
        samples["reference"].append(probe(WARM_UP, path=reference, cache=cache / "reference"))
        samples["cold"].append(probe(WARM_UP, cache=cache))
        samples["warm"].append(probe(WARM_UP, cache=cache))
    return {name: {key: statistics.median(r[key] for r in rows) for key in rows[0]} for name, rows in samples.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--reference", default="72ab83c", help="git revision of the plugin to compare against")
    parser.add_argument("--first-runs", type=int, default=5, help="fresh interpreters for the first-call median")
    parser.add_argument("--points", type=int, default=40, help="random system points for the gear-train share")
    parser.add_argument("--warm-up", action="store_true", help="only the warm-up rows: reference, cold cache, warm cache")
    args = parser.parse_args()
    if args.warm_up:
        with tempfile.TemporaryDirectory() as folder:
            rows = measure_warm_up(reference_tree(args.reference, Path(folder)), args.first_runs, Path(folder))
        print(f"load average: {os.getloadavg()[0]:.2f} (1 min); CPU medians of {args.first_runs} fresh interpreters each")
        print(f"{'row':22s} {args.reference:>12s} {'now, cold':>10s} {'now, warm':>10s} {'ratio warm':>11s}")
        for key in rows["reference"]:
            before, cold, warm = rows["reference"][key], rows["cold"][key], rows["warm"][key]
            print(f"{key:22s} {before:12.1f} {cold:10.1f} {warm:10.1f} {before / warm:11.1f}")
        print(json.dumps({"reference": args.reference, **rows}))
        return
    with tempfile.TemporaryDirectory() as folder:
        reference = measure(reference_tree(args.reference, Path(folder)), args.first_runs, args.points)
    now = measure(None, args.first_runs, args.points)
    print(f"load average: {os.getloadavg()[0]:.2f} (1 min)")
    print(f"{'row':34s} {args.reference:>12s} {'now':>10s} {'ratio':>7s}")
    for key in now:
        print(f"{key:34s} {reference[key]:12.2f} {now[key]:10.2f} {reference[key] / now[key]:7.2f}")
    print(json.dumps({"reference": args.reference, "before": reference, "now": now}))


if __name__ == "__main__":
    main()
