# The `fatiguesim` command-line tool: one file per subcommand.
# What the model-based commands share (loading, output folders, interruption, IDA runs to files).
add_library(fsim_cli_models STATIC ModelSupport.cpp IdaRun.cpp Xia.cpp)
target_include_directories(fsim_cli_models PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsim_cli_models PUBLIC fsim_io fsim_formulations PRIVATE fsim_opensim fmt::fmt)
fsim_warnings(fsim_cli_models)

add_executable(fatiguesim main.cpp XiaCommand.cpp SimulateCommand.cpp IdaCommand.cpp IdaFigures.cpp IdCommand.cpp
                          MotionSupport.cpp LoadSupport.cpp ActuatorSupport.cpp
                          ElbowCommand.cpp
                          ValidateCommand.cpp ViewCommand.cpp SweepCommand.cpp
                          InspectCommand.cpp InspectOsim.cpp InspectYaml.cpp)
target_compile_definitions(fatiguesim PRIVATE FSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fatiguesim PRIVATE fsim_cli_models fsim_validation fsim_viewer fsim_sweep fsim_opensim fsim_motion fmt::fmt nlohmann_json::nlohmann_json
                                         CLI11::CLI11)
fsim_warnings(fatiguesim)
install(TARGETS fatiguesim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
