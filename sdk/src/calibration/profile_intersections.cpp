// profile_intersections.cpp — three lines through a profile of the two-edge object and their
// intersections (rlw/calibration/profile_intersections.hpp).
#include "rlw/calibration/profile_intersections.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "rlw/core/units.hpp"

namespace rlw {
namespace {

// Running sums of a profile, so that any run of points fits a line in constant time.
class ProfileSums {
 public:
  explicit ProfileSums(const std::vector<Eigen::Vector2d>& p) : sums_(p.size() + 1) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const double y = p[i].x();
      const double z = p[i].y();
      sums_[i + 1] = sums_[i] + Row{1.0, y, z, y * y, y * z, z * z};
    }
  }
  // The squared residual of the line s_z = a + b s_y through points [from, to).
  double sse(std::size_t from, std::size_t to) const noexcept {
    const Row s = sums_[to] - sums_[from];
    const double syy = s.yy - s.y * s.y / s.n;
    if (syy <= 0.0) return std::numeric_limits<double>::infinity();
    const double syz = s.yz - s.y * s.z / s.n;
    return std::max(0.0, s.zz - s.z * s.z / s.n - syz * syz / syy);
  }

 private:
  struct Row {
    double n = 0.0, y = 0.0, z = 0.0, yy = 0.0, yz = 0.0, zz = 0.0;
    Row operator+(const Row& o) const noexcept { return {n + o.n, y + o.y, z + o.z, yy + o.yy, yz + o.yz, zz + o.zz}; }
    Row operator-(const Row& o) const noexcept { return {n - o.n, y - o.y, z - o.z, yy - o.yy, yz - o.yz, zz - o.zz}; }
  };
  std::vector<Row> sums_;
};

struct LineFit {
  ProfileLine line;
  double sse = 0.0;
  std::size_t count = 0;
};

// Least squares s_z = a + b s_y through the points with s_y in (lo, hi).
bool fitLineBetween(const std::vector<Eigen::Vector2d>& p, double lo, double hi, LineFit& out) {
  double n = 0.0, sy = 0.0, sz = 0.0, syy = 0.0, syz = 0.0;
  for (const Eigen::Vector2d& q : p) {
    if (q.x() <= lo || q.x() >= hi) continue;
    n += 1.0;
    sy += q.x();
    sz += q.y();
    syy += q.x() * q.x();
    syz += q.x() * q.y();
  }
  const double vyy = syy - sy * sy / n;
  if (n < 8.0 || !(vyy > 0.0)) return false;
  out.line.b = (syz - sy * sz / n) / vyy;
  out.line.a_mm = (sz - out.line.b * sy) / n;
  out.count = static_cast<std::size_t>(n);
  out.sse = 0.0;
  for (const Eigen::Vector2d& q : p) {
    if (q.x() <= lo || q.x() >= hi) continue;
    const double r = q.y() - (out.line.a_mm + out.line.b * q.x());
    out.sse += r * r;
  }
  return true;
}

// Where two lines cross, in the laser plane: (s_y, s_z); false for (nearly) parallel lines.
bool crossing(const ProfileLine& l1, const ProfileLine& l2, Eigen::Vector2d& out) {
  const double db = l1.b - l2.b;
  if (std::abs(std::atan(l1.b) - std::atan(l2.b)) < degToRad(3.0) || db == 0.0) return false;
  const double y = (l2.a_mm - l1.a_mm) / db;
  out = {y, l1.a_mm + l1.b * y};
  return true;
}

}  // namespace

Result<ProfileIntersections> profileIntersections(std::span<const Eigen::Vector2d> profile_mm,
                                                  double diode_angle_rad, bool edge2_at_positive_sy,
                                                  double margin_mm) {
  constexpr std::size_t kMinPart = 8;
  if (profile_mm.size() < 30) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "profile: {} points; the two-edge object needs at least 30 across its three faces",
                         profile_mm.size());
  }
  std::vector<Eigen::Vector2d> p(profile_mm.begin(), profile_mm.end());
  std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x(); });
  // The two kinks: the split into three runs of least total squared residual.
  const ProfileSums sums(p);
  const std::size_t n = p.size();
  // Every fourth split first, then every split within four of the best (the residual changes slowly
  // with the split away from the kinks, so the coarse search lands next to the fine optimum).
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_i = 0;
  std::size_t best_j = 0;
  const auto search = [&](std::size_t i_lo, std::size_t i_hi, std::size_t j_lo, std::size_t j_hi, std::size_t step) {
    for (std::size_t i = std::max(i_lo, kMinPart); i <= i_hi && i + 2 * kMinPart <= n; i += step) {
      const double left = sums.sse(0, i);
      for (std::size_t j = std::max(j_lo, i + kMinPart); j <= j_hi && j + kMinPart <= n; j += step) {
        const double total = left + sums.sse(i, j) + sums.sse(j, n);
        if (total < best) {
          best = total;
          best_i = i;
          best_j = j;
        }
      }
    }
  };
  constexpr std::size_t kCoarse = 4;
  search(0, n, 0, n, kCoarse);
  if (best_j != 0) {
    const std::size_t ci = best_i;
    const std::size_t cj = best_j;
    search(ci > kCoarse ? ci - kCoarse : 0, ci + kCoarse, cj > kCoarse ? cj - kCoarse : 0, cj + kCoarse, 1);
  }
  if (best_j == 0) return Error(ErrorKind::kInvalidArgument, "profile: too few points to split into three lines");
  // First fits on the runs, then the kinks where they cross, then the fits again without the points
  // near a kink.
  LineFit fits[3];
  const double y_lo = p.front().x() - 1.0;
  const double y_hi = p.back().x() + 1.0;
  const double split1 = 0.5 * (p[best_i - 1].x() + p[best_i].x());
  const double split2 = 0.5 * (p[best_j - 1].x() + p[best_j].x());
  if (!fitLineBetween(p, y_lo, split1, fits[0]) || !fitLineBetween(p, split1, split2, fits[1]) ||
      !fitLineBetween(p, split2, y_hi, fits[2])) {
    return Error(ErrorKind::kInvalidArgument, "profile: a face of the object shows fewer than 8 points");
  }
  Eigen::Vector2d kink1;
  Eigen::Vector2d kink2;
  if (!crossing(fits[0].line, fits[1].line, kink1) || !crossing(fits[1].line, fits[2].line, kink2)) {
    return Error(ErrorKind::kSingular,
                 "profile: two neighbouring parts of the profile are parallel; it does not show the two-edge "
                 "object's three faces");
  }
  if (!fitLineBetween(p, y_lo, kink1.x() - margin_mm, fits[0]) ||
      !fitLineBetween(p, kink1.x() + margin_mm, kink2.x() - margin_mm, fits[1]) ||
      !fitLineBetween(p, kink2.x() + margin_mm, y_hi, fits[2])) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "profile: a face of the object shows fewer than {} points away from the kinks", kMinPart);
  }
  Eigen::Vector2d c12;  // outer ∩ outer: P1 (virtual)
  Eigen::Vector2d c_left;
  Eigen::Vector2d c_right;
  if (!crossing(fits[0].line, fits[2].line, c12) || !crossing(fits[0].line, fits[1].line, c_left) ||
      !crossing(fits[1].line, fits[2].line, c_right)) {
    return Error(ErrorKind::kSingular, "profile: the fitted lines are parallel");
  }
  const double tan_alpha = std::tan(diode_angle_rad);
  const auto lift = [tan_alpha](const Eigen::Vector2d& q) {
    return Eigen::Vector3d(q.y() * tan_alpha, q.x(), q.y());  // eq. 3.11: s_x = s_z tan α
  };
  ProfileIntersections out;
  out.P_S[0] = lift(c12);
  out.P_S[1] = lift(edge2_at_positive_sy ? c_right : c_left);
  out.P_S[2] = lift(edge2_at_positive_sy ? c_left : c_right);
  for (int k = 0; k < 3; ++k) out.lines[static_cast<std::size_t>(k)] = fits[k].line;
  const double sse = fits[0].sse + fits[1].sse + fits[2].sse;
  const auto used = static_cast<double>(fits[0].count + fits[1].count + fits[2].count);
  out.fit_rms_mm = std::sqrt(sse / used);
  return out;
}

}  // namespace rlw
