# The CS8 controller's configuration file format (JSON through protobuf's JSON mapping). Generated
# code is its own library, built with the sanitizers but not with our warning set.
file(GLOB RLW_CS8_PROTO_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rlw/staubli_cs8/*.proto)
add_library(rlw_staubli_cs8_proto STATIC ${RLW_CS8_PROTO_FILES})
protobuf_generate(TARGET rlw_staubli_cs8_proto LANGUAGE cpp PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(rlw_staubli_cs8_proto SYSTEM PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)
target_link_libraries(rlw_staubli_cs8_proto PUBLIC protobuf::libprotobuf PRIVATE $<BUILD_INTERFACE:rlw_generated_options>)
set_target_properties(rlw_staubli_cs8_proto PROPERTIES POSITION_INDEPENDENT_CODE ON UNITY_BUILD OFF)
