"""evmdo-geartrain: Gear-train subsystem: stepped planetary, AGMA durability with Miner damage, exact and NOMAD optimizers."""
