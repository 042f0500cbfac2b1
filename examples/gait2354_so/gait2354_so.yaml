# gait2354 (OpenSim subject01.osim, 54 muscles) walking with its ground reactions, solved with
# OpenSim's static-optimization conventions and the pelvis residuals and joint reserves of
# gait2354_so_actuators.xml, over OpenSim's window of the trial (0.5 to 1.6 s; the coordinates
# low-passed at 6 Hz as OpenSim's setup says). Simbody formulation: the natural one refuses the
# custom joints.
# Run: fatiguesim ida examples/gait2354_so/gait2354_so.yaml --out results/gait2354_so
name: gait2354_so
description: gait2354 walking (subject01_walk1) with its GRF, OpenSim-style static optimization with residuals and reserves.
osim: ../../opensim/models/gait2354/subject01.osim
motion: {file: ../../tests/motion/data/gait2354/subject01_walk1_ik.mot, lowpass_hz: 6}
external_loads: {file: ../../tests/motion/data/gait2354/subject01_walk1_grf.xml}
static_optimization: {opensim: true, actuators: gait2354_so_actuators.xml}

analysis:
  start_time: 0.5
  end_time: 1.6
  formulation: simbody
