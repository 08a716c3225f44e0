"""``evmdo lapsim VEHICLE.yaml`` and ``evmdo lapsim load-spectrum VEHICLE.yaml``: parsers and handlers.

The contracts, the vehicle assembly and the plots are imported where they are used: the parser
module of every other command imports this one, and ``evmdo study --help`` needs none of them.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from ..errors import InputError
from ..plugins import EvmdoPluginManager
from .format import number, quantity
from .util import DeprecatedAlias, plugin_call, sourced, table


def _parse_events(raw: str | None) -> list[str] | None:
    if raw is None:
        return None
    from ..contracts import EVENTS

    events = [e.strip() for e in raw.split(",") if e.strip()]
    unknown = [e for e in events if e not in EVENTS]
    if unknown:
        raise InputError(f"unknown event {unknown[0]!r}; events are {', '.join(EVENTS)}", key="--events", value=raw)
    return events


LOAD_SPECTRUM_WORD = "load-spectrum"
LOAD_SPECTRUM = "lapsim load-spectrum"  # the parser's name: `evmdo lapsim load-spectrum` is routed to it
LOAD_SPECTRUM_HELP = "motor torque x speed histogram over repeated runs of one event (the geartrain's load)"


def events_option(parser: argparse.ArgumentParser, **kwargs) -> None:
    """``--events`` (``--event`` still accepted, with a deprecation warning)."""
    parser.add_argument("--events", "--event", dest="events", action=DeprecatedAlias, deprecated={"--event": "--events"},
                        **kwargs)


def _vehicle_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("vehicle", type=Path, help="vehicle YAML (see examples/baseline.yaml)")
    parser.add_argument("--simulator", default=None, help="lap simulator plugin (the only one when omitted)")
    parser.add_argument("--track", dest="tracks", action="append", default=[], metavar="EVENT=PATH",
                        help="course of an event, e.g. endurance=lap.csv (= --set competition.tracks.EVENT=PATH)")


def add_lapsim_arguments(parser: argparse.ArgumentParser) -> None:
    """``evmdo lapsim VEHICLE.yaml`` options."""
    _vehicle_arguments(parser)
    events_option(parser, default=None, metavar="EVENT[,EVENT]", help="comma-separated events (all five when omitted)")
    parser.add_argument("--plot", type=Path, default=None, metavar="DIR",
                        help="write speed traces with track maps, g-g, skid-pad and energy plots into DIR")
    parser.add_argument("--format", dest="formats", default=None, metavar="png,svg,pdf",
                        help="with --plot: figure file formats, comma-separated (default png)")
    parser.add_argument("--log", type=Path, default=None, metavar="LOG",
                        help="compare a logged run (CSV or .mat: time, speed, optionally latitude/longitude) lap by lap")
    parser.add_argument("--log-event", default="endurance", choices=["endurance", "autocross"],
                        help="course the log was driven on (default endurance)")


def add_load_spectrum_arguments(parser: argparse.ArgumentParser) -> None:
    """``evmdo lapsim load-spectrum VEHICLE.yaml`` options."""
    from ..contracts import EVENTS

    _vehicle_arguments(parser)
    events_option(parser, default="autocross", metavar="EVENT", choices=[e for e in EVENTS if e != "efficiency"],
                  help="the one event repeated (default autocross)")
    parser.add_argument("--repeat", type=int, default=440, help="number of event repetitions (thesis: 440 autocross)")
    parser.add_argument("--output", type=Path, default=None, help="write the MotorLoadSpectrum JSON here")


def _vehicle_config(args: argparse.Namespace) -> dict:
    """The vehicle file with its overrides: read before any plugin loads, so that a bad file fails fast."""
    from ..competition import track_overrides
    from ..vehicle import load_vehicle_file

    return load_vehicle_file(args.vehicle, args.overrides + track_overrides(args.tracks))


def _assembly(args: argparse.Namespace, manager: EvmdoPluginManager, config: dict | None = None):
    from ..vehicle import assemble_vehicle

    config = _vehicle_config(args) if config is None else config
    return assemble_vehicle(config, manager, str(args.vehicle))


def render_competition(result: dict) -> str:
    rows = []
    for event, values in result["events"].items():
        if values is None:
            continue
        details = ", ".join(f"{k}={quantity(k, v)}" for k, v in values.items() if k != "score")
        rows.append([event, f"{values['score']:.2f}", details])
    rows.append(["total", f"{result['total_score']:.2f}", ""])
    text = table(rows, ["event", "points", "details"])
    loads = result.get("loads") or {}
    if loads:
        columns = ("losses_W", "motor_losses_Wh", "inverter_losses_Wh", "friction_brake_Wh", "peak_power_W", "rms_power_W")
        text += "\n\n" + table([[event, *(quantity(c, values[c]) for c in columns)] for event, values in loads.items()],
                                ["loads", *columns])
    competition = result.get("competition")
    if competition:
        tracks = ", ".join(f"{event}={path}" for event, path in competition["tracks"].items())
        text += f"\ncompetition: {competition['name']}; courses: {tracks}"
    if result.get("plots"):
        names = ", ".join(Path(p).name for p in result["plots"])
        text += f"\n{len(result['plots'])} plots written to {result['plot_dir']}: {names}"
    return text


def lapsim(args: argparse.Namespace, manager: EvmdoPluginManager):
    from ..plotting import parse_formats

    events = _parse_events(args.events)
    formats = parse_formats(args.formats)
    config = _vehicle_config(args)
    simulator = manager.simulator(args.simulator)
    assembly = _assembly(args, manager, config)
    simulator.warn_ignored(assembly)
    if args.log is not None:
        return _compare_log(args, simulator, assembly)
    result = sourced(str(args.vehicle), plugin_call, f"simulator '{simulator.name}'", simulator.simulate, assembly,
                     events, traces=args.plot is not None)
    payload = result.model_dump(exclude={"traces", "energy_per_lap_Wh"}, exclude_none=True)
    payload["competition"] = {"name": assembly.competition.name,
                              "tracks": {e: t.path for e, t in assembly.competition.tracks}}
    if args.plot is not None:
        args.plot.mkdir(parents=True, exist_ok=True)
        written = plugin_call(f"simulator '{simulator.name}' plots", simulator.write_plots, assembly, result, args.plot,
                              formats=formats)
        payload["plots"] = [str(p) for p in written]
        payload["plot_dir"] = str(args.plot)
    return payload, render_competition


def _compare_log(sub: argparse.Namespace, simulator, assembly):
    directory = sub.plot if sub.plot is not None else Path(".")
    plot = directory / f"{sub.log.stem}_overlay.png"
    result = sourced(str(sub.vehicle), plugin_call, f"simulator '{simulator.name}'", simulator.compare_log, assembly,
                     sub.log, sub.log_event, plot)
    return result, render_log


def render_log(result: dict) -> str:
    rows = [[row["lap"], f"{row['start_s']:.1f}", f"{row['time_s']:.2f}", f"{row['time_difference_s']:+.2f}",
             f"{row['mean_speed_kmh']:.1f}", f"{row['rms_speed_difference_kmh']:.1f}",
             f"{100 * row['share_below_simulated']:.0f} %"] for row in result["laps"]]
    header = (f"{result['log']}: {len(rows)} laps found by {result['lap_detection']} on {result['course']} "
              f"({result['course_length_m']:.0f} m); simulated lap {result['simulated_lap_s']:.2f} s, "
              f"best logged {result['best_lap_s']:.2f} s, mean {result['mean_lap_s']:.2f} s")
    text = header + "\n" + table(rows, ["lap", "start [s]", "time [s]", "vs sim [s]", "mean [km/h]",
                                        "rms diff [km/h]", "below sim"])
    return text + (f"\nplot: {result['plot']}" if result.get("plot") else "")


def load_spectrum(args: argparse.Namespace, manager: EvmdoPluginManager):
    if args.repeat < 1:
        raise InputError("must be at least 1", key="--repeat", value=args.repeat)
    simulator = manager.simulator(args.simulator)
    assembly = _assembly(args, manager)
    spectrum = sourced(str(args.vehicle), plugin_call, f"simulator '{simulator.name}'", simulator.load_spectrum,
                       assembly, args.events, args.repeat)
    data = spectrum.model_dump()
    total = float(sum(map(sum, spectrum.time_s)))
    summary = {"event": args.events, "repeat": args.repeat, "total_time_s": total}
    if args.output is not None:
        args.output.parent.mkdir(parents=True, exist_ok=True)
        args.output.write_text(json.dumps(data, indent=1))
        return {"output": str(args.output), **summary}, render_spectrum
    return data, lambda _: render_spectrum({**summary, "torque_bins": len(spectrum.time_s),
                                            "speed_bins": len(spectrum.time_s[0]) if spectrum.time_s else 0})


def render_spectrum(result: dict) -> str:
    where = f"wrote {result['output']}: " if "output" in result else ""
    bins = (f"; {result['torque_bins']} torque x {result['speed_bins']} speed bins (--json or --output for the histogram)"
            if "torque_bins" in result else "")
    return f"{where}{result['event']} x {result['repeat']}, {number(result['total_time_s'], 1)} s in total{bins}"
