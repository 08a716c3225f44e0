"""Gear-train local optimizer timings: first call, cold call (new target) and repeated call (cache).

Targets: at most 100 ms per cold call and 1 ms per repeated call. Run:
    python benchmarks/bench_geartrain.py
"""

from __future__ import annotations

import json
import statistics
import time

from evmdo.contracts import Targets


def _time(call) -> float:
    started = time.perf_counter()
    call()
    return time.perf_counter() - started


def main() -> dict:
    from evmdo_geartrain.subsystem import GeartrainSubsystem

    subsystem = GeartrainSubsystem()
    first_s = _time(lambda: subsystem.optimize(Targets(values={"gear_ratio_target": 13.947})))
    # new, unrelated targets spread over the range the system explores (nothing memoised nearby)
    spread = [5.0 + 0.71 * k for k in range(24)]
    cold = [_time(lambda t=t: subsystem.optimize(Targets(values={"gear_ratio_target": t}))) for t in spread]
    # nearby targets, as the system optimizer sends them: new responses, reused face-width roots
    nearby = [_time(lambda t=t: subsystem.optimize(Targets(values={"gear_ratio_target": t})))
              for t in (13.947 + 0.013 * k for k in range(1, 25))]
    repeated = [_time(lambda t=t: subsystem.optimize(Targets(values={"gear_ratio_target": t}))) for t in spread * 4]
    result = {
        "first_call_ms": 1e3 * first_s,
        "cold_new_target_median_ms": 1e3 * statistics.median(cold),
        "cold_new_target_max_ms": 1e3 * max(cold),
        "nearby_target_median_ms": 1e3 * statistics.median(nearby),
        "repeated_call_median_ms": 1e3 * statistics.median(repeated),
        "targets_ms": {"cold": 100.0, "repeated": 1.0},
    }
    return result


if __name__ == "__main__":
    print(json.dumps(main(), indent=1))
