// synchroniser_test.cpp — pairing by index, t_S = t_T + ΔT, eq. 6.1, drops by reason and no
// allocation (rlw/sync/synchroniser.hpp).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "../support/test_cycle.hpp"

#include "../support/allocation_counter.hpp"
#include "rlw/core/units.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/kinematics/dgm.hpp"
#include "rlw/kinematics/igm.hpp"
#include "rlw/sensor/laser_line_sensor_model.hpp"
#include "rlw/seam/standard_seam.hpp"
#include "rlw/sync/synchroniser.hpp"

namespace rlw {
namespace {

using test::kCycleNs;

// A robot whose joints sweep smoothly: q(t) = q0 + A sin(ω t) on joint 1 (so that the sensor moves
// across the seam).
struct Motion {
  JointVector q0;
  JointVector at(Nanoseconds t) const {
    JointVector q = q0;
    q[0] += degToRad(0.3) * std::sin(2.0 * kPi * 1.5 * nsToSeconds(t));
    return q;
  }
};

struct Fixture {
  RobotSpec robot = RobotSpec::rx90();
  Tool tool{"sensor", referenceSensorTool()};
  Frame frame{"base", Pose::identity()};
  LaserLineSensorSpec spec = LaserLineSensorSpec::falldorfS5A();
  std::shared_ptr<const SeamModel> seam;
  Motion motion;

  Fixture() {
    seam = std::make_shared<const SeamModel>(*makeStandardSeam(StandardSeam::kLine, StandardSeamParameters{}));
    // Joints that put the sensor on the middle of the line seam.
    const Pose T_B_S = seam->frame(seam->locationAtArcLength(100.0));
    motion.q0 = *igm(robot, T_B_S * tool.T_N_T.inverse(), Configuration{Shoulder::kLefty, Elbow::kAbove, Wrist::kPositive});
  }

  Synchroniser synchroniser(Nanoseconds delay = 4'900'000) {
    SynchroniserConfig c;
    c.delay_ns = delay;
    return *Synchroniser::create(robot, tool, frame, spec, c);
  }

  // The ideal result for a trigger sent at t_T and acquired at t_T + delay.
  SensorResult resultFor(std::uint64_t index, Nanoseconds t_trigger, Nanoseconds delay) {
    LaserLineSensorModel model = *LaserLineSensorModel::create(spec, seam);
    const Pose T_B_S = dgm(robot.geometry, motion.at(t_trigger + delay)) * tool.T_N_T;
    SensorResult r;
    r.trigger_index = index;
    r.features = model.measureNominal(T_B_S);
    return r;
  }

  JointSample sample(std::uint64_t k) {
    JointSample s;
    s.cycle = k;
    s.t_ns = static_cast<Nanoseconds>(k) * kCycleNs;
    s.q_measured_rad = s.q_desired_rad = motion.at(s.t_ns);
    return s;
  }
};

TEST(Synchroniser, PlacesResultsOnTheSeamWithTheRightJoints) {
  Fixture f;
  Synchroniser sync = f.synchroniser();
  for (std::uint64_t k = 0; k < 200; ++k) sync.addJointSample(f.sample(k));
  std::vector<SeamObservation> out(64);
  double worst_mm = 0;
  for (std::uint64_t i = 0; i < 100; ++i) {
    const Nanoseconds t_trigger = static_cast<Nanoseconds>(i) * 5'000'000 + 1'300'000;  // 200 Hz, off the robot grid
    sync.addTrigger({i, t_trigger});
    sync.addResult(f.resultFor(i, t_trigger, 4'900'000));
    const std::size_t n = sync.placeReady(out);
    ASSERT_EQ(n, 1U) << i;
    EXPECT_EQ(out[0].trigger_index, i);
    EXPECT_EQ(out[0].t_sensor_ns, t_trigger + 4'900'000);
    // The seam point the observation reconstructs lies on the seam: within the linear
    // interpolation error of the joints between 4 ms samples (sub-micrometre here).
    const Eigen::Vector3d p = out[0].T_F_G.position();
    const Eigen::Vector3d a = f.seam->basePoints().front().position_mm;
    const Eigen::Vector3d b = f.seam->basePoints().back().position_mm;
    const Eigen::Vector3d dir = (b - a).normalized();
    worst_mm = std::max(worst_mm, ((p - a) - (p - a).dot(dir) * dir).norm());
  }
  EXPECT_LT(worst_mm, 1e-3);
  EXPECT_EQ(sync.placedCount(), 100U);
  EXPECT_EQ(sync.droppedTotal(), 0U);
}

TEST(Synchroniser, PlacesOffsheetResultsWhenAskedAndUsesTheModelItIsGiven) {
  Fixture f;
  SynchroniserConfig c;
  c.place_offsheet = true;
  Synchroniser sync = *Synchroniser::create(f.robot, f.tool, f.frame, f.spec, c);
  const ActualRobotModel model = ActualRobotModel::generate(f.robot.geometry, ActualModelKind::kEncoderOffsets, 3);
  sync.useModel(model);
  for (std::uint64_t k = 0; k < 20; ++k) sync.addJointSample(f.sample(k));
  std::vector<SeamObservation> out(4);
  sync.addTrigger({0, 1'300'000});
  SensorResult off;
  off.trigger_index = 0;  // off-sheet: placed, with the sensor pose and no seam
  sync.addResult(off);
  ASSERT_EQ(sync.placeReady(out), 1U);
  EXPECT_FALSE(out[0].features.onsheet);
  EXPECT_TRUE(out[0].T_F_G.isApprox(out[0].T_F_S));
  EXPECT_EQ(sync.droppedCount(SyncDropReason::kOffsheet), 0U);
  // The sensor pose comes from the model's DGM of the interpolated joints, not the nominal one.
  EXPECT_TRUE(out[0].T_F_S.isApprox(model.dgm(out[0].q_measured_rad) * f.tool.T_N_T, 1e-9, 1e-12));
  EXPECT_GT(out[0].T_F_S.distanceTo(dgm(f.robot.geometry, out[0].q_measured_rad) * f.tool.T_N_T), 0.1);
}

TEST(Synchroniser, AWrongDelayShowsUpAsAnError) {
  // The same streams placed with ΔT = 0 instead of the true 4.9 ms: the seam points scatter.
  Fixture f;
  Synchroniser sync = f.synchroniser(0);
  for (std::uint64_t k = 0; k < 200; ++k) sync.addJointSample(f.sample(k));
  std::vector<SeamObservation> out(4);
  double worst_mm = 0;
  for (std::uint64_t i = 0; i < 100; ++i) {
    const Nanoseconds t_trigger = static_cast<Nanoseconds>(i) * 5'000'000 + 1'300'000;
    sync.addTrigger({i, t_trigger});
    sync.addResult(f.resultFor(i, t_trigger, 4'900'000));
    ASSERT_EQ(sync.placeReady(out), 1U);
    const Eigen::Vector3d a = f.seam->basePoints().front().position_mm;
    const Eigen::Vector3d dir = (f.seam->basePoints().back().position_mm - a).normalized();
    const Eigen::Vector3d d = out[0].T_F_G.position() - a;
    worst_mm = std::max(worst_mm, (d - d.dot(dir) * dir).norm());
  }
  EXPECT_GT(worst_mm, 0.01);
}

TEST(Synchroniser, WaitsForTheJointStreamAndDropsByReason) {
  Fixture f;
  Synchroniser sync = f.synchroniser();
  std::vector<SeamObservation> out(8);
  for (std::uint64_t k = 0; k <= 10; ++k) sync.addJointSample(f.sample(k));  // up to 40 ms
  sync.addTrigger({1, 38'000'000});
  sync.addResult(f.resultFor(1, 38'000'000, 4'900'000));  // t_S = 42.9 ms: not sampled yet
  EXPECT_EQ(sync.placeReady(out), 0U);
  EXPECT_EQ(sync.waiting(), 1U);
  EXPECT_EQ(sync.droppedTotal(), 0U);
  sync.addJointSample(f.sample(11));  // 44 ms
  EXPECT_EQ(sync.placeReady(out), 1U);
  EXPECT_EQ(out[0].trigger_index, 1U);

  sync.addResult(f.resultFor(1, 38'000'000, 4'900'000));  // the same trigger again
  sync.addResult(f.resultFor(7, 38'000'000, 4'900'000));  // a trigger never sent
  SensorResult off = f.resultFor(2, 20'000'000, 4'900'000);
  sync.addTrigger({2, 20'000'000});
  off.features = SensorFeatures{};  // Onsheet false
  sync.addResult(off);
  EXPECT_EQ(sync.placeReady(out), 0U);
  EXPECT_EQ(sync.droppedCount(SyncDropReason::kDuplicate), 1U);
  EXPECT_EQ(sync.droppedCount(SyncDropReason::kUnknownTrigger), 1U);
  EXPECT_EQ(sync.droppedCount(SyncDropReason::kOffsheet), 1U);

  // Joint samples long gone: a result for an early trigger after 2 s of samples.
  sync.addTrigger({3, 4'000'000});
  for (std::uint64_t k = 12; k < 700; ++k) sync.addJointSample(f.sample(k));
  sync.addResult(f.resultFor(3, 4'000'000, 4'900'000));
  EXPECT_EQ(sync.placeReady(out), 0U);
  EXPECT_EQ(sync.droppedCount(SyncDropReason::kSamplesGone), 1U);
  EXPECT_EQ(sync.placedCount(), 1U);
}

TEST(Synchroniser, ASkippedTriggerIsCountedAndDoesNotUseItsTrigger) {
  Fixture f;
  Synchroniser sync = f.synchroniser();
  for (std::uint64_t k = 0; k < 50; ++k) sync.addJointSample(f.sample(k));
  sync.addTrigger({4, 20'000'000});
  SensorResult skipped;  // the sensor was busy: no image
  skipped.trigger_index = 4;
  skipped.skipped = true;
  sync.addResult(skipped);
  std::vector<SeamObservation> out(4);
  EXPECT_EQ(sync.placeReady(out), 0U);
  EXPECT_EQ(sync.waiting(), 0U);
  EXPECT_EQ(sync.droppedCount(SyncDropReason::kSkipped), 1U);
  EXPECT_EQ(sync.droppedTotal(), 1U);
  EXPECT_EQ(toString(SyncDropReason::kSkipped), "skipped");
  // The trigger was not taken by the skipped result: a real result for it is still placed.
  sync.addResult(f.resultFor(4, 20'000'000, 4'900'000));
  ASSERT_EQ(sync.placeReady(out), 1U);
  EXPECT_EQ(out[0].trigger_index, 4U);
}

// A trigger no result comes for is counted missing — a lost result, or one that comes after its
// trigger left the log (then dropped as stale too); answered ones (placed, dropped, skipped) are not.
TEST(Synchroniser, CountsTheResultsThatNeverCameAsMissing) {
  Fixture f;
  SynchroniserConfig c;
  c.trigger_capacity = 10;
  Synchroniser sync = *Synchroniser::create(f.robot, f.tool, f.frame, f.spec, c);
  for (std::uint64_t k = 0; k < 200; ++k) sync.addJointSample(f.sample(k));
  std::vector<SeamObservation> out(32);
  for (std::uint64_t i = 0; i < 30; ++i) {
    const Nanoseconds t = 100'000'000 + static_cast<Nanoseconds>(i) * 5'000'000;
    sync.addTrigger({i, t});
    if (i % 5 == 0) continue;  // lost
    SensorResult r = f.resultFor(i, t, 4'900'000);
    if (i == 7) r.skipped = true;
    if (i == 3) continue;  // comes late, below
    sync.addResult(r);
    (void)sync.placeReady(out);
  }
  EXPECT_EQ(sync.missingCount(), 7U);  // 0, 5, …, 25 and 3
  sync.addResult(f.resultFor(3, 115'000'000, 4'900'000));  // after its trigger was overwritten
  EXPECT_EQ(sync.placeReady(out), 0U);
  EXPECT_EQ(sync.droppedCount(SyncDropReason::kStaleTrigger), 1U);
  EXPECT_EQ(sync.missingCount(), 7U);
  EXPECT_EQ(sync.placedCount(), 22U);
}

TEST(Synchroniser, AFullQueueDropsTheOldestWaitingResult) {
  Fixture f;
  SynchroniserConfig c;
  c.pending_capacity = 2;
  Synchroniser sync = *Synchroniser::create(f.robot, f.tool, f.frame, f.spec, c);
  for (std::uint64_t i = 0; i < 3; ++i) {
    sync.addTrigger({i, 100'000'000});
    sync.addResult(f.resultFor(i, 100'000'000, 4'900'000));  // no joint samples at all yet
  }
  EXPECT_EQ(sync.waiting(), 2U);
  EXPECT_EQ(sync.droppedCount(SyncDropReason::kWaitedTooLong), 1U);
}

TEST(Synchroniser, PlacingDoesNotAllocate) {
  Fixture f;
  Synchroniser sync = f.synchroniser();
  std::vector<SensorResult> results;
  for (std::uint64_t i = 0; i < 100; ++i) results.push_back(f.resultFor(i, static_cast<Nanoseconds>(i) * 5'000'000, 4'900'000));
  std::vector<JointSample> samples;
  for (std::uint64_t k = 0; k < 200; ++k) samples.push_back(f.sample(k));
  std::vector<SeamObservation> out(8);
  std::size_t placed = 0;
  const test::AllocationCounter allocations;
  for (const JointSample& s : samples) sync.addJointSample(s);
  for (std::uint64_t i = 0; i < 100; ++i) {
    sync.addTrigger({i, static_cast<Nanoseconds>(i) * 5'000'000});
    sync.addResult(results[i]);
    placed += sync.placeReady(out);
  }
  EXPECT_EQ(allocations.count(), 0U);
  EXPECT_EQ(placed, 100U);
}

TEST(Synchroniser, RejectsABadConfig) {
  Fixture f;
  SynchroniserConfig c;
  c.delay_ns = -1;
  EXPECT_EQ(Synchroniser::create(f.robot, f.tool, f.frame, f.spec, c).error().kind(), ErrorKind::kInvalidArgument);
}

}  // namespace
}  // namespace rlw
