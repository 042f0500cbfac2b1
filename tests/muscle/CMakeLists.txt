fsim_add_test(NAME test_hill LABEL muscle SOURCES test_hill_curves.cpp test_degroote_curves.cpp test_hill_muscle.cpp test_pennation.cpp LIBS fsim_muscle)
fsim_add_test(NAME test_fatigue LABEL muscle SOURCES test_fatigue_model.cpp test_fatigue_presets.cpp test_fatigue_3ccr.cpp LIBS fsim_muscle)
fsim_add_test(NAME test_xia LABEL muscle SOURCES test_xia.cpp LIBS fsim_io nlohmann_json::nlohmann_json)
add_dependencies(test_xia fatiguesim)
