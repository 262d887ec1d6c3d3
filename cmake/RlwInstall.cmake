# RlwInstall.cmake — the installed SDK (docs/integrator-guide.md): `cmake --install` puts the public
# headers, the libraries, the `rlw` tool and the protobuf schemas under the prefix, with a CMake
# package so that `find_package(rlw CONFIG REQUIRED)` gives rlw::sdk, rlw::remote, rlw::emulator,
# rlw::conformance, rlw::conformance_remote, rlw::staubli_cs8 and rlw::falldorf; CPack makes the Debian package rlw-dev of it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(RLW_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/rlw CACHE STRING "Where the CMake package of rlw is installed")

# Exported names: rlw::<EXPORT_NAME>, the same names as inside this build.
set(_rlw_exported rlw_proto rlw_sdk rlw_protocol_proto rlw_remote rlw_conformance_proto rlw_conformance_archive
                  rlw_conformance rlw_conformance_remote_archive rlw_conformance_remote
                  rlw_staubli_cs8_proto rlw_staubli_cs8 rlw_falldorf)
if(RLW_BUILD_EMULATOR)
  list(APPEND _rlw_exported rlw_emulator)
endif()
foreach(_target IN LISTS _rlw_exported)
  string(REGEX REPLACE "^rlw_" "" _name ${_target})
  set_target_properties(${_target} PROPERTIES EXPORT_NAME ${_name})
endforeach()

install(TARGETS ${_rlw_exported} EXPORT rlwTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT rlwTargets NAMESPACE rlw:: DESTINATION ${RLW_INSTALL_CMAKEDIR} COMPONENT dev)

# Public headers: one folder per area; the emulator's and the conformance suite's beside them.
set(_rlw_header_dirs ${PROJECT_SOURCE_DIR}/sdk/include/ ${PROJECT_SOURCE_DIR}/conformance/include/
                     ${PROJECT_SOURCE_DIR}/conformance/remote/include/
                     ${PROJECT_SOURCE_DIR}/adapters/staubli_cs8/include/ ${PROJECT_SOURCE_DIR}/adapters/falldorf/include/)
if(RLW_BUILD_EMULATOR)
  list(APPEND _rlw_header_dirs ${PROJECT_SOURCE_DIR}/adapters/emulator/include/)
endif()
install(DIRECTORY ${_rlw_header_dirs} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev
  FILES_MATCHING PATTERN "*.hpp")

# The schemas: the wire protocol, the SDK's file formats and the certificate, for other languages.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/sdk/proto/rlw ${PROJECT_SOURCE_DIR}/conformance/proto/rlw
                  ${PROJECT_SOURCE_DIR}/adapters/staubli_cs8/proto/rlw
  DESTINATION ${CMAKE_INSTALL_DATADIR}/rlw/proto COMPONENT dev FILES_MATCHING PATTERN "*.proto")

if(RLW_BUILD_TOOLS)
  install(TARGETS rlw RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT dev)
endif()

# The package: its dependencies found again for the consumer, and the version rule. Before 1.0 a
# minor version may change the API: a consumer asking for 0.1 gets 0.1.x only (SameMinorVersion).
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rlwConfig.cmake.in
  ${PROJECT_BINARY_DIR}/rlwConfig.cmake INSTALL_DESTINATION ${RLW_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rlwConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rlwConfig.cmake ${PROJECT_BINARY_DIR}/rlwConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/RlwConformance.cmake
  DESTINATION ${RLW_INSTALL_CMAKEDIR} COMPONENT dev)

# rlw-dev: `cpack -G DEB` in the build tree. Depends on the Debian packages the headers and the
# static libraries need at a consumer's compile and link.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME rlw-dev)
set(CPACK_PACKAGE_VENDOR "RLW")
set(CPACK_PACKAGE_CONTACT "RLW developers <rlw@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "RLW: SDK for sensor-guided robotic laser welding (headers, static libraries, CMake package, rlw tool)")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_DEBIAN_PACKAGE_NAME rlw-dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "libeigen3-dev (>= 3.4), libfmt-dev, libprotobuf-dev, protobuf-compiler, libgtest-dev, libgmock-dev, libssl-dev, libpng-dev, cmake (>= 3.25)")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
include(CPack)

# The consumer's view, tested in the release build (a consumer of a sanitizer build would need the
# sanitizers too): install into a temporary prefix and build samples/ against it; make the package.
if(RLW_BUILD_TESTS AND NOT RLW_SANITIZE AND NOT RLW_FUZZ)
  add_test(NAME rlw_install_consumer
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK=${PROJECT_BINARY_DIR}/install-test -DCXX=${CMAKE_CXX_COMPILER} -DLAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
            -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/test_install_consumer.cmake)
  add_test(NAME rlw_debian_package
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK=${PROJECT_BINARY_DIR}/package-test
            -P ${PROJECT_SOURCE_DIR}/cmake/test_debian_package.cmake)
  set_tests_properties(rlw_install_consumer rlw_debian_package PROPERTIES TIMEOUT 600)
  # cpack installs the same tree into its own staging: not at the same time as the consumer test.
  set_tests_properties(rlw_debian_package PROPERTIES RESOURCE_LOCK rlw_install_tree)
  set_tests_properties(rlw_install_consumer PROPERTIES RESOURCE_LOCK rlw_install_tree)
endif()
