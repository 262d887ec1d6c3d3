// motion_session.hpp — MotionSession: how the Robot.Motion checks drive a robot under test through
// the interfaces only (thesis 6.3), with the SDK's RobotDrive (rlw/experiments/robot_drive.hpp):
// power, a joint move to a trajectory's start, the trajectory started and appended to, time passing
// on the controller's clock in ticks of 5 cycles, the joint stream drained every tick into a
// MotionRecord.
#pragma once

#include <cstddef>
#include <optional>
#include <span>

#include "rlw/conformance/motion_record.hpp"
#include "rlw/conformance/robot_under_test.hpp"
#include "rlw/conformance/test_trajectory.hpp"
#include "rlw/core/result.hpp"
#include "rlw/experiments/robot_drive.hpp"
#include "rlw/interfaces/robot_info.hpp"

namespace rlw::conformance {

class MotionSession {
 public:
  /// Reads the robot's info. kInvalidArgument when the robot or its clock is missing.
  static Result<MotionSession> open(const RobotUnderTest& robot);

  const RobotInfo& info() const noexcept { return info_; }
  IRobot& robot() noexcept { return drive_.robot(); }
  IClock& clock() noexcept { return drive_.clock(); }

  /// The trajectory in the robot's work frame (RobotUnderTest::work_frame): its frame moved from
  /// conformanceFrame(spec) onto the work frame, the path in it unchanged. moveToStart, beginRecord
  /// and start place what they are given; without a work frame it is unchanged.
  TestTrajectory place(const TestTrajectory& trajectory) const;
  /// kUnsupported, naming the first location outside it, when the trajectory (its start and every
  /// location, in the work frame) leaves RobotUnderTest::workspace.
  Status withinWorkspace(const TestTrajectory& trajectory) const;

  /// withinWorkspace, then powers the robot and moves it in joint space to the trajectory's start, in the configuration
  /// lefty-above-positive of the nominal model (IGM near the current joints), and waits until it
  /// rests there; forgets the joint stream so far.
  Status moveToStart(const TestTrajectory& trajectory);
  /// Starts a new record of the joint stream, for the trajectory's tool and frame, without a command.
  Status beginRecord(const TestTrajectory& trajectory);
  /// beginRecord(), then the trajectory through its first `count` points.
  Status start(const TestTrajectory& trajectory, std::size_t count);
  /// Appends points to the running trajectory; the record keeps the ones accepted.
  Status append(std::span<const PathPoint> points);
  /// Lets one tick (5 cycles) of controller time pass, drains the joint stream, returns the status.
  Result<RobotStatus> tick();
  /// Ticks until the robot reports rest, then for kSettleNs more. kTimeout when it still moves
  /// after `limit_ns` of controller time.
  Result<RobotStatus> waitForRest(Nanoseconds limit_ns = 30'000'000'000);
  /// Controller time since the start command.
  Nanoseconds sinceStart() { return drive_.clock().now() - record_.t_start_ns; }

  const MotionRecord& record() const noexcept { return record_; }

 private:
  MotionSession(const RobotUnderTest& robot, const RobotInfo& info) noexcept;

  RobotDrive drive_;
  RobotInfo info_;
  std::optional<Frame> work_frame_;
  std::optional<Workspace> workspace_;
  MotionRecord record_;
};

}  // namespace rlw::conformance
