# One test binary for the whole SDK (the machine has 2 cores: few binaries, short runs).
file(GLOB_RECURSE RLW_SDK_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The remote area's tests need a served implementation, the emulated cell: their own binary below.
list(FILTER RLW_SDK_TEST_SOURCES EXCLUDE REGEX "/remote/")
add_executable(rlw_sdk_tests ${RLW_SDK_TEST_SOURCES})
# The allocation counter replaces the global operator new and delete: compiled on its own, never
# inlined into a unity chunk beside the code it counts.
set_source_files_properties(support/allocation_counter.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(rlw_sdk_tests PRIVATE rlw::sdk GTest::gtest GTest::gtest_main rlw_test_options)
rlw_add_gtest(NAME rlw_sdk_tests TARGET rlw_sdk_tests SHARDS 2 COST 16)

# rlw_remote_tests — the wire protocol (docs/protocol.md): frames, conversions, the server's core
# driven with bytes, and clients and servers over loopback, serving the emulated cell (which is
# why they are not in rlw_sdk_tests: the SDK's own tests do not depend on an adapter).
file(GLOB RLW_REMOTE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/remote/*.cpp)
add_executable(rlw_remote_tests ${RLW_REMOTE_TEST_SOURCES} support/allocation_counter.cpp)
target_include_directories(rlw_remote_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src/remote ${CMAKE_CURRENT_SOURCE_DIR}/remote)
target_link_libraries(rlw_remote_tests PRIVATE rlw::remote rlw::emulator rlw_protocol_proto OpenSSL::SSL OpenSSL::Crypto
                      GTest::gtest GTest::gtest_main rlw_test_options)
rlw_add_gtest(NAME rlw_remote_tests TARGET rlw_remote_tests COST 10)
