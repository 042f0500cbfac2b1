cmake_minimum_required(VERSION 3.20)
project(FatigueSim VERSION 0.1.0 LANGUAGES CXX)

# FatigueSim: Hill-type muscles with three-compartment fatigue, a Simbody plugin, an independent
# natural-coordinate formulation and an Ipopt static optimizer. See README.md and docs/design.md.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Simbody trap (docs/simbody-traps.md): Debian's Simbody was built without NDEBUG and StateImpl.h has members
# that exist only without it, so no file that includes Simbody may be compiled with NDEBUG. The
# simplest safe rule is project-wide: optimised builds here never define NDEBUG.
foreach(cfg RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REGEX REPLACE "(^| )[-/]DNDEBUG( |$)" " " CMAKE_CXX_FLAGS_${cfg} "${CMAKE_CXX_FLAGS_${cfg}}")
endforeach()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(FSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(FSIM_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# UBSan's alignment and null checks are left out: they instrument every pointer dereference and
# made the numerical code (Eigen fixed-size kernels, the wrapping geodesics) 3x slower under ASan
# than ASan with the other UBSan checks (16.5 s against 5.5 s for the plugin's wrapping tests),
# while ASan already reports a null dereference (SEGV) and Eigen's own assertions, active because
# NDEBUG is never defined here, check the alignment of its fixed-size types.
if(FSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=alignment,null -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# libFuzzer targets in fuzz/ (clang only; scripts/fuzz). Everything is instrumented for coverage.
option(FSIM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
if(FSIM_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FSIM_BUILD_FUZZERS needs clang (e.g. CXX=clang++); this is ${CMAKE_CXX_COMPILER_ID}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
  enable_testing()  # fuzz/ registers one bounded ctest per fuzzer
endif()

include(cmake/FatigueSim.cmake)

include(cmake/FatigueSimComponents.cmake)
include(cmake/FatigueSimInstall.cmake)
set(FSIM_SKIP_LAYERS "" CACHE STRING "Layers to leave out of this build (a ;-list), e.g. bench")
if(NOT FSIM_BUILD_FUZZERS)
  list(APPEND FSIM_SKIP_LAYERS fuzz)
endif()
if(NOT FSIM_BUILD_BENCHMARKS)
  list(APPEND FSIM_SKIP_LAYERS bench)
endif()
fsim_resolve_layers(FSIM_LAYERS)
string(REPLACE ";" " " _layers "${FSIM_LAYERS}")
message(STATUS "FatigueSim ${PROJECT_VERSION}: layers ${_layers}")

find_package(Threads REQUIRED)
# The command-line tool, the validation report and their tests only.
if(cli IN_LIST FSIM_LAYERS OR validation IN_LIST FSIM_LAYERS)
  find_package(fmt REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  find_package(CLI11 REQUIRED)
endif()
if(FSIM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# Layers, lowest first, as cmake/layers.txt lists them with what each may include (the architecture
# test checks every #include against it); FATIGUESIM_COMPONENTS picks some of them, each with the
# layers it may include (cmake/FatigueSimComponents.cmake). Each folder owns its CMakeLists.txt and
# library; a sub-folder layer (formulations/simbody) is added by its parent. A missing folder is an
# error unless it is named in FSIM_SKIP_LAYERS.
foreach(layer ${FSIM_LAYERS})
  if(NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    message(FATAL_ERROR "FatigueSim: layer folder '${layer}/' (or its CMakeLists.txt) is missing; "
                        "restore it, or leave it out with -DFSIM_SKIP_LAYERS=${layer}")
  endif()
  add_subdirectory(${layer})
endforeach()
fsim_install_package()
if(FSIM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
