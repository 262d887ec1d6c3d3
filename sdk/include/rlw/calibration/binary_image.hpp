// rlw/calibration/binary_image.hpp — BinaryImage and the image operations of the combined
// calibration (thesis 4.4.2, figures 4.31–4.34): thresholding, erosion with a circular mask,
// dilation with the 3 × 3 neighbourhood, skeletonisation, the centre of gravity.
//
// The thesis' pipeline is small; these are its reference implementations (docs/calibration.md,
// "The image pipeline"): the erosion runs row by row (a circular mask is a stack of horizontal
// runs, each a running count), the skeleton is Zhang and Suen's thinning (1984), and every
// operation visits only the bounding box of the set pixels.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "rlw/interfaces/i_camera.hpp"

namespace rlw {

/// One byte per pixel, 0 or 1, row-major.
struct BinaryImage {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> pixels;

  static BinaryImage blank(int width_px, int height_px);
  bool at(int u, int v) const noexcept {
    return pixels[static_cast<std::size_t>(v) * static_cast<std::size_t>(width_px) + static_cast<std::size_t>(u)] != 0;
  }
  std::size_t count() const noexcept;
};

/// The binary image as a grayscale one: white 255, black 0 (to look at or save).
Image toImage(const BinaryImage& image);

/// Pixels at or above `level` white, the rest black (4.4.2, "Thresholding").
BinaryImage threshold(const Image& image, int level);
/// White where the circular mask of `diameter_px` centred there lies wholly on white (the AND of
/// the mask with the image equals the mask; "Determining the spot position"). Outside the image
/// counts as black. An even diameter is centred half a pixel up and left.
BinaryImage erode(const BinaryImage& image, int diameter_px);
/// White where any of the nine pixels around (and at) a pixel is white (figure 4.34).
BinaryImage dilate3x3(const BinaryImage& image);
/// The one-pixel skeleton (Zhang–Suen thinning, 8-connected; figure 4.34).
BinaryImage skeletonise(const BinaryImage& image);

struct CentreOfGravity {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  ///< (u, v): column, row
  std::size_t count = 0;
};

/// The centre of gravity of the white pixels; nullopt when there is none.
std::optional<CentreOfGravity> centreOfGravity(const BinaryImage& image);

}  // namespace rlw
