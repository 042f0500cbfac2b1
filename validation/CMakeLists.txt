# The cross-formulation validation suite and its report (`fatiguesim validate`, validation/README.md).
# Formulation-free itself: it reaches both formulations through formulations/Formulation.h.
add_library(fsim_validation STATIC ValidationSuite.cpp KinematicsChecks.cpp DynamicsChecks.cpp
  StaticOptimizationChecks.cpp SingleFormulationChecks.cpp ReferenceKinematics.cpp Report.cpp)
target_include_directories(fsim_validation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsim_validation
  PUBLIC fsim_formulations fsim_model fsim_io
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
target_compile_definitions(fsim_validation PRIVATE
  FSIM_BUNDLED_MODELS_DIR="${PROJECT_SOURCE_DIR}/model/models")
fsim_warnings(fsim_validation)
