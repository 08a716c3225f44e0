"""AGMA factors: tabulated values, closed forms checked by hand, and monotonicity."""

import numpy as np
import pytest

from evmdo_geartrain import agma
from evmdo_geartrain.data import packaged_csv


def test_j_reproduces_every_tabulated_value():
    table = packaged_csv(agma.J_TABLE)
    for p, g, jp, jg in zip(*(table[c] for c in ("pinion_teeth", "gear_teeth", "J_pinion", "J_gear"))):
        assert agma.bending_geometry_factor(int(p), int(g)) == pytest.approx(jp)
        assert agma.bending_geometry_factor(int(g), int(p)) == pytest.approx(jg)


def test_j_grows_with_own_and_mating_teeth():
    assert agma.bending_geometry_factor(18, 53) < agma.bending_geometry_factor(21, 53) < agma.bending_geometry_factor(30, 53)
    assert agma.bending_geometry_factor(18, 30) < agma.bending_geometry_factor(18, 90)


def test_pitting_factor_by_hand():
    # 18/53 at 18 DP: r_p = 0.5, rho_p = sqrt(0.5556^2 - (0.5 cos20)^2) - pi/18 cos20, rho_g = C sin20 - rho_p
    phi = np.radians(20)
    rho_p = np.sqrt((0.5 + 1 / 18) ** 2 - (0.5 * np.cos(phi)) ** 2) - np.pi / 18 * np.cos(phi)
    rho_g = 71 / 36 * np.sin(phi) - rho_p
    assert agma.pitting_geometry_factor(18, 53, 18, internal=False) == pytest.approx(np.cos(phi) / ((1 / rho_p + 1 / rho_g) * 1.0))
    # an internal mesh conforms better: a larger I than the same pinion on an external gear
    assert agma.pitting_geometry_factor(19, 90, 18, internal=True) > agma.pitting_geometry_factor(19, 90, 18, internal=False)


def test_dynamic_factor_closed_form():
    # Q_v = 11: B = 0.25, A = 92
    assert agma.dynamic_factor(1000.0, 11) == pytest.approx((92 / (92 + np.sqrt(1000))) ** 0.25)
    assert agma.dynamic_factor(0.0, 11) == pytest.approx(1.0)
    assert agma.dynamic_factor(5000.0, 11) < agma.dynamic_factor(1000.0, 11)


def test_load_distribution_over_face_width_falls():
    faces = np.linspace(0.2, 1.5, 30)
    km = agma.load_distribution_factor(faces, 1.0)
    assert np.all(np.diff(km) > 0)
    assert np.all(np.diff(km / faces) < 0)  # so damage falls as the face widens


def test_rim_factor_and_stress_scaling():
    assert agma.rim_thickness_factor(1.2) == 1.0
    assert agma.rim_thickness_factor(0.5) == pytest.approx(1.6 * np.log(2.242 / 0.5))
    args = dict(application=1, load_distribution=1, dynamic=1, size=1, rim=1, idler=1)
    single = agma.bending_stress_psi(100.0, 18, 0.5, 0.33, **args)
    assert single == pytest.approx(100 * 18 / (0.5 * 0.33))
    assert agma.bending_stress_psi(200.0, 18, 1.0, 0.33, **args) == pytest.approx(single)
    contact = dict(application=1, load_distribution=1, dynamic=1, size=1, finish=1)
    assert agma.surface_stress_psi(400.0, 0.5, 0.1, 1.0, **contact) == pytest.approx(
        2 * agma.surface_stress_psi(100.0, 0.5, 0.1, 1.0, **contact))
