"""Entry point ``atc_gp_child2``: registers the benchmark's child2 element."""

from evmdo.hookspecs import hookimpl

from .elements import Child2Element


@hookimpl
def evmdo_register_subsystems(register):
    register(Child2Element())
