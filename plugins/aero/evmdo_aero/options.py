"""What the aero department optimises, and the options a study may set (``Targets.options``).

Objective: the most downforce (``max_downforce``) or the best lift-to-drag ratio
(``max_lift_to_drag``) at the options' reference speed and ride heights. The core runs the
rest of the local problem: targets become relaxed constraints, or are priced by the
augmented Lagrangian when they carry a multiplier or weight.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

STATE_KEYS = ("speed_mps", "ride_height_front_mm", "ride_height_rear_mm")
DEFAULT_BUDGET = 100


class AeroOptions(BaseModel):
    """``Targets.options`` accepted by the aero subsystem."""

    model_config = ConfigDict(extra="forbid", frozen=True)
    objective: Literal["max_downforce", "max_lift_to_drag"] = Field("max_downforce", description="What the angles maximise.")
    speed_mps: float | None = Field(None, description="Reference speed, m/s; the settings' reference speed when omitted.")
    ride_height_front_mm: float | None = Field(None, description="Reference front ride height, mm; static when omitted.")
    ride_height_rear_mm: float | None = Field(None, description="Reference rear ride height, mm; static when omitted.")
    share_tolerance: float = Field(0.005, ge=0.0, description="Allowed |front share - target| for front_downforce_share_target.")

    def state(self) -> dict[str, float]:
        """The reference state the options set (the rest defaults to the settings' reference state)."""
        return {key: getattr(self, key) for key in STATE_KEYS if getattr(self, key) is not None}


def objective_value(outputs: Mapping[str, Any], objective: str) -> Any:
    """The quantity minimised: minus C_L A (m^2) or minus C_L A / C_D A."""
    if objective == "max_lift_to_drag":
        return -outputs["downforce_area_m2"] / outputs["drag_area_m2"]
    return -outputs["downforce_area_m2"]
