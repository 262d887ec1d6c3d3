// rlw/conformance/conformance_report.hpp — ConformanceReport: the outcome of a conformance run, the
// content of the certificate (GUIDE, "Conformance": suite version, SDK version, adapter name and
// version, git revision, each measured figure). Plain values that map one to one onto
// conformance/proto/rlw/conformance/certificate.proto.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "rlw/conformance/figure.hpp"

namespace rlw::conformance {

enum class Verdict { kPass, kFail, kSkip };

/// "pass", "fail", "skip".
std::string_view toString(Verdict verdict) noexcept;

/// An adapter as its robots reported themselves (IRobot::info()).
struct AdapterReport {
  std::string name;           ///< the name the suite was instantiated under: "emulator"
  std::string robot;          ///< the factory's name: "rx90"
  std::string reported_name;  ///< RobotInfo::adapter_name
  std::string version;        ///< RobotInfo::adapter_version
  std::string robot_model;    ///< RobotInfo::spec.name

  friend bool operator==(const AdapterReport&, const AdapterReport&) = default;
};

/// One test of an abstract suite against one robot.
struct CheckReport {
  std::string id;       ///< "emulator/RobotMotion.PassesThroughEveryLocation/rx90"
  std::string profile;  ///< "Robot.Motion"
  std::string name;     ///< "PassesThroughEveryLocation"
  std::string adapter;  ///< "emulator"
  std::string robot;    ///< "rx90"
  Verdict verdict = Verdict::kFail;
  std::vector<Figure> figures;
  std::vector<std::string> messages;  ///< why it failed, or why it was skipped
};

struct ConformanceReport {
  std::string suite_version;
  std::string sdk_version;
  std::string git_revision;  ///< or "unknown"
  std::vector<AdapterReport> adapters;
  std::vector<std::string> profiles;
  std::vector<CheckReport> checks;

  std::size_t count(Verdict verdict) const noexcept;
  /// No check failed, and at least one passed.
  bool passed() const noexcept;
};

}  // namespace rlw::conformance
