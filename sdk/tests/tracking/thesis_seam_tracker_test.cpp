// thesis_seam_tracker_test.cpp — the safety conditions, the orientation correction, the central
// filter and the path points of the thesis' tracker on synthetic observations
// (rlw/tracking/thesis_seam_tracker.hpp; thesis 6.6.2–6.6.4).
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "../seam/seam_test_support.hpp"

#include "../support/allocation_counter.hpp"
#include "rlw/core/random.hpp"
#include "rlw/core/units.hpp"
#include "rlw/job/reference_tools.hpp"
#include "rlw/seam/closest_point.hpp"
#include "rlw/seam/standard_seam.hpp"
#include "rlw/tracking/thesis_seam_tracker.hpp"

namespace rlw {
namespace {

// The nominal sine in its product frame, and the actual seam: the same sine 1.5 mm to the side and
// 0.4 mm lower. The sensor moves along the nominal trajectory; each observation sees the actual
// seam beside it.
struct TrackerCase {
  StandardSeamParameters nominal_parameters = test::inProductFrame();
  std::shared_ptr<const SeamModel> nominal;
  std::shared_ptr<const SeamModel> actual;
  std::uint64_t index = 0;

  explicit TrackerCase(StandardSeam kind = StandardSeam::kSine,
                       const Pose& T_H_Ha = Pose::translation(0.0, 1.5, -0.4)) {
    nominal = std::make_shared<const SeamModel>(*makeStandardSeam(kind, nominal_parameters));
    StandardSeamParameters p = nominal_parameters;
    p.T_B_H = T_H_Ha;
    actual = std::make_shared<const SeamModel>(*makeStandardSeam(kind, p));
  }

  TrackingSetup setup(bool correct = true) const {
    TrackingSetup s;
    s.nominal = nominal;
    s.T_N_S = referenceSensorTool();
    s.T_N_L = referenceLaserTool();
    s.correct_orientation = correct;
    return s;
  }

  // An observation with the sensor at arc length s of the nominal trajectory, seeing the actual
  // seam at the same arc length (noise `noise_mm` on the position).
  SeamObservation at(double s, Random* rng = nullptr, double noise_mm = 0.0) {
    SeamObservation o;
    o.trigger_index = index++;
    o.t_sensor_ns = static_cast<Nanoseconds>(o.trigger_index) * 5'000'000;
    o.features.onsheet = true;
    o.features.sx_mm = o.features.sy_mm = o.features.sz_mm = o.features.srx_rad = 0.0;
    o.T_F_S = nominal->frame(nominal->locationAtArcLength(s));
    Eigen::Vector3d p = actual->position(actual->locationAtArcLength(s));
    if (rng != nullptr) p += Eigen::Vector3d(rng->symmetric(noise_mm), rng->symmetric(noise_mm), rng->symmetric(noise_mm));
    o.T_F_G = Pose(p, o.T_F_S.orientation());
    return o;
  }
};

std::unique_ptr<ThesisSeamTracker> tracker(const SeamTrackerConfig& config = {}) {
  Result<std::unique_ptr<ThesisSeamTracker>> made = ThesisSeamTracker::create(config);
  EXPECT_TRUE(made.ok());
  return std::move(*made);
}

std::vector<PathPoint> takeAll(ISeamTracker& t) {
  std::vector<PathPoint> out(512);
  out.resize(t.takePathPoints(out));
  return out;
}

TEST(ThesisSeamTracker, AppliesTheSafetyConditionsOf662) {
  TrackerCase c;
  auto t = tracker();
  ASSERT_TRUE(t->begin(c.setup()).ok());
  EXPECT_EQ(t->addObservation(c.at(10.0)), TrackerVerdict::kAccepted);
  SeamObservation repeat = c.at(10.5);
  repeat.trigger_index = 0;  // an older trigger than the one accepted: delivered out of order
  EXPECT_EQ(t->addObservation(repeat), TrackerVerdict::kOutOfOrder);
  EXPECT_EQ(t->addObservation(c.at(10.1)), TrackerVerdict::kTooClose);  // 0.1 mm < 0.2 mm
  SeamObservation off = c.at(11.0);
  off.features = SensorFeatures{};
  EXPECT_EQ(t->addObservation(off), TrackerVerdict::kOffsheet);
  SeamObservation far = c.at(11.0);
  far.T_F_G = Pose(far.T_F_S.transformPoint({0.0, 3.2, 0.0}), far.T_F_S.orientation());  // 3.2 mm off
  EXPECT_EQ(t->addObservation(far), TrackerVerdict::kTooFarFromNominal);
  SeamObservation behind = c.at(9.0);  // a newer trigger, but 1 mm back along the nominal
  EXPECT_EQ(t->addObservation(behind), TrackerVerdict::kOutOfOrder);
  EXPECT_EQ(t->addObservation(c.at(10.3)), TrackerVerdict::kAccepted);  // 0.3 mm: enough
  const TrackerCounters n = t->counters();
  EXPECT_EQ(n.observations, 7U);
  EXPECT_EQ(n.count(TrackerVerdict::kAccepted), 2U);
  EXPECT_EQ(n.count(TrackerVerdict::kOutOfOrder), 2U);
  EXPECT_EQ(n.count(TrackerVerdict::kTooClose), 1U);
  EXPECT_EQ(n.count(TrackerVerdict::kOffsheet), 1U);
  EXPECT_EQ(n.count(TrackerVerdict::kTooFarFromNominal), 1U);
}

TEST(ThesisSeamTracker, ThresholdsAreConfigurable) {
  TrackerCase c;
  SeamTrackerConfig config;
  config.min_spacing_mm = 0.05;
  config.max_nominal_deviation_mm = 5.0;
  auto t = tracker(config);
  ASSERT_TRUE(t->begin(c.setup()).ok());
  EXPECT_EQ(t->addObservation(c.at(10.0)), TrackerVerdict::kAccepted);
  EXPECT_EQ(t->addObservation(c.at(10.1)), TrackerVerdict::kAccepted);
  SeamObservation far = c.at(11.0);
  far.T_F_G = Pose(far.T_F_S.transformPoint({0.0, 4.0, 0.0}), far.T_F_S.orientation());
  EXPECT_EQ(t->addObservation(far), TrackerVerdict::kAccepted);
  SeamTrackerConfig bad;
  bad.fit_points = 7;  // must be even
  EXPECT_EQ(ThesisSeamTracker::create(bad).error().kind(), ErrorKind::kInvalidArgument);
}

// Tracks the whole seam; every path point: the laser on the actual seam within `on_seam_mm` (the
// first and last three within `ends_mm`), the sensor within `sensor_mm` of the nominal trajectory
// wherever the look-ahead reaches it.
void trackAndCheck(TrackerCase& c, double on_seam_mm, double ends_mm, double sensor_mm) {
  auto t = tracker();
  ASSERT_TRUE(t->begin(c.setup()).ok());
  const Eigen::Vector3d P_L_S = sensorInLaserFrame(referenceSensorTool(), referenceLaserTool());
  std::vector<PathPoint> points;
  for (double s = 0.0; s < c.nominal->length(); s += 0.5) {
    EXPECT_EQ(t->addObservation(c.at(s)), TrackerVerdict::kAccepted) << s;
    for (const PathPoint& p : takeAll(*t)) points.push_back(p);
  }
  t->finish();
  for (const PathPoint& p : takeAll(*t)) points.push_back(p);
  ASSERT_GT(points.size(), 60U);
  ClosestPointHint on_actual;
  ClosestPointHint on_nominal;
  ClosestPointHint sensor_on_nominal;
  const SeamTrackerConfig config;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Pose& T_F_L = points[i].T_F_T;
    // The laser on the actual seam: the filter's error on the 10 mm sine (curvature up to 0.04/mm),
    // larger at the two ends where the window cannot be centred.
    // Where the look-ahead reaches the nominal trajectory, the sensor is on it (ε = 0.1 mm, the
    // averaging of the orientations); in the last l mm the last correction is kept.
    const double along = c.nominal->arcLength(closestPoint(*c.nominal, T_F_L.position(), on_nominal).location);
    const bool end = along < 9.0 || along > c.nominal->length() - 9.0;  // m/2 locations and a path step
    EXPECT_LT(closestPoint(*c.actual, T_F_L.position(), on_actual).distance_mm, end ? ends_mm : on_seam_mm) << i;
    const double sensor_miss = closestPoint(*c.nominal, T_F_L.transformPoint(P_L_S), sensor_on_nominal).distance_mm;
    if (along < c.nominal->length() - 55.0 - 8.0) {  // l and the half window of the average
      EXPECT_LT(sensor_miss, sensor_mm) << i;
    }
    EXPECT_EQ(points[i].motion, config.weld_motion);
    EXPECT_EQ(points[i].equipment, config.weld_equipment);
    if (i > 0 && i + 1 < points.size()) {
      EXPECT_GE(T_F_L.distanceTo(points[i - 1].T_F_T), config.add_distance_mm - 1e-9);
    }
  }
  // The first path point is the start of the actual seam, the last its end.
  EXPECT_LT((points.front().T_F_T.position() - c.actual->position({0, 0.0})).norm(), ends_mm);
  const SeamLocation end{c.actual->segmentCount() - 1, 1.0};
  EXPECT_LT((points.back().T_F_T.position() - c.actual->position(end)).norm(), 0.6);  // within one step of 0.5 mm
  const TrackerCounters n = t->counters();
  EXPECT_GT(n.corrections_applied, 0U);
  EXPECT_GT(n.corrections_kept, 0U);  // the last l mm
  EXPECT_EQ(n.path_points_emitted, points.size());
}

TEST(ThesisSeamTracker, PathPointsFollowTheActualLineAndKeepTheSensorOnTheNominal) {
  // The line 1 mm to the side, 0.4 mm lower and turned 0.4° (2.4 mm off at its end): the
  // corrected orientation varies linearly along it, so the averaged one keeps the sensor on the
  // nominal trajectory to the intersection's ε (0.1 mm).
  TrackerCase c(StandardSeam::kLine, Pose::translation(0.0, 1.0, -0.4) * Pose::rotZ(degToRad(0.4)));
  trackAndCheck(c, 1e-6, 1e-6, 0.1);
}

TEST(ThesisSeamTracker, PathPointsFollowTheActualSineAndKeepTheSensorNearTheNominal) {
  // The 10 mm sine of wavelength 100 mm (curvature up to 0.04 /mm): the quadratic over ±8 mm
  // leaves the laser within 0.01 mm of it (0.06 mm at the ends, where the window is off-centre);
  // the average of the corrected orientations over ±8 mm is off their curve by their second
  // derivative times (8 mm)²/6, up to 0.013 rad, which the 55 mm look-ahead turns into up to
  // 0.75 mm at the sensor (0.9 mm measured) — well inside the 14 mm field of view.
  TrackerCase c;
  trackAndCheck(c, 0.01, 0.06, 1.0);
}

TEST(ThesisSeamTracker, TheFilterSmoothsSensorNoise) {
  TrackerCase c;
  SeamTrackerConfig config;
  config.add_distance_mm = 0.0;  // every filtered location becomes a path point
  auto t = tracker(config);
  ASSERT_TRUE(t->begin(c.setup(false)).ok());
  Random rng(4);
  std::vector<PathPoint> points;
  for (double s = 0.0; s < c.nominal->length(); s += 0.5) {
    ASSERT_EQ(t->addObservation(c.at(s, &rng, 0.1)), TrackerVerdict::kAccepted);
  }
  t->finish();
  points = takeAll(*t);
  ClosestPointHint h;
  double sum2 = 0.0;
  for (const PathPoint& p : points) sum2 += std::pow(closestPoint(*c.actual, p.T_F_T.position(), h).distance_mm, 2);
  const double rms = std::sqrt(sum2 / static_cast<double>(points.size()));
  // Uniform noise of ±0.1 mm on each coordinate: 0.058 mm RMS per axis, 0.082 mm across the seam
  // (two axes); the m = 32 quadratic filter takes it down by √(1/0.0835) ≈ 3.5, more at the ends'
  // off-centre windows less: well below the raw noise.
  EXPECT_LT(rms, 0.035);
  EXPECT_GT(rms, 0.005);
}

TEST(ThesisSeamTracker, StopsAddingOnceTheSensorHasPassedTheNominalEnd) {
  TrackerCase c;
  auto t = tracker();
  ASSERT_TRUE(t->begin(c.setup()).ok());
  for (double s = 0.0; s < 60.0; s += 0.5) ASSERT_EQ(t->addObservation(c.at(s)), TrackerVerdict::kAccepted);
  // The actual seam ends here: the sensor goes on along the nominal trajectory and sees nothing.
  for (double s = 60.0; s < c.nominal->length(); s += 0.5) {
    SeamObservation off = c.at(s);
    off.features = SensorFeatures{};
    ASSERT_EQ(t->addObservation(off), TrackerVerdict::kOffsheet);
  }
  SeamObservation beyond = c.at(100.0);
  const SeamLocation end{c.nominal->segmentCount() - 1, 1.0};
  beyond.T_F_S = c.nominal->frame(end) * Pose::translation(2.0, 0.0, 0.0);  // 2 mm past the end
  EXPECT_EQ(t->addObservation(beyond), TrackerVerdict::kPastNominalEnd);
  EXPECT_TRUE(t->progress().finished);
  EXPECT_TRUE(t->progress().sensor_past_nominal_end);
  EXPECT_EQ(t->addObservation(c.at(61.0)), TrackerVerdict::kNotTracking);
  const std::vector<PathPoint> points = takeAll(*t);
  ASSERT_FALSE(points.empty());
  // Everything accepted was filtered and given out, up to the last location (its window off-centre).
  EXPECT_LT((points.back().T_F_T.position() - c.actual->position(c.actual->locationAtArcLength(59.5))).norm(), 0.06);
}

TEST(ThesisSeamTracker, ReportsHowFarThePathReachesAheadOfTheLaser) {
  TrackerCase c(StandardSeam::kLine, Pose::translation(0.0, 1.0, 0.0));
  auto t = tracker();
  ASSERT_TRUE(t->begin(c.setup()).ok());
  for (double s = 0.0; s < 100.0; s += 0.5) (void)t->addObservation(c.at(s));
  const TrackerProgress p = t->progress();
  EXPECT_TRUE(p.has_path);
  EXPECT_NEAR(p.sensor_at_mm, 99.5, 0.01);
  // The laser is l = 55 mm behind the sensor along x_S; the last path point at most m/2 locations
  // (8 mm) and one add distance behind the sensor.
  EXPECT_NEAR(p.laser_at_mm, 99.5 - 55.0, 1e-9);
  EXPECT_GT(p.last_point_at_mm, 99.5 - 8.5 - 3.0);
  EXPECT_NEAR(p.reach_ahead_mm, p.last_point_at_mm - p.laser_at_mm, 1e-12);
}

TEST(ThesisSeamTracker, ABufferNobodyEmptiesFillsAndSaysSo) {
  TrackerCase c;
  SeamTrackerConfig config;
  config.add_distance_mm = 0.0;
  config.path_point_capacity = 4;
  config.seam_buffer_capacity = 40;
  auto t = tracker(config);
  ASSERT_TRUE(t->begin(c.setup()).ok());
  std::size_t full = 0;
  for (double s = 0.0; s < 40.0; s += 0.5) full += t->addObservation(c.at(s)) == TrackerVerdict::kBufferFull ? 1U : 0U;
  EXPECT_GT(full, 0U);
  EXPECT_EQ(t->counters().count(TrackerVerdict::kBufferFull), full);
}

TEST(ThesisSeamTracker, DoesNotAllocateAfterBegin) {
  TrackerCase c;
  auto t = tracker();
  ASSERT_TRUE(t->begin(c.setup()).ok());
  std::vector<SeamObservation> observations;
  Random rng(1);
  for (double s = 0.0; s < c.nominal->length(); s += 0.25) observations.push_back(c.at(s, &rng, 0.02));
  std::vector<PathPoint> out(16);
  const test::AllocationCounter allocations;
  std::size_t taken = 0;
  for (const SeamObservation& o : observations) {
    (void)t->addObservation(o);
    taken += t->takePathPoints(out);
  }
  t->finish();
  while (const std::size_t n = t->takePathPoints(out)) taken += n;
  EXPECT_EQ(allocations.count(), 0U);
  EXPECT_GT(taken, 50U);
}

TEST(ThesisSeamTracker, RefusesASetupWithoutNominalOrLookAhead) {
  auto t = tracker();
  EXPECT_EQ(t->begin(TrackingSetup{}).error().kind(), ErrorKind::kInvalidArgument);
  TrackerCase c;
  TrackingSetup same = c.setup();
  same.T_N_S = same.T_N_L;
  EXPECT_EQ(t->begin(same).error().kind(), ErrorKind::kInvalidArgument);
  same.correct_orientation = false;  // teaching along the nominal needs no look-ahead
  EXPECT_TRUE(t->begin(same).ok());
  EXPECT_EQ(tracker()->addObservation(c.at(1.0)), TrackerVerdict::kNotTracking);
}

}  // namespace
}  // namespace rlw
