// trajectory_generator_test.cpp — the real-time setpoint generator on the thesis' line and corner
// experiments (6.4.4): bounds inside every segment, continuity, passing through every location,
// rest exactly on the last one (rlw/motion/trajectory_generator.hpp via MotionController).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "motion_test_support.hpp"

namespace rlw {
namespace {

using test::cornerPath;
using test::descriptor;
using test::laserTool;
using test::linePath;
using test::toolAt;
using test::workFrame;

constexpr double kTs = 0.004;

// Closest distance from p to the polyline through `poses`.
double distanceToPolyline(const Eigen::Vector3d& p, const std::vector<Pose>& poses) {
  double best = 1e9;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    const Eigen::Vector3d a = poses[k - 1].position();
    const Eigen::Vector3d b = poses[k].position();
    const Eigen::Vector3d ab = b - a;
    const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (a + t * ab - p).norm());
  }
  return best;
}

struct Figures {
  double worst_speed_ratio = 0;      // measured / the segment's bound
  double worst_rotation_ratio = 0;
  double worst_acceleration_ratio = 0;
  double worst_angular_acceleration_ratio = 0;
  double worst_joint_velocity_ratio = 0;
  double worst_joint_acceleration_ratio = 0;
  double worst_joint_consistency_rad = 0;
  double worst_location_miss_mm = 0;
  double max_speed = 0;
};

// Measures a recorded motion against the path's descriptors. `segment_of(k)` names the path point
// whose descriptor bounds cycle k (the one ending the segment the tool is in).
Figures measure(const Pose& start, const std::vector<PathPoint>& path, const test::Recorded& r) {
  Figures f;
  const RobotSpec spec = RobotSpec::rx90();
  std::vector<Pose> poses = {start};
  poses.insert(poses.end(), r.tool.begin(), r.tool.end());
  // The location each cycle is heading for: the first not yet passed.
  std::size_t target = 0;
  double previous_v = 0;
  double previous_w = 0;
  JointVector previous_qd = JointVector::Zero();
  JointVector previous_q = test::jointsAt(start);
  for (std::size_t k = 1; k < poses.size(); ++k) {
    while (target + 1 < path.size() &&
           (poses[k].position() - path[target].T_F_T.position()).norm() < 1e-9) {
      ++target;
    }
    // Passed the target when the next location is nearer along the path: use the projection.
    while (target + 1 < path.size()) {
      const Eigen::Vector3d prev = target == 0 ? start.position() : path[target - 1].T_F_T.position();
      const Eigen::Vector3d next = path[target].T_F_T.position();
      if ((poses[k].position() - prev).norm() >= (next - prev).norm() - 1e-9 &&
          (poses[k].position() - next).norm() > 1e-12) {
        ++target;
      } else {
        break;
      }
    }
    const MotionDescriptor& d = path[target].motion;
    const double v = poses[k].distanceTo(poses[k - 1]) / kTs;
    const double w = poses[k].angleTo(poses[k - 1]) / kTs;
    f.max_speed = std::max(f.max_speed, v);
    f.worst_speed_ratio = std::max(f.worst_speed_ratio, v / d.linear_velocity_mm_s);
    f.worst_rotation_ratio = std::max(f.worst_rotation_ratio, w / d.angular_velocity_rad_s);
    const double a = (v - previous_v) / kTs;
    const double alpha = (w - previous_w) / kTs;
    f.worst_acceleration_ratio = std::max(f.worst_acceleration_ratio,
                                          a >= 0 ? a / d.linear_acceleration_mm_s2 : -a / d.linear_deceleration_mm_s2);
    f.worst_angular_acceleration_ratio =
        std::max(f.worst_angular_acceleration_ratio,
                 alpha >= 0 ? alpha / d.angular_acceleration_rad_s2 : -alpha / d.angular_deceleration_rad_s2);
    previous_v = v;
    previous_w = w;
    const Setpoint& sp = r.setpoints[k - 1];
    for (int j = 0; j < kJointCount; ++j) {
      f.worst_joint_velocity_ratio =
          std::max(f.worst_joint_velocity_ratio, std::abs(sp.qd_rad_s[j]) / spec.limits.max_velocity_rad_s[j]);
      f.worst_joint_acceleration_ratio =
          std::max(f.worst_joint_acceleration_ratio,
                   std::abs(sp.qd_rad_s[j] - previous_qd[j]) / kTs / spec.limits.max_acceleration_rad_s2[j]);
    }
    const JointVector trapezoid = sp.q_rad - previous_q - 0.5 * kTs * (sp.qd_rad_s + previous_qd);
    f.worst_joint_consistency_rad = std::max(f.worst_joint_consistency_rad, trapezoid.cwiseAbs().maxCoeff());
    previous_qd = sp.qd_rad_s;
    previous_q = sp.q_rad;
  }
  for (const PathPoint& p : path) {
    f.worst_location_miss_mm = std::max(f.worst_location_miss_mm, distanceToPolyline(p.T_F_T.position(), poses));
  }
  return f;
}

// The bounds hold to the discrete cycle's rounding: a speed at most 0.5 % over at a cycle, an
// acceleration at most 2 % (docs/motion.md, "Speed").
void expectWithinBounds(const Figures& f) {
  EXPECT_LE(f.worst_speed_ratio, 1.005);
  EXPECT_LE(f.worst_rotation_ratio, 1.005);
  EXPECT_LE(f.worst_acceleration_ratio, 1.02);
  EXPECT_LE(f.worst_angular_acceleration_ratio, 1.02);
  EXPECT_LE(f.worst_joint_velocity_ratio, 1.005);
  EXPECT_LE(f.worst_joint_acceleration_ratio, 1.02);
  // The trapezoid rule's own error, Ts³ |d³q/dt³| / 12, is a few 1e-6 rad where the speed profile bends.
  EXPECT_LT(f.worst_joint_consistency_rad, 2e-5);
  EXPECT_LT(f.worst_location_miss_mm, 1e-3);
}

void expectAtRestOn(const test::Recorded& r, const Pose& last) {
  ASSERT_FALSE(r.setpoints.empty());
  EXPECT_LT(r.tool.back().distanceTo(last), 1e-6);
  EXPECT_LT(r.tool.back().angleTo(last), 1e-9);
  EXPECT_EQ(r.setpoints.back().qd_rad_s.norm(), 0.0);
  EXPECT_FALSE(r.setpoints.back().moving);
}

TEST(TrajectoryGenerator, LineExperimentKeepsEverySegmentsSpeed) {
  const Pose start = toolAt(0, 0);
  auto c = test::controllerAt(start);
  const std::vector<PathPoint> path = linePath();
  ASSERT_TRUE(c->startTrajectory(laserTool(), workFrame(), path).ok());
  const test::Recorded r = test::runToRest(*c);
  const Figures f = measure(start, path, r);
  expectWithinBounds(f);
  expectAtRestOn(r, path.back().T_F_T);
  EXPECT_EQ(c->lastStop(), StopReason::kCompleted);
  EXPECT_FALSE(c->lastError().has_value());
  // It does reach the fast segments' speed: 100 mm/s on 100 mm segments at 1 m/s².
  EXPECT_GT(f.max_speed, 0.95 * 100.0);
  // Slow segment 150–200 mm (25 mm/s): no cycle in it goes faster.
  for (std::size_t k = 0; k < r.tool.size(); ++k) {
    const double x = r.tool[k].position().x();
    if (k > 0 && x > 150.0 + 1e-6 && x < 200.0 - 1e-6) {
      EXPECT_LE(r.tool[k].distanceTo(r.tool[k - 1]) / kTs, 25.0 * 1.005) << "cycle " << k;
    }
  }
}

TEST(TrajectoryGenerator, CornerExperimentKeepsLinearAndRotationalBounds) {
  const Pose start = toolAt(0, 0);
  auto c = test::controllerAt(start);
  const std::vector<PathPoint> path = cornerPath();
  ASSERT_TRUE(c->startTrajectory(laserTool(), workFrame(), path).ok());
  const test::Recorded r = test::runToRest(*c);
  const Figures f = measure(start, path, r);
  expectWithinBounds(f);
  expectAtRestOn(r, path.back().T_F_T);
  EXPECT_GT(f.worst_rotation_ratio, 0.9);  // the rotation bound is what limits it in the corner
}

TEST(TrajectoryGenerator, AppendingDuringMotionKeepsTheBounds) {
  const Pose start = toolAt(0, 0);
  auto c = test::controllerAt(start);
  std::vector<PathPoint> path;
  for (int i = 1; i <= 12; ++i) {
    path.push_back({toolAt(15.0 * i, 8.0 * std::sin(0.5 * i), 5.0 * std::sin(0.3 * i)), descriptor(80), {}});
  }
  ASSERT_TRUE(c->startTrajectory(laserTool(), workFrame(), std::span<const PathPoint>(path.data(), 2)).ok());
  test::Recorded r;
  std::size_t appended = 2;
  const Pose T_F_B = workFrame().T_B_F.inverse();
  for (int k = 0; k < 20000 && c->moving(); ++k) {
    if (k % 25 == 0 && appended < path.size()) {
      const std::size_t n = std::min<std::size_t>(2, path.size() - appended);
      ASSERT_TRUE(c->appendTrajectory(std::span<const PathPoint>(path.data() + appended, n)).ok()) << "cycle " << k;
      appended += n;
    }
    const Setpoint sp = c->cycle();
    r.setpoints.push_back(sp);
    r.tool.push_back(T_F_B * dgm(RobotSpec::rx90().geometry, sp.q_rad) * laserTool().T_N_T);
  }
  ASSERT_EQ(appended, path.size());
  const Figures f = measure(start, path, r);
  expectWithinBounds(f);
  expectAtRestOn(r, path.back().T_F_T);
  EXPECT_EQ(c->lastStop(), StopReason::kCompleted);
}

TEST(TrajectoryGenerator, AppendAfterTheFinalDecelerationIsRefusedAndTheMotionEndsCleanly) {
  const Pose start = toolAt(0, 0);
  auto c = test::controllerAt(start);
  const std::vector<PathPoint> path = {{toolAt(40, 0), descriptor(100), {}}};
  ASSERT_TRUE(c->startTrajectory(laserTool(), workFrame(), path).ok());
  int k = 0;
  while (c->moving() && !c->deceleratingToEnd() && k < 10000) {
    c->cycle();
    ++k;
  }
  ASSERT_TRUE(c->deceleratingToEnd());
  const std::size_t room = c->bufferRoom();
  const PathPoint more{toolAt(80, 0), descriptor(100), {}};
  const Status refused = c->appendTrajectory(std::span<const PathPoint>(&more, 1));
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.error().kind(), ErrorKind::kRefused);
  EXPECT_NE(refused.error().message().find("final deceleration"), std::string_view::npos);
  EXPECT_EQ(c->bufferRoom(), room);  // nothing changed
  const test::Recorded r = test::runToRest(*c);
  expectAtRestOn(r, path.back().T_F_T);
  EXPECT_EQ(c->lastStop(), StopReason::kCompleted);
}

TEST(TrajectoryGenerator, RefusedAppendsChangeNothing) {
  const Pose start = toolAt(0, 0);
  auto c = test::controllerAt(start);
  const std::vector<PathPoint> path = linePath();
  ASSERT_TRUE(c->startTrajectory(laserTool(), workFrame(), path).ok());
  for (int k = 0; k < 50; ++k) c->cycle();
  const std::size_t room = c->bufferRoom();
  // Out of reach: 2 m away. Coinciding with the last location. A bad descriptor.
  std::vector<PathPoint> bad = {{toolAt(310, 0), descriptor(100), {}}, {toolAt(2000, 0), descriptor(100), {}}};
  EXPECT_EQ(c->appendTrajectory(bad).error().kind(), ErrorKind::kUnreachable);
  bad = {{toolAt(300, 0), descriptor(100), {}}};
  EXPECT_EQ(c->appendTrajectory(bad).error().kind(), ErrorKind::kInvalidArgument);
  bad = {{toolAt(320, 0), descriptor(-5), {}}};
  EXPECT_EQ(c->appendTrajectory(bad).error().kind(), ErrorKind::kInvalidArgument);
  EXPECT_EQ(c->bufferRoom(), room);
  // The motion goes on exactly as planned.
  const test::Recorded r = test::runToRest(*c);
  expectAtRestOn(r, path.back().T_F_T);
}

TEST(TrajectoryGenerator, StopDeceleratesAlongThePathWithinTheBound) {
  for (const bool emergency : {false, true}) {
    const Pose start = toolAt(0, 0);
    auto c = test::controllerAt(start);
    ASSERT_TRUE(c->startTrajectory(laserTool(), workFrame(), linePath()).ok());
    test::Recorded cruising;
    for (int k = 0; k < 400; ++k) cruising.setpoints.push_back(c->cycle());
    const double v0 = cruising.setpoints.back().linear_speed_mm_s;
    ASSERT_GT(v0, 90.0);
    c->stop(emergency ? StopReason::kEmergencyStop : StopReason::kStopRequested, emergency);
    const test::Recorded r = test::runToRest(*c);
    double worst_deceleration = 0;
    double previous = v0;
    for (const Setpoint& sp : r.setpoints) {
      worst_deceleration = std::max(worst_deceleration, (previous - sp.linear_speed_mm_s) / kTs);
      previous = sp.linear_speed_mm_s;
    }
    const double bound = emergency ? 3000.0 : 1000.0;  // the descriptor's, or 3× on the emergency ramp
    EXPECT_LE(worst_deceleration, 1.02 * bound) << emergency;
    EXPECT_GT(worst_deceleration, 0.98 * bound) << emergency;  // and it does use the ramp
    const double stopping_time = static_cast<double>(r.setpoints.size()) * kTs;
    EXPECT_LT(stopping_time, v0 / (0.98 * bound) + 2 * kTs) << emergency;
    EXPECT_EQ(c->lastStop(), emergency ? StopReason::kEmergencyStop : StopReason::kStopRequested);
    EXPECT_FALSE(c->moving());
  }
}

TEST(TrajectoryGenerator, APathLeavingTheJointRangeStopsBeforeItWithATypedError) {
  // Two flange poses behind the robot, at q1 = ±150°: each is reachable, but the straight line
  // between them passes q1 = 180°, outside the ±160° range.
  const RobotSpec spec = RobotSpec::rx90();
  JointVector qa;
  qa << degToRad(150), degToRad(20), degToRad(100), 0.0, degToRad(40), 0.0;
  JointVector qb = qa;
  qb[0] = degToRad(-150);
  auto c = std::move(MotionController::create(spec, MotionControllerConfig{}, qa).value());
  const PathPoint target{dgm(spec.geometry, qb), descriptor(200), {}};
  ASSERT_TRUE(c->startTrajectory(Tool{}, Frame{}, std::span<const PathPoint>(&target, 1)).ok());
  std::vector<Setpoint> sps;
  while (c->moving() && sps.size() < 20000) sps.push_back(c->cycle());
  EXPECT_EQ(c->lastStop(), StopReason::kMotionError);
  ASSERT_TRUE(c->lastError().has_value());
  EXPECT_EQ(c->lastError()->kind(), ErrorKind::kJointLimit);
  EXPECT_NE(c->lastError()->message().find("joint 1"), std::string_view::npos) << c->lastError()->message();
  // It came to rest smoothly, inside the range.
  ASSERT_FALSE(sps.empty());
  EXPECT_EQ(sps.back().qd_rad_s.norm(), 0.0);
  EXPECT_TRUE(spec.limits.contains(sps.back().q_rad));
  for (std::size_t k = 1; k < sps.size(); ++k) {
    const double dv = std::abs(sps[k].linear_speed_mm_s - sps[k - 1].linear_speed_mm_s) / kTs;
    EXPECT_LE(dv, 1020.0) << k;
  }
}

TEST(TrajectoryGenerator, JointVelocityLimitsSlowAFastRotationDown) {
  // A pure rotation of the laser tool by 90° about its z axis, allowed 1000 deg/s and 20000 deg/s²:
  // the wrist joints (401, 320, 580 deg/s; 4 × that per s²) cannot follow, so the generator slows
  // down instead.
  const Pose start = toolAt(100, 0);
  auto c = test::controllerAt(start);
  const std::vector<PathPoint> path = {{toolAt(100, 0, 90), descriptor(100, 1000, 1000, 20000), {}}};
  ASSERT_TRUE(c->startTrajectory(laserTool(), workFrame(), path).ok());
  const test::Recorded r = test::runToRest(*c);
  const Figures f = measure(start, path, r);
  expectWithinBounds(f);
  // A joint limit was what bounded it.
  EXPECT_GT(std::max(f.worst_joint_velocity_ratio, f.worst_joint_acceleration_ratio), 0.9);
  EXPECT_LT(f.worst_rotation_ratio, 0.9);         // well below the 1000 deg/s allowed
  expectAtRestOn(r, path.back().T_F_T);
}


// Chord speeds of a recorded run, one per cycle (the first from the start pose).
std::vector<double> chordSpeeds(const Pose& start, const test::Recorded& r) {
  std::vector<double> v;
  Pose previous = start;
  for (const Pose& p : r.tool) {
    v.push_back(p.distanceTo(previous) / kTs);
    previous = p;
  }
  return v;
}

TEST(TrajectoryGenerator, TheLineRunsEachSegmentAtItsProgrammedSpeed) {
  const Pose start = toolAt(0, 0);
  auto c = test::controllerAt(start);
  const std::vector<PathPoint> path = linePath();
  ASSERT_TRUE(c->startTrajectory(laserTool(), workFrame(), path).ok());
  const test::Recorded r = test::runToRest(*c);
  const std::vector<double> v = chordSpeeds(start, r);
  const double ends[] = {0, 50, 150, 200, 300};
  for (int seg = 0; seg < 4; ++seg) {
    const double programmed = path[static_cast<std::size_t>(seg)].motion.linear_velocity_mm_s;
    // Cycles inside the segment whose chord speed has not changed over the last three cycles.
    double sum = 0;
    int count = 0;
    for (std::size_t k = 3; k < v.size(); ++k) {
      const double x = r.tool[k].position().x();
      if (x <= ends[seg] || r.tool[k - 1].position().x() <= ends[seg] || x >= ends[seg + 1]) continue;
      if (std::abs(v[k] - v[k - 1]) > 1e-3 || std::abs(v[k - 1] - v[k - 2]) > 1e-3) continue;
      EXPECT_GE(v[k], 0.999 * programmed) << "segment " << seg << " cycle " << k;
      EXPECT_LE(v[k], 1.005 * programmed) << "segment " << seg << " cycle " << k;
      EXPECT_NEAR(r.setpoints[k].linear_speed_mm_s, programmed, 1e-3 * programmed) << seg << " cycle " << k;
      sum += v[k];
      ++count;
    }
    ASSERT_GT(count, 10) << "segment " << seg << " never ran at a constant speed";
    EXPECT_NEAR(sum / count, programmed, 1e-3 * programmed) << "segment " << seg;
  }
}

TEST(TrajectoryGenerator, TheLineIsStraight) {
  const Pose start = toolAt(0, 0);
  auto c = test::controllerAt(start);
  ASSERT_TRUE(c->startTrajectory(laserTool(), workFrame(), linePath()).ok());
  const test::Recorded r = test::runToRest(*c);
  double worst = 0;
  for (const Setpoint& sp : r.setpoints) worst = std::max(worst, sp.T_F_T.position().tail<2>().norm());
  for (const Pose& p : r.tool) worst = std::max(worst, p.position().tail<2>().norm());  // through the joints
  EXPECT_LT(worst, 1e-3);  // 1 µm
}

// The corner's figures against its programmed geometry (docs/motion.md, "Path shape").
struct CornerFigures {
  double leg_deviation_mm = 0;   // from the two straight legs
  double arc_deviation_mm = 0;   // from the R 50 arc through the arc locations
  double leg_heading_error_deg = 0;  // on the legs farther than 5 mm from the arc
  double arc_rotation_per_mm_min = 1e9;  // in the arc's middle segments, deg/mm
  double arc_rotation_per_mm_max = 0;
  double arc_speed_min = 1e9;     // mm/s, ibid.
  double arc_speed_max = 0;
  double transition_speed_min = 1e9;  // mm/s, in the arc's first and last segments
};

CornerFigures cornerFigures(const Pose& start, const test::Recorded& r) {
  const MotionExperimentPath e = cornerExperimentPath();
  CornerFigures f;
  const std::vector<double> v = chordSpeeds(start, r);
  const ProgrammedPiece& arc = e.geometry[1];
  for (std::size_t k = 0; k < r.tool.size(); ++k) {
    const Eigen::Vector3d p = r.tool[k].position();
    const double heading = radToDeg(rotationVector(r.tool[k].orientation()).z());
    const double along_arc = arc.fractionAt(p);
    if (along_arc <= 0.0 || along_arc >= 1.0) {
      f.leg_deviation_mm = std::max(f.leg_deviation_mm, e.distanceToGeometry(p));
      const bool first_leg = p.x() < 100.0;
      const double from_arc = first_leg ? 100.0 - p.x() : p.y() - 50.0;
      if (from_arc > 5.0) {
        f.leg_heading_error_deg = std::max(f.leg_heading_error_deg, std::abs(heading - (first_leg ? 0.0 : 90.0)));
      }
    } else {
      f.arc_deviation_mm = std::max(f.arc_deviation_mm, arc.distanceTo(p));
      if (k == 0) continue;
      if (along_arc > 0.25 && along_arc < 0.75) {
        const double per_mm = radToDeg(r.tool[k].angleTo(r.tool[k - 1])) / r.tool[k].distanceTo(r.tool[k - 1]);
        f.arc_rotation_per_mm_min = std::min(f.arc_rotation_per_mm_min, per_mm);
        f.arc_rotation_per_mm_max = std::max(f.arc_rotation_per_mm_max, per_mm);
        f.arc_speed_min = std::min(f.arc_speed_min, v[k]);
        f.arc_speed_max = std::max(f.arc_speed_max, v[k]);
      } else {
        f.transition_speed_min = std::min(f.transition_speed_min, v[k]);
      }
    }
  }
  return f;
}

TEST(TrajectoryGenerator, TheCornerFollowsItsLegsAndArcAndTurnsOnlyInTheArc) {
  const Pose start = toolAt(0, 0);
  auto c = test::controllerAt(start);
  ASSERT_TRUE(c->startTrajectory(laserTool(), workFrame(), cornerPath()).ok());
  const test::Recorded r = test::runToRest(*c);
  const CornerFigures f = cornerFigures(start, r);
  EXPECT_LT(f.leg_deviation_mm, 1e-3);  // exactly straight, to the IGM's rounding
  EXPECT_LT(f.arc_deviation_mm, 0.02);
  EXPECT_LT(f.leg_heading_error_deg, 0.05);
  // 90° over the arc's 78.54 mm: 1.146°/mm; where the 60°/s bound rules, 52.4 mm/s.
  const double per_mm = 90.0 / (3.141592653589793 * 25.0);
  EXPECT_GT(f.arc_rotation_per_mm_min, 0.9 * per_mm);
  EXPECT_LT(f.arc_rotation_per_mm_max, 1.1 * per_mm);
  EXPECT_GT(f.arc_speed_min, 0.9 * 60.0 / per_mm);
  EXPECT_LT(f.arc_speed_max, 1.1 * 60.0 / per_mm);
  std::printf("corner: legs %.2e mm, arc %.2e mm, leg heading %.2e deg, arc %.4f..%.4f deg/mm at %.2f..%.2f mm/s, "
              "transition down to %.2f mm/s\n",
              f.leg_deviation_mm, f.arc_deviation_mm, f.leg_heading_error_deg, f.arc_rotation_per_mm_min,
              f.arc_rotation_per_mm_max, f.arc_speed_min, f.arc_speed_max, f.transition_speed_min);
}

}  // namespace
}  // namespace rlw
