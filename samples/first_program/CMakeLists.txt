# first_program — drives the emulated cell through IRobot: the first program of the integrator guide.
add_executable(first_program first_program.cpp)
target_link_libraries(first_program PRIVATE rlw::emulator)
