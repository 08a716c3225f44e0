# The 75 m acceleration straight, cut as in the thesis (section 3.4.1) to resolve the
# traction-limited launch: 0.005 m for the first metre, 0.01 m for the next 5 m, 0.1 m after.
name: acceleration
description: FSAE acceleration event, 75 m straight from a standing start, graded segments
stand_in: false
closed: false
width_m: 4.9
segments:
  - {length_m: 1.0, step_m: 0.005}
  - {length_m: 5.0, step_m: 0.01}
  - {length_m: 69.0, step_m: 0.1}
