name: toy_study
baseline: toy_vehicle.yaml
objective: {acceleration: 1, efficiency: 1, endurance: 1}
variables:
  - {name: ratio_target, lower: 5, upper: 20, start: 10}
  - {name: power_W, lower: 10000, upper: 80000, start: 60000, unit: W}
subsystems:
  gear: {plugin: toy_gear, targets: {gear_ratio_target: ratio_target}}
powertrain: {endurance_power_limit_W: power_W}
simulator: toy
budget: 60
workers: 1
seed: 1
