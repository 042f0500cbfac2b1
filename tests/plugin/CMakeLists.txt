# Simbody plugin tests (issue 3): geometry vs hand computation and finite differences, virtual
# power, energy conservation, fatigue history vs the standalone advance, errors.
fsim_add_test(NAME test_plugin LABEL plugin TIMEOUT 300
  SOURCES test_plugin_geometry.cpp test_plugin_dynamics.cpp test_plugin_errors.cpp
  LIBS fsim_plugin)
