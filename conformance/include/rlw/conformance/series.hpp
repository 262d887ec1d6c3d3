// rlw/conformance/series.hpp — Series: a curve a conformance check measured — the tool's speed over
// a motion, the sync residual over the experiment, a calibration step's corrections per iteration,
// the weld's errors along the seam — for the plots of the HTML report (docs/conformance.md, "The
// HTML report"). A series illustrates a check's figures; it is no figure: it carries no threshold
// and no verdict, and it is not part of the certificate.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace rlw::conformance {

/// The most points a series keeps once recorded (FigureRecorder::recordSeries): a report's page
/// and the run's message stay small, whatever the length of the motion.
inline constexpr std::size_t kMaxSeriesPoints = 200;

struct Series {
  /// The plot it is drawn in, its title: the series of one check with the same plot share it.
  std::string plot;
  std::string label;    ///< in the legend: "corner"
  std::string x_label;  ///< with its unit: "time since the start (s)"
  std::string y_label;  ///< with its unit: "linear speed (mm/s)"
  /// The points (x[i], y[i]), x and y of equal length; a non-finite one breaks the line there.
  std::vector<double> x;
  std::vector<double> y;
  bool markers = false;  ///< drawn as points (few, discrete: iterations), not as a line
  /// The plot's y axis logarithmic (a correction falling by decades); every y must be positive.
  bool log_y = false;

  friend bool operator==(const Series&, const Series&) = default;
};

/// At most `max_points` points (at least 3) of `series`, its shape kept: the points cut into
/// max_points / 3 runs of consecutive points, and of each run, in their order, the point of its
/// lowest finite y, that of its highest, and its first non-finite point (as a NaN y, so that the
/// line still breaks there) — the peaks a threshold is about survive. A series of at most
/// max_points points, or whose x and y differ in length (the plot then says so), is returned as
/// it is.
Series downsampled(const Series& series, std::size_t max_points = kMaxSeriesPoints);

}  // namespace rlw::conformance
