# Local optimisation problem of the accumulator (thesis problem 4.6, eq. 4.7-4.10).
# `limits` are the defaults of AccumulatorOptions; `relaxed` is the study of section 5.3.
limits:
  voltage_slack_V: 15.0            # SV_V, eq. 4.9
  energy_slack_Wh: 100.0           # SV_E, eq. 4.10
  max_length_in: 24.0
  max_width_in: 15.0
  max_height_in: 9.0
  min_discharge_power_W: 80000.0   # the rules' power limit
  max_bundles_width: 36            # n_CMW * n_MW <= 36
  max_bundles_length: 48           # n_CML * n_ML <= 48 (printed with a sign typo)
relaxed:
  voltage_slack_V: 100.0
  dimension_factor: 1.2            # length and width limits +20 %
default_voltage_target_V: 600.0    # the motor's operating voltage (AMK DD5, 600 VDC)
bounds:                            # eq. 4.6 bounds on the counts
  n_parallel: [2, 6]
  n_bundles_width: [1, 24]
  n_bundles_length: [1, 24]
  n_modules_width: [1, 6]
  n_modules_length: [1, 6]
sweep:                             # default full-factorial grid (section 5, before 5.1)
  energy_targets_Wh: [4000.0, 9000.0, 100.0]      # start, stop (inclusive), step
  min_charge_powers_W: [0.0, 100000.0, 10000.0]
