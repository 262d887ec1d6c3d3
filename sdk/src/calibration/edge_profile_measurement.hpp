// edge_profile_measurement.hpp — the sensor's pose on the two-edge object from averaged profiles
// (internal to the calibration area; thesis 4.3.2, 4.3.4: "every time a sensor measurement is
// needed, ten sensor measurements are averaged").
#pragma once

#include <string>

#include "calibration_session.hpp"
#include "rlw/calibration/two_edge_object.hpp"

namespace rlw::calibration_detail {

struct EdgeMeasurement {
  Pose T_E_S;
  /// The largest distance of one profile's intersection from the average of its kind, mm.
  double spread_mm = 0.0;
  /// The worst profile's line-fit RMS, mm.
  double fit_rms_mm = 0.0;
};

/// `count` profiles; the intersections P1–P3 of each, averaged; T_E_S by eq. 4.50–4.62 from the
/// average, its Newton iteration started from `T_E_S_guess`.
StepStatus measureEdgeObject(Session& session, CalibrationStep step, int count, const TwoEdgeObject& object,
                             double diode_angle_rad, const Pose& T_E_S_guess, double margin_mm,
                             const std::string& where, EdgeMeasurement& out);

}  // namespace rlw::calibration_detail
