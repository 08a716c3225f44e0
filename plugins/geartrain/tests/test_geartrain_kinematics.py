"""Kinematics of the stepped planetary: analytic cases and invariants."""

import numpy as np
import pytest

from evmdo_geartrain import kinematics as k


def test_carrier_output_adds_one_to_the_held_carrier_ratio():
    ring = k.gear_ratio(18, 53, 19, 90, True)
    carrier = k.gear_ratio(18, 53, 19, 90, False)
    assert carrier - ring == pytest.approx(1.0)
    assert ring == pytest.approx(53 * 90 / (18 * 19))


def test_willis_equation_holds_for_both_configurations():
    # (w_sun - w_carrier) / (w_ring - w_carrier) = -n2 n4 / (n1 n3) for the held-carrier ratio
    n1, n2, n3, n4 = 21, 51, 18, 90
    base = n2 * n4 / (n1 * n3)
    gr = float(k.gear_ratio(n1, n2, n3, n4, False))  # ring held: w_ring = 0, output carrier = 1/GR
    assert (1.0 - 1.0 / gr) / (0.0 - 1.0 / gr) == pytest.approx(-base)


def test_concentricity_of_printed_designs():
    assert k.concentricity_error_teeth(18, 53, 19, 90, 18, 18) == 0
    assert k.concentric_ring_teeth(21, 30, 18, 32, 32) == 69
    assert k.concentric_ring_teeth(18, 18, 18, 18, 24) == pytest.approx(18 + 36 * 24 / 18)


def test_assembly_reduces_to_the_simple_planetary_rule():
    # identical planet steps (n2 = n3, one pitch): condition is (n_sun + n_ring) / N integer
    for sun, planet in [(18, 30), (20, 31), (24, 36), (19, 40)]:
        ring = sun + 2 * planet
        expected = (sun + ring) % 3 == 0
        assert (k.assembly_remainder(sun, planet, planet, ring, 3) == 0) == expected


def test_cycles_are_consistent_with_the_meshes():
    n1, n2, n3, n4 = 18, 53, 19, 90
    for ring_output in (True, False):
        sun, planet2, planet3, ring = k.cycles_per_motor_rev(n1, n2, n3, n4, ring_output, 3)
        # tooth passings at each mesh: sun teeth x sun cycles = planet teeth x planet cycles x N
        assert sun * n1 == pytest.approx(3 * planet2 * n2)
        assert planet3 * n3 * 3 == pytest.approx(ring * n4)
        assert planet2 == planet3
    assert k.cycles_per_motor_rev(n1, n2, n3, n4, True, 3)[0] == 3.0


def test_clearance_sign():
    assert k.planet_clearance_in(18, 53, 19, 18, 18, 3) > 0
    assert k.planet_clearance_in(18, 110, 19, 18, 18, 3) < 0  # a huge planet hits its neighbours
    gap = k.planet_clearance_in(18, 53, 19, 18, 18, 3)
    assert gap == pytest.approx(2 * 71 / 36 * np.sin(np.pi / 3) - 55 / 18)
