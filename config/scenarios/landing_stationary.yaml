# Paper Sec. 6.3 (Fig. 30): 20 landings on the stationary deck. Each trial starts hovering about
# 1 m above the H, up to 15 cm off and 0.5 rad off in heading (draws from the seed).
seed: 1
initial:
  position_m: [0.0, 0.0, 1.0]
  position_spread_m: [0.15, 0.15, 0.05]
  yaw_spread_rad: 0.5
  flying: true
deck:
  model: stationary

# The paper's sensor envelope (docs/campaign.md, "The sensor envelope"), written once for every experiment
# file; keys set above or below it here override it.
include: ../envelopes/paper_lab.yaml
