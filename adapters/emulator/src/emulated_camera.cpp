// emulated_camera.cpp — the emulated coaxial camera: the objects' surfaces, their lights and marks,
// the pilot's reflection, noise (rlw/emulator/emulated_camera.hpp).
#include "rlw/emulator/emulated_camera.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "rlw/emulator/calibration_scene.hpp"
#include "rlw/emulator/emulated_cell.hpp"

namespace rlw {
namespace {

constexpr std::size_t kNoiseTable = 1U << 16;

double clamp01(double x) noexcept { return std::min(1.0, std::max(0.0, x)); }

// The image being drawn: gray levels as floats, blended feature by feature.
class Canvas {
 public:
  // Draws into `buffer` (kept by the camera between images: no allocation per image).
  Canvas(int w, int h, double background, std::vector<float>& buffer) : w_(w), h_(h), v_(buffer) {
    v_.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), static_cast<float>(background));
  }
  // Sets pixels [a, b] of row v to `level`.
  void fill(int v, int a, int b, double level) noexcept {
    const auto row = static_cast<std::size_t>(v) * static_cast<std::size_t>(w_);
    std::fill(v_.begin() + static_cast<std::ptrdiff_t>(row + static_cast<std::size_t>(a)),
              v_.begin() + static_cast<std::ptrdiff_t>(row + static_cast<std::size_t>(b) + 1), static_cast<float>(level));
  }
  int width() const noexcept { return w_; }
  int height() const noexcept { return h_; }
  // Blends `level` in with the coverage.
  void blend(int u, int v, double level, double coverage) noexcept {
    float& p = v_[static_cast<std::size_t>(v) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(u)];
    const double old = static_cast<double>(p);
    p = static_cast<float>(old + (level - old) * coverage);
  }
  // Keeps the brighter of the pixel and `level` blended in (light adds; it does not cover).
  void lighten(int u, int v, double level, double coverage) noexcept {
    float& p = v_[static_cast<std::size_t>(v) * static_cast<std::size_t>(w_) + static_cast<std::size_t>(u)];
    const double old = static_cast<double>(p);
    p = static_cast<float>(std::max(old, old + (level - old) * coverage));
  }
  const std::vector<float>& values() const noexcept { return v_; }

 private:
  int w_;
  int h_;
  std::vector<float>& v_;
};

// Pixel (u, v) → a point of a plane, affinely: q(u, v) = q0 + u qu + v qv; the depth of that point
// below the focal plane, z(u, v) = z0 + u zu + v zv (negative: beyond the focus).
struct PlaneView {
  Eigen::Vector3d q0, qu, qv;
  double z0 = 0.0, zu = 0.0, zv = 0.0;
  Eigen::Matrix2d to_pixel;  // (q_xy − q0_xy) → (u, v)

  Eigen::Vector2d point(int u, int v) const noexcept { return (q0 + u * qu + v * qv).head<2>(); }
  double depth(int u, int v) const noexcept { return z0 + u * zu + v * zv; }
  Eigen::Vector2d pixel(const Eigen::Vector2d& q) const noexcept { return to_pixel * (q - q0.head<2>()); }
};

// Where the pixel grid meets the plane z_R = 0 of T_P_R (telecentric rays along −z_P). False when
// the plane is seen too obliquely.
bool viewOf(const Pose& T_R_P, const CoaxialCameraModel& cam, PlaneView& out) {
  const Eigen::Vector3d b = T_R_P.transformVector(Eigen::Vector3d::UnitZ());
  if (b.z() < 0.5) return false;  // more than 60° off the normal, or from behind
  // The pixel in P: x_P = R(φ) ((u − u_a) / c_x, s (v − v_a) / c_y).
  const double c = std::cos(cam.phi_rad);
  const double s = std::sin(cam.phi_rad);
  const Eigen::Vector3d du(c / cam.c_x_px_per_mm, s / cam.c_x_px_per_mm, 0.0);
  const Eigen::Vector3d dv(-s * cam.v_sign / cam.c_y_px_per_mm, c * cam.v_sign / cam.c_y_px_per_mm, 0.0);
  const Eigen::Vector3d p0 = -cam.axis_u_px * du - cam.axis_v_px * dv;
  // a(u, v) = T_R_P (x_P, y_P, 0); along the ray a − t b; on the plane t = a_z / b_z, at depth −t.
  const Eigen::Vector3d a0 = T_R_P.transformPoint(p0);
  const Eigen::Vector3d au = T_R_P.transformVector(du);
  const Eigen::Vector3d av = T_R_P.transformVector(dv);
  out.q0 = a0 - a0.z() / b.z() * b;
  out.qu = au - au.z() / b.z() * b;
  out.qv = av - av.z() / b.z() * b;
  out.z0 = -a0.z() / b.z();
  out.zu = -au.z() / b.z();
  out.zv = -av.z() / b.z();
  Eigen::Matrix2d m;
  m.col(0) = out.qu.head<2>();
  m.col(1) = out.qv.head<2>();
  const double det = m.determinant();
  if (std::abs(det) < 1e-18) return false;
  out.to_pixel << m(1, 1) / det, -m(0, 1) / det, -m(1, 0) / det, m(0, 0) / det;
  return true;
}

// The pixels whose points may lie in the box [lo, hi] of the plane, clipped to the image.
struct PixelBox {
  int u0, v0, u1, v1;
};
PixelBox pixelsOf(const PlaneView& view, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, int w, int h) {
  double umin = 1e18, umax = -1e18, vmin = 1e18, vmax = -1e18;
  for (const Eigen::Vector2d& corner :
       {lo, hi, Eigen::Vector2d(lo.x(), hi.y()), Eigen::Vector2d(hi.x(), lo.y())}) {
    const Eigen::Vector2d p = view.pixel(corner);
    umin = std::min(umin, p.x());
    umax = std::max(umax, p.x());
    vmin = std::min(vmin, p.y());
    vmax = std::max(vmax, p.y());
  }
  const auto clip = [](double x, int n) { return static_cast<int>(std::max(-1.0, std::min(static_cast<double>(n), x))); };
  return {clip(std::floor(umin) - 1, w), clip(std::floor(vmin) - 1, h), clip(std::ceil(umax) + 1, w - 1),
          clip(std::ceil(vmax) + 1, h - 1)};
}

}  // namespace

Status EmulatedCameraConfig::validate() const noexcept {
  if (width_px < 16 || height_px < 16 || width_px > 8192 || height_px > 8192) {
    return Error::format(ErrorKind::kInvalidArgument, "camera: {} x {} pixels; allowed 16 to 8192 each", width_px,
                         height_px);
  }
  if (!(truth.c_x_px_per_mm > 0.0 && truth.c_y_px_per_mm > 0.0 && std::abs(std::abs(truth.v_sign) - 1.0) == 0.0)) {
    return Error(ErrorKind::kInvalidArgument, "camera: the scales must be positive and v_sign 1 or -1");
  }
  if (!(nominal_px_per_mm > 0.0)) return Error(ErrorKind::kInvalidArgument, "camera: nominal_px_per_mm must be positive");
  if (!(blur_per_mm >= 0.0 && pilot_waist_radius_mm > 0.0 && pilot_half_angle_rad > 0.0 &&
        pilot_saturation_radius_mm > 0.0 && noise_sigma >= 0.0)) {
    return Error(ErrorKind::kInvalidArgument,
                 "camera: the blur, the noise and the pilot's waist, angle and saturation radius must be positive");
  }
  return {};
}

EmulatedCamera::EmulatedCamera(EmulatedCell& cell, CalibrationScene& scene, const Pose& T_N_P,
                               const EmulatedCameraConfig& config)
    : cell_(&cell), scene_(&scene), T_N_P_(T_N_P), config_(config), capture_rng_(config.seed ^ 0xC0A5A1CA3E7AULL) {
  Random rng(config.seed);
  noise_.resize(kNoiseTable);
  for (double& n : noise_) n = rng.normal(0.0, config.noise_sigma);
}

EmulatedCamera::~EmulatedCamera() = default;

Result<CameraInfo> EmulatedCamera::info() {
  CameraInfo info;
  info.adapter_name = "emulator";
  info.width_px = config_.width_px;
  info.height_px = config_.height_px;
  info.pixels_per_mm_x = config_.nominal_px_per_mm;
  info.pixels_per_mm_y = config_.nominal_px_per_mm;
  return info;
}

Result<Image> EmulatedCamera::capture() {
  const Nanoseconds t_ns = cell_->now();
  scene_->burn(cell_->weldRecord());
  const Pose T_B_P = cell_->actualToolPose(T_N_P_);
  const Result<LaserStatus> laser = cell_->laser().status();
  const bool pilot_on = laser.ok() && laser->pilot_on;
  const CoaxialCameraModel& cam = config_.truth;
  const int w = config_.width_px;
  const int h = config_.height_px;
  Canvas canvas(w, h, config_.black_level, canvas_);
  const double pixel_mm = 1.0 / std::max(cam.c_x_px_per_mm, cam.c_y_px_per_mm);
  const auto edge = [&](double depth) { return std::max(pixel_mm, std::abs(depth) * config_.blur_per_mm); };

  for (const CalibrationSurface& s : scene_->surfaces()) {
    const Pose T_R_P = s.T_B_R.inverse() * T_B_P;
    PlaneView view;
    if (!viewOf(T_R_P, cam, view)) continue;
    const LaserToolObject& o = s.object;
    // Paints pixels [u_lo, u_hi] of row v whose plane point is in a shape: full inside [u_in_lo,
    // u_in_hi], by the coverage function elsewhere.
    const auto paint = [&](int v, double u_lo, double u_hi, double u_in_lo, double u_in_hi, double level, bool light,
                           const auto& coverage_at) {
      const int a = std::max(0, static_cast<int>(std::floor(u_lo)));
      const int b = std::min(w - 1, static_cast<int>(std::ceil(u_hi)));
      // The inside of a surface is covered at once, row by row.
      const int ia = std::max(a, static_cast<int>(std::floor(u_in_lo)) + 1);
      const int ib = std::min(b, static_cast<int>(std::ceil(u_in_hi)) - 1);
      if (!light && ia <= ib) canvas.fill(v, ia, ib, level);
      for (int u = a; u <= b; ++u) {
        if (!light && u >= ia && u <= ib) continue;
        const double coverage = (u > u_in_lo && u < u_in_hi) ? 1.0 : coverage_at(u);
        if (coverage <= 0.0) continue;
        if (light) {
          canvas.lighten(u, v, level, coverage);
        } else {
          canvas.blend(u, v, level, coverage);
        }
      }
    };
    // The u where the row's points q(u) = q_row + u qu lie within `radius` of c: false if none.
    const auto rowSpan = [&](int v, const Eigen::Vector2d& c, double radius, double& lo, double& hi) {
      const Eigen::Vector2d qr = view.point(0, v) - c;
      const Eigen::Vector2d qu = view.qu.head<2>();
      const double A = qu.squaredNorm();
      const double B = 2.0 * qr.dot(qu);
      const double C = qr.squaredNorm() - radius * radius;
      const double disc = B * B - 4.0 * A * C;
      if (disc < 0.0 || A <= 0.0) return false;
      const double sq = std::sqrt(disc);
      lo = (-B - sq) / (2.0 * A);
      hi = (-B + sq) / (2.0 * A);
      return true;
    };
    // A disk of the plane: centre, radius, gray level; light adds, a surface covers.
    const auto disk = [&](const Eigen::Vector2d& c, double r, double level, bool light) {
      const double margin = r + 0.5;
      const PixelBox box = pixelsOf(view, c - Eigen::Vector2d(margin, margin), c + Eigen::Vector2d(margin, margin), w, h);
      for (int v = std::max(box.v0, 0); v <= box.v1; ++v) {
        const double e = edge(view.depth(box.u0 < 0 ? 0 : box.u0, v));
        double lo = 0.0, hi = 0.0, in_lo = 0.0, in_hi = -1.0;
        if (!rowSpan(v, c, r + 2.0 * e, lo, hi)) continue;
        if (!rowSpan(v, c, std::max(0.0, r - 2.0 * e), in_lo, in_hi)) in_hi = in_lo - 1.0;
        paint(v, lo, hi, in_lo + 1.0, in_hi - 1.0, level, light, [&](int u) {
          const double d = (view.point(u, v) - c).norm();
          return clamp01((r - d) / edge(view.depth(u, v)) + 0.5);
        });
      }
    };
    // A rectangle [lo, hi] of the plane.
    const auto rectangle = [&](const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double level, bool light) {
      const PixelBox box = pixelsOf(view, lo - Eigen::Vector2d(0.5, 0.5), hi + Eigen::Vector2d(0.5, 0.5), w, h);
      const Eigen::Vector2d centre = 0.5 * (lo + hi);
      const Eigen::Vector2d half = 0.5 * (hi - lo);
      const Eigen::Vector2d qu = view.qu.head<2>();
      for (int v = std::max(box.v0, 0); v <= box.v1; ++v) {
        const double e = edge(view.depth(box.u0 < 0 ? 0 : box.u0, v));
        // Per axis k the u with |q_k(u) − centre_k| <= half_k + m: a slab.
        const Eigen::Vector2d qr = view.point(0, v) - centre;
        double u_lo = -1e18, u_hi = 1e18, in_lo = -1e18, in_hi = 1e18;
        bool empty = false;
        for (int k = 0; k < 2; ++k) {
          const auto slab = [&](double m, double& a, double& b) {
            if (std::abs(qu(k)) < 1e-15) {
              if (std::abs(qr(k)) > m) empty = true;
              return;
            }
            const double t1 = (-m - qr(k)) / qu(k);
            const double t2 = (m - qr(k)) / qu(k);
            a = std::max(a, std::min(t1, t2));
            b = std::min(b, std::max(t1, t2));
          };
          slab(half(k) + 2.0 * e, u_lo, u_hi);
          slab(std::max(0.0, half(k) - 2.0 * e), in_lo, in_hi);
        }
        if (empty || u_lo > u_hi) continue;
        paint(v, u_lo, u_hi, in_lo + 1.0, in_hi - 1.0, level, light, [&](int u) {
          const Eigen::Vector2d d = (view.point(u, v) - centre).cwiseAbs();
          const double ee = edge(view.depth(u, v));
          return clamp01((half.x() - d.x()) / ee + 0.5) * clamp01((half.y() - d.y()) / ee + 0.5);
        });
      }
    };
    disk(o.mirror_centre_mm, o.mirror_radius_mm, config_.mirror_level, false);
    rectangle(o.plate_min_mm, o.plate_max_mm, config_.plate_level, false);
    for (const PlateMark& m : s.marks) disk(m.centre_mm, m.radius_mm, config_.mark_level, false);
    disk(Eigen::Vector2d::Zero(), o.pinhole_radius_mm, config_.light_level, true);
    if (o.hasLine()) {
      rectangle(Eigen::Vector2d(o.line_start_mm, -0.5 * o.line_width_mm),
                Eigen::Vector2d(o.line_start_mm + o.line_length_mm, 0.5 * o.line_width_mm), config_.line_level, true);
    }
    // The pilot's reflection: its beam along −z_P on the mirror mirrors its focus to the virtual
    // focus W' below the surface, seen where it lies across the axis.
    if (pilot_on) {
      const Eigen::Vector3d origin = T_R_P.position();
      const Eigen::Vector3d b = T_R_P.transformVector(Eigen::Vector3d::UnitZ());
      const Eigen::Vector3d hit = origin - origin.z() / b.z() * b;
      if ((hit.head<2>() - o.mirror_centre_mm).norm() <= o.mirror_radius_mm) {
        const Eigen::Vector3d virtual_focus = T_R_P.inverse().transformPoint(
            Eigen::Vector3d(origin.x(), origin.y(), -origin.z()));
        const double r = std::hypot(config_.pilot_waist_radius_mm, virtual_focus.z() * config_.pilot_half_angle_rad);
        const double ratio = config_.pilot_saturation_radius_mm / r;
        const double level = 255.0 * std::min(1.0, ratio * ratio);
        // Drawn in P's x-y plane: pixel → (x_P, y_P).
        const Eigen::Vector2d centre_px = cam.pixelOf(virtual_focus.head<2>());
        const double r_px = r * std::max(cam.c_x_px_per_mm, cam.c_y_px_per_mm) + 2.0;
        const int u0 = std::max(0, static_cast<int>(std::floor(centre_px.x() - r_px)));
        const int u1 = std::min(w - 1, static_cast<int>(std::ceil(centre_px.x() + r_px)));
        const int v0 = std::max(0, static_cast<int>(std::floor(centre_px.y() - r_px)));
        const int v1 = std::min(h - 1, static_cast<int>(std::ceil(centre_px.y() + r_px)));
        for (int v = v0; v <= v1; ++v) {
          for (int u = u0; u <= u1; ++u) {
            const Eigen::Vector2d p = cam.pointInPilot(Eigen::Vector2d(static_cast<double>(u), static_cast<double>(v)));
            const double coverage = clamp01((r - (p - virtual_focus.head<2>()).norm()) / pixel_mm + 0.5);
            if (coverage > 0.0) canvas.lighten(u, v, level, coverage);
          }
        }
      }
    }
  }

  Image image;
  image.width_px = w;
  image.height_px = h;
  image.t_ns = t_ns;
  image.pixels.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  // The noise: the table read row by row from a seeded offset per row (in order, for the cache).
  const std::vector<float>& values = canvas.values();
  for (int v = 0; v < h; ++v) {
    const std::size_t row = static_cast<std::size_t>(v) * static_cast<std::size_t>(w);
    const std::size_t offset = capture_rng_.below(kNoiseTable);
    for (int u = 0; u < w; ++u) {
      const std::size_t i = row + static_cast<std::size_t>(u);
      const double x = std::clamp(static_cast<double>(values[i]) + noise_[(offset + static_cast<std::size_t>(u)) & (kNoiseTable - 1)], 0.0, 255.0);
      image.pixels[i] = static_cast<std::uint8_t>(x + 0.5);
    }
  }
  ++captures_;
  return image;
}

}  // namespace rlw
