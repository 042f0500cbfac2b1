# The OpenSim .osim reader (3.x and 4.x layouts) into OsimModel, with pugixml from Debian.
# OsimKinematics follows the model's tree and muscle paths (wrap/) at a pose, for inspecting an import;
# OsimToDescription carries what the model description can express into it (through model/'s loader);
# OsimOverlay reads a model file that adds fatigue, drivers, loads and analysis to an .osim (yaml-cpp).
find_package(pugixml REQUIRED)
find_package(yaml-cpp REQUIRED)
add_library(fsim_opensim STATIC OsimFunction.cpp OsimModel.cpp OsimXml.cpp OsimReader.cpp OsimReaderForces.cpp
                         OsimKinematics.cpp OsimToDescription.cpp OsimOverlay.cpp AnyModelFile.cpp
                         OsimForceSet.cpp)
target_include_directories(fsim_opensim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsim_opensim PUBLIC fsim::wrap fsim_model PRIVATE pugixml::pugixml yaml-cpp)
fsim_warnings(fsim_opensim)
add_library(fsim::opensim ALIAS fsim_opensim)
