# Tests of the `rlw` tool, run in-process through rlw::cli::run(), and — for a full standard output,
# /dev/zero on standard input and the memory a command takes — as the real binary (run_process.hpp).
file(GLOB RLW_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rlw_tool_tests ${RLW_CLI_TEST_SOURCES})
target_link_libraries(rlw_tool_tests PRIVATE rlw_cli protobuf::libprotobuf GTest::gtest GTest::gtest_main rlw_test_options)
target_compile_definitions(rlw_tool_tests PRIVATE
  RLW_TOOL_PATH="$<TARGET_FILE:rlw>"
  RLW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(rlw_tool_tests rlw)
# `rlw serve` runs as a separate process in the tests (serve_command_test.cpp).
# The suites of the adapters "remote" and "emulator" are registered in this binary too (rlw_cli
# links them). Run as plain tests the remote ones have no server, and the emulator's would run the
# suite once more: both run here through `rlw conformance`, as a vendor runs them, and nowhere else:
# every profile once in process (emulator_certificate.hpp, read by every Conformance.* test) and
# every profile once over the wire, beside it (Serve.TheWholeSuite…, compared with it). Those tests
# share the one in-process run, so they run in one process of their own, not split by the shards.
set(RLW_TOOL_CONFORMANCE_TESTS Conformance.*:Serve.TheWholeSuite*)
rlw_add_gtest(NAME rlw_tool_tests TARGET rlw_tool_tests SHARDS 2 COST 30 TIMEOUT 900
              FILTER -remote/*:emulator/*:HostileProcess.*:${RLW_TOOL_CONFORMANCE_TESTS})
rlw_add_gtest(NAME rlw_tool_conformance_tests TARGET rlw_tool_tests COST 120 TIMEOUT 900
              FILTER ${RLW_TOOL_CONFORMANCE_TESTS})
# The tests that measure a child's peak memory run in a process of their own: on Linux a child's
# ru_maxrss includes what it had resident before its exec, a copy of its parent's — small here,
# hundreds of MB in a test process that has served a conformance run under the sanitizers.
rlw_add_gtest(NAME rlw_tool_process_tests TARGET rlw_tool_tests COST 15 FILTER HostileProcess.*)
