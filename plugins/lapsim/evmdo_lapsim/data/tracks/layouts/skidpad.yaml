# The skid-pad circle (FSAE: 18.25 m middle diameter), one lap to the left; the event
# averages both directions, which a symmetric car drives in the same time.
name: skidpad
description: FSAE skid-pad, one lap of the r = 9.125 m circle (counter-clockwise)
stand_in: false
closed: true
width_m: 3.0
transition_m: 0.0
resolution_m: 0.1
elements:
  - {type: arc, radius_m: 9.125, angle_deg: 360, direction: left}
