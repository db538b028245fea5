# demo.yaml (the paper's start, moving deck) with the LEDs hidden from the front camera for 3 s
# during the approach (test/closed_loop/approach_leds_hidden.test). With seed 1 the mission enters
# approach at 33.15 s and, unoccluded, hovers at 39.3 s and lands at 50.0 s (measured:
# scripts/run_trial config/scenarios/demo.yaml 1 OUT). The LEDs lost for 0.5 s must stop the
# approach and search again (leds_lost), then approach again and land once they are seen.
seed: 1
initial:
  position_m: [0.9, -2.0, 0.0]
  yaw_rad: 0.0
  yaw_spread_rad: 3.141592653589793   # heading drawn uniformly from the seed
  flying: false
deck:
  model: emulator
faults:
  occlusions:
    - {camera: front, start_s: 34.0, duration_s: 3.0}
