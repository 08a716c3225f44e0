"""S-N curves, Miner's rule and the spectrum reader."""

import json

import numpy as np
import pytest

from evmdo.contracts import MotorLoadSpectrum
from evmdo.errors import InputError
from evmdo_geartrain.fatigue import load_material, material_names, miner_damage_pct
from evmdo_geartrain.model import analyse, design_arrays
from evmdo_geartrain.options import GearTrainOptions
from evmdo_geartrain.spectrum import read_spectrum, representative_bins

BASELINE = {"dp1": 18, "dp2": 18, "n1": 18, "n2": 53, "n3": 19, "n4": 90, "fw1_in": 0.45, "fw2_in": 1.2, "ring_output": True}
LIGHT = {"dp1": 24, "dp2": 24, "n1": 21, "n2": 54, "n3": 18, "n4": 93, "fw1_in": 0.33, "fw2_in": 0.55, "ring_output": False}


@pytest.mark.parametrize("name", material_names())
def test_life_curves_are_continuous_at_the_knee_and_invert(name):
    steel = load_material(name)
    for curve in (steel.bending_life, steel.surface_life):
        below, above = curve.factor(curve.knee_cycles * (1 - 1e-9)), curve.factor(curve.knee_cycles)
        assert below == pytest.approx(above, rel=2e-3)
        for cycles in (1e4, 1e6, 1e8, 1e10):
            assert 1.0 / curve.inverse_cycles_to_failure(curve.factor(cycles)) == pytest.approx(cycles, rel=1e-6)


def test_unknown_material_is_a_clear_error():
    with pytest.raises(InputError, match="unobtainium"):
        load_material("unobtainium")


def test_miner_adds_cycles_and_keeps_flanks_apart():
    masks = np.array([[1.0, 0.0], [1.0, 0.0], [0.0, 1.0]])
    life = np.array([1e-6, 1e-6, 1e-6])
    assert miner_damage_pct(np.array([1e5, 1e5, 1e5]), life, masks) == pytest.approx(20.0)
    assert miner_damage_pct(np.array([1e5, 1e5, 3e5]), life, masks) == pytest.approx(30.0)


def _spectrum_file(tmp_path, torque_Nm, seconds, name="spectrum.json"):
    spectrum = MotorLoadSpectrum(torque_edges_Nm=[0.0, torque_Nm], speed_edges_rpm=[9000.0, 11000.0],
                                 time_s=[[seconds]], event="autocross", source="test")
    path = tmp_path / name
    path.write_text(spectrum.model_dump_json())
    return str(path)


def _damage(design, **options):
    outputs, _ = analyse(design_arrays(design), GearTrainOptions(**options))
    return np.concatenate([outputs["bending_damage_pct"][0], outputs["surface_damage_pct"][0]])


def test_any_spectrum_file_loads_and_damage_is_linear_in_time(tmp_path):
    one = _damage(LIGHT, spectrum_path=_spectrum_file(tmp_path, 21.0, 3600.0, "a.json"))
    two = _damage(LIGHT, spectrum_path=_spectrum_file(tmp_path, 21.0, 7200.0, "b.json"))
    assert np.all(one > 0)
    assert two == pytest.approx(2 * one)


def test_damage_rises_steeply_with_torque(tmp_path):
    low = _damage(LIGHT, spectrum_path=_spectrum_file(tmp_path, 15.0, 3600.0, "c.json"))
    high = _damage(LIGHT, spectrum_path=_spectrum_file(tmp_path, 21.0, 3600.0, "d.json"))
    assert np.all(high > 10 * low)


def test_weaker_steel_and_narrower_faces_do_more_damage():
    default = _damage(LIGHT)
    assert np.all(_damage(LIGHT, material="AISI4340_through_hardened_300HB_grade2") > default)
    narrower = _damage({**LIGHT, "fw1_in": 0.3, "fw2_in": 0.5})
    assert np.all(narrower[[0, 1, 4]] > default[[0, 1, 4]]) and np.all(narrower[[2, 3, 5]] > default[[2, 3, 5]])


def test_baseline_is_durable():
    assert np.all(_damage(BASELINE) <= 100.0)


def test_bad_spectrum_files_name_the_file(tmp_path):
    missing = tmp_path / "nowhere.json"
    with pytest.raises(InputError, match="nowhere.json"):
        read_spectrum(missing)
    broken = tmp_path / "broken.json"
    broken.write_text(json.dumps({"torque_edges_Nm": [0, 1], "speed_edges_rpm": [0, 1], "time_s": [[1, 2]], "event": "x"}))
    with pytest.raises(InputError, match="broken.json"):
        read_spectrum(broken)


def test_representative_torque_is_the_bin_edge_farthest_from_zero():
    spectrum = MotorLoadSpectrum(torque_edges_Nm=[-10.0, -5.0, 0.0, 5.0, 10.0], speed_edges_rpm=[0.0, 1000.0],
                                 time_s=[[1.0], [1.0], [1.0], [1.0]], event="autocross")
    bins = representative_bins(spectrum)
    assert sorted(bins.torque_Nm.tolist()) == [-10.0, -5.0, 5.0, 10.0]
    assert np.all(bins.speed_rpm == 500.0)
    assert bins.flank_masks.sum(axis=0).tolist() == [2.0, 2.0]
