// dense_seam_test.cpp — densely taught seams (a location every 1, 2 or 5 mm on the standard seams of
// thesis 5.4) through the setpoint generator: how far the desired path leaves the seam, and the
// tool's orientation the seam frame (rlw/motion/location_tangents.hpp; docs/motion.md, "Path
// shape", has the figures before and after the Akima circle tangents).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "motion_test_support.hpp"

namespace rlw {
namespace {

struct DenseFigures {
  double position_mm = 0.0;     // largest distance of a setpoint from the seam curve
  double orientation_deg = 0.0; // largest angle between the tool and the seam frame there
};

// A standard seam from base points every 0.1 mm: its Catmull-Rom spline is the seam's geometry to
// well below a nanometre, whichever interpolation the taught locations then get; and its truth, the
// seam frame every 0.01 mm of arc length. Made once per seam for the three spacings.
struct FineSeam {
  SeamModel seam;
  std::vector<Pose> truth;
};

FineSeam fineSeam(StandardSeam kind) {
  StandardSeamParameters fine;
  fine.spacing_mm = 0.1;
  fine.line.base_points = 2001;
  Result<SeamModel> seam = makeStandardSeam(kind, fine);
  EXPECT_TRUE(seam.ok());
  FineSeam f{std::move(*seam), {}};
  const int pieces = static_cast<int>(std::ceil(f.seam.length() / 0.01));
  f.truth.reserve(static_cast<std::size_t>(pieces) + 1);
  for (int i = 0; i <= pieces; ++i) {
    f.truth.push_back(f.seam.frame(f.seam.locationAtArcLength(i * f.seam.length() / pieces)));
  }
  return f;
}

DenseFigures followDenseSeam(const FineSeam& fine, double spacing_mm) {
  const SeamModel* seam = &fine.seam;
  const std::vector<Pose>& truth = fine.truth;
  // The taught locations: the seam frame every `spacing_mm`, and the last point.
  std::vector<PathPoint> points;
  const int n = static_cast<int>(std::ceil(seam->length() / spacing_mm));
  for (int i = 1; i <= n; ++i) {
    const double s = std::min(seam->length(), i * seam->length() / n);
    points.push_back({seam->frame(seam->locationAtArcLength(s)), test::descriptor(100.0), {}});
  }
  const RobotSpec spec = RobotSpec::rx90();
  const Tool tool = test::laserTool();
  const Result<JointVector> q0 = igm(spec, truth.front() * tool.T_N_T.inverse(),
                                     Configuration{Shoulder::kLefty, Elbow::kAbove, Wrist::kPositive});
  EXPECT_TRUE(q0.ok());
  auto c = std::move(MotionController::create(spec, MotionControllerConfig{}, *q0).value());
  const Status started = c->startTrajectory(tool, Frame{}, points);
  EXPECT_TRUE(started.ok()) << (started.ok() ? "" : started.error().describe());
  DenseFigures f;
  std::size_t near = 0;
  for (int k = 0; k < 100000 && c->moving(); ++k) {
    const Setpoint sp = c->cycle();
    const Eigen::Vector3d p = sp.T_F_T.position();
    // The nearest piece of the truth polyline, searching forward from the last (the path runs along
    // the seam): 2 mm ahead, five times what a setpoint moves in a 4 ms cycle at 100 mm/s.
    const auto toPiece = [&](std::size_t j) {
      const Eigen::Vector3d a = truth[j].position();
      const Eigen::Vector3d ab = truth[j + 1].position() - a;
      const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
      return (a + t * ab - p).norm();
    };
    double best = toPiece(near);
    for (std::size_t j = near + 1; j + 1 < truth.size() && j < near + 200; ++j) {
      const double d = toPiece(j);
      if (d < best) {
        best = d;
        near = j;
      }
    }
    f.position_mm = std::max(f.position_mm, best);
    f.orientation_deg = std::max(f.orientation_deg, radToDeg(sp.T_F_T.angleTo(truth[near])));
  }
  EXPECT_FALSE(c->moving());
  return f;
}

// Within 1, 3 and 20 µm of every standard seam at 1, 2 and 5 mm spacing. The three-point (Bessel)
// tangents of the generator before left the corner seam's R 20 arc by 3.6, 34 and 49 µm.
TEST(DenseSeam, TheDesiredPathStaysOnADenselyTaughtSeam) {
  for (const StandardSeam kind : {StandardSeam::kLine, StandardSeam::kCorner, StandardSeam::kSine,
                                  StandardSeam::kCurved, StandardSeam::kCurvedSine}) {
    const FineSeam fine = fineSeam(kind);
    for (const auto& [spacing, bound] : {std::pair{1.0, 1e-3}, std::pair{2.0, 3e-3}, std::pair{5.0, 20e-3}}) {
      const DenseFigures f = followDenseSeam(fine, spacing);
      EXPECT_LT(f.position_mm, bound) << toString(kind) << " every " << spacing << " mm";
      std::printf("dense %s %.0f mm: %.3e mm %.3e deg\n", std::string(toString(kind)).c_str(), spacing, f.position_mm,
                  f.orientation_deg);
    }
  }
}

}  // namespace
}  // namespace rlw
