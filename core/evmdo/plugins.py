"""The plugin manager: loads the ``evmdo`` entry points lazily and collects what they register."""

from __future__ import annotations

import os
import types
from dataclasses import dataclass, field
from importlib import metadata
from typing import TYPE_CHECKING

import pluggy

from . import hookspecs
from .commands import PluginCommand
from .errors import PluginError
from .registration import COMMANDS, SIMULATORS, SUBSYSTEMS, Registration, api_incompatibility, collect

if TYPE_CHECKING:  # the contracts load with the first subsystem or simulator, not with the manager
    from .subsystem import LapSimulator, Subsystem

ENTRY_POINT_GROUP = "evmdo"
SELECT_VARIABLE = "EVMDO_PLUGINS"


def distribution_version(distribution: str) -> str:
    """The installed version of ``distribution`` (a plugin's spec version); "0.0.0" for a source tree not installed."""
    try:
        return metadata.version(distribution)
    except metadata.PackageNotFoundError:
        return "0.0.0"


@dataclass
class PluginInfo:
    """One discovered plugin: entry point name, distribution, version and what it provides."""

    name: str
    distribution: str
    version: str
    kinds: list[str] = field(default_factory=list)
    error: str | None = None

    def as_dict(self) -> dict:
        return {"name": self.name, "distribution": self.distribution, "version": self.version,
                "kind": ",".join(self.kinds) or "none", "error": self.error}


class EvmdoPluginManager:
    """A typed wrapper around :class:`pluggy.PluginManager` with one method per hook.

    Entry points load on first use. ``EVMDO_PLUGINS`` (comma-separated entry-point names)
    selects which load; set but empty, none load. A plugin that fails to import, declares an
    incompatible hook API, raises while registering or registers something invalid (wrong
    type, a name already taken) is reported in :attr:`infos` with its reason while the others
    keep working (see :mod:`evmdo.registration`).
    """

    def __init__(self, *, discover: bool = True, selected: list[str] | None = None):
        self._pm = pluggy.PluginManager("evmdo")
        self._pm.add_hookspecs(hookspecs)
        self._discover = discover
        self._selected = selected
        self._loaded = False
        self.infos: list[PluginInfo] = []
        self._subsystems: dict[str, Subsystem] | None = None
        self._simulators: dict[str, LapSimulator] | None = None
        self._commands: list[PluginCommand] | None = None

    def register(self, module: object, name: str | None = None) -> None:
        """Register a plugin module or object directly (tests, built-ins); an incompatible API is a PluginError."""
        incompatible = api_incompatibility(module)
        if incompatible:
            raise PluginError(f"plugin '{name or module}' {incompatible}")
        try:
            hash(module)
        except TypeError:  # pluggy keeps plugins in sets: an unhashable namespace gets a module of its hooks
            module = _as_module(module, name)
        self._pm.register(module, name=name)
        self._pm.check_pending()
        self._reset_caches()
        if name and not any(info.name == name for info in self.infos):
            self.infos.append(PluginInfo(name=name, distribution="(registered)", version="", kinds=self._kinds(module)))

    def _reset_caches(self) -> None:
        self._subsystems = self._simulators = self._commands = None

    def _selection(self) -> set[str] | None:
        if self._selected is not None:
            return set(self._selected)
        raw = os.environ.get(SELECT_VARIABLE)
        if raw is None:
            return None
        return {part.strip() for part in raw.split(",") if part.strip()}

    def load(self) -> None:
        if self._loaded:
            return
        self._loaded = True
        if not self._discover:
            return
        selection = self._selection()
        # by name: the load order, and so which of two same-named registrations is kept, is reproducible
        for entry_point in sorted(metadata.entry_points(group=ENTRY_POINT_GROUP), key=lambda e: e.name):
            if selection is not None and entry_point.name not in selection:
                continue
            distribution = entry_point.dist.name if entry_point.dist else "?"
            version = entry_point.dist.version if entry_point.dist else "?"
            info = PluginInfo(name=entry_point.name, distribution=distribution, version=version)
            self.infos.append(info)
            module = None
            try:
                module = entry_point.load()
                incompatible = api_incompatibility(module)
                if incompatible:
                    info.error, module = incompatible, None
                    continue
                self._pm.register(module, name=entry_point.name)
                self._pm.check_pending()
                info.kinds = self._kinds(module)
            except Exception as error:  # a broken plugin must not take the others down
                info.error = f"{type(error).__name__}: {error}"
                if module is not None and self._pm.is_registered(module):
                    self._pm.unregister(module)
        self._reset_caches()

    @staticmethod
    def _kinds(module: object) -> list[str]:
        kinds = []
        for hook, kind in (("evmdo_register_subsystems", "subsystem"), ("evmdo_register_simulators", "simulator"),
                           ("evmdo_register_commands", "commands")):
            if hasattr(module, hook):
                kinds.append(kind)
        return kinds

    def _collect(self, registration: Registration) -> dict:
        self.load()
        return collect(self._pm, registration, self._mark_error)

    def _mark_error(self, plugin_name: str, message: str) -> None:
        for info in self.infos:
            if info.name == plugin_name:
                info.error = message if info.error is None else f"{info.error}; {message}"
                return
        self.infos.append(PluginInfo(name=plugin_name, distribution="?", version="?", error=message))

    def subsystems(self) -> dict[str, Subsystem]:
        """The registered subsystems by spec name (each name once: the first registration keeps it)."""
        if self._subsystems is None:
            self._subsystems = self._collect(SUBSYSTEMS)
        return self._subsystems

    def simulators(self) -> dict[str, LapSimulator]:
        """The registered lap simulators by name."""
        if self._simulators is None:
            self._simulators = self._collect(SIMULATORS)
        return self._simulators

    def commands(self) -> list[PluginCommand]:
        """The registered plugin commands."""
        if self._commands is None:
            self._commands = list(self._collect(COMMANDS).values())
        return self._commands

    def subsystem(self, name: str) -> Subsystem:
        subsystems = self.subsystems()
        if name not in subsystems:
            raise PluginError(self.missing_message("subsystem", name, sorted(subsystems)))
        return subsystems[name]

    def simulator(self, name: str | None = None) -> LapSimulator:
        simulators = self.simulators()
        if name is None and simulators:
            return next(iter(simulators.values()))
        if name not in simulators:
            raise PluginError(self.missing_message("lap simulator", name or "(any)", sorted(simulators)))
        return simulators[name]

    def missing_message(self, kind: str, name: str, available: list[str]) -> str:
        broken = [f"{i.name} ({i.error})" for i in self.infos if i.error]
        message = f"no {kind} '{name}' is installed (available: {', '.join(available) or 'none'})"
        if broken:
            message += f"; plugins that failed to load: {'; '.join(broken)}"
        return message


def _as_module(namespace: object, name: str | None) -> types.ModuleType:
    module = types.ModuleType(name or "evmdo_registered_plugin")
    module.__dict__.update({key: getattr(namespace, key) for key in dir(namespace) if not key.startswith("__")})
    return module


_default: EvmdoPluginManager | None = None


def get_plugin_manager() -> EvmdoPluginManager:
    """The process-wide plugin manager, created on first use."""
    global _default
    if _default is None:
        _default = EvmdoPluginManager()
    return _default
