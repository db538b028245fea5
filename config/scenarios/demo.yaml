# make demo: the paper's approach start ((0.9, -2) m, Fig. 25) with a random heading, onto the
# moving deck (the 3-servo emulator: up to 6 cm heave and 10 degrees tilt). Keys not set here take
# their defaults (config/scenarios/reference.yaml).
seed: 1
initial:
  position_m: [0.9, -2.0, 0.0]
  yaw_rad: 0.0
  yaw_spread_rad: 3.141592653589793   # heading drawn uniformly from the seed
  flying: false
deck:
  model: emulator

# The paper's sensor envelope (docs/campaign.md, "The sensor envelope"), written once for every experiment
# file; keys set above or below it here override it.
include: ../envelopes/paper_lab.yaml
