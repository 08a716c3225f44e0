"""Print the calibration table: thesis baseline (FACTS.md) against this simulator, both regen caps.

Run ``python tools/calibration_table.py`` from the plugin directory (uses the shipped tracks).
"""

from __future__ import annotations

from evmdo_lapsim.baseline import baseline_assembly
from evmdo_lapsim.simulator import LapSim

THESIS = [  # (label, getter, thesis value, tolerance %)
    ("acceleration time [s]", lambda e: e.acceleration.time_s, 3.574, 1),
    ("acceleration top speed [km/h]", lambda e: e.acceleration.top_speed_kmh, 109.85, 1),
    ("skid-pad speed [km/h]", lambda e: e.skidpad.speed_kmh, 41.80, 1),
    ("autocross time [s]", lambda e: e.autocross.time_s, 55.55, 3),
    ("endurance average lap [s]", lambda e: e.endurance.average_lap_s, 81.10, 3),
    ("endurance laps completed", lambda e: e.endurance.laps_completed, 16, 0),
    ("endurance net energy [Wh]", lambda e: e.endurance.energy_used_Wh - e.endurance.energy_regenerated_Wh, 6392.3, 5),
    ("endurance energy used [Wh]", lambda e: e.endurance.energy_used_Wh, 10156.50, None),
    ("endurance regenerated [Wh]", lambda e: e.endurance.energy_regenerated_Wh, 3764.18, 5),
    ("endurance drag losses [Wh]", lambda e: e.endurance.drag_losses_Wh, 2383.53, None),
    ("acceleration score", lambda e: e.acceleration.score, 79.47, None),
    ("skid-pad score", lambda e: e.skidpad.score, 59.93, None),
    ("autocross score", lambda e: e.autocross.score, 113.16, None),
    ("endurance score", lambda e: e.endurance.score, 255.85, None),
    ("efficiency score", lambda e: e.efficiency.score, 84.45, None),
]


def main() -> None:
    simulator = LapSim()
    results = {}
    for mode in ("charge_power", "power_limit"):
        assembly = baseline_assembly()
        assembly.chassis = {"regeneration_limit": mode}
        results[mode] = simulator.simulate(assembly)
    print("| quantity | thesis | regen <= charge power | regen <= power limit | target |")
    print("|---|---|---|---|---|")
    for label, getter, thesis, tolerance in THESIS:
        cells = []
        for mode in ("charge_power", "power_limit"):
            value = getter(results[mode].events)
            cells.append(f"{value:.2f} ({100 * (value / thesis - 1):+.1f} %)")
        target = "" if tolerance is None else f"within {tolerance} %"
        print(f"| {label} | {thesis:g} | {cells[0]} | {cells[1]} | {target} |")
    totals = [f"{results[m].total_score:.2f} ({100 * (results[m].total_score / 595.87 - 1):+.1f} %)" for m in ("charge_power", "power_limit")]
    print(f"| total score | 595.87 | {totals[0]} | {totals[1]} | within 1 % |")


if __name__ == "__main__":
    main()
