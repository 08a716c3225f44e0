"""evmdo-lapsim: Quasi-steady-state two-track lap simulation and FSAE dynamic-event scoring."""
