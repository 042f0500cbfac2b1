# The cross-formulation validation suite and its report: `fatiguesim validate` (issue 5).
# Formulation-free itself: it reaches both formulations through validation/Formulation.h.
add_library(fsim_validation_suite STATIC ValidationSuite.cpp Report.cpp ValidateCommand.cpp)
target_include_directories(fsim_validation_suite PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsim_validation_suite
  PUBLIC fsim_formulations fsim_model fsim_cli_support
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt CLI11::CLI11)
target_compile_definitions(fsim_validation_suite PRIVATE
  FSIM_BUNDLED_MODELS_DIR="${PROJECT_SOURCE_DIR}/validation/models")
fsim_warnings(fsim_validation_suite)

# The validate subcommand alone, for developing the suite (the lead links the library into
# fatiguesim and registers addValidateCommand in cli/main.cpp).
add_executable(fsim_validate_dev dev_main.cpp)
target_link_libraries(fsim_validate_dev PRIVATE fsim_validation_suite CLI11::CLI11)
fsim_warnings(fsim_validate_dev)
