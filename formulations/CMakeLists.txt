# The formulations layer: the one interface to both multibody formulations (Formulation.h), their
# shared optimizer settings, and the two builders, one folder each, independent of each other:
# simbody/ (model -> Simbody system with the plugin) and natural/ (model -> natural coordinates).
add_library(fsim_formulation STATIC Formulation.cpp IdaSummary.cpp IdaActuators.cpp)
target_include_directories(fsim_formulation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsim_formulation PUBLIC fsim_model fsim_ida)
fsim_warnings(fsim_formulation)

add_subdirectory(simbody)
add_subdirectory(natural)

# Formulation by name (FormulationFactory.h).
add_library(fsim_formulations STATIC FormulationFactory.cpp MuscleGeometryCheck.cpp)
target_link_libraries(fsim_formulations PUBLIC fsim_formulation fsim_formulation_natural fsim_formulation_simbody)
fsim_warnings(fsim_formulations)
add_library(fsim::formulations ALIAS fsim_formulations)
