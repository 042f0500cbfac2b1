# Model-file loader tests (label validation). They need only fsim_model (no Simbody, no Eigen).
if(TARGET fsim_model)
  fsim_add_test(NAME test_model_loader LABEL validation
    SOURCES test_model_loader.cpp test_time_function.cpp test_model_geometry.cpp test_reaction_penalty_loader.cpp
    LIBS fsim::model)
  target_compile_definitions(test_model_loader PRIVATE
    FSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/validation/models")
endif()

fsim_add_test(NAME test_result_table LABEL validation SOURCES test_result_table.cpp LIBS fsim::model)
