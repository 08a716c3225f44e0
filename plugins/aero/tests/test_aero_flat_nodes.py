"""A lazy map's nodes by flat index (round five): the per-axis path's values, bit for bit, without building index arrays."""

import numpy as np
import pytest

from evmdo_aero import contraction
from evmdo_aero.aeromap import map_axes
from evmdo_aero.kriging import StackedGrids
from evmdo_aero.settings import load_settings
from evmdo_aero.surrogate import PACKAGED_JSON, AeroSurrogate

pytestmark = pytest.mark.skipif(contraction.numba is None, reason="numba is not installed: no compiled node path")


@pytest.fixture(scope="module")
def surrogate():
    return AeroSurrogate.load(PACKAGED_JSON)


def test_flat_nodes_are_the_per_axis_nodes(surrogate):
    rng = np.random.default_rng(21)
    axes = map_axes(load_settings())
    for angles in ([0.0, 0.0, 0.0], *rng.uniform(-4.0, 4.0, (5, 3))):
        stacked = StackedGrids(list(surrogate.grid_nodes(list(angles), *axes).values()))
        size = int(np.prod(stacked.shape))
        for count in (1, 2, 5, 33, 120):
            flat = np.sort(rng.choice(size, count, replace=False))
            per_axis = np.unravel_index(flat, stacked.shape)
            assert np.array_equal(stacked.at_flat(flat), stacked.at(per_axis))
            assert np.array_equal(stacked.at_flat(flat), np.stack([grid.grid().ravel()[flat] for grid in stacked.grids]))
        unsorted = rng.choice(size, 40, replace=False)  # any order: each node its own chain
        assert np.array_equal(stacked.at_flat(unsorted), stacked.at(np.unravel_index(unsorted, stacked.shape)))
