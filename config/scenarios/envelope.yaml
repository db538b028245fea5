# The base of `make envelope` (docs/campaign.md, "The operating envelope"): landings from a hover
# 1 m above the H onto a calm ship deck (no heave, roll or pitch), under the paper's sensor
# envelope. A ship deck, so that deck.ship.forward_speed_mps can be swept; at its default, 0, it
# stands still. The sweep moves one key at a time away from the values here.
seed: 1
initial:
  position_m: [0.0, 0.0, 1.0]
  position_spread_m: [0.15, 0.15, 0.05]
  yaw_spread_rad: 0.5
  flying: true
deck:
  model: ship
  ship:
    forward_speed_mps: 0.0    # along the pad's +x
    deck_length_m: 12.0
    deck_width_m: 8.0

# The paper's sensor envelope (docs/campaign.md, "The sensor envelope").
include: ../envelopes/paper_lab.yaml
