# Model-file loader tests (label validation). They need only fsim_model (no Simbody, no Eigen).
if(TARGET fsim_model)
  fsim_add_test(NAME test_model_loader LABEL validation
    SOURCES test_model_loader.cpp test_time_function.cpp test_model_geometry.cpp test_reaction_penalty_loader.cpp
    LIBS fsim::model)
  target_compile_definitions(test_model_loader PRIVATE
    FSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/validation/models")
endif()

fsim_add_test(NAME test_result_table LABEL validation SOURCES test_result_table.cpp LIBS fsim::model)

# The Simbody IDA frame builder's sparse moment arms against the plugin's calcMomentArm (issue 8).
if(TARGET fsim_validation_simbody)
  fsim_add_test(NAME test_ida_moment_arms LABEL validation SOURCES test_ida_moment_arms.cpp
    LIBS fsim_validation_simbody)
  target_compile_definitions(test_ida_moment_arms PRIVATE
    FSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/validation/models")
  target_compile_options(test_ida_moment_arms PRIVATE -UNDEBUG)
endif()

# The IDA in both formulations: fast path vs the cold reference on arm6, solver options (issue 8).
if(TARGET fsim_formulations)
  fsim_add_test(NAME test_ida_both_formulations LABEL validation SOURCES test_ida_both_formulations.cpp
    LIBS fsim_formulations)
  target_compile_definitions(test_ida_both_formulations PRIVATE FSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
