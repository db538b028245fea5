# deck_landing/ArdroneDriverSim: the ardrone_autonomy driver's interface over the simulator
# (docs/ardrone.md). Any other key in its private namespace is an error at start-up.
euler_angle_max: 0.21          # [rad] tilt of |linear.x| = 1 (the driver's parameter, same unit)
control_vz_max: 700            # [mm/s] climb rate of |linear.z| = 1
control_yaw: 1.75              # [rad/s] yaw rate of |angular.z| = 1
navdata_rate_hz: 50.0          # ardrone/imu and ardrone/odometry at most this often (the driver's
                               # looprate) [Hz]
yaw_zero_heading_rad: 0.0      # heading (clockwise from north) at which ardrone/imu's yaw reads 0 [rad]
simulator_namespace: sim       # where the simulator's own topics are
hold_until_connected: true     # connect to the simulator (which then starts its clock) only once
                               # cmd_vel has a publisher and the navdata and cameras subscribers
hold_subscribers: 1            # how many subscribers each of those needs (2 with rosbag record;
                               # the subscribers in this process count as one)
hold_until_advertised: []      # and these topics advertised (a recorder nodelet's ~done)
lost_toggles: 0                # the first this many togglecam calls take no effect (a lossy link)
video_channel: 0               # the camera streaming at start: 0 front, 1 bottom
lockstep_estimate_topic: state_estimate  # lockstep aid (no real driver has it): a cmd_vel answers
                               # the newest frame the ground side has an estimate of; "": the newest
drone_frame_id: ardrone_base   # frames <id>_link, <id>_frontcam, <id>_bottomcam, as the driver's
