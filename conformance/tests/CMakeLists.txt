# The conformance suite's own tests: the figures on recorded and synthetic joint streams, the
# trajectories' reach, checks failing on deliberately broken robots, and — as a vendor's test binary
# would — the Robot.Motion suite itself against the registered emulator. One binary (2 cores).
file(GLOB RLW_CONFORMANCE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(rlw_conformance_tests ${RLW_CONFORMANCE_TEST_SOURCES})
target_link_libraries(rlw_conformance_tests PRIVATE rlw::conformance rlw::conformance_adapters rlw::emulator
                      protobuf::libprotobuf GTest::gtest_main rlw_test_options)
# The emulator's suites are registered in this binary (rlw::conformance_adapters); as plain tests they
# would run the whole suite once more than the tool's tests do (`rlw conformance`): left out. The
# runner's tests run the profiles they need through runConformance, in a child of their own.
# HtmlReportInBrowser opens the HTML report in headless Chromium (a process of its own, whichever
# build: CI runs the unit tests in the sanitizer build).
rlw_add_gtest(NAME rlw_conformance_tests TARGET rlw_conformance_tests COST 35 FILTER -emulator/*)
