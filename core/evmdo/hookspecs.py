"""Hook specifications: what a plugin may provide.

Hooks receive a ``register`` callback, as in ``llm``: the host decides what registering
means. A plugin module implements any subset with ``@evmdo.hookimpl``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import pluggy

if TYPE_CHECKING:
    from .commands import PluginCommand
    from .subsystem import LapSimulator, Subsystem

hookspec = pluggy.HookspecMarker("evmdo")
hookimpl = pluggy.HookimplMarker("evmdo")


@hookspec
def evmdo_register_subsystems(register: "Callable[[Subsystem], None]") -> None:
    """Register subsystem instances (a department's model and local optimizer).

    :param register: call once per subsystem, e.g. ``register(AccumulatorSubsystem())``.
    """


@hookspec
def evmdo_register_simulators(register: "Callable[[LapSimulator], None]") -> None:
    """Register lap simulators that turn a :class:`VehicleAssembly` into points.

    :param register: call once per simulator.
    """


@hookspec
def evmdo_register_commands(register: "Callable[[PluginCommand], None]") -> None:
    """Register extra CLI commands, e.g. ``evmdo subsystem accumulator sweep``.

    :param register: call once per :class:`evmdo.commands.PluginCommand`.
    """
