# A deck under way (issue #15): a small deck (1.5 m x 1.2 m) steaming north at 0.5 m/s in calm
# water, the drone flying 3 m above the water about 1.8 m behind it, facing it, at rest over the
# water, under the AR.Drone as it really is. The mission must catch the deck, hover over the H and
# land on it. Not one of the paper's experiments. The front camera sees the water to about one
# altitude ahead: the deck is in view from the start, and leaves it within a few seconds unless
# the drone flies after it at once.
seed: 1
initial:
  position_m: [0.0, -1.8, 3.0]
  position_spread_m: [0.3, 0.2, 0.0]
  yaw_rad: 0.0
  yaw_spread_rad: 0.05
  flying: true
deck:
  model: ship
  ship:
    forward_speed_mps: 0.5      # along the pad's +x: north
    deck_length_m: 1.5
    deck_width_m: 1.2
render:
  background: sea
include: ../envelopes/ardrone_real.yaml
