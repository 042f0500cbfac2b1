add_executable(bench_ida bench_ida.cpp)
target_link_libraries(bench_ida PRIVATE fsim_ida benchmark::benchmark)
fsim_warnings(bench_ida)
