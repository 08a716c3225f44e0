"""Entry point ``atc_gp_top``: registers the benchmark's top element."""

from evmdo.hookspecs import hookimpl

EVMDO_API_VERSION = "2.0"  # the evmdo hook API this plugin is written for


@hookimpl
def evmdo_register_subsystems(register):
    from .elements import TopElement  # on registration: discovery imports this module only

    register(TopElement())
