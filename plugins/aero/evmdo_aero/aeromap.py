"""The aero map of one design: what the lap simulator interpolates instead of calling the Kriging.

The map is the surrogate evaluated on a speed x front x rear ride-height tensor grid in one
batched call (:meth:`evmdo_aero.surrogate.AeroSurrogate.predict_grid`) and returned as the
core's :class:`evmdo.contracts.AeroMap`. ``lazy=True`` (what the subsystem hands the vehicle)
builds the map on a :class:`SurrogateNodes` source instead: the lap simulator asks for the few
nodes around its ride-height fixed point, and the grids are predicted in full only if
something else reads them. :func:`interpolate_map` is the reference trilinear interpolation
of such a map, used by the tests to bound the interpolation error.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from evmdo.cache import BoundedCache
from evmdo.contracts import AeroMap
from evmdo.contracts.aero_map import GRIDS

from .kriging import GridNodes, StackedGrids
from .settings import AeroSettings, load_settings
from .standin import ELEMENTS
from .surrogate import AeroSurrogate


def map_axes(settings: AeroSettings) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    grid = settings.map_grid
    return grid.speed_mps.values(), grid.ride_height_front_mm.values(), grid.ride_height_rear_mm.values()


#: map axes per settings object, kept with the settings so that their id stays theirs
_AXES: BoundedCache[tuple[AeroSettings, tuple[np.ndarray, np.ndarray, np.ndarray]]] = BoundedCache(8)


def _kept_axes(settings: AeroSettings) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`map_axes` of ``settings``, read-only, computed once per settings object (every map of a study has them).

    Kept by identity, the settings held so that the id stays theirs: settings are read once from
    their file (``load_settings``) and not changed afterwards.
    """
    kept = _AXES.get(id(settings))
    if kept is None or kept[0] is not settings:
        axes = map_axes(settings)
        for axis in axes:
            axis.setflags(write=False)
        kept = (settings, axes)
        _AXES.put(id(settings), kept)
    return kept[1]


class SurrogateNodes:
    """The surrogate's grids of one design as an :class:`evmdo.contracts.NodeSource` (nodes on demand, or in full)."""

    def __init__(self, grids: dict[str, GridNodes]):
        self._grids = {name: grids[name] for name in GRIDS}  # the contract's order
        self._stacked: StackedGrids | None = None

    def nodes(self, flat_indices: np.ndarray) -> np.ndarray:
        if self._stacked is None:
            self._stacked = StackedGrids(list(self._grids.values()))
        return self._stacked.at_flat(np.asarray(flat_indices, dtype=np.intp))

    def grids(self) -> dict[str, np.ndarray]:
        return {name: grid.grid() for name, grid in self._grids.items()}


def build_aero_map(surrogate: AeroSurrogate, design: Mapping[str, float], settings: AeroSettings | None = None,
                   lazy: bool = False) -> AeroMap:
    """The :class:`AeroMap` of ``design`` (the three angles) over the settings' grid; ``lazy``: on a node source.

    A lazy map materialises to the same grids as an eager one (the same predictions).
    """
    settings = settings or load_settings()
    speed, front, rear = _kept_axes(settings)
    angles = [float(design[name]) for name in ELEMENTS]
    source = f"evmdo-aero {surrogate.source}; design {dict(zip(ELEMENTS, angles))}"
    scalars = dict(air_density_kgpm3=settings.air_density_kgpm3, static_ride_height_front_mm=settings.static_ride_height_front_mm,
                   static_ride_height_rear_mm=settings.static_ride_height_rear_mm)
    if lazy:
        nodes = SurrogateNodes(surrogate.grid_nodes(angles, speed, front, rear))
        return AeroMap.lazy((speed, front, rear), nodes, **scalars, source=source)
    grids = surrogate.predict_grid(angles, speed, front, rear)
    # built from the arrays (checked with numpy): the simulator in this process reads them back as they are
    return AeroMap.from_arrays((speed, front, rear), grids, **scalars, source=source)


def interpolate_map(aero_map: AeroMap, name: str, speed_mps, ride_height_front_mm, ride_height_rear_mm) -> np.ndarray:
    """Trilinear interpolation of output ``name`` of ``aero_map``, clamped to the grid."""
    from scipy.interpolate import RegularGridInterpolator

    axes: tuple[np.ndarray, ...] = (np.array(aero_map.speed_mps), np.array(aero_map.ride_height_front_mm), np.array(aero_map.ride_height_rear_mm))
    interpolator = RegularGridInterpolator(axes, np.array(getattr(aero_map, name)), method="linear")
    points = np.column_stack([np.clip(np.ravel(v), a[0], a[-1]) for v, a in
                              zip((speed_mps, ride_height_front_mm, ride_height_rear_mm), axes)])
    return interpolator(points)
