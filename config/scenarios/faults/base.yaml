# The fault matrix's mission (docs/hostile_input.md, "The fault matrix"): 1.6 m from the H and
# facing it within 0.2 rad (the LEDs in view from the search altitude), so that every trial meets
# its fault in the same phase: the approach by the front camera from about 4.5 s to 10 s, the
# hover over the H to about 12.5 s, the descent to touchdown at about 18.5 s. Each fault_*.yaml
# includes this file and adds one fault.
seed: 1
initial:
  position_m: [0.5, -1.5, 0.0]
  yaw_rad: -0.32                      # atan2(-0.5, 1.5): toward the H centre, clockwise from north
  yaw_spread_rad: 0.2
  flying: false
deck:
  model: stationary
drone:
  command_link:
    loss_hover_s: 2.0                 # the AR.Drone's firmware hovers without commands (a link
                                      # cut, a dead ground node)

include: ../../envelopes/paper_lab.yaml
