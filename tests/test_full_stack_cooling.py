"""The example cooling department through the whole stack: its drag, mass and power reach the
car, and a study couples its heat target to the endurance losses of the car it is part of.

The commands run in this process, with the installed plugins (the process boundary is
tests/test_full_stack_baseline.py's and tests/test_cli.py's)."""

import json
from pathlib import Path

import pytest

from evmdo_test_support.in_process import run_in_process

pytest.importorskip("evmdo_cooling", reason="the example department is installed by scripts/install.sh")

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def lapsim(vehicle: str) -> dict:
    code, out, err = run_in_process("lapsim", str(EXAMPLES / vehicle), "--json")
    assert code == 0, err
    assert "ignores" not in err, err  # the lapsim applies everything the radiator contributes
    return json.loads(out)


@pytest.fixture(scope="module")
def pair():
    return lapsim("baseline.yaml"), lapsim("cooling_vehicle.yaml")


def test_the_radiator_costs_the_car_drag_time_and_energy(pair):
    baseline, cooled = (result["events"]["endurance"] for result in pair)
    assert cooled["drag_losses_Wh"] > baseline["drag_losses_Wh"]
    assert cooled["time_s"] > baseline["time_s"]
    assert cooled["auxiliary_energy_Wh"] > 0.0 == baseline["auxiliary_energy_Wh"]
    assert cooled["energy_used_Wh"] > baseline["energy_used_Wh"] + cooled["auxiliary_energy_Wh"] * 0.9
    assert pair[1]["total_score"] < pair[0]["total_score"]


def test_the_lapsim_publishes_the_losses_the_radiator_must_reject(pair):
    loads = pair[1]["loads"]["endurance"]
    # mean motor + inverter losses over the endurance: 6.1 kW on the stand-in lap, 6.3 kW on the real
    # 2016 Lincoln lap it is a proxy of (plugins/lapsim/CALIBRATION.md)
    assert 4000.0 < loads["losses_W"] < 8000.0
    assert loads["losses_W"] == pytest.approx(loads["motor_losses_W"] + loads["inverter_losses_W"])


def test_the_cooling_study_converges_its_coupled_target_and_reports_the_radiator(tmp_path):
    run = tmp_path / "run"
    code, out, err = run_in_process("study", str(EXAMPLES / "studies" / "all_events_cooling.yaml"), "--set", "budget=4",
                                    "--workers", "1", "--run-dir", str(run), "--json")
    assert code == 0, err
    best = json.loads(out)["best"]
    coupling = best["coupling"]
    assert coupling["converged"]
    target = coupling["values"]["simulation.endurance.losses_W"]
    assert coupling["outputs"]["simulation.endurance.losses_W"] == pytest.approx(target, rel=1e-3)
    radiator = best["subsystems"]["cooling"]
    assert radiator["feasible"] and radiator["outputs"]["heat_rejection_W"] >= target
    code, _, err = run_in_process("report", str(run))
    assert code == 0, err
    text = (run / "report.md").read_text()
    assert "**cooling** (feasible)" in text and "heat_rejection_W" in text
    assert "## Coupled targets" in text and "cooling.heat_target_W" in text
