# gait2354 (OpenSim subject01.osim) as a skeleton in the Simbody formulation: the .osim supplies the
# bodies and the custom joints (the pelvis's three rotations and three translations, the knees whose
# centre moves along SimmSplines of the knee angle); the muscles are left out (their conditional and
# moving path points are not in this mapping), and every one of the 23 coordinates follows a sinusoid,
# so inverse dynamics is defined. `fatiguesim validate` checks it against references of its own
# (validation/README.md: a model only the Simbody formulation expresses).
# Run: fatiguesim inspect opensim/overlays/gait2354_skeleton.yaml
name: gait2354_skeleton
description: gait2354's skeleton (custom joints with spline knees), every coordinate driven.
osim: ../models/gait2354/subject01.osim
drop_muscles: true

drivers:
  - {joint: ground_pelvis, coordinate: pelvis_tilt, bounded_effort: false, angle: {type: sinusoid, mean_deg: -5, amplitude_deg: 10, frequency: 0.5, phase_deg: 0}}
  - {joint: ground_pelvis, coordinate: pelvis_list, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 5, frequency: 0.75, phase_deg: 37}}
  - {joint: ground_pelvis, coordinate: pelvis_rotation, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 8, frequency: 1, phase_deg: 74}}
  - {joint: ground_pelvis, coordinate: pelvis_tx, bounded_effort: false, angle: {type: sinusoid, mean: 0.3, amplitude: 0.4, frequency: 1.25, phase_deg: 111}}
  - {joint: ground_pelvis, coordinate: pelvis_ty, bounded_effort: false, angle: {type: sinusoid, mean: 0.93, amplitude: 0.03, frequency: 0.5, phase_deg: 148}}
  - {joint: ground_pelvis, coordinate: pelvis_tz, bounded_effort: false, angle: {type: sinusoid, mean: 0, amplitude: 0.02, frequency: 0.75, phase_deg: 185}}
  - {joint: hip_r, coordinate: hip_flexion_r, bounded_effort: false, angle: {type: sinusoid, mean_deg: 10, amplitude_deg: 30, frequency: 1, phase_deg: 222}}
  - {joint: hip_r, coordinate: hip_adduction_r, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 8, frequency: 1.25, phase_deg: 259}}
  - {joint: hip_r, coordinate: hip_rotation_r, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 8, frequency: 0.5, phase_deg: 296}}
  - {joint: knee_r, coordinate: knee_angle_r, bounded_effort: false, angle: {type: sinusoid, mean_deg: -40, amplitude_deg: 35, frequency: 0.75, phase_deg: 333}}
  - {joint: ankle_r, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 15, frequency: 1, phase_deg: 10}}
  - {joint: subtalar_r, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 8, frequency: 1.25, phase_deg: 47}}
  - {joint: mtp_r, bounded_effort: false, angle: {type: constant, value_deg: 0}}  # its .osim range is [0, 0]
  - {joint: hip_l, coordinate: hip_flexion_l, bounded_effort: false, angle: {type: sinusoid, mean_deg: 10, amplitude_deg: 30, frequency: 0.75, phase_deg: 121}}
  - {joint: hip_l, coordinate: hip_adduction_l, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 8, frequency: 1, phase_deg: 158}}
  - {joint: hip_l, coordinate: hip_rotation_l, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 8, frequency: 1.25, phase_deg: 195}}
  - {joint: knee_l, coordinate: knee_angle_l, bounded_effort: false, angle: {type: sinusoid, mean_deg: -40, amplitude_deg: 35, frequency: 0.5, phase_deg: 232}}
  - {joint: ankle_l, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 15, frequency: 0.75, phase_deg: 269}}
  - {joint: subtalar_l, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 8, frequency: 1, phase_deg: 306}}
  - {joint: mtp_l, bounded_effort: false, angle: {type: constant, value_deg: 0}}  # its .osim range is [0, 0]
  - {joint: back, coordinate: lumbar_extension, bounded_effort: false, angle: {type: sinusoid, mean_deg: -5, amplitude_deg: 8, frequency: 0.5, phase_deg: 20}}
  - {joint: back, coordinate: lumbar_bending, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 5, frequency: 0.75, phase_deg: 57}}
  - {joint: back, coordinate: lumbar_rotation, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 5, frequency: 1, phase_deg: 94}}

analysis:
  start_time: 0
  end_time: 2
  formulation: simbody
