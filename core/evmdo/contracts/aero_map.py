"""The aero map an aero department hands the lap simulator: coefficients over speed and ride heights.

The axes and grids are float arrays, read-only, inside the process: a map read from a file or
received from another process is validated once, by numpy (finite numbers, 1-D axes, grids of
the axes' shape), and serialised back to nested lists (JSON, ``model_dump``). A plugin that
predicts a map builds it straight from its arrays (:meth:`AeroMap.from_arrays`) and the
simulator reads them back (:meth:`AeroMap.arrays`) without a conversion: turning three
14 x 21 x 21 grids into nested lists and back cost more than predicting them.
"""

from __future__ import annotations

import math
from typing import Annotated, Any

import numpy as np
from pydantic import ConfigDict, Field, PlainSerializer, PlainValidator, WithJsonSchema, model_validator

from .variables import Contract

GRIDS = ("downforce_area_m2", "drag_area_m2", "front_downforce_share")
AXES = ("speed_mps", "ride_height_front_mm", "ride_height_rear_mm")


def _float_array(ndim: int):
    """A validator of numbers nested ``ndim`` deep into a read-only float array (copied: the map owns it)."""

    def validate(value: Any) -> np.ndarray:
        if isinstance(value, (str, bytes)):
            raise ValueError(f"must be a {ndim}-D array of numbers, got a string")
        try:
            array = np.array(value, dtype=float)
        except (TypeError, ValueError) as error:  # ragged lists, non-numbers
            raise ValueError(f"must be a {ndim}-D array of numbers ({error})") from None
        if array.ndim != ndim or array.size == 0:
            raise ValueError(f"must be a non-empty {ndim}-D array of numbers, got shape {array.shape}")
        if not np.all(np.isfinite(array)):
            raise ValueError("values must be finite")
        array.setflags(write=False)  # maps are cached and shared between vehicles
        return array

    return validate


def _nested_schema(ndim: int) -> dict[str, Any]:
    schema: dict[str, Any] = {"type": "number"}
    for _ in range(ndim):
        schema = {"type": "array", "items": schema, "minItems": 1}
    return schema


_AS_LISTS = PlainSerializer(lambda array: array.tolist(), return_type=list)  # JSON and model_dump: nested lists
Axis = Annotated[np.ndarray, PlainValidator(_float_array(1)), _AS_LISTS, WithJsonSchema(_nested_schema(1))]
Grid = Annotated[np.ndarray, PlainValidator(_float_array(3)), _AS_LISTS, WithJsonSchema(_nested_schema(3))]


class AeroMap(Contract):
    """Aerodynamic coefficients of one fixed aero design over speed and ride heights.

    Arrays are indexed [speed, front ride height, rear ride height]; an axis of length 1
    means the coefficient does not depend on that state.
    """

    model_config = ConfigDict(allow_inf_nan=False)

    speed_mps: Axis = Field(..., description="Speed grid, m/s, increasing.")
    ride_height_front_mm: Axis = Field(..., description="Front ride height grid, mm, increasing.")
    ride_height_rear_mm: Axis = Field(..., description="Rear ride height grid, mm, increasing.")
    downforce_area_m2: Grid = Field(..., description="C_L*A, positive for downforce, m^2.")
    drag_area_m2: Grid = Field(..., description="C_D*A, m^2.")
    front_downforce_share: Grid = Field(..., description="Share of downforce on the front axle, 1.")
    air_density_kgpm3: float = Field(1.225, gt=0, description="Air density the coefficients refer to, kg/m^3.")
    static_ride_height_front_mm: float = Field(..., description="Front ride height with no aero load, mm.")
    static_ride_height_rear_mm: float = Field(..., description="Rear ride height with no aero load, mm.")
    source: str = Field("", description="Where the map came from (model, data set, version).")

    @model_validator(mode="after")
    def _shapes(self) -> AeroMap:
        shape = tuple(getattr(self, name).size for name in AXES)
        for name in GRIDS:
            got = getattr(self, name).shape
            if got != shape:
                raise ValueError(f"{name} has shape {got}, expected {shape}")
        return self

    @classmethod
    def constant(cls, downforce_area_m2: float, drag_area_m2: float, front_downforce_share: float = 0.5,
                 ride_height_front_mm: float = 0.0, ride_height_rear_mm: float = 0.0, source: str = "constant") -> AeroMap:
        return cls(
            speed_mps=[0.0], ride_height_front_mm=[ride_height_front_mm], ride_height_rear_mm=[ride_height_rear_mm],
            downforce_area_m2=[[[downforce_area_m2]]], drag_area_m2=[[[drag_area_m2]]],
            front_downforce_share=[[[front_downforce_share]]],
            static_ride_height_front_mm=ride_height_front_mm, static_ride_height_rear_mm=ride_height_rear_mm, source=source,
        )

    @classmethod
    def from_arrays(cls, axes: tuple[np.ndarray, np.ndarray, np.ndarray], grids: dict[str, np.ndarray], *,
                    static_ride_height_front_mm: float, static_ride_height_rear_mm: float,
                    air_density_kgpm3: float = 1.225, source: str = "") -> AeroMap:
        """A map of this process's arrays (``axes`` as :data:`AXES`, ``grids`` by :data:`GRIDS` name).

        The same checks as every map (numpy's: finite, shapes); ValueError names the first that fails.
        """
        scalars = (air_density_kgpm3, static_ride_height_front_mm, static_ride_height_rear_mm)
        if not all(math.isfinite(float(v)) for v in scalars) or not air_density_kgpm3 > 0:
            raise ValueError(f"air density {air_density_kgpm3} and static ride heights must be finite, the density positive")
        arrays = {name: np.ravel(axis) for name, axis in zip(AXES, axes)} | {name: grids[name] for name in GRIDS}
        try:
            return cls(**arrays, air_density_kgpm3=float(air_density_kgpm3),
                       static_ride_height_front_mm=float(static_ride_height_front_mm),
                       static_ride_height_rear_mm=float(static_ride_height_rear_mm), source=str(source))
        except ValueError as error:  # pydantic's ValidationError is one: the first failure, in one line
            if not hasattr(error, "errors"):
                raise
            first = error.errors()[0]
            raise ValueError(f"{first['loc'][0]}: {first['msg']}" if first["loc"] else first["msg"]) from None

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, AeroMap):
            return NotImplemented
        return all(np.array_equal(getattr(self, name), getattr(other, name)) for name in AXES + GRIDS) and all(
            getattr(self, name) == getattr(other, name) for name in type(self).model_fields if name not in AXES + GRIDS)

    def __setstate__(self, state: dict[Any, Any]) -> None:  # unpickled arrays come back writeable
        super().__setstate__(state)
        for name in AXES + GRIDS:
            getattr(self, name).setflags(write=False)

    def arrays(self) -> tuple[np.ndarray, ...]:
        """The axes then the grids (:data:`AXES` + :data:`GRIDS`) as read-only float arrays."""
        return tuple(getattr(self, name) for name in AXES + GRIDS)
