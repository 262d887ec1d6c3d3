# Tests of the `rlw` tool, run in-process through rlw::cli::run(), and — for a full standard output,
# /dev/zero on standard input and the memory a command takes — as the real binary (run_process.hpp).
file(GLOB RLW_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rlw_tool_tests ${RLW_CLI_TEST_SOURCES})
target_link_libraries(rlw_tool_tests PRIVATE rlw_cli protobuf::libprotobuf GTest::gtest GTest::gtest_main rlw_test_options)
target_compile_definitions(rlw_tool_tests PRIVATE
  RLW_TOOL_PATH="$<TARGET_FILE:rlw>"
  RLW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(rlw_tool_tests rlw)
add_test(NAME rlw_tool_tests COMMAND rlw_tool_tests --gtest_brief=1)
set_tests_properties(rlw_tool_tests PROPERTIES TIMEOUT 900)
