# The base of `make envelope` (docs/campaign.md, "Sweeps and the operating envelope"): landings from a hover
# 1 m above the H onto a calm ship deck (no heave, roll or pitch), by the AR.Drone as it really is
# (config/envelopes/ardrone_real.yaml: its firmware's optical-flow hover, which holds it still when
# it is commanded to hover, its command link, lenses and biases), not the paper's idealised one.
# A ship deck, so that deck.ship.forward_speed_mps can be swept; at 0 it stands still. The sweep
# moves one key at a time away from the values here.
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

include: ../envelopes/ardrone_real.yaml
