"""Wiring the installed elements into the core's augmented-Lagrangian coordinator."""

from __future__ import annotations

from evmdo.atc.al_contracts import ALSettings, ATCLink
from evmdo.atc.augmented_lagrangian import AugmentedLagrangianATC
from evmdo.plugins import EvmdoPluginManager

from .geometric_program import problem_data

TOP = "atc_gp_top"
CHILDREN = ("atc_gp_child1", "atc_gp_child2")


def benchmark_links() -> list[ATCLink]:
    """The link map top target <-> child target, from the data file."""
    return [ATCLink.model_validate(link) for link in problem_data()["links"]]


def benchmark_coordinator(settings: ALSettings | None = None,
                          manager: EvmdoPluginManager | None = None) -> AugmentedLagrangianATC:
    """The coordinator over the three elements, discovered through their entry points."""
    manager = manager or EvmdoPluginManager(selected=[TOP, *CHILDREN])
    children = [manager.subsystem(name) for name in CHILDREN]
    return AugmentedLagrangianATC(manager.subsystem(TOP), children, benchmark_links(), settings)
