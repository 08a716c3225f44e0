"""The ride-height fixed point on a lazy aero map (issue 13): only the nodes it reads, the same table bit for bit."""

import numpy as np
import pytest

from evmdo.contracts import AeroIncrement, AeroMap
from evmdo.contracts.aero_map import GRIDS
from evmdo_lapsim.aero import solve_aero_table
from evmdo_lapsim.parameters import chassis_parameters

TABLE = ("speed_mps", "downforce_area_m2", "drag_area_m2", "front_share", "ride_height_front_mm", "ride_height_rear_mm")


class GridSource:
    def __init__(self, grids):
        self.full, self.asked = grids, 0

    def nodes(self, flat_indices):
        self.asked += len(flat_indices)
        return np.stack([self.full[name].ravel()[flat_indices] for name in GRIDS])

    def grids(self):
        return self.full


def smooth_map(rng: np.random.Generator, shape=(14, 21, 21)) -> tuple[tuple[np.ndarray, ...], dict[str, np.ndarray]]:
    """Coefficients rising as the car nears the ground (ground effect), with noise: the fixed point crosses cells."""
    axes = (np.linspace(0.0, 40.0, shape[0]), np.linspace(0.0, 60.0, shape[1]), np.linspace(0.0, 60.0, shape[2]))
    speed, front, rear = np.meshgrid(*axes, indexing="ij")
    ground = 1.0 + 0.01 * (60.0 - 0.5 * (front + rear))
    lift = rng.uniform(2.5, 4.5) * ground * (1.0 + 0.02 * rng.uniform(-1, 1, shape)) * (1.0 - 0.1 * np.exp(-speed / 5.0))
    drag = rng.uniform(1.0, 1.6) * (1.0 + 0.3 * (ground - 1.0)) * (1.0 + 0.02 * rng.uniform(-1, 1, shape))
    share = np.clip(0.5 + 0.002 * (rear - front) + 0.02 * rng.uniform(-1, 1, shape), 0.3, 0.7)
    return axes, {"downforce_area_m2": lift, "drag_area_m2": drag, "front_downforce_share": share}


def tables(axes, grids, increments=()):
    speeds = np.linspace(0.0, 33.0, 34)
    scalars = dict(static_ride_height_front_mm=35.0, static_ride_height_rear_mm=40.0)
    chassis = chassis_parameters()
    source = GridSource(grids)
    lazy = AeroMap.lazy(axes, source, **scalars)
    full = AeroMap.from_arrays(axes, grids, **scalars)
    return (solve_aero_table(lazy, chassis, speeds, increments, compiled=True),
            solve_aero_table(full, chassis, speeds, increments, compiled=True),
            solve_aero_table(full, chassis, speeds, increments, compiled=False), lazy, source)


@pytest.mark.parametrize("seed", range(6))
def test_the_lazy_table_is_the_full_maps_bit_for_bit(seed):
    rng = np.random.default_rng(seed)
    axes, grids = smooth_map(rng)
    increments = [AeroIncrement(name="radiator", drag_area_m2=0.05, downforce_area_m2=0.1, front_downforce_share=0.4)] * (seed % 2)
    lazy, full, reference, lazy_map, source = tables(axes, grids, increments)
    for name in TABLE:
        assert np.array_equal(getattr(lazy, name), getattr(full, name)), name
        np.testing.assert_allclose(getattr(lazy, name), getattr(reference, name), rtol=1e-6, atol=1e-6, err_msg=name)
    assert lazy_map.is_lazy and 0 < source.asked < 0.1 * grids["drag_area_m2"].size  # a few cells, not the grid
    assert np.ptp(lazy.ride_height_front_mm) > 3.0  # the fixed point moved through several cells


def test_one_ride_height_per_axis_and_a_single_speed_node():
    rng = np.random.default_rng(3)
    for shape in ((3, 1, 1), (1, 21, 21), (1, 1, 1)):
        axes, grids = smooth_map(rng, shape)
        lazy, full, _, _, _ = tables(axes, grids)
        for name in TABLE:
            assert np.array_equal(getattr(lazy, name), getattr(full, name)), (shape, name)


def test_the_reference_path_reads_the_full_map():
    axes, grids = smooth_map(np.random.default_rng(1))
    lazy_map = AeroMap.lazy(axes, GridSource(grids), static_ride_height_front_mm=35.0, static_ride_height_rear_mm=40.0)
    solve_aero_table(lazy_map, chassis_parameters(), np.linspace(0.0, 33.0, 34), compiled=False)
    assert not lazy_map.is_lazy
