# What the tool's layer joins (label cli): an imported OpenSim model carried into both formulations.
# arm26 mapped into the model description, in both formulations, against the .osim's own kinematics.
fsim_add_test(NAME test_osim_in_formulations LABEL cli SOURCES test_osim_in_formulations.cpp
  LIBS fsim::opensim fsim_formulations)
target_compile_definitions(test_osim_in_formulations PRIVATE FSIM_OSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/opensim/models"
  FSIM_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
# `fatiguesim ida` on the arm26 overlay in each formulation (runs the built tool).
fsim_add_test(NAME test_osim_overlay_ida LABEL cli SOURCES test_osim_overlay_ida.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_osim_overlay_ida fatiguesim)
# `fatiguesim id` and `--motion` (runs the built tool): arm26 against OpenSim's inverse dynamics.
fsim_add_test(NAME test_motion_id LABEL cli SOURCES test_motion_id.cpp)
add_dependencies(test_motion_id fatiguesim)
# `fatiguesim ida --repeat` (runs the built tool): arm26's trial repeated until failure.
fsim_add_test(NAME test_motion_repeat LABEL cli SOURCES test_motion_repeat.cpp
  LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_motion_repeat fatiguesim)
# `fatiguesim id --external-loads` (runs the built tool): gait2354's trial with and without its
# ground reactions, arm26 with a hand load in both formulations, bad load files.
fsim_add_test(NAME test_external_loads_id LABEL cli SOURCES test_external_loads_id.cpp)
add_dependencies(test_external_loads_id fatiguesim)
# `fatiguesim ida --opensim-so` (runs the built tool): arm26's trial in both formulations, the
# results' columns, frames at the motion's time stamps, the passive force left out.
fsim_add_test(NAME test_opensim_so_ida LABEL cli SOURCES test_opensim_so_ida.cpp)
add_dependencies(test_opensim_so_ida fatiguesim)
# gait2354 with its ground reactions, residuals and reserves (examples/gait2354_so/gait2354_so_actuators.xml):
# infeasible without them; with them every frame solved, the equations of motion balanced by
# independently computed terms, the vertical residual well below body weight.
fsim_add_test(NAME test_gait2354_reserves LABEL cli SOURCES test_gait2354_reserves.cpp
  LIBS fsim::opensim fsim_formulations fsim_motion)
target_compile_definitions(test_gait2354_reserves PRIVATE FSIM_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
# `fatiguesim ida` with actuators (runs the built tool): arm26 --reserves in both formulations, the
# actuator columns and summary figures, bad force-set files, the gait2354 overlay's window.
fsim_add_test(NAME test_reserves_ida LABEL cli SOURCES test_reserves_ida.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(test_reserves_ida fatiguesim)
