# The whole mission, takeoff to touchdown, under the AR.Drone as it really is (issue #15's
# landing_real; config/envelopes/ardrone_real.yaml): the approach experiment's start (about 2 m
# from the stationary deck, random position and heading, on the floor). Not one of the paper's
# experiments: the paper's own landings start hovering over the H.
include: [approach.yaml, ../envelopes/ardrone_real.yaml]
