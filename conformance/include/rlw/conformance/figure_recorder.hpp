// rlw/conformance/figure_recorder.hpp — FigureRecorder: the process-wide record of the figures the
// conformance tests measured and of the adapters (robots, and the sensors of the cell profiles)
// they ran against, per googletest test, from which the runner writes the certificate
// (docs/conformance.md). Thread-safe.
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "rlw/conformance/conformance_report.hpp"
#include "rlw/conformance/figure.hpp"

namespace rlw::conformance {

class FigureRecorder {
 public:
  static FigureRecorder& instance();

  void recordFigure(const std::string& test_id, const Figure& figure);
  void recordAdapter(const std::string& test_id, const AdapterReport& adapter);
  void recordSensor(const std::string& test_id, const SensorReport& sensor);
  /// The figures of a test, in the order recorded.
  std::vector<Figure> figures(const std::string& test_id) const;
  std::optional<AdapterReport> adapter(const std::string& test_id) const;
  std::optional<SensorReport> sensor(const std::string& test_id) const;
  void clear();

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<Figure>> figures_;
  std::map<std::string, AdapterReport> adapters_;
  std::map<std::string, SensorReport> sensors_;
};

/// The googletest name of the running test, "<suite>.<test>"; empty outside a test.
std::string currentTestId();

/// Records a figure for the running test: as test properties `name` and `threshold_<name>` (they
/// appear in googletest's XML output) and in the FigureRecorder.
void recordFigure(const Figure& figure);

}  // namespace rlw::conformance
