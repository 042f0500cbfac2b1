# The model layer: a formulation-free model description and its YAML reader (model/README.md), and
# the bundled models (model/models/). No Simbody, no Eigen, no natural-coordinate code: both
# formulations build from fsim_model. The reader's files (model/reader/) map one section of the
# file each onto the description; ModelLoader.cpp calls them in order.
find_package(yaml-cpp REQUIRED)

add_library(fsim_model STATIC
  ModelDescription.cpp
  ModelLoader.cpp
  reader/YamlSupport.cpp
  reader/YamlValues.cpp
  reader/Reader.cpp
  reader/ReadAnalysis.cpp
  reader/ReadBodies.cpp
  reader/ReadJoints.cpp
  reader/ReadCustomJoints.cpp
  reader/JointGraphBuilder.cpp
  reader/ReadTimeFunction.cpp
  reader/ReadWraps.cpp
  reader/ReadMuscles.cpp
  reader/ReadDrivers.cpp
  reader/ReadLoads.cpp
  reader/ReadActuators.cpp
  reader/Checks.cpp)
target_include_directories(fsim_model PUBLIC ${FSIM_LAYER_INCLUDES})
# yaml-cpp is an implementation detail: no public header includes it (only model/reader/ does).
target_link_libraries(fsim_model PUBLIC fsim_core fsim_muscle PRIVATE yaml-cpp)
fsim_warnings(fsim_model)
add_library(fsim::model ALIAS fsim_model)
fsim_install_layer(fsim_model model)
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fatiguesim/models)
