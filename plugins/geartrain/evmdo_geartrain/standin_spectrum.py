"""PROVISIONAL STAND-IN: the default motor load spectrum from a quasi-steady point-mass lap.

The thesis built its gear load case from a baseline autocross simulation repeated 440 times
(section 3.3.3). Until the lapsim plugin's ``load_spectrum`` is available, this module makes
a labelled stand-in from ``data/standin_autocross.json``: a generic autocross of FSAE-sized
features, a point-mass car with constant-friction tyres, the baseline's aero areas, and the
baseline motor's torque curve, power and regeneration limits. Regenerate the packaged file
with ``evmdo subsystem geartrain standin-spectrum``; replace it with the lapsim's spectrum by
``evmdo lapsim load-spectrum examples/baseline.yaml --event autocross --repeat 440 --output
plugins/geartrain/evmdo_geartrain/data/autocross_x440_spectrum.json``.
"""

from __future__ import annotations

import numpy as np

from evmdo.contracts import MotorLoadSpectrum

from .data import packaged_json

GRAVITY_MPS2 = 9.81
INPUTS = "standin_autocross.json"


def track_curvature_per_m(track: dict) -> np.ndarray:
    """Curvature at each step of the track's straights and constant-radius arcs, 1/m."""
    pieces = []
    for segment in track["segments"]:
        if "straight_m" in segment:
            length, curvature = segment["straight_m"], 0.0
        else:
            length, curvature = segment["radius_m"] * np.radians(segment["angle_deg"]), 1.0 / segment["radius_m"]
        pieces.append(np.full(max(1, int(round(length / track["step_m"]))), curvature))
    return np.concatenate(pieces)


def _grip_mps2(vehicle: dict, speed_mps, curvature):
    """Longitudinal acceleration left by the friction circle after the lateral demand, m/s^2."""
    mass = vehicle["mass_kg"]
    normal_n = mass * GRAVITY_MPS2 + 0.5 * vehicle["air_density_kgpm3"] * vehicle["downforce_area_m2"] * speed_mps**2
    total = vehicle["friction_coefficient"] * normal_n / mass
    return np.sqrt(np.maximum(total**2 - (speed_mps**2 * curvature) ** 2, 0.0))


def _resistance_n(vehicle: dict, speed_mps):
    drag = 0.5 * vehicle["air_density_kgpm3"] * vehicle["drag_area_m2"] * speed_mps**2
    return drag + vehicle["rolling_resistance_coefficient"] * vehicle["mass_kg"] * GRAVITY_MPS2


def _motor_speed_rpm(vehicle: dict, speed_mps):
    return speed_mps / vehicle["wheel_radius_m"] * vehicle["gear_ratio"] * 60.0 / (2.0 * np.pi)


def speed_profile_mps(inputs: dict, curvature: np.ndarray) -> np.ndarray:
    """Quasi-steady speed at each track node: corner limit, forward (drive) and backward (brake) passes."""
    vehicle, motor, step = inputs["vehicle"], inputs["motor"], inputs["track"]["step_m"]
    mass, mu = vehicle["mass_kg"], vehicle["friction_coefficient"]
    aero = 0.5 * vehicle["air_density_kgpm3"] * vehicle["downforce_area_m2"]
    with np.errstate(divide="ignore"):
        corner = np.sqrt(np.where(mass * curvature - mu * aero > 0, mu * mass * GRAVITY_MPS2 / (mass * curvature - mu * aero), np.inf))
    top = motor["speed_limit_rpm"] * 2 * np.pi / 60 / vehicle["gear_ratio"] * vehicle["wheel_radius_m"]
    limit = np.append(np.minimum(corner, top), min(corner[-1], top))
    forward = limit.copy()
    forward[0] = 0.0
    for i in range(len(curvature)):
        v = forward[i]
        torque = np.interp(_motor_speed_rpm(vehicle, v), motor["speed_rpm"], motor["peak_torque_Nm"])
        motor_force = min(vehicle["motors"] * torque * vehicle["gear_ratio"] / vehicle["wheel_radius_m"],
                          vehicle["power_limit_W"] / max(v, 0.1))
        accel = min(_grip_mps2(vehicle, v, curvature[i]), motor_force / mass) - _resistance_n(vehicle, v) / mass
        forward[i + 1] = min(limit[i + 1], np.sqrt(max(v**2 + 2 * accel * step, 0.0)))
    backward = forward.copy()
    for i in range(len(curvature) - 1, -1, -1):
        v = backward[i + 1]
        decel = _grip_mps2(vehicle, v, curvature[i]) + _resistance_n(vehicle, v) / mass
        backward[i] = min(backward[i], np.sqrt(v**2 + 2 * decel * step))
    return backward


def envelope_motor_torque_Nm(inputs: dict, speed_mps: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per track step: the most loaded motor's torque, its speed (rpm) and the step's duration (s).

    The wheel force m a + resistance is split between the axles in proportion to their normal
    loads (static share plus longitudinal load transfer), and each axle's half goes to one
    motor, capped by the motor curve (driving) or the regeneration limit (braking; friction
    brakes take the rest). The larger of the front and rear motor torques is recorded.
    """
    vehicle, motor, step = inputs["vehicle"], inputs["motor"], inputs["track"]["step_m"]
    mass = vehicle["mass_kg"]
    mean_speed = 0.5 * (speed_mps[1:] + speed_mps[:-1])
    accel = (speed_mps[1:] ** 2 - speed_mps[:-1] ** 2) / (2 * step)
    wheel_force_n = mass * accel + _resistance_n(vehicle, mean_speed)
    normal_n = mass * GRAVITY_MPS2 + 0.5 * vehicle["air_density_kgpm3"] * vehicle["downforce_area_m2"] * mean_speed**2
    rear_static = vehicle["cog_behind_front_axle_m"] / vehicle["wheelbase_m"]
    rear_share = rear_static + mass * accel * vehicle["cog_height_m"] / (vehicle["wheelbase_m"] * normal_n)
    rpm = _motor_speed_rpm(vehicle, mean_speed)
    omega = np.maximum(rpm * 2 * np.pi / 60, 1.0)
    peak = np.interp(rpm, motor["speed_rpm"], motor["peak_torque_Nm"])
    regen = np.minimum(peak, vehicle["regeneration_limit_W"] / vehicle["motors"] / omega)
    per_axle_motor = wheel_force_n[None, :] * np.stack([1 - rear_share, rear_share]) / 2 \
        * vehicle["wheel_radius_m"] / vehicle["gear_ratio"]
    capped = np.clip(per_axle_motor, -regen, peak)
    most_loaded = capped[np.argmax(np.abs(capped), axis=0), np.arange(capped.shape[1])]
    return most_loaded, rpm, step / np.maximum(mean_speed, 1e-3)


def _edges(spec: dict) -> np.ndarray:
    return np.arange(spec["start"], spec["stop"] + 0.5 * spec["step"], spec["step"])


def standin_spectrum(repeat: int | None = None) -> tuple[MotorLoadSpectrum, float]:
    """The stand-in MotorLoadSpectrum and the simulated lap time, s."""
    inputs = packaged_json(INPUTS)
    repeat = inputs["repeat"] if repeat is None else repeat
    curvature = track_curvature_per_m(inputs["track"])
    torque, rpm, dt = envelope_motor_torque_Nm(inputs, speed_profile_mps(inputs, curvature))
    torque_edges, speed_edges = _edges(inputs["histogram"]["torque_edges_Nm"]), _edges(inputs["histogram"]["speed_edges_rpm"])
    histogram, _, _ = np.histogram2d(np.clip(torque, torque_edges[0], torque_edges[-1]),
                                     np.clip(rpm, speed_edges[0], speed_edges[-1]),
                                     bins=[torque_edges, speed_edges], weights=dt * repeat)
    lap_time = float(dt.sum())
    length = len(curvature) * inputs["track"]["step_m"]
    spectrum = MotorLoadSpectrum(
        torque_edges_Nm=torque_edges.tolist(), speed_edges_rpm=speed_edges.tolist(),
        time_s=[[float(t) for t in row] for row in histogram], repeat=repeat, event=inputs["event"],
        motor="most loaded (envelope of front and rear motors)",
        source=(f"PROVISIONAL STAND-IN: evmdo-geartrain quasi-steady point-mass lap of a generic {length:.0f} m autocross "
                f"({lap_time:.2f} s per lap), baseline motor limits and GR {inputs['vehicle']['gear_ratio']}; "
                "replace with `evmdo lapsim load-spectrum`"))
    return spectrum, lap_time
