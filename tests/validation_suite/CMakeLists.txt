# The validation suite (validation/suite/, label validation): its machinery with stand-in
# formulations always; the bundled suite with both real formulations when this build has both.
if(TARGET fsim_validation_suite)
  fsim_add_test(NAME test_validation_suite LABEL validation TIMEOUT 400
    SOURCES test_validation_suite.cpp
    LIBS fsim_validation_suite fsim_muscle nlohmann_json::nlohmann_json)
  target_include_directories(test_validation_suite PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Reports written by the tests (kept for inspection; never in the source tree).
  target_compile_definitions(test_validation_suite PRIVATE
    FSIM_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  if(TARGET fsim_validate_dev)
    add_dependencies(test_validation_suite fsim_validate_dev)
    target_compile_definitions(test_validation_suite PRIVATE FSIM_VALIDATE_DEV="$<TARGET_FILE:fsim_validate_dev>")
  endif()
  if(TARGET fsim_validation_simbody AND TARGET fsim_validation_natural)
    target_compile_definitions(test_validation_suite PRIVATE FSIM_HAVE_BOTH_FORMULATIONS=1)
  endif()
endif()
