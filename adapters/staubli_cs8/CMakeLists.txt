# adapters/staubli_cs8 — what is the Stäubli CS8's in RLW's controller runtime (docs/adapters.md):
# its configuration file (protobuf JSON) and the mapping of the process signals to its outputs. The
# runtime itself is the SDK's (rlw/controller/); the binding to Stäubli's Low Level Interface is
# proprietary and not here.
add_subdirectory(proto)

file(GLOB RLW_CS8_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB RLW_CS8_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/rlw/staubli_cs8/*.hpp)
add_library(rlw_staubli_cs8 ${RLW_CS8_SOURCES} ${RLW_CS8_HEADERS})
add_library(rlw::staubli_cs8 ALIAS rlw_staubli_cs8)
target_include_directories(rlw_staubli_cs8 PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_definitions(rlw_staubli_cs8 PRIVATE RLW_STAUBLI_CS8_VERSION="${PROJECT_VERSION}")
target_link_libraries(rlw_staubli_cs8 PUBLIC rlw::sdk
  PRIVATE rlw_staubli_cs8_proto $<BUILD_INTERFACE:rlw_compile_options>)

# Its tests run in rlw_emulator_tests (few binaries): the runtime with a CS8 configuration over the
# emulated joint level.
if(RLW_BUILD_TESTS AND TARGET rlw_emulator_tests)
  file(GLOB RLW_CS8_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  target_sources(rlw_emulator_tests PRIVATE ${RLW_CS8_TEST_SOURCES})
  target_link_libraries(rlw_emulator_tests PRIVATE rlw::staubli_cs8)
  target_compile_definitions(rlw_emulator_tests PRIVATE
    RLW_CS8_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
endif()
