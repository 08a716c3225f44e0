"""Gear-train local optimizer timings: first call, cold call (new target) and repeated call (cache).

Targets: at most 100 ms per cold call, the first call of a process included, and 1 ms per
repeated call. The first call is measured in fresh interpreters (subprocesses, imports not
counted: they are timed separately), median of ``--first-runs``; its CPU time is given too,
because on a shared machine it is less noisy than the wall time. Run:
    python benchmarks/bench_geartrain.py [--first-runs 9]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time

FIRST_TARGET = 13.947

# Run in a fresh interpreter: import, then time one optimization (nothing built or cached yet).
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


def _time(call) -> float:
    started = time.perf_counter()
    call()
    return time.perf_counter() - started


def first_calls(runs: int) -> list[dict]:
    """Import and first-call times of ``runs`` fresh interpreters."""
    results = []
    for _ in range(runs):
        output = subprocess.run([sys.executable, "-c", FIRST_CALL], capture_output=True, text=True, check=True).stdout
        results.append(json.loads(output.strip().splitlines()[-1]))
    return results


def in_process() -> dict:
    """Cold, nearby and repeated calls after a first call in this process."""
    from evmdo.contracts import Targets
    from evmdo_geartrain.subsystem import GeartrainSubsystem

    subsystem = GeartrainSubsystem()
    subsystem.optimize(Targets(values={"gear_ratio_target": FIRST_TARGET}))
    # new, unrelated targets spread over the range the system explores (nothing memoised nearby)
    spread = [5.0 + 0.71 * k for k in range(24)]
    cold = [_time(lambda t=t: subsystem.optimize(Targets(values={"gear_ratio_target": t}))) for t in spread]
    # nearby targets, as the system optimizer sends them: new responses, reused face-width roots
    nearby = [_time(lambda t=t: subsystem.optimize(Targets(values={"gear_ratio_target": t})))
              for t in (FIRST_TARGET + 0.013 * k for k in range(1, 25))]
    repeated = [_time(lambda t=t: subsystem.optimize(Targets(values={"gear_ratio_target": t}))) for t in spread * 4]
    return {
        "cold_new_target_median_ms": 1e3 * statistics.median(cold),
        "cold_new_target_max_ms": 1e3 * max(cold),
        "nearby_target_median_ms": 1e3 * statistics.median(nearby),
        "repeated_call_median_ms": 1e3 * statistics.median(repeated),
    }


def main(first_runs: int = 9) -> dict:
    firsts = first_calls(first_runs)
    first_ms = [r["first_call_ms"] for r in firsts]
    result = {
        "first_call_fresh_process_median_ms": statistics.median(first_ms),
        "first_call_fresh_process_max_ms": max(first_ms),
        "first_call_fresh_process_cpu_median_ms": statistics.median(r["first_call_cpu_ms"] for r in firsts),
        "first_call_runs": first_runs,
        "import_median_ms": statistics.median(r["import_ms"] for r in firsts),
        **in_process(),
        "targets_ms": {"first_and_cold": 100.0, "repeated": 1.0},
    }
    return result


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--first-runs", type=int, default=9, help="fresh interpreters for the first-call median")
    print(json.dumps(main(parser.parse_args().first_runs), indent=1))
