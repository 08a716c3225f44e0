"""The aero department's local optimizer: NOMAD over the three angles at a reference state.

Objective: the most downforce (``max_downforce``) or the best lift-to-drag ratio
(``max_lift_to_drag``) at ``options`` reference speed and ride heights. Targets from the
system are relaxed constraints (g <= 0) in the nested formulation; a target that carries a
multiplier or weight is instead priced into the objective with the augmented-Lagrangian
penalty ``v c + (w c)^2``, ``c = target - output``.
"""

from __future__ import annotations

import time
from typing import TYPE_CHECKING, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError

from evmdo.contracts import Evaluation, Response, Targets
from evmdo.errors import InputError
from evmdo.optimize import nomad_minimize

from .standin import ELEMENTS

if TYPE_CHECKING:
    from .subsystem import AeroSubsystem

DEFAULT_BUDGET = 100


class AeroOptions(BaseModel):
    """``Targets.options`` accepted by the aero subsystem."""

    model_config = ConfigDict(extra="forbid")
    objective: Literal["max_downforce", "max_lift_to_drag"] = Field("max_downforce", description="What the angles maximise.")
    speed_mps: float | None = Field(None, description="Reference speed, m/s; the settings' reference speed when omitted.")
    ride_height_front_mm: float | None = Field(None, description="Reference front ride height, mm; static when omitted.")
    ride_height_rear_mm: float | None = Field(None, description="Reference rear ride height, mm; static when omitted.")
    share_tolerance: float = Field(0.005, ge=0.0, description="Allowed |front share - target| for front_downforce_share_target.")

    def state(self) -> dict[str, float]:
        return {k: v for k, v in self.model_dump().items() if k in ("speed_mps", "ride_height_front_mm", "ride_height_rear_mm") and v is not None}


def parse_options(raw: dict) -> AeroOptions:
    try:
        return AeroOptions.model_validate(raw)
    except ValidationError as error:
        first = error.errors()[0]
        key = ".".join(str(p) for p in first["loc"])
        raise InputError(first["msg"], key=f"options.{key}", value=first.get("input")) from None


def target_constraints(outputs: dict[str, float], values: dict[str, float], tolerance: float) -> dict[str, float]:
    """Relaxed target constraints, g <= 0 when met, in each target's unit."""
    constraints = {}
    if "drag_area_target_m2" in values:
        constraints["drag_area_target_m2"] = outputs["drag_area_m2"] - values["drag_area_target_m2"]
    if "downforce_area_target_m2" in values:
        constraints["downforce_area_target_m2"] = values["downforce_area_target_m2"] - outputs["downforce_area_m2"]
    if "front_downforce_share_target" in values:
        constraints["front_downforce_share_target"] = abs(outputs["front_downforce_share"] - values["front_downforce_share_target"]) - tolerance
    return constraints


def objective_value(outputs: dict[str, float], objective: str) -> float:
    """The quantity minimised: minus C_L A (m^2) or minus C_L A / C_D A."""
    if objective == "max_lift_to_drag":
        return -outputs["downforce_area_m2"] / outputs["drag_area_m2"]
    return -outputs["downforce_area_m2"]


_OUTPUT_OF = {"drag_area_target_m2": "drag_area_m2", "downforce_area_target_m2": "downforce_area_m2",
              "front_downforce_share_target": "front_downforce_share"}


def penalty(outputs: dict[str, float], targets: Targets) -> float:
    """Augmented-Lagrangian penalty of the targets that carry a multiplier or a weight."""
    total = 0.0
    for name in set(targets.multipliers) | set(targets.weights):
        if name in targets.values:
            c = targets.values[name] - outputs[_OUTPUT_OF[name]]
            total += targets.multipliers.get(name, 0.0) * c + (targets.weights.get(name, 0.0) * c) ** 2
    return total


def optimize_aero(subsystem: "AeroSubsystem", targets: Targets) -> Response:
    """Answer ``targets`` with NOMAD (or evaluate ``targets.fixed_design``)."""
    started = time.perf_counter()
    options = parse_options(targets.options)
    values = subsystem.spec.validate_targets(targets.values) if targets.values else {}
    if targets.solver not in (None, *subsystem.spec.solvers):
        raise InputError(f"unknown solver {targets.solver!r}; the aero subsystem offers {subsystem.spec.solvers}", key="solver")
    state = subsystem.check_state(options.state())
    priced = (set(targets.multipliers) | set(targets.weights)) & set(values)
    constrained = {k: v for k, v in values.items() if k not in priced}

    def assess(design: dict[str, float]) -> tuple[Evaluation, float, dict[str, float]]:
        outputs = subsystem.evaluate_many([design], state)[0]
        evaluation = Evaluation(design=design, outputs=outputs, constraints={})
        objective = objective_value(outputs, options.objective) + penalty(outputs, targets)
        return evaluation, objective, target_constraints(outputs, constrained, options.share_tolerance)

    if targets.fixed_design is not None:
        evaluation, objective, constraints = assess(subsystem.check_design(targets.fixed_design))
        return subsystem.respond(evaluation, targets, target_constraints=constraints, objective=objective, evaluations=1,
                                 started=started, solver="nomad", status="evaluated")

    start = subsystem.check_design(targets.start_design or subsystem.spec.baseline_design)
    names = list(ELEMENTS)

    def blackbox(x: list[float]):
        _, objective, constraints = assess(dict(zip(names, x)))
        return objective, list(constraints.values())

    variables = [subsystem.spec.variable(n) for n in names]
    result = nomad_minimize(blackbox, [start[n] for n in names], [v.lower for v in variables], [v.upper for v in variables],
                            n_constraints=len(constrained), budget=targets.budget or DEFAULT_BUDGET, seed=targets.seed)
    chosen = result.x_best or result.x_least_infeasible or [start[n] for n in names]
    # NOMAD works on its own mesh; keep the design inside the declared bounds exactly
    design = subsystem.check_design({n: min(max(float(v), var.lower), var.upper) for n, v, var in zip(names, chosen, variables)})
    evaluation, objective, constraints = assess(design)
    return subsystem.respond(evaluation, targets, target_constraints=constraints, objective=objective,
                             evaluations=result.evaluations, started=started, solver="nomad")
