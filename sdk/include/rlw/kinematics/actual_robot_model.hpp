// rlw/kinematics/actual_robot_model.hpp — "actual" robot models for simulation: the geometry the
// simulated robot really has, as opposed to the nominal model its controller uses (thesis 3.5.3,
// 5.6.3, 4.3.5).
//
// Three error models after De Roo (2003), each on the modified-DH chain of MdhChain::nominal():
//   encoder offsets  θ0 errors; each joint gets ±U(0.5 m, 1.5 m), so the mean |offset| is m
//                    (default m = 0.06°, the thesis' average, about 0.5 mm at the flange of an RX90)
//   arm lengths      d and r errors, N(0, σ) with σ = 0.3 mm by default: D3, RL4, D6 and the
//                    nominally zero offsets d2, r3, d4; the orientation of the flange is unchanged
//   link angles      α errors, N(0, σ) with σ = 0.03° by default, on all six links
// With zero errors an actual model equals the nominal DGM (to 1e-9 mm; proven by a test). The
// magnitudes other than the encoder offsets are RLW's choice (the thesis gives none); see
// docs/kinematics.md.
#pragma once

#include <cstdint>
#include <string_view>

#include "rlw/core/result.hpp"
#include "rlw/kinematics/mdh_chain.hpp"

namespace rlw {

enum class ActualModelKind { kNominal, kEncoderOffsets, kArmLengths, kLinkAngles };

/// "nominal", "encoder-offsets", "arm-lengths", "link-angles".
std::string_view toString(ActualModelKind kind) noexcept;
Result<ActualModelKind> actualModelKindFromName(std::string_view name);

struct ActualModelMagnitudes {
  double encoder_offset_mean_abs_rad = 0.06 * 3.14159265358979323846 / 180.0;
  double arm_length_sigma_mm = 0.3;
  double link_angle_sigma_rad = 0.03 * 3.14159265358979323846 / 180.0;
};

class ActualRobotModel {
 public:
  /// The nominal geometry as an actual model (no errors).
  static ActualRobotModel nominal(const RobotGeometry& geometry) noexcept;
  /// A seeded random model of the given kind: the same seed gives the same model.
  static ActualRobotModel generate(const RobotGeometry& geometry, ActualModelKind kind,
                                   std::uint64_t seed, const ActualModelMagnitudes& magnitudes = {}) noexcept;
  /// A model with explicit chain parameters (for identified models).
  ActualRobotModel(ActualModelKind kind, const RobotGeometry& nominal_geometry, const MdhChain& chain) noexcept
      : kind_(kind), nominal_(MdhChain::nominal(nominal_geometry)), chain_(chain) {}

  ActualModelKind kind() const noexcept { return kind_; }
  const MdhChain& chain() const noexcept { return chain_; }
  /// The nominal chain the errors are measured from (MdhChain::nominal of the nominal geometry).
  const MdhChain& nominalChain() const noexcept { return nominal_; }
  /// The actual flange pose T_B_N^a for joint positions q.
  Pose dgm(const JointVector& q) const noexcept { return chain_.dgm(q); }
  /// Parameter differences from the nominal chain, link by link.
  std::array<MdhLink, kJointCount> errors() const noexcept;
  /// Difference of the flange offset D6 from nominal, in mm.
  double flangeOffsetError() const noexcept { return chain_.flangeOffsetMm() - nominal_.flangeOffsetMm(); }

 private:
  ActualModelKind kind_;
  MdhChain nominal_;
  MdhChain chain_;
};

}  // namespace rlw
