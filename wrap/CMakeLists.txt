# Wrapping surfaces for muscle paths (cylinder, sphere, ellipsoid) and OpenSim's PathWrap rules.
# Formulation-free: depends on Eigen only, so both formulations (the plugin and natural_coords) share
# it as path geometry; installed as FatigueSim::wrap, which they bring.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(fsim_wrap STATIC WrapSurface.cpp WrapEllipsoid.cpp WrapPath.cpp)
target_include_directories(fsim_wrap PUBLIC ${FSIM_LAYER_INCLUDES})
target_link_libraries(fsim_wrap PUBLIC Eigen3::Eigen)
fsim_warnings(fsim_wrap)
add_library(fsim::wrap ALIAS fsim_wrap)
fsim_install_layer(fsim_wrap wrap)
