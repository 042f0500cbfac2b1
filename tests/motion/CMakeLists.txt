# Measured motions (label motion): the Storage/motion reader, the signal steps against closed
# forms, the natural quintic spline against an independent construction, motions as drivers, the
# ExternalLoads reader.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
fsim_add_test(NAME test_motion LABEL motion
  SOURCES test_motion_file.cpp test_signal.cpp test_quintic_spline.cpp test_motion_drivers.cpp
          test_external_loads.cpp test_smoothing_spline.cpp test_repeated_motion.cpp test_external_load_functions.cpp
  LIBS fsim::motion fsim_model Eigen3::Eigen)
target_compile_definitions(test_motion PRIVATE FSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
