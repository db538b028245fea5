# Test fixture (simulator_faults.test): frames delayed by 120 ms and 20 % of them dropped.
seed: 5
initial:
  position_m: [0.0, 0.0, 1.0]
  flying: true
faults:
  latency_s: 0.12
  frame_drop_probability: 0.2
