// rlw/teaching/teaching_parameters.hpp — the teaching algorithms of thesis 5.3 and their
// parameters, with table 5.2's values as defaults.
#pragma once

#include <string_view>

#include "rlw/core/result.hpp"

namespace rlw {

enum class TeachingAlgorithm { kTractrix, kPolyfit };
/// "tractrix", "polyfit".
std::string_view toString(TeachingAlgorithm algorithm) noexcept;
/// kNotFound listing the names allowed.
Result<TeachingAlgorithm> teachingAlgorithmFromName(std::string_view name);

/// The adapted tractrix algorithm (5.3.1, eq. 5.4–5.6); table 5.2: Δs = 2 mm, K_α = K_β = 0.25.
struct TractrixParameters {
  double step_mm = 2.0;   ///< Δs
  double k_alpha = 0.25;  ///< K_α ∈ [0, 1]: the share of the measured turn about z taken
  double k_beta = 0.25;   ///< K_β ∈ [0, 1]: the same about y
  Status validate() const noexcept;
};

/// The polyfit algorithm (5.3.2, eq. 5.7–5.15); table 5.2: Δs = 2 mm, n = 1, m = 6, K_γ = 0.25.
struct PolyfitParameters {
  double step_mm = 2.0;   ///< Δs
  int order = 1;          ///< n, the polynomial's order
  int points = 6;         ///< m: the fit uses the last m + 1 seam locations
  double k_gamma = 0.25;  ///< K_γ ∈ [0, 1]: 0 keeps the orientation, 1 takes the predicted one
  Status validate() const noexcept;
};

}  // namespace rlw
