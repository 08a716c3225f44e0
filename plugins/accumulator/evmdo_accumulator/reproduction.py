"""Reproduction of the thesis's accumulator tables 5.3, 5.4 and 5.14 (data/thesis_tables.yaml)."""

from __future__ import annotations

import yaml

from .cells import DATA_DIRECTORY
from .design_space import VARIABLE_NAMES

#: Half a unit of the last printed digit: a reproduced value must round to the printed one.
PRINTED_HALF_UNIT = {"energy_density_Wh_per_in3": 0.005, "voltage_V": 0.5, "discharge_power_W": 0.5,
                     "charge_power_W": 0.5, "energy_Wh": 0.5, "mass_kg": 0.005}


def thesis_tables() -> dict[str, list[dict]]:
    """The printed rows by table, each with ``design`` as a mapping and the printed outputs."""
    raw = yaml.safe_load((DATA_DIRECTORY / "thesis_tables.yaml").read_text())
    return {table: [{**row, "design": dict(zip(VARIABLE_NAMES, row["design"]))} for row in rows]
            for table, rows in raw.items()}


def residuals(subsystem) -> list[dict]:
    """Model minus printed value for every printed output of every row."""
    rows = []
    for table, printed_rows in thesis_tables().items():
        for printed in printed_rows:
            outputs = subsystem.evaluate(printed["design"]).outputs
            rows.append({"table": table, "design": printed["design"],
                         "residual": {name: outputs[name] - value for name, value in printed.items() if name != "design"}})
    return rows
