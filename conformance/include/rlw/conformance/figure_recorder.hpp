// rlw/conformance/figure_recorder.hpp — FigureRecorder: the process-wide record of the figures the
// conformance tests measured, the series they plotted and the adapters (robots, and the sensors of
// the cell profiles) they ran against, per googletest test, from which the runner writes the
// certificate and the report (docs/conformance.md). Thread-safe.
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "rlw/conformance/conformance_report.hpp"
#include "rlw/conformance/figure.hpp"
#include "rlw/conformance/series.hpp"

namespace rlw::conformance {

class FigureRecorder {
 public:
  static FigureRecorder& instance();

  void recordFigure(const std::string& test_id, const Figure& figure);
  /// Keeps downsampled(series): at most kMaxSeriesPoints points.
  void recordSeries(const std::string& test_id, const Series& series);
  void recordAdapter(const std::string& test_id, const AdapterReport& adapter);
  void recordSensor(const std::string& test_id, const SensorReport& sensor);
  /// The figures of a test, in the order recorded.
  std::vector<Figure> figures(const std::string& test_id) const;
  /// The series of a test, in the order recorded.
  std::vector<Series> series(const std::string& test_id) const;
  std::optional<AdapterReport> adapter(const std::string& test_id) const;
  std::optional<SensorReport> sensor(const std::string& test_id) const;
  void clear();

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::vector<Figure>> figures_;
  std::map<std::string, std::vector<Series>> series_;
  std::map<std::string, AdapterReport> adapters_;
  std::map<std::string, SensorReport> sensors_;
};

/// The googletest name of the running test, "<suite>.<test>"; empty outside a test.
std::string currentTestId();

/// Records a figure for the running test: as test properties `name` and `threshold_<name>` (they
/// appear in googletest's XML output) and in the FigureRecorder.
void recordFigure(const Figure& figure);

/// Records a series for the running test in the FigureRecorder (not as a test property: googletest's
/// XML output keeps to the figures).
void recordSeries(const Series& series);

}  // namespace rlw::conformance
