// rlw/teaching/tractrix.hpp — the adapted tractrix teaching algorithm (thesis 5.3.1, eq. 5.4–5.6):
// the next sensor tool location from the last seam location and its measurement.
//
//   T_F_S,p+1 = T_F_G,p · Rot_z(α) · Rot_y(β) · Trans(Δs, 0, 0)                        (eq. 5.4)
//
// The seam was found offset from where the sensor was sent by (s_y, s_z) in S. G_p is S_p turned by
// the surface tilt θ about x (eq. 3.12 as docs/sensor.md corrects it), so in G the offset is
//   y_G = s_y cos θ + s_z sin θ,   z_G = −s_y sin θ + s_z cos θ,
// the arguments of eq. 5.5–5.6, which print s_y cos(−s_rx) − s_z sin(−s_rx) and
// s_y sin(−s_rx) + s_z cos(−s_rx): the same rotation with the line angle s_rx where the surface
// tilt θ = atan(tan s_rx / tan α) belongs (the correction of eq. 3.12). The seam therefore runs at about atan(y_G / Δs) to the left of x_G and atan(z_G / Δs) above it, and
// the algorithm turns a share K of that:
//   α =  K_α atan(y_G / Δs)                                                            (eq. 5.5)
//   β = −K_β atan(z_G / Δs)                                                            (eq. 5.6)
// The minus sign: Rot_y(β) turns x towards −z for β > 0, and z_G points away from the workpiece
// (docs/conventions.md), so a seam found above (z_G > 0) needs β < 0. The thesis prints +K_β, which
// with these frames steers away from a seam that bends up or down (docs/tracking.md, "Errata").
#pragma once

#include "rlw/geometry/pose.hpp"
#include "rlw/sensor/laser_line_sensor_spec.hpp"
#include "rlw/sensor/sensor_features.hpp"
#include "rlw/teaching/teaching_parameters.hpp"

namespace rlw {

/// The predicted sensor tool location T_F_S,p+1 from the seam location T_F_G,p and the onsheet
/// measurement that found it.
Pose tractrixPrediction(const Pose& T_F_G_p, const SensorFeatures& features, const LaserLineSensorSpec& spec,
                        const TractrixParameters& parameters) noexcept;

}  // namespace rlw
