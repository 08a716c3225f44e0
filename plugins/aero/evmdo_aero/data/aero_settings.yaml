# Vehicle-side settings of the aero plugin (not part of the surrogate's training data).
#
# Static ride heights: the thesis does not publish them; 35 mm front and 40 mm rear are
# plausible FSAE values (slight nose-down rake). "Neutral attitude" in the thesis's table
# 5.8 means these heights. The lap simulator lowers the car from them with the heave springs
# (52 538 / 61 294 N/m, motion ratios 1.25 / 1.2823), which at 35 m/s is 15-45 mm depending
# on how the motion ratio is applied, so the map reaches down to the ground.
static_ride_height_front_mm: 35.0
static_ride_height_rear_mm: 40.0
# Reference state of `evaluate` and of the local optimizer: the baseline's RPM-limited top
# speed, 109.85 km/h (20 000 rpm over gear ratio 13.947 on a 0.2032 m wheel), static heights.
reference_speed_mps: 30.514
air_density_kgpm3: 1.225
# Aero map grid handed to the lap simulator (one batched surrogate call per design).
# Speeds are denser at the bottom, where the low-Reynolds lift loss bends the coefficients
# most; 3 mm ride-height steps keep trilinear interpolation within ~0.5 % of each output's
# range of the surrogate (tests/test_aero_subsystem.py). 14 x 21 x 21 nodes.
map_grid:
  speed_mps: {values: [0.0, 1.0, 2.0, 3.5, 5.0, 7.0, 9.5, 12.5, 16.0, 20.0, 25.0, 30.0, 35.0, 40.0]}
  ride_height_front_mm: {start: 0.0, stop: 60.0, points: 21}
  ride_height_rear_mm: {start: 0.0, stop: 60.0, points: 21}
