# Transient: the mission nodelet killed in the descent over the H and respawned 1 s later, with none of
# its state.
include: base.yaml
faults:
  node_restarts: [{node: mission, at_s: 14.0, down_s: 1.0}]
