"""The accumulator subsystem: pack model (eq. 3.7-3.12) and local optimizer (problem 4.6)."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from evmdo.contracts import (
    ROLE_ACCUMULATOR,
    BatteryProperties,
    CategoricalVariable,
    DesignValue,
    Evaluation,
    IntegerVariable,
    OutputSpec,
    SubsystemSpec,
    VehicleContribution,
)
from evmdo.plugins import distribution_version
from evmdo.protocol import LocalProblem, Solution
from evmdo.subsystem import Subsystem

from .cells import DEFAULT_CELLS_PATH, cached_cells
from .design_space import BOUNDS, COUNT_NAMES, design_space
from .exhaustive import solve_exhaustive
from .location import DEFAULT_LOCATION_PATH, load_location, pack_cog_m
from .nomad_solver import solve_nomad
from .pack import pack_outputs
from .problem import TARGET_SPECS, AccumulatorOptions, design_constraints
from .spec_text import COUNT_DESCRIPTIONS, OUTPUTS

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
        variables: list[CategoricalVariable | IntegerVariable] = [
            CategoricalVariable(name="cell", levels=list(self.cells.names), description="Cell type T_C.")]
        variables += [IntegerVariable(name=name, lower=BOUNDS[name][0], upper=BOUNDS[name][1],
                                      description=COUNT_DESCRIPTIONS[name]) for name in COUNT_NAMES]
        return SubsystemSpec(
            name="accumulator", version=distribution_version("evmdo-accumulator"),
            description="Pouch-cell battery pack: voltage, energy, power, size and mass; maximises volumetric energy density.",
            design_variables=variables, targets=list(TARGET_SPECS),
            outputs=[OutputSpec(**o) for o in OUTPUTS], baseline_design=dict(BASELINE),
            example_targets={"voltage_target_V": 600.0, "energy_target_Wh": 6300.0, "min_charge_power_W": 30000.0},
            impossible_targets={"voltage_target_V": 600.0, "energy_target_Wh": 12000.0, "min_charge_power_W": 30000.0},
            solvers=list(SOLVERS), options_model=AccumulatorOptions,
        )

    @property
    def spec(self) -> SubsystemSpec:
        return self._spec

    def evaluate(self, design: Mapping[str, DesignValue], state: Mapping[str, float] | None = None,
                 options: AccumulatorOptions | None = None) -> Evaluation:
        """Outputs of one design and its target-free constraints under the options (the defaults, rules on, when None)."""
        return self.evaluate_checked(self.check_design(design), state, options)

    def evaluate_checked(self, design: dict[str, DesignValue], state: Mapping[str, float] | None = None,
                         options: AccumulatorOptions | None = None) -> Evaluation:
        """:meth:`evaluate` of a design ``check_design`` returned (the core's protocol checked it already)."""
        checked, options = design, options or AccumulatorOptions()
        counts = {name: float(checked[name]) for name in COUNT_NAMES}
        per_module_kg, per_cell_kg = options.non_cell_masses_kg()
        outputs = pack_outputs(self.cells, self.cells.index(str(checked["cell"])), counts["n_parallel"],
                               counts["n_bundles_width"], counts["n_bundles_length"], counts["n_modules_width"],
                               counts["n_modules_length"], per_module_kg, per_cell_kg)
        constraints = design_constraints(outputs, counts, options)
        return Evaluation(design=checked, outputs={k: float(v) for k, v in outputs.items()},
                          constraints={k: float(v) for k, v in constraints.items()})

    def objective(self, outputs: Mapping[str, Any], options: AccumulatorOptions | None = None) -> Any:
        """Problem 4.6 maximises the volumetric energy density E_d."""
        return -outputs["energy_density_Wh_per_in3"]

    def solve(self, problem: LocalProblem[AccumulatorOptions]) -> Solution:
        """Certified by enumeration (default) or NOMAD, for parity with the thesis."""
        space = design_space(self.cells)
        if problem.solver == "exhaustive":
            result = solve_exhaustive(space, problem)
        else:
            result = solve_nomad(space, problem, space.index_of(problem.start_design))
        return Solution(design=space.design(result.index), evaluations=result.evaluations)

    def vehicle_contribution(self, evaluation: Evaluation, role: str) -> VehicleContribution | None:
        """The pack as the vehicle sees it, with its centre of gravity (sprung mass)."""
        if role != ROLE_ACCUMULATOR:
            return None
        out = evaluation.outputs
        battery = BatteryProperties(
            voltage_V=out["voltage_V"], energy_Wh=out["energy_Wh"], discharge_power_W=out["discharge_power_W"],
            charge_power_W=out["charge_power_W"], mass_kg=out["mass_kg"],
            cog_m=pack_cog_m(evaluation.scalar("height_in"), self.location),
            open_circuit_voltage_V=out.get("open_circuit_voltage_V"), internal_resistance_ohm=out.get("internal_resistance_ohm", 0.0))
        return VehicleContribution(role=role, battery=battery)
