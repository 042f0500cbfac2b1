# The Simbody formulation (formulations/simbody) against hand and closed-form values.
fsim_add_test(NAME test_validation_simbody LABEL formulations TIMEOUT 300
  SOURCES test_simbody_kinematics.cpp test_simbody_dynamics.cpp test_simbody_ida.cpp test_simbody_rkf_stepper.cpp
          test_simbody_fold.cpp
  LIBS fsim_formulation_simbody)
target_compile_definitions(test_validation_simbody PRIVATE FSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/model/models")
target_compile_options(test_validation_simbody PRIVATE -UNDEBUG)
