// rlw/teaching/wrist_unwinding.hpp — unwinding the wrist at rest: joints 4 and 6 turn more than a
// full turn (the RX90's ±270°), so a pose has two joint solutions for each, a turn apart. A path that
// turns the tool one way (the corner of thesis 5.4 turns it 90° and winds joint 4 by about 110°)
// can run a joint into its limit from a start that the other solution would have left room for.
// A controller cannot re-wind mid-path; at rest it can: the same pose with the joint a turn the
// other way (docs/tracking.md, "Point-to-point teaching").
#pragma once

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/interfaces/i_robot.hpp"

namespace rlw {

/// How close to a limit (rad) a multi-turn joint must be before unwindWrist turns it.
inline constexpr double kUnwindMarginRad = degToRad(150.0);

/// From rest: joints 4 and 6 (of the robot's limits, those whose range exceeds a full turn), each
/// within `margin_rad` of a limit, turned by a full turn toward the middle of the range when that is
/// within the limits and farther from them — one moveJ to the same pose, then waiting for rest.
/// Returns how many joints it turned (0: none needed or possible; the robot did not move). Errors:
/// those of IRobot::info, here and moveJ, and of waiting for rest.
Result<int> unwindWrist(IRobot& robot, IClock& clock, const JointMotion& motion, Nanoseconds settle_ns,
                        double margin_rad = kUnwindMarginRad);

}  // namespace rlw
