# OpenSim models in the formulations (label opensim): gait2354's and 2D_gait's skeletons in the
# Simbody formulation against opensim/OsimKinematics (poses, velocities), inverse dynamics fed back
# into forward dynamics, a coordinate coupler, core/CoordinateFunction against opensim/OsimFunction.
# Not a layer's test folder: it uses the reader and the formulations together.
fsim_add_test(NAME test_osim_joints_simbody LABEL opensim SOURCES test_osim_joints_simbody.cpp
              LIBS fsim::opensim fsim_formulations)
target_compile_definitions(test_osim_joints_simbody PRIVATE FSIM_OSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/opensim/models")
# docs/simbody-traps.md: nothing that includes Simbody may see NDEBUG.
target_compile_options(test_osim_joints_simbody PRIVATE -UNDEBUG)
