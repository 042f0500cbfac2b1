# The lowest layer: the vocabulary every other layer shares (time functions, joint types, small
# vectors and matrices). Plain C++17: no project header, no third-party library.
add_library(fsim_core STATIC
  TimeFunction.cpp
  PiecewisePolynomial.cpp
  JointType.cpp
  CoordinateFunction.cpp)
target_include_directories(fsim_core PUBLIC ${FSIM_LAYER_INCLUDES})
fsim_warnings(fsim_core)
add_library(fsim::core ALIAS fsim_core)
fsim_install_layer(fsim_core core)
