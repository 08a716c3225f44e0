"""Entry point of the evmdo-accumulator plugin: the subsystem and its sweep command.

The hooks import what they register: discovering the plugins (every ``evmdo`` command) imports
this module only, and a command that needs no subsystem never imports the model.
"""

from evmdo.hookspecs import hookimpl

EVMDO_API_VERSION = "2.0"  # the evmdo hook API this plugin is written for


@hookimpl
def evmdo_register_subsystems(register):
    from .subsystem import AccumulatorSubsystem

    register(AccumulatorSubsystem())


@hookimpl
def evmdo_register_commands(register):
    from .commands import SWEEP_COMMAND

    register(SWEEP_COMMAND)
