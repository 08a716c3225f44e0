"""The two kinds of component a plugin provides: a subsystem and a lap simulator."""

from __future__ import annotations

import time
import warnings
from abc import ABC, abstractmethod
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any, ClassVar, cast, get_args

from pydantic import BaseModel

from .contracts import (
    Competition,
    CompetitionResult,
    DesignValue,
    Evaluation,
    MotorLoadSpectrum,
    Quantity,
    Response,
    SubsystemSpec,
    Targets,
    VehicleAssembly,
    VehicleContribution,
)
from .errors import InputError
from .protocol import LocalProblem, Solution, parse_options, run_protocol

#: How a response can have been produced (:attr:`Response.status`).
RESPONSE_STATUSES: tuple[str, ...] = get_args(Response.model_fields["status"].annotation)


class Subsystem(ABC):
    """A department's model and local optimizer.

    A plugin declares a :class:`SubsystemSpec` (with its options model and declarative
    targets), analyses one design with :meth:`evaluate`, states its local :meth:`objective`
    and supplies a solver, :meth:`solve`. The core runs the rest of :meth:`optimize` (see
    :mod:`evmdo.protocol`): options and target validation, ``fixed_design``, relaxed target
    constraints, the augmented-Lagrangian penalty, caching, timing and the response. A plugin
    that wants full control overrides :meth:`optimize` instead.
    """

    #: Responses kept per instance by the core's protocol (0: none).
    response_cache_size: ClassVar[int] = 4096

    @property
    @abstractmethod
    def spec(self) -> SubsystemSpec:
        """The subsystem's self-description."""

    @abstractmethod
    def evaluate(self, design: Mapping[str, DesignValue], state: Mapping[str, float] | None = None,
                 options: Any = None) -> Evaluation:
        """Analyse one design (optionally at an operating state, with parsed options; None: the defaults).

        Raise :class:`InputError` on a bad design. The core passes ``options`` only when the
        spec names an options model.
        """

    def evaluate_checked(self, design: dict[str, DesignValue], state: Mapping[str, float] | None = None,
                         options: Any = None) -> Evaluation:
        """:meth:`evaluate` of a design :meth:`check_design` returned, unchanged: what the core's protocol calls
        for a fixed design and for a solver's choice, both checked once by the protocol.

        The default calls :meth:`evaluate`. A plugin whose ``evaluate`` checks the design first overrides
        this to skip that second check (and then overrides both or neither).
        """
        if options is None:
            return self.evaluate(design, state)
        return self.evaluate(design, state, options=options)

    def objective(self, outputs: Mapping[str, Any], options: Any = None) -> Any:
        """The local objective to minimise, from outputs (scalars, or arrays over many designs)."""
        raise NotImplementedError(f"{type(self).__name__} states no local objective: implement objective() "
                                  f"or override optimize()")

    def solve(self, problem: LocalProblem[Any]) -> Solution:
        """Minimise ``problem.objective`` subject to the design and ``problem.target_constraints``."""
        raise NotImplementedError(f"{type(self).__name__} supplies no solver: implement solve() or override optimize()")

    def optimize(self, targets: Targets) -> Response:
        """Find the design that best meets ``targets``; never raise for targets that cannot be met."""
        return run_protocol(self, targets)

    def parse_options(self, options: Mapping[str, Any] | BaseModel | None) -> Any:
        """Options validated by the spec's options model (its defaults for None); InputError naming the key."""
        return parse_options(self, options)

    def vehicle_contribution(self, evaluation: Evaluation, role: str) -> VehicleContribution | None:
        """What the design adds to the vehicle in ``role``; None for a subsystem the vehicle does not see."""
        return None

    def with_data(self, data: Mapping[str, Any]) -> Subsystem:
        """This subsystem reading the data files ``data`` names (a role's ``data:`` section) instead of its shipped ones.

        Paths in ``data`` are absolute when the YAML file that named them has them beside it
        (see :mod:`evmdo.io`); a plugin may also accept the names of files it ships. Raise
        :class:`InputError` naming the key for an unknown key or an unusable file. The default
        accepts no data section.
        """
        if data:
            raise InputError(f"{self.spec.name} reads no data files selected in a study or vehicle file",
                             key=f"data.{next(iter(data))}")
        return self

    def data_files(self) -> Mapping[str, Path]:
        """The data files this subsystem reads, by name (recorded with their SHA-256 in a run's provenance)."""
        return {}

    def check_design(self, design: Mapping[str, Any]) -> dict[str, DesignValue]:
        """Validate a design against the spec, raising :class:`InputError` naming the key."""
        if not isinstance(design, Mapping):
            raise InputError(f"a design must be a mapping of variable names to values, got {type(design).__name__}")
        try:
            return self.spec.validate_design(dict(design))
        except ValueError as error:
            raise InputError(str(error)) from None

    def respond(
        self,
        evaluation: Evaluation,
        targets: Targets,
        *,
        target_constraints: Mapping[str, float] | None = None,
        objective: float | None = None,
        penalty: float = 0.0,
        evaluations: int,
        started: float,
        solver: str,
        status: str = "optimized",
    ) -> Response:
        """Build a :class:`Response` from the chosen design's evaluation.

        ``target_constraints`` are the relaxed target constraints in g <= 0 form; they count
        toward feasibility and violation like the design constraints.
        """
        constraints = {name: float(g) for name, g in evaluation.constraints.items()}
        constraints.update({name: float(g) for name, g in (target_constraints or {}).items()})
        violations = {name: g for name, g in constraints.items() if g > 0.0}
        if status not in RESPONSE_STATUSES or evaluations < 0:
            raise ValueError(f"a response's status is one of {RESPONSE_STATUSES} and its evaluations >= 0, "
                             f"got {status!r} and {evaluations}")
        # built from a validated Evaluation and numbers made here: constructed, not validated again
        # (a response is validated where it crosses a process boundary, as JSON or a journal row)
        return Response.model_construct(
            subsystem=self.spec.name,
            design=dict(evaluation.design),
            outputs=dict(evaluation.outputs),
            feasible=not violations,
            violation=float(sum(violations.values())),
            constraint_violations=violations,
            constraints=constraints,
            target_deviation=target_deviation(self.spec, evaluation, targets),
            objective=None if objective is None else float(objective),
            penalty=float(penalty),
            evaluations=int(evaluations),
            wall_time_s=max(time.perf_counter() - started, 0.0),
            solver=str(solver),
            status=cast(Any, status),  # checked above
        )


def target_deviation(spec: SubsystemSpec, evaluation: Evaluation, targets: Targets) -> dict[str, float]:
    """Output minus target for every target that names the output it is matched against."""
    deviation = {}
    for target in spec.targets:
        if target.name in targets.values and target.output is not None:
            value = evaluation.outputs[target.output]
            if isinstance(value, list):
                continue
            deviation[target.name] = float(value) - targets.values[target.name]
    return deviation


class IgnoredQuantityWarning(UserWarning):
    """A simulator was given a contributed quantity it does not model."""


_WARNED: set[tuple[str, str, str]] = set()

ANY_ROLE = "*"


class LapSimulator(ABC):
    """Turns a fixed vehicle into event results and points.

    ``consumes`` declares what the simulator applies: role -> quantity names (see
    :meth:`VehicleContribution.quantities`), ``"*"`` for any role. Whatever a vehicle
    contributes beyond that is reported once by :meth:`warn_ignored`, never dropped silently.
    """

    name: str = "lapsim"
    consumes: ClassVar[Mapping[str, frozenset[str]]] = {}

    def ignored_quantities(self, assembly: VehicleAssembly) -> list[tuple[str, str, str | None]]:
        """(role, quantity, contributing plugin) of every contributed quantity the simulator does not apply."""
        anywhere = self.consumes.get(ANY_ROLE, frozenset())
        return [(role, quantity, contribution.contributor)
                for role, contribution in assembly.components.items()
                for quantity in contribution.quantities()
                if quantity not in anywhere and quantity not in self.consumes.get(role, frozenset())]

    def warn_ignored(self, assembly: VehicleAssembly) -> None:
        """Warn (:class:`IgnoredQuantityWarning`, once per role and quantity) about ignored quantities."""
        for role, quantity, contributor in self.ignored_quantities(assembly):
            key = (self.name, role, quantity)
            if key in _WARNED:
                continue
            _WARNED.add(key)
            source = f"plugin '{contributor}' in role '{role}'" if contributor else f"role '{role}'"
            warnings.warn(f"simulator '{self.name}' ignores '{quantity}' contributed by {source}",
                          IgnoredQuantityWarning, stacklevel=2)

    @abstractmethod
    def simulate(
        self, assembly: VehicleAssembly, events: Sequence[str] | None = None, *, traces: bool = False
    ) -> CompetitionResult:
        """Simulate the chosen events (all five when None) and score them."""

    def tunable_parameters(self, assembly: VehicleAssembly) -> dict[str, Quantity]:
        """Physical parameters the simulator owns that a team changes (sprung mass, tire friction...),
        at ``assembly``, keyed by their vehicle-file ``--set`` path (``chassis.<key>``); ``evmdo
        sensitivity`` perturbs them. The default: none."""
        return {}

    def write_plots(self, assembly: VehicleAssembly, result: CompetitionResult, directory: Path,
                    formats: Sequence[str] = ("png",)) -> list[Path]:
        """Write the simulator's plots of ``result`` (simulated with traces) into ``directory``, each in
        every file format of ``formats`` (see :mod:`evmdo.plotting`); returns the files written."""
        raise NotImplementedError(f"{type(self).__name__} does not write plots")

    def load_spectrum(self, assembly: VehicleAssembly, event: str = "autocross", repeat: int = 1) -> MotorLoadSpectrum:
        """Motor torque x speed histogram over ``repeat`` runs of ``event``."""
        raise NotImplementedError(f"{type(self).__name__} does not produce load spectra")

    def competition_files(self, competition: Competition) -> dict[str, Path]:
        """The course files the simulator reads for ``competition``, by event, after checking them.

        Raises :class:`evmdo.errors.InputError` for a missing or unusable course; a study calls
        it before it starts and records each file's SHA-256. The default: course paths that exist.
        """
        tracks = competition.tracks.model_dump()
        return {event: Path(source["path"]) for event, source in tracks.items() if Path(source["path"]).is_file()}

    def compare_log(self, assembly: VehicleAssembly, log_path: Path, event: str = "endurance",
                    plot_path: Path | None = None) -> dict[str, Any]:
        """Measured speed of a logged run against the simulated lap, lap by lap (JSON-ready)."""
        raise NotImplementedError(f"{type(self).__name__} does not compare logged data")
