// rlw/calibration/focus_normal_fit.hpp — step 2 of the laser tool calibration (thesis 4.2.3,
// eq. 4.33–4.38), also the alignment of the combined procedure (4.4.1, conditions 1 and 3): the
// focus from the size of the pilot's reflection in the mirror against the head's height, and the
// mirror's normal from the reflection's drift.
//
// Focus (4.33–4.34): the spot area S(Δz). The thesis takes the smallest of a coarse scan, then
// fits a third-order polynomial to a fine scan "to include the effect of possible non-symmetries";
// its minimum is the root of S' = 0 with S'' > 0 inside the scanned range.
//
// Normal (4.35–4.38): the mirror, tilted so that its unit normal is m in P, mirrors the pilot's
// focus (the origin of P, a height h above it) to a virtual focus at −2h (m·z) m; as the head
// rises along z_P it moves by −2 m_z (m_x, m_y) per mm, which a telecentric camera sees as the
// reflection's drift a = (a_x, a_y) (mm per mm, in P). So sin 2θ = |a| for a tilt θ; the thesis'
// 2γ = arctan(a_y), 2β = arctan(a_x) agree to first order (they are exact where the camera sees the
// reflected beam's axis cross its focal plane) ("the factor 2 is caused by the fact that a
// mirror is used"). `drift_per_tilt` is the drift per radian of tilt: −2 for the telecentric
// model (the emulated camera), +2 for a camera that sees where the reflected beam's axis crosses
// its focal plane (docs/calibration.md, "The optics"). The head is aligned by turning z_P onto m.
#pragma once

#include <cstddef>
#include <span>

#include <Eigen/Core>

#include "rlw/core/result.hpp"

namespace rlw {

/// The index of the smallest area (the coarse scan). kInvalidArgument for an empty scan.
Result<std::size_t> smallestSpot(std::span<const double> areas);

struct FocusFit {
  double dz_min_mm = 0.0;         ///< the height of the smallest spot, in the scan's coordinates
  double residual_rms = 0.0;      ///< of the cubic, in the area's unit
};

/// The minimum of the third-order polynomial through (Δz_j, S_j) inside [min Δz, max Δz]; where
/// S' has no root with S'' > 0 there, the smaller end. kInvalidArgument for fewer than 5 points.
Result<FocusFit> cubicFocusFit(std::span<const double> dz_mm, std::span<const double> areas);

struct DriftFit {
  Eigen::Vector2d drift_mm_per_mm = Eigen::Vector2d::Zero();  ///< (a_x, a_y), eq. 4.35–4.36
  double residual_rms_mm = 0.0;
};

/// The straight lines through the reflection's positions (mm, in P) against the height.
/// kInvalidArgument for fewer than 3 points, kSingular for a single height.
Result<DriftFit> driftFit(std::span<const double> dz_mm, std::span<const Eigen::Vector2d> positions_mm);

/// The mirror's unit normal in P from the drift (eq. 4.37–4.38 exact for the model above).
Eigen::Vector3d mirrorNormalFromDrift(const Eigen::Vector2d& drift_mm_per_mm, double drift_per_tilt) noexcept;

}  // namespace rlw
