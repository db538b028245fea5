# Transient: the clock (/clock and every stamp) steps backward by 2 s in the descent over the H.
include: base.yaml
faults:
  clock_jumps: [{at_s: 14.0, jump_s: -2.0}]
