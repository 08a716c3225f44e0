"""The five dynamic events (thesis section 3.4) on a prepared vehicle."""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np
from pydantic import BaseModel, ConfigDict

from evmdo.contracts import (
    AccelerationResult,
    AutocrossResult,
    Competition,
    EfficiencyResult,
    EnduranceResult,
    ScoringReferences,
    SkidpadResult,
    Trace,
    default_competition,
)

from . import scoring
from .envelope import Performance
from .parameters import read_yaml
from .runs import Run, solve_run


class EdgeRange(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)
    start: float
    stop: float
    step: float

    def edges(self) -> list[float]:
        return np.arange(self.start, self.stop + 0.5 * self.step, self.step).tolist()


class EventSettings(BaseModel):
    """Event definitions fixed by the rules and numerical settings (data/events.yaml).

    What changes from one competition to the next (courses, laps, scoring references) is the
    vehicle's ``competition`` (:class:`evmdo.contracts.Competition`).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)
    skidpad_radius_m: float
    track_resolution_m: float
    speed_step_mps: float
    lateral_step_mps2: float
    aero_speed_step_mps: float
    spectrum_torque_edges_Nm: EdgeRange
    spectrum_speed_edges_rpm: EdgeRange


@lru_cache(maxsize=1)
def event_settings() -> EventSettings:
    return EventSettings.model_validate(read_yaml("events.yaml"))


def acceleration(performance: Performance, track, refs: ScoringReferences | None = None,
                 record: bool = True) -> tuple[AccelerationResult, Run]:
    """75 m from a standing start (thesis 3.4.1); ``record``: as :func:`solve_run`."""
    run = solve_run(performance, track, 0.0, closed=False, record=record)
    return AccelerationResult(time_s=run.time_s, top_speed_kmh=float(run.profile.speed_mps[-1]) * 3.6,
                              score=scoring.acceleration_score(run.time_s, refs)), run


def skidpad(performance: Performance, radius_m: float, refs: ScoringReferences | None = None,
            trace: bool = True) -> tuple[SkidpadResult, Trace | None]:
    """Steady-state speed on the r = 9.125 m circle (thesis 3.4.2); its trace unless ``trace`` is False."""
    speed = float(performance.steady.max_speed(np.array([1.0 / radius_m]))[0])
    circumference = 2.0 * math.pi * radius_m
    time = circumference / speed
    result = SkidpadResult(time_s=time, speed_kmh=speed * 3.6, score=scoring.skidpad_score(time, refs))
    if not trace:
        return result, None
    return result, Trace(distance_m=[0.0, circumference], speed_mps=[speed, speed], steady_state_speed_mps=[speed, speed],
                         braking_speed_mps=[speed, speed], ax_mps2=[0.0, 0.0], ay_mps2=[speed**2 / radius_m] * 2)


def autocross(performance: Performance, track, refs: ScoringReferences | None = None,
              record: bool = True) -> tuple[AutocrossResult, Run]:
    """One lap from a standing start to the finish line (thesis 3.4.3); ``record``: as :func:`solve_run`."""
    run = solve_run(performance, track, 0.0, closed=False, record=record)
    return AutocrossResult(time_s=run.time_s, score=scoring.autocross_score(run.time_s, refs)), run


@dataclass
class EnduranceOutcome:
    result: EnduranceResult
    efficiency: EfficiencyResult
    standing: Run
    running: Run
    lap_energy_Wh: list[float] = field(default_factory=list)


def lap_sequence(laps: int, standing_laps: int) -> list[bool]:
    """True for the standing laps: the start and after each driver change, evenly spaced."""
    starts = {round(k * laps / standing_laps) for k in range(standing_laps)}
    return [lap in starts for lap in range(laps)]


def endurance(performance: Performance, track, settings: EventSettings,
              competition: Competition | None = None, record: bool = True) -> EnduranceOutcome:
    """The competition's standing and running laps (thesis: 2 + 14), stopped when the accumulator runs out (3.4.3).

    ``record``: as :func:`solve_run`.
    """
    competition = competition or default_competition()
    laps, refs = competition.endurance_laps, competition.scoring
    closed = bool(getattr(track, "closed", True))
    standing = solve_run(performance, track, 0.0, closed, record=record)
    running = solve_run(performance, track, float(standing.profile.speed_mps[-1]), closed, merge=standing, record=record)
    available_Wh = performance.vehicle.battery.energy_Wh
    net_Wh, time_s, used_Wh, regen_Wh, drag_Wh, laps_done, lap_energy = 0.0, 0.0, 0.0, 0.0, 0.0, 0, []
    auxiliary_Wh = 0.0
    # two kinds of lap: their figures once, then summed lap by lap in the order driven
    figures = {kind: (lap.net_energy_Wh(), lap.time_s, lap.drawn_Wh(), lap.auxiliary_Wh(), lap.regenerated_Wh(), lap.drag_Wh())
               for kind, lap in ((True, standing), (False, running))}
    for is_standing in lap_sequence(laps, competition.endurance_standing_laps):
        lap_net_Wh, lap_s, lap_drawn_Wh, lap_auxiliary_Wh, lap_regen_Wh, lap_drag_Wh = figures[is_standing]
        if net_Wh + lap_net_Wh > available_Wh:
            break
        laps_done += 1
        net_Wh += lap_net_Wh
        time_s += lap_s
        used_Wh += lap_drawn_Wh
        auxiliary_Wh += lap_auxiliary_Wh
        regen_Wh += lap_regen_Wh
        drag_Wh += lap_drag_Wh
        lap_energy.append(lap_net_Wh)
    finished = laps_done == laps
    average = time_s / laps_done if laps_done else math.inf
    result = EnduranceResult(time_s=time_s if laps_done else math.inf, average_lap_s=average, laps_completed=laps_done,
                             energy_used_Wh=used_Wh, auxiliary_energy_Wh=auxiliary_Wh,
                             energy_regenerated_Wh=regen_Wh, drag_losses_Wh=drag_Wh,
                             energy_remaining_Wh=available_Wh - net_Wh,
                             score=scoring.endurance_score(time_s, laps_done, laps, refs))
    co2 = scoring.co2_per_lap_kg(net_Wh / laps_done, refs) if laps_done else math.inf
    # The rules score efficiency only for cars that finish the endurance.
    efficiency = EfficiencyResult(co2_per_lap_kg=co2, score=scoring.efficiency_score(average, co2, refs) if finished else 0.0)
    return EnduranceOutcome(result=result, efficiency=efficiency, standing=standing, running=running, lap_energy_Wh=lap_energy)
