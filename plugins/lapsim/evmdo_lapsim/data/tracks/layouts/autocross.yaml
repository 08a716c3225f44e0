# STAND-IN autocross course (the thesis's 2018 Lincoln map is not public). Designed for evmdo
# within the FSAE course rules (data/tracks/fsae_course_rules.yaml) and sized so that the
# thesis baseline car runs it in about the thesis's 55.55 s. Regenerate the shipped files with
#   python -m evmdo_lapsim.tracks.design autocross
name: autocross
event: autocross
description: >-
  Stand-in FSAE autocross (evmdo design, not the 2018 Lincoln course), open course with a
  standing start; hairpins, constant turns, two slaloms, chicanes
stand_in: true
closed: false
width_m: 4.0
transition_m: 4.0
resolution_m: 0.5
elements:
  - {type: straight, length_m: 25, label: start}
  - {type: arc, radius_m: 14, angle_deg: 90, direction: left}
  - {type: straight, length_m: 20}
  - {type: slalom, cones: 5, spacing_m: 10, offset_m: 1.3, first: right}
  - {type: straight, length_m: 25}
  - {type: arc, radius_m: 5.5, angle_deg: 180, direction: right, label: hairpin}
  - {type: straight, length_m: 45}
  - {type: arc, radius_m: 20, angle_deg: 90, direction: left}
  - {type: arc, radius_m: 12, angle_deg: 90, direction: right}
  - {type: straight, length_m: 30}
  - {type: arc, radius_m: 17, angle_deg: 90, direction: right}
  - {type: straight, length_m: 12}
  - {type: arc, radius_m: 14, angle_deg: 90, direction: left}
  - {type: straight, length_m: 20}
  - {type: arc, radius_m: 8, angle_deg: 60, direction: left, label: chicane}
  - {type: arc, radius_m: 8, angle_deg: 120, direction: right, label: chicane}
  - {type: arc, radius_m: 8, angle_deg: 60, direction: left, label: chicane}
  - {type: straight, length_m: 25}
  - {type: arc, radius_m: 13, angle_deg: 70, direction: right}
  - {type: arc, radius_m: 13, angle_deg: 70, direction: left}
  - {type: straight, length_m: 25}
  - {type: slalom, cones: 4, spacing_m: 11, offset_m: 1.3, first: left}
  - {type: straight, length_m: 20}
  - {type: arc, radius_m: 22, angle_deg: 90, direction: left}
  - {type: straight, length_m: 40}
  - {type: arc, radius_m: 5, angle_deg: 180, direction: right, label: hairpin}
  - {type: straight, length_m: 30}
  - {type: arc, radius_m: 11.5, angle_deg: 90, direction: left}
  - {type: arc, radius_m: 16, angle_deg: 90, direction: right}
  - {type: straight, length_m: 15}
  - {type: arc, radius_m: 12, angle_deg: 45, direction: right}
  - {type: arc, radius_m: 12, angle_deg: 45, direction: left}
  - {type: straight, length_m: 15}
  - {type: arc, radius_m: 15, angle_deg: 90, direction: left}
  - {type: straight, length_m: 20}
  - {type: arc, radius_m: 7, angle_deg: 150, direction: right, label: hairpin}
  - {type: straight, length_m: 25, label: finish}
