// programmed_path_figures.cpp — programmed speed held, programmed geometry followed
// (rlw/conformance/programmed_path_figures.hpp).
#include "rlw/conformance/programmed_path_figures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "rlw/core/units.hpp"
#include "rlw/experiments/motion_figures.hpp"

namespace rlw::conformance {
namespace {

constexpr double kInfinite = std::numeric_limits<double>::infinity();

// The segment that contains controller time t: segment s ends at location s, passed at
// passes[s].t_ns.
std::size_t segmentAt(std::span<const LocationPass> passes, double t_ns) {
  std::size_t s = 0;
  while (s + 1 < passes.size() && passes[s].t_ns <= t_ns) ++s;
  return s;
}

}  // namespace

ProgrammedSpeedFigures programmedSpeedFigures(const MotionRecord& record, std::span<const LocationPass> passes) {
  ProgrammedSpeedFigures f{{"programmed_speed_shortfall_pct", kInfinite, kProgrammedSpeedShortfallPercent,
                            fmt::format("{}: no constant-velocity sample", record.motion)},
                           {"programmed_speed_excess_pct", -kInfinite, kProgrammedSpeedExcessPercent, record.motion}};
  const std::size_t n = record.samples.size();
  if (passes.size() != record.points.size() || passes.empty() || n < 2) return f;
  const std::vector<SpeedsOverCycle> speeds =
      desiredToolSpeeds(record.spec.geometry, record.tool, record.frame, record.samples, record.cycle_ns);
  double worst_shortfall = -kInfinite;
  int steady = 0;
  double v_previous = 0.0;
  double w_previous = 0.0;
  for (std::size_t k = 1; k < n; ++k) {
    if (record.samples[k].cycle != record.samples[k - 1].cycle + 1) {
      steady = 0;
      continue;
    }
    const double t0 = static_cast<double>(record.samples[k - 1].t_ns);
    const double t1 = static_cast<double>(record.samples[k].t_ns);
    const std::size_t s0 = segmentAt(passes, t0);
    const std::size_t s1 = segmentAt(passes, t1);
    const MotionDescriptor& m = record.points[s1].motion;
    const double v = speeds[k].linear_mm_s;
    const double w = speeds[k].angular_rad_s;
    // A period that straddles a pass is held to the larger bound of the two segments.
    const MotionDescriptor& m0 = record.points[s0].motion;
    const double ratio = std::max(v / std::max(m.linear_velocity_mm_s, m0.linear_velocity_mm_s),
                                  w / std::max(m.angular_velocity_rad_s, m0.angular_velocity_rad_s));
    const double where_s = record.secondsSinceStart(record.samples[k].t_ns);
    if ((ratio - 1.0) * 100.0 > f.excess.value) {
      f.excess.value = (ratio - 1.0) * 100.0;
      f.excess.where = fmt::format("{}, segment {}, t = {:.3f} s: {:.4f} mm/s, {:.4f} deg/s", record.motion, s1 + 1,
                                   where_s, v, radToDeg(w));
    }
    const bool same_segment = s0 == s1;
    const bool unchanged = std::abs(v - v_previous) <= kSteadyFraction * m.linear_velocity_mm_s &&
                           std::abs(w - w_previous) <= kSteadyFraction * m.angular_velocity_rad_s;
    steady = same_segment && unchanged && v > 0.0 ? steady + 1 : 0;
    v_previous = v;
    w_previous = w;
    if (steady < kSteadyPeriods) continue;
    const double shortfall = (1.0 - std::max(v / m.linear_velocity_mm_s, w / m.angular_velocity_rad_s)) * 100.0;
    if (shortfall > worst_shortfall) {
      worst_shortfall = shortfall;
      f.shortfall.value = shortfall;
      f.shortfall.where = fmt::format("{}, segment {}, t = {:.3f} s: {:.4f} mm/s against {:.4g}, {:.4f} deg/s "
                                      "against {:.4g}",
                                      record.motion, s1 + 1, where_s, v, m.linear_velocity_mm_s, radToDeg(w),
                                      radToDeg(m.angular_velocity_rad_s));
    }
  }
  return f;
}

GeometryFigures geometryFigures(const MotionRecord& record, std::span<const ProgrammedPiece> geometry,
                                double deviation_threshold_um) {
  GeometryFigures f{{"max_geometry_deviation_um", 0.0, deviation_threshold_um, record.motion},
                    {"max_leg_orientation_error_deg", 0.0, 0.05, record.motion},
                    {"arc_rotation_rate_error_pct", 0.0, 10.0, record.motion}};
  if (geometry.empty() || record.samples.size() < 2) {
    f.deviation.value = kInfinite;
    f.deviation.where = fmt::format("{}: no motion or no geometry", record.motion);
    return f;
  }
  const std::vector<Pose> poses = record.desiredToolPoses();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Eigen::Vector3d p = poses[k].position();
    // The nearest piece.
    std::size_t nearest = 0;
    double best = kInfinite;
    for (std::size_t i = 0; i < geometry.size(); ++i) {
      const double d = geometry[i].distanceTo(p);
      if (d < best) {
        best = d;
        nearest = i;
      }
    }
    const double where_s = record.secondsSinceStart(record.samples[k].t_ns);
    if (best * 1e3 > f.deviation.value) {
      f.deviation.value = best * 1e3;
      f.deviation.where = fmt::format("{}, piece {}, t = {:.3f} s", record.motion, nearest + 1, where_s);
    }
    const ProgrammedPiece& piece = geometry[nearest];
    const double along = piece.fractionAt(p) * piece.length();
    const bool inside = along > kLegOrientationMarginMm && along < piece.length() - kLegOrientationMarginMm;
    if (piece.kind == ProgrammedPiece::Kind::kLine && piece.heading_from_rad == piece.heading_to_rad && inside) {
      const double error = radToDeg(poses[k].angleTo(Pose::rotZ(piece.heading_from_rad)));
      if (error > f.leg_orientation.value) {
        f.leg_orientation.value = error;
        f.leg_orientation.where = fmt::format("{}, piece {}, t = {:.3f} s", record.motion, nearest + 1, where_s);
      }
    }
    const double fraction = piece.fractionAt(p);
    if (piece.kind == ProgrammedPiece::Kind::kArc && k > 0 && fraction > 0.25 && fraction < 0.75) {
      const double programmed = std::abs(piece.heading_to_rad - piece.heading_from_rad) / piece.length();
      const double step = poses[k].distanceTo(poses[k - 1]);
      if (step > 0.0 && programmed > 0.0) {
        const double rate = poses[k].angleTo(poses[k - 1]) / step;
        const double error = std::abs(rate / programmed - 1.0) * 100.0;
        if (error > f.arc_rotation_rate.value) {
          f.arc_rotation_rate.value = error;
          f.arc_rotation_rate.where = fmt::format("{}, piece {}, t = {:.3f} s: {:.4f} deg/mm against {:.4f}",
                                                  record.motion, nearest + 1, where_s, radToDeg(rate),
                                                  radToDeg(programmed));
        }
      }
    }
  }
  return f;
}

}  // namespace rlw::conformance
