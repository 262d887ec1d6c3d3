# Wire and file formats: protobuf messages (JSON through protobuf's JSON mapping). The generated
# code is its own library, built with the sanitizers but not with our warning set.
file(GLOB RLW_PROTO_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rlw/*.proto)
add_library(rlw_proto STATIC ${RLW_PROTO_FILES})
protobuf_generate(TARGET rlw_proto LANGUAGE cpp PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(rlw_proto SYSTEM PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)
target_link_libraries(rlw_proto PUBLIC protobuf::libprotobuf PRIVATE $<BUILD_INTERFACE:rlw_generated_options>)
set_target_properties(rlw_proto PROPERTIES POSITION_INDEPENDENT_CODE ON)
# Generated sources are compiled one by one (their file-local names are not meant to meet).
set_target_properties(rlw_proto PROPERTIES UNITY_BUILD OFF)

# The RLW wire protocol (rlw/protocol/v1/, docs/protocol.md): its own library, linked by rlw::remote
# only, so that rlw::sdk carries none of it.
file(GLOB RLW_PROTOCOL_PROTO_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rlw/protocol/v1/*.proto)
add_library(rlw_protocol_proto STATIC ${RLW_PROTOCOL_PROTO_FILES})
protobuf_generate(TARGET rlw_protocol_proto LANGUAGE cpp
                  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(rlw_protocol_proto SYSTEM PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)
target_link_libraries(rlw_protocol_proto PUBLIC protobuf::libprotobuf
  PRIVATE $<BUILD_INTERFACE:rlw_generated_options> $<BUILD_INTERFACE:rlw_fuzz_coverage_options>)
set_target_properties(rlw_protocol_proto PROPERTIES POSITION_INDEPENDENT_CODE ON UNITY_BUILD OFF)
