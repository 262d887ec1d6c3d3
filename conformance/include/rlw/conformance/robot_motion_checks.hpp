// rlw/conformance/robot_motion_checks.hpp — the checks of the profile Robot.Motion (thesis 6.3–6.4,
// GUIDE "Interfaces that can cross a network"), as plain functions of a robot under test: each
// drives the robot through the interfaces, measures its figures and returns them with any problem.
// The googletest suite RobotMotion (robot_motion_suite.hpp) runs one per test on a fresh robot;
// docs/conformance.md defines every figure and threshold.
//
// Every check first powers the robot and moves it (JointMovej) to the start of its trajectories,
// in the configuration lefty-above-positive of the nominal model the robot reports.
#pragma once

#include "rlw/conformance/check_outcome.hpp"
#include "rlw/conformance/robot_under_test.hpp"

namespace rlw::conformance {

/// Line, corner and random trajectories: desired and measured trapezoid residuals, lost samples.
CheckOutcome checkJointPositionsMatchVelocities(const RobotUnderTest& robot);
/// Line, corner and random trajectories: desired joint velocity jumps and joint speeds.
CheckOutcome checkJointVelocityContinuous(const RobotUnderTest& robot);
/// Line, corner and random trajectories: linear and rotational speed against the descriptors.
CheckOutcome checkCartesianSpeedWithinDescriptors(const RobotUnderTest& robot);
/// Line, corner and random trajectories: linear and rotational acceleration and deceleration.
CheckOutcome checkCartesianAccelerationWithinDescriptors(const RobotUnderTest& robot);
/// The desired path of the line within this of its line, …
inline constexpr double kLineGeometryDeviationUm = 1.0;
/// … and of the corner within this of its two legs and its arc.
inline constexpr double kCornerGeometryDeviationUm = 20.0;

/// The thesis' line and corner: at constant velocity the ruling speed (linear, or angular in the
/// corner's arc) within 0.1 % below the segment's bound, and never more than 0.5 % above it.
CheckOutcome checkProgrammedSpeedHeld(const RobotUnderTest& robot);
/// The thesis' line and corner against the geometry their locations program: the deviation of the
/// desired path, the orientation on the corner's legs, the rotation per millimetre in its arc.
CheckOutcome checkPathFollowsProgrammedGeometry(const RobotUnderTest& robot);
/// Line, corner and random trajectories: the closest approach to every location.
CheckOutcome checkPassesThroughEveryLocation(const RobotUnderTest& robot);
/// Line, corner and random trajectories: at rest on the last location, StopReason kCompleted.
CheckOutcome checkEndsAtRestOnLastLocation(const RobotUnderTest& robot);
/// A random path started with 4 locations, 3 batches of 3 appended while moving: all the figures
/// above.
CheckOutcome checkAppendingDuringMotion(const RobotUnderTest& robot);
/// IRobot::stop() at cruise speed on a line: stop time and distance against the descriptor's
/// deceleration, joint accelerations, the path kept, StopReason kStopRequested, appends refused.
CheckOutcome checkStopDecelerates(const RobotUnderTest& robot);
/// The emergency-stop button at cruise speed: no slower than a stop, joint accelerations within
/// limits, StopReason kEmergencyStop, motion refused. Skipped without RobotUnderTest's hook.
CheckOutcome checkEmergencyStopDecelerates(const RobotUnderTest& robot);
/// Without power every motion command is refused (kRefused) and the desired joints do not move.
CheckOutcome checkMotionWithPowerOffRefused(const RobotUnderTest& robot);
/// The host keeps two locations ahead, then goes silent: the robot stops smoothly on the last one.
CheckOutcome checkHostGoesSilent(const RobotUnderTest& robot);

}  // namespace rlw::conformance
