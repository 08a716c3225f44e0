"""evmdo-aero: Aerodynamics subsystem: stand-in DOE, smt Kriging surrogate, aero maps, local optimizer."""
