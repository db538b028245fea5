# The landing_stationary experiment under the real AR.Drone envelope (config/envelopes/ardrone_real.yaml: hover
# mode, identified inner loops, command link, sensor biases, camera errors, JPEG video), for
# judging the paper's system and ours in a world that does not flatter them.
include: [landing_stationary.yaml, ../envelopes/ardrone_real.yaml]
