// path_figures_test.cpp — location passes, Cartesian bounds, rest and stop figures on a synthetic
// line: what a good generator produces passes, a location off the path, a descriptor slower than
// the motion, a stop slower than its ramp and a robot that never stops fail.
#include <gtest/gtest.h>

#include "rlw/conformance/cartesian_figures.hpp"
#include "rlw/conformance/location_passes.hpp"
#include "rlw/conformance/rest_figures.hpp"
#include "rlw/conformance/stop_figures.hpp"
#include "stream_support.hpp"

namespace rlw::conformance::test {
namespace {

MotionDescriptor bounds(double speed_mm_s) {
  MotionDescriptor m;
  m.linear_velocity_mm_s = speed_mm_s;
  return m;
}

// 98 mm/s at 980 mm/s², as a generator planning at 98 % of 100 mm/s and 1 m/s² would; at rest
// on x = 100 mm.
MotionRecord goodLine() {
  return lineRecord(98.0, 980.0, (100.0 - 4.9) / 98.0 + 0.05, 980.0, {37.3, 100.0}, bounds(100.0));
}

TEST(LocationPasses, TheDesiredPathPassesEveryLocationWithinANanometreOrSo) {
  const MotionRecord r = goodLine();
  const std::vector<LocationPass> passes = locationPasses(r);
  ASSERT_EQ(passes.size(), 2U);
  EXPECT_LT(passes[0].t_ns, passes[1].t_ns);
  // x = 37.3 mm is passed at 37.3 / 98 + 0.05 s, between two samples.
  EXPECT_NEAR(passes[0].t_ns * 1e-9, 37.3 / 98.0 + 0.05, 1e-4);
  const Figure f = locationMiss(r, passes);
  EXPECT_TRUE(f.passed()) << describe(f);
  EXPECT_LT(f.value, 0.01);
}

TEST(LocationPasses, ALocationTwoMicrometresOffThePathIsMissed) {
  MotionRecord r = goodLine();
  r.points[0].T_F_T = Pose::translation(37.3, 0.002, 0.0);
  const Figure f = locationMiss(r, locationPasses(r));
  EXPECT_FALSE(f.passed()) << describe(f);
  EXPECT_NEAR(f.value, 2.0, 0.01);
  EXPECT_NE(f.where.find("location 1 of 2"), std::string::npos) << f.where;
}

TEST(CartesianFigures, WithinTheDescriptorPassesAndASlowerDescriptorFails) {
  MotionRecord r = goodLine();
  const CartesianFigures ok = cartesianFigures(r, locationPasses(r));
  EXPECT_NEAR(ok.linear_speed.value, 0.98, 1e-6) << describe(ok.linear_speed);
  EXPECT_NEAR(ok.linear_acceleration.value, 0.98, 0.01) << describe(ok.linear_acceleration);
  EXPECT_TRUE(ok.angular_speed.passed() && ok.angular_acceleration.passed());
  // The second segment allows only 90 mm/s: the cruise there is 9 % too fast.
  r.points[1].motion = bounds(90.0);
  const CartesianFigures bad = cartesianFigures(r, locationPasses(r));
  EXPECT_FALSE(bad.linear_speed.passed()) << describe(bad.linear_speed);
  EXPECT_NEAR(bad.linear_speed.value, 98.0 / 90.0, 1e-6);
  EXPECT_NE(bad.linear_speed.where.find("segment 2"), std::string::npos) << bad.linear_speed.where;
}

TEST(RestFigures, AtRestOnTheLastLocation) {
  const RestFigures rest = restFigures(goodLine());
  EXPECT_LT(rest.position_error.value, 0.01) << describe(rest.position_error);
  EXPECT_TRUE(rest.orientation_error.passed() && rest.joint_speed.passed() &&
              rest.measured_position_error.passed());
  MotionRecord elsewhere = goodLine();
  elsewhere.points.back().T_F_T = Pose::translation(100.005, 0.0, 0.0);
  EXPECT_FALSE(restFigures(elsewhere).position_error.passed());
}

TEST(StopFigures, ARampAtTheBoundPassesAndASlowerOneFails) {
  // Stop at t = 0.5 s from 98 mm/s.
  const MotionRecord good = lineRecord(98.0, 980.0, 0.5, 980.0, {150.0, 200.0}, bounds(100.0));
  const StopFigures ok = stopFigures(good, 500'000'000, bounds(100.0));
  EXPECT_TRUE(ok.time.passed()) << describe(ok.time);
  EXPECT_TRUE(ok.distance.passed()) << describe(ok.distance);
  EXPECT_NEAR(ok.time.value, 0.1, 0.005);
  EXPECT_NEAR(ok.distance.value, 98.0 * 0.1 / 2.0, 0.05);
  const MotionRecord slow = lineRecord(98.0, 980.0, 0.5, 500.0, {150.0, 200.0}, bounds(100.0));
  const StopFigures late = stopFigures(slow, 500'000'000, bounds(100.0));
  EXPECT_FALSE(late.time.passed()) << describe(late.time);
  EXPECT_FALSE(late.distance.passed()) << describe(late.distance);
  EXPECT_TRUE(lineDeviation(slow, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()).passed());
}

TEST(StopFigures, ARobotThatNeverStopsFails) {
  MotionRecord r = lineRecord(98.0, 980.0, 0.5, 980.0, {150.0, 200.0}, bounds(100.0));
  r.samples.resize(130);  // the record ends at 0.52 s, still moving
  const StopFigures f = stopFigures(r, 500'000'000, bounds(100.0));
  EXPECT_FALSE(f.time.passed());
  EXPECT_NE(f.time.where.find("still moving"), std::string::npos) << f.time.where;
}

}  // namespace
}  // namespace rlw::conformance::test
