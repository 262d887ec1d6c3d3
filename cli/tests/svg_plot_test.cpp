// svg_plot_test.cpp — the SVG plots of the `rlw` tool: points land where the axes say, non-finite
// points break a line, bad series are refused, and `rlw sim motion --svg` writes the speed plot.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "run_rlw.hpp"
#include "svg_plot.hpp"

namespace rlw::cli::test {
namespace {

TEST(SvgPlot, ALineRunsCornerToCornerOfItsRoundedRange) {
  PlotSpec plot;
  plot.title = "a <b> & c";
  plot.series.push_back({"ramp", {0.0, 10.0}, {0.0, 100.0}, false});
  const Result<std::string> svg = renderSvg(plot);
  ASSERT_TRUE(svg.ok()) << svg.error().describe();
  // The plot area is x 70..550, y 40..385; (0, 0) is its lower left, (10, 100) its upper right.
  EXPECT_NE(svg->find("<path d=\"M70.00,385.00 L550.00,40.00 \""), std::string::npos) << *svg;
  EXPECT_NE(svg->find("a &lt;b&gt; &amp; c"), std::string::npos);
  EXPECT_EQ(svg->rfind("<?xml", 0), 0U);
  EXPECT_NE(svg->find("</svg>"), std::string::npos);
}

TEST(SvgPlot, ANonFinitePointBreaksTheLine) {
  PlotSpec plot;
  plot.series.push_back({"gap", {0.0, 1.0, 2.0, 3.0}, {0.0, 1.0, std::nan(""), 3.0}, false});
  const Result<std::string> svg = renderSvg(plot);
  ASSERT_TRUE(svg.ok());
  // Two sub-paths: (0,0)-(1,1), then (3,3) alone.
  const std::size_t d = svg->find("<path d=\"");
  ASSERT_NE(d, std::string::npos);
  const std::string path = svg->substr(d + 9, svg->find('"', d + 9) - (d + 9));
  EXPECT_EQ(std::count(path.begin(), path.end(), 'M'), 2) << path;
  EXPECT_EQ(std::count(path.begin(), path.end(), 'L'), 1) << path;
}

TEST(SvgPlot, LogarithmicAxisPlacesDecadesEvenly) {
  PlotSpec plot;
  plot.log_x = true;
  plot.series.push_back({"sweep", {0.1, 1.0, 10.0}, {4.9, 4.9, 5.5}, true});
  const Result<std::string> svg = renderSvg(plot);
  ASSERT_TRUE(svg.ok());
  EXPECT_NE(svg->find("<circle cx=\"70.00\""), std::string::npos) << *svg;
  EXPECT_NE(svg->find("<circle cx=\"310.00\""), std::string::npos);
  EXPECT_NE(svg->find("<circle cx=\"550.00\""), std::string::npos);
}

TEST(SvgPlot, BadSeriesAreRefused) {
  PlotSpec lengths;
  lengths.series.push_back({"bad", {0.0, 1.0}, {0.0}, false});
  EXPECT_EQ(renderSvg(lengths).error().kind(), ErrorKind::kInvalidArgument);
  PlotSpec empty;
  EXPECT_EQ(renderSvg(empty).error().kind(), ErrorKind::kInvalidArgument);
  PlotSpec log;
  log.log_x = true;
  log.series.push_back({"zero", {0.0, 1.0}, {1.0, 2.0}, false});
  const Result<std::string> refused = renderSvg(log);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message().find("must be positive"), std::string::npos);
}

TEST(SvgPlot, AnUnwritablePathIsAnIoErrorAndLeavesNothing) {
  PlotSpec plot;
  plot.series.push_back({"s", {0.0, 1.0}, {0.0, 1.0}, false});
  const Status s = writeSvg("/nonexistent-dir/plot.svg", plot);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().kind(), ErrorKind::kIo);
}

TEST(SimMotion, SvgPlotsBothSpeeds) {
  const std::string path = testing::TempDir() + "rlw_corner_speeds.svg";
  std::remove(path.c_str());
  const Outcome o = runRlw({"sim", "motion", "--scenario", "corner", "--svg", path});
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string svg = readFile(path);
  EXPECT_NE(svg.find("linear speed (mm/s)"), std::string::npos);
  EXPECT_NE(svg.find("rotational speed (deg/s)"), std::string::npos);
  std::size_t vertices = 0;
  for (std::size_t at = svg.find(" L"); at != std::string::npos; at = svg.find(" L", at + 1)) ++vertices;
  EXPECT_GT(vertices, 2U * 900U);  // one vertex per 4 ms cycle and speed
  std::remove(path.c_str());
}

}  // namespace
}  // namespace rlw::cli::test
