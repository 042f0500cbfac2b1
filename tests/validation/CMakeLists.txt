# The validation suite (validation/, label validation): its machinery with stand-in formulations,
# the bundled suite with both real formulations, and `fatiguesim validate` end to end.
fsim_add_test(NAME test_validation_suite LABEL validation TIMEOUT 400
  SOURCES test_validation_suite.cpp test_simbody_alone.cpp
  LIBS fsim_validation fsim_muscle nlohmann_json::nlohmann_json fmt::fmt)
target_include_directories(test_validation_suite PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(test_validation_suite fatiguesim)
# Reports written by the tests (kept for inspection; never in the source tree).
target_compile_definitions(test_validation_suite PRIVATE
  FSIM_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output"
  FSIM_TOOL="$<TARGET_FILE:fatiguesim>")
