"""The aero department as an evmdo subsystem: spec, evaluation at a state, aero map, local objective and solver."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from evmdo.contracts import (
    ROLE_AERO,
    DesignValue,
    Evaluation,
    OutputSpec,
    OutputValue,
    RealVariable,
    SubsystemSpec,
    TargetSpec,
    VehicleContribution,
)
from evmdo.errors import InputError
from evmdo.optimize import nomad_solve
from evmdo.plugins import distribution_version
from evmdo.protocol import LocalProblem, Solution
from evmdo.subsystem import Subsystem

from .aeromap import build_aero_map
from .options import DEFAULT_BUDGET, STATE_KEYS, AeroOptions, objective_value
from .settings import load_settings
from .standin import ELEMENTS
from .surrogate import AeroSurrogate, resolve_surrogate, surrogate_path

ANGLE_BOUNDS_DEG = (-4.0, 4.0)
STATE_RANGE_MARGIN = 0.02

_ELEMENT_TEXT = {"alpha_f3_deg": "Angle of attack of the third front-wing element.",
                 "alpha_r2_deg": "Angle of attack of the second rear-wing element.",
                 "alpha_r3_deg": "Angle of attack of the third rear-wing element."}


def build_spec() -> SubsystemSpec:
    return SubsystemSpec(
        name="aero", version=distribution_version("evmdo-aero"),
        description="External aerodynamics (thesis 3.3.1): Kriging surrogate of C_L A, C_D A and balance over angles, speed and ride heights.",
        design_variables=[RealVariable(name=n, unit="deg", lower=ANGLE_BOUNDS_DEG[0], upper=ANGLE_BOUNDS_DEG[1],
                                       description=_ELEMENT_TEXT[n]) for n in ELEMENTS],
        targets=[
            TargetSpec(name="drag_area_target_m2", unit="m^2", lower=1.0, upper=2.0, output="drag_area_m2", sense="at_most",
                       constraint_names={"above": "drag_area_target_m2"}, description="Largest C_D A allowed at the reference state."),
            TargetSpec(name="downforce_area_target_m2", unit="m^2", lower=3.0, upper=5.0, output="downforce_area_m2",
                       sense="at_least", constraint_names={"below": "downforce_area_target_m2"},
                           description="Smallest C_L A accepted at the reference state."),
            TargetSpec(name="front_downforce_share_target", unit="1", lower=0.3, upper=0.7, output="front_downforce_share",
                       sense="equal", tolerance_option="share_tolerance",
                       description="Front axle share of downforce to match within options.share_tolerance."),
        ],
        outputs=[
            OutputSpec(name="downforce_area_m2", unit="m^2", description="C_L A at the state, positive for downforce."),
            OutputSpec(name="drag_area_m2", unit="m^2", description="C_D A at the state."),
            OutputSpec(name="front_downforce_share", unit="1", description="Share of the downforce on the front axle."),
            OutputSpec(name="downforce_N", unit="N", description="Downforce at the state's speed and the settings' air density."),
            OutputSpec(name="drag_N", unit="N", description="Drag at the state's speed and the settings' air density."),
        ],
        baseline_design={n: 0.0 for n in ELEMENTS},
        example_targets={"drag_area_target_m2": 1.53},
        impossible_targets={"drag_area_target_m2": 1.2},
        solvers=["nomad"],
        options_model=AeroOptions,
    )


class AeroSubsystem(Subsystem):
    """The aero subsystem on a persisted surrogate.

    Which surrogate: ``surrogate_path`` (a study's or vehicle file's ``data: {surrogate: ...}``,
    see :meth:`with_data`), else ``$EVMDO_AERO_SURROGATE``, else the packaged one: a file
    setting wins over the environment variable.
    """

    def __init__(self, surrogate_path: str | Path | None = None):
        self._spec = build_spec()
        self._surrogate_path = surrogate_path
        self._surrogate: AeroSurrogate | None = None

    def with_data(self, data: Mapping[str, Any]) -> AeroSubsystem:
        """This subsystem on the surrogate ``data['surrogate']`` names: a path, or a surrogate shipped in evmdo_aero/data."""
        unknown = sorted(set(data) - {"surrogate"})
        if unknown:
            raise InputError("unknown data file; the aero plugin reads: surrogate", key=f"data.{unknown[0]}")
        if "surrogate" not in data:
            return self
        path = resolve_surrogate(data["surrogate"])
        try:
            AeroSurrogate.load(path)  # a bad file is an error now, before any run exists
        except InputError as error:
            raise InputError(str(error), key="data.surrogate", value=data["surrogate"]) from None
        return AeroSubsystem(path)

    def data_files(self) -> dict[str, Path]:
        """The surrogate in use and the DOE it is conditioned on."""
        return {"surrogate": surrogate_path(self._surrogate_path), "surrogate_training_data": self.surrogate.training_csv}

    @property
    def spec(self) -> SubsystemSpec:
        return self._spec

    @property
    def surrogate(self) -> AeroSurrogate:
        if self._surrogate is None:  # smt is slow to import: load on first use
            self._surrogate = AeroSurrogate.load(self._surrogate_path)
        return self._surrogate

    def check_state(self, state: Mapping[str, float] | None) -> dict[str, float]:
        """The state with defaults (reference speed, static ride heights), checked against the DOE's ranges."""
        if state is not None and not isinstance(state, Mapping):
            raise InputError(f"state must be a mapping of {list(STATE_KEYS)}, got {type(state).__name__}", key="state")
        checked = load_settings().reference_state()
        if not state:  # the reference state itself (a study's usual options)
            return checked
        unknown = sorted(set(state) - set(STATE_KEYS))
        if unknown:
            raise InputError(f"unknown state variable(s) {unknown}; accepted: {list(STATE_KEYS)}", key="state")
        ranges = self.surrogate.document["input_ranges"]
        for key, value in state.items():
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
                raise InputError(f"must be a finite number, got {value!r}", key=f"state.{key}", value=value)
            lower, upper = ranges[key]
            # Latin-hypercube samples stop just short of the bounds; allow that sliver, no real extrapolation
            margin = STATE_RANGE_MARGIN * (upper - lower)
            lower, upper = round(lower - margin, 6), round(upper + margin, 6)
            if not lower <= value <= upper:
                raise InputError(f"{value} is outside the surrogate's training range [{lower}, {upper}]", key=f"state.{key}", value=value)
            checked[key] = float(value)
        return checked

    def evaluate(self, design: Mapping[str, DesignValue], state: Mapping[str, float] | None = None,
                 options: AeroOptions | None = None) -> Evaluation:
        """Outputs at ``state``, else at the options' reference state (the settings' when not set)."""
        return self.evaluate_checked(self.check_design(design), state, options)

    def evaluate_checked(self, design: dict[str, DesignValue], state: Mapping[str, float] | None = None,
                         options: AeroOptions | None = None) -> Evaluation:
        """:meth:`evaluate` of a design ``check_design`` returned (the core's protocol checked it already)."""
        if state is None and options is not None:
            state = options.state()
        predicted = self.evaluate_many([{n: float(design[n]) for n in ELEMENTS}], self.check_state(state))[0]
        outputs: dict[str, OutputValue] = dict(predicted)
        # the checked design and outputs made here, floats: constructed, as validating them would give the same
        return Evaluation.model_construct(design=dict(design), outputs=outputs, constraints={})

    def evaluate_many(self, designs: list[Mapping[str, float]], state: Mapping[str, float]) -> list[dict[str, float]]:
        """Outputs of already-checked designs at one checked state, in one surrogate call."""
        points = np.array([[d[n] for n in ELEMENTS] + [state[k] for k in STATE_KEYS] for d in designs], dtype=float)
        predicted = self.surrogate.predict(points)
        dynamic_pressure = 0.5 * load_settings().air_density_kgpm3 * state["speed_mps"] ** 2
        results = []
        for i in range(len(designs)):
            downforce, drag = float(predicted["downforce_area_m2"][i]), float(predicted["drag_area_m2"][i])
            results.append({"downforce_area_m2": downforce, "drag_area_m2": drag,
                            "front_downforce_share": float(predicted["front_downforce_share"][i]),
                            "downforce_N": downforce * dynamic_pressure, "drag_N": drag * dynamic_pressure})
        return results

    def objective(self, outputs: Mapping[str, Any], options: AeroOptions | None = None) -> Any:
        return objective_value(outputs, (options or AeroOptions()).objective)

    def solve(self, problem: LocalProblem[AeroOptions]) -> Solution:
        """NOMAD over the three angles at the reference state."""
        return nomad_solve(problem, default_budget=DEFAULT_BUDGET)

    def vehicle_contribution(self, evaluation: Evaluation, role: str) -> VehicleContribution | None:
        if role != ROLE_AERO:
            return None
        design = self.check_design(evaluation.design)
        angles = {n: float(design[n]) for n in ELEMENTS}
        # lazy: the lap simulator computes only the map nodes it reads; anything else sees the full map
        return VehicleContribution(role=ROLE_AERO, aero_map=build_aero_map(self.surrogate, angles, lazy=True))
