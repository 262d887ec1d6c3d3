# The conformance certificate's format: protobuf messages, written as JSON through protobuf's JSON
# mapping (docs/conformance.md). The generated code is its own library, built with the sanitizers
# but not with our warning set.
file(GLOB RLW_CONFORMANCE_PROTO_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rlw/conformance/*.proto)
add_library(rlw_conformance_proto STATIC ${RLW_CONFORMANCE_PROTO_FILES})
protobuf_generate(TARGET rlw_conformance_proto LANGUAGE cpp PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(rlw_conformance_proto SYSTEM PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)
target_link_libraries(rlw_conformance_proto PUBLIC protobuf::libprotobuf PRIVATE $<BUILD_INTERFACE:rlw_generated_options>)
# Generated sources are compiled one by one (their file-local names are not meant to meet).
set_target_properties(rlw_conformance_proto PROPERTIES UNITY_BUILD OFF)
