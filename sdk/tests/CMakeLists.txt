# One test binary for the whole SDK (the machine has 2 cores: few binaries, short runs).
file(GLOB_RECURSE RLW_SDK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rlw_sdk_tests ${RLW_SDK_TEST_SOURCES})
# The allocation counter replaces the global operator new and delete: compiled on its own, never
# inlined into a unity chunk beside the code it counts.
set_source_files_properties(support/allocation_counter.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(rlw_sdk_tests PRIVATE rlw::sdk GTest::gtest GTest::gtest_main rlw_test_options)
add_test(NAME rlw_sdk_tests COMMAND rlw_sdk_tests --gtest_brief=1)
set_tests_properties(rlw_sdk_tests PROPERTIES TIMEOUT 600)
