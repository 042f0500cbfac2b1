# Simbody plugin tests: geometry vs hand computation and finite differences, virtual power, energy
# conservation, fatigue against closed forms and fine references, activation dynamics, errors.
fsim_add_test(NAME test_plugin LABEL plugin TIMEOUT 300
  SOURCES test_plugin_geometry.cpp test_plugin_dynamics.cpp test_plugin_accuracy.cpp
          test_plugin_errors.cpp test_plugin_usage.cpp test_plugin_wrapping.cpp
  LIBS fsim_plugin)
