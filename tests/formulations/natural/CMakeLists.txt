# The natural-coordinate formulation (formulations/natural) against hand and closed-form values.
fsim_add_test(NAME test_validation_natural LABEL formulations
  SOURCES test_natural_kinematics.cpp test_natural_dynamics.cpp test_natural_ida.cpp
  LIBS fsim_formulation_natural)
target_compile_definitions(test_validation_natural PRIVATE FSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/model/models")

# The joint-load penalty (analysis.reaction_penalty); fsim_formulations also brings the Simbody
# formulation, whose refusal of the penalty is checked.
fsim_add_test(NAME test_reaction_penalty LABEL formulations SOURCES test_reaction_penalty.cpp LIBS fsim_formulations)
target_compile_definitions(test_reaction_penalty PRIVATE FSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/model/models")

# The joint-space form of the natural IDA against the full form (IdaOptions::eliminateReactions).
fsim_add_test(NAME test_natural_joint_space_ida LABEL formulations SOURCES test_joint_space_ida.cpp
  LIBS fsim_formulations)
target_compile_definitions(test_natural_joint_space_ida PRIVATE FSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
