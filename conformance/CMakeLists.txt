# conformance — the conformance suites (docs/conformance.md): abstract
# googletest suites parameterised by a robot (or cell) factory, the runner and the certificate, in
# rlw::conformance, which depends on the SDK and its interfaces only; and
# rlw::conformance_adapters, the one registration file that names the adapters this build
# certifies (the emulated cell).
add_subdirectory(proto)

# The certificate names the source revision: rewritten at every build when it changed.
set(RLW_BUILD_INFO_CPP ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(rlw_conformance_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSDK_VERSION=${PROJECT_VERSION}
          -DINPUT=${CMAKE_CURRENT_SOURCE_DIR}/cmake/build_info.cpp.in -DOUTPUT=${RLW_BUILD_INFO_CPP}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/write_build_info.cmake
  BYPRODUCTS ${RLW_BUILD_INFO_CPP}
  COMMENT "Reading the git revision for the conformance certificate"
  VERBATIM)

file(GLOB RLW_CONFORMANCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB RLW_CONFORMANCE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/rlw/conformance/*.hpp)
add_library(rlw_conformance_archive STATIC ${RLW_CONFORMANCE_SOURCES} ${RLW_CONFORMANCE_HEADERS} ${RLW_BUILD_INFO_CPP})
add_dependencies(rlw_conformance_archive rlw_conformance_build_info)
target_include_directories(rlw_conformance_archive
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(rlw_conformance_archive
  PUBLIC rlw::sdk GTest::gtest
  PRIVATE rlw_conformance_proto OpenSSL::Crypto $<BUILD_INTERFACE:rlw_compile_options>)

# The suites and the registrations are static initialisers that nothing else references, which a
# static library would leave out of the link: whoever links them links the whole archive.
add_library(rlw_conformance INTERFACE)
add_library(rlw::conformance ALIAS rlw_conformance)
# The archive is named by its alias, which is also its installed name (the export leaves the
# name inside the generator expression as written).
add_library(rlw::conformance_archive ALIAS rlw_conformance_archive)
target_link_libraries(rlw_conformance INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,rlw::conformance_archive>")

# The registrations name the emulated cell: built with it.
if(RLW_BUILD_EMULATOR)
  add_library(rlw_conformance_adapters_archive STATIC ${CMAKE_CURRENT_SOURCE_DIR}/adapters/registered_adapters.cpp)
  target_include_directories(rlw_conformance_adapters_archive PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/adapters/include)
  target_link_libraries(rlw_conformance_adapters_archive PUBLIC rlw::conformance rlw::emulator PRIVATE rlw_compile_options)
  add_library(rlw_conformance_adapters INTERFACE)
  add_library(rlw::conformance_adapters ALIAS rlw_conformance_adapters)
  target_link_libraries(rlw_conformance_adapters INTERFACE
    "$<LINK_LIBRARY:WHOLE_ARCHIVE,rlw_conformance_adapters_archive>")
endif()

if(RLW_BUILD_TESTS AND RLW_UNIT_TESTS)
  add_subdirectory(tests)
endif()

# rlw::conformance_remote — the adapter "remote": the suites against a server of the RLW wire
# protocol in another process (rlw/conformance/remote_target.hpp). Its own library, so that
# rlw::conformance depends on the interfaces only; linked whole, like the registrations.
add_library(rlw_conformance_remote_archive STATIC ${CMAKE_CURRENT_SOURCE_DIR}/remote/remote_adapter.cpp)
target_include_directories(rlw_conformance_remote_archive PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/remote/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(rlw_conformance_remote_archive PUBLIC rlw::conformance rlw::remote PRIVATE $<BUILD_INTERFACE:rlw_compile_options>)
add_library(rlw_conformance_remote INTERFACE)
add_library(rlw::conformance_remote ALIAS rlw_conformance_remote)
add_library(rlw::conformance_remote_archive ALIAS rlw_conformance_remote_archive)
target_link_libraries(rlw_conformance_remote INTERFACE
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,rlw::conformance_remote_archive>")
