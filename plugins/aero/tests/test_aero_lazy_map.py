"""The lazy aero map (issue 13): its nodes are the full map's, bit for bit, and it materialises to the eager map."""

import platform

import numpy as np
import pytest

from evmdo.contracts.aero_map import GRIDS
from evmdo_aero import contraction
from evmdo_aero.aeromap import build_aero_map
from evmdo_aero.subsystem import AeroSubsystem
from evmdo_aero.surrogate import PACKAGED_JSON, AeroSurrogate

NAMES = ("alpha_f3_deg", "alpha_r2_deg", "alpha_r3_deg")


@pytest.fixture(scope="module")
def surrogate():
    return AeroSurrogate.load(PACKAGED_JSON)


def designs(count: int, seed: int = 13) -> list[dict[str, float]]:
    rng = np.random.default_rng(seed)
    return [{name: 0.0 for name in NAMES}] + [dict(zip(NAMES, rng.uniform(-4.0, 4.0, 3))) for _ in range(count)]


def test_this_machine_has_a_node_order():
    """Without one (no numba, or a BLAS whose product order is not a blocked FMA chain) lazy maps are right but not faster.

    A property of the machine, not of the code: it asserts on this project's reference platform
    (numpy's OpenBLAS wheels on x86-64 Linux) and skips, with the reason, elsewhere; the fallback's
    correctness is tested everywhere below.
    """
    if contraction.numba is None:
        pytest.skip("numba is not installed: lazy maps compute their grids in full")
    blas = str(np.show_config(mode="dicts").get("Build Dependencies", {}).get("blas", {}).get("name", ""))
    if "openblas" not in blas.lower() or platform.machine() not in ("x86_64", "AMD64"):
        pytest.skip(f"BLAS {blas or 'unknown'} on {platform.machine()}: its product order may not be a blocked FMA chain")
    rng = np.random.default_rng(0)
    partial, last = rng.normal(0.0, 1e6, (294, 600)), rng.uniform(0.0, 1.0, (21, 600))
    contraction._KNOWN.pop((294, 21, 600), None)  # found afresh on these values, every node checked
    blocks = contraction.dgemm_blocks(294, last, lambda: partial)
    assert blocks is not None and blocks[0] == 0 and blocks[-1] == 600


def test_nodes_are_the_full_grids_bit_for_bit(surrogate):
    rng = np.random.default_rng(5)
    for design in designs(12):
        eager, lazy = build_aero_map(surrogate, design), build_aero_map(surrogate, design, lazy=True)
        full = np.stack([getattr(eager, name).ravel() for name in GRIDS])
        for count in (1, 3, 17, 64):  # the compiled kernel takes nodes four at a time
            nodes = rng.choice(full.shape[1], count, replace=False)
            assert np.array_equal(lazy.nodes(nodes), full[:, nodes])
        assert lazy.is_lazy
        assert np.array_equal(lazy.nodes(np.arange(full.shape[1])), full)  # every node
        assert lazy == eager and not lazy.is_lazy  # materialised: the eager map's grids


def test_without_a_node_order_nodes_come_from_the_full_grid(surrogate, monkeypatch):
    """Another BLAS or no numba: no order repeats the product, and a lazy map reads its nodes off the full grids."""
    monkeypatch.setattr("evmdo_aero.kriging.dgemm_blocks", lambda *args: None)
    rng = np.random.default_rng(11)
    for design in designs(3, seed=17):
        eager, lazy = build_aero_map(surrogate, design), build_aero_map(surrogate, design, lazy=True)
        full = np.stack([getattr(eager, name).ravel() for name in GRIDS])
        nodes = rng.choice(full.shape[1], 40, replace=False)
        assert np.array_equal(lazy.nodes(nodes), full[:, nodes])
        assert lazy == eager


def test_a_lazy_map_materialises_to_the_eager_map(surrogate):
    for design in designs(3, seed=7):
        eager, lazy = build_aero_map(surrogate, design), build_aero_map(surrogate, design, lazy=True)
        assert lazy.source == eager.source and lazy.model_dump() == eager.model_dump()
        assert all(np.array_equal(a, b) for a, b in zip(lazy.arrays(), eager.arrays()))


def test_the_subsystem_contributes_a_lazy_map(surrogate):
    subsystem = AeroSubsystem(PACKAGED_JSON)
    design = {"alpha_f3_deg": 1.0, "alpha_r2_deg": -2.0, "alpha_r3_deg": 0.5}
    contribution = subsystem.vehicle_contribution(subsystem.evaluate(design), "aero")
    assert contribution is not None and contribution.aero_map is not None and contribution.aero_map.is_lazy
    assert contribution.aero_map == build_aero_map(surrogate, design)
