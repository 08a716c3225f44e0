"""The extensible vehicle contribution: typed additive quantities, SI units, ignored quantities reported."""

from __future__ import annotations

import warnings

import pytest
from pydantic import ValidationError

from evmdo.contracts import (
    AeroIncrement,
    AuxiliaryLoad,
    CompetitionResult,
    EventResults,
    MassItem,
    Quantity,
    VehicleAssembly,
    VehicleContribution,
    check_si_unit,
)
from evmdo.subsystem import ANY_ROLE, IgnoredQuantityWarning, LapSimulator


def test_si_units_are_checked():
    for unit in ("W", "J/K", "kg m^2", "m/s^2", "1", "N*m", "W/m^2/K"):
        assert check_si_unit(unit) == unit
    for unit in ("degC", "lbf", "kW", "", "m^x"):
        with pytest.raises(ValueError):
            check_si_unit(unit)
    with pytest.raises(ValidationError, match="degC"):
        Quantity(value=20.0, unit="degC")


def test_quantities_are_finite_and_physical():
    with pytest.raises(ValidationError):
        AuxiliaryLoad(name="fan", power_W=-1.0)
    with pytest.raises(ValidationError):
        AuxiliaryLoad(name="fan", power_W=float("inf"))
    with pytest.raises(ValidationError):
        AeroIncrement(name="duct", drag_area_m2=float("nan"))
    with pytest.raises(ValidationError):
        AeroIncrement(name="duct", downforce_area_m2=0.1, front_downforce_share=1.5)
    with pytest.raises(ValidationError):
        VehicleContribution(role="x", extra={"Bad Name": Quantity(value=1.0, unit="1")})
    with pytest.raises(ValidationError):
        VehicleContribution(role="x", unknown_slot=1.0)


def test_contribution_names_what_it_sets_and_the_assembly_sums():
    radiator = VehicleContribution(
        role="cooling", masses=[MassItem(name="core", mass_kg=2.0, cog_m=(1.0, 0.2, 0.3))],
        aero_increments=[AeroIncrement(name="radiator", drag_area_m2=0.04)],
        auxiliary_loads=[AuxiliaryLoad(name="fans", power_W=150.0), AuxiliaryLoad(name="pump", power_W=40.0)],
        extra={"cooling.coolant_volume_m3": Quantity(value=0.002, unit="m^3")})
    assert radiator.quantities() == ["masses", "aero_increments", "auxiliary_loads", "extra.cooling.coolant_volume_m3"]
    brakes = VehicleContribution(role="brakes", aero_increments=[AeroIncrement(name="ducts", drag_area_m2=0.01)])
    assembly = VehicleAssembly(components={"cooling": radiator, "brakes": brakes})
    assert assembly.auxiliary_power_W() == 190.0
    assert [i.name for i in assembly.aero_increments()] == ["radiator", "ducts"]
    assert VehicleContribution.model_validate_json(radiator.model_dump_json()) == radiator


class MassOnly(LapSimulator):
    name = "mass_only_test_simulator"

    def simulate(self, assembly, events=None, *, traces=False):
        self.warn_ignored(assembly)
        return CompetitionResult(events=EventResults(), total_score=0.0)


class AnyRoleDrag(MassOnly):
    name = "drag_test_simulator"
    consumes = {ANY_ROLE: frozenset({"masses", "aero_increments"}), "accumulator": frozenset({"battery"})}


def test_a_simulator_reports_each_ignored_quantity_once():
    assembly = VehicleAssembly(components={"cooling": VehicleContribution(
        role="cooling", contributor="cooling", aero_increments=[AeroIncrement(name="r", drag_area_m2=0.04)],
        auxiliary_loads=[AuxiliaryLoad(name="fans", power_W=150.0)])})
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        MassOnly().simulate(assembly)
        MassOnly().simulate(assembly)
        AnyRoleDrag().simulate(assembly)
    messages = [str(w.message) for w in caught if w.category is IgnoredQuantityWarning]
    assert messages == [
        "simulator 'mass_only_test_simulator' ignores 'aero_increments' contributed by plugin 'cooling' in role 'cooling'",
        "simulator 'mass_only_test_simulator' ignores 'auxiliary_loads' contributed by plugin 'cooling' in role 'cooling'",
        "simulator 'drag_test_simulator' ignores 'auxiliary_loads' contributed by plugin 'cooling' in role 'cooling'",
    ]


def test_role_bound_quantities_are_ignored_in_other_roles():
    from evmdo.contracts import BatteryProperties
    battery = BatteryProperties(voltage_V=600, energy_Wh=6000, discharge_power_W=80000, charge_power_W=30000, mass_kg=40)
    assembly = VehicleAssembly(components={
        "accumulator": VehicleContribution(role="accumulator", battery=battery),
        "spare_pack": VehicleContribution(role="spare_pack", battery=battery)})
    assert AnyRoleDrag().ignored_quantities(assembly) == [("spare_pack", "battery", None)]


def test_contribution_cache_keys_keep_types_apart_as_json_did():
    from evmdo.study.problem import _contribution_key

    keys = [_contribution_key("aero", {"a": value, "b": "x"}) for value in (1, 1.0, True, "1")]
    assert len(set(keys)) == 4  # 1, 1.0, True and "1" are different designs, as their JSON texts were
    assert _contribution_key("aero", {"b": "x", "a": 1.0}) == keys[1]  # order of the items does not matter
    assert _contribution_key("geartrain_front", {"a": 1.0, "b": "x"}) != keys[1]
    assert isinstance(_contribution_key("aero", {"a": [1.0, 2.0]}), str)  # unhashable: the JSON text, as before
