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

# rlw_link_libraries_first — links the given static libraries whole, ahead of the test binary's own
# objects, so that the linker keeps the libraries' copies of the inline functions and templates
# both sides instantiate (Eigen's, the SDK's headers).
#
#   rlw_link_libraries_first(<test-executable> <static-library>...)
#
# Why: the test binaries' own code is compiled at -O0 (rlw_test_options), the libraries at their
# build type's optimisation. An inline function or template used by both is emitted by both, and
# the linker keeps the first copy it meets — the test objects', which come before the libraries on
# the link line. The libraries' code then called unoptimised copies of what it had not inlined
# (JointSample's constructor, Eigen's 6-vector arithmetic): rlw_emulator_tests ran 63 s instead of
# 28 s under the sanitizers (docs/performance.md, "CI time"). Only libraries that are not already
# linked whole (the conformance archives are) may be named: an archive linked whole twice defines
# its symbols twice.
function(rlw_link_libraries_first target)
  if(NOT TARGET ${target})
    message(FATAL_ERROR "rlw_link_libraries_first: '${target}' is not a target")
  endif()
  set(files "")
  foreach(library IN LISTS ARGN)
    get_target_property(type ${library} TYPE)
    if(NOT type STREQUAL "STATIC_LIBRARY")
      message(FATAL_ERROR "rlw_link_libraries_first: '${library}' is not a static library (${type})")
    endif()
    list(APPEND files "$<TARGET_FILE:${library}>")
  endforeach()
  target_link_options(${target} PRIVATE "LINKER:--whole-archive" ${files} "LINKER:--no-whole-archive")
endfunction()
