# Point-mass car of the layout yardstick (evmdo_lapsim.tracks.yardstick): a design aid for the
# stand-in tracks, NOT the plugin's vehicle model. Baseline car of the thesis: 261 kg with driver,
# C_L A 4.18 m^2 and C_D A 1.52 m^2 at 1.225 kg/m^3, 80 kW, RPM-limited at 30.51 m/s.
# mu_lateral is fitted so that the skid-pad (r = 9.125 m) gives the thesis's 41.80 km/h;
# mu_longitudinal so that the 75 m acceleration run gives its 3.574 s (see TRACKS.md).
mass_kg: 261.09
mu_longitudinal: 1.3815
mu_lateral: 1.3272
lift_area_m2: 4.18
drag_area_m2: 1.52
air_density_kgpm3: 1.225
rolling_coefficient: 0.015
power_limit_w: 80000.0
top_speed_mps: 30.51
