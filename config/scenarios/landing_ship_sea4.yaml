# A landing on a 30 m ship under way at 5 m/s in head seas of sea state 4 (Hs 1.9 m, Tp 6.8 s;
# deck_sim/sea_state.h), the drone hovering 1 m above the H, under the real AR.Drone envelope. Not
# one of the paper's experiments: a harder world for the mission to be judged in.
include: ../envelopes/ardrone_real.yaml
seed: 1
initial:
  position_m: [0.0, 0.0, 1.0]
  position_spread_m: [0.15, 0.15, 0.05]
  yaw_spread_rad: 0.5
  flying: true
deck:
  model: ship
  floor_height_m: -4.0          # the sea surface, 4 m below the deck at rest
  ship:
    forward_speed_mps: 5.0      # along the pad's +x
    deck_length_m: 12.0         # the flight deck
    deck_width_m: 8.0
    sea: {sea_state: 4, spectrum: jonswap, wave_heading_rad: 0.3, ship_length_m: 30.0,
          roll_period_s: 7.0}
render:
  background: sea
