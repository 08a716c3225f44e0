"""Exact versus NOMAD local optimizer on the thesis's targets (tables 5.7, 5.13), and the thesis designs.

    python benchmarks/bench_geartrain_solvers.py [BUDGET]

Prints one JSON row per target: the thesis design's mass and worst damage under this plugin's
damage model, the exact optimum, and NOMAD's result from the baseline with BUDGET evaluations.
"""

from __future__ import annotations

import json
import sys

from evmdo.contracts import Targets


def main(budget: int = 1000) -> list[dict]:
    from evmdo_geartrain.report import thesis_comparison
    from evmdo_geartrain.subsystem import GeartrainSubsystem

    subsystem = GeartrainSubsystem()
    rows = [row for row in thesis_comparison(subsystem) if row["target"] is not None]
    for row in rows:
        response = subsystem.optimize(Targets(values={"gear_ratio_target": row["target"]}, solver="nomad", budget=budget))
        row.update({"nomad_design": response.design, "nomad_mass_kg": response.outputs["mass_kg"],
                    "nomad_gear_ratio": response.outputs["gear_ratio"], "nomad_feasible": response.feasible,
                    "nomad_evaluations": response.evaluations, "nomad_wall_time_s": response.wall_time_s})
        print(json.dumps(row), flush=True)
    return rows


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 1000)
