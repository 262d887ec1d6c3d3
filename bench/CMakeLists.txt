# rlw_bench: Google Benchmark measurements of the hot paths (docs/performance.md says how to run
# them and what they measured).
file(GLOB RLW_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rlw_bench ${RLW_BENCH_SOURCES})
target_link_libraries(rlw_bench PRIVATE rlw::sdk rlw::remote rlw::emulator OpenSSL::SSL OpenSSL::Crypto
                      benchmark::benchmark benchmark::benchmark_main rlw_compile_options)
# The TLS benchmark makes its certificate as the tests do.
target_include_directories(rlw_bench PRIVATE ${PROJECT_SOURCE_DIR}/sdk/tests/remote)

# A smoke run in the test suite: every benchmark runs briefly, so a broken benchmark fails CI.
# (Speed is never asserted by a test; docs/performance.md has the measured figures.)
if(RLW_BUILD_TESTS)
  add_test(NAME rlw_bench_smoke COMMAND rlw_bench --benchmark_min_time=0.001)
endif()
