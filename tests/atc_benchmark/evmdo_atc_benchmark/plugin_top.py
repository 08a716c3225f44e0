"""Entry point ``atc_gp_top``: registers the benchmark's top element."""

from evmdo.hookspecs import hookimpl

from .elements import TopElement


@hookimpl
def evmdo_register_subsystems(register):
    register(TopElement())
