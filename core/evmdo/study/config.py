"""A vehicle-level study as a file: variables, how they drive the subsystems, the objective.

The study file describes the system problem entirely, so a department's new plugin joins a
study by adding a section, with no change to the core. ``extends`` merges a base file (the
thesis's vehicle problem lives in ``examples/studies/vehicle_problem.yaml``).
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any, Literal, get_args

from pydantic import ConfigDict, Field, field_validator, model_validator

from ..atc.coupling import COUPLED_PREFIX, CouplingSettings
from ..competition import SECTION as COMPETITION, competition_from
from ..contracts import EVENTS, Competition, Contract, DesignValue, PowertrainSettings, default_competition
from ..contracts.subsystem import first_non_finite
from ..errors import InputError
from ..io import apply_overrides, load_document, load_yaml, merge_mappings, parse_model
from .objectives import ObjectiveSpec, check_objectives
from .reference import ReferenceLink, load_reference
from .setup_search import SetupSearchSettings

EventName = Literal["acceleration", "skidpad", "autocross", "endurance", "efficiency"]

#: NOMAD's block size when a study names none: a constant, so that a study's result does not
#: depend on how many workers evaluate it (4 keeps the reference machine's two workers busy).
DEFAULT_BLOCK_SIZE = 4
FINITE = ConfigDict(allow_inf_nan=False)  # every number in a study file must be finite


class SystemVariable(Contract):
    """A system-level design variable (an element of x_veh); lower == upper holds it fixed."""

    model_config = FINITE

    name: str = Field(..., description="Variable name, referenced by subsystem targets and powertrain settings.")
    kind: Literal["real", "integer"] = Field("real", description="Real or integer.")
    lower: float = Field(..., description="Lower bound, in the variable's unit.")
    upper: float = Field(..., description="Upper bound, in the variable's unit.")
    start: float = Field(..., description="Starting value of the system optimizer (the baseline's value).")
    unit: str = Field("1", description="Physical unit.")
    description: str = Field("", description="What the variable is.")
    setup: bool = Field(False, description="A setup: the team may change it between events (wing angles, a power limit), unlike "
                                           "the hardware every event shares; only a setup may be per_event.")
    setup_events: list[EventName] | None = Field(None, description="Events a setup acts in (default: every event); a per-event "
                                                                   "search tunes it in these only.")
    per_event: bool = Field(False, description="One value per event (setups only), optimised for each event at each hardware point.")

    @model_validator(mode="after")
    def _inside(self) -> SystemVariable:
        if self.lower > self.upper:
            raise ValueError(f"{self.name}: lower {self.lower:g} exceeds upper {self.upper:g}")
        if not self.lower <= self.start <= self.upper:
            raise ValueError(f"{self.name}: start {self.start:g} is outside [{self.lower:g}, {self.upper:g}]")
        if self.kind == "integer" and not all(float(v).is_integer() for v in (self.lower, self.upper, self.start)):
            raise ValueError(f"{self.name}: an integer variable needs whole-number lower, upper and start")
        return self

    @property
    def fixed(self) -> bool:
        return self.lower == self.upper


class SubsystemLinkConfig(Contract):
    """How the system drives one subsystem role."""

    model_config = FINITE

    plugin: str | None = Field(None, description="Subsystem plugin; by default named like the role (or the role without its _suffix).")
    targets: dict[str, str | float | None] = Field(default_factory=dict,
                                                   description="Target name -> system variable name, constant value, or simulation output "
                                                               "'simulation.<event>.<quantity>' (a coupled target); null drops a target a base "
                                                               "file sends.")
    design_from: dict[str, str] = Field(default_factory=dict, description="Design variable -> system variable that sets it directly.")
    fixed_design: dict[str, DesignValue] | None = Field(None, description="Freeze the subsystem to this design instead of optimising it.")
    options: dict[str, Any] = Field(default_factory=dict, description="Subsystem options (slacks, limits, relaxations), validated by the plugin.")
    solver: str | None = Field(None, description="Local optimizer; the plugin's default when omitted.")
    budget: int | None = Field(None, ge=1, description="Local optimizer budget, for iterative solvers.")
    data: dict[str, Any] = Field(default_factory=dict,
                                 description="Data files the plugin reads instead of its shipped ones (e.g. aero: {surrogate: my.json}), "
                                             "relative to the study file; the baseline vehicle is evaluated with them too.")

    def section(self) -> dict[str, Any]:
        """The role's plugin selection as a vehicle file's section has it (``plugin``, ``data``)."""
        return {k: v for k, v in (("plugin", self.plugin), ("data", self.data)) if v}

    @model_validator(mode="after")
    def _drop_null_targets(self) -> SubsystemLinkConfig:
        self.__dict__["targets"] = {k: v for k, v in self.targets.items() if v is not None}
        bad = first_non_finite(self.options)
        if bad is not None:
            raise ValueError(f"options.{bad[0]} must be a finite number, got {bad[1]}")
        return self


class SweepConfig(Contract):
    """Run one study per fixed design of a role (the thesis's relaxed accumulator study)."""

    role: str = Field(..., description="The role whose design is swept.")
    designs: list[dict[str, DesignValue]] = Field(..., min_length=1, description="The fixed designs, one study each.")
    labels: list[str] | None = Field(None, description="Names of the designs in reports (default: design 1, 2, ...).")


class StudyConfig(Contract):
    """A vehicle-level study."""

    model_config = FINITE

    name: str = Field(..., description="Study name; the default run directory is runs/<name>.", pattern=r"^[A-Za-z0-9_.-]+$")
    description: str = Field("", description="What the study reproduces or asks.")
    baseline: str = Field(..., description="Vehicle file of the baseline, relative to the study file.")
    objective: dict[EventName, float] = Field(default_factory=dict,
                                              description="Event -> weight (finite, at least 0, one of them positive); the objective is minus the "
                                                          "weighted points. Exclusive with objectives.")
    objectives: list[ObjectiveSpec] | None = Field(None, min_length=2,
                                                   description="Two or more objectives, each with a sense: a Pareto study (NOMAD's "
                                                               "DMulti-MADS). Exclusive with objective.")
    variables: list[SystemVariable] = Field(..., min_length=1, description="System variables x_veh.")
    subsystems: dict[str, SubsystemLinkConfig] = Field(..., description="Role -> how the system drives it.")
    powertrain: dict[str, str | float] = Field(
        default_factory=dict,
        description="PowertrainSettings field -> system variable name or constant (a name for a choice: motor_voltage_model), "
                    "over the baseline vehicle's powertrain.")
    chassis: dict[str, Any] = Field(
        default_factory=dict,
        description="Simulator chassis overrides for every evaluated vehicle (the baseline too), over the baseline vehicle's chassis.")
    competition: Competition = Field(default_factory=default_competition,
                                     description="Competition every vehicle is scored at. In a study file, a partial section: it overrides the "
                                                 "baseline vehicle's, which overrides the defaults.")
    simulator: str | None = Field(None, description="Lap simulator plugin (the only installed one when omitted).")
    budget: int = Field(500, ge=1, description="System-level evaluation budget (NOMAD MAX_BB_EVAL).")
    seed: int = Field(0, ge=0, le=2**31 - 1, description="NOMAD seed; the same seed reproduces the run.")
    workers: int | None = Field(None, ge=1,
                                description="Local worker processes evaluating NOMAD blocks or swept studies (default: one per CPU core); never "
                                            "changes the result.")
    block_size: int = Field(DEFAULT_BLOCK_SIZE, ge=1, le=256,
                            description="Points NOMAD proposes at once (evaluated in parallel); part of the result, unlike the number of workers.")
    candidate_order: Literal["model", "last_success"] = Field(
        "model", description="How NOMAD orders a block's candidates: 'model' (a quadratic model of every cached point; "
                             "better early in a run, but it costs more per point the longer the run, about 4-7 ms past 1 000 "
                             "points) or 'last_success' (the direction of the last success, under 1 ms per point: for long "
                             "studies of a fast model); part of the result, like block_size.")
    evaluation_timeout_s: float = Field(600.0, gt=0,
                                        description="An evaluation still running after this many seconds is stopped and recorded as failed.")
    scheduler_timeout_s: float = Field(30.0, gt=0,
                                       description="How long to wait for a Dask scheduler to answer (connecting, or after losing it) before giving"
                                                   " up.")
    fix: dict[str, float] = Field(default_factory=dict,
                                  description="System variables held at a value instead of optimised (e.g. the targets of a frozen subsystem).")
    sweep: SweepConfig | None = Field(None, description="Run one study per fixed design of a role.")
    reference: ReferenceLink | None = Field(None,
                                            description="Published results the report compares with: a reference file (relative to the study file)"
                                                        " and its entry.")
    coupling: CouplingSettings = Field(default_factory=CouplingSettings,
                                       description="How coupled targets (sources 'simulation.<event>.<quantity>') are solved in each evaluation.")
    per_event: dict[str, bool] = Field(default_factory=dict,
                                       description="Variable -> true for one value per event, over the variables' own per_event (a study "
                                                   "extending a base marks its setups here).")
    setup_search: SetupSearchSettings = Field(default_factory=SetupSearchSettings,
                                              description="How each event's per-event setup is searched at each hardware point.")

    @field_validator("block_size", mode="before")
    @classmethod
    def _default_block(cls, value: Any) -> Any:
        return DEFAULT_BLOCK_SIZE if value is None else value  # runs recorded before the default was fixed

    @model_validator(mode="after")
    def _references(self) -> StudyConfig:
        names = {v.name for v in self.variables}
        if len(names) != len(self.variables):
            raise ValueError("variable names must be unique")
        if self.objectives is not None:
            if self.objective:
                raise ValueError("give either objective (weighted points) or objectives (a Pareto study), not both")
            check_objectives(self.objectives, list(self.subsystems))
            if self.sweep is not None:
                raise ValueError("objectives: a Pareto study cannot sweep (each member would have its own front)")
        elif not self.objective:
            raise ValueError("objective: required (event -> weight), unless the study gives objectives")
        negative = [event for event, weight in self.objective.items() if weight < 0]
        if negative:
            raise ValueError(f"objective.{negative[0]}: a weight must be at least 0, got {self.objective[negative[0]]:g}")
        if self.objective and not any(weight > 0 for weight in self.objective.values()):
            raise ValueError("objective: at least one weight must be positive")
        bounds = {v.name: v for v in self.variables}
        for name, value in self.fix.items():
            if name in bounds and not bounds[name].lower <= value <= bounds[name].upper:
                raise ValueError(f"fix.{name}: {value:g} is outside the variable's bounds "
                                 f"[{bounds[name].lower:g}, {bounds[name].upper:g}]")
        flags = {name: flag for name, flag in self.per_event.items() if name in names}  # unknown names: check_setups
        self.__dict__["variables"] = [v.model_copy(update={"per_event": flags[v.name]}) if v.name in flags else v
                                      for v in self.variables]
        # lower == upper holds a variable at that value (NOMAD cannot search a zero-width range)
        self.__dict__["fix"] = {**{v.name: v.lower for v in self.variables if v.fixed}, **self.fix}
        for role, link in self.subsystems.items():
            for target, source in link.targets.items():
                if isinstance(source, str) and source.startswith(COUPLED_PREFIX):
                    _check_coupled(f"subsystems.{role}.targets.{target}", source)
                elif isinstance(source, str) and source not in names:
                    raise ValueError(f"subsystems.{role}.targets.{target}: unknown system variable {source!r}")
            for design, source in link.design_from.items():
                if source not in names:
                    raise ValueError(f"subsystems.{role}.design_from.{design}: unknown system variable {source!r}")
        for key, source in self.powertrain.items():
            if key in PowertrainSettings.choice_fields():  # a name, not a variable: one of the setting's choices
                choices = get_args(PowertrainSettings.model_fields[key].annotation)
                if source not in choices:
                    raise ValueError(f"powertrain.{key}: {source!r} is not one of {', '.join(map(repr, choices))}")
            elif isinstance(source, str) and source not in names:
                raise ValueError(f"powertrain.{key}: unknown system variable {source!r}")
        unknown = set(self.fix) - names
        if unknown:
            raise ValueError(f"fix: unknown system variable(s) {sorted(unknown)}")
        if len(self.fix) == len(names):
            raise ValueError("fix: at least one system variable must stay free")
        if self.sweep is not None and self.sweep.role not in self.subsystems:
            raise ValueError(f"sweep.role: {self.sweep.role!r} is not one of the subsystems")
        unknown = set(self.coupling.start) - set(self.coupled_sources)
        if unknown:
            raise ValueError(f"coupling.start: {sorted(unknown)} set no target; coupled sources are {self.coupled_sources}")
        return self

    @property
    def free_variables(self) -> list[SystemVariable]:
        """The system optimiser's variables: neither fixed nor per-event."""
        return [v for v in self.variables if v.name not in self.fix and not v.per_event]

    @property
    def per_event_variables(self) -> list[SystemVariable]:
        """The setup variables that take one value per event (searched inside each evaluation)."""
        return [v for v in self.variables if v.per_event]

    @property
    def coupled_sources(self) -> list[str]:
        """Every ``simulation.<event>.<quantity>`` a target is coupled to."""
        return sorted({source for link in self.subsystems.values() for source in link.targets.values()
                       if isinstance(source, str) and source.startswith(COUPLED_PREFIX)})

    @property
    def events(self) -> list[str]:
        """The events each evaluation simulates: the objective's and those coupled targets read."""
        coupled = {source.split(".")[1] for source in self.coupled_sources}
        wanted = {event for objective in self.objectives or [] for event in objective.events}
        return [e for e in EVENTS if e in self.objective or e in coupled or e in wanted]

    @property
    def pareto(self) -> bool:
        """Several objectives: the study searches a Pareto front instead of one optimum."""
        return self.objectives is not None


def _check_coupled(key: str, source: str) -> None:
    parts = source.split(".")
    if len(parts) != 3 or parts[1] not in EVENTS or not parts[2]:
        raise ValueError(f"{key}: {source!r} must be simulation.<event>.<quantity> with an event in {list(EVENTS)}")


REPLACED_ON_EXTEND = frozenset({"objective", "objectives"})  # an extending study's objective replaces the base's


def _own_objective_kind(path: Path, data: dict[str, Any]) -> None:
    """A study that gives one kind of objective drops the other kind its base file gives."""
    own = load_yaml(path) if str(path) != "-" else {}
    if not isinstance(own, dict):
        return
    for kind, other in (("objectives", "objective"), ("objective", "objectives")):
        if kind in own and other not in own:
            data.pop(other, None)


def load_study(path: str | Path, overrides: Sequence[str] = ()) -> tuple[StudyConfig, Path]:
    """Load and validate a study file; returns the config and the baseline vehicle file's path.

    The study's ``competition`` section is merged over the baseline vehicle's section.
    """
    path = Path(path)
    data = load_document(path, replaced=REPLACED_ON_EXTEND)
    _own_objective_kind(path, data)  # before --set, which may give both kinds (an error then)
    data = apply_overrides(data, overrides, source=str(path))
    section = data.pop(COMPETITION, None)
    config = parse_model(StudyConfig, data, str(path))
    from .setups import check_setups  # a function-level import: evmdo.study.setups imports this module
    check_setups(config, str(path))
    baseline = (path.parent / config.baseline)
    if not baseline.is_file():
        raise InputError("baseline vehicle file not found", source=str(path), key="baseline", value=config.baseline)
    vehicle = load_document(baseline)
    baseline_section = vehicle.get(COMPETITION)
    competition_from(baseline_section, source=str(baseline))  # its own errors name its own file
    competition = competition_from(baseline_section, section, source=str(path))
    if config.reference is not None:
        load_reference(config.reference, str(path))  # a missing file or entry is an error now, not at report time
    return config.model_copy(update={"competition": competition, **vehicle_sections(vehicle, config, str(baseline))}), \
        baseline.resolve()


def vehicle_sections(vehicle: dict[str, Any], config: StudyConfig, source: str) -> dict[str, Any]:
    """The baseline vehicle's ``chassis`` and ``powertrain`` with the study's merged over them (like
    ``competition``): every vehicle the study scores, the baseline too, is that car with the study's changes."""
    chassis = vehicle.get("chassis") or {}
    if not isinstance(chassis, dict):
        raise InputError("chassis must be a mapping", source=source, key="chassis", value=chassis)
    powertrain = vehicle.get("powertrain") or {}
    settings = parse_model(PowertrainSettings, powertrain, source, "powertrain")  # its errors name its own file
    constants = settings.model_dump(include=set(powertrain))
    return {"chassis": merge_mappings(chassis, config.chassis), "powertrain": {**constants, **config.powertrain}}
