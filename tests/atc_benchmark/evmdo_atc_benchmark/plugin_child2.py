"""Entry point ``atc_gp_child2``: registers the benchmark's child2 element."""

from evmdo.hookspecs import hookimpl

EVMDO_API_VERSION = "2.0"  # the evmdo hook API this plugin is written for


@hookimpl
def evmdo_register_subsystems(register):
    from .elements import Child2Element  # on registration: discovery imports this module only

    register(Child2Element())
