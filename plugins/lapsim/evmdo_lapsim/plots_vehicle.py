"""Figures of the car rather than of a course: the g-g diagram inside the friction envelope the
simulator's own acceleration tables give, the skid-pad operating point on the car's cornering
capability, and the energy and state of charge of each endurance lap."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from evmdo.contracts import SkidpadResult, Trace
from evmdo.plotting import new_figure, pyplot, remove_artists, reused_figure, save_figure, tight_layout

from .envelope import Performance
from .plots import PlotInputs

plt = pyplot()  # the house style from the first figure on (importing matplotlib.pyplot here would skip it)

STANDARD_GRAVITY = 9.80665
ENVELOPE_POINTS = 80
ENVELOPE_SPEED_PERCENTILES = (10, 50, 90)  # of the courses' speeds: slow corners, typical, fast sweepers
ENVELOPE_NAMES = ("slow corners, 10th percentile", "median", "fast, 90th percentile")
MARKERS_PER_EVENT = 14  # a straight-line run has hundreds of points on one line: a few markers show it
COURSE_STYLE = {"endurance": ("tab:blue", 3, 0.25), "autocross": ("tab:green", 3, 0.25)}
EVENT_MARKERS = {"acceleration": ("tab:red", "^", 22), "skidpad": ("tab:purple", "D", 60)}


def friction_envelope(performance: Performance, speed_mps: float) -> tuple[np.ndarray, np.ndarray]:
    """The closed g-g envelope at one speed, in g (lateral, longitudinal): the most the tires,
    motors and brakes give from the simulator's drive and brake tables, out to the steady-state
    lateral limit at that speed."""
    steady = performance.steady
    lateral_max = float(np.interp(speed_mps, steady.speed_mps, steady.lateral_capability_mps2))
    lateral = np.linspace(0.0, max(lateral_max, 0.0), ENVELOPE_POINTS)
    speeds = np.full_like(lateral, speed_mps)
    drive, brake = performance.drive.lookup(speeds, lateral), performance.brake.lookup(speeds, lateral)
    right_lateral = np.concatenate([lateral, lateral[::-1]])
    right_longitudinal = np.concatenate([drive, -brake[::-1]])
    closed_lateral = np.concatenate([right_lateral, -right_lateral[::-1]])
    closed_longitudinal = np.concatenate([right_longitudinal, right_longitudinal[::-1]])
    return closed_lateral / STANDARD_GRAVITY, closed_longitudinal / STANDARD_GRAVITY


def _course_speeds(traces: Mapping[str, Trace]) -> np.ndarray:
    courses = [np.asarray(t.speed_mps) for n, t in traces.items() if n in COURSE_STYLE] or \
              [np.asarray(t.speed_mps) for t in traces.values()]
    return np.concatenate(courses)


def _gg_figure(envelopes: int, courses: tuple[str, ...], events: tuple[str, ...]):
    """A g-g diagram's fixed parts: its envelopes' lines, the events' point sets (filled by each call), the axes."""
    figure, axes = new_figure(figsize=(7.5, 8.6))
    lines = [axes.plot([], [], color=shade, ls=style, lw=1.4)[0]
             for shade, style in list(zip(("0.6", "0.15", "0.4"), (":", "-", "--")))[:envelopes]]
    points = {}
    for name in courses:  # courses first, the single-manoeuvre events drawn on top
        colour, size, alpha = COURSE_STYLE[name]
        points[name] = axes.scatter([], [], s=size, alpha=alpha, color=colour, label=name, zorder=2,
                                    rasterized=True)  # thousands of points: a bitmap layer keeps the SVG and PDF small
    for name in events:
        colour, marker, size = EVENT_MARKERS[name]
        points[name] = axes.scatter([], [], s=size, marker=marker, color=colour, edgecolor="k", linewidth=0.4,
                                    label=name, zorder=3)
    axes.axhline(0, color="0.6", lw=0.5)
    axes.axvline(0, color="0.6", lw=0.5)
    axes.set(xlabel="lateral acceleration, g", ylabel="longitudinal acceleration, g (+ driving, - braking)",
             title="g-g diagram: every event inside the car's limits")
    axes.set_aspect("equal", adjustable="datalim")
    axes.grid(alpha=0.3)
    return figure, axes, lines, points


def gg_diagram(traces: Mapping[str, Trace], inputs: PlotInputs | None, directory: Path,
               formats: Sequence[str]) -> list[Path]:
    """Longitudinal against lateral acceleration of every event, inside the car's envelope (one figure
    per set of events and process, its data replaced: :func:`evmdo.plotting.reused_figure`)."""
    courses = tuple(n for n, t in traces.items() if n in COURSE_STYLE and t.ax_mps2 and t.ay_mps2)
    events = tuple(n for n in EVENT_MARKERS if (e := traces.get(n)) is not None and e.ax_mps2 and e.ay_mps2)
    speeds = [] if inputs is None else np.percentile(_course_speeds(traces), ENVELOPE_SPEED_PERCENTILES)
    figure, axes, lines, points = reused_figure(("gg_diagram", len(speeds), courses, events),
                                                lambda: _gg_figure(len(speeds), courses, events))
    for line, speed, name in zip(lines, speeds, ENVELOPE_NAMES):
        assert inputs is not None
        line.set_data(*friction_envelope(inputs.performance, float(speed)))
        line.set_label(f"car's limit at {speed * 3.6:.0f} km/h ({name} course speed)")
    for name in courses:
        trace = traces[name]
        points[name].set_offsets(np.column_stack([np.asarray(trace.ay_mps2), np.asarray(trace.ax_mps2)]) / STANDARD_GRAVITY)
    for name in events:
        event = traces[name]
        every = max(1, len(event.ax_mps2 or ()) // MARKERS_PER_EVENT)
        points[name].set_offsets(np.column_stack([np.asarray(event.ay_mps2)[::every],
                                                  np.asarray(event.ax_mps2)[::every]]) / STANDARD_GRAVITY)
    axes.relim()
    axes.autoscale_view()
    legend = axes.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=2, frameon=False)
    for handle in legend.legend_handles:  # legend markers one size, whatever the points' sizes
        if handle is not None and hasattr(handle, "set_sizes"):
            handle.set_sizes([30])
            handle.set_alpha(1.0)
    tight_layout(figure)
    return save_figure(figure, directory, "gg_diagram", formats)


def _skidpad_figure(radius_m: float):
    figure, axes = new_figure(figsize=(8, 4.6))
    capability, = axes.plot([], [], color="tab:blue", lw=2, label="car's steady-state lateral capability")
    demand, = axes.plot([], [], color="tab:orange", lw=1.5, ls="--", label=f"needed on the r = {radius_m:g} m circle (v\u00b2/r)")
    point, = axes.plot([], [], "o", color="tab:red", ms=9, zorder=3)
    axes.set(xlabel="speed, km/h", ylabel="lateral acceleration, g",
             title="skid pad: the fastest speed the car can hold on the circle")
    axes.grid(alpha=0.3)
    axes.legend(loc="upper left", fontsize=8)
    return figure, axes, (capability, demand, point), []


def skidpad_point(result: SkidpadResult, inputs: PlotInputs, directory: Path, formats: Sequence[str]) -> list[Path]:
    """Where the skid-pad speed comes from: the car's steady-state lateral capability against speed
    meets the lateral acceleration the circle asks for at that speed (one figure per circle and
    process, its data replaced: :func:`evmdo.plotting.reused_figure`)."""
    steady = inputs.performance.steady
    speed = np.asarray(steady.speed_mps)
    usable = (speed > 0) & (np.asarray(steady.lateral_capability_mps2) >= 0)
    capability_g = np.asarray(steady.lateral_capability_mps2)[usable] / STANDARD_GRAVITY
    speed_kmh = speed[usable] * 3.6
    demand_g = (speed[usable] ** 2 / inputs.skidpad_radius_m) / STANDARD_GRAVITY
    lateral_g = (result.speed_kmh / 3.6) ** 2 / inputs.skidpad_radius_m / STANDARD_GRAVITY
    figure, axes, (capability, demand, point), notes = reused_figure(
        ("skidpad", inputs.skidpad_radius_m), lambda: _skidpad_figure(inputs.skidpad_radius_m))
    capability.set_data(speed_kmh, capability_g)
    demand.set_data(speed_kmh, demand_g)
    point.set_data([result.speed_kmh], [lateral_g])
    remove_artists(notes)  # the last car's
    notes[:] = [axes.annotate(f"skid pad: {result.speed_kmh:.1f} km/h held constant\n{lateral_g:.2f} g lateral, "
                              f"lap {result.time_s:.3f} s", (result.speed_kmh, lateral_g), xytext=(18, -34),
                              textcoords="offset points", arrowprops={"arrowstyle": "->"}, fontsize=9)]
    axes.relim()
    axes.autoscale_view()
    axes.set_ylim(0, max(capability_g.max(), lateral_g) * 1.25)
    axes.set_xlim(0, min(speed_kmh.max(), 2.5 * result.speed_kmh))
    tight_layout(figure)
    return save_figure(figure, directory, "skidpad", formats)


from .plots_energy import lap_energy  # noqa: E402, F401 - re-exported: the figures of the car are imported from here
