# Google Benchmark programs: one sub-folder per layer (bench/<layer>/CMakeLists.txt), each adding
# executables named bench_<what> into build/bin. Run them with scripts/bench (see README).
if(NOT FSIM_BUILD_BENCHMARKS)
  return()
endif()
find_package(benchmark REQUIRED)
add_subdirectory(muscle)
file(GLOB children LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT children)
foreach(child ${children})
  if(NOT child STREQUAL "muscle" AND NOT child IN_LIST FSIM_SKIP_LAYERS AND IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${child}
     AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${child}/CMakeLists.txt)
    add_subdirectory(${child})
  endif()
endforeach()
