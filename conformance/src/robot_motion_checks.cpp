// robot_motion_checks.cpp — the checks of the profile Robot.Motion
// (rlw/conformance/robot_motion_checks.hpp; definitions in docs/conformance.md).
#include "rlw/conformance/robot_motion_checks.hpp"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "motion_session.hpp"
#include "rlw/conformance/cartesian_figures.hpp"
#include "rlw/conformance/joint_stream_figures.hpp"
#include "rlw/conformance/location_passes.hpp"
#include "rlw/conformance/programmed_path_figures.hpp"
#include "rlw/conformance/rest_figures.hpp"
#include "rlw/conformance/stop_figures.hpp"
#include "rlw/conformance/test_trajectory.hpp"

namespace rlw::conformance {
namespace {

constexpr std::uint64_t kRandomSeed = 2007;
constexpr std::size_t kRandomLocations = 10;
constexpr std::uint64_t kAppendSeed = 2008;
constexpr std::uint64_t kSilentSeed = 2009;
/// When the stop checks stop: well into the cruise at 100 mm/s, before the first location.
constexpr Nanoseconds kStopAtNs = 500'000'000;

void problem(CheckOutcome& outcome, std::string_view what, const Error& error) {
  outcome.problems.push_back(fmt::format("{}: {}", what, error.describe()));
}

// A command that must be refused with kRefused.
void expectRefused(CheckOutcome& outcome, std::string_view what, const Status& status) {
  if (status.ok()) {
    outcome.problems.push_back(fmt::format("{} was accepted; it must be refused (kRefused)", what));
  } else if (status.error().kind() != ErrorKind::kRefused) {
    outcome.problems.push_back(
        fmt::format("{} failed with {}; it must be refused with kRefused", what, status.error().describe()));
  }
}

void expectStop(CheckOutcome& outcome, std::string_view motion, const RobotStatus& status,
                StopReason reason) {
  if (status.moving) {
    outcome.problems.push_back(fmt::format("{}: the robot still reports motion at rest", motion));
  }
  if (status.last_stop != reason) {
    outcome.problems.push_back(fmt::format("{}: the motion ended with StopReason {}; expected {}", motion,
                                           toString(status.last_stop), toString(reason)));
  }
  if (reason == StopReason::kCompleted && status.last_error) {
    outcome.problems.push_back(
        fmt::format("{}: the motion ended with an error: {}", motion, status.last_error->describe()));
  }
}

void addContinuity(CheckOutcome& o, const MotionRecord& r) {
  o.add(trapezoidResidual(r, JointStream::kDesired));
  o.add(velocityJump(r));
  o.add(jointSpeed(r));
  o.add(samplesLost(r));
}

void addCartesian(CheckOutcome& o, const CartesianFigures& c, bool speeds) {
  if (speeds) {
    o.add(c.linear_speed);
    o.add(c.angular_speed);
  }
  o.add(c.linear_acceleration);
  o.add(c.angular_acceleration);
}

void addRest(CheckOutcome& o, const MotionRecord& r) {
  const RestFigures rest = restFigures(r);
  o.add(rest.position_error);
  o.add(rest.orientation_error);
  o.add(rest.joint_speed);
  o.add(rest.measured_position_error);
}

// Every figure of a trajectory followed to its end.
void addAll(CheckOutcome& o, const MotionRecord& r) {
  const std::vector<LocationPass> passes = locationPasses(r);
  addContinuity(o, r);
  addCartesian(o, cartesianFigures(r, passes), true);
  o.add(locationMiss(r, passes));
  addRest(o, r);
}

std::optional<MotionSession> openSession(const RobotUnderTest& robot, CheckOutcome& outcome) {
  Result<MotionSession> session = MotionSession::open(robot);
  if (!session.ok()) {
    problem(outcome, "the robot under test", session.error());
    return std::nullopt;
  }
  return std::move(*session);
}

// Moves to the start and starts the trajectory with its first `count` points.
bool begin(MotionSession& session, const TestTrajectory& t, std::size_t count, CheckOutcome& outcome) {
  if (const Status inside = session.withinWorkspace(t); !inside.ok()) {
    outcome.skipped = "not verified: " + std::string(inside.error().message());
    return false;
  }
  if (const Status s = session.moveToStart(t); !s.ok()) {
    problem(outcome, t.name + ": moving to the start", s.error());
    return false;
  }
  if (const Status s = session.start(t, count); !s.ok()) {
    problem(outcome, t.name + ": startTrajectory", s.error());
    return false;
  }
  return true;
}

std::optional<RobotStatus> rest(MotionSession& session, std::string_view motion, CheckOutcome& outcome) {
  Result<RobotStatus> status = session.waitForRest();
  if (!status.ok()) {
    problem(outcome, fmt::format("{}: waiting for rest", motion), status.error());
    return std::nullopt;
  }
  return *status;
}

// The line, corner and random trajectories, each given whole and followed to its end; `measure`
// adds the figures of each.
CheckOutcome forEachBasicMotion(
    const RobotUnderTest& robot,
    const std::function<void(CheckOutcome&, const MotionRecord&, const RobotStatus&)>& measure) {
  CheckOutcome outcome;
  std::optional<MotionSession> session = openSession(robot, outcome);
  if (!session) return outcome;
  const RobotSpec& spec = session->info().spec;
  for (const TestTrajectory& t : {lineTrajectory(spec), cornerTrajectory(spec),
                                  randomSmoothTrajectory(spec, kRandomSeed, kRandomLocations)}) {
    if (!begin(*session, t, t.points.size(), outcome)) return outcome;
    const std::optional<RobotStatus> status = rest(*session, t.name, outcome);
    if (!status) return outcome;
    measure(outcome, session->record(), *status);
  }
  return outcome;
}

// The thesis' line and corner experiments, each given whole and followed to its end.
CheckOutcome forEachThesisExperiment(
    const RobotUnderTest& robot, const std::function<void(CheckOutcome&, const MotionRecord&, const TestTrajectory&)>& measure) {
  CheckOutcome outcome;
  std::optional<MotionSession> session = openSession(robot, outcome);
  if (!session) return outcome;
  const RobotSpec& spec = session->info().spec;
  for (const TestTrajectory& t : {lineTrajectory(spec), cornerTrajectory(spec)}) {
    if (!begin(*session, t, t.points.size(), outcome)) return outcome;
    if (!rest(*session, t.name, outcome)) return outcome;
    measure(outcome, session->record(), t);
  }
  return outcome;
}

// Lets ticks pass until `until` is true (then true) or the robot rests (then false).
bool tickUntil(MotionSession& session, const std::function<bool(const RobotStatus&)>& until,
               CheckOutcome& outcome) {
  for (;;) {
    Result<RobotStatus> status = session.tick();
    if (!status.ok()) {
      problem(outcome, fmt::format("{}: while moving", session.record().motion), status.error());
      return false;
    }
    if (until(*status)) return true;
    if (!status->moving) return false;
  }
}

// The stop checks: the stop line at cruise, then `stop`; the figures of the ramp, and the status.
std::optional<RobotStatus> stopAtCruise(MotionSession& session, const std::function<Status()>& stop,
                                        CheckOutcome& outcome) {
  const TestTrajectory t = stopTrajectory(session.info().spec);
  if (!begin(session, t, t.points.size(), outcome)) return std::nullopt;
  if (!tickUntil(
          session, [&](const RobotStatus&) { return session.sinceStart() >= kStopAtNs; }, outcome)) {
    outcome.problems.push_back(fmt::format("{}: the robot came to rest before the stop", t.name));
    return std::nullopt;
  }
  const Nanoseconds t_command = session.clock().now();
  if (const Status stopped = stop(); !stopped.ok()) {
    problem(outcome, t.name + ": stopping", stopped.error());
    return std::nullopt;
  }
  std::optional<RobotStatus> status = rest(session, t.name, outcome);
  const MotionRecord& r = session.record();
  const StopFigures f = stopFigures(r, t_command, t.points.front().motion);
  outcome.add(f.time);
  outcome.add(f.distance);
  outcome.add(velocityJump(r));
  outcome.add(lineDeviation(r, t.T_F_T_start.position(), t.points.back().T_F_T.position()));
  return status;
}

}  // namespace

CheckOutcome checkJointPositionsMatchVelocities(const RobotUnderTest& robot) {
  return forEachBasicMotion(robot, [](CheckOutcome& o, const MotionRecord& r, const RobotStatus&) {
    o.add(trapezoidResidual(r, JointStream::kDesired));
    o.add(trapezoidResidual(r, JointStream::kMeasured));
    o.add(samplesLost(r));
  });
}

CheckOutcome checkJointVelocityContinuous(const RobotUnderTest& robot) {
  return forEachBasicMotion(robot, [](CheckOutcome& o, const MotionRecord& r, const RobotStatus&) {
    o.add(velocityJump(r));
    o.add(jointSpeed(r));
  });
}

CheckOutcome checkCartesianSpeedWithinDescriptors(const RobotUnderTest& robot) {
  return forEachBasicMotion(robot, [](CheckOutcome& o, const MotionRecord& r, const RobotStatus&) {
    CartesianFigures c = cartesianFigures(r, locationPasses(r));
    o.add(c.linear_speed);
    o.add(c.angular_speed);
    o.addSeries(std::move(c.linear_speed_series));
    o.addSeries(std::move(c.angular_speed_series));
  });
}

CheckOutcome checkCartesianAccelerationWithinDescriptors(const RobotUnderTest& robot) {
  return forEachBasicMotion(robot, [](CheckOutcome& o, const MotionRecord& r, const RobotStatus&) {
    addCartesian(o, cartesianFigures(r, locationPasses(r)), false);
  });
}

CheckOutcome checkProgrammedSpeedHeld(const RobotUnderTest& robot) {
  return forEachThesisExperiment(robot, [](CheckOutcome& o, const MotionRecord& r, const TestTrajectory&) {
    const ProgrammedSpeedFigures f = programmedSpeedFigures(r, locationPasses(r));
    o.add(f.shortfall);
    o.add(f.excess);
  });
}

CheckOutcome checkPathFollowsProgrammedGeometry(const RobotUnderTest& robot) {
  return forEachThesisExperiment(robot, [](CheckOutcome& o, const MotionRecord& r, const TestTrajectory& t) {
    const bool line = t.geometry.size() == 1;
    const GeometryFigures f =
        geometryFigures(r, t.geometry, line ? kLineGeometryDeviationUm : kCornerGeometryDeviationUm);
    o.add(f.deviation);
    if (!line) {
      o.add(f.leg_orientation);
      o.add(f.arc_rotation_rate);
    }
  });
}

CheckOutcome checkPassesThroughEveryLocation(const RobotUnderTest& robot) {
  return forEachBasicMotion(robot, [](CheckOutcome& o, const MotionRecord& r, const RobotStatus&) {
    o.add(locationMiss(r, locationPasses(r)));
  });
}

CheckOutcome checkEndsAtRestOnLastLocation(const RobotUnderTest& robot) {
  return forEachBasicMotion(robot, [](CheckOutcome& o, const MotionRecord& r, const RobotStatus& status) {
    addRest(o, r);
    expectStop(o, r.motion, status, StopReason::kCompleted);
  });
}

CheckOutcome checkAppendingDuringMotion(const RobotUnderTest& robot) {
  CheckOutcome outcome;
  std::optional<MotionSession> session = openSession(robot, outcome);
  if (!session) return outcome;
  // 4 locations to start with, then 3 batches of 3, 0.2 s apart, while the robot moves.
  constexpr std::size_t kFirst = 4;
  constexpr std::size_t kBatch = 3;
  constexpr Nanoseconds kEvery = 200'000'000;
  const TestTrajectory t = randomSmoothTrajectory(session->info().spec, kAppendSeed, kFirst + 3 * kBatch);
  if (!begin(*session, t, kFirst, outcome)) return outcome;
  std::size_t next = kFirst;
  const auto appendDue = [&](const RobotStatus& status) {
    const auto batch = static_cast<Nanoseconds>((next - kFirst) / kBatch + 1);
    if (session->sinceStart() < batch * kEvery) return false;
    const std::span<const PathPoint> points(t.points.data() + next, kBatch);
    if (const Status appended = session->append(points); !appended.ok()) {
      problem(outcome,
              fmt::format("{}: appending locations {} to {} at t = {:.3f} s (decelerating_to_end {})", t.name,
                          next + 1, next + kBatch, nsToSeconds(session->sinceStart()),
                          status.decelerating_to_end),
              appended.error());
    }
    next += kBatch;
    return next == t.points.size();
  };
  if (!tickUntil(*session, appendDue, outcome)) {
    outcome.problems.push_back(
        fmt::format("{}: the robot came to rest after {} of {} locations, before the host "
                    "had appended the rest",
                    t.name, next, t.points.size()));
    return outcome;
  }
  const std::optional<RobotStatus> status = rest(*session, t.name, outcome);
  if (!status) return outcome;
  addAll(outcome, session->record());
  expectStop(outcome, t.name, *status, StopReason::kCompleted);
  return outcome;
}

CheckOutcome checkStopDecelerates(const RobotUnderTest& robot) {
  CheckOutcome outcome;
  std::optional<MotionSession> session = openSession(robot, outcome);
  if (!session) return outcome;
  const std::optional<RobotStatus> status = stopAtCruise(
      *session, [&] { return session->robot().stop(); }, outcome);
  if (!status) return outcome;
  const std::string& motion = session->record().motion;
  expectStop(outcome, motion, *status, StopReason::kStopRequested);
  const TestTrajectory t = stopTrajectory(session->info().spec);
  expectRefused(outcome, motion + ": appendTrajectory after the stop",
                session->robot().appendTrajectory(std::span<const PathPoint>(&t.points.back(), 1)));
  return outcome;
}

CheckOutcome checkEmergencyStopDecelerates(const RobotUnderTest& robot) {
  CheckOutcome outcome;
  if (!robot.press_emergency_stop) {
    outcome.skipped =
        "the adapter gives no emergency-stop hook (RobotUnderTest::press_emergency_stop): the emergency stop "
        "is "
        "a hardware button, so this check needs a cell that can press it";
    return outcome;
  }
  std::optional<MotionSession> session = openSession(robot, outcome);
  if (!session) return outcome;
  const std::optional<RobotStatus> status = stopAtCruise(*session, robot.press_emergency_stop, outcome);
  if (!status) return outcome;
  const std::string& motion = session->record().motion;
  expectStop(outcome, motion, *status, StopReason::kEmergencyStop);
  if (!status->emergency_stop) {
    outcome.problems.push_back(
        fmt::format("{}: RobotStatus::emergency_stop is false while it is engaged", motion));
  }
  const TestTrajectory t = session->place(stopTrajectory(session->info().spec));
  expectRefused(outcome, motion + ": enablePower with the emergency stop engaged",
                session->robot().enablePower());
  expectRefused(outcome, motion + ": startTrajectory with the emergency stop engaged",
                session->robot().startTrajectory(t.tool, t.frame, t.points));
  return outcome;
}

CheckOutcome checkMotionWithPowerOffRefused(const RobotUnderTest& robot) {
  CheckOutcome outcome;
  std::optional<MotionSession> session = openSession(robot, outcome);
  if (!session) return outcome;
  IRobot& r = session->robot();
  if (const Status off = r.disablePower(); !off.ok()) {
    problem(outcome, "disablePower", off.error());
    return outcome;
  }
  const Result<RobotStatus> before = r.status();
  const Result<JointVector> q = r.here();
  if (!before.ok() || !q.ok()) {
    problem(outcome, "status and here", before.ok() ? q.error() : before.error());
    return outcome;
  }
  if (before->powered) outcome.problems.push_back("RobotStatus::powered is true after disablePower");
  const TestTrajectory line = lineTrajectory(session->info().spec);
  if (const Status begun = session->beginRecord(line); !begun.ok()) {
    problem(outcome, "draining the joint stream", begun.error());
    return outcome;
  }
  const TestTrajectory t = session->place(line);
  const Pose& target = t.points.front().T_F_T;
  expectRefused(outcome, "startTrajectory without power", r.startTrajectory(t.tool, t.frame, t.points));
  expectRefused(outcome, "appendTrajectory without power", r.appendTrajectory(t.points));
  expectRefused(outcome, "moveJ to joints without power",
                r.moveJ(*q + JointVector::Constant(0.1), JointMotion{}));
  expectRefused(outcome, "moveJ to a pose without power", r.moveJ(target, t.tool, t.frame, JointMotion{}));
  expectRefused(outcome, "moveL without power", r.moveL(target, t.tool, t.frame, MotionDescriptor{}));
  RobotStatus after = *before;
  while (session->sinceStart() < 500'000'000) {
    Result<RobotStatus> s = session->tick();
    if (!s.ok()) {
      problem(outcome, "waiting without power", s.error());
      return outcome;
    }
    after = *s;
  }
  outcome.add(desiredJointMotion(session->record()));
  if (after.moving || after.powered) {
    outcome.problems.push_back("the robot reports motion or power after refusing");
  }
  if (after.last_stop != before->last_stop || after.buffer_room != before->buffer_room) {
    outcome.problems.push_back(fmt::format(
        "the refused commands changed the status: last stop {} -> {}, buffer "
        "room {} -> {}",
        toString(before->last_stop), toString(after.last_stop), before->buffer_room, after.buffer_room));
  }
  return outcome;
}

CheckOutcome checkHostGoesSilent(const RobotUnderTest& robot) {
  CheckOutcome outcome;
  std::optional<MotionSession> session = openSession(robot, outcome);
  if (!session) return outcome;
  // The host streams like a seam tracker, two locations ahead of the robot, then goes silent.
  constexpr std::size_t kFirst = 3;
  constexpr std::size_t kAhead = 2;
  const TestTrajectory t = randomSmoothTrajectory(session->info().spec, kSilentSeed, kRandomLocations);
  if (!begin(*session, t, kFirst, outcome)) return outcome;
  const std::size_t capacity = session->info().trajectory_capacity;
  std::size_t next = kFirst;
  tickUntil(
      *session,
      [&](const RobotStatus& status) {
        if (next < t.points.size() && capacity - std::min(capacity, status.buffer_room) <= kAhead) {
          if (const Status appended = session->append(std::span<const PathPoint>(&t.points[next], 1));
              !appended.ok()) {
            problem(outcome,
                    fmt::format("{}: appending location {} at t = {:.3f} s", t.name, next + 1,
                                nsToSeconds(session->sinceStart())),
                    appended.error());
          }
          ++next;
        }
        return false;
      },
      outcome);
  if (next < t.points.size()) {
    outcome.problems.push_back(
        fmt::format("{}: the host appended only {} of {} locations: RobotStatus::buffer_room (of "
                    "trajectory_capacity {}) did not "
                    "show room as the robot passed locations",
                    t.name, next, t.points.size(), capacity));
  }
  const std::optional<RobotStatus> status = rest(*session, t.name, outcome);
  if (!status) return outcome;
  const MotionRecord& r = session->record();
  const std::vector<LocationPass> passes = locationPasses(r);
  outcome.add(velocityJump(r));
  addCartesian(outcome, cartesianFigures(r, passes), false);
  outcome.add(locationMiss(r, passes));
  addRest(outcome, r);
  expectStop(outcome, t.name, *status, StopReason::kCompleted);
  return outcome;
}

}  // namespace rlw::conformance
