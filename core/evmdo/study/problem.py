"""The vehicle-level problem (eq. 4.1-4.5) built from a study file on the nested coordinator.

Each evaluation sends targets to the subsystems, assembles the vehicle from their responses
through the core's contracts, runs the lap simulator and returns minus the weighted points.
"""

from __future__ import annotations

import json
from collections.abc import Hashable, Mapping
from pathlib import Path
from typing import Any

from ..atc import COUPLED_PREFIX, NestedATC, SubsystemLink
from ..cache import BoundedCache, typed_items_key
from ..contracts import (
    CompetitionResult,
    DesignValue,
    Evaluation,
    IntegerVariable,
    PowertrainSettings,
    RealVariable,
    Response,
    VehicleAssembly,
    VehicleContribution,
)
from ..errors import InputError, PluginError
from ..plugins import EvmdoPluginManager
from ..vehicle import assemble_vehicle, load_vehicle_file, plugin_for_role, role_design, signed
from .config import StudyConfig
from .objectives import minimised, objective_value, weighted_score
from .validation import check_fixed_designs, check_link, check_powertrain

#: Vehicle contributions kept per role in a study process (an aero map costs a surrogate call over its grid,
#: and keeps the nodes the lap simulator filled). A lazy aero map holds ~0.2 MB, so 4 096 of them grew a
#: worker by ~0.8 GB, touching fresh pages every evaluation; the main job's 126 repeated wing designs in
#: 1 323 evaluations all come back within 256. Per role, so that the wings' churn does not push out the
#: gear trains' few designs.
CONTRIBUTION_CACHE_SIZE = 256


class VehicleAnalysis:
    """Assembles the vehicle from subsystem responses and scores it (the system analysis)."""

    def __init__(self, config: StudyConfig, links: list[SubsystemLink], simulator):
        self.config = config
        self.links = {link.role: link for link in links}
        self.simulator = simulator
        self._contributions: dict[str, BoundedCache[VehicleContribution]] = {}
        self._events: tuple[StudyConfig, list[str]] | None = None

    @property
    def events(self) -> list[str]:
        """The events every evaluation simulates (``config.events``, derived once per configuration: a study's
        configuration is not changed once its problem is built)."""
        if self._events is None or self._events[0] is not self.config:
            self._events = (self.config, self.config.events)
        return self._events[1]

    def contribution(self, role: str, response: Response) -> VehicleContribution:
        cache = self._contributions.get(role)
        if cache is None:
            cache = self._contributions[role] = BoundedCache(CONTRIBUTION_CACHE_SIZE)
        key = _contribution_key(role, response.design)
        cached = cache.get(key)
        if cached is None:
            # the response's own design and outputs (copied: the plugin may keep them), already contract
            # types: the response was built from a validated evaluation, or validated where it crossed a process
            evaluation = Evaluation.model_construct(design=dict(response.design), outputs=dict(response.outputs))
            subsystem = self.links[role].subsystem
            cached = subsystem.vehicle_contribution(evaluation, role)
            if cached is None:
                raise PluginError(f"{role}: subsystem '{response.subsystem}' contributes nothing to a vehicle")
            cached = signed(cached, subsystem)
            cache.put(key, cached)
        return cached

    def assembly(self, x: Mapping[str, DesignValue], responses: Mapping[str, Response]) -> VehicleAssembly:
        return VehicleAssembly(components={role: self.contribution(role, r) for role, r in responses.items()},
                               **system_sections(self.config, x))

    def resimulate(self, evaluation, traces: bool = False) -> CompetitionResult:
        """An evaluated point simulated again on all five events (with speed traces for the report's figures)."""
        return self.simulator.simulate(self.optimum_assembly(evaluation), None, traces=traces)

    def optimum_assembly(self, evaluation) -> VehicleAssembly:
        """The vehicle an evaluated point assembles (the report's figures of the optimum)."""
        return self.assembly(evaluation.x, evaluation.responses)

    def __call__(self, x: Mapping[str, DesignValue], responses: Mapping[str, Response]):
        assembly = self.assembly(x, responses)
        self.simulator.warn_ignored(assembly)
        result = self.simulator.simulate(assembly, self.events)
        if self.config.objectives is not None:  # a Pareto study: every objective, minimised
            values = [objective_value(o, result, responses) for o in self.config.objectives]
            return tuple(minimised(self.config.objectives, values)), {}, result
        return -weighted_score(result, self.config.objective), {}, result


def _contribution_key(role: str, design: Mapping[str, DesignValue]) -> Hashable:
    """A design's cache key: its (name, type, value) items, so 1, 1.0 and True stay apart as they do in JSON."""
    key = role, typed_items_key(sorted(design.items()))  # names are distinct: ordered by name alone
    try:
        hash(key)
        return key
    except TypeError:  # an unhashable value (a design is scalars; a plugin may stretch that): its JSON text
        return json.dumps([role, design], sort_keys=True, default=str)


def system_sections(config: StudyConfig, x: Mapping[str, DesignValue]) -> dict[str, Any]:
    """The study's powertrain (its variables at ``x``), chassis and competition: what every vehicle
    the study scores gets, the baseline included (see :func:`baseline_assembly`)."""
    choices = PowertrainSettings.choice_fields()
    settings = {key: source if key in choices else float(x[source]) if isinstance(source, str) else float(source)
                for key, source in config.powertrain.items()}
    return {"powertrain": PowertrainSettings(**settings), "chassis": dict(config.chassis),
            "competition": config.competition}


def baseline_assembly(config: StudyConfig, baseline_path: Path, manager: EvmdoPluginManager) -> VehicleAssembly:
    """The baseline vehicle as the study scores it: its file's designs, evaluated under the study's
    subsystem options, with the study's powertrain at the start point, chassis and competition.

    Scored any other way, the baseline column would compare a different car (issue 15: a study's
    ``chassis:`` changed every evaluation but not the baseline).
    """
    vehicle = load_vehicle_file(baseline_path)
    for role, link in config.subsystems.items():
        section = vehicle.get(role)
        if not isinstance(section, Mapping) or "contribution" in section:
            continue
        chosen = {"plugin": section["plugin"]} if "plugin" in section else {}  # the plugin alone (data comes below)
        subsystem = plugin_for_role(role, chosen, manager)
        if subsystem is not plugin_for_role(role, {"plugin": link.plugin} if link.plugin else chosen, manager):
            continue  # the study puts another plugin in this role: the file's design is not its design
        try:  # the study's options are its own errors, named by their key in the study
            subsystem.parse_options(link.options)
        except InputError as error:
            raise InputError(str(error), key=f"subsystems.{role}.options") from None
        design = {"design": role_design(section)} | chosen
        data = {**(section.get("data") or {}), **link.data}  # the study's data files, as every evaluation reads them
        # the study's options replace the file's; none given, the plugin's defaults (as in optimize)
        vehicle[role] = {**design, **({"options": dict(link.options)} if link.options else {}), **({"data": data} if data else {})}
    assembly = assemble_vehicle(vehicle, manager, str(baseline_path))
    starts = {v.name: v.start for v in config.per_event_variables}  # a per-event study's baseline: its start setup
    return assembly.model_copy(update=system_sections(config, {**config.fix, **starts, **start_point(config)}))


def simulation_outputs(result: CompetitionResult) -> dict[str, float]:
    """A simulation's scalar outputs by coupled-target source name, ``simulation.<event>.<quantity>``."""
    return {COUPLED_PREFIX + name: value for name, value in result.outputs().items()}


def system_variables(config: StudyConfig) -> list[RealVariable | IntegerVariable]:
    variables = []
    for v in config.free_variables:
        cls = IntegerVariable if v.kind == "integer" else RealVariable
        bounds = (int(v.lower), int(v.upper)) if v.kind == "integer" else (v.lower, v.upper)
        variables.append(cls(name=v.name, lower=bounds[0], upper=bounds[1], unit=v.unit, description=v.description))
    return variables


def build_problem(config: StudyConfig, manager: EvmdoPluginManager,
                  fixed: Mapping[str, dict[str, Any]] | None = None,
                  coupling_start: Mapping[str, float] | None = None, source: str | None = None) -> NestedATC:
    """The nested ATC coordinator of a study, checked against the plugins' specs; ``fixed``
    freezes roles (a sweep's member); ``source`` names the study file in errors.

    ``coupling_start`` gives coupled targets their starting values where the study sets none
    (the runner takes them from the baseline vehicle).
    """
    check_fixed_designs(fixed, config, source)
    check_powertrain(config, source)
    links = []
    for role, link_config in config.subsystems.items():
        subsystem = plugin_for_role(role, link_config.section(), manager, source, f"subsystems.{role}")
        check_link(config, role, link_config, subsystem, source)
        fixed_design = (fixed or {}).get(role, link_config.fixed_design)
        if fixed_design is not None:
            try:
                fixed_design = subsystem.check_design(fixed_design)
            except InputError as error:
                raise InputError(str(error), source=source, key=f"subsystems.{role}.fixed_design") from None
        links.append(SubsystemLink(
            role=role, subsystem=subsystem, targets={k: v for k, v in link_config.targets.items() if v is not None},
            design_from=dict(link_config.design_from),
            fixed_design=fixed_design, options=dict(link_config.options), solver=link_config.solver,
            budget=link_config.budget,
        ))
    simulator = manager.simulator(config.simulator)
    analysis, system_links, extra = VehicleAnalysis(config, links, simulator), links, []
    if config.per_event_variables:  # setups searched per event inside each evaluation (evmdo.study.per_event)
        from .per_event import PerEventAnalysis
        from .setups import check_setups, setup_roles
        check_setups(config, source)
        roles = setup_roles(config)
        analysis = PerEventAnalysis(config, links, simulator, seed=config.seed)
        system_links, extra = [link for link in links if link.role not in roles], [f"{role}_violation" for role in roles]
    return NestedATC(system_variables(config), system_links, analysis, seed=config.seed, extra_constraints=extra,
                     constants=dict(config.fix), coupling=config.coupling, analysis_outputs=simulation_outputs,
                     coupling_start=coupling_start, n_objectives=len(config.objectives or [None]))


def start_point(config: StudyConfig) -> dict[str, DesignValue]:
    """The free variables' starting values."""
    return {v.name: (int(v.start) if v.kind == "integer" else float(v.start)) for v in config.free_variables}
