# Writes build_info.cpp (the SDK version and the source tree's git revision, for the conformance
# certificate) from build_info.cpp.in; run as `cmake -P` at every build. configure_file rewrites
# the output only when its content changes, so an unchanged revision rebuilds nothing.
# In: SOURCE_DIR, SDK_VERSION, INPUT, OUTPUT.
execute_process(COMMAND git -C ${SOURCE_DIR} rev-parse HEAD
                OUTPUT_VARIABLE RLW_GIT_REVISION RESULT_VARIABLE rev_result
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT rev_result EQUAL 0 OR RLW_GIT_REVISION STREQUAL "")
  set(RLW_GIT_REVISION unknown)
else()
  execute_process(COMMAND git -C ${SOURCE_DIR} status --porcelain --untracked-files=no
                  OUTPUT_VARIABLE changes RESULT_VARIABLE status_result ERROR_QUIET)
  if(status_result EQUAL 0 AND NOT changes STREQUAL "")
    string(APPEND RLW_GIT_REVISION "-dirty")
  endif()
endif()
set(RLW_SDK_VERSION ${SDK_VERSION})
configure_file(${INPUT} ${OUTPUT} @ONLY)
