// main.cpp — entry point of the `rlw` tool (run.cpp does the work). After the command, standard
// output is closed and the close checked too: on some file systems a write fails only there.
#include <cerrno>
#include <cstring>
#include <iostream>

#include <unistd.h>

#include "command.hpp"

int main(int argc, char** argv) {
  std::ios::sync_with_stdio(false);
  rlw::cli::Io io{std::cin, std::cout, std::cerr};
  int code = rlw::cli::run(argc, argv, io);
  std::cout.flush();
  if (::close(STDOUT_FILENO) != 0 && errno != EBADF && errno != EINTR && code == rlw::cli::kExitOk) {
    std::cerr << "rlw: io: cannot close standard output: " << std::strerror(errno) << '\n';
    code = rlw::cli::kExitFailed;
  }
  return code;
}
