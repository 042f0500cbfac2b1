# arm26 (OpenSim) lifting a hand load, its measured 1 s lift repeated until the muscles can no longer
# perform it. Run: fatiguesim ida examples/arm26_repeat/arm26_repeat.yaml --out results/arm26_repeat
name: arm26_repeat
description: arm26 repeating OpenSim's 1 s inverse-kinematics lift (elbow 1 to 90 deg) with a 50 N hand load until failure.
osim: ../../opensim/models/arm26/arm26.osim
drop_wraps: true                  # the description has no wrap objects: the paths run straight
fatigue: {preset: elbow}          # every muscle: Frey-Law et al. (2012) elbow rates
initial_state: {MA: 0, MR: 1, MF: 0}
muscles:
  BRA: {fatigue: {preset: paper}} # the paper's Table 1 rates for the brachialis

motion:
  file: arm26_InverseKinematics.mot   # OpenSim's arm26 IK trial (provenance: README.md)
  lowpass_hz: 6                       # as OpenSim's inverse-dynamics setup for this trial
  ignore_unmatched_columns: true      # the file's 9 marker columns
  repeat: true                        # repeat the lift until the static optimization fails
  blend_s: 0.5                        # each repetition's first 0.5 s also returns the arm from the last one's end

drivers:
  - joint: r_shoulder
    angle: {type: constant, value_deg: 0}   # replaced by the motion's column
    bounded_effort: false         # the shoulder is held by a free torque
  - joint: r_elbow
    angle: {type: constant, value_deg: 45}  # replaced by the motion's column
    bounded_effort: true          # the muscles must produce the elbow motion
    eps: 0.001                    # N m

loads:
  - name: hand_load
    body: r_ulna_radius_hand
    point: [0, -0.30, 0]          # m, 30 cm below the elbow in the forearm frame
    force: [0, -50, 0]            # N, pointing down
    expressed_in: ground

analysis:
  start_time: 0
  end_time: 1
  frame_rate: 60
