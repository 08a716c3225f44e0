"""Plot of downforce and drag against each angle: surrogate sweeps with the DOE points."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from .doe import INPUTS, read_doe
from .settings import load_settings
from .standin import ELEMENTS
from .surrogate import AeroSurrogate

_LABELS = {"downforce_area_m2": "C_L A (m$^2$)", "drag_area_m2": "C_D A (m$^2$)"}


def plot_angle_sweeps(output: str | Path, surrogate_path: str | Path | None = None) -> Path:
    """Write a 2 x 3 PNG: C_L A and C_D A against each angle.

    Lines: the surrogate with the other angles at 0, at the reference state. Points: every DOE
    sample against that angle, coloured by speed (they are at their own speeds and ride
    heights, hence the spread).
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    surrogate = AeroSurrogate.load(surrogate_path)
    inputs, outputs = read_doe(surrogate.training_csv)
    state = load_settings().reference_state()
    sweep = np.linspace(-4.0, 4.0, 81)
    figure, axes = plt.subplots(2, 3, figsize=(13, 7), sharex=True, layout="constrained")
    for column, element in enumerate(ELEMENTS):
        points = np.zeros((len(sweep), len(INPUTS)))
        points[:, column] = sweep
        points[:, 3:] = [state["speed_mps"], state["ride_height_front_mm"], state["ride_height_rear_mm"]]
        predicted = surrogate.predict(points)
        for row, name in enumerate(_LABELS):
            ax = axes[row, column]
            scatter = ax.scatter(inputs[:, column], outputs[:, row], c=inputs[:, 3], s=6, cmap="viridis",
                                 alpha=0.5, label="DOE samples")
            ax.plot(sweep, predicted[name], color="crimson", lw=2, label=f"surrogate at {state['speed_mps']:.1f} m/s, static")
            ax.set_ylabel(_LABELS[name])
            ax.grid(alpha=0.3)
            if row == 1:
                ax.set_xlabel(element.replace("_deg", " (deg)"))
    figure.colorbar(scatter, ax=axes, label="DOE sample speed (m/s)", shrink=0.8)
    axes[0, 0].legend(loc="lower left", fontsize=8)
    figure.suptitle(f"Aero surrogate against each angle ({surrogate.source})", fontsize=9)
    output = Path(output)
    figure.savefig(output, dpi=110)
    plt.close(figure)
    return output
