"""The energy and state of charge of each endurance lap: bars of each lap's net accumulator energy
and, on a second axis, the charge left after it."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np

from evmdo.plotting import new_figure, remove_artists, reused_figure, save_figure, tight_layout

from .plots import PlotInputs

BAR_KINDS = ((False, "#8fd18f", "net energy of a running lap"),
             (True, "#f2b36b", "net energy of a standing-start lap (driver change)"))


def _energy_figure(standing: tuple[bool, ...], charge: bool):
    """The fixed parts for one pattern of standing and running laps: the bars (their heights set by each
    call), the lap ticks, the charge axis and its line, the legend."""
    laps = np.arange(1, len(standing) + 1)
    figure, bar_axes = new_figure(figsize=(8.5, 4.6))
    bars = []
    for kind, colour, label in BAR_KINDS:
        mask = np.asarray(standing, bool) == kind
        if mask.any():
            bars.append((mask, bar_axes.bar(laps[mask], np.zeros(int(mask.sum())), color=colour, label=label)))
    bar_axes.set(xlabel="endurance lap", ylabel="net battery energy per lap, Wh")
    bar_axes.set_xticks(np.arange(0, laps.size + 1), ["start", *map(str, laps)])
    charge_axes = charge_line = None
    if charge:
        charge_axes = bar_axes.twinx()
        charge_line, = charge_axes.plot([], [], "o-", color="tab:blue", lw=1.8, ms=4, label="state of charge after the lap")
        charge_axes.set_ylabel("state of charge, % of usable energy", color="tab:blue")
        charge_axes.set_ylim(0, 105)
        charge_axes.spines["right"].set_visible(True)
        handles = bar_axes.get_legend_handles_labels()[0] + charge_axes.get_legend_handles_labels()[0]
        bar_axes.legend(handles=handles, loc="upper center", bbox_to_anchor=(0.5, -0.14), ncol=3, fontsize=8, frameon=False)
    return figure, bar_axes, bars, charge_axes, charge_line, []


def lap_energy(energy_per_lap_Wh: Sequence[float], inputs: PlotInputs | None, directory: Path,
               formats: Sequence[str]) -> list[Path]:
    """Net accumulator energy of each endurance lap (bars) and the energy left after it (line); one
    figure per pattern of laps and process, its data replaced (:func:`evmdo.plotting.reused_figure`)."""
    laps = np.arange(1, len(energy_per_lap_Wh) + 1)
    energy = np.asarray(energy_per_lap_Wh, dtype=float)
    standing = np.zeros(laps.size, bool) if inputs is None else np.asarray(inputs.standing_laps[:laps.size], bool)
    pattern = tuple(bool(lap) for lap in standing)
    figure, bar_axes, bars, charge_axes, charge_line, notes = reused_figure(
        ("lap_energy", pattern, inputs is not None), lambda: _energy_figure(pattern, inputs is not None))
    remove_artists(notes)  # the last car's bar labels and charge note
    for mask, container in bars:
        for bar, height in zip(container.patches, energy[mask]):
            bar.set_height(height)
        container.datavalues = energy[mask]
        notes += bar_axes.bar_label(container, fmt="%.0f", fontsize=7, padding=1)
    title = f"endurance: {energy.sum():.0f} Wh over {laps.size} laps"
    if inputs is not None and charge_axes is not None and charge_line is not None:
        remaining = inputs.usable_energy_Wh - np.concatenate([[0.0], np.cumsum(energy)])
        charge_line.set_data(np.arange(0, laps.size + 1), 100 * remaining / inputs.usable_energy_Wh)
        charge_axes.relim()
        charge_axes.autoscale_view()
        notes.append(charge_axes.annotate(
            f"{remaining[-1]:.0f} Wh left ({100 * remaining[-1] / inputs.usable_energy_Wh:.0f} %)",
            (laps.size, 100 * remaining[-1] / inputs.usable_energy_Wh), xytext=(-10, 12), textcoords="offset points",
            ha="right", color="tab:blue", bbox={"boxstyle": "round", "fc": "white", "ec": "tab:blue", "alpha": 0.9}))
        title += f" of {inputs.usable_energy_Wh:.0f} Wh usable"
        if laps.size < inputs.endurance_laps:
            title += f"; pack empty after lap {laps.size} of {inputs.endurance_laps}"
    bar_axes.set_title(title)
    bar_axes.relim()
    bar_axes.autoscale_view()
    bar_axes.set_ylim(0, energy.max() * 1.2 if energy.size and energy.max() > 0 else 1.0)
    tight_layout(figure)
    return save_figure(figure, directory, "endurance_energy_per_lap", formats)
