// rlw/calibration/sensorward_laser_frame.hpp — the thesis' convention for the laser tool frame's
// rotation about its optical axis when a sensor is on the head (thesis 3.4; docs/conventions.md,
// "The laser tool frame"): x_L points toward the sensor tool frame's origin.
//
// The laser beam is axisymmetric: L's origin (the focal point) and z axis (the beam) are physical,
// its x axis is a convention. The laser tool calibration (4.2) keeps the nominal x axis, which ties
// it to the flange and so to the robot's model (a turn of the robot's wrist turns it). Turned so that
// the sensor's origin lies on +x_L, the frame is defined by the head alone, and T_L_S in it is what
// the combined calibration (4.4) measures without the robot: docs/calibration.md compares the
// combined result with the truth in this frame.
#pragma once

#include "rlw/geometry/pose.hpp"

namespace rlw {

/// The turn ψ about z_L that brings a laser frame to the sensor-ward one, for the sensor at T_L_S:
/// ψ = atan2(y, x) of T_L_S's origin, in (−π, π]. 0 when the sensor's origin is on the optical axis
/// (x = y = 0), where the convention defines nothing.
[[nodiscard]] double sensorwardTurn(const Pose& T_L_S) noexcept;

/// T_L_S in the sensor-ward laser frame L': Rz(ψ)⁻¹ · T_L_S. Its origin then has y = 0 and x ≥ 0;
/// z and the distance from the optical axis are unchanged.
[[nodiscard]] Pose inSensorwardLaserFrame(const Pose& T_L_S) noexcept;

/// The laser tool in the sensor-ward frame, T_N_L' = T_N_L · Rz(ψ), with ψ from T_L_S expressed in
/// the frame of that same T_N_L: the pair (T_N_L', T_L'_S) composes to the same T_N_S.
[[nodiscard]] Pose sensorwardLaserTool(const Pose& T_N_L, const Pose& T_L_S) noexcept;

}  // namespace rlw
