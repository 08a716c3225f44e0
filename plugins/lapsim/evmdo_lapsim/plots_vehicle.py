"""Figures of the car rather than of a course: the g-g diagram inside the friction envelope the
simulator's own acceleration tables give, the skid-pad operating point on the car's cornering
capability, and the energy and state of charge of each endurance lap."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path

import numpy as np

from evmdo.contracts import SkidpadResult, Trace
from evmdo.plotting import pyplot, save_figure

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


def gg_diagram(traces: Mapping[str, Trace], inputs: PlotInputs | None, directory: Path,
               formats: Sequence[str]) -> list[Path]:
    """Longitudinal against lateral acceleration of every event, inside the car's envelope."""
    figure, axes = plt.subplots(figsize=(7.5, 8.6))
    if inputs is not None:
        speeds = np.percentile(_course_speeds(traces), ENVELOPE_SPEED_PERCENTILES)
        for speed, name, shade, style in zip(speeds, ENVELOPE_NAMES, ("0.6", "0.15", "0.4"), (":", "-", "--")):
            lateral, longitudinal = friction_envelope(inputs.performance, float(speed))
            axes.plot(lateral, longitudinal, color=shade, ls=style, lw=1.4,
                      label=f"car's limit at {speed * 3.6:.0f} km/h ({name} course speed)")
    for name, trace in traces.items():  # courses first, the single-manoeuvre events drawn on top
        if name in COURSE_STYLE and trace.ax_mps2 and trace.ay_mps2:
            colour, size, alpha = COURSE_STYLE[name]
            axes.scatter(np.asarray(trace.ay_mps2) / STANDARD_GRAVITY, np.asarray(trace.ax_mps2) / STANDARD_GRAVITY,
                         s=size, alpha=alpha, color=colour, label=name, zorder=2,
                         rasterized=True)  # thousands of points: a bitmap layer keeps the SVG and PDF small
    for name, (colour, marker, size) in EVENT_MARKERS.items():
        event = traces.get(name)
        if event is not None and event.ax_mps2 and event.ay_mps2:
            every = max(1, len(event.ax_mps2) // MARKERS_PER_EVENT)
            axes.scatter(np.asarray(event.ay_mps2)[::every] / STANDARD_GRAVITY,
                         np.asarray(event.ax_mps2)[::every] / STANDARD_GRAVITY,
                         s=size, marker=marker, color=colour, edgecolor="k", linewidth=0.4, label=name, zorder=3)
    axes.axhline(0, color="0.6", lw=0.5)
    axes.axvline(0, color="0.6", lw=0.5)
    axes.set(xlabel="lateral acceleration, g", ylabel="longitudinal acceleration, g (+ driving, - braking)",
             title="g-g diagram: every event inside the car's limits")
    axes.set_aspect("equal", adjustable="datalim")
    axes.grid(alpha=0.3)
    legend = axes.legend(fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=2, frameon=False)
    for handle in legend.legend_handles:  # legend markers one size, whatever the points' sizes
        if handle is not None and hasattr(handle, "set_sizes"):
            handle.set_sizes([30])
            handle.set_alpha(1.0)
    figure.tight_layout()
    return save_figure(figure, directory, "gg_diagram", formats)


def skidpad_point(result: SkidpadResult, inputs: PlotInputs, directory: Path, formats: Sequence[str]) -> list[Path]:
    """Where the skid-pad speed comes from: the car's steady-state lateral capability against speed
    meets the lateral acceleration the circle asks for at that speed."""
    steady = inputs.performance.steady
    speed = np.asarray(steady.speed_mps)
    usable = (speed > 0) & (np.asarray(steady.lateral_capability_mps2) >= 0)
    capability_g = np.asarray(steady.lateral_capability_mps2)[usable] / STANDARD_GRAVITY
    speed_kmh = speed[usable] * 3.6
    demand_g = (speed[usable] ** 2 / inputs.skidpad_radius_m) / STANDARD_GRAVITY
    lateral_g = (result.speed_kmh / 3.6) ** 2 / inputs.skidpad_radius_m / STANDARD_GRAVITY
    figure, axes = plt.subplots(figsize=(8, 4.6))
    axes.plot(speed_kmh, capability_g, color="tab:blue", lw=2, label="car's steady-state lateral capability")
    axes.plot(speed_kmh, demand_g, color="tab:orange", lw=1.5, ls="--",
              label=f"needed on the r = {inputs.skidpad_radius_m:g} m circle (v\u00b2/r)")
    axes.plot(result.speed_kmh, lateral_g, "o", color="tab:red", ms=9, zorder=3)
    axes.annotate(f"skid pad: {result.speed_kmh:.1f} km/h held constant\n{lateral_g:.2f} g lateral, "
                  f"lap {result.time_s:.3f} s", (result.speed_kmh, lateral_g), xytext=(18, -34),
                  textcoords="offset points", arrowprops={"arrowstyle": "->"}, fontsize=9)
    axes.set_ylim(0, max(capability_g.max(), lateral_g) * 1.25)
    axes.set_xlim(0, min(speed_kmh.max(), 2.5 * result.speed_kmh))
    axes.set(xlabel="speed, km/h", ylabel="lateral acceleration, g",
             title="skid pad: the fastest speed the car can hold on the circle")
    axes.grid(alpha=0.3)
    axes.legend(loc="upper left", fontsize=8)
    figure.tight_layout()
    return save_figure(figure, directory, "skidpad", formats)


def lap_energy(energy_per_lap_Wh: Sequence[float], inputs: PlotInputs | None, directory: Path,
               formats: Sequence[str]) -> list[Path]:
    """Net accumulator energy of each endurance lap (bars) and the energy left after it (line)."""
    laps = np.arange(1, len(energy_per_lap_Wh) + 1)
    energy = np.asarray(energy_per_lap_Wh, dtype=float)
    standing = np.zeros(laps.size, bool) if inputs is None else np.asarray(inputs.standing_laps[:laps.size], bool)
    figure, bar_axes = plt.subplots(figsize=(8.5, 4.6))
    for mask, colour, label in ((~standing, "#8fd18f", "net energy of a running lap"),
                                (standing, "#f2b36b", "net energy of a standing-start lap (driver change)")):
        if mask.any():
            bars = bar_axes.bar(laps[mask], energy[mask], color=colour, label=label)
            bar_axes.bar_label(bars, fmt="%.0f", fontsize=7, padding=1)
    bar_axes.set(xlabel="endurance lap", ylabel="net battery energy per lap, Wh")
    bar_axes.set_xticks(np.arange(0, laps.size + 1), ["start", *map(str, laps)])
    title = f"endurance: {energy.sum():.0f} Wh over {laps.size} laps"
    if inputs is not None:
        remaining = inputs.usable_energy_Wh - np.concatenate([[0.0], np.cumsum(energy)])
        charge_axes = bar_axes.twinx()
        charge_axes.plot(np.arange(0, laps.size + 1), 100 * remaining / inputs.usable_energy_Wh, "o-", color="tab:blue",
                         lw=1.8, ms=4, label="state of charge after the lap")
        charge_axes.set_ylabel("state of charge, % of usable energy", color="tab:blue")
        charge_axes.set_ylim(0, 105)
        charge_axes.spines["right"].set_visible(True)
        charge_axes.annotate(f"{remaining[-1]:.0f} Wh left ({100 * remaining[-1] / inputs.usable_energy_Wh:.0f} %)",
                             (laps.size, 100 * remaining[-1] / inputs.usable_energy_Wh), xytext=(-10, 12),
                             textcoords="offset points", ha="right", color="tab:blue",
                             bbox={"boxstyle": "round", "fc": "white", "ec": "tab:blue", "alpha": 0.9})
        title += f" of {inputs.usable_energy_Wh:.0f} Wh usable"
        if laps.size < inputs.endurance_laps:
            title += f"; pack empty after lap {laps.size} of {inputs.endurance_laps}"
        handles = bar_axes.get_legend_handles_labels()[0] + charge_axes.get_legend_handles_labels()[0]
        bar_axes.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=3, fontsize=8, frameon=False)
    bar_axes.set_title(title)
    bar_axes.set_ylim(0, energy.max() * 1.2 if energy.size and energy.max() > 0 else 1.0)
    figure.tight_layout()
    return save_figure(figure, directory, "endurance_energy_per_lap", formats)
