"""The aero map an aero department hands the lap simulator: coefficients over speed and ride heights.

The axes and grids are float arrays, read-only, inside the process: a map read from a file or
received from another process is validated once, by numpy (finite numbers, 1-D axes, grids of
the axes' shape), and serialised back to nested lists (JSON, ``model_dump``). A plugin that
predicts a map builds it straight from its arrays (:meth:`AeroMap.from_arrays`) and the
simulator reads them back (:meth:`AeroMap.arrays`) without a conversion: turning three
14 x 21 x 21 grids into nested lists and back cost more than predicting them.

A map can also be built lazily (:meth:`AeroMap.lazy`) on a :class:`NodeSource`, which computes
grid values at any nodes: a lap simulator that reads only the few nodes around its ride-height
fixed point asks for those (:meth:`AeroMap.nodes`, memoised), not for three full grids. Every
other use sees an ordinary map: the grids materialise in full (:meth:`NodeSource.grids`) on
first access to a grid field, :meth:`AeroMap.arrays`, serialisation (``model_dump``, JSON,
also nested in another contract), pickling, deep copies, iteration, ``repr`` and equality,
after which the map has no source. A shallow copy (``model_copy``) stays lazy and shares the
memo: node values do not depend on the scalars a copy may change.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Annotated, Any, Protocol, runtime_checkable

import numpy as np
from pydantic import (
    ConfigDict,
    Field,
    PlainSerializer,
    PlainValidator,
    PrivateAttr,
    SerializerFunctionWrapHandler,
    WithJsonSchema,
    model_serializer,
    model_validator,
)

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


@runtime_checkable
class NodeSource(Protocol):
    """What computes a lazily built map's grids (:meth:`AeroMap.lazy`): any nodes, or all of them.

    Nodes are flat indices into a grid in C order ([speed, front, rear] raveled). A node's value
    must be the one ``grids`` gives it, bit for bit: the map reads nodes before it materialises
    and the grids after, and a simulator must get the same answer from either.
    """

    def nodes(self, flat_indices: np.ndarray) -> np.ndarray:
        """:data:`GRIDS` at ``flat_indices`` (1-D int array): one row per grid, in that order, one column per index."""
        ...

    def grids(self) -> dict[str, np.ndarray]:
        """Each of :data:`GRIDS` in full, of the axes' shape."""
        ...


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

    # a lazily built map's source and memo: node values [grid, flat node] and which nodes are known
    _node_source: NodeSource | None = PrivateAttr(None)
    _node_values: np.ndarray | None = PrivateAttr(None)
    _node_known: np.ndarray | None = PrivateAttr(None)

    @model_validator(mode="after")
    def _shapes(self) -> AeroMap:
        if self.is_lazy:  # also run when a parent contract takes this map: its grids are checked as they come
            return self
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

    @classmethod
    def lazy(cls, axes: tuple[np.ndarray, np.ndarray, np.ndarray], node_source: NodeSource, *,
             static_ride_height_front_mm: float, static_ride_height_rear_mm: float,
             air_density_kgpm3: float = 1.225, source: str = "") -> AeroMap:
        """A map whose grids ``node_source`` computes when asked (:meth:`nodes`) or in full on first ordinary use.

        The axes and scalars are checked now as :meth:`from_arrays` checks them; the grids when they come.
        """
        scalars = (air_density_kgpm3, static_ride_height_front_mm, static_ride_height_rear_mm)
        if not all(math.isfinite(float(v)) for v in scalars) or not air_density_kgpm3 > 0:
            raise ValueError(f"air density {air_density_kgpm3} and static ride heights must be finite, the density positive")
        if not (callable(getattr(node_source, "nodes", None)) and callable(getattr(node_source, "grids", None))):
            raise TypeError(f"node_source must have nodes() and grids(), got {type(node_source).__name__}")
        checked = {}
        for name, axis in zip(AXES, axes):
            try:
                checked[name] = _float_array(1)(np.ravel(axis))
            except ValueError as error:
                raise ValueError(f"{name}: {error}") from None
        aero_map = cls.model_construct(set(cls.model_fields), **checked, air_density_kgpm3=float(air_density_kgpm3),
                                       static_ride_height_front_mm=float(static_ride_height_front_mm),
                                       static_ride_height_rear_mm=float(static_ride_height_rear_mm), source=str(source))
        size = math.prod(aero_map.grid_shape)
        # values are read only where known (every reader goes by the mask): not zeroed, three grids' worth each map
        aero_map._lazy_state().update(_node_source=node_source, _node_values=np.empty((len(GRIDS), size)),
                                      _node_known=np.zeros(size, dtype=bool))
        return aero_map

    def _lazy_state(self) -> dict[str, Any]:
        """The private attributes as one dict: reading them one by one goes through pydantic's ``__getattr__``, slower."""
        private = self.__pydantic_private__
        assert private is not None  # the class declares private attributes: pydantic always sets them
        return private

    @property
    def grid_shape(self) -> tuple[int, int, int]:
        """(speeds, front ride heights, rear ride heights): the shape of every grid."""
        speed, front, rear = (self.__dict__[name].size for name in AXES)
        return speed, front, rear

    @property
    def is_lazy(self) -> bool:
        """Whether the grids are still to be computed (built by :meth:`lazy` and not yet materialised)."""
        return self._lazy_state()["_node_source"] is not None

    def nodes(self, flat_indices: Any) -> np.ndarray:
        """The :data:`GRIDS` at flat node indices (C order): an array [grid, index], computed once per node."""
        flat = np.asarray(flat_indices, dtype=np.intp).ravel()
        if self._node_source is None:
            return np.stack([getattr(self, name).ravel()[flat] for name in GRIDS])
        self.fill_nodes(flat)
        assert self._node_values is not None
        return self._node_values[:, flat]

    def fill_nodes(self, flat_indices: np.ndarray, distinct: bool = False) -> None:
        """Compute the nodes of ``flat_indices`` not yet known, in one call of the source (nothing on a full map).

        ``distinct``: the caller vouches that the indices are distinct, not yet known and sorted
        (a simulator's kernel that lists them so), and the memo skips sorting out its own: a node
        listed wrongly is only computed again, to the same value.
        """
        private = self._lazy_state()
        source, values, known = private["_node_source"], private["_node_values"], private["_node_known"]
        if source is None or values is None or known is None:
            return
        flat = np.asarray(flat_indices, dtype=np.intp).ravel()
        # a simulator asks for shared cell corners many times over: each is computed once
        missing = flat if distinct else np.unique(flat[~known[flat]])
        if missing.size == 0:
            return
        computed = np.asarray(source.nodes(missing), dtype=float)
        if computed.shape != (len(GRIDS), missing.size) or not np.isfinite(computed).all():
            raise ValueError(f"the node source gave {computed.shape} values for {missing.size} nodes of {len(GRIDS)} grids, "
                             "finite expected")
        values[:, missing] = computed
        known[missing] = True

    def node_buffers(self) -> tuple[np.ndarray, np.ndarray]:
        """The memo a simulator's kernel reads: values [grid, flat node] and the known mask, both read-only views.

        :meth:`fill_nodes` fills them in place. A full map gives its grids and an all-true mask.
        """
        private = self._lazy_state()
        if private["_node_values"] is None or private["_node_known"] is None:
            values = np.stack([getattr(self, name).ravel() for name in GRIDS])
            known = np.ones(values.shape[1], dtype=bool)
        else:
            values, known = private["_node_values"].view(), private["_node_known"].view()
        values.setflags(write=False)
        known.setflags(write=False)
        return values, known

    def materialise(self) -> AeroMap:
        """Compute the full grids of a lazy map now (checked as every map's), drop its source; this map."""
        source = self._node_source
        if source is None:
            return self
        grids, shape = source.grids(), self.grid_shape
        checked = {}
        for name in GRIDS:
            try:
                checked[name] = _float_array(3)(grids[name])
            except ValueError as error:
                raise ValueError(f"{name}: {error}") from None
            if checked[name].shape != shape:
                raise ValueError(f"{name} has shape {checked[name].shape}, expected {shape}")
        self.__dict__.update(checked)
        self._node_source = self._node_values = self._node_known = None
        return self

    if not TYPE_CHECKING:  # pydantic defines __getattr__ the same way (private attributes)
        def __getattr__(self, name: str) -> Any:
            if name in GRIDS:  # absent from __dict__: a lazy map's grid, materialised on first read
                try:
                    private = object.__getattribute__(self, "__pydantic_private__")
                except AttributeError:  # not initialised yet (unpickling)
                    private = None
                if private and private.get("_node_source") is not None:
                    return self.materialise().__dict__[name]
            return super().__getattr__(name)

    @model_serializer(mode="wrap")
    def _serialise_in_full(self, handler: SerializerFunctionWrapHandler):  # also nested in another contract
        return handler(self.materialise())

    def __getstate__(self) -> dict[Any, Any]:  # another process gets the full map, never the source
        self.materialise()
        return super().__getstate__()

    def __deepcopy__(self, memo: dict[int, Any] | None = None) -> AeroMap:
        self.materialise()
        return super().__deepcopy__(memo)

    def __iter__(self):
        self.materialise()
        return super().__iter__()

    def __repr_args__(self):
        self.materialise()
        return super().__repr_args__()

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
