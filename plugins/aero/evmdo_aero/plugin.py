"""evmdo entry point of the aero plugin: the subsystem and its ``train`` and ``plot`` commands.

The hooks import what they register: discovering the plugins (every ``evmdo`` command) imports
this module only.
"""

from __future__ import annotations

from evmdo.hookspecs import hookimpl

EVMDO_API_VERSION = "2.0"  # the evmdo hook API this plugin is written for


@hookimpl
def evmdo_register_subsystems(register) -> None:
    from .subsystem import AeroSubsystem

    register(AeroSubsystem())


@hookimpl
def evmdo_register_commands(register) -> None:
    from .commands import plot_command, train_command

    register(train_command())
    register(plot_command())
