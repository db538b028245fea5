# make demo: the paper's approach start ((0.9, -2) m, Fig. 25) with a random heading, onto the
# moving deck (the 3-servo emulator: up to 6 cm heave and 10 degrees tilt). Keys not set here take
# their defaults (config/scenarios/reference.yaml).
seed: 1
initial:
  position_m: [0.9, -2.0, 0.0]
  yaw_rad: 0.0
  yaw_spread_rad: 3.141592653589793   # heading drawn uniformly from the seed
  flying: false
deck:
  model: emulator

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
