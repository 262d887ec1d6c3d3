# fuzz — libFuzzer targets (RLW_FUZZ=ON, clang only; docs/protocol.md, "Fuzzing"). Every target of
# the build is instrumented for coverage (-fsanitize=fuzzer-no-link) and checked by AddressSanitizer
# and UndefinedBehaviorSanitizer; the fuzz target links libFuzzer's main. scripts/fuzz-protocol.sh
# configures, builds and runs it for a bounded time on the seed corpus.
add_executable(rlw_protocol_fuzz protocol_fuzz.cpp)
target_include_directories(rlw_protocol_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/sdk/src/remote)
target_link_libraries(rlw_protocol_fuzz PRIVATE rlw::remote rlw::emulator rlw_protocol_proto rlw_compile_options)
target_link_options(rlw_protocol_fuzz PRIVATE -fsanitize=fuzzer)
