// rlw/kinematics/first_order_igm_correction.hpp — the first-order correction of the nominal IGM with
// an identified ("actual") geometric model, which thesis 7.2 proposes for the real-time control
// loop: "the nominal IGM is used to compute the nominal value of the robot joints; using these with
// the actual DGM, a Cartesian deviation is computed, which is used to compute the actual robot
// joint values" — twice the nominal IGM and once the actual DGM per setpoint, a fixed amount of
// work, where an iterative actual IGM would not be.
//
// Derivation. Let T = DGM_n(q_n) be the flange pose a setpoint asks for (q_n its nominal IGM) and
// E(q) = DGM_n(q)⁻¹ · DGM_a(q) the model's error in the flange frame. Wanted: q with
// DGM_a(q) = DGM_n(q) · E(q) = T. Taking E as constant near q_n (first order), q is the nominal IGM
// of X with X · E(q_n) = T:
//   X = T · E(q_n)⁻¹ = T · DGM_a(q_n)⁻¹ · T,      q_c = IGM_n(X)   (same configuration, nearest q_n).
// The error left is E(q_n)⁻¹ E(q_c) − I: the change of the model error over the correction, a
// micrometre for errors of tenths of a millimetre (test FirstOrderIgmCorrection.*).
#pragma once

#include "rlw/core/result.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/kinematics/joint_vector.hpp"
#include "rlw/kinematics/robot_spec.hpp"

namespace rlw {

/// A model that stands for an imperfect identification of `actual`: each of its parameters (α, d,
/// θ0, r of every link and the flange offset) keeps `error_left` of its error from nominal (thesis
/// 7.2 in emulation: 0.1). `error_left` in [0, 1]: 0 is `actual` itself, 1 the nominal model.
ActualRobotModel partiallyIdentifiedModel(const RobotGeometry& nominal, const ActualRobotModel& actual,
                                          double error_left) noexcept;

class FirstOrderIgmCorrection {
 public:
  /// kInvalidArgument for a bad spec.
  static Result<FirstOrderIgmCorrection> create(const RobotSpec& nominal, const ActualRobotModel& identified);

  /// q_c = IGM_n(T · DGM_a(q_n)⁻¹ · T) with T = DGM_n(q_n), in q_n's configuration and nearest to it
  /// (so joints 4 and 6 never jump by 2π). The errors of the IGM (kUnreachable, kJointLimit) when X
  /// cannot be reached. Never allocates.
  Result<JointVector> correct(const JointVector& q_nominal) const noexcept;
  /// The nominal joints whose correction is `q_corrected` (fixed-point iteration, at most 8 steps,
  /// to 1e-12 rad): where a controller that corrects its setpoints must believe an arm at
  /// `q_corrected` to be. Never allocates.
  Result<JointVector> uncorrect(const JointVector& q_corrected) const noexcept;

  const ActualRobotModel& model() const noexcept { return identified_; }
  const RobotSpec& nominal() const noexcept { return nominal_; }

 private:
  FirstOrderIgmCorrection(const RobotSpec& nominal, const ActualRobotModel& identified) noexcept
      : nominal_(nominal), identified_(identified) {}
  RobotSpec nominal_;
  ActualRobotModel identified_;
};

}  // namespace rlw
