# Cost of one force evaluation of N fatiguing muscles vs Simbody's CableSpring on the same paths.
add_executable(bench_plugin bench_plugin.cpp)
target_link_libraries(bench_plugin PRIVATE fsim_plugin benchmark::benchmark)
fsim_warnings(bench_plugin)
