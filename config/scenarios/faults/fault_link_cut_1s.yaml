# Transient: the drone-ground link cut both ways for 1 s in the descent over the H.
include: base.yaml
faults:
  link_cuts: [{start_s: 14.0, duration_s: 1.0}]
