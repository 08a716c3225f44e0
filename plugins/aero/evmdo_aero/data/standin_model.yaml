# STAND-IN low-order aerodynamic model of the baseline car. NOT CFD.
#
# The thesis fitted its Kriging model to 600 CFD runs that are not public. This file holds
# the hand-chosen (plausible FSAE) geometry and shape constants of the low-order model in
# evmdo_aero/standin.py that generates the stand-in DOE instead. The constants the model is
# calibrated with (against table 5.8 of the thesis) live in standin_calibrated.json, written
# by `python -m evmdo_aero.calibration`. A team with CFD data ignores both files: it replaces
# doe_standin.csv and runs `evmdo subsystem aero train`.
#
# Axes: x from the front axle, positive rearwards; heights above the ground.
air:
  density_kgpm3: 1.225          # the density the thesis's coefficients refer to
  dynamic_viscosity_Pas: 1.81e-5
vehicle:
  wheelbase_m: 1.525            # table 3.1; static ride heights are in aero_settings.yaml
reynolds:
  chord_m: 0.25                 # main-element chord the Reynolds number is built on
  reference_speed_mps: 30.514   # baseline top speed, 109.85 km/h: the calibration speed
  lift_loss_reynolds: 2.0e+5     # Reynolds number at which half the low-Re lift loss remains
  profile_drag_reynolds: 1.0e+5  # keeps the skin-friction scaling finite at standstill
  profile_drag_exponent: 0.2    # turbulent flat-plate skin friction ~ Re^-0.2
front_wing:
  baseline_lift_fraction: 0.34  # share of the baseline C_L A carried by the front wing
  x_m: -0.55                    # centre of pressure ahead of the front axle
  span_m: 1.40
  profile_drag_area_m2: 0.10
  clearance_above_ride_height_mm: 25.0  # lowest element above the front ride-height point
  ground_effect_peak_height_mm: 25.0    # wing height of maximum ground-effect gain
  ground_effect_weight: 0.40            # share of the wing's lift that is ground effect at the peak
rear_wing:
  baseline_lift_fraction: 0.42
  x_m: 1.90                     # behind the rear axle
  span_m: 1.10
  profile_drag_area_m2: 0.14
floor:
  baseline_lift_fraction: 0.24  # undertray and diffuser
  x_m: 0.80                     # centre of pressure at static rake
  centre_of_pressure_shift_m_per_mm: -0.008   # nose-down rake moves it forwards
  rake_lift_gain_per_mm: 0.006  # diffuser gains with rake (rear minus front ride height)
  ground_effect_peak_height_mm: 15.0          # mean floor height of maximum suction
  ground_effect_weight: 0.55    # share of the floor's lift that is ground effect at the peak
  induced_drag_factor_per_m2: 0.05            # drag area per (C_L A)^2 of the floor
elements:                       # the three design variables, angles of attack in deg
  alpha_f3_deg:
    wing: front_wing
    installed_angle_deg: 16.0   # position on the element's lift curve at alpha = 0 (just past its peak)
    peak_angle_deg: 15.0        # lift saturates here and falls beyond (flap separation)
  alpha_r2_deg:
    wing: rear_wing
    installed_angle_deg: 7.0
    peak_angle_deg: 15.0
  alpha_r3_deg:
    wing: rear_wing
    installed_angle_deg: 20.0   # past its peak at the baseline: closing it adds lift
    peak_angle_deg: 15.0
