# Paper Sec. 6.1.3 (Figs. 21, 25, 26): the trial shown in the paper, starting at (0.9, -2) m in N.
# The heading puts the platform 22.5 degrees to the left of x_B (Fig. 21's true heading at t = 0):
# the bearing to the platform is -24.23 degrees, so the yaw is -24.23 + 22.5 = -1.73 degrees.
seed: 1
initial:
  position_m: [0.9, -2.0, 0.0]
  yaw_rad: -0.0302
  flying: false
deck:
  model: stationary
