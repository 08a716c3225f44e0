# Table 5.4 battery 2 held fixed; the system optimises all five events (thesis section 5.2).
extends: vehicle_problem.yaml
name: all_events_battery2
description: "All five events with the accumulator fixed to table 5.4 design 2 (thesis reading: no segment rules, no gear design factors)."
reference: {path: ../reference/thesis_results.yaml, study: all_events_battery2}
objective: {acceleration: 1, skidpad: 1, autocross: 1, endurance: 1, efficiency: 1}
subsystems:
  accumulator:
    fixed_design: {cell: TP6000, n_parallel: 2, n_bundles_width: 3, n_bundles_length: 8, n_modules_width: 2, n_modules_length: 3}
# A frozen accumulator ignores its targets: hold them (and P_limit where endurance is not scored).
fix: {energy_target_Wh: 6394, min_charge_power_W: 31968}
budget: 1500
# The main job (scripts/main.sh) runs 1 200-1 500 evaluations of a fast model: NOMAD's default
# ordering of candidates by a quadratic model of its whole cache would cost more per point than
# an evaluation by the end of the run (see candidate_order in the README).
candidate_order: last_success
