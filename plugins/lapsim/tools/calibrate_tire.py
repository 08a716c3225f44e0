"""Calibrate the stand-in tire's peak friction to the thesis baseline (FACTS.md).

mu_y_reference is solved so that the baseline's skid-pad speed is 41.80 km/h and mu_x_reference
so that its acceleration time is 3.574 s (both track-independent); the load sensitivities stay
as given in data/tire.yaml. Prints the values to put into data/tire.yaml.
Run ``python tools/calibrate_tire.py`` from the plugin directory.
"""

from __future__ import annotations

from scipy.optimize import brentq

from evmdo_lapsim.baseline import baseline_assembly
from evmdo_lapsim.simulator import LapSim

SKIDPAD_KMH = 41.80
ACCELERATION_S = 3.574


def main() -> None:
    simulator = LapSim()
    base = baseline_assembly()
    tire = {}

    def run(event: str, **overrides: float):
        assembly = base.model_copy(update={"chassis": {"tire": {**tire, **overrides}}})
        return getattr(simulator.simulate(assembly, [event]).events, event)

    from evmdo_lapsim.parameters import chassis_parameters
    tire.update(mu_x_reference=chassis_parameters().tire.mu_x_reference)
    for _ in range(3):
        tire["mu_y_reference"] = brentq(lambda mu: run("skidpad", mu_y_reference=mu).speed_kmh - SKIDPAD_KMH, 0.8, 2.5, xtol=1e-6)
        tire["mu_x_reference"] = brentq(lambda mu: run("acceleration", mu_x_reference=mu).time_s - ACCELERATION_S, 0.8, 2.5, xtol=1e-6)
    print({key: round(value, 4) for key, value in tire.items()})
    print("skidpad", run("skidpad").speed_kmh, "km/h; acceleration", run("acceleration").time_s, "s")


if __name__ == "__main__":
    main()
