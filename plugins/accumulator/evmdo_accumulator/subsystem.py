"""The accumulator subsystem: pack model (eq. 3.7-3.12) and local optimizer (problem 4.6)."""

from __future__ import annotations

import time
from collections.abc import Mapping
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

from evmdo.contracts import (
    ROLE_ACCUMULATOR,
    BatteryProperties,
    CategoricalVariable,
    DesignValue,
    Evaluation,
    IntegerVariable,
    OutputSpec,
    Response,
    SubsystemSpec,
    TargetSpec,
    Targets,
    VehicleContribution,
)
from evmdo.errors import InputError
from evmdo.subsystem import Subsystem

from .cells import DEFAULT_CELLS_PATH, cached_cells
from .design_space import BOUNDS, COUNT_NAMES, design_space
from .exhaustive import solve_exhaustive
from .location import DEFAULT_LOCATION_PATH, load_location, pack_cog_m
from .nomad_solver import solve_nomad
from .pack import pack_outputs
from .penalty import penalised_targets, target_penalty
from .problem import AccumulatorOptions, PackTargets, design_constraints, target_constraints
from .spec_text import COUNT_DESCRIPTIONS, OUTPUTS, TARGETS

try:
    VERSION = version("evmdo-accumulator")
except PackageNotFoundError:  # a source tree that is not installed
    VERSION = "0.0.0"

SOLVERS = ("exhaustive", "nomad")
BASELINE = {"cell": "TP6000", "n_parallel": 2, "n_bundles_width": 3, "n_bundles_length": 8,
            "n_modules_width": 2, "n_modules_length": 3}


class AccumulatorSubsystem(Subsystem):
    """Battery pack of pouch cells in parallel bundles and modules; maximises energy density.

    :param cells_path: a team's own cell database (YAML, see ``data/cells.yaml``).
    :param location_path: a team's own pack location (YAML, see ``data/pack_location.yaml``).
    """

    def __init__(self, cells_path: str | Path | None = None, location_path: str | Path | None = None):
        self.cells = cached_cells(str(cells_path or DEFAULT_CELLS_PATH))
        self.location = load_location(location_path or DEFAULT_LOCATION_PATH)
        self._spec = self._build_spec()

    def _build_spec(self) -> SubsystemSpec:
        variables = [CategoricalVariable(name="cell", levels=list(self.cells.names), description="Cell type T_C.")]
        variables += [IntegerVariable(name=name, lower=BOUNDS[name][0], upper=BOUNDS[name][1],
                                      description=COUNT_DESCRIPTIONS[name]) for name in COUNT_NAMES]
        return SubsystemSpec(
            name="accumulator", version=VERSION,
            description="Pouch-cell battery pack: voltage, energy, power, size and mass; maximises volumetric energy density.",
            design_variables=variables, targets=[TargetSpec(**t) for t in TARGETS],
            outputs=[OutputSpec(**o) for o in OUTPUTS], baseline_design=dict(BASELINE),
            example_targets={"voltage_target_V": 600.0, "energy_target_Wh": 6300.0, "min_charge_power_W": 30000.0},
            impossible_targets={"voltage_target_V": 600.0, "energy_target_Wh": 12000.0, "min_charge_power_W": 30000.0},
            solvers=list(SOLVERS),
        )

    @property
    def spec(self) -> SubsystemSpec:
        return self._spec

    def evaluate(self, design: Mapping[str, DesignValue], state: Mapping[str, float] | None = None) -> Evaluation:
        """Outputs of one design and its target-free constraints at the thesis's limits."""
        return self._evaluation(self.check_design(design), AccumulatorOptions())

    def _evaluation(self, design: dict, options: AccumulatorOptions) -> Evaluation:
        counts = {name: float(design[name]) for name in COUNT_NAMES}
        outputs = pack_outputs(self.cells, self.cells.index(design["cell"]), *counts.values())
        constraints = design_constraints(outputs, counts, options)
        return Evaluation(design=design, outputs={k: float(v) for k, v in outputs.items()},
                          constraints={k: float(v) for k, v in constraints.items()})

    def optimize(self, targets: Targets) -> Response:
        """Problem 4.6 for ``targets``: certified by enumeration (default) or by NOMAD."""
        started = time.perf_counter()
        options = AccumulatorOptions.parse(targets.options)
        try:
            values = self.spec.validate_targets(targets.values)
        except ValueError as error:
            raise InputError(str(error), key="values") from None
        solver = targets.solver or SOLVERS[0]
        if solver not in SOLVERS:
            raise InputError(f"unknown solver; choose one of {list(SOLVERS)}", key="solver", value=solver)
        if targets.fixed_design is not None:
            design = self.check_design(targets.fixed_design)
            return self._respond(design, targets, values, options, started, 1, solver, "evaluated")
        space = design_space(self.cells)
        if solver == "exhaustive":
            result = solve_exhaustive(space, targets, options)
        else:
            start = self.check_design(targets.start_design or self.spec.baseline_design)
            result = solve_nomad(space, targets, options, space.index_of(start))
        return self._respond(space.design(result.index), targets, values, options, started, result.evaluations,
                             solver, "optimized")

    def _respond(self, design: dict, targets: Targets, values: dict, options: AccumulatorOptions, started: float,
                 evaluations: int, solver: str, status: str) -> Response:
        evaluation = self._evaluation(design, options)
        pack_targets = PackTargets.from_values(values)
        g = target_constraints({k: float(v) for k, v in evaluation.outputs.items()}, pack_targets, options,
                               penalised_targets(targets))
        objective = -evaluation.outputs["energy_density_Wh_per_in3"]
        if penalised_targets(targets):
            objective += float(target_penalty(evaluation.outputs, targets))
        return self.respond(evaluation, targets, target_constraints={k: float(v) for k, v in g.items()},
                            objective=objective, evaluations=evaluations, started=started, solver=solver,
                            status=status)

    def vehicle_contribution(self, evaluation: Evaluation, role: str) -> VehicleContribution | None:
        """The pack as the vehicle sees it, with its centre of gravity (sprung mass)."""
        if role != ROLE_ACCUMULATOR:
            return None
        out = evaluation.outputs
        battery = BatteryProperties(
            voltage_V=out["voltage_V"], energy_Wh=out["energy_Wh"], discharge_power_W=out["discharge_power_W"],
            charge_power_W=out["charge_power_W"], mass_kg=out["mass_kg"],
            cog_m=pack_cog_m(out["height_in"], self.location))
        return VehicleContribution(role=role, battery=battery)
