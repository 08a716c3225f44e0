"""Entry point of evmdo-lapsim: registers the ``lapsim`` simulator."""

from __future__ import annotations

from evmdo.hookspecs import hookimpl


@hookimpl
def evmdo_register_simulators(register) -> None:
    from .simulator import LapSim

    register(LapSim())
