"""The thesis baseline through the whole stack (every plugin, the core's assembly, the CLI).

`evmdo lapsim examples/baseline.yaml --json` must reproduce the thesis baseline within the
lapsim issue's calibration targets (FACTS.md, tables 5.5, 5.8, 5.9). The command runs in this process,
with the installed plugins (its output is the claim; the process boundary, only JSON on stdout and one
error line from a real process, is tests/test_cli.py's and test_lapsim_competition.py's).
"""

import json
from pathlib import Path

import pytest

from evmdo_test_support.in_process import run_in_process

BASELINE = Path(__file__).resolve().parents[1] / "examples" / "baseline.yaml"


@pytest.fixture(scope="module")
def result():
    code, out, err = run_in_process("lapsim", str(BASELINE), "--json")
    assert code == 0, err
    return json.loads(out)


def test_track_independent_events_within_one_percent(result):
    events = result["events"]
    assert events["acceleration"]["time_s"] == pytest.approx(3.574, rel=0.01)
    assert events["acceleration"]["top_speed_kmh"] == pytest.approx(109.85, rel=0.01)
    assert events["skidpad"]["speed_kmh"] == pytest.approx(41.80, rel=0.01)


def test_lap_times_on_the_stand_in_tracks_within_three_percent(result):
    assert result["events"]["autocross"]["time_s"] == pytest.approx(55.55, rel=0.03)
    assert result["events"]["endurance"]["average_lap_s"] == pytest.approx(81.10, rel=0.03)


def test_endurance_finishes_with_regeneration_within_the_power_limit(result):
    # The stand-in lap is a proxy of the real 2016 Lincoln lap (plugins/lapsim/CALIBRATION.md): net
    # energy within 5 % of table 5.9's 6 392 Wh, as on the real course (test_validation_lincoln.py).
    endurance = result["events"]["endurance"]
    assert endurance["laps_completed"] == 16 and endurance["energy_remaining_Wh"] > 0
    assert endurance["energy_regenerated_Wh"] <= 74000.0 * endurance["time_s"] / 3600.0
    assert endurance["energy_used_Wh"] - endurance["energy_regenerated_Wh"] == pytest.approx(6392.3, rel=0.05)


def test_total_within_three_and_a_half_percent(result):
    # Endurance points saturate at 275 below the scoring reference lap: the stand-in's 2.5 % shorter
    # average lap is worth about 19 points over the thesis's 255.85; the other events together agree
    # within 2 % (the aero plugin's map costs skid-pad and autocross about a point each).
    events = result["events"]
    assert result["total_score"] == pytest.approx(595.87, rel=0.035)
    assert result["total_score"] - events["endurance"]["score"] == pytest.approx(595.87 - 255.85, rel=0.02)
    assert set(events) == {"acceleration", "skidpad", "autocross", "endurance", "efficiency"}
