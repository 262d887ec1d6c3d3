# samples — programs that use the installed RLW SDK as an integrator's project does: a separate
# CMake project, found through find_package(rlw CONFIG) (docs/integrator-guide.md).
#   cmake -S samples -B build/samples -DCMAKE_PREFIX_PATH=<where rlw is installed>
#   cmake --build build/samples && build/samples/first_program/first_program
# RLW's own build tests exactly this against a temporary install (ctest: rlw_install_consumer).
cmake_minimum_required(VERSION 3.25)
project(rlw_samples LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(rlw 0.1 CONFIG REQUIRED)

add_subdirectory(first_program)
