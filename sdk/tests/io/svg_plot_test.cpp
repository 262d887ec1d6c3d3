// svg_plot_test.cpp — the SVG plots (rlw/io/svg_plot.hpp): points land where the axes say, non-finite
// points break a line, bad series are refused, an unwritable file is an error, and the element for
// an HTML page is the document without its XML declaration.
#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "rlw/io/svg_plot.hpp"

namespace rlw {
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

TEST(SvgPlot, TheElementForAPageIsTheDocumentWithoutItsDeclarations) {
  PlotSpec plot;
  plot.series.push_back({"s", {0.0, 1.0}, {0.0, 1.0}, false});
  const Result<std::string> element = renderSvgElement(plot);
  const Result<std::string> document = renderSvg(plot);
  ASSERT_TRUE(element.ok() && document.ok());
  EXPECT_EQ(element->rfind("<svg width=", 0), 0U) << *element;
  EXPECT_EQ(element->find("http"), std::string::npos);
  std::string expected = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + *element;
  expected.insert(expected.find("<svg") + 4, " xmlns=\"http://www.w3.org/2000/svg\"");
  EXPECT_EQ(*document, expected);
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

TEST(SvgPlot, LogarithmicYAxisPlacesDecadesEvenly) {
  PlotSpec plot;
  plot.log_y = true;
  plot.series.push_back({"convergence", {1.0, 2.0, 3.0}, {100.0, 1.0, 0.01}, true});
  const Result<std::string> svg = renderSvg(plot);
  ASSERT_TRUE(svg.ok());
  // y from 10^-2 (the bottom, 385) to 10^2 (the top, 40): a decade is 86.25 px.
  EXPECT_NE(svg->find("cy=\"40.00\""), std::string::npos) << *svg;
  EXPECT_NE(svg->find("cy=\"212.50\""), std::string::npos);
  EXPECT_NE(svg->find("cy=\"385.00\""), std::string::npos);
  EXPECT_NE(svg->find(">0.01</text>"), std::string::npos);
  EXPECT_NE(svg->find(">100</text>"), std::string::npos);
  plot.series.front().y[2] = 0.0;
  const Result<std::string> refused = renderSvg(plot);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message().find("y must be positive"), std::string::npos);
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

}  // namespace
}  // namespace rlw
