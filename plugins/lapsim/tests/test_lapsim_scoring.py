"""Scoring, eq. 3.1-3.6: the thesis's table 5.5 baseline scores from their times, table 5.10's efficiency."""

from __future__ import annotations

import pytest

from evmdo_lapsim import scoring


def test_table_5_5_baseline_scores_from_their_times():
    assert scoring.acceleration_score(3.574) == pytest.approx(79.47, abs=0.02)
    assert scoring.skidpad_score(4.938) == pytest.approx(59.93, abs=0.05)
    assert scoring.autocross_score(55.55) == pytest.approx(113.16, abs=0.05)  # time printed to 0.01 s
    assert scoring.endurance_score(1297.6, 16, 16) == pytest.approx(255.85, abs=0.05)


def test_baseline_efficiency_score():
    co2 = scoring.co2_per_lap_kg(6392.3 / 16)
    assert scoring.efficiency_score(81.10, co2) == pytest.approx(84.45, abs=0.05)


def test_table_5_10_efficiency_score_is_reproduced():
    """Efficiency-optimal design: used 3 638.82 Wh, regenerated 1 326.58 Wh, 98.17 s laps -> 97.99."""
    co2 = scoring.co2_per_lap_kg((3638.82 - 1326.58) / 16)
    assert scoring.efficiency_score(98.17, co2) == pytest.approx(97.99, abs=0.05)


def test_minimum_efficiency_factor_matches_the_rules_thresholds():
    reference = scoring.references().efficiency
    eta = scoring.efficiency_factor(reference.t_avg_max_ratio * reference.t_avg_min_s, reference.co2_max_kg_per_lap)
    assert eta == pytest.approx(reference.efficiency_factor_min, abs=5e-4)


def test_scores_stay_in_their_ranges():
    assert scoring.acceleration_score(1.0) == pytest.approx(100.0)
    assert scoring.acceleration_score(100.0) == pytest.approx(4.5)
    assert scoring.skidpad_score(4.747) == pytest.approx(75.0)
    assert scoring.autocross_score(53.832) == pytest.approx(125.0)
    assert scoring.endurance_score(1266.80, 16, 16) == pytest.approx(275.0)
    assert scoring.efficiency_score(200.0, 0.2) == 0.0
    assert scoring.efficiency_score(80.0, 0.9) == 0.0


def test_unfinished_endurance_scores_one_point_per_lap():
    assert scoring.endurance_score(900.0, 11, 16) == 11.0
