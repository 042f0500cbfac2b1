# Both formulations (label formulations): each against hand and closed-form values in its own
# folder, and here what they share.
add_subdirectory(simbody)
add_subdirectory(natural)

# The Simbody IDA frame builder's sparse moment arms against the plugin's calcMomentArm.
fsim_add_test(NAME test_ida_moment_arms LABEL formulations SOURCES test_ida_moment_arms.cpp
  LIBS fsim_formulation_simbody)
target_compile_definitions(test_ida_moment_arms PRIVATE FSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/model/models")
target_compile_options(test_ida_moment_arms PRIVATE -UNDEBUG)

# The IDA in both formulations: fast path vs the cold reference on arm6, solver options.
fsim_add_test(NAME test_ida_both_formulations LABEL formulations SOURCES test_ida_both_formulations.cpp
  LIBS fsim_formulations)
target_compile_definitions(test_ida_both_formulations PRIVATE FSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# analysis.reaction_penalty: read by the model layer, carried into the optimizer's options.
fsim_add_test(NAME test_reaction_penalty_loader LABEL formulations SOURCES test_reaction_penalty_loader.cpp
  LIBS fsim_formulation)

# A tendon slack length that leaves the fibre no length on the model's motion is refused.
fsim_add_test(NAME test_muscle_geometry_check LABEL formulations SOURCES test_muscle_geometry_check.cpp
  LIBS fsim_formulations)
target_compile_definitions(test_muscle_geometry_check PRIVATE FSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# bench/models/full_body.yaml loads and both formulations agree on its first IDA frames.
fsim_add_test(NAME test_full_body_model LABEL formulations SOURCES test_full_body_model.cpp
  LIBS fsim_formulations)
target_compile_definitions(test_full_body_model PRIVATE FSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# A custom joint standing for a revolute one gives the revolute joint's answers in Simbody.
fsim_add_test(NAME test_custom_elbow LABEL formulations SOURCES test_custom_elbow.cpp LIBS fsim_formulations)
target_compile_definitions(test_custom_elbow PRIVATE FSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# A conditional via point switched by the elbow angle, in both formulations, against hand geometry.
fsim_add_test(NAME test_conditional_points LABEL formulations SOURCES test_conditional_points.cpp
  LIBS fsim_formulations)

# Forward dynamics of the elbow in both formulations at the benchmark's accuracies.
fsim_add_test(NAME test_fda_both_formulations LABEL formulations SOURCES test_fda_both_formulations.cpp
  LIBS fsim_formulations)
target_compile_definitions(test_fda_both_formulations PRIVATE FSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Measured external loads (a force at a moving point, a couple) in both formulations' inverse
# dynamics: closed forms, gravity cancelled, virtual power, the formulations agreeing.
fsim_add_test(NAME test_external_loads LABEL formulations SOURCES test_external_loads.cpp
  LIBS fsim_formulations)
target_compile_definitions(test_external_loads PRIVATE FSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# OpenSim's static-optimization conventions in both formulations: the one-muscle closed form
# without the passive force, the muscle controls as bounds, frames at given times.
fsim_add_test(NAME test_opensim_so LABEL formulations SOURCES test_opensim_so.cpp
  LIBS fsim_formulations)
target_compile_definitions(test_opensim_so PRIVATE FSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Coordinate actuators (reserves) in both formulations: the muscle/reserve split of the KKT closed
# form, the reserve at its control bound, an actuated driver bounded by its eps.
fsim_add_test(NAME test_reserves LABEL formulations SOURCES test_reserves.cpp LIBS fsim_formulations)
target_compile_definitions(test_reserves PRIVATE FSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
