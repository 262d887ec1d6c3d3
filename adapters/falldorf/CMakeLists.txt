# adapters/falldorf — the sensor-PC runtime of the Falldorf seam sensor (rlw::falldorf,
# docs/adapters.md): triggers to acquisitions through the port to the image processing
# (IInspectorPort), results with their trigger indices to the host. The binding to Falldorf's
# Inspector software is proprietary and not here; the emulated cell's sensor runs this runtime over
# its emulated image processing.
file(GLOB RLW_FALLDORF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB RLW_FALLDORF_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/rlw/falldorf/*.hpp)
add_library(rlw_falldorf ${RLW_FALLDORF_SOURCES} ${RLW_FALLDORF_HEADERS})
add_library(rlw::falldorf ALIAS rlw_falldorf)
target_include_directories(rlw_falldorf PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(rlw_falldorf PUBLIC rlw::sdk PRIVATE $<BUILD_INTERFACE:rlw_compile_options>)

# Its tests run in rlw_emulator_tests (few binaries).
if(RLW_BUILD_TESTS AND TARGET rlw_emulator_tests)
  file(GLOB RLW_FALLDORF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*.cpp)
  target_sources(rlw_emulator_tests PRIVATE ${RLW_FALLDORF_TEST_SOURCES})
endif()
