// rlw/motion/trajectory_generator.hpp — TrajectoryGenerator: the real-time Setpoint Generator of
// thesis 6.4 and its Tool Trajectory Buffer (6.3). The equations as implemented, with the errata,
// are in docs/motion.md.
//
// The buffer holds the locations the tool T passes in frame F; locations can be appended while the
// robot moves, until the final deceleration to the last one has begun. Every cycle the generator
// moves the path parameter s on by T_s·ds/dt (eq. 6.17), evaluates the position (cubic Hermite,
// eq. 6.2) and orientation (squad, eq. 6.11) there, and turns the tool pose into joints with the
// IGM in the configuration the trajectory started in.
//
// Path parameter. Location n sits at s_n; segment n spans Δ_n = √(L_n² + (ρ θ_n)²) with L_n its
// chord, θ_n its rotation and ρ = kRotationLengthMm (so that pure rotations have a length too);
// λ = (s − s_n) / Δ_n. Tangents dp/ds and angular rates dr/ds at the locations come from the
// three-point (Bessel) formula on these knots, and are shared by the two segments that meet there,
// so the tool velocity is continuous at every location; in λ this is the thesis' per-segment
// scaling of eq. 6.7–6.8 and the rescaling of dλ/dt of eq. 6.19 by Δ_n/Δ_n+1.
//
// Speed. Each segment is sampled (every ≤ 2 mm of s, 2…16 samples); at each sample the speed
// ds/dt is capped by the segment's linear and angular velocity bounds, the joint velocity limits,
// and — so that the rate of change of the speeds, not only of ds/dt, stays within the acceleration
// bounds — by the change of |dp/ds|, |dr/ds| and |dq/ds| along the path. A backward pass turns the
// caps into a braking profile, so the generator slows down ahead of anything slower and never
// exceeds a segment's bounds inside it. The stop on the last location uses the exact discrete
// braking law (docs/motion.md): the tool comes to rest on it at a cycle boundary.
//
// Real-time: cycle() does not allocate and does bounded work (at most kMaxLookaheadSamples samples
// are examined per cycle). start() and append() plan, and may take longer.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <span>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/kinematics/configuration.hpp"
#include "rlw/kinematics/robot_spec.hpp"
#include "rlw/motion/frame.hpp"
#include "rlw/motion/path_point.hpp"
#include "rlw/motion/setpoint.hpp"
#include "rlw/motion/tool.hpp"

namespace rlw {

struct TrajectoryGeneratorConfig {
  Nanoseconds cycle_ns = 4'000'000;
  std::size_t capacity = 512;
  /// Emergency stop: this multiple of the segments' deceleration bounds (within joint limits).
  double emergency_deceleration_scale = 3.0;
};

class TrajectoryGenerator {
 public:
  /// One radian of rotation counts as this many millimetres of path parameter.
  static constexpr double kRotationLengthMm = 100.0;
  /// The most profile samples one cycle looks at.
  static constexpr std::size_t kMaxLookaheadSamples = 64;

  static Result<std::unique_ptr<TrajectoryGenerator>> create(const RobotSpec& spec,
                                                             const TrajectoryGeneratorConfig& config);
  ~TrajectoryGenerator();
  TrajectoryGenerator(const TrajectoryGenerator&) = delete;
  TrajectoryGenerator& operator=(const TrajectoryGenerator&) = delete;

  /// A new trajectory from the tool's pose at `q_now` (at rest) through `points`, in
  /// `configuration`. kRefused while one runs or without room; kInvalidArgument for no points, a
  /// bad descriptor or a location that coincides with the previous one; kUnreachable / kJointLimit
  /// when a location cannot be reached in the configuration. Nothing changes on failure.
  Status start(const Tool& tool, const Frame& frame, const Configuration& configuration, const JointVector& q_now,
               std::span<const PathPoint> points);
  /// Appends locations (all or none). kRefused when none runs, once the final deceleration has
  /// begun, or without room; otherwise the errors of start().
  Status append(std::span<const PathPoint> points);
  /// Decelerates on the stop ramp, along the path (the emergency ramp with `emergency`); the
  /// remaining locations are discarded when the tool comes to rest.
  void stop(bool emergency) noexcept;

  /// One cycle: writes the next setpoint. Returns false once the trajectory has ended; `sp` is then
  /// the final rest.
  bool cycle(Setpoint& sp) noexcept;

  bool active() const noexcept;
  bool deceleratingToEnd() const noexcept;
  std::size_t room() const noexcept;
  /// Set when the trajectory ended because the path could not be followed (kUnreachable,
  /// kJointLimit) — the tool stopped before the place that fails.
  const std::optional<Error>& error() const noexcept;
  /// True when the last trajectory ended on a stop() (not on its last location).
  bool stopped() const noexcept;

  class Impl;

 private:
  explicit TrajectoryGenerator(std::unique_ptr<Impl> impl) noexcept;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rlw
