// image_processing_test.cpp — threshold, circular erosion, dilation, skeleton, centre of gravity,
// spots and the Hough transform of the calibration procedures (thesis 4.2.2, 4.4.2).
#include <cmath>

#include <gtest/gtest.h>

#include "rlw/calibration/binary_image.hpp"
#include "rlw/calibration/coaxial_camera_model.hpp"
#include "rlw/calibration/hough_line.hpp"
#include "rlw/calibration/spot_detection.hpp"
#include "rlw/core/units.hpp"

namespace rlw {
namespace {

// A 640 × 480 image, dark, with an anti-aliased disk (4 × 4 supersampled) of gray level `level`.
Image blank(int background = 10) {
  Image image;
  image.width_px = 640;
  image.height_px = 480;
  image.pixels.assign(640 * 480, static_cast<std::uint8_t>(background));
  return image;
}

void disk(Image& image, double cu, double cv, double radius, int level) {
  for (int v = 0; v < image.height_px; ++v) {
    for (int u = 0; u < image.width_px; ++u) {
      int inside = 0;
      for (int k = 0; k < 16; ++k) {
        const double su = u + (k % 4 + 0.5) / 4.0 - 0.5;
        const double sv = v + (k / 4 + 0.5) / 4.0 - 0.5;
        inside += (su - cu) * (su - cu) + (sv - cv) * (sv - cv) <= radius * radius ? 1 : 0;
      }
      if (inside == 0) continue;
      std::uint8_t& p = image.pixels[static_cast<std::size_t>(v) * 640 + static_cast<std::size_t>(u)];
      p = static_cast<std::uint8_t>(std::max<int>(p, p + (level - p) * inside / 16));
    }
  }
}

// A bar from (u0, v0) along angle `a`, `length` long and `width` wide.
void bar(Image& image, double u0, double v0, double a, double length, double width, int level) {
  const double c = std::cos(a);
  const double s = std::sin(a);
  for (int v = 0; v < image.height_px; ++v) {
    for (int u = 0; u < image.width_px; ++u) {
      const double along = (u - u0) * c + (v - v0) * s;
      const double across = -(u - u0) * s + (v - v0) * c;
      if (along >= 0.0 && along <= length && std::abs(across) <= 0.5 * width) {
        image.pixels[static_cast<std::size_t>(v) * 640 + static_cast<std::size_t>(u)] = static_cast<std::uint8_t>(level);
      }
    }
  }
}

TEST(ImageProcessing, ThresholdKeepsWhatIsAtOrAboveTheLevel) {
  Image image = blank();
  image.pixels[5] = 60;
  image.pixels[6] = 59;
  const BinaryImage b = threshold(image, 60);
  EXPECT_EQ(b.count(), 1U);
  EXPECT_TRUE(b.at(5, 0));
  EXPECT_EQ(toImage(b).pixels[5], 255);
}

TEST(ImageProcessing, ErosionRemovesTheLineAndShrinksTheSpotByTheMask) {
  Image image = blank();
  disk(image, 300.0, 200.0, 12.0, 230);      // the spot: 24 px across
  bar(image, 315.0, 200.0, 0.05, 150.0, 6.0, 200);  // the line: 6 px wide
  const BinaryImage eroded = erode(threshold(image, 60), 15);
  const std::optional<CentreOfGravity> cog = centreOfGravity(eroded);
  ASSERT_TRUE(cog);
  // A disk of radius 12 (a little more at the threshold) eroded by a mask of diameter 15 (offsets up
  // to 7 px) keeps a radius of about 5.
  EXPECT_GT(static_cast<double>(cog->count), kPi * 4.5 * 4.5);
  EXPECT_LT(static_cast<double>(cog->count), kPi * 5.5 * 5.5);
  EXPECT_LT((cog->centre_px - Eigen::Vector2d(300.0, 200.0)).norm(), 0.1);
  for (int u = 330; u < 460; ++u) EXPECT_FALSE(eroded.at(u, 201)) << u;  // no line left
}

TEST(ImageProcessing, DilationAndSkeletonLeaveAOnePixelLineAlongTheBar) {
  Image image = blank();
  const double a = degToRad(3.7);
  bar(image, 100.0, 150.0, a, 300.0, 7.0, 200);
  const BinaryImage skeleton = skeletonise(dilate3x3(threshold(image, 60)));
  int rows_with_two = 0;
  std::size_t n = 0;
  for (int u = 110; u < 390; ++u) {
    int in_column = 0;
    for (int v = 0; v < 480; ++v) {
      if (!skeleton.at(u, v)) continue;
      ++in_column;
      ++n;
      // Every skeleton pixel lies on the bar's centre line, within a pixel.
      EXPECT_LT(std::abs(-(u - 100.0) * std::sin(a) + (v - 150.0) * std::cos(a)), 1.2);
    }
    rows_with_two += in_column > 1 ? 1 : 0;
  }
  EXPECT_GT(n, 270U);
  EXPECT_LT(rows_with_two, 20);  // one pixel thick, but where the staircase steps
  const BinaryImage dilated = dilate3x3(threshold(image, 60));
  EXPECT_GT(dilated.count(), threshold(image, 60).count());
}

TEST(ImageProcessing, HoughFindsTheLineAndTheFitRefinesItsAngle) {
  Image image = blank();
  const double a = degToRad(93.73);  // a line near the image's rows, as the rotated camera sees x_R
  bar(image, 320.0, 60.0, a, 300.0, 6.0, 200);
  const BinaryImage skeleton = skeletonise(dilate3x3(threshold(image, 60)));
  const std::optional<HoughLine> hough = houghLine(skeleton, a - degToRad(10.0) + degToRad(0.37),
                                                   a + degToRad(10.0) + degToRad(0.37), degToRad(0.1));
  ASSERT_TRUE(hough);
  EXPECT_NEAR(hough->angle_rad, a, degToRad(0.15));
  const HoughLine refined = refineLine(skeleton, *hough, 2.0);
  EXPECT_NEAR(refined.angle_rad, a, degToRad(0.03));
  // The point the line starts at lies on it: u sin φ − v cos φ + r = 0 (eq. 4.72).
  EXPECT_NEAR(320.0 * std::sin(refined.angle_rad) - 60.0 * std::cos(refined.angle_rad) + refined.r_px, 0.0, 1.0);
  EXPECT_FALSE(houghLine(BinaryImage::blank(10, 10), 0.0, 1.0, 0.1));
}

TEST(SpotDetection, FindsEverySpotWithItsAreaAndSubpixelCentre) {
  Image image = blank();
  disk(image, 200.37, 140.81, 6.0, 240);
  disk(image, 420.0, 300.0, 12.0, 180);
  const std::vector<Spot> spots = findSpots(image, 60);
  ASSERT_EQ(spots.size(), 2U);
  EXPECT_LT((spots[0].centre_px - Eigen::Vector2d(420.0, 300.0)).norm(), 0.02);  // largest first
  EXPECT_LT((spots[1].centre_px - Eigen::Vector2d(200.37, 140.81)).norm(), 0.05);
  EXPECT_NEAR(static_cast<double>(spots[1].area_px), kPi * 36.0, 10.0);
  const std::optional<Spot> near = spotNearest(image, 60, Eigen::Vector2d(190, 150));
  ASSERT_TRUE(near);
  EXPECT_LT((near->centre_px - spots[1].centre_px).norm(), 1e-12);
  EXPECT_FALSE(spotNearest(blank(), 60, Eigen::Vector2d(0, 0)));
}

TEST(CoaxialCamera, PixelsAndMillimetresRoundTrip) {
  const CoaxialCameraModel camera{59.8, 59.6, degToRad(-90.5), 331.7, 236.4, 1.0};
  const Eigen::Vector2d p(1.3, -0.7);
  const Eigen::Vector2d px = camera.pixelOf(p);
  EXPECT_LT((camera.pointInPilot(px) - p).norm(), 1e-12);
  EXPECT_LT((camera.displacementInPilot(camera.pixelOf(2.0 * p) - px) - p).norm(), 1e-12);
  EXPECT_NEAR(camera.angleInPilot(camera.pixelOf(Eigen::Vector2d(std::cos(0.3), std::sin(0.3))) -
                                  camera.pixelOf(Eigen::Vector2d::Zero())),
              0.3, 1e-12);
  // x of P is along the image's rows for a camera turned by −90°: about 60 px per mm.
  const Eigen::Vector2d along_x = camera.pixelOf(Eigen::Vector2d(1, 0)) - camera.pixelOf(Eigen::Vector2d::Zero());
  EXPECT_NEAR(std::abs(along_x.y()), 59.6, 0.01);
}

}  // namespace
}  // namespace rlw
