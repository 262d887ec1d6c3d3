// joint_controller.cpp — the second-order joint servo with velocity feed-forward, integrated by RK4
// against a cubic Hermite reference (rlw/emulator/joint_controller.hpp).
#include "rlw/emulator/joint_controller.hpp"

#include <cmath>

namespace rlw {

Status JointControllerConfig::validate() const noexcept {
  if (!(bandwidth_hz > 0.0) || !std::isfinite(bandwidth_hz)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "joint controller bandwidth {} Hz must be positive and finite", bandwidth_hz);
  }
  if (!(damping > 0.0) || !std::isfinite(damping)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "joint controller damping {} must be positive and finite", damping);
  }
  if (!(velocity_feedforward >= 0.0 && velocity_feedforward <= 1.0)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "joint controller velocity feed-forward {} must be in [0, 1]", velocity_feedforward);
  }
  if (substeps < 1 || substeps > 1000) {
    return Error::format(ErrorKind::kInvalidArgument, "joint controller substeps {} must be in [1, 1000]",
                         substeps);
  }
  return {};
}

JointController::JointController(const JointControllerConfig& config, Nanoseconds cycle_ns,
                                 const JointVector& q_rad) noexcept
    : omega_(2.0 * kPi * config.bandwidth_hz),
      damping_(config.damping),
      feedforward_(config.velocity_feedforward),
      substeps_(config.substeps),
      cycle_s_(nsToSeconds(cycle_ns)),
      q_(q_rad),
      qd_(JointVector::Zero()),
      r_(q_rad),
      rd_(JointVector::Zero()) {}

void JointController::follow(const JointVector& q_desired_rad, const JointVector& qd_desired_rad_s) noexcept {
  const double period = cycle_s_;
  // The reference r(u), u = τ / T in [0, 1], and its time derivative: the cubic Hermite from
  // (r_, rd_) to the new setpoint.
  const auto reference = [&](double u, JointVector& r, JointVector& rd) {
    const double u2 = u * u;
    const double u3 = u2 * u;
    // Written about r_, so that a reference at rest (same setpoint, no velocity) is exactly r_.
    r = r_ + (-2 * u3 + 3 * u2) * (q_desired_rad - r_) + (u3 - 2 * u2 + u) * period * rd_ +
        (u3 - u2) * period * qd_desired_rad_s;
    rd = (-6 * u2 + 6 * u) * (q_desired_rad - r_) / period + (3 * u2 - 4 * u + 1) * rd_ +
         (3 * u2 - 2 * u) * qd_desired_rad_s;
  };
  const double w2 = omega_ * omega_;
  const double c = 2.0 * damping_ * omega_;
  const auto acceleration = [&](const JointVector& q, const JointVector& qd, const JointVector& r,
                                const JointVector& rd) -> JointVector {
    return w2 * (r - q) + c * (feedforward_ * rd - qd);
  };
  const double h = period / substeps_;
  JointVector r0;
  JointVector rd0;
  JointVector rm;
  JointVector rdm;
  JointVector r1;
  JointVector rd1;
  reference(0.0, r0, rd0);
  for (int i = 0; i < substeps_; ++i) {
    reference((i + 0.5) / substeps_, rm, rdm);
    reference((i + 1.0) / substeps_, r1, rd1);
    const JointVector k1q = qd_;
    const JointVector k1v = acceleration(q_, qd_, r0, rd0);
    const JointVector k2q = qd_ + 0.5 * h * k1v;
    const JointVector k2v = acceleration(q_ + 0.5 * h * k1q, k2q, rm, rdm);
    const JointVector k3q = qd_ + 0.5 * h * k2v;
    const JointVector k3v = acceleration(q_ + 0.5 * h * k2q, k3q, rm, rdm);
    const JointVector k4q = qd_ + h * k3v;
    const JointVector k4v = acceleration(q_ + h * k3q, k4q, r1, rd1);
    q_ += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
    qd_ += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    r0 = r1;
    rd0 = rd1;
  }
  r_ = q_desired_rad;
  rd_ = qd_desired_rad_s;
}

void JointController::hold() noexcept {
  qd_.setZero();
  r_ = q_;
  rd_.setZero();
}

}  // namespace rlw
