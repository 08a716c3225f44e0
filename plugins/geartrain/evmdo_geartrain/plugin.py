"""evmdo entry point of the gear-train plugin: registers the subsystem and its commands.

The hooks import what they register: discovering the plugins (every ``evmdo`` command) imports
this module only, not the model (scipy.interpolate for the AGMA factors).
"""

from __future__ import annotations

from evmdo.hookspecs import hookimpl

EVMDO_API_VERSION = "2.0"  # the evmdo hook API this plugin is written for


@hookimpl
def evmdo_register_subsystems(register) -> None:
    """The 'geartrain' subsystem (used twice by the system, roles geartrain_front and geartrain_rear)."""
    from .subsystem import GeartrainSubsystem

    register(GeartrainSubsystem())


@hookimpl
def evmdo_register_commands(register) -> None:
    """``evmdo subsystem geartrain durability|thesis|standin-spectrum|tooth-sets``."""
    from .commands import geartrain_commands

    for command in geartrain_commands():
        register(command)
