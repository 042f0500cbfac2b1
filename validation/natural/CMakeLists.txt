# The natural-coordinate implementation of validation/Formulation.h (makeNaturalFormulation).
# Never Simbody: natural coordinates + the formulation-free optimizer only.
add_library(fsim_validation_natural STATIC
  NaturalBuilder.cpp
  JointKinematics.cpp
  NaturalFormulation.cpp
  NaturalIda.cpp)
target_include_directories(fsim_validation_natural PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsim_validation_natural PUBLIC fsim_model fsim_natural_coords fsim_ida)
fsim_warnings(fsim_validation_natural)
add_library(fsim::validation_natural ALIAS fsim_validation_natural)
