# adapters/emulator — the deterministic emulated cell (rlw::emulator): robot (the SDK's controller
# runtime over the emulated joint level), sensor (the Falldorf sensor-PC runtime over the emulated
# image processing), laser and their simulated clock, the reference every adapter is measured against (docs/emulator.md).
file(GLOB RLW_EMULATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB RLW_EMULATOR_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/rlw/emulator/*.hpp)

add_library(rlw_emulator ${RLW_EMULATOR_SOURCES} ${RLW_EMULATOR_HEADERS})
add_library(rlw::emulator ALIAS rlw_emulator)
target_include_directories(rlw_emulator PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_definitions(rlw_emulator PRIVATE RLW_EMULATOR_VERSION="${PROJECT_VERSION}")
target_link_libraries(rlw_emulator PUBLIC rlw::sdk rlw::falldorf PRIVATE $<BUILD_INTERFACE:rlw_compile_options>)

if(RLW_BUILD_TESTS AND RLW_UNIT_TESTS)
  # One test binary for the emulated cell (the machine has 2 cores: few binaries, short runs).
  file(GLOB RLW_EMULATOR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  add_executable(rlw_emulator_tests ${RLW_EMULATOR_TEST_SOURCES}
    ${PROJECT_SOURCE_DIR}/sdk/tests/support/allocation_counter.cpp)
  # The allocation counter replaces operator new and delete: compiled on its own (sdk/tests).
  set_source_files_properties(${PROJECT_SOURCE_DIR}/sdk/tests/support/allocation_counter.cpp
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  target_include_directories(rlw_emulator_tests PRIVATE ${PROJECT_SOURCE_DIR}/sdk/tests/support)
  target_link_libraries(rlw_emulator_tests PRIVATE rlw::emulator GTest::gtest GTest::gtest_main
    rlw_test_options)
  rlw_add_gtest(NAME rlw_emulator_tests TARGET rlw_emulator_tests COST 70)
endif()
