// rlw/conformance/programmed_path_figures.hpp — whether a robot runs the path it was programmed:
// the speed a segment is programmed at, held at constant velocity, and the geometry its locations
// program (the legs and the arc of the thesis' corner, 6.4.4, and its line), followed.
//
// From the desired joints, as cartesian_figures.hpp: tool poses by the nominal DGM, speeds from
// consecutive setpoints. A sample's bound ratio is the larger of v / v_max and ω / ω_max of the
// segment it lies in: at constant velocity one of the two bounds rules, and a generator that
// honours its descriptors runs at it. Definitions and thresholds: docs/conformance.md.
#pragma once

#include <span>

#include "rlw/conformance/figure.hpp"
#include "rlw/conformance/location_passes.hpp"
#include "rlw/conformance/motion_record.hpp"
#include "rlw/motion/motion_experiments.hpp"

namespace rlw::conformance {

/// At constant velocity the speed may fall short of the ruling bound by this much (a bound, so
/// never above it but for rounding), …
inline constexpr double kProgrammedSpeedShortfallPercent = 0.1;
/// … and exceed it, at any cycle, by this much: the discrete cycle's rounding.
inline constexpr double kProgrammedSpeedExcessPercent = 0.5;
/// A sample is at constant velocity when neither speed has changed by more than this fraction of
/// its bound over each of the kSteadyPeriods periods before it.
inline constexpr double kSteadyFraction = 1e-3;
inline constexpr int kSteadyPeriods = 5;

struct ProgrammedSpeedFigures {
  Figure shortfall;  ///< "programmed_speed_shortfall_pct": the worst, at constant velocity
  Figure excess;     ///< "programmed_speed_excess_pct": the worst, anywhere
};

/// `passes` from locationPasses(record). A motion without constant-velocity samples has a shortfall
/// of 100 %.
ProgrammedSpeedFigures programmedSpeedFigures(const MotionRecord& record, std::span<const LocationPass> passes);

/// The legs keep their orientation farther than this from their ends (the arc).
inline constexpr double kLegOrientationMarginMm = 5.0;

struct GeometryFigures {
  Figure deviation;           ///< "max_geometry_deviation_um": the desired path from the geometry
  Figure leg_orientation;     ///< "max_leg_orientation_error_deg" on legs of constant orientation
  Figure arc_rotation_rate;   ///< "arc_rotation_rate_error_pct" in the middle half of each arc
};

/// The desired path against the geometry its locations program (in the record's frame F), with the
/// deviation's threshold for this path.
GeometryFigures geometryFigures(const MotionRecord& record, std::span<const ProgrammedPiece> geometry,
                                double deviation_threshold_um);

}  // namespace rlw::conformance
