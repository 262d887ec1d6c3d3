# run_fuzz.cmake — one bounded libFuzzer run (ctest's rlw_protocol_fuzz_run; docs/protocol.md,
# "Fuzzing"): a fresh working corpus, the recorded seeds read but never written, the final
# statistics printed. Fails when the fuzzer reports anything.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(
  COMMAND "${FUZZER}" -max_total_time=${SECONDS} -max_len=4096 -timeout=10 -rss_limit_mb=2048
          -print_final_stats=1 -artifact_prefix=${ARTIFACTS} "${WORK}" "${SEEDS}"
  RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "rlw_protocol_fuzz found a fault (exit ${result}); its input is in ${ARTIFACTS}")
endif()
