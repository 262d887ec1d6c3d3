// trajectory_generator.cpp — the real-time Setpoint Generator and Tool Trajectory Buffer
// (rlw/motion/trajectory_generator.hpp; thesis 6.3–6.4 with its errata, docs/errata.md; docs/motion.md).
#include "rlw/motion/trajectory_generator.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/LU>

#include "rlw/geometry/cubic_segment.hpp"
#include "rlw/geometry/quaternion.hpp"
#include "rlw/kinematics/dgm.hpp"
#include "rlw/kinematics/igm.hpp"
#include "rlw/kinematics/jacobian.hpp"
#include "rlw/motion/location_tangents.hpp"

namespace rlw {
namespace {

constexpr int kMaxSamplesPerSegment = 16;
constexpr double kSampleSpacingMm = 2.0;      // of path parameter s between profile samples
constexpr double kMinKnotSpacingMm = 1e-6;    // locations closer than this coincide
constexpr double kSampleTurnRad = 0.035;      // and every ≤ 2° of rotation
constexpr double kChangeShare = 0.5;          // of each acceleration bound kept for d|dx/ds|/ds terms
constexpr double kMaxJointStepRad = 0.35;     // a joint turning more between two samples means the
                                              // path passes a singularity of the configuration
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kHistory = 3;         // locations kept behind the tool: the tangent windows reach back 3

// n − k, or 0.
std::uint64_t back(std::uint64_t n, std::uint64_t k) noexcept { return n > k ? n - k : 0; }

// The path parameter moves by the trapezoidal rule, s_k+1 = s_k + Ts (σ_k + σ_k+1) / 2, so that a
// constant deceleration follows the continuous braking curve exactly and the reported joint
// velocities are consistent with the joint positions (docs/motion.md).

// Largest σ_k+1 such that, after this step, braking at α still slows to `beta` within the distance
// d from s_k: d − Ts (σ_k + σ')/2 ≥ (σ'² − β²) / 2α, solved for σ' — or β itself, which is never
// too fast for a place that lies at β or beyond.
double brakeCap(double beta, double alpha, double d, double sigma, double ts) noexcept {
  const double at = alpha * ts;
  const double c = beta * beta + 2.0 * alpha * d - at * sigma;
  if (c <= 0.0) return beta;
  return std::max(beta, 0.5 * (-at + std::sqrt(at * at + 4.0 * c)));
}

// The exact discrete braking law (the corrected eq. 6.22/6.24, discretised). A discrete stop from σ
// with m = ⌊σ / αTs⌋ decrements of α·Ts and one last partial one r = σ − m α Ts covers
//   D(σ) = Ts (m σ − α Ts m² / 2 + r / 2)
// (trapezoidal rule). The law returns the σ_k+1 whose stop ends exactly on the target, d ahead of
// s_k, when moving at σ_k now: d − Ts (σ_k + σ') / 2 = D(σ'), linear in σ' for a fixed m.
double endLaw(double d, double sigma, double alpha, double ts) noexcept {
  const double budget = d - 0.5 * ts * sigma;
  if (budget <= 0.0) return 0.0;
  const double at = alpha * ts;
  double m = std::floor(std::sqrt(2.0 * budget * alpha) / at);  // the continuous law's guess
  for (int tries = 0; tries < 8; ++tries) {
    const double candidate = (budget + alpha * ts * ts * m * (m + 1.0) / 2.0) / (ts * (m + 1.0));
    if (candidate < m * at && m > 0.0) {
      m -= 1.0;
    } else if (candidate >= (m + 1.0) * at) {
      m += 1.0;
    } else {
      return candidate;
    }
  }
  return (budget + alpha * ts * ts * m * (m + 1.0) / 2.0) / (ts * (m + 1.0));
}

}  // namespace

class TrajectoryGenerator::Impl {
  struct Location {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    MotionDescriptor motion;
    Equipment equipment;
    double s = 0.0;                                   // path parameter of this location
    JointVector joints = JointVector::Zero();
    Eigen::Vector3d tangent = Eigen::Vector3d::Zero();  // dp/ds: unit, or zero where the position rests
    Eigen::Vector3d rate = Eigen::Vector3d::Zero();     // body angular velocity per unit s
    bool frozen = false;  // tangent and rate fixed: a segment that uses them has been entered
  };

  struct Sample {
    double s = 0.0;
    double sigma_lim = 0.0;        // largest ds/dt here
    double sigma_rest = 0.0;       // the same without the linear and angular speed bounds, which the
                                   // cycle evaluates exactly where each step ends
    double alpha_acc = 0.0;        // largest d(ds/dt)/dt, speeding up
    double alpha_dec = 0.0;        // largest deceleration, all bounds
    double alpha_dec_path = 0.0;   // the descriptor's bounds only (scaled for the emergency ramp)
    double alpha_dec_joint = 0.0;  // the joints' bounds only
    double beta = 0.0;             // the braking profile: largest ds/dt here that can still slow down in time
    Eigen::Vector3d rate_s = Eigen::Vector3d::Zero();  // body angular velocity per unit s
  };

  struct Segment {
    CubicSegment position;
    Eigen::Quaterniond q0 = Eigen::Quaterniond::Identity();
    Eigen::Quaterniond q1 = Eigen::Quaterniond::Identity();
    Eigen::Quaterniond a = Eigen::Quaterniond::Identity();  // squad intermediate at the start
    Eigen::Vector3d log_q0_q1 = Eigen::Vector3d::Zero();    // log(q0⁻¹ q1) and log(a⁻¹ b), so that
    Eigen::Vector3d log_a_b = Eigen::Vector3d::Zero();      // the cycle evaluates squad with one log
    Eigen::Quaterniond b = Eigen::Quaterniond::Identity();  // and at the end
    double delta = 1.0;
    int samples = 2;  // K: samples 0…K at λ = j / K
    std::array<Sample, kMaxSamplesPerSegment + 1> profile{};
    int blocked = -1;  // first sample the configuration cannot reach, or −1
    Error blocked_error{ErrorKind::kInternal, ""};
  };

 public:
  Impl(const RobotSpec& spec, const TrajectoryGeneratorConfig& config)
      : spec_(spec),
        config_(config),
        ts_(nsToSeconds(config.cycle_ns)),
        locations_(config.capacity + kHistory),
        segments_(config.capacity) {}

  Status start(const Tool& tool, const Frame& frame, const Configuration& configuration, const JointVector& q_now,
               std::span<const PathPoint> points);
  Status append(std::span<const PathPoint> points);
  void stop(bool emergency) noexcept;
  bool cycle(Setpoint& sp) noexcept;

  bool active() const noexcept { return active_; }
  bool deceleratingToEnd() const noexcept { return active_ && decelerating_; }
  std::size_t room() const noexcept { return config_.capacity - static_cast<std::size_t>(end_ - first_); }
  const std::optional<Error>& error() const noexcept { return error_; }
  bool stopped() const noexcept { return stopped_; }

 private:
  Location& location(std::uint64_t k) noexcept { return locations_[k % locations_.size()]; }
  Segment& segment(std::uint64_t k) noexcept { return segments_[k % config_.capacity]; }

  Pose flangeOf(const Pose& T_F_T) const noexcept { return T_B_F_ * T_F_T * T_T_N_; }
  Status appendLocations(std::span<const PathPoint> points);
  bool entered(std::uint64_t k) noexcept { return k < current_ || (k == current_ && location(k + 1).frozen); }
  void replan(std::uint64_t from) noexcept;
  void computeTangent(std::uint64_t k) noexcept;
  void computeRate(std::uint64_t k) noexcept;
  void computeSegment(std::uint64_t k) noexcept;
  double speedCap(double s_at) noexcept;
  struct StepProfile {
    double alpha_acc = kInfinity;
    double alpha_dec = kInfinity;
    double sigma_rest = kInfinity;
  };
  StepProfile stepProfile(double s0, double s1) noexcept;
  void propagateBraking(std::uint64_t earliest_changed) noexcept;
  void updateTarget() noexcept;
  void finish() noexcept;
  // squad(q0, q1, a, b, λ) (eq. 6.11) = slerp(slerp(q0, q1, λ), slerp(a, b, λ), 2λ(1 − λ)), with the
  // two outer slerps' logarithms computed once per segment.
  static Eigen::Quaterniond orientationAt(const Segment& g, double lambda) noexcept {
    const Eigen::Quaterniond p = g.q0 * quaternionExp(lambda * g.log_q0_q1);
    const Eigen::Quaterniond r = g.a * quaternionExp(lambda * g.log_a_b);
    Eigen::Quaterniond q = p * quaternionExp(2.0 * lambda * (1.0 - lambda) * quaternionLog(p.conjugate() * r));
    q.normalize();
    return q;
  }
  Pose poseAt(const Segment& g, double lambda) const noexcept {
    return {g.position.value(lambda), orientationAt(g, lambda)};
  }

  RobotSpec spec_;
  TrajectoryGeneratorConfig config_;
  double ts_;
  std::vector<Location> locations_;
  std::vector<Segment> segments_;
  std::uint64_t first_ = 0;  // oldest location kept
  std::uint64_t end_ = 0;    // one past the last location

  Tool tool_;
  Pose T_B_F_;
  Pose T_T_N_;
  Configuration configuration_;

  bool active_ = false;
  bool decelerating_ = false;
  bool stopping_ = false;
  bool emergency_ = false;
  bool stopped_ = false;
  std::optional<Error> error_;

  std::uint64_t current_ = 0;  // the segment the tool is in
  double s_ = 0.0;
  double sigma_ = 0.0;
  double s_target_ = 0.0;      // where the tool comes to rest: the last location, or before a blocked sample
  double alpha_end_ = 1.0;     // the deceleration of the final braking
  std::uint64_t next_equipment_ = 0;
  Equipment equipment_;
  JointVector q_ = JointVector::Zero();
  JointVector qd_ = JointVector::Zero();
  Pose T_F_T_;
};

Status TrajectoryGenerator::Impl::start(const Tool& tool, const Frame& frame, const Configuration& configuration,
                                        const JointVector& q_now, std::span<const PathPoint> points) {
  if (active_) return Error(ErrorKind::kRefused, "a trajectory is running; append to it, or stop it first");
  if (points.empty()) return Error(ErrorKind::kInvalidArgument, "a trajectory needs at least one location");
  // The trajectory starts at the tool's current pose, at rest.
  const Pose T_B_F = frame.T_B_F;
  const Pose T_F_T0 = T_B_F.inverse() * dgm(spec_.geometry, q_now) * tool.T_N_T;
  // A first location equal to the current pose is the start itself.
  std::span<const PathPoint> rest = points;
  Equipment start_equipment;
  if (rest.front().T_F_T.distanceTo(T_F_T0) < kMinKnotSpacingMm && rest.front().T_F_T.angleTo(T_F_T0) < 1e-9) {
    start_equipment = rest.front().equipment;
    rest = rest.subspan(1);
  }
  if (rest.size() + 1 > config_.capacity) {
    return Error::format(ErrorKind::kRefused, "{} locations do not fit the Tool Trajectory Buffer of {}", rest.size() + 1,
                         config_.capacity);
  }
  // Commit the frame, tool and start; roll back if the locations are refused.
  const Tool old_tool = tool_;
  const Pose old_T_B_F = T_B_F_;
  const Pose old_T_T_N = T_T_N_;
  const Configuration old_configuration = configuration_;
  tool_ = tool;
  T_B_F_ = T_B_F;
  T_T_N_ = tool.T_N_T.inverse();
  configuration_ = configuration;
  first_ = end_ = 0;
  Location& l0 = location(0);
  l0 = Location{};
  l0.p = T_F_T0.position();
  l0.q = T_F_T0.orientation();
  l0.joints = q_now;
  l0.equipment = start_equipment;
  end_ = 1;
  current_ = 0;
  s_ = 0.0;
  sigma_ = 0.0;
  if (rest.empty()) {
    first_ = end_ = 0;
    tool_ = old_tool;
    T_B_F_ = old_T_B_F;
    T_T_N_ = old_T_T_N;
    configuration_ = old_configuration;
    return Error(ErrorKind::kInvalidArgument, "the trajectory's only location is where the tool already is");
  }
  if (const Status appended = appendLocations(rest); !appended) {
    first_ = end_ = 0;
    tool_ = old_tool;
    T_B_F_ = old_T_B_F;
    T_T_N_ = old_T_T_N;
    configuration_ = old_configuration;
    return appended;
  }
  active_ = true;
  decelerating_ = stopping_ = emergency_ = stopped_ = false;
  error_.reset();
  next_equipment_ = 1;
  equipment_ = start_equipment;
  q_ = q_now;
  qd_.setZero();
  T_F_T_ = T_F_T0;
  return {};
}

Status TrajectoryGenerator::Impl::append(std::span<const PathPoint> points) {
  if (!active_) return Error(ErrorKind::kRefused, "no trajectory is running; start one first");
  if (stopping_) return Error(ErrorKind::kRefused, "the trajectory is stopping; its remaining locations are discarded");
  if (decelerating_) {
    return Error::format(ErrorKind::kRefused,
                         "the final deceleration to the last location has begun ({:.3f} mm of path to go); the "
                         "motion ends there",
                         s_target_ - s_);
  }
  if (segment(end_ - 2).blocked >= 0 || s_target_ < location(end_ - 1).s) {
    return Error::format(ErrorKind::kRefused, "the trajectory cannot continue past its stop point: {}",
                         error_ ? error_->message() : std::string_view("the path is blocked"));
  }
  if (points.empty()) return {};
  return appendLocations(points);
}

Status TrajectoryGenerator::Impl::appendLocations(std::span<const PathPoint> points) {
  const std::size_t used = static_cast<std::size_t>(end_ - first_);
  if (used + points.size() > config_.capacity) {
    return Error::format(ErrorKind::kRefused,
                         "no room for {} locations: the Tool Trajectory Buffer holds {} and has {} free; wait "
                         "until the robot has passed more",
                         points.size(), config_.capacity, config_.capacity - used);
  }
  // Check everything before anything changes: descriptors, spacing, reachability of each location.
  std::vector<Location> fresh;
  fresh.reserve(points.size());
  const Location* previous = &location(end_ - 1);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const PathPoint& point = points[i];
    if (const Status valid = point.motion.validate(); !valid) {
      return Error::format(ErrorKind::kInvalidArgument, "location {}: {}", i, valid.error().message());
    }
    Location l;
    l.p = point.T_F_T.position();
    l.q = alignHemisphere(point.T_F_T.orientation(), previous->q);
    l.motion = point.motion;
    l.equipment = point.equipment;
    const double chord = (l.p - previous->p).norm();
    const double turn = angularDistance(previous->q, l.q);
    if (std::hypot(chord, TrajectoryGenerator::kRotationLengthMm * turn) < kMinKnotSpacingMm) {
      return Error::format(ErrorKind::kInvalidArgument,
                           "location {} coincides with the one before it ({:.2e} mm, {:.2e} deg apart); give "
                           "distinct locations",
                           i, chord, radToDeg(turn));
    }
    const Result<JointVector> q = igm(spec_, flangeOf(point.T_F_T), configuration_, previous->joints);
    if (!q.ok()) {
      return Error::format(q.error().kind(), "location {} cannot be reached in the {} configuration: {}", i,
                           toString(configuration_), q.error().message());
    }
    l.joints = *q;
    fresh.push_back(l);
    previous = &fresh.back();
  }

  // Commit, then plan again what the new locations change.
  const std::uint64_t old_last = end_ - 1;
  for (const Location& l : fresh) location(end_++) = l;
  replan(old_last);
  return {};
}

// What a new location changes, and the order it is derived in (docs/motion.md, "Path shape"): the
// tangent at a location depends on the positions of the three on either side; a segment's knot
// spacing on the tangents at its ends; a location's rate on the spacings of the two segments on
// either side; a segment on the tangents, rates and spacing at its ends. `from` is the first
// location whose neighbourhood changed. Nothing the tool has entered changes.
void TrajectoryGenerator::Impl::replan(std::uint64_t from) noexcept {
  for (std::uint64_t k = std::max(current_, back(from, 3)); k < end_; ++k) computeTangent(k);
  // The ends mirror their neighbour's tangent, so they come after the inner locations.
  if (end_ >= 2) {
    Location& last = location(end_ - 1);
    if (!last.frozen) last.tangent = endTangent(last.p - location(end_ - 2).p, location(end_ - 2).tangent);
    Location& first = location(0);
    if (current_ == 0 && !first.frozen) first.tangent = endTangent(location(1).p - first.p, location(1).tangent);
  }
  // Knot spacings, and the path parameter of every location after them.
  const std::uint64_t spaced = std::max(current_, back(from, 4));
  for (std::uint64_t k = spaced; k + 1 < end_; ++k) {
    if (entered(k)) continue;
    const Location& l0 = location(k);
    const Location& l1 = location(k + 1);
    const Eigen::Vector3d chord = l1.p - l0.p;
    const double turn = angularDistance(l0.q, l1.q);
    const double delta = chord.norm() >= kStillChordMm
                             ? hermiteTangentLength(chord, l0.tangent, l1.tangent)
                             : std::hypot(chord.norm(), TrajectoryGenerator::kRotationLengthMm * turn);
    location(k + 1).s = l0.s + delta;
  }
  for (std::uint64_t k = std::max(current_, back(from, 5)); k < end_; ++k) computeRate(k);
  const std::uint64_t first_changed = std::max(current_, back(from, 6));
  for (std::uint64_t k = first_changed; k + 1 < end_; ++k) {
    if (!entered(k)) computeSegment(k);
  }
  propagateBraking(first_changed);
  updateTarget();
}

void TrajectoryGenerator::Impl::computeTangent(std::uint64_t k) noexcept {
  Location& l = location(k);
  if (l.frozen || k == 0 || k + 1 >= end_) return;  // the ends are mirrored in replan()
  const std::uint64_t oldest = back(current_, kHistory);
  TangentWindow w;
  w.before = static_cast<int>(std::min<std::uint64_t>(3, k - oldest));
  w.after = static_cast<int>(std::min<std::uint64_t>(3, end_ - 1 - k));
  for (int i = -w.before; i <= w.after; ++i) {
    w.p[static_cast<std::size_t>(3 + i)] = location(static_cast<std::uint64_t>(static_cast<std::int64_t>(k) + i)).p;
  }
  l.tangent = locationTangent(w);
}

void TrajectoryGenerator::Impl::computeRate(std::uint64_t k) noexcept {
  Location& l = location(k);
  if (l.frozen) return;
  // The rotation rates per unit s of the segments ending and starting at k, in the frame F.
  const std::uint64_t oldest = back(current_, kHistory);
  RateWindow w;
  const auto rate = [&](std::uint64_t a, Eigen::Vector3d& rate_out, double& h, bool& turns) {
    const Location& la = location(a);
    const Location& lb = location(a + 1);
    const Eigen::Vector3d turn = 2.0 * quaternionLog(lb.q * la.q.conjugate());
    h = lb.s - la.s;
    turns = turn.norm() >= kStillTurnRad;
    rate_out = turn / h;
  };
  w.has_in = k > oldest;
  w.has_out = k + 1 < end_;
  if (w.has_in) rate(k - 1, w.w_in, w.h_in, w.turns_in);
  if (w.has_out) rate(k, w.w_out, w.h_out, w.turns_out);
  l.rate = l.q.conjugate() * locationRate(w);  // in the body frame at the location, as squad needs
}

void TrajectoryGenerator::Impl::computeSegment(std::uint64_t k) noexcept {
  const Location& l0 = location(k);
  const Location& l1 = location(k + 1);
  Segment& g = segment(k);
  g.delta = l1.s - l0.s;
  g.position = CubicSegment::hermite(l0.p, g.delta * l0.tangent, l1.p, g.delta * l1.tangent);
  // Squad with intermediates that give body angular velocity Δ·Ω at both ends (docs/motion.md):
  //   a = q0 exp((Δ Ω0 / 2 − log(q0⁻¹ q1)) / 2),  b = q1 exp((−Δ Ω1 / 2 − log(q1⁻¹ q0)) / 2).
  g.q0 = l0.q;
  g.q1 = l1.q;
  g.a = l0.q * quaternionExp(0.5 * (0.5 * g.delta * l0.rate - quaternionLog(l0.q.conjugate() * l1.q)));
  g.b = l1.q * quaternionExp(0.5 * (-0.5 * g.delta * l1.rate - quaternionLog(l1.q.conjugate() * l0.q)));
  g.log_q0_q1 = quaternionLog(g.q0.conjugate() * g.q1);
  g.log_a_b = quaternionLog(g.a.conjugate() * g.b);
  const double turn = angularDistance(l0.q, l1.q);
  g.samples = std::clamp(static_cast<int>(std::ceil(std::max(g.delta / kSampleSpacingMm, turn / kSampleTurnRad))), 2,
                         kMaxSamplesPerSegment);
  g.blocked = -1;

  const MotionDescriptor& d = l1.motion;  // the descriptor of the segment ending at l1
  const JointLimits& lim = spec_.limits;
  const Eigen::Matrix3d R_B_F = T_B_F_.rotationMatrix();

  // First pass: the path's derivatives per unit s and the joint rates dq/ds at every sample.
  std::array<double, kMaxSamplesPerSegment + 1> gp{};
  std::array<double, kMaxSamplesPerSegment + 1> gr{};
  std::array<JointVector, kMaxSamplesPerSegment + 1> dq{};
  JointVector q = l0.joints;
  for (int j = 0; j <= g.samples; ++j) {
    const double lambda = static_cast<double>(j) / g.samples;
    Sample& smp = g.profile[static_cast<std::size_t>(j)];
    smp.s = l0.s + lambda * g.delta;
    const Pose T_F_T = poseAt(g, lambda);
    if (j > 0 && g.blocked < 0) {
      const Result<JointVector> qj = igm(spec_, flangeOf(T_F_T), configuration_, q);
      if (!qj.ok()) {
        g.blocked = j;
        g.blocked_error = Error::format(qj.error().kind(),
                                        "the path between locations {} and {} (λ = {:.3f}) leaves the {} "
                                        "configuration: {}",
                                        k - first_, k + 1 - first_, lambda, toString(configuration_),
                                        qj.error().message());
      } else if (const JointVector step = (*qj - q).cwiseAbs(); step.maxCoeff() > kMaxJointStepRad) {
        Eigen::Index joint = 0;
        step.maxCoeff(&joint);
        g.blocked = j;
        // Joints 4 and 6 turn more than a full turn: a jump of nearly 2π between neighbouring samples
        // is the IGM taking the other representative because the near one left the joint's range.
        const double limit = (*qj)[joint] > q[joint] ? lim.min_rad[joint] : lim.max_rad[joint];
        if (step[joint] > kPi && std::abs(q[joint] - limit) < kMaxJointStepRad + (2.0 * kPi - step[joint])) {
          g.blocked_error = Error::format(ErrorKind::kJointLimit,
                                          "the path between locations {} and {} (λ = {:.3f}) takes joint {} past its "
                                          "limit of {:.1f} deg (it is at {:.1f} deg); start the path with that joint "
                                          "a turn nearer the middle of its range",
                                          k - first_, k + 1 - first_, lambda, joint + 1, radToDeg(limit),
                                          radToDeg(q[joint]));
        } else {
          g.blocked_error = Error::format(ErrorKind::kSingular,
                                          "the path between locations {} and {} (λ = {:.3f}) passes a singularity "
                                          "of the {} configuration: joint {} turns {:.0f} deg within {:.2f} mm of "
                                          "path",
                                          k - first_, k + 1 - first_, lambda, toString(configuration_), joint + 1,
                                          radToDeg(step[joint]), g.delta / g.samples);
        }
      } else {
        q = *qj;
      }
    }
    const double h = 1e-5;
    const double la = std::max(0.0, lambda - h);
    const double lb = std::min(1.0, lambda + h);
    const Eigen::Vector3d rate_s =
        rotationVector(poseAt(g, la).orientation().conjugate() * poseAt(g, lb).orientation()) / ((lb - la) * g.delta);
    const Eigen::Vector3d dp_ds = g.position.derivative(lambda) / g.delta;
    smp.rate_s = rate_s;
    gp[static_cast<std::size_t>(j)] = dp_ds.norm();
    gr[static_cast<std::size_t>(j)] = rate_s.norm();
    Eigen::Matrix<double, 6, 1> xdot;
    xdot << R_B_F * dp_ds, R_B_F * (T_F_T.rotationMatrix() * rate_s);
    const Jacobian jac = geometricJacobian(spec_.geometry, q, tool_.T_N_T);
    const Eigen::PartialPivLU<Jacobian> lu(jac);
    dq[static_cast<std::size_t>(j)] = std::abs(lu.determinant()) > 1e-12 ? JointVector(lu.solve(xdot))
                                                                         : JointVector::Constant(1e6);
  }

  // Second pass: caps and accelerations. A term x(s)·σ has the rate of change ẋ = σ̇ x + σ² dx/ds;
  // σ² |dx/ds| is held below kChangeShare of the bound, and σ̇ gets what is left.
  // The steeper of the two one-sided slopes, so that a kink between samples is not averaged away.
  const auto slope = [&](const auto& values, int j) {
    double steepest = 0.0;
    for (const int a : {j - 1, j}) {
      if (a < 0 || a + 1 > g.samples) continue;
      const auto u = static_cast<std::size_t>(a);
      steepest = std::max(steepest, std::abs(values[u + 1] - values[u]) / (g.profile[u + 1].s - g.profile[u].s));
    }
    return steepest;
  };
  std::array<std::array<double, kMaxSamplesPerSegment + 1>, kJointCount> rho{};
  for (int i = 0; i < kJointCount; ++i) {
    for (int m = 0; m <= g.samples; ++m) {
      rho[static_cast<std::size_t>(i)][static_cast<std::size_t>(m)] = std::abs(dq[static_cast<std::size_t>(m)][i]);
    }
  }
  for (int j = 0; j <= g.samples; ++j) {
    const auto u = static_cast<std::size_t>(j);
    Sample& smp = g.profile[u];
    if (g.blocked >= 0 && j >= g.blocked) {
      smp.sigma_lim = smp.sigma_rest = smp.alpha_acc = 0.0;
      smp.alpha_dec = smp.alpha_dec_path = smp.alpha_dec_joint = kInfinity;
      continue;
    }
    struct Term {
      double x, dx, v, acc, dec;
      bool joint;
    };
    std::array<Term, 2 + kJointCount> terms{};
    terms[0] = {gp[u], slope(gp, j), d.linear_velocity_mm_s, d.linear_acceleration_mm_s2,
                d.linear_deceleration_mm_s2, false};
    terms[1] = {gr[u], slope(gr, j), d.angular_velocity_rad_s, d.angular_acceleration_rad_s2,
                d.angular_deceleration_rad_s2, false};
    for (int i = 0; i < kJointCount; ++i) {
      const auto& r = rho[static_cast<std::size_t>(i)];
      terms[static_cast<std::size_t>(2 + i)] = {r[u], slope(r, j), lim.max_velocity_rad_s[i],
                                                lim.max_acceleration_rad_s2[i], lim.max_acceleration_rad_s2[i], true};
    }
    // The tool's speed bounds (terms 0 and 1) go into sigma_lim only: the cycle applies them exactly.
    double sigma = kInfinity;
    double rest = kInfinity;
    for (std::size_t t = 0; t < terms.size(); ++t) {
      const Term& term = terms[t];
      if (term.x > 1e-12) (t < 2 ? sigma : rest) = std::min(t < 2 ? sigma : rest, term.v / term.x);
      if (term.dx > 1e-12) rest = std::min(rest, std::sqrt(kChangeShare * std::min(term.acc, term.dec) / term.dx));
    }
    smp.sigma_rest = rest;
    smp.sigma_lim = std::min(sigma, rest);
    smp.alpha_acc = smp.alpha_dec_path = smp.alpha_dec_joint = kInfinity;
    for (const Term& t : terms) {
      if (t.x <= 1e-12) continue;
      const double change = smp.sigma_lim * smp.sigma_lim * t.dx;
      smp.alpha_acc = std::min(smp.alpha_acc, (t.acc - change) / t.x);
      double& dec = t.joint ? smp.alpha_dec_joint : smp.alpha_dec_path;
      dec = std::min(dec, (t.dec - change) / t.x);
    }
    smp.alpha_dec = std::min(smp.alpha_dec_path, smp.alpha_dec_joint);
  }
  // The sample shared with the previous segment takes the stricter of the two.
  if (k > current_) {
    Sample& mine = g.profile[0];
    Sample& theirs = segment(k - 1).profile[static_cast<std::size_t>(segment(k - 1).samples)];
    mine.sigma_lim = theirs.sigma_lim = std::min(mine.sigma_lim, theirs.sigma_lim);
    mine.sigma_rest = theirs.sigma_rest = std::min(mine.sigma_rest, theirs.sigma_rest);
    mine.alpha_acc = theirs.alpha_acc = std::min(mine.alpha_acc, theirs.alpha_acc);
    mine.alpha_dec = theirs.alpha_dec = std::min(mine.alpha_dec, theirs.alpha_dec);
    mine.alpha_dec_path = theirs.alpha_dec_path = std::min(mine.alpha_dec_path, theirs.alpha_dec_path);
    mine.alpha_dec_joint = theirs.alpha_dec_joint = std::min(mine.alpha_dec_joint, theirs.alpha_dec_joint);
  }
  // The sampled chain decides the representative of joints 4 and 6 at the next location.
  if (g.blocked < 0) location(k + 1).joints = q;
}

void TrajectoryGenerator::Impl::propagateBraking(std::uint64_t earliest_changed) noexcept {
  if (end_ < 2) return;
  for (std::uint64_t k = end_ - 2;; --k) {
    Segment& g = segment(k);
    const double before = g.profile[0].beta;
    Sample& last = g.profile[static_cast<std::size_t>(g.samples)];
    last.beta = k + 2 == end_ ? last.sigma_lim : std::min(last.sigma_lim, segment(k + 1).profile[0].beta);
    for (int j = g.samples - 1; j >= 0; --j) {
      Sample& a = g.profile[static_cast<std::size_t>(j)];
      const Sample& b = g.profile[static_cast<std::size_t>(j + 1)];
      const double alpha = std::min(a.alpha_dec, b.alpha_dec);
      a.beta = std::min(a.sigma_lim, std::sqrt(b.beta * b.beta + 2.0 * alpha * (b.s - a.s)));
    }
    if (k <= std::max(first_, current_) || (k < earliest_changed && g.profile[0].beta == before)) break;
  }
}

// The smallest accelerations and caps of the profile over [s0, s1]: interpolated (linearly in s)
// at both ends, and at every sample between them (at most kMaxLookaheadSamples).
TrajectoryGenerator::Impl::StepProfile TrajectoryGenerator::Impl::stepProfile(double s0, double s1) noexcept {
  StepProfile out;
  const auto take = [&](const Sample& a, const Sample& b, double at) {
    const double t = b.s > a.s ? std::clamp((at - a.s) / (b.s - a.s), 0.0, 1.0) : 0.0;
    out.alpha_acc = std::min(out.alpha_acc, (1.0 - t) * a.alpha_acc + t * b.alpha_acc);
    out.alpha_dec = std::min(out.alpha_dec, (1.0 - t) * a.alpha_dec + t * b.alpha_dec);
    out.sigma_rest = std::min(out.sigma_rest, (1.0 - t) * a.sigma_rest + t * b.sigma_rest);
  };
  std::uint64_t k = current_;
  const Segment* g = &segment(k);
  int j = std::clamp(static_cast<int>((s0 - g->profile[0].s) / g->delta * g->samples), 0, g->samples - 1);
  take(g->profile[static_cast<std::size_t>(j)], g->profile[static_cast<std::size_t>(j + 1)], s0);
  for (std::size_t looked = 0; looked < TrajectoryGenerator::kMaxLookaheadSamples; ++looked) {
    const Sample& a = g->profile[static_cast<std::size_t>(j)];
    const Sample& b = g->profile[static_cast<std::size_t>(j + 1)];
    if (s1 <= b.s) {
      take(a, b, s1);
      break;
    }
    take(a, b, b.s);  // a sample inside the step
    if (j + 1 < g->samples) {
      ++j;
    } else if (k + 2 < end_) {
      g = &segment(++k);
      j = 0;
    } else {
      break;
    }
  }
  return out;
}

// The largest ds/dt at which the tool's linear and angular speeds are within the bounds of the
// segment that contains s_at, evaluated there exactly: |dp/ds| from the Hermite derivative, |dr/ds|
// from squad over δλ = 1e-6.
double TrajectoryGenerator::Impl::speedCap(double s_at) noexcept {
  std::uint64_t k = current_;
  for (std::size_t looked = 0; looked < TrajectoryGenerator::kMaxLookaheadSamples && k + 2 < end_ &&
                               s_at > location(k + 1).s;
       ++looked) {
    ++k;
  }
  const Segment& g = segment(k);
  const double lambda = std::clamp((s_at - location(k).s) / g.delta, 0.0, 1.0);
  const double la = std::min(lambda, 1.0 - 1e-6);
  const double dp_ds = g.position.derivative(lambda).norm() / g.delta;
  const double dr_ds =
      rotationVector(orientationAt(g, la).conjugate() * orientationAt(g, la + 1e-6)).norm() /
      (1e-6 * g.delta);
  const MotionDescriptor& d = location(k + 1).motion;
  double cap = kInfinity;
  if (dp_ds > 1e-12) cap = d.linear_velocity_mm_s / dp_ds;
  if (dr_ds > 1e-12) cap = std::min(cap, d.angular_velocity_rad_s / dr_ds);
  return cap;
}

void TrajectoryGenerator::Impl::updateTarget() noexcept {
  // The tool comes to rest on the last location, or on the last sample before the first one the
  // configuration cannot reach.
  s_target_ = location(end_ - 1).s;
  for (std::uint64_t k = current_; k + 1 < end_; ++k) {
    const Segment& g = segment(k);
    if (g.blocked >= 0) {
      s_target_ = g.profile[static_cast<std::size_t>(g.blocked - 1)].s;
      break;
    }
  }
  // The final braking uses the smallest deceleration within reach of the target.
  double alpha = kInfinity;
  double sigma_max = 0.0;
  for (std::uint64_t k = end_ - 1; k-- > std::max(first_, current_);) {
    const Segment& g = segment(k);
    bool done = false;
    for (int j = g.samples; j >= 0; --j) {
      const Sample& smp = g.profile[static_cast<std::size_t>(j)];
      if (smp.s > s_target_) continue;
      alpha = std::min(alpha, smp.alpha_dec);
      sigma_max = std::max(sigma_max, smp.sigma_lim);
      if (s_target_ - smp.s > sigma_max * sigma_max / (2.0 * alpha)) {
        done = true;
        break;
      }
    }
    if (done) break;
  }
  alpha_end_ = std::isfinite(alpha) && alpha > 0.0 ? alpha : 1.0;
}

void TrajectoryGenerator::Impl::stop(bool emergency) noexcept {
  if (!active_) return;
  stopping_ = true;
  emergency_ = emergency_ || emergency;
}

bool TrajectoryGenerator::Impl::cycle(Setpoint& sp) noexcept {
  if (!active_) {
    sp.q_rad = q_;
    sp.qd_rad_s.setZero();
    sp.T_F_T = T_F_T_;
    sp.linear_speed_mm_s = sp.angular_speed_rad_s = 0.0;
    sp.equipment = equipment_;
    sp.moving = false;
    return false;
  }
  Segment* g = &segment(current_);
  const double lambda_now = std::clamp((s_ - g->profile[0].s) / g->delta, 0.0, 1.0);
  const int j = std::min(g->samples - 1, static_cast<int>(lambda_now * g->samples));
  const Sample& a = g->profile[static_cast<std::size_t>(j)];
  const Sample& b = g->profile[static_cast<std::size_t>(j + 1)];

  double sigma_next = 0.0;
  if (stopping_) {
    const double alpha = emergency_ ? std::min(config_.emergency_deceleration_scale * std::min(a.alpha_dec_path, b.alpha_dec_path),
                                               std::min(a.alpha_dec_joint, b.alpha_dec_joint))
                                    : std::min(a.alpha_dec, b.alpha_dec);
    sigma_next = std::max(0.0, sigma_ - alpha * ts_);
    sigma_next = std::min(sigma_next, std::max(sigma_ - alpha * ts_, endLaw(s_target_ - s_, sigma_, alpha_end_, ts_)));
  } else {
    // The profile over the path this step covers: its accelerations, and its caps other than the
    // tool's speed bounds (joint speeds, the change terms); then those bounds, exactly, where the
    // step ends.
    const StepProfile over = stepProfile(s_, s_ + ts_ * sigma_);
    const double alpha_dec = over.alpha_dec;
    const double sigma_up = sigma_ + over.alpha_acc * ts_;
    double sigma_other = std::min(sigma_up, stepProfile(s_, s_ + ts_ * sigma_up).sigma_rest);
    sigma_other = std::min(sigma_other, speedCap(s_ + 0.5 * ts_ * (sigma_ + sigma_other)));
    // The braking profile. A sample that this step passes caps the new speed by its β. For one
    // beyond, the step that passes it must already run at β or slower: braking from this step's end
    // reaches β one step's worth of path (Ts β) before the sample.
    const double reach = s_ + 0.5 * ts_ * (sigma_ + sigma_other);
    std::uint64_t k = current_;
    int i = j + 1;
    for (std::size_t looked = 0; looked < TrajectoryGenerator::kMaxLookaheadSamples; ++looked) {
      const Segment& gk = segment(k);
      if (i > gk.samples) {
        if (k + 2 >= end_) break;
        ++k;
        i = 1;
        continue;
      }
      const Sample& smp = gk.profile[static_cast<std::size_t>(i)];
      if (smp.s <= reach) {
        sigma_other = std::min(sigma_other, smp.beta);
      } else {
        const double alpha = std::min(smp.alpha_dec, gk.profile[static_cast<std::size_t>(i - 1)].alpha_dec);
        sigma_other = std::min(sigma_other, brakeCap(smp.beta, alpha, smp.s - s_ - ts_ * smp.beta, sigma_, ts_));
        if (smp.s > reach + ts_ * sigma_other) break;
      }
      ++i;
    }
    const double sigma_end = endLaw(s_target_ - s_, sigma_, alpha_end_, ts_);
    if (sigma_end < sigma_other) decelerating_ = true;
    sigma_next = std::min(sigma_other, sigma_end);
    // Never brake harder than the bounds allow (the profile makes this a no-op in practice), except
    // to come to rest on the target.
    sigma_next = std::max(sigma_next, std::min(sigma_end, sigma_ - alpha_dec * ts_));
    sigma_next = std::max(sigma_next, 0.0);
  }

  double s_next = std::min(s_ + 0.5 * ts_ * (sigma_ + sigma_next), s_target_);
  if (s_target_ - s_next < 1e-9) s_next = s_target_;
  while (current_ + 2 < end_ && s_next > location(current_ + 1).s) {
    ++current_;
    location(current_ + 1).frozen = true;
    first_ = current_;
    g = &segment(current_);
  }
  // The segment the tool is in and the next one keep their shape: an append changes nothing the
  // speed of this cycle was planned on.
  location(current_).frozen = location(current_ + 1).frozen = true;
  if (current_ + 2 < end_) location(current_ + 2).frozen = true;
  const double lambda = std::clamp((s_next - location(current_).s) / g->delta, 0.0, 1.0);
  const Pose T_F_T = poseAt(*g, lambda);
  const Result<JointVector> q = igm(spec_, flangeOf(T_F_T), configuration_, q_);
  if (!q.ok()) {
    // The samples were checked; this is between two of them. End here, at rest.
    error_ = Error::format(q.error().kind(), "the IGM failed between checked samples: {}", q.error().message());
    finish();
    return cycle(sp);
  }

  // The desired joint velocity: J⁻¹ ẋ with ẋ = σ (dp/ds, dr/ds) in the base frame; the body
  // angular rate dr/ds by a finite difference of squad over δλ = 1e-7.
  const double la = lambda < 1.0 ? lambda : lambda - 1e-7;
  const Pose other = poseAt(*g, la + 1e-7);
  const Eigen::Vector3d rate_s =
      rotationVector((la == lambda ? T_F_T : poseAt(*g, la)).orientation().conjugate() * other.orientation()) /
      (1e-7 * g->delta);
  const Eigen::Vector3d dp_ds = g->position.derivative(lambda) / g->delta;
  Eigen::Matrix<double, 6, 1> xdot;
  xdot << T_B_F_.transformVector(dp_ds), T_B_F_.transformVector(T_F_T.transformVector(rate_s));
  xdot *= sigma_next;
  const Jacobian jac = geometricJacobian(spec_.geometry, *q, tool_.T_N_T);
  const Eigen::PartialPivLU<Jacobian> lu(jac);
  qd_ = std::abs(lu.determinant()) > 1e-12 ? JointVector(lu.solve(xdot)) : JointVector((*q - q_) / ts_);
  q_ = *q;
  T_F_T_ = T_F_T;
  s_ = s_next;
  sigma_ = sigma_next;
  while (next_equipment_ < end_ && location(next_equipment_).s <= s_ + 1e-9) equipment_ = location(next_equipment_++).equipment;

  sp.q_rad = q_;
  sp.qd_rad_s = qd_;
  sp.T_F_T = T_F_T_;
  sp.linear_speed_mm_s = sigma_ * dp_ds.norm();
  sp.angular_speed_rad_s = sigma_ * rate_s.norm();
  sp.equipment = equipment_;
  sp.moving = sigma_ > 0.0;

  if (sigma_ == 0.0 && (s_ >= s_target_ || stopping_)) {
    if (!stopping_ && s_target_ < location(end_ - 1).s) {
      for (std::uint64_t k = current_; k + 1 < end_; ++k) {
        if (segment(k).blocked >= 0) {
          error_ = segment(k).blocked_error;
          break;
        }
      }
    }
    stopped_ = stopping_;
    finish();
  }
  return true;
}

void TrajectoryGenerator::Impl::finish() noexcept {
  active_ = false;
  decelerating_ = false;
  stopping_ = false;
  qd_.setZero();
  sigma_ = 0.0;
  first_ = end_ = 0;
}

TrajectoryGenerator::TrajectoryGenerator(std::unique_ptr<Impl> impl) noexcept : impl_(std::move(impl)) {}
TrajectoryGenerator::~TrajectoryGenerator() = default;

Result<std::unique_ptr<TrajectoryGenerator>> TrajectoryGenerator::create(const RobotSpec& spec,
                                                                        const TrajectoryGeneratorConfig& config) {
  if (const Status valid = spec.validate(); !valid) return valid.error();
  if (config.cycle_ns <= 0 || config.capacity < 2 || !(config.emergency_deceleration_scale >= 1.0)) {
    return Error(ErrorKind::kInvalidArgument,
                 "trajectory generator: the cycle must be positive, the capacity at least 2 and the emergency scale "
                 "at least 1");
  }
  return std::unique_ptr<TrajectoryGenerator>(new TrajectoryGenerator(std::make_unique<Impl>(spec, config)));
}

Status TrajectoryGenerator::start(const Tool& tool, const Frame& frame, const Configuration& configuration,
                                  const JointVector& q_now, std::span<const PathPoint> points) {
  return impl_->start(tool, frame, configuration, q_now, points);
}
Status TrajectoryGenerator::append(std::span<const PathPoint> points) { return impl_->append(points); }
void TrajectoryGenerator::stop(bool emergency) noexcept { impl_->stop(emergency); }
bool TrajectoryGenerator::cycle(Setpoint& sp) noexcept { return impl_->cycle(sp); }
bool TrajectoryGenerator::active() const noexcept { return impl_->active(); }
bool TrajectoryGenerator::deceleratingToEnd() const noexcept { return impl_->deceleratingToEnd(); }
std::size_t TrajectoryGenerator::room() const noexcept { return impl_->room(); }
const std::optional<Error>& TrajectoryGenerator::error() const noexcept { return impl_->error(); }
bool TrajectoryGenerator::stopped() const noexcept { return impl_->stopped(); }

}  // namespace rlw
