# RLW — SDK for sensor-guided robotic laser welding (after de Graaf, 2007).
# Top-level build: the SDK library rlw::sdk, the adapters, the conformance suite, the `rlw`
# command-line tool, the tests and the benchmarks. See docs/architecture.md.
cmake_minimum_required(VERSION 3.25)
project(rlw VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# What to build (docs/integrator-guide.md): an integrator may build the SDK alone.
option(RLW_BUILD_TESTS "Build the unit tests (needs RLW_BUILD_EMULATOR and RLW_BUILD_TOOLS)" ON)
option(RLW_BUILD_TOOLS "Build the rlw command-line tool (needs RLW_BUILD_EMULATOR)" ON)
option(RLW_BUILD_EMULATOR "Build the emulated cell, rlw::emulator, and register it with the conformance suite" ON)
option(RLW_BUILD_BENCH "Build the Google Benchmark executable rlw_bench (needs RLW_BUILD_EMULATOR)" ON)
# The unit tests' binaries (sdk, emulator, adapters, conformance, the tool). OFF keeps the checks of
# the build itself (the benchmark smoke run, the install consumer, the Debian package): CI builds and
# runs the unit tests once, in the sanitizer build (the release preset sets it OFF;
# docs/performance.md, "CI time").
option(RLW_UNIT_TESTS "With RLW_BUILD_TESTS: build and run the unit tests' binaries" ON)
option(RLW_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RLW_FUZZ "Build the libFuzzer target of the wire protocol and its bounded run (clang and RLW_SANITIZE)" OFF)

foreach(_rlw_option RLW_BUILD_TESTS RLW_BUILD_TOOLS RLW_BUILD_BENCH)
  if(${_rlw_option} AND NOT RLW_BUILD_EMULATOR)
    message(FATAL_ERROR "${_rlw_option}=ON needs the emulated cell: set RLW_BUILD_EMULATOR=ON, or ${_rlw_option}=OFF")
  endif()
endforeach()
if(RLW_BUILD_TESTS AND NOT RLW_BUILD_TOOLS)
  message(FATAL_ERROR "RLW_BUILD_TESTS=ON tests the rlw tool too: set RLW_BUILD_TOOLS=ON, or RLW_BUILD_TESTS=OFF")
endif()

include(cmake/RlwBuildSpeed.cmake)
include(cmake/RlwCompileOptions.cmake)
include(cmake/RlwConformance.cmake)
include(cmake/RlwTests.cmake)
if(RLW_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RLW_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(NOT RLW_SANITIZE)
    message(FATAL_ERROR "RLW_FUZZ=ON fuzzes under AddressSanitizer and UndefinedBehaviorSanitizer: set RLW_SANITIZE=ON too")
  endif()
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(Protobuf REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED)  # TLS of the wire protocol (rlw::remote)

# GoogleTest is not only for the tests: the conformance suites are googletest tests compiled into
# rlw::conformance, which the `rlw` tool runs.
find_package(GTest REQUIRED)
if(RLW_BUILD_TESTS OR RLW_FUZZ)
  enable_testing()
endif()
if(RLW_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()

add_subdirectory(sdk)
if(RLW_BUILD_EMULATOR)
  add_subdirectory(adapters/emulator)
endif()
# The emulator links rlw::falldorf (its sensor is the sensor-PC runtime); the adapters' tests join
# rlw_emulator_tests.
add_subdirectory(adapters/staubli_cs8)
add_subdirectory(adapters/falldorf)
add_subdirectory(conformance)
if(RLW_BUILD_TOOLS)
  add_subdirectory(cli)
endif()
if(RLW_BUILD_TESTS AND RLW_UNIT_TESTS)
  add_subdirectory(sdk/tests)
endif()
if(RLW_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(RLW_FUZZ)
  add_subdirectory(fuzz)
endif()

# The test binaries compiled at -O0 (rlw_test_options) link the libraries they test ahead of their
# own objects, so that the libraries keep their optimised inline code (cmake/RlwTests.cmake,
# rlw_link_libraries_first). Here, once every test binary and library is defined.
if(RLW_BUILD_TESTS AND RLW_UNIT_TESTS)
  rlw_link_libraries_first(rlw_sdk_tests rlw_sdk)
  rlw_link_libraries_first(rlw_remote_tests rlw_remote rlw_emulator rlw_falldorf rlw_sdk)
  rlw_link_libraries_first(rlw_emulator_tests rlw_emulator rlw_staubli_cs8 rlw_falldorf rlw_sdk)
  rlw_link_libraries_first(rlw_conformance_tests rlw_emulator rlw_falldorf rlw_sdk)
  rlw_link_libraries_first(rlw_tool_tests rlw_cli rlw_emulator rlw_remote rlw_staubli_cs8 rlw_falldorf rlw_sdk)
endif()

# The installed SDK: headers, libraries, the rlw tool, the schemas and the CMake package
# (find_package(rlw CONFIG)), and the Debian package rlw-dev (docs/integrator-guide.md).
include(cmake/RlwInstall.cmake)
