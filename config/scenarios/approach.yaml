# Paper Sec. 6.1: approach from about 2 m with a random heading, in a 5 m x 3 m room with the
# platform at its centre. The drone starts on the floor; the mission takes off and climbs to 2 m.
seed: 1
initial:
  position_m: [0.0, -2.0, 0.0]
  position_spread_m: [0.9, 0.3, 0.0]
  yaw_rad: 0.0
  yaw_spread_rad: 3.141592653589793
  flying: false
deck:
  model: stationary

# The paper's sensor envelope (docs/campaign.md, "The sensor envelope"), written once for every experiment
# file; keys set above or below it here override it.
include: ../envelopes/paper_lab.yaml
