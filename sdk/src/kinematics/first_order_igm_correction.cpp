// first_order_igm_correction.cpp — the nominal IGM corrected to first order with an identified DGM
// (rlw/kinematics/first_order_igm_correction.hpp; thesis 7.2).
#include "rlw/kinematics/first_order_igm_correction.hpp"

#include <algorithm>

#include "rlw/kinematics/configuration.hpp"
#include "rlw/kinematics/dgm.hpp"
#include "rlw/kinematics/igm.hpp"

namespace rlw {

ActualRobotModel partiallyIdentifiedModel(const RobotGeometry& nominal, const ActualRobotModel& actual,
                                          double error_left) noexcept {
  const double keep = 1.0 - std::clamp(error_left, 0.0, 1.0);  // the share of each error identified
  MdhChain chain = MdhChain::nominal(nominal);
  const std::array<MdhLink, kJointCount> errors = actual.errors();
  for (std::size_t j = 0; j < errors.size(); ++j) {
    MdhLink& l = chain.links()[j];
    l.alpha_rad += keep * errors[j].alpha_rad;
    l.d_mm += keep * errors[j].d_mm;
    l.theta0_rad += keep * errors[j].theta0_rad;
    l.r_mm += keep * errors[j].r_mm;
  }
  chain.setFlangeOffsetMm(chain.flangeOffsetMm() + keep * actual.flangeOffsetError());
  return {actual.kind(), nominal, chain};
}

Result<FirstOrderIgmCorrection> FirstOrderIgmCorrection::create(const RobotSpec& nominal,
                                                                const ActualRobotModel& identified) {
  if (const Status valid = nominal.validate(); !valid) return valid.error();
  return FirstOrderIgmCorrection(nominal, identified);
}

Result<JointVector> FirstOrderIgmCorrection::correct(const JointVector& q_nominal) const noexcept {
  const Pose T = dgm(nominal_.geometry, q_nominal);  // the pose the setpoint asks for
  const Pose T_actual = identified_.dgm(q_nominal);   // where the arm would really go
  const Pose X = T * T_actual.inverse() * T;          // T · E(q_n)⁻¹
  return igm(nominal_, X, configurationOf(nominal_.geometry, q_nominal), q_nominal);
}

Result<JointVector> FirstOrderIgmCorrection::uncorrect(const JointVector& q_corrected) const noexcept {
  // q_n = q_c − δ(q_n), δ(q) = correct(q) − q: a contraction, δ changes by ~1e-3 of q's change.
  JointVector q = q_corrected;
  for (int i = 0; i < 8; ++i) {
    const Result<JointVector> c = correct(q);
    if (!c.ok()) return c.error();
    const JointVector next = q - (*c - q_corrected);
    const double step = (next - q).cwiseAbs().maxCoeff();
    q = next;
    if (step < 1e-12) break;
  }
  return q;
}

}  // namespace rlw
