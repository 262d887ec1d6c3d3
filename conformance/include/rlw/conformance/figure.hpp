// rlw/conformance/figure.hpp — Figure: one number a conformance check measured, the published
// threshold it is compared with, and where it was worst (docs/conformance.md: each check measures
// a number and compares it with a published threshold, and the report says both).
#pragma once

#include <optional>
#include <string>

namespace rlw::conformance {

struct Figure {
  /// With its unit, as the certificate and the JUnit properties name it: "max_location_miss_um".
  std::string name;
  double value = 0.0;
  /// The check passes when value <= threshold (a NaN value never does). None: for information.
  std::optional<double> threshold;
  /// Where the value was worst: the motion, the joint, the controller time.
  std::string where;

  bool passed() const noexcept { return !threshold || value <= *threshold; }
};

/// Of two measurements of the same figure, the one nearer to failing: the larger fraction of its
/// threshold (the larger value for figures without one; a NaN wins).
const Figure& worse(const Figure& a, const Figure& b) noexcept;

/// "max_location_miss_um 0.021 <= 1 (corner, location 4)", for messages and the summary.
std::string describe(const Figure& figure);

}  // namespace rlw::conformance
