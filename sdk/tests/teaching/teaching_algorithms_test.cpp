// teaching_algorithms_test.cpp — the adapted tractrix (eq. 5.4–5.6) and polyfit (eq. 5.7–5.15)
// predictions, on their own and teaching the standard seams with the ideal sensor model in a loop
// (rlw/teaching/tractrix.hpp, rlw/teaching/polyfit.hpp; thesis 5.3).
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "../seam/seam_test_support.hpp"

#include "rlw/core/units.hpp"
#include "rlw/seam/closest_point.hpp"
#include "rlw/seam/standard_seam.hpp"
#include "rlw/sensor/laser_line_sensor_model.hpp"
#include "rlw/sensor/seam_pose_in_sensor.hpp"
#include "rlw/teaching/polyfit.hpp"
#include "rlw/teaching/tractrix.hpp"

namespace rlw {
namespace {

const LaserLineSensorSpec kTeachSpec = LaserLineSensorSpec::falldorfS5A();

SensorFeatures features(double sy, double sz, double srx_rad) {
  SensorFeatures f;
  f.onsheet = true;
  f.sx_mm = sz * std::tan(kTeachSpec.diode_angle_rad);
  f.sy_mm = sy;
  f.sz_mm = sz;
  f.srx_rad = srx_rad;
  return f;
}

TEST(Tractrix, TurnsAShareOfTheMeasuredDeviation) {
  const Pose G = Pose::translation(10, 20, 30);
  TractrixParameters p;
  // Found 0.5 mm to the left (+y): turn about z by K_α atan(0.5 / 2) and step Δs along the new x.
  const Pose left = tractrixPrediction(G, features(0.5, 0.0, 0.0), kTeachSpec, p);
  const double alpha = 0.25 * std::atan(0.5 / 2.0);
  EXPECT_LT((left.position() - G.transformPoint({2.0 * std::cos(alpha), 2.0 * std::sin(alpha), 0.0})).norm(), 1e-12);
  EXPECT_NEAR(left.angleTo(G), alpha, 1e-12);
  // Found 0.5 mm above (+z, away from the sheet): the step climbs towards it.
  const Pose above = tractrixPrediction(G, features(0.0, 0.5, 0.0), kTeachSpec, p);
  const Eigen::Vector3d step = G.inverse().transformPoint(above.position());
  const double beta = 0.25 * std::atan(0.5 / 2.0);
  EXPECT_NEAR(step.z(), 2.0 * std::sin(beta), 1e-12);
  EXPECT_NEAR(step.x(), 2.0 * std::cos(beta), 1e-12);
  // No deviation: straight on.
  EXPECT_TRUE(tractrixPrediction(G, features(0.0, 0.0, 0.0), kTeachSpec, p).isApprox(G * Pose::translation(2, 0, 0)));
}

TEST(Tractrix, ExpressesTheOffsetInTheTiltedSeamFrame) {
  // A sheet tilted by θ = 30° about x_S: G = S · Trans(s) · Rot_x(θ). A seam found at a point of
  // the tilted sheet, 1 mm along the sheet from where the sensor expected it, lies in G's x-y plane:
  // no pitch (β = 0) is called for. Rotating by s_rx (the printed eq. 5.5–5.6) would ask for one.
  const double theta = degToRad(30.0);
  const double srx = std::atan(std::tan(kTeachSpec.diode_angle_rad) * std::tan(theta));  // the line angle it shows
  const Eigen::Vector3d offset_S = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitX()) * Eigen::Vector3d(0, 1.0, 0);
  const SensorFeatures f = features(offset_S.y(), offset_S.z(), srx);
  const Pose S = Pose::identity();
  const Pose G = S * seamPoseInSensor(f, kTeachSpec);
  const Pose next = tractrixPrediction(G, f, kTeachSpec, TractrixParameters{});
  const Eigen::Vector3d step_G = G.inverse().transformPoint(next.position());
  EXPECT_NEAR(step_G.z(), 0.0, 1e-12);
  EXPECT_GT(step_G.y(), 0.1);
  const double printed_z = f.sy_mm * std::sin(srx) + f.sz_mm * std::cos(srx);  // eq. 5.6's argument
  EXPECT_GT(std::abs(printed_z), 0.1);
}

// Teaches a standard seam with the ideal sensor model: predict, measure at the prediction, repeat.
// Returns the largest |s_y|, |s_z| seen and whether the seam stayed in view to the end.
struct LoopResult {
  bool in_view = true;
  std::size_t steps = 0;
  double max_lateral_mm = 0.0;
  double max_seam_distance_mm = 0.0;  ///< of the taught locations from the seam
};
LoopResult teachInALoop(StandardSeam kind, const std::function<Pose(const std::vector<Pose>&, const Pose&, const SensorFeatures&)>& predict) {
  const auto seam = std::make_shared<const SeamModel>(*makeStandardSeam(kind, test::inProductFrame()));
  LaserLineSensorModel sensor = *LaserLineSensorModel::create(kTeachSpec, seam);
  Pose T_F_S = seam->frame(seam->locationAtArcLength(1.0));
  std::vector<Pose> taught;
  LoopResult out;
  ClosestPointHint hint;
  double length = 0.0;
  while (length < seam->length() - 4.0) {
    const SensorFeatures f = sensor.measureNominal(T_F_S);
    if (!f.onsheet) {
      out.in_view = false;
      return out;
    }
    const Pose G = T_F_S * seamPoseInSensor(f, kTeachSpec);
    if (!taught.empty()) length += G.distanceTo(taught.back());
    taught.push_back(G);
    ++out.steps;
    out.max_lateral_mm = std::max({out.max_lateral_mm, std::abs(f.sy_mm), std::abs(f.sz_mm)});
    out.max_seam_distance_mm = std::max(out.max_seam_distance_mm, closestPoint(*seam, G.position(), hint).distance_mm);
    T_F_S = predict(taught, T_F_S, f);
  }
  return out;
}

TEST(Tractrix, TeachesEveryStandardSeamAndThePrintedPitchSignLosesTheCurvedOne) {
  const TractrixParameters p;
  for (const StandardSeam kind : {StandardSeam::kCorner, StandardSeam::kSine, StandardSeam::kCurved}) {
    const LoopResult r = teachInALoop(kind, [&](const std::vector<Pose>& g, const Pose&, const SensorFeatures& f) {
      return tractrixPrediction(g.back(), f, kTeachSpec, p);
    });
    EXPECT_TRUE(r.in_view) << toString(kind);
    EXPECT_GT(r.steps, 95U) << toString(kind);
    EXPECT_LT(r.max_seam_distance_mm, 1e-6) << toString(kind);  // the ideal sensor finds the seam exactly
    EXPECT_LT(r.max_lateral_mm, 5.0) << toString(kind);
  }
  // With the sign of eq. 5.6 as printed, the sensor climbs away from the sheet that falls away.
  const LoopResult printed = teachInALoop(StandardSeam::kCurved, [&](const std::vector<Pose>& g, const Pose&,
                                                                      const SensorFeatures& f) {
    const double theta = surfaceTiltFromLineAngle(f.srx_rad, kTeachSpec.diode_angle_rad);
    const double y = f.sy_mm * std::cos(theta) + f.sz_mm * std::sin(theta);
    const double z = -f.sy_mm * std::sin(theta) + f.sz_mm * std::cos(theta);
    return g.back() * Pose::rotZ(p.k_alpha * std::atan(y / p.step_mm)) * Pose::rotY(p.k_beta * std::atan(z / p.step_mm)) *
           Pose::translation(p.step_mm, 0, 0);
  });
  EXPECT_FALSE(printed.in_view);
}

TEST(Polyfit, ExtrapolatesAStraightSeamExactly) {
  std::vector<Pose> g;
  const Pose frame = Pose::fromXyzEulerDeg(5, 6, 7, 10, -20, 30);
  for (int j = 0; j < 7; ++j) g.push_back(frame * Pose::translation(2.0 * j, 0, 0));
  const Result<Pose> next = polyfitPrediction(g, g.back(), PolyfitParameters{});
  ASSERT_TRUE(next.ok());
  EXPECT_TRUE(next->isApprox(frame * Pose::translation(14.0, 0, 0), 1e-9, 1e-9));
}

TEST(Polyfit, AShortLastStepIsNotExtrapolatedAsAWholeOne) {
  // 32 steps of 2 mm along an arc of radius 1 m, then one of 0.2 mm (teaching's last, cut to end
  // on the length). Counted as a 33rd whole step, the fit's end would lie about 1.8 mm further on
  // (the sensor carried off the end of the corner seam with a tool error, `rlw sim teach`).
  constexpr double kRadiusMm = 1000.0;
  const auto on_arc = [&](double s_mm) {
    const double a = s_mm / kRadiusMm;
    return Pose(Eigen::Vector3d(kRadiusMm * std::sin(a), kRadiusMm * (1.0 - std::cos(a)), 0.0),
                Eigen::Quaterniond(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ())));
  };
  std::vector<Pose> g;
  for (int j = 0; j <= 32; ++j) g.push_back(on_arc(2.0 * j));
  g.push_back(on_arc(64.2));
  PolyfitParameters p;
  p.step_mm = 0.01;
  const Result<Pose> next = polyfitPrediction(g, g.back(), p);
  ASSERT_TRUE(next.ok());
  // A quadratic in the chord length is within a few µm of the arc over the 64 mm window.
  EXPECT_LT((next->position() - on_arc(64.21).position()).norm(), 0.005);
  std::vector<Pose> twice = g;
  twice.push_back(g.back());
  EXPECT_FALSE(polyfitPrediction(twice, g.back(), p).ok());  // two that coincide: no parameter between them
}

TEST(Polyfit, OrientationFromTheFitAndTheNormalsWithKGamma) {
  // Locations along a line in the x-y plane at 30° whose frames still point along x: the predicted
  // frame turns x onto the line (eq. 5.12–5.15) and K_γ takes that share of the turn.
  std::vector<Pose> g;
  const Eigen::Vector3d d(std::cos(degToRad(30.0)), std::sin(degToRad(30.0)), 0.0);
  for (int j = 0; j < 7; ++j) g.push_back(Pose(2.0 * j * d, Eigen::Quaterniond::Identity()));
  PolyfitParameters p;
  p.k_gamma = 1.0;
  const Pose full = *polyfitPrediction(g, g.back(), p);
  EXPECT_LT((full.transformVector(Eigen::Vector3d::UnitX()) - d).norm(), 1e-9);
  EXPECT_LT((full.transformVector(Eigen::Vector3d::UnitZ()) - Eigen::Vector3d::UnitZ()).norm(), 1e-9);
  EXPECT_LT((full.position() - 14.0 * d).norm(), 1e-9);
  p.k_gamma = 0.25;
  EXPECT_NEAR(polyfitPrediction(g, g.back(), p)->angleTo(g.back()), 0.25 * degToRad(30.0), 1e-9);
  p.k_gamma = 0.0;
  EXPECT_NEAR(polyfitPrediction(g, g.back(), p)->angleTo(g.back()), 0.0, 1e-12);
  // One location only: a step along its x.
  EXPECT_TRUE(polyfitPrediction(std::span(g).first(1), g[0], p)->isApprox(Pose::translation(2, 0, 0), 1e-12, 1e-12));
  EXPECT_FALSE(polyfitPrediction({}, g[0], p).ok());
}

TEST(Polyfit, TeachesEveryStandardSeam) {
  const PolyfitParameters p;
  for (const StandardSeam kind : {StandardSeam::kCorner, StandardSeam::kSine, StandardSeam::kCurved}) {
    const LoopResult r = teachInALoop(kind, [&](const std::vector<Pose>& g, const Pose& s, const SensorFeatures&) {
      return *polyfitPrediction(g, s, p);
    });
    EXPECT_TRUE(r.in_view) << toString(kind);
    EXPECT_GT(r.steps, 95U) << toString(kind);
    EXPECT_LT(r.max_seam_distance_mm, 1e-6) << toString(kind);
    EXPECT_LT(r.max_lateral_mm, 5.0) << toString(kind);
  }
}

}  // namespace
}  // namespace rlw
