# A 16-case grid over the heavy elbow (examples/elbow/elbow.yaml) for the interrupt-and-resume test:
# the corners of the bundled 50-case study (hand loads 130 to 175 N, fatigue rates F 0.012 to 0.028)
# on a 4 x 4 grid, so the physics across the table is checked over the same range in a third of the
# cases.
model: ../../../examples/elbow/elbow.yaml
formulation: natural
frame_rate: 25
max_time: 300
parameters:
  - path: loads[hand_load].force[1]
    range: {from: -130, to: -175, step: -15}
  - path: muscles[elbow_flexors].fatigue.F
    values: [0.012, 0.018, 0.024, 0.028]
