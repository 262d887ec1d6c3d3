// rlw/conformance/check_outcome.hpp — CheckOutcome: what one conformance check found: its figures,
// the problems that are not figures (a refused command, a wrong stop reason), or why it could not
// run (docs/conformance.md); and the series it measured, for the report's plots.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rlw/conformance/figure.hpp"
#include "rlw/conformance/series.hpp"

namespace rlw::conformance {

struct CheckOutcome {
  std::vector<Figure> figures;
  std::vector<std::string> problems;
  /// Why the check could not run (then it neither passes nor fails).
  std::optional<std::string> skipped;
  /// For the plots of the HTML report; no part of the verdict.
  std::vector<Series> series;

  /// Adds a figure; a figure of the same name already there keeps the worse of the two.
  void add(const Figure& figure);
  void addSeries(Series s) { series.push_back(std::move(s)); }
  /// No problem and every figure within its threshold.
  bool passed() const noexcept;
  /// The figure of that name, or nullptr.
  const Figure* find(const std::string& name) const noexcept;
};

}  // namespace rlw::conformance
