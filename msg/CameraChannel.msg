# Which camera's video the drone streams. The AR.Drone sends one video channel at a time; the
# mission looks through the front camera until the approach ends and then "switches to the bottom
# camera mode" (paper Sec. 4.4.2, Fig. 14). The simulator renders and publishes the selected
# camera only (its camera_info goes on for both).
Header header      # stamp: when the switch was asked for

uint8 FRONT = 0    # the forward-looking camera (LEDs, approach)
uint8 BOTTOM = 1   # the downward-looking camera (the H, hover and landing)
uint8 channel      # FRONT or BOTTOM; any other value is rejected (counted, ignored)
