# Where the pack sits in the sprung chassis: a STAND-IN (the thesis gives no location).
# Axes as the core's contracts: x from the front axle, y from the left, z from the ground, m.
# The pack's z is its floor height plus half its height; x and y are its centre in plan.
# Baseline chassis for scale: wheel base 1.525 m, track 1.1176 m (table 3.1).
x_m: 1.05                  # behind the driver, ahead of the rear axle
y_m: 0.5588                # on the centreline (half the track)
floor_height_m: 0.05       # underside of the pack container above the ground
