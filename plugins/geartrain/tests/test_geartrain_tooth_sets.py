"""The shipped candidate tooth sets: current, equal to a fresh enumeration, and never used when stale."""

import dataclasses
import json

import numpy as np

from evmdo_geartrain.candidates import candidate_table, table_from_tooth_sets
from evmdo_geartrain.kinematics import assembly_remainder, concentricity_error_teeth, planet_clearance_in
from evmdo_geartrain.mass import ring_outer_diameter_in
from evmdo_geartrain.tooth_set_file import (SHIPPED_SETTINGS, read_tooth_sets, recorded_inputs, tooth_set_path,
                                            tooth_sets, write_tooth_sets)
from evmdo_geartrain.tooth_sets import enumerate_tooth_sets

REGENERATE = "stale: run `evmdo subsystem geartrain tooth-sets` and commit the data file"


def test_shipped_tooth_sets_are_current_and_equal_a_fresh_enumeration():
    for planets, diameter_in in SHIPPED_SETTINGS:
        stored = read_tooth_sets(tooth_set_path(planets, diameter_in), recorded_inputs(planets, diameter_in))
        assert stored is not None, REGENERATE
        fresh = enumerate_tooth_sets(planets, diameter_in)
        assert stored.dtype == fresh.dtype and np.array_equal(stored, fresh), REGENERATE


def test_table_from_the_shipped_file_equals_a_table_from_enumeration():
    shipped = candidate_table(3, 5.5)
    fresh = table_from_tooth_sets(enumerate_tooth_sets(3, 5.5), 3)
    for field in dataclasses.fields(shipped):
        a, b = getattr(shipped, field.name), getattr(fresh, field.name)
        for x, y in zip(a, b) if isinstance(a, tuple) else [(a, b)]:
            assert x.dtype == y.dtype and np.array_equal(x, y), field.name


def test_a_file_from_other_inputs_is_ignored(tmp_path):
    path = tmp_path / "sets.npz"
    write_tooth_sets(3, 5.5, path)
    assert read_tooth_sets(path, recorded_inputs(3, 5.5)) is not None
    changed = json.loads(recorded_inputs(3, 5.5))
    changed["mass_model"]["ring_rim_depth_over_module"] += 0.1
    assert read_tooth_sets(path, json.dumps(changed, sort_keys=True)) is None
    assert read_tooth_sets(tmp_path / "missing.npz", recorded_inputs(3, 5.5)) is None
    (tmp_path / "broken.npz").write_bytes(b"not a zip")
    assert read_tooth_sets(tmp_path / "broken.npz", recorded_inputs(3, 5.5)) is None


def test_unshipped_settings_are_enumerated_and_obey_every_rule():
    dp1, dp2, n1, n2, n3, n4 = sets = tooth_sets(4, 4.5)
    assert sets.shape[1] > 100
    assert np.all((n1 <= n2) & (n3 <= n2) & (n3 < n4))
    assert np.all(concentricity_error_teeth(n1, n2, n3, n4, dp1, dp2) == 0)
    assert np.all(assembly_remainder(n1, n2, n3, n4, 4) == 0)
    assert np.all(planet_clearance_in(n1, n2, n3, dp1, dp2, 4) >= 0)
    assert np.all(ring_outer_diameter_in(n4, dp2) <= 4.5 + 1e-9)
