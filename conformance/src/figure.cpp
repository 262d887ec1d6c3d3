// figure.cpp — comparing and describing figures (rlw/conformance/figure.hpp).
#include "rlw/conformance/figure.hpp"

#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace rlw::conformance {
namespace {

// How near to failing: the fraction of the threshold, or the value itself without one.
double severity(const Figure& f) noexcept {
  constexpr double kFailing = std::numeric_limits<double>::infinity();
  if (std::isnan(f.value)) return kFailing;
  if (f.threshold && *f.threshold > 0.0) return f.value / *f.threshold;
  if (f.threshold) return f.value > *f.threshold ? kFailing : f.value - *f.threshold;
  return f.value;
}

}  // namespace

const Figure& worse(const Figure& a, const Figure& b) noexcept { return severity(b) > severity(a) ? b : a; }

std::string describe(const Figure& figure) {
  std::string out = figure.threshold ? fmt::format("{} {:.4g} {} {:.4g}", figure.name, figure.value,
                                                   figure.passed() ? "<=" : "exceeds", *figure.threshold)
                                     : fmt::format("{} {:.4g}", figure.name, figure.value);
  if (!figure.where.empty()) out += fmt::format(" ({})", figure.where);
  return out;
}

}  // namespace rlw::conformance
