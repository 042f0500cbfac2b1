# Natural-coordinate multibody formulation (paper Sec. 2.1-2.3). Eigen only; never Simbody. Time
# functions, joint types and small vectors come from core/.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(fsim_natural_coords STATIC
  Inertia.cpp
  Model.cpp
  Data.cpp
  LinearAlgebra.cpp
  Constraints.cpp
  Forces.cpp
  PathWrapping.cpp
  Kinematics.cpp
  InverseDynamics.cpp
  JointSpace.cpp
  ForwardDynamics.cpp)
target_include_directories(fsim_natural_coords PUBLIC ${FSIM_LAYER_INCLUDES})
target_link_libraries(fsim_natural_coords PUBLIC fsim_core fsim_muscle fsim_wrap Eigen3::Eigen)
fsim_warnings(fsim_natural_coords)
add_library(fsim::natural_coords ALIAS fsim_natural_coords)
fsim_install_layer(fsim_natural_coords natural_coords)
