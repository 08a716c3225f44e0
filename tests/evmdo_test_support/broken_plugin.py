"""A deliberately broken subsystem plugin: the contract kit must catch every flaw."""

from __future__ import annotations

from evmdo.contracts import Evaluation, OutputSpec, RealVariable, Response, SubsystemSpec, TargetSpec
from evmdo.hookspecs import hookimpl
from evmdo.subsystem import Subsystem


class Broken(Subsystem):
    @property
    def spec(self):
        return SubsystemSpec(name="broken", version="0", design_variables=[RealVariable(name="x", lower=0, upper=1)],
                             targets=[TargetSpec(name="t", lower=0, upper=1)], outputs=[OutputSpec(name="y")],
                             baseline_design={"x": 0.5}, example_targets={"t": 0.5}, impossible_targets={"t": 1.0})

    def evaluate(self, design, state=None):
        # flaws: no validation of the design, and an undeclared output name
        return Evaluation(design=dict(design), outputs={"wrong_name": float(design.get("x", 0.0))})

    def optimize(self, targets):
        if targets.values.get("t") == 1.0:
            raise RuntimeError("cannot meet t = 1")  # flaw: raises instead of feasible=False
        return Response(subsystem="broken", design={"x": 0.5}, outputs={"wrong_name": 0.5}, feasible=True,
                        violation=0.0, evaluations=1, wall_time_s=0.0)


@hookimpl
def evmdo_register_subsystems(register):
    register(Broken())
