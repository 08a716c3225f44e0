"""Collecting what plugins register, through pluggy, one plugin at a time, every registration checked.

Each plugin's hook implementation is called through its own pluggy subset caller, so a plugin
that raises cannot stop the others, and its half-done registration is dropped. Every object
registered is checked: its type, and a name no other registration has taken (the first one
keeps it). What fails is reported by plugin and reason; the rest keeps working.
"""

from __future__ import annotations

import importlib
from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import pluggy

from .commands import PluginCommand
from .hookspecs import API_VERSION

if TYPE_CHECKING:
    from .subsystem import LapSimulator, Subsystem

Report = Callable[[str, str], None]
"""(plugin name, reason) -> None: how a failed registration is reported."""


def _subsystem_name(subsystem: Subsystem) -> str:
    from .contracts import SubsystemSpec

    spec = subsystem.spec
    if not isinstance(spec, SubsystemSpec):
        raise TypeError(f"its spec is a {type(spec).__name__}, not a SubsystemSpec")
    return spec.name


def _simulator_name(simulator: LapSimulator) -> str:
    if not isinstance(simulator.name, str) or not simulator.name:
        raise TypeError(f"its name must be a non-empty string, got {simulator.name!r}")
    return simulator.name


@dataclass(frozen=True)
class Registration:
    """One ``evmdo_register_*`` hook: what it registers and the name each registration is known by.

    ``expected`` is the class a registration must be an instance of, or its ``"module:Class"`` name,
    imported when the hook is first collected (the subsystem classes import the contracts, which
    the command line's parser does not need).
    """

    hook: str
    kind: str
    expected: type | str
    name_of: Callable[[Any], str]

    def expected_type(self) -> type:
        if isinstance(self.expected, type):
            return self.expected
        module, _, name = self.expected.partition(":")
        return getattr(importlib.import_module(module), name)


SUBSYSTEMS = Registration("evmdo_register_subsystems", "subsystem", "evmdo.subsystem:Subsystem", _subsystem_name)
SIMULATORS = Registration("evmdo_register_simulators", "simulator", "evmdo.subsystem:LapSimulator", _simulator_name)
COMMANDS = Registration("evmdo_register_commands", "command", PluginCommand, lambda c: f"{c.group} {c.name}")
REGISTRATIONS = (SUBSYSTEMS, SIMULATORS, COMMANDS)


def collect(manager: pluggy.PluginManager, registration: Registration, report: Report) -> dict[str, Any]:
    """Everything the plugins register through ``registration.hook``, by name, in registration order."""
    owners: dict[str, str] = {}
    accepted: dict[str, Any] = {}
    expected = registration.expected_type()
    plugins = manager.get_plugins()
    for impl in getattr(manager.hook, registration.hook).get_hookimpls():
        plugin_name = impl.plugin_name
        staged: dict[str, Any] = {}
        problems: list[str] = []

        def register(item: Any, staged: dict[str, Any] = staged, problems: list[str] = problems,
                     plugin_name: str = plugin_name) -> None:
            if not isinstance(item, expected):
                problems.append(f"registered a {type(item).__name__}, not a {expected.__name__}")
                return
            try:
                name = registration.name_of(item)
            except Exception as error:
                problems.append(f"registered a {registration.kind} whose name cannot be read: "
                                f"{type(error).__name__}: {error}")
                return
            owner = owners.get(name, plugin_name if name in staged else None)
            if owner is not None:
                problems.append(f"registered a second {registration.kind} named '{name}' "
                                f"(plugin '{owner}' registered it first; the first is kept)")
                return
            staged[name] = item

        caller = manager.subset_hook_caller(registration.hook, remove_plugins=[p for p in plugins if p is not impl.plugin])
        try:
            caller(register=register)
        except Exception as error:  # a broken plugin must not take the others down; its half is dropped
            report(plugin_name, f"{registration.hook} raised {type(error).__name__}: {error}")
            continue
        for problem in problems:
            report(plugin_name, problem)
        owners.update(dict.fromkeys(staged, plugin_name))
        accepted.update(staged)
    return accepted


def api_incompatibility(module: object) -> str | None:
    """Why a plugin module's declared ``EVMDO_API_VERSION`` does not fit this evmdo (None when it fits).

    A plugin written against hook API ``major.minor`` loads when the majors agree and its minor
    is at most the core's; a plugin that declares nothing is assumed to fit.
    """
    declared = getattr(module, "EVMDO_API_VERSION", None)
    if declared is None:
        return None
    try:
        major, minor = (int(part) for part in str(declared).split("."))
    except ValueError:
        return f"declares EVMDO_API_VERSION {declared!r}; expected 'major.minor', e.g. '{API_VERSION}'"
    core_major, core_minor = (int(part) for part in API_VERSION.split("."))
    if major != core_major or minor > core_minor:
        return (f"written for evmdo hook API {declared}, but this evmdo provides API {API_VERSION}; "
                f"install a version of the plugin built for API {core_major}.x")
    return None
