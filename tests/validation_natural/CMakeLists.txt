# Natural-coordinate Formulation (validation/natural) against hand and closed-form values.
if(TARGET fsim_validation_natural)
  fsim_add_test(NAME test_validation_natural LABEL validation
    SOURCES test_natural_kinematics.cpp test_natural_dynamics.cpp test_natural_ida.cpp
    LIBS fsim_validation_natural)
  target_compile_definitions(test_validation_natural PRIVATE
    FSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/validation/models")
endif()
# The joint-load penalty (analysis.reaction_penalty); fsim_formulations also brings the Simbody
# formulation, whose refusal of the penalty is checked when it is built.
if(TARGET fsim_validation_natural AND TARGET fsim_formulations)
  fsim_add_test(NAME test_reaction_penalty LABEL validation SOURCES test_reaction_penalty.cpp LIBS fsim_formulations)
  target_compile_definitions(test_reaction_penalty PRIVATE FSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/validation/models")
endif()
