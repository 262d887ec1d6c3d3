// joint_controller.cpp — the second-order joint servo with velocity feed-forward and the elastic link
// it drives, integrated together by RK4 against a cubic Hermite reference
// (rlw/emulator/joint_controller.hpp).
#include "rlw/emulator/joint_controller.hpp"

#include <cmath>

namespace rlw {
namespace {

JointElasticityConfig rigidLinks() noexcept {
  JointElasticityConfig rigid;
  rigid.enabled = false;
  return rigid;
}

}  // namespace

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
    : JointController(config, rigidLinks(), cycle_ns, q_rad) {}

JointController::JointController(const JointControllerConfig& config, const JointElasticityConfig& elasticity,
                                 Nanoseconds cycle_ns, const JointVector& q_rad) noexcept
    : omega_(2.0 * kPi * config.bandwidth_hz),
      damping_(config.damping),
      feedforward_(config.velocity_feedforward),
      substeps_(config.substeps),
      cycle_s_(nsToSeconds(cycle_ns)),
      q_(q_rad),
      qd_(JointVector::Zero()),
      r_(q_rad),
      rd_(JointVector::Zero()),
      elastic_(elasticity.enabled),
      link_omega_(2.0 * kPi * elasticity.natural_frequency_hz),
      link_damping_(elasticity.damping_ratio),
      ql_(q_rad),
      qld_(JointVector::Zero()) {}

JointVector JointController::linkAcceleration(const JointVector& q, const JointVector& qd,
                                              const JointVector& ql, const JointVector& qld) const noexcept {
  return link_omega_ * link_omega_ * (q - ql) + 2.0 * link_damping_ * link_omega_ * (qd - qld);
}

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
    if (elastic_) {
      // The link, driven by the motor's state at each RK4 stage: one RK4 step of the whole system.
      const JointVector l1q = qld_;
      const JointVector l1v = linkAcceleration(q_, qd_, ql_, qld_);
      const JointVector l2q = qld_ + 0.5 * h * l1v;
      const JointVector l2v = linkAcceleration(q_ + 0.5 * h * k1q, k2q, ql_ + 0.5 * h * l1q, l2q);
      const JointVector l3q = qld_ + 0.5 * h * l2v;
      const JointVector l3v = linkAcceleration(q_ + 0.5 * h * k2q, k3q, ql_ + 0.5 * h * l2q, l3q);
      const JointVector l4q = qld_ + h * l3v;
      const JointVector l4v = linkAcceleration(q_ + h * k3q, k4q, ql_ + h * l3q, l4q);
      ql_ += h / 6.0 * (l1q + 2.0 * l2q + 2.0 * l3q + l4q);
      qld_ += h / 6.0 * (l1v + 2.0 * l2v + 2.0 * l3v + l4v);
    }
    q_ += h / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q);
    qd_ += h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
    r0 = r1;
    rd0 = rd1;
  }
  r_ = q_desired_rad;
  rd_ = qd_desired_rad_s;
}

void JointController::hold() noexcept {
  brake();
  if (!elastic_) return;
  // The motor stands still; the link swings about it until its damping has settled it.
  const double h = cycle_s_ / substeps_;
  for (int i = 0; i < substeps_; ++i) {
    const JointVector l1q = qld_;
    const JointVector l1v = linkAcceleration(q_, qd_, ql_, qld_);
    const JointVector l2q = qld_ + 0.5 * h * l1v;
    const JointVector l2v = linkAcceleration(q_, qd_, ql_ + 0.5 * h * l1q, l2q);
    const JointVector l3q = qld_ + 0.5 * h * l2v;
    const JointVector l3v = linkAcceleration(q_, qd_, ql_ + 0.5 * h * l2q, l3q);
    const JointVector l4q = qld_ + h * l3v;
    const JointVector l4v = linkAcceleration(q_, qd_, ql_ + h * l3q, l4q);
    ql_ += h / 6.0 * (l1q + 2.0 * l2q + 2.0 * l3q + l4q);
    qld_ += h / 6.0 * (l1v + 2.0 * l2v + 2.0 * l3v + l4v);
  }
}

void JointController::brake() noexcept {
  qd_.setZero();
  r_ = q_;
  rd_.setZero();
}

}  // namespace rlw
