"""Chassis, tire and motor parameters: shipped defaults, overridden per vehicle.

Defaults live in ``data/vehicle.yaml``, ``data/tire.yaml`` and ``data/motor.yaml``.
``VehicleAssembly.chassis`` may override any of them with the same keys (``tire`` and ``motor``
as nested mappings, or as the name of a YAML file holding them: a path, else a shipped file
by that name); unknown keys and bad values raise :class:`evmdo.errors.InputError`. File names
inside a tire or motor file are relative to that file, then to the shipped data.
"""

from __future__ import annotations

import json
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, model_validator

from evmdo.cache import BoundedCache
from evmdo.errors import InputError
from evmdo.io import parse_model, resolve_paths

Vector3 = tuple[float, float, float]


class _Parameters(BaseModel):
    # NaN and infinite parameters are refused here, not discovered deep inside the solver
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class TireParameters(_Parameters):
    """Peak-force model of figure 3.7: mu(Fz) = mu_reference + sensitivity (Fz - fz_reference)."""

    source: str = Field("", description="Where the coefficients come from.")
    fz_reference_N: float = Field(..., gt=0, description="Load at which the reference friction applies, N.")
    mu_x_reference: float = Field(..., gt=0, description="Peak longitudinal friction at the reference load, 1.")
    mu_y_reference: float = Field(..., gt=0, description="Peak lateral friction at the reference load, 1.")
    mu_x_load_sensitivity_1pN: float = Field(0.0, le=0, description="Change of mu_x per newton of load, 1/N (0 = none).")
    mu_y_load_sensitivity_1pN: float = Field(0.0, le=0, description="Change of mu_y per newton of load, 1/N (0 = none).")


class MotorParameters(_Parameters):
    """One of the four identical wheel motors."""

    source: str = Field("", description="Where the motor data come from.")
    speed_limit_rpm: float = Field(..., gt=0, description="Maximum motor speed, rpm.")
    torque_scale: float = Field(1.0, gt=0, description="Multiplier on the torque curve, 1.")
    torque_curve_file: str = Field(..., description="CSV speed_rpm,torque_Nm; relative paths are in the package data.")
    efficiency_map_file: str = Field(..., description="CSV efficiency grid torque x speed; relative paths are in the package data.")
    # The voltage model (motor_voltage.py): both tables hold at reference_voltage_V.
    reference_voltage_V: float = Field(600.0, gt=0, description="DC-link voltage at which both tables were measured, V.")
    base_speed_rpm: float = Field(..., gt=0, description="End of the constant-torque region at the reference voltage, rpm.")
    field_weakening_loss_W_s2: float = Field(0.0, ge=0, description="Field-weakening loss c (omega - omega_base)^2 in the map, W s^2 (0: none).")
    copper_loss_W_per_Nm2: float = Field(0.0, ge=0, description="Copper loss per N m^2 of torque; caps the field-weakening loss at the "
                                                                "full current's (0: no cap), W/N^2 m^2.")


class ChassisParameters(_Parameters):
    """Everything the simulator needs that no subsystem provides (table 3.1 and more)."""

    wheel_base_m: float = Field(..., gt=0)
    track_m: float = Field(..., gt=0)
    lateral_load_transfer_front: float = Field(..., ge=0, le=1, description="Front share of lateral load transfer.")
    heave_motion_ratio_front: float = Field(..., gt=0, description="Spring travel per unit wheel travel, front.")
    heave_motion_ratio_rear: float = Field(..., gt=0, description="Spring travel per unit wheel travel, rear.")
    heave_spring_stiffness_front_Npm: float = Field(..., gt=0)
    heave_spring_stiffness_rear_Npm: float = Field(..., gt=0)
    inverter_efficiency: float = Field(..., gt=0, le=1)
    driver_mass_kg: float = Field(..., ge=0)
    chassis_sprung_mass_kg: float = Field(..., ge=0, description="Sprung mass without accumulator and driver, kg.")
    sprung_cog_m: Vector3
    sprung_cog_height_m: float | None = Field(None, gt=0, description="Sprung CoG height, m: replaces sprung_cog_m's z when given "
                                                                      "(one number a --set can change).")
    unsprung_base_mass_kg: float = Field(..., ge=0, description="Unsprung mass without the gear trains, kg.")
    unsprung_cog_m: Vector3
    wheel_loaded_radius_m: float = Field(..., gt=0)
    gravity_mps2: float = Field(..., gt=0)
    rolling_resistance_coefficient: float = Field(..., ge=0)
    default_downforce_area_m2: float = Field(..., description="C_L*A without an aero component, m^2.")
    default_drag_area_m2: float = Field(..., ge=0, description="C_D*A without an aero component, m^2.")
    default_front_downforce_share: float = Field(..., ge=0, le=1)
    regeneration_limit: Literal["power_limit", "charge_power"] = Field(
        "power_limit", description="Cap on regenerated battery power: the vehicle power limit (eq. 3.14) or the accumulator's charge power.")
    tire: TireParameters
    motor: MotorParameters

    @model_validator(mode="before")
    @classmethod
    def _cog_height(cls, data: Any) -> Any:
        height = data.get("sprung_cog_height_m") if isinstance(data, dict) else None
        if height is not None and isinstance(data.get("sprung_cog_m"), (list, tuple)) and len(data["sprung_cog_m"]) == 3:
            data = {**data, "sprung_cog_m": (*data["sprung_cog_m"][:2], height)}
        return data


@lru_cache(maxsize=64)
def data_path(name: str) -> Path:
    """A file shipped in ``evmdo_lapsim/data``, or ``name`` itself when it is a path that exists."""
    candidate = Path(name)
    if candidate.is_absolute() or candidate.exists():
        return candidate
    return Path(str(resources.files("evmdo_lapsim") / "data" / name))


def read_yaml(name: str) -> dict[str, Any]:
    """A YAML mapping by path or shipped name, its relative file names resolved next to it."""
    path = data_path(name)
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as error:
        raise InputError(f"cannot read {path}: {error}") from None
    if not isinstance(data, dict):
        raise InputError(f"expected a mapping, got {type(data).__name__}", source=str(path))
    return resolve_paths(data, path.parent)


def _component_files(overrides: dict[str, Any]) -> dict[str, Any]:
    """``tire`` / ``motor`` given as a file name replaced by that file's mapping."""
    resolved = dict(overrides)
    for key in ("tire", "motor"):
        name = resolved.get(key)
        if isinstance(name, str):
            if not data_path(name).is_file():
                raise InputError(f"file not found, neither as a path nor as a shipped file (value {name!r})",
                                 key=f"chassis.{key}", value=name)
            resolved[key] = read_yaml(name)
    return resolved


@lru_cache(maxsize=1)
def _defaults() -> dict[str, Any]:
    merged = read_yaml("vehicle.yaml")
    merged["tire"] = read_yaml("tire.yaml")
    merged["motor"] = read_yaml("motor.yaml")
    return merged


def _merge(base: dict[str, Any], overrides: dict[str, Any]) -> dict[str, Any]:
    merged = dict(base)
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = _merge(merged[key], value)
        else:
            merged[key] = value
    return merged


def chassis_parameters(overrides: dict[str, Any] | None = None) -> ChassisParameters:
    """Shipped defaults with ``overrides`` (``VehicleAssembly.chassis``) applied.

    The (frozen) parameters of overrides that name no tire or motor file are parsed once per
    process and kept: a study sends the same chassis with every evaluation.
    """
    overrides = overrides or {}
    try:
        key = None if any(isinstance(overrides.get(name), str) for name in ("tire", "motor")) else json.dumps(overrides, sort_keys=True)
    except (TypeError, ValueError):  # not JSON (a caller's own objects): parsed every time
        key = None
    cached = _PARSED.get(key) if key is not None else None
    if cached is None:
        cached = parse_model(ChassisParameters, _merge(_defaults(), _component_files(overrides)), "vehicle chassis")
        if key is not None:
            _PARSED.put(key, cached)
    return cached


#: Chassis parameters by their overrides' JSON text (a few per process: the study's, the baseline's).
_PARSED: BoundedCache[ChassisParameters] = BoundedCache(32)
