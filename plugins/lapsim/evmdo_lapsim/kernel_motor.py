"""Compiled ``motor_voltage.efficiency_at``: the efficiency map moved to a DC-link voltage, node by node.

The uniform map the kernel reads has 129 x 161 nodes and is moved once per power limit of every
vehicle under the voltage-dependent model; the vectorised reference builds seven temporaries of
that size. The same operations in the same order on each node give the same values.
"""

from __future__ import annotations

import numpy as np

from .jit import njit


@njit
def moved_efficiency(torque_magnitude, speed_radps, efficiency, added_loss):
    """P / (P + L + dL) at every node [torque, speed]; nodes that do not run keep their efficiency."""
    rows, columns = efficiency.shape
    out = np.empty((rows, columns))
    for i in range(rows):
        for j in range(columns):
            shaft = torque_magnitude[i] * speed_radps[j]
            eta = efficiency[i, j]
            if shaft > 0.0 and eta > 0.0:
                out[i, j] = shaft / (shaft + (shaft * (1.0 / eta - 1.0) + added_loss[j]))
            else:
                out[i, j] = eta
    return out
