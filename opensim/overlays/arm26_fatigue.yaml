# arm26.osim with fatigue, a motion and a hand load: the OpenSim model supplies the bodies, joints
# and the six muscles (opensim/README.md, "Overlay files"); this file adds what an .osim lacks.
# Run: fatiguesim inspect opensim/overlays/arm26_fatigue.yaml
#      fatiguesim ida opensim/overlays/arm26_fatigue.yaml --duration 2
name: arm26_fatigue
description: arm26 (OpenSim) lifting a 20 N hand load through 60..120 deg of elbow flexion.
osim: ../models/arm26/arm26.osim
# arm26's wrap objects are used as written (drop_wraps: true would run the paths straight)
fatigue: {preset: elbow}          # every muscle: Frey-Law et al. (2012) elbow rates
initial_state: {MA: 0, MR: 1, MF: 0}
muscles:
  BRA: {fatigue: {preset: paper}} # the paper's Table 1 rates for the brachialis

drivers:
  - joint: r_shoulder
    angle: {type: constant, value_deg: 0}
    bounded_effort: false         # the shoulder is held by a free torque
  - joint: r_elbow
    angle: {type: sinusoid, mean_deg: 90, amplitude_deg: 30, frequency: 0.25, phase_deg: 0}
    bounded_effort: true          # the muscles must produce the elbow motion
    eps: 0.001                    # N m

loads:
  - name: hand_load
    body: r_ulna_radius_hand
    point: [0, -0.30, 0]          # m, 30 cm below the elbow in the forearm frame
    force: [0, -20, 0]            # N, pointing down
    expressed_in: ground

analysis:
  start_time: 0
  end_time: 4
  frame_rate: 25
