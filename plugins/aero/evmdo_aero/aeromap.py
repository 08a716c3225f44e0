"""The aero map of one design: what the lap simulator interpolates instead of calling the Kriging.

The map is the surrogate evaluated on a speed x front x rear ride-height tensor grid in one
batched call (:meth:`evmdo_aero.surrogate.AeroSurrogate.predict_grid`) and returned as the
core's :class:`evmdo.contracts.AeroMap`. :func:`interpolate_map` is the reference trilinear
interpolation of such a map, used by the tests to bound the interpolation error.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from evmdo.contracts import AeroMap

from .settings import AeroSettings, load_settings
from .standin import ELEMENTS
from .surrogate import AeroSurrogate


def map_axes(settings: AeroSettings) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    grid = settings.map_grid
    return grid.speed_mps.values(), grid.ride_height_front_mm.values(), grid.ride_height_rear_mm.values()


def build_aero_map(surrogate: AeroSurrogate, design: Mapping[str, float], settings: AeroSettings | None = None) -> AeroMap:
    """The :class:`AeroMap` of ``design`` (the three angles) over the settings' grid."""
    settings = settings or load_settings()
    speed, front, rear = map_axes(settings)
    angles = [float(design[name]) for name in ELEMENTS]
    grids = surrogate.predict_grid(angles, speed, front, rear)
    # built from the arrays (checked with numpy): the simulator in this process reads them back as they are
    return AeroMap.from_arrays(
        (speed, front, rear), grids, air_density_kgpm3=settings.air_density_kgpm3,
        static_ride_height_front_mm=settings.static_ride_height_front_mm,
        static_ride_height_rear_mm=settings.static_ride_height_rear_mm,
        source=f"evmdo-aero {surrogate.source}; design {dict(zip(ELEMENTS, angles))}",
    )


def interpolate_map(aero_map: AeroMap, name: str, speed_mps, ride_height_front_mm, ride_height_rear_mm) -> np.ndarray:
    """Trilinear interpolation of output ``name`` of ``aero_map``, clamped to the grid."""
    from scipy.interpolate import RegularGridInterpolator

    axes: tuple[np.ndarray, ...] = (np.array(aero_map.speed_mps), np.array(aero_map.ride_height_front_mm), np.array(aero_map.ride_height_rear_mm))
    interpolator = RegularGridInterpolator(axes, np.array(getattr(aero_map, name)), method="linear")
    points = np.column_stack([np.clip(np.ravel(v), a[0], a[-1]) for v, a in
                              zip((speed_mps, ride_height_front_mm, ride_height_rear_mm), axes)])
    return interpolator(points)
