"""A lazily built AeroMap (issue 13): nodes on demand, the full map on any ordinary use, a map without a source unchanged."""

import copy
import pickle

import numpy as np
import pytest

from evmdo.contracts import AeroMap, NodeSource, VehicleContribution
from evmdo.contracts.aero_map import GRIDS

AXES = (np.array([0.0, 10.0, 25.0]), np.linspace(0.0, 60.0, 4), np.linspace(0.0, 60.0, 5))
SHAPE = (3, 4, 5)
SCALARS = dict(static_ride_height_front_mm=35.0, static_ride_height_rear_mm=40.0, source="test grids")


class GridSource:
    """A NodeSource reading fixed grids, counting what it was asked."""

    def __init__(self, grids: dict[str, np.ndarray]):
        self.full, self.node_calls, self.grid_calls = grids, [], 0

    def nodes(self, flat_indices):
        self.node_calls.append(np.array(flat_indices))
        return np.stack([self.full[name].ravel()[flat_indices] for name in GRIDS])

    def grids(self):
        self.grid_calls += 1
        return self.full


@pytest.fixture
def grids():
    rng = np.random.default_rng(13)
    return {name: rng.uniform(0.2, 4.0, SHAPE) for name in GRIDS}


@pytest.fixture
def eager(grids):
    return AeroMap.from_arrays(AXES, grids, **SCALARS)


def lazy_map(grids) -> tuple[AeroMap, GridSource]:
    source = GridSource(grids)
    return AeroMap.lazy(AXES, source, **SCALARS), source


def test_nodes_come_from_the_source_once_and_leave_the_map_lazy(grids, eager):
    aero_map, source = lazy_map(grids)
    assert isinstance(source, NodeSource) and aero_map.is_lazy and aero_map.grid_shape == SHAPE
    wanted = np.array([7, 0, 7, 59])
    np.testing.assert_array_equal(aero_map.nodes(wanted), eager.nodes(wanted))
    aero_map.nodes([0, 59])  # known: no second call
    assert [call.tolist() for call in source.node_calls] == [[0, 7, 59]] and source.grid_calls == 0
    values, known = aero_map.node_buffers()
    assert known.sum() == 3 and not values.flags.writeable and not known.flags.writeable
    assert aero_map.is_lazy


@pytest.mark.parametrize("use", [
    lambda m: m.drag_area_m2, lambda m: m.arrays(), lambda m: m.model_dump(), lambda m: m.model_dump_json(),
    lambda m: VehicleContribution(role="aero", aero_map=m).model_dump(), lambda m: pickle.dumps(m),
    lambda m: copy.deepcopy(m), lambda m: repr(m), lambda m: dict(m), lambda m: m.materialise()])
def test_every_ordinary_use_materialises_the_full_map(grids, eager, use):
    aero_map, source = lazy_map(grids)
    use(aero_map)
    assert not aero_map.is_lazy and source.grid_calls == 1
    assert aero_map == eager and aero_map.model_dump() == eager.model_dump()
    assert all(not array.flags.writeable for array in aero_map.arrays())


def test_equality_pickling_and_copies(grids, eager):
    aero_map, _ = lazy_map(grids)
    contribution = VehicleContribution(role="aero", aero_map=aero_map)  # a parent contract keeps it lazy
    assert contribution.aero_map is aero_map and aero_map.is_lazy
    restored = pickle.loads(pickle.dumps(contribution))  # another process gets the full map, no source
    assert not restored.aero_map.is_lazy and restored.aero_map == eager and not aero_map.is_lazy
    aero_map, source = lazy_map(grids)
    assert aero_map == eager and eager == aero_map
    aero_map, source = lazy_map(grids)
    denser = aero_map.model_copy(update={"air_density_kgpm3": 1.1})  # what the simulator does for a site
    assert denser.is_lazy and aero_map.is_lazy and denser.air_density_kgpm3 == 1.1
    denser.nodes([3])
    assert aero_map.node_buffers()[1][3]  # the copy shares the memo: values do not depend on the density
    assert AeroMap.model_validate_json(denser.model_dump_json()) == eager.model_copy(update={"air_density_kgpm3": 1.1})


def test_a_map_without_a_source_is_unchanged(eager, grids):
    assert not eager.is_lazy and eager.materialise() is eager
    values, known = eager.node_buffers()
    assert known.all() and np.array_equal(values, np.stack([grids[name].ravel() for name in GRIDS]))
    np.testing.assert_array_equal(eager.nodes([1, 2]), values[:, [1, 2]])
    eager.fill_nodes(np.array([1]))  # nothing to do
    assert AeroMap.model_validate(eager.model_dump()) == eager


def test_bad_sources_and_axes_fail_with_the_field(grids):
    with pytest.raises(ValueError, match="speed_mps: values must be finite"):
        AeroMap.lazy((np.array([np.nan]), AXES[1], AXES[2]), GridSource(grids), **SCALARS)
    with pytest.raises(ValueError, match="air density"):
        AeroMap.lazy(AXES, GridSource(grids), **{**SCALARS, "air_density_kgpm3": -1.0})
    with pytest.raises(TypeError, match="nodes"):
        AeroMap.lazy(AXES, object(), **SCALARS)  # type: ignore[arg-type]
    broken = {**grids, "drag_area_m2": np.full(SHAPE, np.inf)}
    aero_map, _ = lazy_map(broken)
    with pytest.raises(ValueError, match="finite"):
        aero_map.nodes([0])
    with pytest.raises(ValueError, match="drag_area_m2: values must be finite"):
        aero_map.materialise()
    aero_map, _ = lazy_map({**grids, "drag_area_m2": grids["drag_area_m2"][:, :, :2]})
    with pytest.raises(ValueError, match=r"drag_area_m2 has shape \(3, 4, 2\)"):
        aero_map.arrays()


def test_the_json_schema_is_the_full_maps():
    schema = AeroMap.model_json_schema(mode="serialization")
    assert set(GRIDS) <= set(schema["properties"]) and schema == AeroMap.model_json_schema()
