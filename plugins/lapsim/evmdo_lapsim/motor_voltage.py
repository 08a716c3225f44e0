"""The wheel motor at a DC-link voltage below the one its tables were measured at (STAND-IN model).

A permanent-magnet synchronous motor is current-limited up to its base speed and voltage-limited
above it. With the stator resistance neglected, the voltage limit of the dq model,
(omega L_q i_q)^2 + (omega (L_d i_d + psi))^2 <= (k V_dc)^2, depends on omega / V_dc alone (the
voltage-limit ellipse shrinks as omega / V_dc grows; see the flux-weakening treatment in e.g.
Krishnan, *Permanent Magnet Synchronous and Brushless DC Motor Drives*, CRC 2010).
So at a voltage V below the reference V_ref (AMK's figures hold at 600 V), with k = V / V_ref:

* the base speed is k times the reference base speed (the back-EMF k_e omega reaches the
  inverter's output limit k times earlier); below it the torque is the reference curve's
  (current-limited, voltage-independent);
* above it the envelope is the reference curve read at the speed n / k; beyond the reference
  table's last speed it continues at the constant power of that last point (the stand-in curve is
  constant-power, 34-36 kW, from 17 000 to 20 000 rpm);
* the mechanical speed limit stays;
* losses: copper loss goes with torque and iron loss with absolute speed, both unchanged; the
  field-weakening loss c (omega - omega_base)^2 of the map's loss model (the d-axis current that
  holds the voltage down) starts at the scaled base speed, so the map gains
  c [(omega - k omega_base)+^2 - (omega - omega_base)+^2] of loss at every torque. The d-axis
  current cannot exceed the inverter's current limit, so each field-weakening term is capped at
  the copper loss of the full current, c_copper tau_peak^2 (tau_peak the curve's largest torque;
  the cap never binds at the reference voltage: 1.8 kW at most against 3.3 kW).

Above the reference voltage the tables are used as given (the motor's rated DC-link voltage;
the competition's 600 V limit keeps real packs there).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from .motor import RPM_PER_RADPS, MotorModel

#: Points of the constant-power continuation beyond the reference curve's last speed.
CONTINUATION_POINTS = 41


def voltage_ratio(motor: MotorModel, dc_voltage_V: float) -> float:
    """k = V_dc / V_ref, at most 1 (the tables as given at and above the reference voltage)."""
    return min(float(dc_voltage_V) / motor.reference_voltage_V, 1.0)


def torque_curve_at(motor: MotorModel, ratio: float) -> tuple[np.ndarray, np.ndarray]:
    """(speed_rpm, torque_Nm) of the peak-torque curve at voltage ratio ``ratio`` (<= 1)."""
    speeds, torques = motor.curve_speed_rpm, motor.curve_torque_Nm
    base, last = ratio * motor.base_speed_rpm, float(speeds[-1])
    end = max(motor.speed_limit_rpm, ratio * last)
    knots = np.unique(np.concatenate([speeds[speeds < base], [base], ratio * speeds[speeds >= motor.base_speed_rpm],
                                      np.linspace(ratio * last, end, CONTINUATION_POINTS)]))
    reference_speed = knots / ratio
    voltage_limited = np.where(reference_speed <= last, np.interp(reference_speed, speeds, torques),
                               torques[-1] * last / np.maximum(reference_speed, last))
    return knots, np.where(knots <= base, np.interp(knots, speeds, torques), voltage_limited)


def added_loss_W(motor: MotorModel, ratio: float, speed_rpm: np.ndarray) -> np.ndarray:
    """Field-weakening loss the lower base speed adds at each speed, W (independent of torque)."""
    omega = np.asarray(speed_rpm, dtype=float) / RPM_PER_RADPS
    omega_base = motor.base_speed_rpm / RPM_PER_RADPS
    cap = motor.copper_loss_W_per_Nm2 * float(np.max(motor.curve_torque_Nm)) ** 2 if motor.copper_loss_W_per_Nm2 > 0 else np.inf

    def weakening(onset: float) -> np.ndarray:  # c (omega - onset)+^2, at most the full current's copper loss
        return np.minimum(motor.field_weakening_loss_W_s2 * np.maximum(omega - onset, 0.0) ** 2, cap)

    return weakening(ratio * omega_base) - weakening(omega_base)


def efficiency_at(motor: MotorModel, ratio: float, torque_Nm: np.ndarray, speed_rpm: np.ndarray,
                  efficiency: np.ndarray, compiled: bool = False) -> np.ndarray:
    """Efficiencies ``efficiency`` [torque, speed] of the reference map with the added loss: P / (P + L + dL).

    ``compiled``: the same arithmetic node by node in the kernel (``kernel_motor``), same values.
    """
    if compiled:
        from .kernel_motor import moved_efficiency

        return moved_efficiency(np.ascontiguousarray(np.abs(torque_Nm), dtype=float),
                                np.ascontiguousarray(np.asarray(speed_rpm, dtype=float) / RPM_PER_RADPS),
                                np.ascontiguousarray(efficiency, dtype=float), added_loss_W(motor, ratio, speed_rpm))
    shaft_W = np.abs(torque_Nm)[:, None] * (np.asarray(speed_rpm)[None, :] / RPM_PER_RADPS)
    running = (shaft_W > 0.0) & (efficiency > 0.0)
    safe = np.where(running, efficiency, 1.0)
    losses_W = shaft_W * (1.0 / safe - 1.0) + added_loss_W(motor, ratio, speed_rpm)[None, :]
    return np.where(running, shaft_W / np.where(running, shaft_W + losses_W, 1.0), efficiency)


def motor_at_voltage(motor: MotorModel, dc_voltage_V: float, compiled: bool = False) -> MotorModel:
    """``motor`` fed at ``dc_voltage_V``: itself at or above its reference voltage, else scaled as above.

    The kernel's uniform efficiency grid is moved directly (the field-weakening onset falls
    between the map's columns; moving the coarse map first would smear it), by the kernel when
    ``compiled``.
    """
    if not math.isfinite(dc_voltage_V) or dc_voltage_V <= 0.0:
        raise ValueError(f"DC-link voltage must be positive and finite, got {dc_voltage_V}")
    ratio = voltage_ratio(motor, dc_voltage_V)
    if ratio >= 1.0:
        return motor
    curve_speed, curve_torque = torque_curve_at(motor, ratio)
    grid, (torque_step, speed_step) = motor._uniform_map()
    uniform_torque, uniform_speed = np.arange(grid.shape[0]) * torque_step, np.arange(grid.shape[1]) * speed_step
    moved = dataclasses.replace(
        motor, curve_speed_rpm=curve_speed, curve_torque_Nm=curve_torque, dc_voltage_V=float(dc_voltage_V),
        map_efficiency=efficiency_at(motor, ratio, motor.map_torque_Nm, motor.map_speed_rpm, motor.map_efficiency, compiled))
    object.__setattr__(moved, "_uniform", (efficiency_at(motor, ratio, uniform_torque, uniform_speed, grid, compiled),
                                       (torque_step, speed_step)))
    return moved
