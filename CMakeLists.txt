cmake_minimum_required(VERSION 3.22)
project(dangerzone LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DZ_BUILD_TESTS "Build the unit and property tests" ON)
option(DZ_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(DZ_BUILD_SIM "Build the host tools (dz)" ON)
# Cross builds (toolchain/target-check.sh): only the certified core dz_safety; no tests, host
# tools, benchmarks or host-only dependencies (libccd, gtest, benchmark, nlohmann-json).
option(DZ_TARGET_ONLY "Configure only the dz_safety library (cross builds)" OFF)
# The `fuzz` preset: libFuzzer targets of the protocol decoders (tests/fuzz, docs/fuzzing.md).
option(DZ_BUILD_FUZZ "Build the libFuzzer targets (clang++ only)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(NOT DZ_TARGET_ONLY)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CCD REQUIRED IMPORTED_TARGET ccd)
endif()

# Flags every project target gets. safety/ additionally forbids exceptions and RTTI.
set(DZ_WARNINGS -Wall -Wextra -Werror -Wshadow -Wconversion -Wdouble-promotion -Wsign-conversion)
set(DZ_SAFETY_FLAGS ${DZ_WARNINGS} -fno-exceptions -fno-rtti)

add_subdirectory(safety)
add_subdirectory(firmware)
if(DZ_TARGET_ONLY)
  return()
endif()
if(DZ_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(DZ_BUILD_SIM)
  add_subdirectory(sim)
endif()
if(DZ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
