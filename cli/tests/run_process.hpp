// run_process.hpp — runs the real `rlw` binary as a child process, with its standard input and
// output on given files (/dev/zero, /dev/full), for the tests that in-process runs cannot make: a
// full standard output, a reader of /dev/zero, the memory a command takes. The child is killed
// (by its process id) when it runs longer than the test's bound, so a command that hangs fails
// its test instead of the suite. Its peak memory comes from wait4.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace rlw::cli::test {

struct ProcessOutcome {
  int code = -1;            ///< the exit code; -1 when killed
  bool timed_out = false;   ///< killed at the bound
  long max_rss_kb = 0;      ///< the child's peak resident memory (on Linux including its parent's at the fork)
  std::string out;          ///< standard output, when not sent to a file
  std::string err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Runs RLW_TOOL_PATH with `args`; standard input from `stdin_path`, standard output to
/// `stdout_path` (empty: captured). Killed after `bound_s` seconds. AddressSanitizer's quarantine
/// is kept small so that the peak memory measures the command, not the sanitizer's free list.
inline ProcessOutcome runTool(const std::vector<std::string>& args, const std::string& stdin_path = "/dev/null",
                              const std::string& stdout_path = "", int bound_s = 120) {
  static int counter = 0;
  const std::string base = testing::TempDir() + "rlw_process_" + std::to_string(::getpid()) + "_" +
                           std::to_string(counter++);
  const std::string out_path = stdout_path.empty() ? base + ".out" : stdout_path;
  const std::string err_path = base + ".err";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, stdin_path.c_str(), O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> words = {RLW_TOOL_PATH};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::vector<std::string> env_words;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::string(*e).rfind("ASAN_OPTIONS=", 0) != 0) env_words.emplace_back(*e);
  }
  const char* asan = std::getenv("ASAN_OPTIONS");
  env_words.push_back(std::string("ASAN_OPTIONS=") + (asan != nullptr ? std::string(asan) + ":" : "") +
                      "quarantine_size_mb=8");
  std::vector<char*> envp;
  for (std::string& w : env_words) envp.push_back(w.data());
  envp.push_back(nullptr);
  ProcessOutcome o;
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, RLW_TOOL_PATH, &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) {
    ADD_FAILURE() << "cannot start " << RLW_TOOL_PATH;
    return o;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(bound_s);
  int status = 0;
  rusage usage{};
  for (;;) {
    const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    if (std::chrono::steady_clock::now() > deadline) {
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &usage);
      o.timed_out = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.max_rss_kb = usage.ru_maxrss;
  if (stdout_path.empty()) {
    o.out = slurp(out_path);
    std::remove(out_path.c_str());
  }
  o.err = slurp(err_path);
  std::remove(err_path.c_str());
  return o;
}

}  // namespace rlw::cli::test
