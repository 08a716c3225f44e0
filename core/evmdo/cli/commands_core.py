"""``evmdo plugins``, ``evmdo schema``, ``evmdo subsystem NAME spec|evaluate|optimize`` and plugin commands."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import yaml

from ..errors import InputError, shorten
from ..io import load_yaml, parse_model
from ..plugins import EvmdoPluginManager
from .format import key_values, quantity
from .util import plugin_call, table


def plugins(args: argparse.Namespace, manager: EvmdoPluginManager):
    manager.subsystems(), manager.simulators(), manager.commands()  # load and surface hook errors
    infos = [info.as_dict() for info in manager.infos]

    def render(rows):
        body = [[r["name"], r["distribution"], r["version"], r["kind"], r["error"] or ""] for r in rows]
        return table(body, ["name", "distribution", "version", "kind", "error"]) if rows else "no evmdo plugins installed"
    return infos, render


def schema(args: argparse.Namespace, manager: EvmdoPluginManager):
    from ..schema import json_schemas  # the contracts: imported by the commands that use them, not by the parser

    schemas = json_schemas(args.names)
    if args.output:
        args.output.mkdir(parents=True, exist_ok=True)
        for name, body in schemas.items():
            (args.output / f"{name}.schema.json").write_text(json.dumps(body, indent=2))
        written = {"written": sorted(str(args.output / f"{n}.schema.json") for n in schemas)}
        return written, lambda r: f"wrote {len(r['written'])} schemas into {args.output}"
    return schemas, render_schemas


def render_schemas(schemas: dict) -> str:
    """One line per contract: its name, field count and description (the schemas themselves with --json)."""
    rows = [[name, str(len(body.get("properties", {}))), shorten(body.get("description", ""), 90)]
            for name, body in schemas.items()]
    return table(rows, ["contract", "fields", "description"]) + "\n(--json prints the schemas, --output DIR writes them)"


def _evaluate(subsystem, path: Path, overrides: list[str]):
    data = load_yaml(path, overrides)
    state, raw_options = data.pop("state", None), data.pop("options", None)
    if state is not None and not isinstance(state, dict):
        raise InputError("state must be a mapping", source=str(path), key="state", value=state)
    try:
        options = subsystem.parse_options(raw_options) if raw_options is not None else None
        arguments = (data, state) if options is None else (data, state, options)
        evaluation = plugin_call(f"subsystem '{subsystem.spec.name}'", subsystem.evaluate, *arguments)
    except InputError as error:
        raise InputError(str(error), source=str(path)) from None
    result = evaluation.model_dump()
    result["feasible"] = evaluation.feasible
    result["violation"] = evaluation.violation
    return result


def _optimize(subsystem, path: Path, overrides: list[str]):
    from ..contracts import Targets

    targets = parse_model(Targets, load_yaml(path, overrides), str(path))
    try:  # the core's protocol validates targets, options and solver
        response = plugin_call(f"subsystem '{subsystem.spec.name}'", subsystem.optimize, targets)
    except InputError as error:
        raise InputError(str(error), source=str(path)) from None
    return response.model_dump()


def spec_document(subsystem) -> dict:
    """The spec as JSON, with the JSON schema of its options model."""
    from ..contracts import Targets

    document = subsystem.spec.model_dump()
    model = subsystem.spec.options_model
    document["options"] = model.model_json_schema() if model is not None else None
    # what `optimize` reads: the example's values under `values:` (the Targets contract)
    document["example_targets_file"] = Targets(values=subsystem.spec.example_targets).model_dump(
        include={"values"})
    return document


def render_outputs(result: dict) -> str:
    """An evaluation or a response: the design, the outputs, then feasibility and the solver's figures."""
    lines = key_values(result.get("design", {}))
    lines.append("--")
    lines += key_values(result.get("outputs", {}))
    for key in ("feasible", "violation", "constraint_violations", "target_deviation", "evaluations", "wall_time_s"):
        if key in result:
            lines.append(f"{key}: {quantity(key, result[key])}")
    return "\n".join(lines)


def render_spec(document: dict) -> str:
    """A subsystem's spec for a person: variables, outputs, targets and a targets file to start from."""
    lines = [f"subsystem {document['name']} {document['version']}: {document.get('description', '')}".rstrip(": "),
             "design variables:"]
    for variable in document["design_variables"]:
        domain = (", ".join(map(str, variable["levels"])) if variable["kind"] == "categorical"
                  else f"{quantity(variable['name'], variable['lower'])} .. {quantity(variable['name'], variable['upper'])}")
        lines.append(f"  {variable['name']:26s} [{domain}] {_unit(variable)} {shorten(variable.get('description', ''), 60)}")
    lines.append("outputs:")
    lines += [f"  {item['name']:26s} {_unit(item)} {shorten(item.get('description', ''), 70)}" for item in document["outputs"]]
    lines.append("targets:")
    lines += [f"  {item['name']:26s} {_unit(item)} {shorten(item.get('description', ''), 70)}" for item in document["targets"]]
    lines.append(f"solvers: {', '.join(document['solvers'])}")
    lines.append("example TARGETS.yaml (evmdo subsystem NAME optimize TARGETS.yaml):")
    example = yaml.safe_dump(document["example_targets_file"], sort_keys=False, default_flow_style=False)
    return "\n".join(lines + ["  " + line for line in example.splitlines()])


def _unit(item: dict) -> str:
    return f"({item['unit']})" if item.get("unit", "1") != "1" else ""


def subsystem_spec(args: argparse.Namespace, manager: EvmdoPluginManager):
    return spec_document(manager.subsystem(args.name)), render_spec


def subsystem_evaluate(args: argparse.Namespace, manager: EvmdoPluginManager):
    return _evaluate(manager.subsystem(args.name), args.file, args.overrides), render_outputs


def subsystem_optimize(args: argparse.Namespace, manager: EvmdoPluginManager):
    return _optimize(manager.subsystem(args.name), args.file, args.overrides), render_outputs


def plugin_command(args: argparse.Namespace, manager: EvmdoPluginManager):
    """A plugin's command (``evmdo subsystem NAME COMMAND`` or ``evmdo GROUP COMMAND``)."""
    command = args._plugin_command
    result = plugin_call(f"command '{args._command}'", command.run, args)
    return result, command.render
