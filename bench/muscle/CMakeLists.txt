add_executable(bench_fatigue bench_fatigue.cpp)
target_link_libraries(bench_fatigue PRIVATE fsim_muscle benchmark::benchmark)
