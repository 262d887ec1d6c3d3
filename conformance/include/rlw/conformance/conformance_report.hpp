// rlw/conformance/conformance_report.hpp — ConformanceReport: the outcome of a conformance run, the
// content of the certificate (docs/conformance.md: suite version, SDK version, adapter name and
// version, git revision, each measured figure), for robots and, in the cell profiles, the sensors
// on them. Plain values that map one to one onto
// conformance/proto/rlw/conformance/certificate.proto — but for the checks' series, which the HTML
// report plots and which travel beside the certificate, not in it (message RunReport there).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "rlw/conformance/figure.hpp"
#include "rlw/conformance/series.hpp"

namespace rlw::conformance {

enum class Verdict { kPass, kFail, kNotVerified };

/// "pass", "fail", "not verified" (a figure that needs truth the cell does not offer, or a fault the
/// cell cannot inject: never counted as passed).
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

/// A sensor adapter as its sensor reported itself (ISensor::info()), in the cell profiles.
struct SensorReport {
  std::string name;           ///< the sensor adapter's name in the test names: "emulator"
  std::string reported_name;  ///< SensorInfo::adapter_name
  std::string version;        ///< SensorInfo::adapter_version

  friend bool operator==(const SensorReport&, const SensorReport&) = default;
};

/// One test of an abstract suite against one robot (and, in a cell profile, one sensor).
struct CheckReport {
  std::string id;       ///< "emulator/RobotMotion.PassesThroughEveryLocation/rx90"
  std::string profile;  ///< "Robot.Motion"
  std::string name;     ///< "PassesThroughEveryLocation"
  std::string adapter;  ///< "emulator"
  std::string robot;    ///< "rx90"
  Verdict verdict = Verdict::kFail;
  std::vector<Figure> figures;
  std::vector<std::string> messages;  ///< why it failed, or why it was not verified
  std::string sensor;  ///< the sensor adapter of a cell profile: "emulator"; empty otherwise
  /// What the check plotted, each of at most kMaxSeriesPoints points: in the HTML report, not in
  /// the certificate (docs/conformance.md, "The HTML report").
  std::vector<Series> series = {};
};

struct ConformanceReport {
  std::string suite_version;
  std::string sdk_version;
  std::string git_revision;  ///< or "unknown"
  std::string date_utc;      ///< when the run ended, ISO 8601 UTC ("2026-12-16T09:10:42Z")
  std::string machine;       ///< where it ran: host name, system, release, architecture
  std::vector<AdapterReport> adapters;
  std::vector<SensorReport> sensors;
  std::vector<std::string> profiles;
  std::vector<CheckReport> checks;
  /// The checks a partial run was limited to (RunOptions::checks, `--check`); empty: every check of
  /// the profiles ran.
  std::vector<std::string> selected_checks = {};

  /// Only the checks selected ran: not a certificate of the whole profiles.
  bool partial() const noexcept { return !selected_checks.empty(); }

  std::size_t count(Verdict verdict) const noexcept;
  /// No check failed, and at least one passed.
  bool passed() const noexcept;
};

}  // namespace rlw::conformance
