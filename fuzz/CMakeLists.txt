# fuzz — libFuzzer targets (RLW_FUZZ=ON with RLW_SANITIZE=ON, clang only; docs/protocol.md,
# "Fuzzing"). The protocol's code (its messages, rlw::remote, the harness) is instrumented for
# coverage (-fsanitize=fuzzer-no-link); everything is checked by AddressSanitizer and
# UndefinedBehaviorSanitizer; the fuzz target links libFuzzer's main. The debug preset builds it and
# runs it for a bounded time with the other tests; scripts/fuzz-protocol.sh fuzzes longer.
add_executable(rlw_protocol_fuzz protocol_fuzz.cpp)
target_include_directories(rlw_protocol_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src/remote)
target_link_libraries(rlw_protocol_fuzz PRIVATE rlw::remote rlw::emulator rlw_protocol_proto rlw_compile_options
                                                rlw_fuzz_coverage_options)
target_link_options(rlw_protocol_fuzz PRIVATE -fsanitize=fuzzer)

# The bounded run of CI (`cmake --workflow --preset debug`): RLW_FUZZ_SECONDS of fuzzing from the
# seed corpus, new inputs kept in the build tree; a crash, leak, hang or sanitizer report fails it
# and leaves the input as build/fuzz/crash-* (or leak-*, timeout-*).
set(RLW_FUZZ_SECONDS 15 CACHE STRING "How long the ctest run of the fuzz target fuzzes, in seconds")
add_test(NAME rlw_protocol_fuzz_run
  COMMAND ${CMAKE_COMMAND}
    -DFUZZER=$<TARGET_FILE:rlw_protocol_fuzz>
    -DSEEDS=${CMAKE_CURRENT_SOURCE_DIR}/corpus/protocol
    -DWORK=${CMAKE_CURRENT_BINARY_DIR}/corpus-run
    -DARTIFACTS=${PROJECT_BINARY_DIR}/
    -DSECONDS=${RLW_FUZZ_SECONDS}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzz.cmake)
math(EXPR _rlw_fuzz_timeout "${RLW_FUZZ_SECONDS} * 3 + 120")
set_tests_properties(rlw_protocol_fuzz_run PROPERTIES TIMEOUT ${_rlw_fuzz_timeout} COST ${RLW_FUZZ_SECONDS})
