// check_collector.cpp — googletest results into check reports (check_collector.hpp).
#include "check_collector.hpp"

#include <algorithm>
#include <string>
#include <string_view>

#include "rlw/conformance/cell_under_test.hpp"
#include "rlw/conformance/figure_recorder.hpp"
#include "rlw/conformance/profile.hpp"

namespace rlw::conformance {
namespace {

constexpr std::string_view kFailedPrefix = "Failed\n";

}  // namespace

void CheckCollector::OnTestEnd(const testing::TestInfo& test) {
  // "emulator/RobotMotion" and "PassesThroughEveryLocation/rx90".
  const std::string suite = test.test_suite_name();
  const std::string name = test.name();
  const std::size_t suite_slash = suite.find('/');
  const std::size_t name_slash = name.find('/');
  CheckReport check;
  check.id = suite + "." + name;
  check.adapter = suite.substr(0, suite_slash);
  check.name = name.substr(0, name_slash);
  check.robot = name_slash == std::string::npos ? std::string() : name.substr(name_slash + 1);
  if (const std::size_t with = check.robot.rfind(kCellNameSeparator); with != std::string::npos) {
    check.sensor = check.robot.substr(with + kCellNameSeparator.size());
    check.robot.erase(with);
  }
  const std::string fixture = suite_slash == std::string::npos ? suite : suite.substr(suite_slash + 1);
  for (const Profile& p : profiles()) {
    if (p.suite == fixture) check.profile = p.name;
  }
  const testing::TestResult& result = *test.result();
  check.verdict = result.Failed() ? Verdict::kFail : result.Skipped() ? Verdict::kNotVerified : Verdict::kPass;
  for (int i = 0; i < result.total_part_count(); ++i) {
    const testing::TestPartResult& part = result.GetTestPartResult(i);
    if (!part.failed() && !part.skipped()) continue;
    // ADD_FAILURE() and FAIL() begin their messages with "Failed"; the rest says what failed.
    std::string message = part.message();
    if (message.rfind(kFailedPrefix, 0) == 0) message.erase(0, kFailedPrefix.size());
    check.messages.push_back(std::move(message));
  }
  check.figures = FigureRecorder::instance().figures(check.id);
  check.series = FigureRecorder::instance().series(check.id);
  checks_.push_back(std::move(check));
  if (const std::optional<AdapterReport> adapter = FigureRecorder::instance().adapter(checks_.back().id);
      adapter && std::find(adapters_.begin(), adapters_.end(), *adapter) == adapters_.end()) {
    adapters_.push_back(*adapter);
  }
  if (const std::optional<SensorReport> sensor = FigureRecorder::instance().sensor(checks_.back().id);
      sensor && std::find(sensors_.begin(), sensors_.end(), *sensor) == sensors_.end()) {
    sensors_.push_back(*sensor);
  }
}

}  // namespace rlw::conformance
