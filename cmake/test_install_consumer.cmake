# test_install_consumer.cmake — ctest rlw_install_consumer (docs/integrator-guide.md): installs this
# build into a fresh prefix, checks what a consumer needs is there and the version rule, then
# configures, builds and runs samples/ against the installed package from a separate build tree,
# as an integrator's project does.
#   -DBUILD_DIR= -DSOURCE_DIR= -DWORK= -DCXX= [-DLAUNCHER=] -DVERSION=
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${rc}): ${command}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

set(prefix ${WORK}/prefix)
file(REMOVE_RECURSE ${WORK})
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

foreach(file include/rlw/core/result.hpp include/rlw/interfaces/i_robot.hpp include/rlw/remote/remote_robot.hpp
             include/rlw/emulator/emulated_cell.hpp include/rlw/conformance/runner.hpp
             lib/cmake/rlw/rlwConfig.cmake lib/cmake/rlw/rlwConfigVersion.cmake lib/cmake/rlw/rlwTargets.cmake
             lib/librlw.a lib/librlw_remote.a bin/rlw share/rlw/proto/rlw/protocol/v1/session.proto)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "the install lacks ${file}")
  endif()
endforeach()
file(GLOB_RECURSE private_headers ${prefix}/include/*server_core.hpp ${prefix}/include/*.pb.h)
if(private_headers)
  message(FATAL_ERROR "the install has private headers: ${private_headers}")
endif()

# The version rule: 0.MINOR.x satisfies a request for 0.MINOR (or an older patch of it), nothing else.
string(REGEX MATCH "^([0-9]+)\\.([0-9]+)" _ ${VERSION})
math(EXPR next_minor "${CMAKE_MATCH_2} + 1")
foreach(request "${CMAKE_MATCH_1}.${CMAKE_MATCH_2}" "${CMAKE_MATCH_1}.${next_minor}")
  set(PACKAGE_FIND_VERSION ${request})
  string(REPLACE "." ";" parts ${request})
  list(GET parts 0 PACKAGE_FIND_VERSION_MAJOR)
  list(GET parts 1 PACKAGE_FIND_VERSION_MINOR)
  set(PACKAGE_FIND_VERSION_PATCH 0)
  set(PACKAGE_FIND_VERSION_COUNT 2)
  unset(PACKAGE_VERSION_COMPATIBLE)
  include(${prefix}/lib/cmake/rlw/rlwConfigVersion.cmake)
  if(request STREQUAL "${CMAKE_MATCH_1}.${CMAKE_MATCH_2}" AND NOT PACKAGE_VERSION_COMPATIBLE)
    message(FATAL_ERROR "rlw ${VERSION} refuses a request for ${request}")
  endif()
  if(request STREQUAL "${CMAKE_MATCH_1}.${next_minor}" AND PACKAGE_VERSION_COMPATIBLE)
    message(FATAL_ERROR "rlw ${VERSION} accepts a request for ${request}")
  endif()
endforeach()

set(launcher_flag "")
if(LAUNCHER)
  set(launcher_flag -DCMAKE_CXX_COMPILER_LAUNCHER=${LAUNCHER})
endif()
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/samples -B ${WORK}/samples -G Ninja -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CXX} ${launcher_flag} -DCMAKE_PREFIX_PATH=${prefix})
run(${CMAKE_COMMAND} --build ${WORK}/samples)
run(${WORK}/samples/first_program/first_program)
if(NOT last_output MATCHES "^\\{\"flange_mm\":\\[")
  message(FATAL_ERROR "first_program printed: ${last_output}")
endif()
message(STATUS "first_program: ${last_output}")
