"""The ``evmdo`` argument parser: one argparse sub-parser per command, at every level.

Every leaf parser sets three defaults the dispatcher reads: ``_handler`` (``(args, manager) ->
(result, render)``), ``_reads_yaml`` (whether ``--set`` means something there) and ``_command``
(its words, for messages). A new core command is one ``_add_*`` function called from
:func:`build_parser`; plugins' commands are added from the plugin manager.
"""

from __future__ import annotations

import argparse
import re
import textwrap
from collections.abc import Callable
from pathlib import Path

from ..commands import PluginCommand
from ..errors import InputError, PluginError, shown
from ..plugins import EvmdoPluginManager
from . import commands_core, commands_lapsim, commands_runs, commands_study
from .versions import VersionAction

CORE_COMMANDS = ("plugins", "schema", "subsystem", "lapsim", "study", "report", "runs", "init", "sensitivity")
TOP_LEVEL_FLAGS = ("--debug", "--json")  # the top-level options that take no value and print nothing
COMMON_USAGE = (" [-h]", " [--debug]", " [--json]", " [--set KEY=VALUE]")


class Parser(argparse.ArgumentParser):
    """A parser whose usage errors are the CLI's one line with exit code 2 (not usage + exit)."""

    invalid_choice: Callable[[str], str] | None = None  # message for an unknown sub-command word

    def __init__(self, *args, **kwargs):
        kwargs.setdefault("formatter_class", argparse.RawDescriptionHelpFormatter)
        super().__init__(*args, **kwargs)

    def error(self, message: str):
        unknown = re.search(r"invalid choice: '([^']*)'", message)
        if unknown and self.invalid_choice is not None:
            raise PluginError(self.invalid_choice(unknown.group(1)))
        message = message.replace(f"'{commands_lapsim.LOAD_SPECTRUM}', ", "")  # a routing name, not a word to type
        where = "" if self.prog == "evmdo" else f"{self.prog}: "
        raise InputError(f"{where}{message} (see `{self.prog} --help`)")


def common_options(top: bool) -> argparse.ArgumentParser:
    """--debug, --json and --set: on the top level and again on every sub-command.

    Sub-commands suppress their defaults so that ``evmdo --json plugins`` keeps the top-level flag.
    """
    common = argparse.ArgumentParser(add_help=False)
    common.add_argument("--debug", action="store_true", default=False if top else argparse.SUPPRESS,
                        help="show the traceback of an internal error")
    common.add_argument("--json", action="store_true", default=False if top else argparse.SUPPRESS,
                        help="print machine-readable JSON only")
    common.add_argument("--set", dest="overrides", action="append", default=[] if top else argparse.SUPPRESS,
                        metavar="KEY=VALUE",
                        help="override a value of the YAML file the command reads, e.g. --set aero.alpha_f3_deg=4 "
                             "(repeatable; an error where the command reads no YAML)")
    return common


def leaf(parser: argparse.ArgumentParser, handler, words: str, reads_yaml: bool) -> argparse.ArgumentParser:
    parser.set_defaults(_handler=handler, _reads_yaml=reads_yaml, _command=words)
    return parser


def synopsis(parser: argparse.ArgumentParser) -> str:
    """A parser's usage without the program name and the common options (for a parent's help)."""
    usage = " ".join(parser.format_usage().split())
    usage = usage.removeprefix("usage: ").removeprefix(parser.prog).strip()
    for common in COMMON_USAGE:
        usage = usage.replace(common.strip(), "").replace("  ", " ")
    return usage.strip()


def listing(title: str, entries: list[tuple[str, str, argparse.ArgumentParser]]) -> str:
    """An epilog naming each sub-command, what it does and its options."""
    lines = [f"{title}:"]
    for name, help_text, parser in entries:
        lines.append(f"  {name:16s} {help_text}")
        lines += textwrap.wrap(synopsis(parser), 96, initial_indent=" " * 19, subsequent_indent=" " * 21)
    return "\n".join(lines)


def build_parser(manager: EvmdoPluginManager | None = None, only: str | None = None) -> argparse.ArgumentParser:
    """The command-line parser; with ``manager``, the subsystems and the plugins' commands too.

    ``only`` (a core command other than ``subsystem``, see :func:`core_command`) builds that
    command's sub-parser alone: it parses that command's words as the whole parser does.
    """
    common = common_options(top=False)
    parser = Parser(prog="evmdo", description="MDO of electric race cars by ATC.", parents=[common_options(top=True)])
    parser.add_argument("--version", action=VersionAction, manager=manager,
                        help="print the versions of the core and of every plugin, and exit")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    if only is not None:
        SINGLE_COMMAND_PARSERS[only](sub, common)
        return parser
    commands = manager.commands() if manager is not None else []
    _add_plugins_and_schema(sub, common)
    _add_subsystem(sub, common, manager, commands)
    _add_lapsim(sub, common)
    _add_study_and_report(sub, common)
    _add_runs(sub, common)
    _add_init(sub, common)
    _add_sensitivity(sub, common)
    for group, group_commands in plugin_groups(commands).items():
        _add_plugin_group(sub, common, group, group_commands)
    return parser


def _add_plugins_and_schema(sub, common) -> None:
    leaf(sub.add_parser("plugins", parents=[common], help="list discovered plugins"),
         commands_core.plugins, "plugins", reads_yaml=False)
    schema = sub.add_parser("schema", parents=[common], help="the contracts' JSON schemas")
    schema.add_argument("names", nargs="*", help="contract names (all when omitted)")
    schema.add_argument("--output", type=Path, metavar="DIR", help="write one <Name>.schema.json per contract into DIR")
    leaf(schema, commands_core.schema, "schema", reads_yaml=False)


def _add_subsystem(sub, common, manager: EvmdoPluginManager | None, commands: list[PluginCommand]) -> None:
    subsystems = sorted(manager.subsystems()) if manager is not None else []
    parser = sub.add_parser("subsystem", parents=[common], help="run one subsystem alone",
                            description="Run one department's model or local optimizer on its own.",
                            epilog="subsystems: " + (", ".join(subsystems) or "none installed")
                            + "\n(evmdo subsystem NAME --help lists its commands and their options)")
    names = parser.add_subparsers(dest="name", required=True, metavar="NAME")
    if manager is not None:
        parser.invalid_choice = lambda name: manager.missing_message("subsystem", name, subsystems)
    for name in subsystems:
        _add_one_subsystem(names, common, name, [c for c in commands if c.group == name and not c.top_level])


def _add_one_subsystem(names, common, name: str, extra: list[PluginCommand]) -> None:
    parser = names.add_parser(name, parents=[common], help=f"the {name} subsystem")
    actions = parser.add_subparsers(dest="action", required=True, metavar="COMMAND")
    entries = []
    spec = leaf(actions.add_parser("spec", parents=[common], help="variables, outputs, targets and options"),
                commands_core.subsystem_spec, f"subsystem {name} spec", reads_yaml=False)
    entries.append(("spec", "variables, outputs, targets and options", spec))
    for action, what, handler in (("evaluate", "analyse one design: DESIGN.yaml (variables, optional state:, options:)",
                                   commands_core.subsystem_evaluate),
                                  ("optimize", "the local optimum for TARGETS.yaml (values:, options:, fixed_design:)",
                                   commands_core.subsystem_optimize)):
        action_parser = actions.add_parser(action, parents=[common], help=what, description=what)
        action_parser.add_argument("file", type=Path, metavar="FILE.yaml")
        entries.append((action, what, leaf(action_parser, handler, f"subsystem {name} {action}", reads_yaml=True)))
    for command in extra:
        entries.append((command.name, command.help,
                        _add_plugin_command(actions, common, command, f"subsystem {name} {command.name}")))
    parser.epilog = listing("commands", entries)


def _add_plugin_command(actions, common, command: PluginCommand, words: str) -> argparse.ArgumentParser:
    parser = actions.add_parser(command.name, parents=[common], help=command.help, description=command.help)
    command.add_arguments(parser)
    parser.set_defaults(_plugin_command=command)
    return leaf(parser, commands_core.plugin_command, words, reads_yaml=command.reads_yaml)


def _add_plugin_group(sub, common, group: str, commands: list[PluginCommand]) -> None:
    parser = sub.add_parser(group, parents=[common], help=f"{', '.join(c.name for c in commands)} (plugin commands)")
    actions = parser.add_subparsers(dest="action", required=True, metavar="COMMAND")
    entries = [(c.name, c.help, _add_plugin_command(actions, common, c, f"{group} {c.name}")) for c in commands]
    parser.epilog = listing("commands", entries)


def _add_lapsim(sub, common) -> None:
    spectrum = sub.add_parser(commands_lapsim.LOAD_SPECTRUM, parents=[common],
                              prog="evmdo lapsim load-spectrum", description=commands_lapsim.LOAD_SPECTRUM_HELP)
    commands_lapsim.add_load_spectrum_arguments(spectrum)
    leaf(spectrum, commands_lapsim.load_spectrum, "lapsim load-spectrum", reads_yaml=True)
    lapsim = sub.add_parser("lapsim", parents=[common], help="simulate and score a vehicle",
                            description="Simulate a vehicle in the five FSAE events and score it.",
                            epilog=listing("sub-commands", [("load-spectrum", commands_lapsim.LOAD_SPECTRUM_HELP,
                                                             spectrum)]))
    commands_lapsim.add_lapsim_arguments(lapsim)
    leaf(lapsim, commands_lapsim.lapsim, "lapsim", reads_yaml=True)


def _add_study_and_report(sub, common) -> None:
    study = sub.add_parser("study", parents=[common], help="run a vehicle-level study")
    commands_study.add_study_arguments(study)
    leaf(study, commands_study.study, "study", reads_yaml=True)
    report = sub.add_parser("report", parents=[common], help="write the Markdown, HTML and figure report of a run")
    report.add_argument("run_dir", type=Path, help="the run directory of a study (only read)")
    report.add_argument("--output", type=Path, default=None, metavar="DIR",
                        help="where to write report.md, report.html and the figures (default: the run directory)")
    commands_study.add_format_argument(report)
    leaf(report, commands_study.report, "report", reads_yaml=False)


def _add_runs(sub, common) -> None:
    commands_runs.add_runs_arguments(sub.add_parser("runs", parents=[common], help="list, show and export recorded runs"), common)


def _add_init(sub, common) -> None:
    from . import commands_init

    init = sub.add_parser("init", parents=[common], help="start a project folder: a vehicle and a study to edit",
                          description=commands_init.DESCRIPTION)
    commands_init.add_arguments(init)
    leaf(init, commands_init.init, "init", reads_yaml=False)


def _add_sensitivity(sub, common) -> None:
    from . import commands_sensitivity

    leaf(commands_sensitivity.add_parser(sub, common), commands_sensitivity.sensitivity, "sensitivity", reads_yaml=True)


SINGLE_COMMAND_PARSERS = {"plugins": _add_plugins_and_schema, "schema": _add_plugins_and_schema, "lapsim": _add_lapsim,
                          "study": _add_study_and_report, "report": _add_study_and_report, "runs": _add_runs,
                          "init": _add_init, "sensitivity": _add_sensitivity}


def core_command(argv: list[str]) -> str | None:
    """The core command ``argv`` runs when its parser needs no plugin (None: build the whole parser).

    The whole parser needs the plugins: the subsystems' names, the plugins' commands, ``--version``
    and the top-level help. A core command other than ``subsystem`` parses the same without them
    (a plugin group may not shadow a core command), and without the other commands' parsers:
    ``evmdo study --help`` imports no plugin and no contract; the command's handler loads what it
    uses when it uses it.
    """
    try:
        words, _ = extract_overrides(argv)
    except InputError:
        return None  # parse() reports it, after the plugins loaded as always
    command = next((word for word in words if word not in TOP_LEVEL_FLAGS), None)
    return command if command in SINGLE_COMMAND_PARSERS else None


def plugins_needed(argv: list[str]) -> bool:
    """Whether parsing ``argv`` needs the plugins (see :func:`core_command`)."""
    return core_command(argv) is None


def plugin_groups(commands: list[PluginCommand]) -> dict[str, list[PluginCommand]]:
    """Plugins' top-level commands by group (a group may not shadow a core command)."""
    groups: dict[str, list[PluginCommand]] = {}
    for command in commands:
        if command.top_level and command.group not in CORE_COMMANDS:
            groups.setdefault(command.group, []).append(command)
    return groups


def parse(parser: argparse.ArgumentParser, argv: list[str]) -> argparse.Namespace:
    """Parse ``argv``: ``--set`` in any place and at any level, ``lapsim load-spectrum`` routed to its parser.

    argparse gives each sub-parser a namespace of its own, so ``--set`` given at two levels would keep
    only the last level's values: they are collected here, in order, before parsing.
    """
    words, overrides = extract_overrides(argv)
    args = parser.parse_args(route(words))
    args.overrides = overrides
    if overrides and not getattr(args, "_reads_yaml", True):
        raise InputError(f"`evmdo {args._command}` reads no YAML file: --set has no meaning there "
                         f"(given {shown(overrides[0])})", key="--set", value=overrides[0])
    return args


def extract_overrides(argv: list[str]) -> tuple[list[str], list[str]]:
    """(the words without ``--set KEY=VALUE``, the KEY=VALUE strings in order); words after ``--`` stay."""
    words: list[str] = []
    overrides: list[str] = []
    position = 0
    while position < len(argv):
        word = argv[position]
        if word == "--":
            words += argv[position:]
            break
        if word == "--set":
            if position + 1 >= len(argv):
                raise InputError("expected KEY=VALUE after it", key="--set")
            overrides.append(argv[position + 1])
            position += 2
            continue
        if word.startswith("--set="):
            overrides.append(word[len("--set="):])
        else:
            words.append(word)
        position += 1
    return words, overrides


def route(argv: list[str]) -> list[str]:
    """``lapsim load-spectrum`` is its own parser: the lapsim command takes a vehicle file as its word."""
    index = next((i for i, word in enumerate(argv) if not word.startswith("-")), None)
    if index is not None and argv[index] == "lapsim" and commands_lapsim.LOAD_SPECTRUM_WORD in argv[index + 1:]:
        rest = list(argv[index + 1:])
        rest.remove(commands_lapsim.LOAD_SPECTRUM_WORD)
        return [*argv[:index], commands_lapsim.LOAD_SPECTRUM, *rest]
    return argv
