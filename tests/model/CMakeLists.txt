# The model reader (label model). It needs only fsim_model (no Simbody, no Eigen).
fsim_add_test(NAME test_model_loader LABEL model
  SOURCES test_model_loader.cpp test_model_geometry.cpp test_custom_joints.cpp test_model_wraps.cpp test_model_actuators.cpp
  LIBS fsim::model)
target_compile_definitions(test_model_loader PRIVATE FSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/model/models")
