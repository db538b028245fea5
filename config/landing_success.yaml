# What counts as a landing on the plate: the one definition, read by scripts/deck_landing_metrics.py
# (landing_succeeded: the campaign, the demo, the trial recorder's trial.json) and by the
# closed-loop rostests (test/closed_loop/test_closed_loop.cpp). The mission must end landed, and
# a second later the drone's centre must lie
plate_half_size_m: 0.30  # within this of the 60 cm plate's centre, horizontally [m]
resting_height_m: 0.10   # and less than this above it (the simulator's drone rests at ~0.05 m) [m]
