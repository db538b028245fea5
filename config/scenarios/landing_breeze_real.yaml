# landing_stationary_real in a steady 1 m/s breeze from the west (the wind blows toward the east):
# without the velocity hold the drone is carried off while it climbs and searches, and never lands.
# Not one of the paper's experiments. The velocity hold is off by default (config/mission.yaml): with
# it off this scenario fails; set velocity_hold_kp_rad_per_mps: 0.1, velocity_hold_ki_rad_per_m: 0.15
# and run
#   rosrun deck_landing campaign --scenario config/scenarios/landing_breeze_real.yaml --trials 12
include: landing_stationary_real.yaml
wind:
  steady_mps: [1.0, 0.0, 0.0]
