"""The gear train's settings in ``Targets.options`` (validated here, not by the core)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from evmdo.errors import InputError

from .data import packaged_json


def _default_material() -> str:
    return packaged_json("materials.json")["default"]


class GearTrainOptions(BaseModel):
    """Plugin-specific settings of the local problem (4.11)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    ratio_slack: float = Field(0.5, gt=0, description="SV_G: |GR - GR_T| <= SV_G (eq. 4.16).")
    max_outer_diameter_in: float = Field(5.5, gt=0, description="Largest outer diameter d_o of the ring, in.")
    material: str = Field(default_factory=_default_material, description="Gear steel, a key of data/materials.json.")
    spectrum_path: str | None = Field(None, description="MotorLoadSpectrum JSON file; the packaged autocross x 440 spectrum when omitted.")
    planets: int = Field(3, ge=3, le=6, description="Number of equally spaced stepped planets.")


def parse_options(options: Mapping[str, Any] | None) -> GearTrainOptions:
    """Validate ``Targets.options``, raising a one-line InputError naming the key and value."""
    try:
        return GearTrainOptions.model_validate(dict(options or {}))
    except ValidationError as error:
        first = error.errors()[0]
        key = ".".join(str(p) for p in first["loc"])
        raise InputError(f"{first['msg']}, got {first.get('input')!r}", source="geartrain options",
                         key=key, value=first.get("input")) from None
