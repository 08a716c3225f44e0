# Chassis parameters of the thesis baseline (table 3.1) and the simulator's own constants.
# Any key here can be overridden per vehicle through VehicleAssembly.chassis (same names).
wheel_base_m: 1.5250
track_m: 1.1176
lateral_load_transfer_front: 0.4258     # share of the lateral load transfer on the front axle
heave_motion_ratio_front: 1.2500        # spring travel per unit wheel travel (wheel rate = k * MR^2)
heave_motion_ratio_rear: 1.2823
heave_spring_stiffness_front_Npm: 52538.0505   # 300 lbf/in
heave_spring_stiffness_rear_Npm: 61294.3923    # 350 lbf/in
inverter_efficiency: 0.98
driver_mass_kg: 70.0
# Table 3.1 gives a baseline sprung mass of 130.40 kg that includes the 48.52 kg baseline
# accumulator: the chassis alone is 81.88 kg. Driver and chassis sit at the sprung CoG.
chassis_sprung_mass_kg: 81.88
sprung_cog_m: [0.7015, 0.5588, 0.3000]
# Unsprung mass without the gear trains (FACTS: 60.69 kg = 50.95 kg + 2 x 4.87 kg gear trains).
unsprung_base_mass_kg: 50.95
unsprung_cog_m: [0.7625, 0.5588, 0.2032]
wheel_loaded_radius_m: 0.2032
gravity_mps2: 9.81
# Rolling resistance force = coefficient x total normal load (weight + downforce).
rolling_resistance_coefficient: 0.015
# Aero used when the vehicle has no "aero" component (thesis baseline at neutral attitude).
default_downforce_area_m2: 4.18
default_drag_area_m2: 1.52
default_front_downforce_share: 0.50
# What caps regenerative braking power at the battery:
#   charge_power: the accumulator's charge power (the physical limit; default);
#   power_limit:  the vehicle power limit, reading eq. 3.14 literally (|P| <= P_max for power drawn
#                 or regenerated), which is what reproduces the thesis's table 5.9 energies.
regeneration_limit: charge_power
