# Paper Sec. 6.2.2 (Table 2): hover above the H while the emulator deck heaves up to 6 cm and tilts
# up to 10 degrees (each servo its own sinusoid, Fig. 8; sea state 6 for a 30 m vessel).
seed: 1
initial:
  position_m: [0.0, 0.0, 1.0]
  position_spread_m: [0.05, 0.05, 0.0]
  yaw_spread_rad: 0.2
  flying: true
deck:
  model: emulator
  emulator:
    mean_height_m: 0.03
    servos:
      - {amplitude_m: 0.03, period_s: 4.0, phase_rad: 0.0}
      - {amplitude_m: 0.03, period_s: 5.0, phase_rad: 2.1}
      - {amplitude_m: 0.03, period_s: 6.0, phase_rad: 4.2}

# The paper's sensor envelope (docs/campaign.md, "The sensor envelope"), written once for every experiment
# file; keys set above or below it here override it.
include: ../envelopes/paper_lab.yaml
