fsim_add_test(NAME test_ida LABEL ida
  SOURCES test_static_optimizer.cpp test_derivatives.cpp test_warm_start.cpp test_fatigue_loop.cpp
  test_polisher.cpp
  LIBS fsim_ida)
