# The natural-coordinate implementation of formulations/Formulation.h (makeNaturalFormulation).
# Never Simbody: natural coordinates + the formulation-free optimizer only.
add_library(fsim_formulation_natural STATIC
  NaturalBuilder.cpp
  JointKinematics.cpp
  NaturalFormulation.cpp
  NaturalIda.cpp
  IdaProblem.cpp)
target_include_directories(fsim_formulation_natural PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsim_formulation_natural PUBLIC fsim_formulation fsim_natural_coords fsim_ida)
fsim_warnings(fsim_formulation_natural)
add_library(fsim::formulation_natural ALIAS fsim_formulation_natural)
