# rlw_add_gtest — registers a googletest binary with ctest, split into SHARDS ctest entries
# (googletest's own sharding, GTEST_TOTAL_SHARDS / GTEST_SHARD_INDEX) so that the two cores of CI
# share a long binary, and with a COST so that ctest starts the long ones first on a clean clone
# that has no timing history yet (docs/performance.md, "CI time").
#
#   rlw_add_gtest(NAME name TARGET exe [SHARDS n] [COST seconds] [TIMEOUT seconds] [FILTER f])
#
# One shard: the entry is `name`; n shards: `name_1of<n>` … `name_<n>of<n>`.
function(rlw_add_gtest)
  cmake_parse_arguments(arg "" "NAME;TARGET;SHARDS;COST;TIMEOUT;FILTER" "" ${ARGN})
  if(NOT arg_NAME OR NOT arg_TARGET)
    message(FATAL_ERROR "rlw_add_gtest: NAME and TARGET are required")
  endif()
  if(NOT arg_SHARDS)
    set(arg_SHARDS 1)
  endif()
  if(NOT arg_COST)
    set(arg_COST 10)
  endif()
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 600)
  endif()
  set(command $<TARGET_FILE:${arg_TARGET}> --gtest_brief=1)
  if(arg_FILTER)
    list(APPEND command --gtest_filter=${arg_FILTER})
  endif()
  math(EXPR last "${arg_SHARDS} - 1")
  foreach(i RANGE ${last})
    if(arg_SHARDS EQUAL 1)
      set(name ${arg_NAME})
    else()
      math(EXPR n "${i} + 1")
      set(name ${arg_NAME}_${n}of${arg_SHARDS})
    endif()
    add_test(NAME ${name} COMMAND ${command})
    math(EXPR cost "${arg_COST} / ${arg_SHARDS}")
    set_tests_properties(${name} PROPERTIES TIMEOUT ${arg_TIMEOUT} COST ${cost}
      ENVIRONMENT "GTEST_TOTAL_SHARDS=${arg_SHARDS};GTEST_SHARD_INDEX=${i}")
  endforeach()
endfunction()
