# Paper Sec. 6.2.1 (Table 1): hover 60 s above the H of a stationary deck. The drone starts
# hovering 1 m above the H (where the approach leaves it), a few cm off, with a small heading error.
seed: 1
initial:
  position_m: [0.0, 0.0, 1.0]
  position_spread_m: [0.05, 0.05, 0.0]
  yaw_rad: 0.0
  yaw_spread_rad: 0.2
  flying: true
deck:
  model: stationary

# The paper's sensor envelope (docs/campaign.md, "The sensor envelope"), written once for every experiment
# file; keys set above or below it here override it.
include: ../envelopes/paper_lab.yaml
