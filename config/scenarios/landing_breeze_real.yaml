# landing_stationary_real in a steady 1 m/s breeze from the west (the wind blows toward the east):
# without the velocity hold the drone is carried off while it climbs and searches, and never lands.
# Not one of the paper's experiments; test/closed_loop/landing_breeze.test flies it once with the
# hold on (the default), and (from the repository's root)
#   rosrun deck_landing campaign --scenario config/scenarios/landing_breeze_real.yaml --trials 12
# measures it (--trial-args "velocity_hold:=false": without the hold).
include: landing_stationary_real.yaml
wind:
  steady_mps: [1.0, 0.0, 0.0]
