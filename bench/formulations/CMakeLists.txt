# Whole-analysis benchmarks through formulations/Formulation.h: elbow and arm6 IDA to
# failure (reference one-cold-Ipopt-per-frame loop vs the default fastest method, cross-checked),
# IDA cost of synthetic planar chains vs size, forward dynamics against real time; it also gathers
# the Google Benchmark outputs of bench_plugin and bench_fatigue into results/bench/bench.json.
# Run through scripts/bench.
add_executable(bench_formulations bench_formulations.cpp IdaCases.cpp ScalingAndFda.cpp OpenSimCase.cpp
                                  OpenSimGaitCase.cpp)
target_link_libraries(bench_formulations PRIVATE fsim_formulations fsim_model fsim_opensim fsim_motion nlohmann_json::nlohmann_json)
fsim_warnings(bench_formulations)
# Default model paths (examples/elbow/elbow.yaml, bench/models/arm6.yaml) from the source tree.
target_compile_definitions(bench_formulations PRIVATE FSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
