# A deck under way at 1 m/s (issue #15): deck_underway.yaml with the deck twice as fast, a brisk
# walk. The drone, at rest 1.8 m behind it, loses it from the front camera within a second or two
# and catches it only by pursuing it (docs/control-and-mission.md, "The deck under way"). Not one of
# the paper's experiments.
include: deck_underway.yaml
deck:
  ship:
    forward_speed_mps: 1.0
