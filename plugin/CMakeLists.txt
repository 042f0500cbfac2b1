# Simbody plugin: a ForceSubsystem of Hill-type muscles on via-point paths whose
# maximum contractile force is scaled by three-compartment fatigue held as Simbody discrete state.
# Never includes natural-coordinate code.
find_package(Simbody REQUIRED)

add_library(fsim_plugin STATIC
  MusclePath.cpp
  MuscleWrapping.cpp
  FatigueCoupling.cpp
  FatigueMuscleSubsystem.cpp
  FatigueMuscleSubsystemGuts.cpp)
target_include_directories(fsim_plugin PUBLIC ${FSIM_LAYER_INCLUDES})
target_link_libraries(fsim_plugin PUBLIC fsim_muscle fsim_wrap SimTKsimbody)
# Nothing that includes Simbody may see NDEBUG (Debian's Simbody was built without it): -UNDEBUG is a
# usage requirement, so a consumer built in CMake's Release mode (-DNDEBUG) is safe too.
target_compile_options(fsim_plugin PUBLIC -UNDEBUG)
fsim_warnings(fsim_plugin)
add_library(fsim::plugin ALIAS fsim_plugin)
fsim_install_layer(fsim_plugin plugin)
