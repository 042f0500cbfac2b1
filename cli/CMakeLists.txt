# The `fatiguesim` command-line tool: one file per subcommand.
add_library(fsim_cli_support STATIC AtomicFile.cpp LoadTable.cpp Plot.cpp Xia.cpp)
target_include_directories(fsim_cli_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(fsim_cli_support PUBLIC fsim_muscle)
fsim_warnings(fsim_cli_support)

add_executable(fatiguesim main.cpp XiaCommand.cpp)
target_link_libraries(fatiguesim PRIVATE fsim_cli_support fmt::fmt nlohmann_json::nlohmann_json CLI11::CLI11)
fsim_warnings(fatiguesim)
