// runner.cpp — the conformance runner (rlw/conformance/runner.hpp): googletest in a forked child
// of this process, a CheckCollector listening, the report back over a pipe as a serialised
// run report message (the certificate and the checks' series beside it).
#include "rlw/conformance/runner.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <optional>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "certificate_proto.hpp"
#include "check_collector.hpp"
#include "run_environment.hpp"
#include "rlw/conformance/build_info.hpp"
#include "rlw/conformance/cell_under_test.hpp"
#include "rlw/conformance/figure_recorder.hpp"

namespace rlw::conformance {
namespace {

struct RegisteredSuite {
  std::string adapter;     ///< the instantiation's name: "emulator"
  const Profile* profile;  ///< whose fixture it instantiates
  const testing::TestSuite* suite;
};

// Every "<adapter>/<fixture>" suite of this binary whose fixture is a profile's. InitGoogleTest
// registers the parameterised tests; in a googletest binary it has run already and does nothing.
std::vector<RegisteredSuite> registeredSuites() {
  testing::InitGoogleTest();
  const testing::UnitTest& unit = *testing::UnitTest::GetInstance();
  std::vector<RegisteredSuite> out;
  for (int i = 0; i < unit.total_test_suite_count(); ++i) {
    const testing::TestSuite* suite = unit.GetTestSuite(i);
    const std::string name = suite->name();
    const std::size_t slash = name.find('/');
    if (slash == std::string::npos) continue;
    for (const Profile& p : profiles()) {
      if (p.suite == name.substr(slash + 1)) out.push_back({name.substr(0, slash), &p, suite});
    }
  }
  return out;
}

// The sensor of a cell suite's test: "DelayFound/rx90_with_emulator" → "emulator"; empty otherwise.
std::string sensorOfTest(const std::string& test_name) {
  const std::size_t with = test_name.rfind(kCellNameSeparator);
  if (with == std::string::npos || test_name.find('/') > with) return {};
  return test_name.substr(with + kCellNameSeparator.size());
}

// Whether the cell suite of `profile` is instantiated for robot adapter `adapter` with `sensor`.
bool cellRegistered(const Profile& profile, const std::string& adapter, const std::string& sensor) {
  for (const RegisteredSuite& s : registeredSuites()) {
    if (s.profile->name != profile.name || s.adapter != adapter) continue;
    for (int i = 0; i < s.suite->total_test_count(); ++i) {
      if (sensorOfTest(s.suite->GetTestInfo(i)->name()) == sensor) return true;
    }
  }
  return false;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? std::string("none") : out;
}

bool writeAll(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

// The child: googletest with the filter, the default printer and XML writer removed (the report is
// the output), the collected report written to `fd`. Never returns.
[[noreturn]] void runChild(int fd, const std::string& filter, const std::vector<std::string>& profile_names,
                           const std::vector<std::string>& selected_checks) {
  // A certificate is never a part of the suite: googletest's sharding (the environment of a sharded
  // CI job, or of a test that runs the runner) would run only this process's share of the checks.
  // The child is our own process: its environment is ours to change.
  unsetenv("GTEST_TOTAL_SHARDS");
  unsetenv("GTEST_SHARD_INDEX");
  unsetenv("GTEST_SHARD_STATUS_FILE");
  GTEST_FLAG_SET(filter, filter);
  GTEST_FLAG_SET(also_run_disabled_tests, false);
  GTEST_FLAG_SET(repeat, 1);
  GTEST_FLAG_SET(shuffle, false);
  GTEST_FLAG_SET(fail_fast, false);
  GTEST_FLAG_SET(break_on_failure, false);
  GTEST_FLAG_SET(throw_on_failure, false);
  GTEST_FLAG_SET(list_tests, false);
  testing::TestEventListeners& listeners = testing::UnitTest::GetInstance()->listeners();
  delete listeners.Release(listeners.default_result_printer());
  delete listeners.Release(listeners.default_xml_generator());
  auto* collector = new CheckCollector;  // googletest owns the listeners
  listeners.Append(collector);
  FigureRecorder::instance().clear();
  [[maybe_unused]] const int any_failed = RUN_ALL_TESTS();  // the verdicts are in the report
  ConformanceReport report;
  report.suite_version = std::string(kSuiteVersion);
  report.sdk_version = std::string(sdkVersion());
  report.git_revision = std::string(gitRevision());
  report.date_utc = utcNow();
  report.machine = machineName();
  report.adapters = collector->adapters();
  report.sensors = collector->sensors();
  report.profiles = profile_names;
  report.selected_checks = selected_checks;
  report.checks = collector->checks();
  const bool written = writeAll(fd, toRunReport(report).SerializeAsString());
  close(fd);
  _exit(written ? 0 : 3);
}

// Forks, runs the child, reads its report.
Result<ConformanceReport> runForked(const std::string& filter, const std::vector<std::string>& profile_names,
                                    const std::vector<std::string>& selected_checks) {
  int fds[2];
  if (pipe(fds) != 0) {
    return Error::format(ErrorKind::kInternal, "cannot create a pipe: {}", std::strerror(errno));
  }
  std::fflush(nullptr);  // nothing buffered is written twice
  const pid_t pid = fork();
  if (pid < 0) {
    close(fds[0]);
    close(fds[1]);
    return Error::format(ErrorKind::kInternal, "cannot fork the conformance run: {}", std::strerror(errno));
  }
  if (pid == 0) {
    close(fds[0]);
    runChild(fds[1], filter, profile_names, selected_checks);
  }
  close(fds[1]);
  std::string bytes;
  char buffer[65536];
  for (;;) {
    const ssize_t n = read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    bytes.append(buffer, static_cast<std::size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    return Error::format(
        ErrorKind::kInternal,
        "the conformance run was killed by signal {} ({}): a check crashed; its standard error "
        "says where",
        WTERMSIG(status), strsignal(WTERMSIG(status)));
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return Error::format(ErrorKind::kInternal, "the conformance run ended with exit code {}: a check exited",
                         WIFEXITED(status) ? WEXITSTATUS(status) : -1);
  }
  proto::RunReport run;
  if (!run.ParseFromString(bytes)) {
    return Error(ErrorKind::kInternal, "the conformance run's report could not be read");
  }
  return fromRunReport(run);
}

}  // namespace

std::vector<std::string> registeredAdapters() {
  std::vector<std::string> names;
  for (const RegisteredSuite& s : registeredSuites()) names.push_back(s.adapter);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::vector<std::string> registeredSensors() {
  std::vector<std::string> names;
  for (const RegisteredSuite& s : registeredSuites()) {
    if (!s.profile->needs_sensor) continue;
    for (int i = 0; i < s.suite->total_test_count(); ++i) {
      std::string sensor = sensorOfTest(s.suite->GetTestInfo(i)->name());
      if (!sensor.empty()) names.push_back(std::move(sensor));
    }
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::vector<std::string> registeredChecks(const Profile& profile) {
  std::vector<std::string> checks;
  for (const RegisteredSuite& s : registeredSuites()) {
    if (s.profile->name != profile.name) continue;
    for (int i = 0; i < s.suite->total_test_count(); ++i) {
      const std::string name = s.suite->GetTestInfo(i)->name();
      const std::string check = name.substr(0, name.find('/'));
      if (std::find(checks.begin(), checks.end(), check) == checks.end()) checks.push_back(check);
    }
  }
  return checks;
}

Status findCheck(std::string_view name) {
  std::vector<std::string> all;
  for (const Profile& p : profiles()) {
    for (std::string& c : registeredChecks(p)) {
      if (c == name) return {};
      all.push_back(std::move(c));
    }
  }
  return Error::format(ErrorKind::kNotFound, "unknown check '{}'; this build's checks: {}", name, joined(all));
}

Result<ConformanceReport> runConformance(const RunOptions& options) {
  const std::vector<std::string> adapters = registeredAdapters();
  if (options.adapters.empty()) {
    return Error::format(ErrorKind::kInvalidArgument, "choose a robot adapter; this build certifies: {}",
                         joined(adapters));
  }
  for (const std::string& a : options.adapters) {
    if (std::find(adapters.begin(), adapters.end(), a) == adapters.end()) {
      return Error::format(ErrorKind::kNotFound, "unknown robot adapter '{}'; this build certifies: {}", a,
                           joined(adapters));
    }
  }
  const std::vector<std::string> sensors = registeredSensors();
  for (const std::string& name : options.sensors) {
    if (std::find(sensors.begin(), sensors.end(), name) == sensors.end()) {
      return Error::format(ErrorKind::kNotFound, "unknown sensor adapter '{}'; this build certifies: {}",
                           name, joined(sensors));
    }
  }
  // By default every profile; a cell profile the build does not register for the chosen robot and
  // sensor adapters (the adapter remote has no Cell.Calibration or Cell.Tracking yet) is left out of
  // the default and an error when it is asked for by name.
  const bool by_default = options.profiles.empty();
  std::vector<Profile> chosen;
  if (by_default) chosen.assign(profiles().begin(), profiles().end());
  for (const std::string& name : options.profiles) {
    const Result<Profile> p = findProfile(name);
    if (!p.ok()) return p.error();
    if (p->needs_sensor && options.sensors.empty()) {
      return Error::format(
          ErrorKind::kInvalidArgument,
          "the profile {} tests a robot with a sensor on it: choose a sensor adapter too; this "
          "build certifies: {}",
          p->name, joined(sensors));
    }
    chosen.push_back(*p);
  }
  // The selection, each name once, in the order given.
  std::vector<std::string> selected;
  for (const std::string& c : options.checks) {
    if (std::find(selected.begin(), selected.end(), c) == selected.end()) selected.push_back(c);
  }
  std::string filter;
  std::vector<std::string> profile_names;
  std::vector<std::string> allowed;  // the checks of the profiles that run
  std::vector<std::string> found;    // the selected checks that one of them has
  std::optional<Profile> unselected;  // a profile chosen by name of which no check is selected
  for (const Profile& p : chosen) {
    // "*" every check of the profile; with a selection, the selected checks it has (none: it does
    // not run, and when it was asked for by name the options conflict).
    std::vector<std::string> patterns;
    const std::vector<std::string> checks = registeredChecks(p);
    if (selected.empty()) patterns.emplace_back("*");
    for (const std::string& c : selected) {
      if (std::find(checks.begin(), checks.end(), c) == checks.end()) continue;
      patterns.push_back(c);
    }
    bool runs = false;
    for (const std::string& a : options.adapters) {
      if (!p.needs_sensor) {
        for (const std::string& c : patterns) {
          filter += fmt::format("{}{}/{}.{}/*", filter.empty() ? "" : ":", a, p.suite, c);
        }
        runs = true;
        continue;
      }
      for (const std::string& sensor : options.sensors) {
        if (!cellRegistered(p, a, sensor)) {
          if (by_default) continue;
          return Error::format(
              ErrorKind::kNotFound,
              "this build registers no cell of robot adapter '{}' with sensor adapter '{}' for "
              "the profile {}",
              a, sensor, p.name);
        }
        for (const std::string& c : patterns) {
          filter += fmt::format("{}{}/{}.{}/*{}{}", filter.empty() ? "" : ":", a, p.suite, c, kCellNameSeparator,
                                sensor);
        }
        runs = true;
      }
    }
    if (!runs) continue;
    allowed.insert(allowed.end(), checks.begin(), checks.end());
    if (!selected.empty() && patterns.empty()) {
      if (!by_default && !unselected) unselected = p;
      continue;
    }
    found.insert(found.end(), patterns.begin(), patterns.end());
    profile_names.emplace_back(p.name);
  }
  for (const std::string& c : selected) {
    if (std::find(found.begin(), found.end(), c) != found.end()) continue;
    return Error::format(ErrorKind::kNotFound, "unknown check '{}': no profile of this run has it; allowed: {}", c,
                         joined(allowed));
  }
  if (unselected) {
    // A profile asked for by name would be dropped without a word: the options conflict.
    return Error::format(ErrorKind::kInvalidArgument,
                         "the profile {} is chosen but none of its checks is selected ({}); its checks: {}",
                         unselected->name, joined(selected), joined(registeredChecks(*unselected)));
  }
  if (filter.empty()) {
    return Error(ErrorKind::kNotFound, "this build registers none of the profiles for these adapters");
  }
  return runForked(filter, profile_names, selected);
}

}  // namespace rlw::conformance
