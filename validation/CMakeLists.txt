# Model files: a formulation-free model description and its YAML loader (validation/README.md).
# No Simbody, no Eigen, no natural-coordinate code: both formulations build from fsim_model.
find_package(yaml-cpp REQUIRED)

add_library(fsim_model STATIC
  ModelDescription.cpp
  ModelLoader.cpp
  Formulation.cpp
  ResultTable.cpp)
target_include_directories(fsim_model PUBLIC ${PROJECT_SOURCE_DIR})
# yaml-cpp is an implementation detail: no public header includes it.
target_link_libraries(fsim_model PUBLIC fsim_muscle PRIVATE yaml-cpp)
fsim_warnings(fsim_model)
add_library(fsim::model ALIAS fsim_model)

# The two builders behind validation/Formulation.h, one folder each, independent of each other.
foreach(side simbody natural)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${side}/CMakeLists.txt AND NOT "validation_${side}" IN_LIST FSIM_SKIP_LAYERS)
    add_subdirectory(${side})
  endif()
endforeach()

# Formulation by name, over whichever builders exist (FormulationFactory.h).
add_library(fsim_formulations STATIC FormulationFactory.cpp)
target_link_libraries(fsim_formulations PUBLIC fsim_model)
fsim_warnings(fsim_formulations)
if(TARGET fsim_validation_natural)
  target_link_libraries(fsim_formulations PUBLIC fsim_validation_natural)
  target_compile_definitions(fsim_formulations PRIVATE FSIM_HAVE_NATURAL_FORMULATION=1)
endif()
if(TARGET fsim_validation_simbody)
  target_link_libraries(fsim_formulations PUBLIC fsim_validation_simbody)
  target_compile_definitions(fsim_formulations PRIVATE FSIM_HAVE_SIMBODY_FORMULATION=1)
endif()

# fatiguesim validate: the cross-formulation suite and its report (validation/suite/).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/suite/CMakeLists.txt AND NOT "validation_suite" IN_LIST FSIM_SKIP_LAYERS)
  add_subdirectory(suite)
endif()
