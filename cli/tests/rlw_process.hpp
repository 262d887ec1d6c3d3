// rlw_process.hpp — the real `rlw` binary as a child process the test talks to while it runs
// (`rlw serve` on free loopback ports, a `rlw conformance` against it), its standard error and
// output read as they come, stopped by its process id (serve_command_test.cpp,
// emulator_certificate.hpp).
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <utility>
#include <vector>

namespace rlw::cli::test {

// `rlw COMMAND ...` in a child process, its standard error and output read by threads; killed
// (by its process id) if still running when it goes.
class RlwProcess {
 public:
  RlwProcess(std::string command, std::vector<std::string> args) {
    int err[2], out[2];
    if (::pipe(err) != 0 || ::pipe(out) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(err[1], 2);
      ::dup2(out[1], 1);
      ::close(err[0]);
      ::close(out[0]);
      std::vector<char*> argv = {const_cast<char*>(RLW_TOOL_PATH), command.data()};
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(RLW_TOOL_PATH, argv.data());
      ::_exit(127);
    }
    ::close(err[1]);
    ::close(out[1]);
    err_reader_ = std::thread([this, fd = err[0]] { drain(fd, err_); });
    out_reader_ = std::thread([this, fd = out[0]] { drain(fd, out_); });
  }
  ~RlwProcess() {
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      (void)wait();
    }
    if (err_reader_.joinable()) err_reader_.join();
    if (out_reader_.joinable()) out_reader_.join();
  }

  /// Waits until the server says where it listens; false if it never does (within 60 s).
  bool waitUntilServing() {
    for (int i = 0; i < 6000; ++i) {
      {
        const std::lock_guard lock(mutex_);
        const std::size_t at = err_.find("on robot port ");
        const std::size_t sensor = err_.find(" and sensor port ");
        const std::size_t end = sensor == std::string::npos ? std::string::npos : err_.find('\n', sensor);
        if (at != std::string::npos && end != std::string::npos) {
          robot_port = std::stoi(err_.substr(at + 14, sensor - at - 14));
          sensor_port = std::stoi(err_.substr(sensor + 17, end - sensor - 17));
          return true;
        }
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  /// Waits until the server says it is serving (`rlw serve: serving …`) and returns the number after
  /// `words` on that line ("world port "); 0 if it never says so.
  int servingPort(std::string_view words) {
    if (!waitForErr("rlw serve: serving")) return 0;
    const std::string log = err();
    const std::size_t line = log.find("rlw serve: serving");
    const std::size_t end = log.find('\n', line);
    const std::size_t at = log.find(words, line);
    if (at == std::string::npos || at > end) return 0;
    return std::atoi(log.c_str() + at + words.size());
  }
  bool waitForErr(std::string_view words) {
    for (int i = 0; i < 6000; ++i) {
      if (err().find(words) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
  }
  /// Sends SIGTERM and returns the exit code.
  int terminate() {
    ::kill(pid_, SIGTERM);
    return wait();
  }
  std::string err() {
    const std::lock_guard lock(mutex_);
    return err_;
  }
  std::string out() {
    const std::lock_guard lock(mutex_);
    return out_;
  }
  std::string address(int port) const { return "tcp://127.0.0.1:" + std::to_string(port); }

  int robot_port = 0;
  int sensor_port = 0;

  /// Waits for the process to end; its exit code (128 + the signal when killed).
  int wait() {
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    exited_ = true;
    if (err_reader_.joinable()) err_reader_.join();
    if (out_reader_.joinable()) out_reader_.join();
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
 private:
  void drain(int fd, std::string& into) {
    char buffer[4096];
    for (;;) {
      const ssize_t n = ::read(fd, buffer, sizeof buffer);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      const std::lock_guard lock(mutex_);
      into.append(buffer, static_cast<std::size_t>(n));
    }
    ::close(fd);
  }

  pid_t pid_ = -1;
  bool exited_ = false;
  std::mutex mutex_;
  std::string err_, out_;
  std::thread err_reader_, out_reader_;
};

// `rlw serve ...`.
class ServeProcess : public RlwProcess {
 public:
  explicit ServeProcess(std::vector<std::string> args) : RlwProcess("serve", std::move(args)) {}
};

}  // namespace rlw::cli::test
