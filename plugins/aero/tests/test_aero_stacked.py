"""The outputs predicted together (issue 13, ``evmdo_aero.stacked``) are each predictor's own numbers, bit for bit."""

import dataclasses

import numpy as np
import pytest

from evmdo_aero import stacked as stacked_module
from evmdo_aero.aeromap import map_axes
from evmdo_aero.doe import read_doe
from evmdo_aero.kriging import condition_kriging
from evmdo_aero.settings import load_settings
from evmdo_aero.stacked import StackedKriging
from evmdo_aero.surrogate import PACKAGED_JSON, AeroSurrogate


@pytest.fixture(scope="module", params=["compiled", "numpy"])
def surrogate(request):
    """The packaged surrogate, its outputs stacked with numba's loops, then with numpy's array operations alone."""
    surrogate = AeroSurrogate.load(PACKAGED_JSON)
    stacked = surrogate.stacked
    assert stacked is not None
    if request.param == "compiled" and stacked_module.numba is None:
        pytest.skip("numba is not installed: the numpy path is the one in use")
    copy = AeroSurrogate(surrogate.predictors, surrogate.document, surrogate.training_csv)
    copy._stacked = dataclasses.replace(stacked, compiled=request.param == "compiled")
    return copy


def random_points(count: int, seed: int) -> np.ndarray:
    """Angles in [-4, 4] deg, then speeds and ride heights across (and a little beyond) the DOE's ranges."""
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(-4.0, 4.0, (count, 3)), rng.uniform(0.0, 40.0, count),
                            rng.uniform(10.0, 60.0, (count, 2))])


@pytest.mark.parametrize("count", [1, 2, 7, 300])  # 300: two of the predictor's row blocks
def test_predictions_together_equal_each_predictor(surrogate, count):
    points = random_points(count, seed=count)
    together = surrogate.predict(points)
    assert surrogate.stacked is not None
    for name, predictor in surrogate.predictors.items():
        assert np.array_equal(together[name], predictor.predict(points)), name


def test_single_points_equal_each_predictor(surrogate):
    """What the subsystem's evaluation asks for: one point at a time."""
    for point in random_points(50, seed=3):
        together = surrogate.predict(point)
        for name, predictor in surrogate.predictors.items():
            assert np.array_equal(together[name], predictor.predict(point)), name


def test_fixed_weights_together_equal_each_predictor(surrogate):
    rng = np.random.default_rng(19)
    for fixed in rng.uniform(-6.0, 6.0, (40, 3)):
        fixed_normalised, weights = surrogate.stacked.fixed_weights(fixed)
        for output, predictor in enumerate(surrogate.predictors.values()):
            alone_normalised, alone_weight = predictor.fixed_weight(fixed)
            assert np.array_equal(fixed_normalised, alone_normalised) and np.array_equal(weights[output], alone_weight)


def test_grids_and_nodes_equal_each_predictors_grid(surrogate):
    axes = [np.asarray(axis, float) for axis in map_axes(load_settings())]
    for fixed in np.random.default_rng(23).uniform(-4.0, 4.0, (6, 3)):
        grids = surrogate.predict_grid(fixed, *axes)
        for name, predictor in surrogate.predictors.items():
            assert np.array_equal(grids[name], predictor.predict_grid(fixed, axes)), name


@pytest.mark.parametrize("corr", ["squar_exp", "matern52"])
@pytest.mark.parametrize("compiled", [True, False])
def test_other_models_stack_or_fall_back(surrogate, corr, compiled):
    """Another kernel stacks its weights (its predictions go one predictor at a time); other inputs do not stack."""
    inputs, outputs = read_doe(surrogate.training_csv)
    predictors = [condition_kriging(inputs[:150], outputs[:150, j], [0.2 + 0.1 * j] * 6, "constant", 1e-10, corr)
                  for j in range(3)]
    stacked = StackedKriging.of(predictors)
    assert stacked is not None
    stacked = dataclasses.replace(stacked, compiled=compiled and stacked_module.numba is not None)
    points = random_points(5, seed=29)
    together = stacked.predict(points)
    assert (together is None) == (corr == "squar_exp")
    if together is not None:
        assert all(np.array_equal(t, p.predict(points)) for t, p in zip(together, predictors))
    fixed = np.array([1.5, -0.5, 3.0])
    _, weights = stacked.fixed_weights(fixed)
    assert all(np.array_equal(w, p.fixed_weight(fixed)[1]) for w, p in zip(weights, predictors))
    other = condition_kriging(inputs[1:151], outputs[1:151, 0], [0.2] * 6, "constant", 1e-10, corr)
    assert StackedKriging.of([predictors[0], other]) is None  # other training inputs: each predictor alone


def test_nodes_of_stacked_weights_are_the_full_grids_bit_for_bit(surrogate):
    """Maps on the stacked weights: nodes in groups of every size and remainder (the kernel takes several at once),
    sorted, and repeated, give the full grid's values."""
    from evmdo.contracts.aero_map import GRIDS
    from evmdo_aero.aeromap import build_aero_map

    design = {"alpha_f3_deg": 2.5, "alpha_r2_deg": -1.0, "alpha_r3_deg": 3.25}
    eager = build_aero_map(surrogate, design)
    full = np.stack([getattr(eager, name).ravel() for name in GRIDS])
    rng = np.random.default_rng(31)
    for count in (2, 7, 8, 9, 15, 16, 25):
        lazy = build_aero_map(surrogate, design, lazy=True)
        nodes = rng.choice(full.shape[1], count, replace=False)
        neighbours = np.sort(nodes)  # rows that share their first two axes, as a simulator's cell corners do
        assert np.array_equal(lazy.nodes(nodes), full[:, nodes]) and np.array_equal(lazy.nodes(neighbours), full[:, neighbours])
        corners = (nodes[0] + np.arange(count) % 3) % full.shape[1]  # repeated nodes, consecutive along the last axis
        assert np.array_equal(lazy.nodes(corners), full[:, corners])
