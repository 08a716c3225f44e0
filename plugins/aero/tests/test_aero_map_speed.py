"""The fast aero-map path gives today's map: the same numbers, arrays all the way, checks kept.

``reference_predict_grid`` is the grid prediction as it was computed before issue 13 (full meshgrids for the
trend); the predictor now broadcasts the trend's terms instead, which must change no bit.
"""

import pickle

import numpy as np
import pytest

from evmdo.contracts import AeroMap, VehicleContribution
from evmdo_aero.aeromap import build_aero_map, map_axes
from evmdo_aero.doe import read_doe
from evmdo_aero.kriging import condition_kriging, correlation_factor
from evmdo_aero.settings import load_settings
from evmdo_aero.surrogate import PACKAGED_JSON, AeroSurrogate


def reference_predict_grid(predictor, fixed, axes):
    """The previous grid prediction, written out: the trend evaluated on full meshgrids."""
    n_fixed = len(fixed)
    fixed_normalised = (np.asarray(fixed, float) - predictor.x_offset[:n_fixed]) / predictor.x_scale[:n_fixed]
    weight = predictor.gamma.copy()
    for k, value in enumerate(fixed_normalised):
        weight *= correlation_factor(value - predictor.x_train_normalised[:, k], predictor.theta[k], predictor.corr)
    factors, axes_normalised = predictor._axis_factors(n_fixed, axes)
    partial = weight
    for factor in factors[:-1]:
        partial = partial[..., None, :] * factor
    shape = tuple(len(axis) for axis in axes)
    correlated = (partial.reshape(-1, len(weight)) @ factors[-1].T).reshape(shape)
    grids = np.meshgrid(*axes_normalised, indexing="ij")
    trend = predictor._trend([np.full(grids[0].shape, v) for v in fixed_normalised] + list(grids))
    return predictor.y_mean + predictor.y_std * (trend + correlated)


@pytest.fixture(scope="module")
def surrogate():
    return AeroSurrogate.load(PACKAGED_JSON)


def test_packaged_maps_are_bit_identical_to_the_full_grid_trend(surrogate):
    axes = [np.asarray(axis, float) for axis in map_axes(load_settings())]
    rng = np.random.default_rng(13)
    for fixed in rng.uniform(-6.0, 6.0, (10, 3)):
        for name, predictor in surrogate.predictors.items():
            assert np.array_equal(predictor.predict_grid(fixed, axes), reference_predict_grid(predictor, fixed, axes)), name


@pytest.mark.parametrize("poly", ["linear", "quadratic"])
def test_broadcast_trends_are_bit_identical_to_full_grids(surrogate, poly):
    inputs, outputs = read_doe(surrogate.training_csv)
    predictor = condition_kriging(inputs[:120], outputs[:120, 0], [0.1] * 6, poly, 1e-10, "squar_exp")
    axes = [np.array([0.0, 12.0, 33.0]), np.array([3.0, 30.0]), np.array([10.0, 45.0, 55.0, 60.0])]
    fixed = np.array([1.0, -2.0, 3.5])
    assert np.array_equal(predictor.predict_grid(fixed, axes), reference_predict_grid(predictor, fixed, axes))


def test_a_built_map_keeps_read_only_arrays_and_round_trips_as_lists(surrogate):
    aero_map = build_aero_map(surrogate, {"alpha_f3_deg": -1.0, "alpha_r2_deg": 2.0, "alpha_r3_deg": -3.0})
    lift = aero_map.arrays()[3]
    assert lift is aero_map.downforce_area_m2 and isinstance(lift, np.ndarray) and not lift.flags.writeable
    dumped = aero_map.model_dump()
    assert isinstance(dumped["downforce_area_m2"], list) and isinstance(dumped["downforce_area_m2"][0][0], list)
    assert AeroMap.model_validate_json(aero_map.model_dump_json()) == aero_map
    received = pickle.loads(pickle.dumps(aero_map))  # what a worker process sends back
    assert received == aero_map and not received.downforce_area_m2.flags.writeable
    contribution = VehicleContribution(role="aero", aero_map=aero_map)
    assert contribution.aero_map is aero_map  # no copy, no conversion inside the process
    assert VehicleContribution.model_validate(contribution.model_dump()).aero_map == aero_map


@pytest.mark.parametrize("change,message", [
    ({"drag_area_m2": [[[1.0, 1.1]]]}, "drag_area_m2 has shape (1, 1, 2), expected (1, 1, 1)"),
    ({"downforce_area_m2": [[[float("nan")]]]}, "finite"),
    ({"speed_mps": []}, "non-empty 1-D"),
    ({"front_downforce_share": [[[0.5], [0.5, 0.4]]]}, "3-D array of numbers"),
    ({"speed_mps": "fast"}, "got a string"),
    ({"ride_height_rear_mm": [[0.0]]}, "1-D"),
])
def test_bad_maps_are_refused_naming_the_field(change, message):
    good = AeroMap.constant(4.0, 1.5).model_dump()
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace(")", r"\)")):
        AeroMap.model_validate({**good, **change})


def test_from_arrays_names_the_first_bad_field():
    axes = (np.array([0.0, 10.0]), np.array([30.0]), np.array([40.0]))
    grids = {"downforce_area_m2": np.ones((2, 1, 1)), "drag_area_m2": np.ones((2, 1, 1)),
             "front_downforce_share": np.full((2, 1, 1), np.inf)}
    with pytest.raises(ValueError, match="^front_downforce_share: .*finite"):
        AeroMap.from_arrays(axes, grids, static_ride_height_front_mm=30.0, static_ride_height_rear_mm=40.0)
    grids["front_downforce_share"] = np.full((2, 1, 1), 0.5)
    built = AeroMap.from_arrays(axes, grids, static_ride_height_front_mm=30.0, static_ride_height_rear_mm=40.0)
    assert built.speed_mps.tolist() == [0.0, 10.0] and built == AeroMap.model_validate(built.model_dump())
    assert built != built.model_copy(update={"drag_area_m2": np.full((2, 1, 1), 1.1)})
