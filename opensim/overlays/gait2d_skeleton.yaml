# 2D_gait (OpenSim 4.x, 2D_gait.osim) as a skeleton in the Simbody formulation: the .osim supplies the
# bodies, the planar pelvis (a rotation and two translations) and the pin joints; the muscles are
# left out (their conditional path points are not in this mapping), and all ten coordinates follow
# sinusoids, so inverse dynamics is defined. `fatiguesim validate` checks it against references of its
# own (validation/README.md: a model only the Simbody formulation expresses).
# Run: fatiguesim inspect opensim/overlays/gait2d_skeleton.yaml
name: gait2d_skeleton
description: 2D_gait's skeleton (planar pelvis), every coordinate driven.
osim: ../models/gait2d/2D_gait.osim
drop_muscles: true

drivers:
  - {joint: groundPelvis, coordinate: pelvis_tilt, bounded_effort: false, angle: {type: sinusoid, mean_deg: -5, amplitude_deg: 10, frequency: 0.5, phase_deg: 0}}
  - {joint: groundPelvis, coordinate: pelvis_tx, bounded_effort: false, angle: {type: sinusoid, mean: 0.3, amplitude: 0.4, frequency: 0.75, phase_deg: 37}}
  - {joint: groundPelvis, coordinate: pelvis_ty, bounded_effort: false, angle: {type: sinusoid, mean: 0.95, amplitude: 0.03, frequency: 1, phase_deg: 74}}
  - {joint: hip_l, bounded_effort: false, angle: {type: sinusoid, mean_deg: 10, amplitude_deg: 30, frequency: 1.25, phase_deg: 111}}
  - {joint: knee_l, bounded_effort: false, angle: {type: sinusoid, mean_deg: -40, amplitude_deg: 35, frequency: 0.5, phase_deg: 148}}
  - {joint: ankle_l, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 15, frequency: 0.75, phase_deg: 185}}
  - {joint: hip_r, bounded_effort: false, angle: {type: sinusoid, mean_deg: 10, amplitude_deg: 30, frequency: 1, phase_deg: 222}}
  - {joint: knee_r, bounded_effort: false, angle: {type: sinusoid, mean_deg: -40, amplitude_deg: 35, frequency: 1.25, phase_deg: 259}}
  - {joint: ankle_r, bounded_effort: false, angle: {type: sinusoid, mean_deg: 0, amplitude_deg: 15, frequency: 0.5, phase_deg: 296}}
  - {joint: lumbar, bounded_effort: false, angle: {type: sinusoid, mean_deg: -5, amplitude_deg: 8, frequency: 0.75, phase_deg: 333}}

analysis:
  start_time: 0
  end_time: 2
  formulation: simbody
