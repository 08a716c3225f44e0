"""evmdo-accumulator: Accumulator subsystem: cell database, pack model, certified exhaustive and NOMAD optimizers."""
