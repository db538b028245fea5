# A deck out of sight (issue #15): the drone starts 5-8 m from the platform with any heading, beyond
# what the front camera sees from the search's ceiling (about 3 m ahead), so that only the area
# search's spiral finds it. The drone starts on the floor; the mission takes off and climbs.
seed: 1
initial:
  position_m: [0.0, -6.5, 0.0]
  position_spread_m: [1.0, 1.5, 0.0]  # 5.0-8.1 m from the platform
  yaw_rad: 0.0
  yaw_spread_rad: 3.141592653589793
  flying: false
deck:
  model: stationary

include: ../envelopes/paper_lab.yaml
