"""Plugin commands: ``evmdo subsystem aero train [CSV]`` and ``evmdo subsystem aero plot``."""

from __future__ import annotations

import argparse

from evmdo.commands import PluginCommand

from .kriging import KERNELS, TRENDS


def _train_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("csv", nargs="?", default=None,
                        help="DOE CSV (columns in evmdo_aero.doe); default: the packaged stand-in DOE")
    parser.add_argument("--output", default=None,
                        help="surrogate JSON to write; default: the packaged one for the packaged CSV, else <csv stem>.surrogate.json beside it")
    parser.add_argument("--holdout", type=float, default=0.2, help="fraction of rows held out to measure the error (0: none)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the hold-out split and the hyperparameter search")
    parser.add_argument("--n-start", type=int, default=1, help="multistarts of smt's likelihood optimisation")
    parser.add_argument("--kernel", choices=KERNELS, default="matern52", help="smt correlation kernel")
    parser.add_argument("--trend", choices=TRENDS, default="constant", help="smt regression trend")


def _train(args: argparse.Namespace) -> dict:
    from .training import train

    document = train(args.csv, args.output, holdout_fraction=args.holdout, seed=args.seed, n_start=args.n_start,
                     poly=args.trend, corr=args.kernel)
    return {"written": document["written"], "training_data": document["training_data"],
            "holdout": document["holdout"], "theta": {k: v["theta"] for k, v in document["models"].items()}}


def _render_train(result: dict) -> str:
    lines = [f"wrote {result['written']} ({result['training_data']['rows']} rows of {result['training_data']['path']})"]
    if result["holdout"]["errors"]:
        lines.append(f"hold-out errors on {result['holdout']['rows']} rows (fraction of each output's range):")
        for name, error in result["holdout"]["errors"].items():
            lines.append(f"  {name:24s} rms {100 * error['rmse_fraction_of_range']:.3f} %  max {100 * error['max_fraction_of_range']:.3f} %")
    lines.append("if the model is not the packaged one, point EVMDO_AERO_SURROGATE at it")
    return "\n".join(lines)


def train_command() -> PluginCommand:
    return PluginCommand(group="aero", name="train", help="refit the Kriging models to a DOE CSV and rewrite the surrogate JSON",
                         add_arguments=_train_arguments, run=_train, render=_render_train)


def _plot_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--output", default="aero_angles.png", help="PNG file to write")
    parser.add_argument("--surrogate", default=None, help="surrogate JSON; default: $EVMDO_AERO_SURROGATE or the packaged one")


def _plot(args: argparse.Namespace) -> dict:
    from .plotting import plot_angle_sweeps

    return {"written": str(plot_angle_sweeps(args.output, args.surrogate))}


def plot_command() -> PluginCommand:
    return PluginCommand(group="aero", name="plot", help="plot downforce and drag against each angle with the DOE points",
                         add_arguments=_plot_arguments, run=_plot, render=lambda result: f"wrote {result['written']}")
