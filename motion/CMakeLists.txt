# Measured motions: OpenSim Storage/motion files, the signal steps of OpenSim's inverse-dynamics
# tool (padding, resampling, zero-lag Butterworth low-pass, natural quintic splines) and a motion as
# the drivers of a model description; OpenSim's ExternalLoads files. Eigen for the spline's knot
# system, pugixml for the ExternalLoads XML.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(pugixml REQUIRED)
add_library(fsim_motion STATIC MotionFile.cpp Signal.cpp QuinticSpline.cpp Processing.cpp MotionDrivers.cpp ExternalLoads.cpp ExternalLoadFunctions.cpp
                        SmoothingSpline.cpp)
target_include_directories(fsim_motion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsim_motion PUBLIC fsim::core fsim_model PRIVATE Eigen3::Eigen pugixml::pugixml)
fsim_warnings(fsim_motion)
add_library(fsim::motion ALIAS fsim_motion)
# A trial repeated cyclically with blended seams (fatigue runs longer than the trial).
target_sources(fsim_motion PRIVATE RepeatedMotion.cpp)
