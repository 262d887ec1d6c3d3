# The `rlw` command-line tool: JSON on standard output, one-line errors on standard error.
# The commands live in a library so that the tool's tests can run them in-process.
file(GLOB RLW_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM RLW_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
# libpng (Debian libpng-dev) writes the camera images of `rlw sim calibrate --save-images`.
find_package(PNG REQUIRED)
add_library(rlw_cli STATIC ${RLW_CLI_SOURCES})
target_include_directories(rlw_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rlw_cli PUBLIC rlw::sdk rlw::emulator rlw::remote rlw::conformance rlw::conformance_adapters
                      rlw::conformance_remote rlw::staubli_cs8 PRIVATE PNG::PNG rlw_compile_options)

add_executable(rlw main.cpp)
target_link_libraries(rlw PRIVATE rlw_cli rlw_compile_options)

if(RLW_BUILD_TESTS AND RLW_UNIT_TESTS)
  add_subdirectory(tests)
endif()
# The full soak (docs/protocol.md, "Reliability"): 10 simulated minutes of trajectory streaming over
# loopback under faults, in the optimised build; the sanitizer build soaks 30 s in rlw_tool_tests
# (Serve.ASoak…).
if(RLW_BUILD_TESTS AND NOT RLW_SANITIZE)
  add_test(NAME rlw_soak COMMAND rlw soak --simulated-s 600)
  set_tests_properties(rlw_soak PROPERTIES TIMEOUT 600 COST 30)
  # Every check of every profile, the Repeats too, against the cell in two processes (the sanitizer
  # build compares all but the Repeats figure by figure: Serve.TheWholeSuite…InTwoProcesses…).
  add_test(NAME rlw_conformance_two_processes
           COMMAND ${PROJECT_SOURCE_DIR}/scripts/conformance-two-processes.sh $<TARGET_FILE:rlw>)
  set_tests_properties(rlw_conformance_two_processes PROPERTIES TIMEOUT 600 COST 40)
endif()
