# Compile options for RLW's own targets: warnings are errors, and the optional sanitizers.
# Third-party headers (Eigen, protobuf, gtest) are included as SYSTEM so their warnings stay out.

add_library(rlw_compile_options INTERFACE)
target_compile_options(rlw_compile_options INTERFACE
  -Wall -Wextra -Wpedantic -Werror
  -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual
  -Wconversion -Wsign-conversion -Wnull-dereference -Wdouble-promotion -Wformat=2
  -Wimplicit-fallthrough)
# fmt's formatting engine from libfmt, not instantiated in every translation unit that formats an
# error (cmake/rlw_fmt_extern.hpp; docs/performance.md, "CI time").
target_compile_options(rlw_compile_options INTERFACE "SHELL:-include ${CMAKE_CURRENT_LIST_DIR}/rlw_fmt_extern.hpp")

if(RLW_SANITIZE)
  target_compile_options(rlw_compile_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(rlw_compile_options INTERFACE -fsanitize=address,undefined)
endif()

# Generated code (protobuf) gets the sanitizers but not our warning set.
add_library(rlw_generated_options INTERFACE)
if(RLW_SANITIZE)
  target_compile_options(rlw_generated_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(rlw_generated_options INTERFACE -fsanitize=address,undefined)
endif()

# Test executables: their own code is compiled without optimisation in every build — it is 40 % of
# a build's compile time and little of the tests' run time, which is spent in the libraries, compiled
# as the build type says (docs/performance.md, "CI time").
add_library(rlw_test_options INTERFACE)
target_link_libraries(rlw_test_options INTERFACE rlw_compile_options)
target_compile_options(rlw_test_options INTERFACE -O0)

# libFuzzer's coverage (RLW_FUZZ): only on the code the protocol's fuzz target explores — the
# protocol's generated messages, rlw::remote and the harness — so the rest of the sanitizer build
# is what it would be without fuzzing.
add_library(rlw_fuzz_coverage_options INTERFACE)
if(RLW_FUZZ)
  target_compile_options(rlw_fuzz_coverage_options INTERFACE -fsanitize=fuzzer-no-link)
endif()
