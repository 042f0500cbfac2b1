fsim_add_test(NAME test_ida LABEL ida
  SOURCES test_static_optimizer.cpp test_derivatives.cpp test_warm_start.cpp test_fatigue_loop.cpp
  test_polisher.cpp test_degenerate.cpp test_lever.cpp test_least_residual.cpp test_failure_boundary.cpp
  LIBS fsim_ida)
# Separate executable: it replaces malloc to count allocations (see the file comment). Not under
# FSIM_SANITIZE: AddressSanitizer owns malloc, and a second replacement crashes at start.
if(NOT FSIM_SANITIZE)
  fsim_add_test(NAME test_ida_alloc LABEL ida SOURCES test_alloc.cpp LIBS fsim_ida)
endif()
