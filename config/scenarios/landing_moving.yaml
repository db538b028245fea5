# Paper Sec. 6.3 (Figs. 29 and 31): landings on the moving emulator deck; after touchdown the drone
# rides the plate.
seed: 1
initial:
  position_m: [0.0, 0.0, 1.0]
  position_spread_m: [0.15, 0.15, 0.05]
  yaw_spread_rad: 0.5
  flying: true
deck:
  model: emulator

# The paper's sensor envelope (docs/campaign.md, "The sensor envelope"), written once for every experiment
# file; keys set above or below it here override it.
include: ../envelopes/paper_lab.yaml
