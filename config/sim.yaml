# Parameters of the deck_landing/Simulator nodelet (private: ~name). What a trial simulates (deck
# motion, drone, noise, faults, seed) is the scenario file; config/scenarios/reference.yaml lists
# every scenario key with its default and unit.
scenario: ""                 # path of the scenario YAML; "" for the built-in defaults (sim.launch sets it)
seed: -1                     # overrides the scenario's seed when >= 0 [-]
mode: lockstep               # lockstep: one control period per answered tick; paced: real time x factor
real_time_factor: 1.0        # paced mode: simulated seconds per wall second [-]
lockstep_timeout_s: 1.0      # lockstep: step on after this much wall time without an answering cmd [s]
frameless_rate_factor: 10.0  # lockstep: without camera frames (a link cut) simulated s per wall s, so the
                             # ground's timers see the outage as they would in flight [-]
hold_until_connected: false # lockstep: hold the clock until cmd has a publisher and both cameras,
                             # the IMU and the sonar a subscriber (sim_landing.launch sets it: every run starts alike)
hold_until_subscribed: []    # with hold_until_connected, these topics of the simulator too (trial.launch:
                             # the recorder's ground_truth/drone and ground_truth/deck)
opencv_threads: 1            # cv::setNumThreads for the whole process (the nodelet manager): 1 keeps
                             # OpenCV's pool from spinning beside the render thread; <= 0: OpenCV's default
camera_channel: both         # video channel until camera_channel selects one: both, front or bottom
                             # (the AR.Drone streams one camera at a time; the mission selects it)
duration_s: 0.0              # stop stepping after this much simulated time; 0 runs forever [s]
inertial_frame: N            # ground truth and tf parent
body_truth_frame: B_truth    # the drone's true body frame (child of N)
body_frame: B                # the (estimated) body frame the cameras, IMU and sonar hang off
deck_frame: deck             # the H centre on the deck (child of N)
front_camera_frame: front_camera_optical
bottom_camera_frame: bottom_camera_optical
sonar_frame: sonar           # x along z_B (sensor_msgs/Range measures along x)
body_from_truth: false       # also publish tf B_truth -> B (identity): only when no estimator publishes B
