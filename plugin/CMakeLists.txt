# Simbody plugin (issue 3): a ForceSubsystem of Hill-type muscles on via-point paths whose
# maximum contractile force is scaled by three-compartment fatigue held as Simbody discrete state.
# Never includes natural-coordinate code (DESIGN.md layers).
find_package(Simbody REQUIRED)

add_library(fsim_plugin STATIC
  MusclePath.cpp
  FatigueMuscleSubsystem.cpp)
target_include_directories(fsim_plugin PUBLIC ${PROJECT_SOURCE_DIR} ${Simbody_INCLUDE_DIR})
target_link_libraries(fsim_plugin PUBLIC fsim_muscle SimTKsimbody)
# NOTES.md: nothing that includes Simbody may see NDEBUG (the root CMakeLists already strips it
# from the optimised configurations; -UNDEBUG keeps this target safe whatever the flags).
target_compile_options(fsim_plugin PUBLIC -UNDEBUG)
fsim_warnings(fsim_plugin)
add_library(fsim::plugin ALIAS fsim_plugin)
