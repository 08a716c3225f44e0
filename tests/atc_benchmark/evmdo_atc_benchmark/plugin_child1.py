"""Entry point ``atc_gp_child1``: registers the benchmark's child1 element."""

from evmdo.hookspecs import hookimpl

from .elements import Child1Element


@hookimpl
def evmdo_register_subsystems(register):
    register(Child1Element())
