// image_processing.cpp — thresholding, circular erosion, dilation, skeletonisation, centre of
// gravity, spots and the Hough transform of the calibration procedures (thesis 4.2.2, 4.4.2;
// rlw/calibration/binary_image.hpp, spot_detection.hpp, hough_line.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "rlw/calibration/binary_image.hpp"
#include "rlw/calibration/hough_line.hpp"
#include "rlw/calibration/spot_detection.hpp"
#include "rlw/core/units.hpp"

namespace rlw {
namespace {

std::size_t pixelIndex(int u, int v, int width) noexcept {
  return static_cast<std::size_t>(v) * static_cast<std::size_t>(width) + static_cast<std::size_t>(u);
}

// The smallest rectangle holding every white pixel; empty when there is none.
struct Box {
  int u0 = 0, v0 = 0, u1 = -1, v1 = -1;  // inclusive
  bool empty() const noexcept { return u1 < u0; }
};

Box whiteBox(const BinaryImage& image) {
  Box box{image.width_px, image.height_px, -1, -1};
  for (int v = 0; v < image.height_px; ++v) {
    const std::uint8_t* row = image.pixels.data() + pixelIndex(0, v, image.width_px);
    for (int u = 0; u < image.width_px; ++u) {
      if (row[u] == 0) continue;
      box.u0 = std::min(box.u0, u);
      box.u1 = std::max(box.u1, u);
      box.v0 = std::min(box.v0, v);
      box.v1 = std::max(box.v1, v);
    }
  }
  if (box.u1 < 0) return Box{};
  return box;
}

}  // namespace

BinaryImage BinaryImage::blank(int width_px, int height_px) {
  BinaryImage out;
  out.width_px = std::max(width_px, 0);
  out.height_px = std::max(height_px, 0);
  out.pixels.assign(static_cast<std::size_t>(out.width_px) * static_cast<std::size_t>(out.height_px), 0);
  return out;
}

std::size_t BinaryImage::count() const noexcept {
  return static_cast<std::size_t>(std::count_if(pixels.begin(), pixels.end(), [](std::uint8_t p) { return p != 0; }));
}

Image toImage(const BinaryImage& image) {
  Image out;
  out.width_px = image.width_px;
  out.height_px = image.height_px;
  out.pixels.resize(image.pixels.size());
  for (std::size_t i = 0; i < image.pixels.size(); ++i) out.pixels[i] = image.pixels[i] != 0 ? 255 : 0;
  return out;
}

BinaryImage threshold(const Image& image, int level) {
  BinaryImage out = BinaryImage::blank(image.width_px, image.height_px);
  const std::size_t n = std::min(out.pixels.size(), image.pixels.size());
  for (std::size_t i = 0; i < n; ++i) out.pixels[i] = image.pixels[i] >= level ? 1 : 0;
  return out;
}

BinaryImage erode(const BinaryImage& image, int diameter_px) {
  BinaryImage out = BinaryImage::blank(image.width_px, image.height_px);
  const Box box = whiteBox(image);
  if (box.empty() || diameter_px < 1) return diameter_px < 1 ? image : out;
  // The mask as horizontal runs [lo, hi] per row offset dy; an even diameter is centred at −½.
  const double radius = 0.5 * diameter_px;
  const double centre = diameter_px % 2 == 1 ? 0.0 : -0.5;
  struct Run {
    int dy, lo, hi;
  };
  std::vector<Run> runs;
  for (int dy = -diameter_px; dy <= diameter_px; ++dy) {
    const double ey = dy - centre;
    if (ey * ey > radius * radius) continue;
    const double h = std::sqrt(radius * radius - ey * ey);
    const int lo = static_cast<int>(std::ceil(centre - h));
    const int hi = static_cast<int>(std::floor(centre + h));
    if (lo <= hi) runs.push_back({dy, lo, hi});
  }
  const int w = image.width_px;
  // Per row of the box, the running count of white pixels; outside the image counts as black.
  const int bw = box.u1 - box.u0 + 1;
  std::vector<int> prefix(static_cast<std::size_t>(box.v1 - box.v0 + 1) * static_cast<std::size_t>(bw + 1), 0);
  const auto row_prefix = [&](int v) { return prefix.data() + static_cast<std::size_t>(v - box.v0) * static_cast<std::size_t>(bw + 1); };
  for (int v = box.v0; v <= box.v1; ++v) {
    int* p = row_prefix(v);
    for (int u = box.u0; u <= box.u1; ++u) p[u - box.u0 + 1] = p[u - box.u0] + (image.at(u, v) ? 1 : 0);
  }
  for (int v = box.v0; v <= box.v1; ++v) {
    for (int u = box.u0; u <= box.u1; ++u) {
      bool all = true;
      for (const Run& r : runs) {
        const int vv = v + r.dy;
        const int a = u + r.lo;
        const int b = u + r.hi;
        if (vv < box.v0 || vv > box.v1 || a < box.u0 || b > box.u1) {
          all = false;
          break;
        }
        const int* p = row_prefix(vv);
        if (p[b - box.u0 + 1] - p[a - box.u0] != b - a + 1) {
          all = false;
          break;
        }
      }
      if (all) out.pixels[pixelIndex(u, v, w)] = 1;
    }
  }
  return out;
}

BinaryImage dilate3x3(const BinaryImage& image) {
  BinaryImage out = BinaryImage::blank(image.width_px, image.height_px);
  const Box box = whiteBox(image);
  if (box.empty()) return out;
  for (int v = box.v0; v <= box.v1; ++v) {
    for (int u = box.u0; u <= box.u1; ++u) {
      if (!image.at(u, v)) continue;
      for (int dv = -1; dv <= 1; ++dv) {
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du;
          const int vv = v + dv;
          if (uu >= 0 && vv >= 0 && uu < image.width_px && vv < image.height_px) {
            out.pixels[pixelIndex(uu, vv, image.width_px)] = 1;
          }
        }
      }
    }
  }
  return out;
}

BinaryImage skeletonise(const BinaryImage& image) {
  BinaryImage out = image;
  const Box box = whiteBox(image);
  if (box.empty()) return out;
  const int w = image.width_px;
  const int h = image.height_px;
  const auto at = [&](int u, int v) -> int {
    return (u < 0 || v < 0 || u >= w || v >= h) ? 0 : out.pixels[pixelIndex(u, v, w)];
  };
  std::vector<std::size_t> remove;
  for (bool changed = true; changed;) {
    changed = false;
    for (int pass = 0; pass < 2; ++pass) {
      remove.clear();
      for (int v = box.v0; v <= box.v1; ++v) {
        for (int u = box.u0; u <= box.u1; ++u) {
          if (!at(u, v)) continue;
          // P2 … P9 clockwise from north (Zhang and Suen).
          const int p[8] = {at(u, v - 1), at(u + 1, v - 1), at(u + 1, v), at(u + 1, v + 1),
                            at(u, v + 1), at(u - 1, v + 1), at(u - 1, v), at(u - 1, v - 1)};
          int neighbours = 0;
          int transitions = 0;
          for (int k = 0; k < 8; ++k) {
            neighbours += p[k];
            transitions += (p[k] == 0 && p[(k + 1) % 8] == 1) ? 1 : 0;
          }
          if (neighbours < 2 || neighbours > 6 || transitions != 1) continue;
          const bool first = pass == 0 ? (p[0] * p[2] * p[4] == 0 && p[2] * p[4] * p[6] == 0)
                                       : (p[0] * p[2] * p[6] == 0 && p[0] * p[4] * p[6] == 0);
          if (first) remove.push_back(pixelIndex(u, v, w));
        }
      }
      for (const std::size_t i : remove) out.pixels[i] = 0;
      changed = changed || !remove.empty();
    }
  }
  return out;
}

std::optional<CentreOfGravity> centreOfGravity(const BinaryImage& image) {
  double su = 0.0;
  double sv = 0.0;
  std::size_t n = 0;
  for (int v = 0; v < image.height_px; ++v) {
    for (int u = 0; u < image.width_px; ++u) {
      if (!image.at(u, v)) continue;
      su += u;
      sv += v;
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  return CentreOfGravity{Eigen::Vector2d(su / static_cast<double>(n), sv / static_cast<double>(n)), n};
}

std::vector<Spot> findSpots(const Image& image, int threshold_level, std::size_t min_area_px) {
  const int w = image.width_px;
  const int h = image.height_px;
  std::vector<Spot> spots;
  if (w <= 0 || h <= 0 || image.pixels.size() < pixelIndex(0, h, w)) return spots;
  // Visited pixels, one bit each.
  std::vector<std::uint64_t> seen((image.pixels.size() + 63) / 64, 0);
  const auto visited = [&seen](std::size_t i) { return (seen[i >> 6] >> (i & 63)) & 1U; };
  const auto visit = [&seen](std::size_t i) { seen[i >> 6] |= std::uint64_t{1} << (i & 63); };
  std::vector<std::size_t> stack;
  for (int v0 = 0; v0 < h; ++v0) {
    for (int u0 = 0; u0 < w; ++u0) {
      const std::size_t start = pixelIndex(u0, v0, w);
      if (image.pixels[start] < threshold_level || visited(start)) continue;
      // One 8-connected spot, by a depth-first fill.
      double weight = 0.0;
      double su = 0.0;
      double sv = 0.0;
      Spot spot;
      stack.assign(1, start);
      visit(start);
      while (!stack.empty()) {
        const std::size_t i = stack.back();
        stack.pop_back();
        const int u = static_cast<int>(i % static_cast<std::size_t>(w));
        const int v = static_cast<int>(i / static_cast<std::size_t>(w));
        const int value = image.pixels[i];
        const double wt = value - threshold_level + 1;
        weight += wt;
        su += wt * u;
        sv += wt * v;
        ++spot.area_px;
        spot.peak = std::max(spot.peak, value);
        for (int dv = -1; dv <= 1; ++dv) {
          for (int du = -1; du <= 1; ++du) {
            const int uu = u + du;
            const int vv = v + dv;
            if (uu < 0 || vv < 0 || uu >= w || vv >= h) continue;
            const std::size_t j = pixelIndex(uu, vv, w);
            if (image.pixels[j] < threshold_level || visited(j)) continue;
            visit(j);
            stack.push_back(j);
          }
        }
      }
      if (spot.area_px < min_area_px) continue;
      spot.centre_px = {su / weight, sv / weight};
      spots.push_back(spot);
    }
  }
  std::sort(spots.begin(), spots.end(), [](const Spot& a, const Spot& b) { return a.area_px > b.area_px; });
  return spots;
}

std::optional<Spot> spotNearest(const Image& image, int threshold_level, const Eigen::Vector2d& near_px,
                                std::size_t min_area_px) {
  const std::vector<Spot> spots = findSpots(image, threshold_level, min_area_px);
  if (spots.empty()) return std::nullopt;
  return *std::min_element(spots.begin(), spots.end(), [&](const Spot& a, const Spot& b) {
    return (a.centre_px - near_px).squaredNorm() < (b.centre_px - near_px).squaredNorm();
  });
}

std::optional<HoughLine> houghLine(const BinaryImage& points, double angle_min_rad, double angle_max_rad,
                                   double resolution_rad) {
  if (!(resolution_rad > 0.0) || !(angle_max_rad >= angle_min_rad) || angle_max_rad - angle_min_rad >= kPi) {
    return std::nullopt;
  }
  std::vector<Eigen::Vector2d> xy;
  double r_max = 0.0;
  for (int v = 0; v < points.height_px; ++v) {
    for (int u = 0; u < points.width_px; ++u) {
      if (!points.at(u, v)) continue;
      xy.emplace_back(static_cast<double>(u), static_cast<double>(v));
      r_max = std::max(r_max, std::hypot(static_cast<double>(u), static_cast<double>(v)));
    }
  }
  if (xy.empty()) return std::nullopt;
  const auto angles = static_cast<int>(std::floor((angle_max_rad - angle_min_rad) / resolution_rad + 0.5)) + 1;
  const int r_offset = static_cast<int>(std::ceil(r_max)) + 1;
  const int r_bins = 2 * r_offset + 1;
  std::vector<int> votes(static_cast<std::size_t>(angles) * static_cast<std::size_t>(r_bins), 0);
  HoughLine best;
  for (int a = 0; a < angles; ++a) {
    const double phi = angle_min_rad + a * resolution_rad;
    const double s = std::sin(phi);
    const double c = std::cos(phi);
    int* row = votes.data() + static_cast<std::size_t>(a) * static_cast<std::size_t>(r_bins);
    for (const Eigen::Vector2d& q : xy) {
      // r(φ) = v cos φ − u sin φ: the line u sin φ − v cos φ + r = 0 through the point (eq. 4.72).
      const int bin = static_cast<int>(std::lround(q.y() * c - q.x() * s)) + r_offset;
      const int count = ++row[bin];
      if (count > best.votes) {
        best.votes = count;
        best.angle_rad = phi;
        best.r_px = bin - r_offset;
      }
    }
  }
  return best;
}

HoughLine refineLine(const BinaryImage& points, const HoughLine& line, double band_px) {
  const double s = std::sin(line.angle_rad);
  const double c = std::cos(line.angle_rad);
  double n = 0.0, su = 0.0, sv = 0.0;
  std::vector<Eigen::Vector2d> near;
  for (int v = 0; v < points.height_px; ++v) {
    for (int u = 0; u < points.width_px; ++u) {
      if (!points.at(u, v) || std::abs(u * s - v * c + line.r_px) > band_px) continue;
      near.emplace_back(static_cast<double>(u), static_cast<double>(v));
      n += 1.0;
      su += u;
      sv += v;
    }
  }
  if (near.size() < 2) return line;
  const double mu = su / n;
  const double mv = sv / n;
  double suu = 0.0, svv = 0.0, suv = 0.0;
  for (const Eigen::Vector2d& q : near) {
    suu += (q.x() - mu) * (q.x() - mu);
    svv += (q.y() - mv) * (q.y() - mv);
    suv += (q.x() - mu) * (q.y() - mv);
  }
  // The principal direction of the points, turned to lie within 90° of the Hough line's.
  double theta = 0.5 * std::atan2(2.0 * suv, suu - svv);
  if (std::cos(theta - line.angle_rad) < 0.0) theta += theta < line.angle_rad ? kPi : -kPi;
  HoughLine out = line;
  out.angle_rad = theta;
  out.r_px = mv * std::cos(theta) - mu * std::sin(theta);
  out.votes = static_cast<int>(near.size());
  return out;
}

}  // namespace rlw
