"""Tables 5.2, 5.7 and 5.13: every printed design's gear ratio (0.01) and axle mass (0.01 kg)."""

import pytest

from evmdo_geartrain.report import DESIGN_KEYS, thesis_designs
from evmdo_geartrain.subsystem import GeartrainSubsystem

DESIGNS = thesis_designs()


@pytest.fixture(scope="module")
def subsystem():
    return GeartrainSubsystem()


@pytest.mark.parametrize("printed", DESIGNS, ids=[d["name"] for d in DESIGNS])
def test_printed_ratio_and_mass_reproduced(subsystem, printed):
    evaluation = subsystem.evaluate({k: printed[k] for k in DESIGN_KEYS})
    assert evaluation.outputs["gear_ratio"] == pytest.approx(printed["gear_ratio"], abs=0.005 + 1e-9)
    assert evaluation.outputs["mass_kg"] == pytest.approx(printed["mass_kg"], abs=0.005 + 1e-9)


@pytest.mark.parametrize("printed", DESIGNS, ids=[d["name"] for d in DESIGNS])
def test_printed_designs_meet_every_geometric_rule(subsystem, printed):
    evaluation = subsystem.evaluate({k: printed[k] for k in DESIGN_KEYS})
    geometric = {k: g for k, g in evaluation.constraints.items() if "damage" not in k}
    # The thesis rounds face widths to 0.01 in, so 8/24 = 0.3333 in prints as 0.33: allow that rounding.
    violated = {k: g for k, g in geometric.items() if g > (0.0034 if k.startswith("fw") else 0.0)}
    assert not violated
    assert evaluation.outputs["outer_diameter_in"] <= 5.5


def test_baseline_values(subsystem):
    evaluation = subsystem.evaluate(subsystem.spec.baseline_design)
    assert evaluation.outputs["gear_ratio"] == pytest.approx(53 * 90 / (18 * 19))
    assert evaluation.outputs["mass_kg"] == pytest.approx(4.87, abs=0.005)
    assert evaluation.outputs["outer_diameter_in"] == pytest.approx(5.0 + 2 * 3.445 / 18)


@pytest.mark.parametrize("printed", DESIGNS, ids=[d["name"] for d in DESIGNS])
def test_printed_designs_are_durable(subsystem, printed):
    evaluation = subsystem.evaluate({k: printed[k] for k in DESIGN_KEYS})
    damages = evaluation.outputs["bending_damage_pct"] + evaluation.outputs["surface_damage_pct"]
    assert max(damages) <= 100.0
