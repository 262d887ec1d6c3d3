// oscillation.cpp — the time-parameterised sine motion of the synchronisation experiment
// (rlw/motion/oscillation.hpp; thesis 6.5.2).
#include "rlw/motion/oscillation.hpp"

#include <cmath>

#include <Eigen/LU>

#include "rlw/kinematics/dgm.hpp"
#include "rlw/kinematics/igm.hpp"
#include "rlw/kinematics/jacobian.hpp"

namespace rlw {

Status OscillationMove::validate() const noexcept {
  if (!(axis.norm() > 1e-9) || !axis.allFinite() || !(amplitude_mm > 0.0) || !std::isfinite(amplitude_mm) ||
      !(frequency_hz > 0.0) || !std::isfinite(frequency_hz) || periods < 3) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "oscillation: give a non-zero axis, a positive amplitude ({} mm) and frequency ({} Hz), and "
                         "at least 3 periods ({})",
                         amplitude_mm, frequency_hz, periods);
  }
  // periods / f is the work plan() does (one IGM per cycle) and a number of cycles in an int.
  if (!(periods / frequency_hz <= kMaxDurationS)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "oscillation: {} periods at {} Hz last {:.4g} s; at most {} s (fewer periods, or a higher "
                         "frequency)",
                         periods, frequency_hz, periods / frequency_hz, kMaxDurationS);
  }
  return {};
}

double Oscillation::displacementMm(double t_s) const noexcept {
  const double period = 1.0 / move_.frequency_hz;
  double envelope = 1.0;
  if (t_s <= 0.0 || t_s >= duration_s_) return 0.0;
  if (t_s < period) envelope = 0.5 * (1.0 - std::cos(kPi * t_s / period));
  if (t_s > duration_s_ - period) envelope = 0.5 * (1.0 - std::cos(kPi * (duration_s_ - t_s) / period));
  return move_.amplitude_mm * envelope * std::sin(2.0 * kPi * move_.frequency_hz * t_s);
}

Result<JointVector> Oscillation::jointsAt(double t_s, const JointVector& reference) const noexcept {
  const Pose T_F_T = T_F_T0_ * Pose::translation(move_.axis * displacementMm(t_s));
  return igm(spec_, T_B_F_ * T_F_T * T_T_N_, configuration_, reference);
}

Result<Oscillation> Oscillation::plan(const RobotSpec& spec, const Tool& tool, const Frame& frame,
                                      const JointVector& q_start, const OscillationMove& move, Nanoseconds cycle_ns) {
  if (const Status valid = move.validate(); !valid) return valid.error();
  Oscillation o;
  o.spec_ = spec;
  o.T_B_F_ = frame.T_B_F;
  o.T_T_N_ = tool.T_N_T.inverse();
  o.T_F_T0_ = frame.T_B_F.inverse() * dgm(spec.geometry, q_start) * tool.T_N_T;
  o.configuration_ = configurationOf(spec.geometry, q_start);
  o.move_ = move;
  o.move_.axis.normalize();
  o.ts_ = nsToSeconds(cycle_ns);
  o.duration_s_ = move.periods / move.frequency_hz;
  o.q_ = q_start;
  // Check every setpoint: in reach and range, and within the joint velocity and acceleration limits.
  JointVector q = q_start;
  JointVector qd = JointVector::Zero();
  if (!(o.ts_ > 0.0)) return Error(ErrorKind::kInvalidArgument, "oscillation: the cycle must be positive");
  const int cycles = static_cast<int>(std::ceil(o.duration_s_ / o.ts_));
  for (int k = 1; k <= cycles; ++k) {
    const double t = std::min(k * o.ts_, o.duration_s_);
    const Result<JointVector> next = o.jointsAt(t, q);
    if (!next.ok()) {
      return Error::format(next.error().kind(), "the oscillation leaves the {} configuration at t = {:.3f} s: {}",
                           toString(o.configuration_), t, next.error().message());
    }
    const JointVector qd_next = (*next - q) / o.ts_;
    for (int j = 0; j < kJointCount; ++j) {
      const double v = std::abs(qd_next[j]);
      const double a = std::abs(qd_next[j] - qd[j]) / o.ts_;
      if (v > spec.limits.max_velocity_rad_s[j] || a > spec.limits.max_acceleration_rad_s2[j]) {
        return Error::format(ErrorKind::kJointLimit,
                             "the oscillation needs joint {} at {:.1f} deg/s and {:.0f} deg/s^2 at t = {:.3f} s; its "
                             "limits are {:.1f} deg/s and {:.0f} deg/s^2: lower the amplitude or the frequency",
                             j + 1, radToDeg(v), radToDeg(a), t, radToDeg(spec.limits.max_velocity_rad_s[j]),
                             radToDeg(spec.limits.max_acceleration_rad_s2[j]));
      }
    }
    q = *next;
    qd = qd_next;
  }
  return o;
}

void Oscillation::stop(double ramp_s) noexcept {
  if (done_ || rate_step_ > 0.0) return;
  rate_step_ = ts_ / std::max(ramp_s, ts_);
}

Setpoint Oscillation::next() noexcept {
  Setpoint sp;
  double speed = 0.0;  // dy/dt
  if (!done_) {
    const double previous_rate = rate_;
    rate_ = std::max(0.0, rate_ - rate_step_);
    t_ = std::min(t_ + 0.5 * (previous_rate + rate_) * ts_, duration_s_);
    const Result<JointVector> q = jointsAt(t_, q_);
    if (q.ok()) q_ = *q;  // planned: always ok
    done_ = t_ >= duration_s_ || rate_ == 0.0;
    const double h = 1e-6;
    speed = done_ ? 0.0 : rate_ * (displacementMm(t_ + h) - displacementMm(t_ - h)) / (2.0 * h);
  }
  sp.T_F_T = T_F_T0_ * Pose::translation(move_.axis * displacementMm(t_));
  // q̇ = J⁻¹ ẋ, ẋ the tool's velocity along its axis, in the base frame.
  Eigen::Matrix<double, 6, 1> xdot = Eigen::Matrix<double, 6, 1>::Zero();
  xdot.head<3>() = T_B_F_.transformVector(sp.T_F_T.transformVector(move_.axis)) * speed;
  const Eigen::PartialPivLU<Jacobian> lu(geometricJacobian(spec_.geometry, q_, T_T_N_.inverse()));
  sp.qd_rad_s = JointVector(lu.solve(xdot));
  sp.q_rad = q_;
  sp.linear_speed_mm_s = std::abs(speed);
  sp.moving = !done_;
  return sp;
}

}  // namespace rlw
