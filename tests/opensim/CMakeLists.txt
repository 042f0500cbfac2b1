# The .osim reader (label opensim): the bundled OpenSim models, the two layouts, refused files,
# OpenSim's functions, the kinematics and moment arms, the mapping into the model description.
fsim_add_test(NAME test_opensim LABEL opensim
  SOURCES test_osim_functions.cpp test_osim_reader.cpp test_osim_errors.cpp test_osim_kinematics.cpp test_osim_to_description.cpp
           test_osim_overlay.cpp test_osim_actuators.cpp
  LIBS fsim::opensim)
target_compile_definitions(test_opensim PRIVATE
  FSIM_OSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/opensim/models"
  FSIM_OSIM_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FSIM_MODEL_FILES_DIR="${PROJECT_SOURCE_DIR}/model/models")
# `fatiguesim inspect` on the bundled models and on a corrupted copy (runs the built tool).
fsim_add_test(NAME test_opensim_inspect LABEL opensim SOURCES test_inspect_command.cpp
              LIBS fsim::opensim nlohmann_json::nlohmann_json)
add_dependencies(test_opensim_inspect fatiguesim)
