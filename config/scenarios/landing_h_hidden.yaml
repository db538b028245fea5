# landing_moving.yaml with the H hidden from the bottom camera for 1.5 s during the landing
# descent (test/closed_loop/landing_h_hidden.test). With seed 1 the mission enters land at 4.4 s
# and, unoccluded, is about 0.8 m above the deck at 6.5 s (the commit height is 0.26 m) and lands
# at 10.35 s (measured: scripts/run_trial config/scenarios/landing_moving.yaml 1 OUT). The H lost
# for 0.5 s above the commit height must send the mission around (h_lost), and back to hover and a
# landing once the H is seen again.
seed: 1
initial:
  position_m: [0.0, 0.0, 1.0]
  position_spread_m: [0.15, 0.15, 0.05]
  yaw_spread_rad: 0.5
  flying: true
deck:
  model: emulator
faults:
  occlusions:
    - {camera: bottom, start_s: 6.5, duration_s: 1.5}
