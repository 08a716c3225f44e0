"""Segment rules (FSAE 2025 EV.5.1.2), non-cell mass, and the certified optimum under them against brute force."""

import functools
from pathlib import Path

import numpy as np
import pytest
import yaml

from evmdo.contracts import Targets
from evmdo.errors import InputError
from evmdo_accumulator.reproduction import thesis_tables
from evmdo_accumulator.subsystem import AccumulatorSubsystem

SUBSYSTEM = AccumulatorSubsystem()
DATA = Path(__file__).resolve().parents[1] / "evmdo_accumulator" / "data"
THESIS_TARGETS = {"voltage_target_V": 600.0, "energy_target_Wh": 6394.0, "min_charge_power_W": 31968.0}
TABLE_5_4_DESIGN_1 = {"cell": "TP6000", "n_parallel": 2, "n_bundles_width": 7, "n_bundles_length": 5,
                      "n_modules_width": 1, "n_modules_length": 4}


@functools.cache  # built by the first test that needs it, not at collection (in every xdist worker)
def independent_space():
    """Every design's outputs and segment figures, written afresh from cells.yaml (no plugin module used)."""
    cells = yaml.safe_load((DATA / "cells.yaml").read_text())["cells"]
    names = list(cells)
    grids = np.meshgrid(np.arange(len(names)), np.arange(2, 7), np.arange(1, 25), np.arange(1, 25),
                        np.arange(1, 7), np.arange(1, 7), indexing="ij")
    k, p, bw, bl, mw, ml = (g.ravel().astype(float) for g in grids)
    col = {f: np.array([cells[n][f] for n in names])[k.astype(int)] for f in next(iter(cells.values())) if f not in ("manufacturer", "assumed")}
    series = bw * bl * mw * ml
    length = ml * (bl * (p * col["thickness_in"] + col["bundle_gap_in"]) + col["module_end_in"])
    width = mw * (bw * col["cell_width_in"] + col["module_side_in"])
    energy = col["capacity_Ah"] * p * col["nominal_voltage_V"] * series
    return {
        "index": k, "p": p, "bw": bw, "bl": bl, "mw": mw, "ml": ml, "names": names,
        "voltage": 4.2 * series, "energy": energy, "discharge": col["discharge_current_A"] * p * 4.2 * series,
        "charge": col["charge_current_A"] * p * col["nominal_voltage_V"] * series, "length": length, "width": width,
        "height": col["pack_height_in"], "density": energy / (length * width * col["pack_height_in"]),
        "segment_voltage": 4.2 * bw * bl, "segment_energy_MJ": 4.2 * bw * bl * col["capacity_Ah"] * p * 3600 / 1e6,
        "module_cells": p * bw * bl, "cell_kg": col["mass_g"] / 1000.0,
    }


def brute_force(values, rules=True, non_cell=(0.0, 0.0), slack_V=15.0, max_length=24.0, max_width=15.0):
    s, eps = independent_space(), 1e-9
    ok = ((s["length"] <= max_length + eps) & (s["width"] <= max_width + eps) & (s["height"] <= 9.0)
          & (s["discharge"] >= 80000 - eps) & (s["bw"] * s["mw"] <= 36) & (s["bl"] * s["ml"] <= 48)
          & (np.abs(s["voltage"] - values["voltage_target_V"]) <= slack_V + eps)
          & (np.abs(s["energy"] - values["energy_target_Wh"]) <= 100.0 + eps)
          & (s["charge"] >= values["min_charge_power_W"] - eps))
    if rules:
        segment_mass = s["module_cells"] * (s["cell_kg"] + non_cell[1]) + non_cell[0]
        ok &= (s["segment_voltage"] <= 120 + eps) & (s["segment_energy_MJ"] <= 6 + eps) & (segment_mass <= 12 + eps)
    return float(s["density"][ok].max()) if ok.any() else None


# the thesis's targets, every electrical design of table 5.14 as a target (charge power 10 % under
# its own), and two no design meets
CASES = [(600.0, 6394.0, 31968.0), (600.0, 6216.0, 0.0), (600.0, 12000.0, 0.0), (800.0, 6394.0, 0.0)] + [
    (row["voltage_V"], row["energy_Wh"], 0.9 * row["charge_power_W"]) for row in thesis_tables()["table_5_14"]]
OPTION_SETS = {
    "fsae_2025": ({}, dict(rules=True)),
    "none": ({"rules": "none"}, dict(rules=False)),
    "fsae_2025 with non-cell mass": ({"include_non_cell_mass": True, "non_cell_mass_per_module_kg": 2.0,
                                      "non_cell_mass_per_cell_kg": 0.02}, dict(rules=True, non_cell=(2.0, 0.02))),
    "fsae_2025 relaxed": ({"voltage_slack_V": 100, "max_length_in": 28.8, "max_width_in": 18.0},
                          dict(rules=True, slack_V=100.0, max_length=28.8, max_width=18.0)),
}


@pytest.mark.parametrize("name", OPTION_SETS)
def test_certified_optimum_equals_brute_force_under_the_rules(name):
    options, brute = OPTION_SETS[name]
    found, infeasible = 0, 0
    for voltage, energy, charge in CASES:
        values = {"voltage_target_V": voltage, "energy_target_Wh": energy, "min_charge_power_W": charge}
        expected = brute_force(values, **brute)
        response = SUBSYSTEM.optimize(Targets(values=values, options=options))
        if expected is None:
            infeasible += 1
            assert not response.feasible, values
        else:
            found += 1
            assert response.feasible, (values, response.constraint_violations)
            assert response.outputs["energy_density_Wh_per_in3"] == pytest.approx(expected, rel=1e-12), values
    assert found >= 3 and infeasible >= 2, (found, infeasible)  # both outcomes are exercised


def test_default_optimum_at_the_thesis_targets_keeps_every_segment_within_the_limits():
    response = SUBSYSTEM.optimize(Targets(values=THESIS_TARGETS))
    out = response.outputs
    assert response.feasible
    assert out["segment_voltage_V"] < 120.0 and out["segment_energy_MJ"] <= 6.0 and out["segment_mass_kg"] <= 12.0
    assert out["segment_count"] * out["segment_voltage_V"] == pytest.approx(out["voltage_V"])
    thesis = SUBSYSTEM.optimize(Targets(values=THESIS_TARGETS, options={"rules": "none"}))
    assert thesis.outputs["segment_count"] == 1 and thesis.outputs["segment_voltage_V"] == pytest.approx(604.8)
    assert thesis.outputs["energy_density_Wh_per_in3"] > out["energy_density_Wh_per_in3"]


def test_segment_energy_is_max_voltage_times_nominal_capacity():
    out = SUBSYSTEM.evaluate(SUBSYSTEM.spec.baseline_design).outputs  # 24 bundles of 2 x 6 Ah per module
    assert out["segment_voltage_V"] == pytest.approx(24 * 4.2)
    assert out["segment_energy_MJ"] == pytest.approx(24 * 4.2 * 12.0 * 3600 / 1e6)
    assert out["segment_mass_kg"] == pytest.approx(48 * 0.16846)


def test_table_5_4_design_1_breaks_the_segment_voltage_limit():
    evaluation = SUBSYSTEM.evaluate(TABLE_5_4_DESIGN_1)
    assert evaluation.outputs["segment_voltage_V"] == pytest.approx(147.0)
    assert evaluation.constraints["segment_voltage_V"] == pytest.approx(27.0)
    assert SUBSYSTEM.evaluate(TABLE_5_4_DESIGN_1, options=SUBSYSTEM.parse_options({"rules": "none"})).feasible


def test_non_cell_mass_adds_per_module_and_per_cell():
    base = SUBSYSTEM.evaluate(SUBSYSTEM.spec.baseline_design).outputs
    heavy = SUBSYSTEM.evaluate(SUBSYSTEM.spec.baseline_design, options=SUBSYSTEM.parse_options({"include_non_cell_mass": True})).outputs
    estimates = yaml.safe_load((DATA / "non_cell_mass.yaml").read_text())
    assert heavy["cell_mass_kg"] == pytest.approx(base["mass_kg"])
    assert heavy["mass_kg"] - base["mass_kg"] == pytest.approx(6 * estimates["per_module_kg"] + 288 * estimates["per_cell_kg"])
    assert estimates["per_module_kg"] == pytest.approx(sum(estimates["per_module_breakdown_kg"].values()))
    assert estimates["per_cell_kg"] == pytest.approx(sum(estimates["per_cell_breakdown_kg"].values()))


@pytest.mark.parametrize("options, key", [({"rules": "fsae_1999"}, "rules"),
                                          ({"non_cell_mass_per_module_kg": -1.0}, "non_cell_mass_per_module_kg"),
                                          ({"non_cell_mass_per_cell_kg": -0.01}, "non_cell_mass_per_cell_kg")])
def test_bad_rule_options_name_the_key(options, key):
    with pytest.raises(InputError, match=key):
        SUBSYSTEM.optimize(Targets(values=THESIS_TARGETS, options=options))
    with pytest.raises(InputError, match=key):
        SUBSYSTEM.parse_options(options)


def test_margins_are_declared_with_the_rule_limits():
    margins = {o.name: o.margin for o in SUBSYSTEM.spec.outputs if o.margin is not None}
    assert {name: m.threshold for name, m in margins.items()} == {
        "segment_voltage_V": 120.0, "segment_energy_MJ": 6.0, "segment_mass_kg": 12.0, "voltage_V": 600.0}
    assert all(m.sense == "at_most" and "Formula SAE Rules 2025" in m.source for m in margins.values())
    assert "EV.5.1.2" in margins["segment_voltage_V"].source and "EV.3.3.2" in margins["voltage_V"].source
