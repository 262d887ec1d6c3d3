# The stable SDK: one library, rlw::sdk, with one folder per area under include/rlw/ and src/
# (docs/architecture.md, "Areas of the SDK"). It depends on nothing of ours.
add_subdirectory(proto)

file(GLOB_RECURSE RLW_SDK_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB_RECURSE RLW_SDK_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/rlw/*.hpp)
# The remote area is its own library (below), so that rlw::sdk stays free of asio and OpenSSL.
list(FILTER RLW_SDK_SOURCES EXCLUDE REGEX "/src/remote/")
list(FILTER RLW_SDK_HEADERS EXCLUDE REGEX "/include/rlw/remote/")

add_library(rlw_sdk ${RLW_SDK_SOURCES} ${RLW_SDK_HEADERS}
  ${PROJECT_SOURCE_DIR}/cmake/rlw_fmt_extern.cpp)  # fmt's engine, once (cmake/rlw_fmt_extern.hpp)
set_source_files_properties(${PROJECT_SOURCE_DIR}/cmake/rlw_fmt_extern.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
add_library(rlw::sdk ALIAS rlw_sdk)
target_include_directories(rlw_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(rlw_sdk
  PUBLIC Eigen3::Eigen fmt::fmt
  PRIVATE rlw_proto $<BUILD_INTERFACE:rlw_compile_options>)
set_target_properties(rlw_sdk PROPERTIES OUTPUT_NAME rlw)

# rlw::remote — the RLW wire protocol (docs/protocol.md): the Remote* clients of the interfaces and
# the server that exposes any implementation of them. asio and OpenSSL are private to it and appear
# in its .cpp files only.
# GCC's -Wnull-dereference fires inside asio's scheduler and libstdc++'s streambuf once they are
# inlined into our code at -O3 (false positives in system headers): off where asio is used,
# after our warning set (linked after rlw_compile_options, so the flag comes later).
add_library(rlw_asio_options INTERFACE)
target_compile_options(rlw_asio_options INTERFACE -Wno-null-dereference)
file(GLOB RLW_REMOTE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/remote/*.cpp)
file(GLOB RLW_REMOTE_HEADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/rlw/remote/*.hpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/remote/*.hpp)
add_library(rlw_remote ${RLW_REMOTE_SOURCES} ${RLW_REMOTE_HEADERS})
add_library(rlw::remote ALIAS rlw_remote)
target_include_directories(rlw_remote PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/remote)
target_compile_definitions(rlw_remote PRIVATE ASIO_STANDALONE ASIO_NO_DEPRECATED)
target_link_libraries(rlw_remote
  PUBLIC rlw::sdk
  PRIVATE rlw_protocol_proto OpenSSL::SSL OpenSSL::Crypto Threads::Threads $<BUILD_INTERFACE:rlw_compile_options>
          $<BUILD_INTERFACE:rlw_asio_options> $<BUILD_INTERFACE:rlw_fuzz_coverage_options>)
set_target_properties(rlw_remote PROPERTIES OUTPUT_NAME rlw_remote)
