# Simbody formulation (validation/simbody) against hand/closed-form values (label validation).
if(TARGET fsim_validation_simbody)
  fsim_add_test(NAME test_validation_simbody LABEL validation TIMEOUT 300
    SOURCES test_simbody_kinematics.cpp test_simbody_dynamics.cpp test_simbody_ida.cpp
    LIBS fsim_validation_simbody)
  target_compile_definitions(test_validation_simbody PRIVATE
    FSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/validation/models")
  target_compile_options(test_validation_simbody PRIVATE -UNDEBUG)
endif()
