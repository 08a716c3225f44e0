"""The evmdo contracts (pydantic v2): everything that crosses a plugin boundary."""

from .subsystem import Evaluation, Response, SubsystemSpec, Targets
from .variables import (
    CategoricalVariable,
    Contract,
    DesignValue,
    DesignVariable,
    IntegerVariable,
    OutputSpec,
    OutputValue,
    RealVariable,
    TargetSpec,
)
from .vehicle import (
    EVENTS,
    ROLE_ACCUMULATOR,
    ROLE_AERO,
    ROLE_GEARTRAIN_FRONT,
    ROLE_GEARTRAIN_REAR,
    STANDARD_ROLES,
    AccelerationResult,
    AeroMap,
    AutocrossResult,
    BatteryProperties,
    CompetitionResult,
    EfficiencyResult,
    EnduranceResult,
    EventResults,
    GearTrainProperties,
    MassItem,
    MotorLoadSpectrum,
    PowertrainSettings,
    SkidpadResult,
    Trace,
    VehicleAssembly,
    VehicleContribution,
)

__all__ = [name for name in dir() if not name.startswith("_")]
