# Natural-coordinate formulation tests (label natural_coords); run with `ctest -L natural_coords`.
fsim_add_test(NAME test_nc_model LABEL natural_coords
  SOURCES test_model.cpp LIBS fsim_natural_coords)
fsim_add_test(NAME test_nc_jacobians LABEL natural_coords
  SOURCES test_jacobians.cpp LIBS fsim_natural_coords)
fsim_add_test(NAME test_nc_pendulum LABEL natural_coords
  SOURCES test_pendulum.cpp LIBS fsim_natural_coords)
fsim_add_test(NAME test_nc_four_bar LABEL natural_coords
  SOURCES test_four_bar.cpp LIBS fsim_natural_coords)
fsim_add_test(NAME test_nc_double_pendulum LABEL natural_coords
  SOURCES test_double_pendulum.cpp LIBS fsim_natural_coords)
fsim_add_test(NAME test_nc_kinematics LABEL natural_coords
  SOURCES test_kinematics.cpp LIBS fsim_natural_coords)
fsim_add_test(NAME test_nc_no_allocation LABEL natural_coords
  SOURCES test_no_allocation.cpp LIBS fsim_natural_coords)
fsim_add_test(NAME test_nc_linear_algebra LABEL natural_coords
  SOURCES test_linear_algebra.cpp LIBS fsim_natural_coords)
