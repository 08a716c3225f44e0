"""Issue 13: the lap simulation of the baseline and 20 random aero designs on lazy maps is the eager maps', bit for bit."""

import numpy as np
import pytest

from evmdo.contracts import VehicleContribution

pytest.importorskip("evmdo_aero")
pytest.importorskip("evmdo_lapsim")

from evmdo_aero.aeromap import build_aero_map  # noqa: E402
from evmdo_aero.surrogate import AeroSurrogate  # noqa: E402
from evmdo_lapsim.baseline import baseline_assembly  # noqa: E402
from evmdo_lapsim.simulator import LapSim  # noqa: E402

NAMES = ("alpha_f3_deg", "alpha_r2_deg", "alpha_r3_deg")


def with_aero(assembly, aero_map):
    components = {**assembly.components, "aero": VehicleContribution(role="aero", aero_map=aero_map)}
    return assembly.model_copy(update={"components": components})


def figures(result) -> dict[str, float]:
    out = {f"{event}.{key}": value for event, values in result.model_dump(exclude={"traces", "energy_per_lap_Wh"})["events"].items()
           for key, value in values.items()}
    out.update({f"loads.{event}.{key}": value for event, loads in result.loads.items() for key, value in loads.model_dump().items()})
    return out


def test_lazy_and_eager_maps_give_the_same_events():
    surrogate, simulator = AeroSurrogate.load(), LapSim()
    rng = np.random.default_rng(2026)
    designs = [dict.fromkeys(NAMES, 0.0)] + [dict(zip(NAMES, rng.uniform(-4.0, 4.0, 3))) for _ in range(20)]
    for index, design in enumerate(designs):
        assembly = baseline_assembly(motor_voltage_model="voltage_dependent") if index % 2 else baseline_assembly()
        lazy_map = build_aero_map(surrogate, design, lazy=True)
        lazy = figures(simulator.simulate(with_aero(assembly, lazy_map)))
        assert lazy_map.is_lazy  # the simulation read only nodes
        eager = figures(simulator.simulate(with_aero(assembly, build_aero_map(surrogate, design))))
        assert lazy == eager, {key: (lazy[key], eager[key]) for key in eager if lazy[key] != eager[key]}
