# The `fatiguesim` command-line tool: one file per subcommand.
add_library(fsim_cli_support STATIC AtomicFile.cpp LoadTable.cpp Plot.cpp Xia.cpp)
target_include_directories(fsim_cli_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsim_cli_support PUBLIC fsim_muscle)
fsim_warnings(fsim_cli_support)

# Model-based commands (simulate, ida, elbow) over the formulations this build has.
add_library(fsim_cli_models STATIC ModelSupport.cpp IdaRun.cpp)
target_link_libraries(fsim_cli_models PUBLIC fsim_cli_support fsim_formulations PRIVATE fmt::fmt)
fsim_warnings(fsim_cli_models)

add_executable(fatiguesim main.cpp XiaCommand.cpp SimulateCommand.cpp IdaCommand.cpp ElbowCommand.cpp)
target_compile_definitions(fatiguesim PRIVATE FSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(fatiguesim PRIVATE fsim_cli_models fmt::fmt nlohmann_json::nlohmann_json CLI11::CLI11)
if(TARGET fsim_validation_suite)
  target_link_libraries(fatiguesim PRIVATE fsim_validation_suite)
  target_compile_definitions(fatiguesim PRIVATE FSIM_HAVE_VALIDATE=1)
endif()
fsim_warnings(fatiguesim)
