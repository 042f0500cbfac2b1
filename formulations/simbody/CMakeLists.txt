# Simbody side of formulations/Formulation.h: a model description -> a Simbody MultibodySystem with
# the plugin's muscles (SimbodyBuilder), and the Formulation methods on it (kinematics, forward
# dynamics, inverse dynamics, static-optimization IDA in joint space).
# Never includes natural-coordinate code (cmake/layers.txt).
find_package(Simbody REQUIRED)

add_library(fsim_formulation_simbody STATIC
  SimbodyBuilder.cpp
  AppliedForces.cpp
  FunctionMobilizers.cpp
  SimbodyFormulation.cpp
  RkfStepper.cpp
  SimbodyIda.cpp
  IdaMomentArms.cpp
  IdaReactions.cpp)
target_include_directories(fsim_formulation_simbody PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsim_formulation_simbody PUBLIC fsim_formulation fsim_plugin fsim_ida SimTKsimbody)
# docs/simbody-traps.md: nothing that includes Simbody may see NDEBUG.
target_compile_options(fsim_formulation_simbody PRIVATE -UNDEBUG)
fsim_warnings(fsim_formulation_simbody)
add_library(fsim::formulation_simbody ALIAS fsim_formulation_simbody)
