# Formulation-free static optimizer (paper Sec. 2.4): one Ipopt TNLP per frame, linear equalities,
# bounds, separable convex cost. Depends on the muscle-physics library only (no Simbody, no
# natural coordinates).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# KLU (SuiteSparse, Debian libsuitesparse-dev; no CMake or pkg-config file there): the sparse LU
# of the active-set KKT systems (KktPolisher.h).
find_path(KLU_INCLUDE_DIR suitesparse/klu.h REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)

add_library(fsim_ida STATIC
  StaticOptimizer.cpp
  LeastResidual.cpp
  ProblemStructure.cpp
  FrameTnlp.cpp
  KktPolisher.cpp
  KktBorders.cpp
  FatigueLoop.cpp)
target_include_directories(fsim_ida PUBLIC ${FSIM_LAYER_INCLUDES})
target_link_libraries(fsim_ida PUBLIC fsim_muscle PkgConfig::IPOPT Eigen3::Eigen)
target_include_directories(fsim_ida SYSTEM PRIVATE ${KLU_INCLUDE_DIR})
target_link_libraries(fsim_ida PRIVATE ${KLU_LIBRARY})
fsim_warnings(fsim_ida)
add_library(fsim::ida ALIAS fsim_ida)
fsim_install_layer(fsim_ida ida)
