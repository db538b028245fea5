# The paper's sensor envelope: the AR.Drone as Wang & Bai (2017) describe it, indoors over the deck
# emulator, and two assumptions where the paper gives no number. Every other key keeps the
# simulator's default (config/scenarios/reference.yaml): still air, ideal first-order inner loops,
# a camera that matches the estimator's model, an unbiased IMU. The experiment files include it:
#   include: ../envelopes/paper_lab.yaml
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
