# Transient: the led_detector nodelet killed in the approach and respawned 1 s later, with none of
# its state.
include: base.yaml
faults:
  node_restarts: [{node: led_detector, at_s: 6.0, down_s: 1.0}]
