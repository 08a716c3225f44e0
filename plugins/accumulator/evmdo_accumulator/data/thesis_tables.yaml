# Printed rows of the thesis's tables 5.3, 5.4 and 5.14, as reproduction targets of the tests
# and the README. Outputs as printed (E_d to 0.01 Wh/in^3, powers and energy to 1 W / 1 Wh,
# voltage to 1 V, mass to 0.01 kg); a column the table does not print is absent.
# Design order: cell, n_parallel, n_bundles_width, n_bundles_length, n_modules_width, n_modules_length.
table_5_3:   # baseline, thesis limits
  - {design: [TP6000, 2, 3, 8, 2, 3], energy_density_Wh_per_in3: 3.51, discharge_power_W: 181440, charge_power_W: 31968, energy_Wh: 6394, mass_kg: 48.52}
table_5_4:   # the two feasible designs at 600 V, thesis limits
  - {design: [TP6000, 2, 7, 5, 1, 4], energy_density_Wh_per_in3: 3.51, discharge_power_W: 176400, charge_power_W: 31080, energy_Wh: 6216, mass_kg: 47.17}
  - {design: [TP6000, 2, 3, 8, 2, 3], energy_density_Wh_per_in3: 3.51, discharge_power_W: 181440, charge_power_W: 31968, energy_Wh: 6394, mass_kg: 48.52}
table_5_14:  # relaxed limits: +-100 V, length and width +20 %
  - {design: [ME6550, 2, 3, 5, 2, 5], energy_density_Wh_per_in3: 3.71, voltage_V: 630, charge_power_W: 14541, energy_Wh: 7271, mass_kg: 51.95}
  - {design: [ME6550, 2, 4, 4, 2, 4], energy_density_Wh_per_in3: 3.70, voltage_V: 538, charge_power_W: 12408, energy_Wh: 6204, mass_kg: 44.33}
  - {design: [ME6550, 2, 4, 5, 2, 4], energy_density_Wh_per_in3: 3.75, voltage_V: 672, charge_power_W: 15510, energy_Wh: 7755, mass_kg: 55.41}
  - {design: [ME6550, 2, 6, 11, 1, 2], energy_density_Wh_per_in3: 3.89, voltage_V: 554, charge_power_W: 12796, energy_Wh: 6398, mass_kg: 45.72}
  - {design: [ME6550, 2, 8, 5, 1, 3], energy_density_Wh_per_in3: 3.79, voltage_V: 504, charge_power_W: 11633, energy_Wh: 5816, mass_kg: 41.56}
  - {design: [ME6550, 2, 8, 9, 1, 2], energy_density_Wh_per_in3: 3.89, voltage_V: 605, charge_power_W: 13959, energy_Wh: 6980, mass_kg: 49.87}
  - {design: [TP6000, 2, 3, 5, 2, 5], energy_density_Wh_per_in3: 3.43, voltage_V: 630, charge_power_W: 33300, energy_Wh: 6660, mass_kg: 50.54}
  - {design: [TP6000, 2, 4, 4, 2, 4], energy_density_Wh_per_in3: 3.41, voltage_V: 538, charge_power_W: 28416, energy_Wh: 5683, mass_kg: 43.13}
  - {design: [TP6000, 2, 4, 5, 2, 4], energy_density_Wh_per_in3: 3.47, voltage_V: 672, charge_power_W: 35520, energy_Wh: 7104, mass_kg: 53.91}
  - {design: [TP6000, 2, 6, 11, 1, 2], energy_density_Wh_per_in3: 3.61, voltage_V: 554, charge_power_W: 29304, energy_Wh: 5861, mass_kg: 44.47}
  - {design: [TP6000, 2, 8, 9, 1, 2], energy_density_Wh_per_in3: 3.61, voltage_V: 605, charge_power_W: 31968, energy_Wh: 6394, mass_kg: 48.52}
  - {design: [TP6000, 3, 8, 5, 1, 3], energy_density_Wh_per_in3: 3.77, voltage_V: 504, charge_power_W: 39960, energy_Wh: 7992, mass_kg: 60.65}
  - {design: [TP6600, 2, 4, 4, 2, 4], energy_density_Wh_per_in3: 2.81, voltage_V: 538, charge_power_W: 75018, energy_Wh: 6252, mass_kg: 56.45}
  - {design: [TP6600, 2, 4, 5, 2, 4], energy_density_Wh_per_in3: 2.85, voltage_V: 672, charge_power_W: 93773, energy_Wh: 7814, mass_kg: 70.56}
  - {design: [TP6600, 2, 4, 6, 2, 3], energy_density_Wh_per_in3: 2.87, voltage_V: 605, charge_power_W: 84396, energy_Wh: 7033, mass_kg: 63.51}
  - {design: [TP6600, 2, 7, 5, 1, 4], energy_density_Wh_per_in3: 2.87, voltage_V: 588, charge_power_W: 82051, energy_Wh: 6838, mass_kg: 61.74}
  - {design: [TP6600, 2, 7, 7, 1, 3], energy_density_Wh_per_in3: 2.91, voltage_V: 617, charge_power_W: 86154, energy_Wh: 7179, mass_kg: 64.83}
  - {design: [TP6600, 2, 8, 5, 1, 3], energy_density_Wh_per_in3: 2.88, voltage_V: 504, charge_power_W: 70330, energy_Wh: 5861, mass_kg: 52.92}
  - {design: [TP6800, 2, 4, 5, 2, 4], energy_density_Wh_per_in3: 3.09, voltage_V: 672, charge_power_W: 40256, energy_Wh: 8051, mass_kg: 65.23}
  - {design: [TP6800, 2, 8, 5, 1, 3], energy_density_Wh_per_in3: 3.12, voltage_V: 504, charge_power_W: 30192, energy_Wh: 6038, mass_kg: 48.92}
