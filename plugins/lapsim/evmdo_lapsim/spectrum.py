"""Motor load spectrum for gear fatigue (thesis 3.3.3): time per torque x speed bin."""

from __future__ import annotations

import numpy as np

from evmdo.contracts import MotorLoadSpectrum

from .events import EventSettings, Run

WHEELS = ("front left", "front right", "rear left", "rear right")


def per_side(run: Run, outer_inner: np.ndarray) -> np.ndarray:
    """Map [outer, inner] per axle onto [left, right] by the turn direction (positive curvature turns left)."""
    left_turn = run.curvature_1pm > 0
    front = np.where(left_turn, outer_inner[[1, 0]], outer_inner[[0, 1]])
    rear = np.where(left_turn, outer_inner[[3, 2]], outer_inner[[2, 3]])
    return np.concatenate([front, rear])


def fatigue_weight(torque_Nm: np.ndarray, speed_rpm: np.ndarray, time_s: np.ndarray) -> np.ndarray:
    """A slope-3 Miner's-rule proxy per motor: sum of |torque|^3 over revolutions (picks the most loaded)."""
    return (np.abs(torque_Nm) ** 3 * speed_rpm * time_s).sum(axis=-1)


def load_spectrum(run: Run, event: str, repeat: int, settings: EventSettings) -> MotorLoadSpectrum:
    torque = per_side(run, run.energy.motor_torque_Nm)
    speed = per_side(run, run.energy.motor_speed_rpm)
    time = run.energy.time_s
    motor = int(np.argmax(fatigue_weight(torque, speed, time)))
    torque_edges = settings.spectrum_torque_edges_Nm.edges()
    speed_edges = settings.spectrum_speed_edges_rpm.edges()
    histogram, _, _ = np.histogram2d(np.clip(torque[motor], torque_edges[0], torque_edges[-1]),
                                     np.clip(speed[motor], speed_edges[0], speed_edges[-1]),
                                     bins=[torque_edges, speed_edges], weights=time)
    return MotorLoadSpectrum(torque_edges_Nm=torque_edges, speed_edges_rpm=speed_edges,
                             time_s=(histogram * repeat).tolist(), repeat=repeat, event=event, motor=WHEELS[motor],
                             source=f"evmdo-lapsim quasi-steady-state, {event} x {repeat}")
