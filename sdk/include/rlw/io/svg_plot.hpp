// rlw/io/svg_plot.hpp — a small line-and-marker plot as SVG, for the figures the `rlw` tool draws
// (the corner experiment's speeds, thesis fig. 6.8; the delay sweep, thesis fig. 6.14; the weld's
// errors) and the plots of the conformance HTML report (docs/conformance.md, "The HTML report").
// Self-contained SVG 1.1: no scripts, no external fonts or styles; deterministic text for a
// given plot, so a regenerated figure differs only where its numbers do.
#pragma once

#include <string>
#include <vector>

#include "rlw/core/result.hpp"

namespace rlw {

struct PlotSeries {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  bool markers = false;  ///< circles at the points instead of a line through them
};

struct PlotSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<PlotSeries> series;
  bool log_x = false;  ///< a logarithmic x axis (every x must then be positive)
  bool log_y = false;  ///< a logarithmic y axis (every y must then be positive)
};

/// The plot as an SVG document. Non-finite points are left out (a line breaks there).
/// kInvalidArgument when there is no finite point, a series' x and y differ in length, or log_x
/// (log_y) is set and an x (a y) is not positive.
Result<std::string> renderSvg(const PlotSpec& plot);

/// The same plot as an `<svg>` element for an HTML page that holds it inline: without the XML
/// declaration and the namespace declaration, which the page's HTML parser supplies. The same
/// errors.
Result<std::string> renderSvgElement(const PlotSpec& plot);

/// renderSvg, written to `path` through rlw::writeTextFile: kIo when the file cannot be written
/// (nothing is left half written: the document goes to a temporary file renamed over `path`).
Status writeSvg(const std::string& path, const PlotSpec& plot);

}  // namespace rlw
