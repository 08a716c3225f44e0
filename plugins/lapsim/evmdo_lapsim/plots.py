"""Plots of a simulated competition (matplotlib, Agg backend): each course's speed trace beside
its map coloured by speed, the acceleration run, the skid-pad operating point, a g-g diagram
inside the car's friction envelope, and the energy and state of charge of each endurance lap.
Figures are saved by :func:`evmdo.plotting.save_figure` in the formats asked for."""

from __future__ import annotations

import hashlib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from functools import partial
from pathlib import Path

import numpy as np
from matplotlib.colors import Normalize

from evmdo.contracts import CompetitionResult, Trace
from evmdo.plotting import DEFAULT_FORMATS, PlotJob, new_figure, pyplot, remove_artists, reused_figure, save_figure, tight_layout

from .envelope import Performance
from .tracks import Track, plot_track

plt = pyplot()  # the house style from the first figure on (importing matplotlib.pyplot here would skip it)

SPEED_COLOURS = "plasma"
TO_KMH = 3.6


@dataclass(frozen=True)
class PlotInputs:
    """What the figures need beyond the result: the courses, the car's envelope, its pack."""

    tracks: Mapping[str, Track]
    performance: Performance
    skidpad_radius_m: float
    usable_energy_Wh: float
    endurance_laps: int
    standing_laps: tuple[bool, ...] = ()  # per endurance lap: from a standing start (the first, after the driver change)


def _envelopes(axes, trace: Trace, distance: np.ndarray) -> None:
    if trace.steady_state_speed_mps:
        axes.plot(distance, TO_KMH * np.asarray(trace.steady_state_speed_mps), color="0.7", lw=1,
                  label="cornering limit (steady state on each curve)")
    if trace.braking_speed_mps:
        axes.plot(distance, TO_KMH * np.asarray(trace.braking_speed_mps), color="tab:orange", lw=1, ls="--",
                  label="braking limit (brake in time for the next curve)")


def _lap_speed_on_track(trace: Trace, track: Track) -> np.ndarray:
    """Speed at the track's nodes; of the last lap when the trace holds several (the running lap)."""
    distance, speed = np.asarray(trace.distance_m), np.asarray(trace.speed_mps)
    start = distance[-1] - track.length_m
    lap = distance >= start - 1e-9
    return np.interp(track.node_distance_m, distance[lap] - start, speed[lap])


def _course_figure(track: Track | None, lap_length: float, laps: int, steady: bool, braking: bool):
    """A course figure's fixed parts: the axes, the limits' and the speed's lines, the lap marks, the
    legend and, for a course with geometry, its map and colour bar (coloured afresh by each call)."""
    if track is None:
        figure, trace_axes = new_figure(figsize=(10, 4.2))
    else:
        figure, (trace_axes, map_axes) = new_figure(ncols=2, figsize=(14, 5.2), gridspec_kw={"width_ratios": [1.6, 1]})
    lines = {}
    if steady:
        lines["steady"], = trace_axes.plot([], [], color="0.7", lw=1, label="cornering limit (steady state on each curve)")
    if braking:
        lines["braking"], = trace_axes.plot([], [], color="tab:orange", lw=1, ls="--",
                                            label="braking limit (brake in time for the next curve)")
    lines["speed"], = trace_axes.plot([], [], color="tab:blue", lw=1.6, label="simulated speed")
    for lap in range(1, laps):  # the endurance trace is a standing lap followed by a running lap
        trace_axes.axvline(lap * lap_length, color="0.3", lw=0.8, ls=":")
        trace_axes.text(lap * lap_length, 2, f" lap {lap + 1}: running start", fontsize=8, color="0.3")
    trace_axes.set(xlabel="distance, m", ylabel="speed, km/h")
    trace_axes.legend(loc="upper center", fontsize=8, ncol=3, frameon=False)
    trace_axes.grid(alpha=0.3)
    colours = None
    if track is not None:
        placeholder = np.zeros(track.n_segments)  # coloured by each call's speeds (its own colour scale)
        plot_track(track, placeholder, label="speed, km/h", ax=map_axes, cmap=SPEED_COLOURS, norm=Normalize(0.0, 1.0))
        colours = map_axes.collections[-1]
        which = "running lap" if laps > 1 else "the run"
        map_axes.set_title(f"{track.name} ({track.length_m:.0f} m)\ncoloured by speed, {which}", fontsize=10)
    return figure, trace_axes, lines, colours


def _geometry_key(track: Track | None) -> tuple | None:
    """What a course's map is drawn from: its name, stand-in mark, closure and centreline, by content."""
    if track is None:
        return None
    x, y = track.centreline()
    digest = hashlib.blake2b(np.ascontiguousarray(x).tobytes() + np.ascontiguousarray(y).tobytes(), digest_size=16)
    return track.name, track.is_stand_in, track.closed, float(track.length_m), digest.hexdigest()


def course_speed(name: str, trace: Trace, track: Track | None, directory: Path, formats: Sequence[str]) -> list[Path]:
    """Speed against distance with its limits and, beside it, the course coloured by the same speed scale.
    Courses of one geometry share one figure, its data replaced (:func:`evmdo.plotting.reused_figure`)."""
    distance, speed_kmh = np.asarray(trace.distance_m), TO_KMH * np.asarray(trace.speed_mps)
    if not isinstance(track, Track):  # a course without geometry (a test's synthetic lap) has no map
        track = None
    lap_length = track.length_m if track is not None and track.closed else distance[-1]
    laps = max(1, round(distance[-1] / lap_length))
    steady, braking = bool(trace.steady_state_speed_mps), bool(trace.braking_speed_mps)
    kind = ("course_speed", _geometry_key(track), float(lap_length), laps, steady, braking)
    figure, trace_axes, lines, colours = reused_figure(
        kind, lambda: _course_figure(track, float(lap_length), laps, steady, braking))
    if steady:
        lines["steady"].set_data(distance, TO_KMH * np.asarray(trace.steady_state_speed_mps))
    if braking:
        lines["braking"].set_data(distance, TO_KMH * np.asarray(trace.braking_speed_mps))
    lines["speed"].set_data(distance, speed_kmh)
    trace_axes.relim()
    trace_axes.autoscale_view()
    segment = np.diff(distance)
    time_s = float(np.sum(2.0 * segment / np.maximum(speed_kmh[1:] + speed_kmh[:-1], 1e-9) * TO_KMH))
    title = (f"{name}: {time_s:.2f} s over {distance[-1]:.0f} m ({laps} lap{'s' if laps > 1 else ''}), "
             f"mean {speed_kmh.mean():.1f} km/h, top {speed_kmh.max():.1f} km/h")
    trace_axes.set_title(title, fontsize=11)
    trace_axes.set_ylim(0, max(speed_kmh.max(), 1.0) * 1.32)
    if track is not None:
        lap_kmh = TO_KMH * _lap_speed_on_track(trace, track)
        colours.set_array(0.5 * (lap_kmh[1:] + lap_kmh[:-1]))  # each segment by its nodes' mean, as plot_track
        colours.set_clim(float(lap_kmh.min()), float(lap_kmh.max()))  # its colour bar follows
    tight_layout(figure)
    return save_figure(figure, directory, f"speed_{name}", formats)


def _acceleration_figure():
    figure, axes = new_figure(figsize=(8, 4))
    speed_line, = axes.plot([], [], color="tab:blue", lw=1.8, label="simulated speed")
    finish_point, = axes.plot([], [], "o", color="tab:red")
    axes.set(xlabel="distance, m", ylabel="speed, km/h", title="acceleration: standing start over the straight")
    axes.grid(alpha=0.3)
    axes.legend(loc="upper left", fontsize=8)
    return figure, axes, speed_line, finish_point, []


def acceleration_run(trace: Trace, time_s: float | None, directory: Path, formats: Sequence[str]) -> list[Path]:
    """Speed over the 75 m straight with the finish time and speed written on it (one figure per
    process, its data replaced: :func:`evmdo.plotting.reused_figure`)."""
    distance, speed_kmh = np.asarray(trace.distance_m), TO_KMH * np.asarray(trace.speed_mps)
    figure, axes, speed_line, finish_point, notes = reused_figure("speed_acceleration", _acceleration_figure)
    speed_line.set_data(distance, speed_kmh)
    finish_point.set_data([distance[-1]], [speed_kmh[-1]])
    remove_artists(notes)  # the last run's
    finish = f"finish: {speed_kmh[-1]:.1f} km/h" + (f" after {time_s:.3f} s" if time_s is not None else "")
    notes[:] = [axes.annotate(finish, (distance[-1], speed_kmh[-1]), xytext=(-10, -18), textcoords="offset points",
                              ha="right")]
    axes.relim()
    axes.autoscale_view()
    axes.set_ylim(0, speed_kmh.max() * 1.15)
    tight_layout(figure)
    return save_figure(figure, directory, "speed_acceleration", formats)


# Relative costs of the figures (CPU of each, measured with bench_report.py): a report drawing them
# on two cores starts the costliest
COSTS = {"course_map": 2.3, "course": 1.4, "acceleration": 0.8, "skidpad": 1.0, "gg_diagram": 1.4, "lap_energy": 1.5}


def plot_jobs(result: CompetitionResult, directory: Path, formats: Sequence[str] = DEFAULT_FORMATS,
              inputs: PlotInputs | None = None) -> list[PlotJob]:
    """Every plot the result supports, in order, as jobs that write their files into ``directory``."""
    from .plots_vehicle import gg_diagram, lap_energy, skidpad_point

    directory.mkdir(parents=True, exist_ok=True)
    traces = result.traces or {}
    tracks = inputs.tracks if inputs is not None else {}
    jobs: list[PlotJob] = []
    for name, trace in traces.items():
        if name == "acceleration":
            time_s = result.events.acceleration.time_s if result.events.acceleration else None
            jobs.append(PlotJob(COSTS["acceleration"], partial(acceleration_run, trace, time_s, directory, formats)))
        elif name == "skidpad" and inputs is not None and result.events.skidpad is not None:
            jobs.append(PlotJob(COSTS["skidpad"], partial(skidpad_point, result.events.skidpad, inputs, directory, formats)))
        else:
            cost = COSTS["course_map" if isinstance(tracks.get(name), Track) else "course"]
            jobs.append(PlotJob(cost, partial(course_speed, name, trace, tracks.get(name), directory, formats)))
    if traces:
        jobs.append(PlotJob(COSTS["gg_diagram"], partial(gg_diagram, traces, inputs, directory, formats)))
    if result.energy_per_lap_Wh:
        jobs.append(PlotJob(COSTS["lap_energy"], partial(lap_energy, result.energy_per_lap_Wh, inputs, directory, formats)))
    return jobs


def write_plots(result: CompetitionResult, directory: Path, formats: Sequence[str] = DEFAULT_FORMATS,
                inputs: PlotInputs | None = None) -> list[Path]:
    """Write every plot the result supports into ``directory``; returns the files written."""
    return [path for job in plot_jobs(result, directory, formats, inputs) for path in job.draw()]


def log_overlay(distance_m, simulated_mps, laps, title: str, path: Path) -> Path:
    """Measured speed of each logged lap over the simulated lap, and their difference."""
    figure, (speed_axes, difference_axes) = plt.subplots(2, 1, figsize=(11, 6.5), sharex=True,
                                                         gridspec_kw={"height_ratios": [2, 1]})
    colours = plt.get_cmap("viridis")
    for index, lap in enumerate(laps):
        colour = colours(index / max(1, len(laps) - 1))
        label = f"lap {lap.number}: {lap.time_s:.2f} s"
        speed_axes.plot(distance_m, [3.6 * v for v in lap.speed_mps], color=colour, lw=0.9, label=label)
        difference_axes.plot(distance_m, [3.6 * (v - s) for v, s in zip(lap.speed_mps, simulated_mps)], color=colour, lw=0.8)
    speed_axes.plot(distance_m, [3.6 * v for v in simulated_mps], color="black", lw=1.8, label="simulated")
    speed_axes.set(ylabel="speed [km/h]", title=title)
    speed_axes.set_ylim(bottom=0)
    speed_axes.legend(loc="lower right", fontsize=7, ncol=2)
    difference_axes.axhline(0.0, color="black", lw=0.8)
    difference_axes.set(xlabel="distance along the simulated lap [m]", ylabel="measured - simulated [km/h]")
    figure.tight_layout()
    path = Path(path)
    save_figure(figure, path.parent, path.stem, [path.suffix.lstrip(".") or "png"])
    return path
