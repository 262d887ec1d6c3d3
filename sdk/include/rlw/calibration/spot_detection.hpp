// rlw/calibration/spot_detection.hpp — light spots in a camera image: the pinhole, the pilot's
// reflection, a weld spot (thesis 4.2.2: "the centre of gravity of the light spot and the number
// of pixels of the light spot are determined", figure 4.5).
//
// A spot is an 8-connected set of pixels at or above the threshold. Its area is their number, its
// centre their centre of gravity weighted by (I − threshold + 1), which for a spot with soft edges
// is nearer to the true centre than the plain count (the two agree on a saturated disk).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "rlw/interfaces/i_camera.hpp"

namespace rlw {

struct Spot {
  Eigen::Vector2d centre_px = Eigen::Vector2d::Zero();  ///< (u, v)
  std::size_t area_px = 0;
  int peak = 0;
};

/// Every spot of at least `min_area_px` pixels, largest first.
std::vector<Spot> findSpots(const Image& image, int threshold, std::size_t min_area_px = 3);

/// The spot whose centre is nearest to `near_px`; nullopt when there is none.
std::optional<Spot> spotNearest(const Image& image, int threshold, const Eigen::Vector2d& near_px,
                                std::size_t min_area_px = 3);

}  // namespace rlw
