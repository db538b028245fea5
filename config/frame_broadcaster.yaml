# deck_landing/FrameBroadcaster: tf of the estimate (N -> L -> B).
inertial_frame: N            # the inertial, east-north-up frame (paper Sec. 2.2)
local_frame: L               # the local reference frame: origin at the drone, north-east-down
body_frame: B                # the body frame: x forward, y right, z down (bottom camera axis)
h_centre_in_inertial: [0.0, 0.0, 0.0]  # where the H centre is in N [m]; N -> L places the drone
                                       # relative to it
