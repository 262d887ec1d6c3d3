// svg_plot.cpp — line-and-marker plots as SVG (rlw/io/svg_plot.hpp).
#include "rlw/io/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "rlw/io/markup_escape.hpp"
#include "rlw/io/text_io.hpp"

namespace rlw {
namespace {

constexpr double kWidth = 720.0;
constexpr double kHeight = 440.0;
constexpr double kLeft = 70.0;
constexpr double kRight = 170.0;  // room for the legend
constexpr double kTop = 40.0;
constexpr double kBottom = 55.0;
constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

// A "nice" tick step (1, 2 or 5 times a power of ten) giving about `count` ticks over `span`.
double niceStep(double span, int count) {
  const double raw = span / count;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / magnitude;
  const double nice = m < 1.5 ? 1.0 : m < 3.5 ? 2.0 : m < 7.5 ? 5.0 : 10.0;
  return nice * magnitude;
}

struct AxisRange {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  void pad() {
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
      const double d = std::max(1.0, std::abs(hi)) * 0.5;
      lo -= d;
      hi += d;
    }
  }
  // Rounds the range out to whole ticks, about `ticks` of them, or a logarithmic one to whole
  // decades; the step between ticks.
  double roundOut(bool logarithmic, int ticks) {
    const double step = logarithmic ? 1.0 : niceStep(hi - lo, ticks);
    lo = std::floor(lo / step) * step;
    hi = std::ceil(hi / step) * step;
    return step;
  }
};

// The <svg> element; with the SVG namespace declared when it stands alone.
Result<std::string> svgElement(const PlotSpec& plot, bool standalone) {
  AxisRange xr;
  AxisRange yr;
  for (const PlotSeries& s : plot.series) {
    if (s.x.size() != s.y.size()) {
      return Error::format(ErrorKind::kInvalidArgument, "plot series '{}' has {} x values and {} y values",
                           s.label, s.x.size(), s.y.size());
    }
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      if (plot.log_x && !(s.x[i] > 0.0)) {
        return Error::format(ErrorKind::kInvalidArgument,
                             "plot series '{}': x = {} on a logarithmic axis; x must be positive", s.label,
                             s.x[i]);
      }
      if (plot.log_y && !(s.y[i] > 0.0)) {
        return Error::format(ErrorKind::kInvalidArgument,
                             "plot series '{}': y = {} on a logarithmic axis; y must be positive", s.label,
                             s.y[i]);
      }
      xr.add(plot.log_x ? std::log10(s.x[i]) : s.x[i]);
      yr.add(plot.log_y ? std::log10(s.y[i]) : s.y[i]);
    }
  }
  if (!(xr.lo <= xr.hi)) return Error(ErrorKind::kInvalidArgument, "the plot has no finite point");
  xr.pad();
  yr.pad();
  const double y_step = yr.roundOut(plot.log_y, 6);
  const double x_step = xr.roundOut(plot.log_x, 8);
  const double pw = kWidth - kLeft - kRight;
  const double ph = kHeight - kTop - kBottom;
  const auto px = [&](double x) { return kLeft + ((plot.log_x ? std::log10(x) : x) - xr.lo) / (xr.hi - xr.lo) * pw; };
  const auto pxRaw = [&](double u) { return kLeft + (u - xr.lo) / (xr.hi - xr.lo) * pw; };
  const auto pyRaw = [&](double u) { return kTop + (yr.hi - u) / (yr.hi - yr.lo) * ph; };
  const auto py = [&](double y) { return pyRaw(plot.log_y ? std::log10(y) : y); };

  std::string svg = fmt::format(
      "<svg{4} width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n"
      "<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n"
      "<text x=\"{2}\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">{3}</text>\n",
      kWidth, kHeight, kLeft + pw / 2.0, escapeMarkup(plot.title),
      standalone ? " xmlns=\"http://www.w3.org/2000/svg\"" : "");
  // Grid and tick labels; a logarithmic axis labels its decades, with fainter lines between.
  for (double u = yr.lo; u <= yr.hi + y_step * 1e-6; u += y_step) {
    const double v = plot.log_y ? std::pow(10.0, u) : std::abs(u) < y_step * 1e-9 ? 0.0 : u;
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>"
        "<text x=\"{3:.1f}\" y=\"{4:.1f}\" text-anchor=\"end\">{5:g}</text>\n",
        kLeft, pyRaw(u), kLeft + pw, kLeft - 6.0, pyRaw(u) + 4.0, v);
    for (int m = 2; plot.log_y && m <= 9 && u + 1.0 <= yr.hi + 1e-9; ++m) {
      svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"#f0f0f0\"/>\n",
                         kLeft, pyRaw(u + std::log10(m)), kLeft + pw);
    }
  }
  if (plot.log_x) {
    for (double e = xr.lo; e <= xr.hi + 1e-9; e += 1.0) {
      svg += fmt::format(
          "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>"
          "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\">{4:g}</text>\n",
          pxRaw(e), kTop, kTop + ph, kTop + ph + 18.0, std::pow(10.0, e));
      for (int m = 2; m <= 9 && e + 1.0 <= xr.hi + 1e-9; ++m) {
        svg += fmt::format("<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#f0f0f0\"/>\n",
                           pxRaw(e + std::log10(m)), kTop, kTop + ph);
      }
    }
  } else {
    for (double x = xr.lo; x <= xr.hi + x_step * 1e-6; x += x_step) {
      const double v = std::abs(x) < x_step * 1e-9 ? 0.0 : x;
      svg += fmt::format(
          "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{0:.1f}\" y2=\"{2:.1f}\" stroke=\"#ddd\"/>"
          "<text x=\"{0:.1f}\" y=\"{3:.1f}\" text-anchor=\"middle\">{4:g}</text>\n",
          pxRaw(x), kTop, kTop + ph, kTop + ph + 18.0, v);
    }
  }
  svg += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"black\"/>\n", kLeft,
                     kTop, pw, ph);
  svg += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n", kLeft + pw / 2.0,
                     kHeight - 14.0, escapeMarkup(plot.x_label));
  svg += fmt::format(
      "<text x=\"18\" y=\"{0:.1f}\" text-anchor=\"middle\" transform=\"rotate(-90 18 {0:.1f})\">{1}</text>\n",
      kTop + ph / 2.0, escapeMarkup(plot.y_label));
  // The series and the legend.
  for (std::size_t k = 0; k < plot.series.size(); ++k) {
    const PlotSeries& s = plot.series[k];
    const char* colour = kColours[k % std::size(kColours)];
    if (s.markers) {
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
        svg += fmt::format("<circle cx=\"{:.2f}\" cy=\"{:.2f}\" r=\"3\" fill=\"{}\"/>\n", px(s.x[i]), py(s.y[i]),
                           colour);
      }
    } else {
      std::string path;
      bool pen_down = false;
      for (std::size_t i = 0; i < s.x.size(); ++i) {
        if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) {
          pen_down = false;
          continue;
        }
        path += fmt::format("{}{:.2f},{:.2f} ", pen_down ? "L" : "M", px(s.x[i]), py(s.y[i]));
        pen_down = true;
      }
      svg += fmt::format("<path d=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"1.5\"/>\n", path, colour);
    }
    const double ly = kTop + 12.0 + 18.0 * static_cast<double>(k);
    const double lx = kLeft + pw + 12.0;
    svg += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1:.1f}\" x2=\"{2:.1f}\" y2=\"{1:.1f}\" stroke=\"{3}\" stroke-width=\"3\"/>"
        "<text x=\"{4:.1f}\" y=\"{5:.1f}\">{6}</text>\n",
        lx, ly, lx + 20.0, colour, lx + 26.0, ly + 4.0, escapeMarkup(s.label));
  }
  svg += "</svg>\n";
  return svg;
}

}  // namespace

Result<std::string> renderSvgElement(const PlotSpec& plot) { return svgElement(plot, false); }

Result<std::string> renderSvg(const PlotSpec& plot) {
  Result<std::string> element = svgElement(plot, true);
  if (!element.ok()) return element.error();
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + *element;
}

Status writeSvg(const std::string& path, const PlotSpec& plot) {
  const Result<std::string> svg = renderSvg(plot);
  if (!svg.ok()) return svg.error();
  return writeTextFile(path, *svg, "the plot");
}

}  // namespace rlw
