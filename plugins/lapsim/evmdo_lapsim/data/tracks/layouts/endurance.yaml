# STAND-IN endurance lap (the thesis's 2016/17 Lincoln map is not public). Designed for evmdo
# within the FSAE course rules (data/tracks/fsae_course_rules.yaml), about the 1 456 m of the
# Lincoln lap, and sized so that the thesis baseline car averages about the thesis's 81.10 s
# per lap (2 standing + 14 running laps). The arc marked "angle_deg: close" and the two
# straights marked "length_m: close" are solved so the lap closes. Regenerate with
#   python -m evmdo_lapsim.tracks.design endurance
name: endurance
event: endurance
description: >-
  Stand-in FSAE endurance lap (evmdo design, not the 2016/17 Lincoln course), closed,
  counter-clockwise; sweepers, hairpins, a slalom and chicanes
stand_in: true
closed: true
turning: left
width_m: 4.5
transition_m: 5.0
resolution_m: 0.5
elements:
  - {type: straight, length_m: 35, label: start-finish}
  - {type: arc, radius_m: 20, angle_deg: 90, direction: right}
  - {type: straight, length_m: 40}
  - {type: arc, radius_m: 7, angle_deg: 180, direction: left, label: hairpin}
  - {type: straight, length_m: 40}
  - {type: arc, radius_m: 20, angle_deg: 90, direction: right}
  - {type: straight, length_m: 55}
  - {type: arc, radius_m: 20, angle_deg: 90, direction: left}
  - {type: straight, length_m: 40}
  - {type: arc, radius_m: 10, angle_deg: 40, direction: left, label: chicane}
  - {type: arc, radius_m: 10, angle_deg: 80, direction: right, label: chicane}
  - {type: arc, radius_m: 10, angle_deg: 40, direction: left, label: chicane}
  - {type: straight, length_m: 40}
  - {type: arc, radius_m: 15, angle_deg: 90, direction: right}
  - {type: straight, length_m: 30}
  - {type: arc, radius_m: 7, angle_deg: 180, direction: left, label: hairpin}
  - {type: straight, length_m: 45}
  - {type: arc, radius_m: 18, angle_deg: 90, direction: right}
  - {type: slalom, cones: 6, spacing_m: 11, offset_m: 1.2, first: left}
  - {type: straight, length_m: 30}
  - {type: arc, radius_m: 22, angle_deg: 120, direction: left}
  - {type: straight, length_m: 25}
  - {type: arc, radius_m: 18, angle_deg: 90, direction: right}
  - {type: straight, length_m: 45}
  - {type: arc, radius_m: 7, angle_deg: 180, direction: left, label: hairpin}
  - {type: straight, length_m: 45}
  - {type: arc, radius_m: 18, angle_deg: 90, direction: right}
  - {type: straight, length_m: 25}
  - {type: arc, radius_m: 14, angle_deg: 90, direction: right}
  - {type: straight, length_m: 40}
  - {type: arc, radius_m: 7, angle_deg: 180, direction: left, label: hairpin}
  - {type: straight, length_m: 40}
  - {type: arc, radius_m: 14, angle_deg: 90, direction: right}
  - {type: straight, length_m: 20}
  - {type: arc, radius_m: 12, angle_deg: 60, direction: left, label: chicane}
  - {type: arc, radius_m: 12, angle_deg: 60, direction: right, label: chicane}
  - {type: straight, length_m: 40}
  - {type: arc, radius_m: 6, angle_deg: 150, direction: left, label: hairpin}
  - {type: straight, length_m: 30}
  - {type: arc, radius_m: 16, angle_deg: close, direction: right}
  - {type: straight, length_m: close}
  - {type: arc, radius_m: 8, angle_deg: 45, direction: left, label: chicane}
  - {type: arc, radius_m: 8, angle_deg: 90, direction: right, label: chicane}
  - {type: arc, radius_m: 8, angle_deg: 45, direction: left, label: chicane}
  - {type: straight, length_m: 20}
  - {type: arc, radius_m: 20, angle_deg: 60, direction: left}
  - {type: straight, length_m: 20}
  - {type: arc, radius_m: 8, angle_deg: 45, direction: right, label: chicane}
  - {type: arc, radius_m: 8, angle_deg: 90, direction: left, label: chicane}
  - {type: arc, radius_m: 8, angle_deg: 45, direction: right, label: chicane}
  - {type: straight, length_m: close}
  - {type: arc, radius_m: 12, angle_deg: 60, direction: left}
  - {type: straight, length_m: 20}
