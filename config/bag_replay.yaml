# deck_landing/BagReplay: plays a bag of the ardrone_autonomy driver's topics (launch/replay.launch).
# Any other key in its private namespace is an error at start-up.
# bag: /path/to/flight.bag     # required: the bag to play
topics: [ardrone/imu, ardrone/odometry, ardrone/front/image_raw, ardrone/front/camera_info,
         ardrone/bottom/image_raw, ardrone/bottom/camera_info]
mode: lockstep                 # lockstep: each image waits for the ground side's estimate; paced
rate: 1.0                      # paced: recorded seconds per wall second [-]
answer_timeout_s: 2.0          # lockstep: go on after this much wall time without an estimate [s]
