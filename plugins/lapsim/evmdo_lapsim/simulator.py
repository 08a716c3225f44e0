"""The ``lapsim`` lap simulator: a fixed vehicle in, event results and points out."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from evmdo.contracts import (
    EVENTS,
    ROLE_ACCUMULATOR,
    ROLE_AERO,
    ROLE_GEARTRAIN_FRONT,
    ROLE_GEARTRAIN_REAR,
    TRACK_EVENTS,
    Competition,
    CompetitionResult,
    EventResults,
    MotorLoadSpectrum,
    Quantity,
    VehicleAssembly,
    default_competition,
)
from evmdo.errors import InputError
from evmdo.plotting import PlotJob
from evmdo.subsystem import ANY_ROLE, LapSimulator

from . import courses, events as ev
from .envelope import Performance, performance, performance_pair
from .kernel import enabled as kernel_enabled
from .loads import event_loads, run_loads
from .parameters import chassis_parameters, read_yaml
from .vehicle import VehicleModel, at_power_limit, build_vehicle

TrackLoader = Callable[..., object]


def _default_track_loader(name: str, resolution_m: float | None = None):
    try:
        from .tracks import load_track
    except ImportError as error:  # the track module is a separate piece of the plugin
        raise InputError(f"the lapsim track module is not available ({error}); cannot load track '{name}'") from None
    return load_track(name, resolution_m=resolution_m)


class Prepared:
    """A vehicle tabulated at the event and endurance power limits (shared brake table).

    The power limit is metered at the accumulator, so auxiliary loads fed from it leave the
    motors that much less. Under the voltage-dependent motor model each power limit gets its
    own motor tables, at the DC-link voltage its full-throttle current leaves.
    """

    vehicle: VehicleModel
    events: Performance
    endurance: Performance

    def __init__(self, assembly: VehicleAssembly, settings: ev.EventSettings, compiled: bool = True, shared: bool = True,
                 lazy: bool = False):
        """``shared``: where both power limits drive one vehicle (the fixed-600 V motor), tabulate them in one
        kernel pass (``envelope.performance_pair``: the same tables); False tabulates each on its own.
        ``lazy`` (compiled): lazy tables, each node tabulated when a run first reads it, from the vehicle
        and power limit of its own table (``envelope.AccelerationTable``; what :meth:`LapSim.simulate`
        uses: its runs read about half)."""
        built = build_vehicle(assembly, settings.aero_speed_step_mps, compiled)
        steps = (settings.speed_step_mps, settings.lateral_step_mps2)
        auxiliary = built.auxiliary_power_W
        traction = lambda limit_W: min(limit_W - auxiliary, built.battery.discharge_power_W)  # noqa: E731 - as envelope.performance
        power_limit, endurance_limit = assembly.powertrain.power_limit_W, assembly.powertrain.endurance_power_limit_W
        self.vehicle = at_power_limit(built, traction(power_limit), compiled)
        if endurance_limit == power_limit:
            self.events = self.endurance = performance(self.vehicle, power_limit - auxiliary, *steps, compiled=compiled, lazy=lazy)
            return
        endurance_vehicle = at_power_limit(built, traction(endurance_limit), compiled)
        if compiled and shared and endurance_vehicle is self.vehicle:
            self.events, self.endurance = performance_pair(self.vehicle, power_limit - auxiliary, endurance_limit - auxiliary, *steps,
                                                           lazy=lazy)
            return
        self.events = performance(self.vehicle, power_limit - auxiliary, *steps, compiled=compiled, lazy=lazy)
        self.endurance = performance(endurance_vehicle, endurance_limit - auxiliary, *steps, brake=self.events.brake, compiled=compiled,
                                     lazy=lazy)


class LapSim(LapSimulator):
    """Quasi-steady-state two-track lap simulation of the five FSAE dynamic events (thesis 3.4)."""

    name = "lapsim"
    consumes = {ANY_ROLE: frozenset({"masses", "aero_increments", "auxiliary_loads"}),
                ROLE_ACCUMULATOR: frozenset({"battery"}), ROLE_AERO: frozenset({"aero_map"}),
                ROLE_GEARTRAIN_FRONT: frozenset({"gear_train"}), ROLE_GEARTRAIN_REAR: frozenset({"gear_train"})}

    def __init__(self, track_loader: TrackLoader | None = None, settings: ev.EventSettings | None = None,
                 kernel: bool | None = None):
        """``kernel``: the compiled kernel (default, unless ``EVMDO_LAPSIM_KERNEL=reference``) or the numpy reference.

        Without numba the numpy reference runs either way (one warning per process).
        """
        self._load_track = track_loader or _default_track_loader
        self.settings = settings or ev.event_settings()
        self.compiled = kernel_enabled(kernel)
        self._tracks: dict[tuple[str, Any], Any] = {}

    def track(self, event: str, competition: Competition | None = None):
        """The event's track, loaded once: the competition's course, else the track loader's.

        Autocross and endurance are read at the configured resolution; a course the competition
        names (not the shipped default) is read from its file and checked for the event.
        """
        source = getattr((competition or default_competition()).tracks, event) if event in TRACK_EVENTS else None
        key = (event, source)
        if key not in self._tracks:
            if source is not None and not courses.is_shipped_default(event, source):
                self._tracks[key] = courses.load_course(event, source, self.settings.track_resolution_m)
            else:
                resolution = None if event == "acceleration" else self.settings.track_resolution_m
                self._tracks[key] = self._load_track(event, resolution_m=resolution)
        return self._tracks[key]

    def competition_files(self, competition: Competition) -> dict[str, Path]:
        """The course files of the autocross and endurance, after loading and checking each."""
        from .tracks.loader import shipped_track_path

        files = {}
        for event in TRACK_EVENTS:
            source = getattr(competition.tracks, event)
            self.track(event, competition)
            files[event] = (shipped_track_path(event) if courses.is_shipped_default(event, source)
                            else courses.track_file(event, source))
        return files

    @staticmethod
    def _selected(events: Sequence[str] | None) -> list[str]:
        chosen = list(EVENTS) if events is None else list(events)
        unknown = [name for name in chosen if name not in EVENTS]
        if unknown:
            raise InputError(f"unknown event(s) {unknown}; choose from {list(EVENTS)}", key="events")
        return chosen

    def simulate(self, assembly: VehicleAssembly, events: Sequence[str] | None = None, *, traces: bool = False) -> CompetitionResult:
        """Simulate the chosen events (all five when None) and score them.

        Without ``traces`` the runs' per-segment records are left until read (their totals are the same).
        """
        chosen = self._selected(events)
        self.warn_ignored(assembly)
        competition, refs = assembly.competition, assembly.competition.scoring
        prepared = Prepared(assembly, self.settings, self.compiled, lazy=True)
        results: dict[str, Any] = {}
        trace_map, lap_energy, loads = {}, None, {}
        if "acceleration" in chosen:
            results["acceleration"], run = ev.acceleration(prepared.events, self.track("acceleration"), refs, record=traces)
            trace_map["acceleration"] = run.trace() if traces else None
            loads["acceleration"] = event_loads([(run_loads(prepared.vehicle, run), 1)])
        if "skidpad" in chosen:
            results["skidpad"], trace_map["skidpad"] = ev.skidpad(prepared.events, self.settings.skidpad_radius_m, refs,
                                                                       trace=traces)
        if "autocross" in chosen:
            results["autocross"], run = ev.autocross(prepared.events, self.track("autocross", competition), refs, record=traces)
            trace_map["autocross"] = run.trace() if traces else None
            loads["autocross"] = event_loads([(run_loads(prepared.vehicle, run), 1)])
        if "endurance" in chosen or "efficiency" in chosen:
            outcome = ev.endurance(prepared.endurance, self.track("endurance", competition), self.settings, competition,
                                   record=traces)
            loads["endurance"] = self._endurance_loads(prepared.vehicle, outcome, competition)
            if "endurance" in chosen:
                results["endurance"] = outcome.result
            if "efficiency" in chosen:
                results["efficiency"] = outcome.efficiency
            if traces:
                trace_map["endurance"] = _joined(outcome.standing.trace(), outcome.running.trace())
                lap_energy = outcome.lap_energy_Wh
        total = float(sum(result.score for result in results.values()))
        return CompetitionResult(events=EventResults(**results), total_score=total,
                                 traces={k: v for k, v in trace_map.items() if v is not None} if traces else None,
                                 energy_per_lap_Wh=lap_energy, loads=loads)

    def _endurance_loads(self, vehicle: VehicleModel, outcome: ev.EnduranceOutcome, competition: Competition):
        """The completed laps' loads: standing and running laps in the proportion driven."""
        laps = ev.lap_sequence(competition.endurance_laps, competition.endurance_standing_laps)
        standing = sum(laps[:outcome.result.laps_completed])
        running = outcome.result.laps_completed - standing
        return event_loads([(run_loads(vehicle, outcome.standing), standing),
                            (run_loads(vehicle, outcome.running), running)])

    def load_spectrum(self, assembly: VehicleAssembly, event: str = "autocross", repeat: int = 1) -> MotorLoadSpectrum:
        """Time per motor torque x speed bin of the most loaded motor over ``repeat`` runs of ``event``."""
        from .spectrum import load_spectrum

        if event not in ("acceleration", "autocross", "endurance"):
            raise InputError(f"no load spectrum for event '{event}'; use acceleration, autocross or endurance", key="event")
        prepared = Prepared(assembly, self.settings, self.compiled)
        table = prepared.endurance if event == "endurance" else prepared.events
        track = self.track(event, assembly.competition)
        closed = event == "endurance" and bool(getattr(track, "closed", True))
        run = ev.solve_run(table, track, 0.0, closed=closed)
        return load_spectrum(run, event, repeat, self.settings)

    def compare_log(self, assembly: VehicleAssembly, log_path: Path, event: str = "endurance",
                    plot_path: Path | None = None) -> dict:
        """A logged run against the simulated lap of ``event``: laps found, aligned, tabulated and plotted."""
        from .overlay import compare_log

        if event not in TRACK_EVENTS:
            raise InputError(f"logs are compared on the {' or '.join(TRACK_EVENTS)}", key="--log-event", value=event)
        track = self.track(event, assembly.competition)
        prepared = Prepared(assembly, self.settings, self.compiled)
        closed = event == "endurance" and bool(getattr(track, "closed", True))
        table = prepared.endurance if event == "endurance" else prepared.events
        lap = ev.solve_run(table, track, 0.0, closed)
        if closed:  # the running lap: what every lap but the standing ones is
            lap = ev.solve_run(table, track, float(lap.profile.speed_mps[-1]), closed, merge=lap)
        return compare_log(Path(log_path), track, lap, event, closed, plot_path)

    def tunable_parameters(self, assembly: VehicleAssembly) -> dict[str, Quantity]:
        """The chassis parameters of ``data/tunable.yaml`` at this vehicle, by ``chassis.<path>`` key."""
        chassis = chassis_parameters(assembly.chassis)
        found = {}
        for path, entry in read_yaml("tunable.yaml").items():
            if path == "sprung_cog_height_m" and chassis.sprung_cog_height_m is None:
                value: Any = chassis.sprung_cog_m[2]
            else:
                value = chassis
                for part in path.split("."):
                    value = getattr(value, part)
            found[f"chassis.{path}"] = Quantity(value=float(value), unit=entry["unit"], description=entry["description"])
        return found

    def write_plots(self, assembly: VehicleAssembly, result: CompetitionResult, directory: Path,
                    formats: Sequence[str] = ("png",)) -> list[Path]:
        """Each course's speed trace beside its map coloured by speed, the acceleration run, the
        skid-pad point, a g-g diagram in the friction envelope and the energy and state of charge
        per endurance lap, in every format of ``formats``."""
        return [path for job in self.plot_jobs(assembly, result, directory, formats) for path in job.draw()]

    def plot_jobs(self, assembly: VehicleAssembly, result: CompetitionResult, directory: Path,
                  formats: Sequence[str] = ("png",)) -> list[PlotJob]:
        """The figures of :meth:`write_plots`, in order, as jobs (``evmdo.plotting.PlotJob``): a report
        draws them on two cores."""
        from .plots import PlotInputs, plot_jobs

        if not result.traces:
            result = self.simulate(assembly, [name for name in EVENTS if getattr(result.events, name) is not None], traces=True)
        prepared = Prepared(assembly, self.settings, self.compiled)
        tracks = {event: self.track(event, assembly.competition) for event in TRACK_EVENTS if event in (result.traces or {})}
        inputs = PlotInputs(tracks=tracks, performance=prepared.events, skidpad_radius_m=self.settings.skidpad_radius_m,
                            usable_energy_Wh=prepared.vehicle.battery.energy_Wh,
                            endurance_laps=assembly.competition.endurance_laps,
                            standing_laps=tuple(ev.lap_sequence(assembly.competition.endurance_laps,
                                                                assembly.competition.endurance_standing_laps)))
        return plot_jobs(result, Path(directory), formats, inputs)


def _joined(first, second):
    """Two consecutive laps as one trace (distance continues)."""
    offset = first.distance_m[-1]
    data = first.model_dump()
    for key, values in second.model_dump().items():
        extra = [value + offset for value in values] if key == "distance_m" else values
        data[key] = data[key] + extra
    return type(first)(**data)

