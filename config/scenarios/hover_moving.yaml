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

# The paper's sensor envelope (README, "The sensor envelope"): the AR.Drone as the paper describes
# it, and two assumptions where it gives no number. The same block stands in every experiment file.
imu:
  rate_hz: 20.0                   # Sec. 5.3: "Sensor data update rate of AR.Drone is 20 Hz"
  roll_pitch_noise_std_rad: 0.004 # Table 1: the spread of the drone's roll and pitch (0.22, 0.24 deg)
sonar:
  rate_hz: 20.0                   # Sec. 5.3
  noise_std_m: 0.008              # Table 1: the spread of the altimeter's z_l (0.82 cm)
faults:
  latency_s: 0.1                  # assumed: images reach the ground computer over Wi-Fi (Sec. 2.1),
                                  # whose delay the paper does not give; two frames
cameras:                          # assumed: H.264 video over Wi-Fi, softer and noisier than a render
  front: {noise_std: 4.0, blur_sigma_px: 0.8}
  bottom: {noise_std: 4.0, blur_sigma_px: 0.8}
