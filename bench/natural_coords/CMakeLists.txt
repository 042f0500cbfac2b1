# Natural-coordinate formulation benchmarks: FDA step and IDA frame for planar chains of
# N = 1..64 bodies, and the paper's three-body arm against real time.
add_executable(bench_natural_coords bench_natural_coords.cpp)
target_link_libraries(bench_natural_coords PRIVATE fsim_natural_coords benchmark::benchmark)
fsim_warnings(bench_natural_coords)
