# Model files: a formulation-free model description and its YAML loader (validation/README.md).
# No Simbody, no Eigen, no natural-coordinate code: both formulations build from fsim_model.
find_package(yaml-cpp REQUIRED)

add_library(fsim_model STATIC
  ModelDescription.cpp
  ModelLoader.cpp
  Formulation.cpp)
target_include_directories(fsim_model PUBLIC ${PROJECT_SOURCE_DIR})
# yaml-cpp is an implementation detail: no public header includes it.
target_link_libraries(fsim_model PUBLIC fsim_muscle PRIVATE yaml-cpp)
fsim_warnings(fsim_model)
add_library(fsim::model ALIAS fsim_model)

# The two builders behind validation/Formulation.h, one folder each, independent of each other.
foreach(side simbody natural)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${side}/CMakeLists.txt)
    add_subdirectory(${side})
  endif()
endforeach()
