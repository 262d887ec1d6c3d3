// series.cpp — bounding a series' points (rlw/conformance/series.hpp).
#include "rlw/conformance/series.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace rlw::conformance {

Series downsampled(const Series& series, std::size_t max_points) {
  const std::size_t n = series.x.size();
  max_points = std::max<std::size_t>(max_points, 3);
  if (n <= max_points || series.y.size() != n) return series;
  Series out = series;
  out.x.clear();
  out.y.clear();
  const std::size_t runs = max_points / 3;
  for (std::size_t r = 0; r < runs; ++r) {
    const std::size_t begin = r * n / runs;
    const std::size_t end = (r + 1) * n / runs;
    std::size_t low = end;
    std::size_t high = end;
    std::size_t broken = end;
    for (std::size_t i = begin; i < end; ++i) {
      if (!std::isfinite(series.x[i]) || !std::isfinite(series.y[i])) {
        if (broken == end) broken = i;
        continue;
      }
      if (low == end || series.y[i] < series.y[low]) low = i;
      if (high == end || series.y[i] > series.y[high]) high = i;
    }
    // In their order: the line runs through the lowest and the highest, and breaks where it broke.
    std::array<std::size_t, 3> kept = {low, high, broken};
    std::sort(kept.begin(), kept.end());
    for (std::size_t k = 0; k < 3; ++k) {
      const std::size_t i = kept[k];
      if (i == end || (k > 0 && i == kept[k - 1])) continue;
      out.x.push_back(series.x[i]);
      out.y.push_back(i == broken ? std::numeric_limits<double>::quiet_NaN() : series.y[i]);
    }
  }
  return out;
}

}  // namespace rlw::conformance
