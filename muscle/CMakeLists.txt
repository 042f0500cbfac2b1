# Muscle physics: Hill curves, the Xia fatigue model and parameter types. No Simbody, no Eigen.
add_library(fsim_muscle STATIC
  HillCurves.cpp
  HillMuscle.cpp
  FatigueModel.cpp
  FatiguePresets.cpp)
target_include_directories(fsim_muscle PUBLIC ${PROJECT_SOURCE_DIR})
fsim_warnings(fsim_muscle)
add_library(fsim::muscle ALIAS fsim_muscle)
