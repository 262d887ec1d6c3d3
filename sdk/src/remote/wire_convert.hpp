// wire_convert.hpp — the value types of rlw/interfaces and rlw/motion to and from their messages
// in sdk/proto/rlw/protocol/v1/types.proto, one to one and bit for bit (docs/protocol.md).
//
// write() never fails. read() checks what the schema cannot say: six values in a joint vector, a
// unit quaternion, a known enum value, a profile's two columns of one length; it fails with
// kInvalidArgument naming the field (`what`) and what is allowed, and leaves `out` as it was.
// Whether every double is finite is checked before, for the whole request (finite_check.hpp).
#pragma once

#include <string>
#include <string_view>

#include "rlw/core/result.hpp"
#include "rlw/interfaces/i_camera.hpp"
#include "rlw/interfaces/i_laser.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/interfaces/i_sensor.hpp"
#include "rlw/protocol/v1/types.pb.h"

namespace rlw::remote::detail {

namespace wire = ::rlw::protocol::v1;
using WireDoubles = google::protobuf::RepeatedField<double>;

/// "what.name", the name of a field within `what` for an error message.
std::string child(std::string_view what, std::string_view name);
void writeVector(const Eigen::Vector3d& in, wire::Vector3& out);
Eigen::Vector3d readVector(const wire::Vector3& in);

wire::ErrorKind toWire(ErrorKind kind) noexcept;
/// An unknown kind reads as kInternal.
ErrorKind fromWire(wire::ErrorKind kind) noexcept;
void write(const Error& in, wire::Error& out);
/// The error as the other side sent it; an unknown kind becomes kInternal saying so.
Error read(const wire::Error& in);

void write(const JointVector& in, WireDoubles& out);
void write(const Pose& in, wire::Pose& out);
void write(const Tool& in, wire::Tool& out);
void write(const Frame& in, wire::Frame& out);
void write(const MotionDescriptor& in, wire::MotionDescriptor& out);
void write(const PathPoint& in, wire::PathPoint& out);
void write(const JointMotion& in, wire::JointMotion& out);
void write(const OscillationMove& in, wire::OscillationMove& out);
void write(const TriggerSchedule& in, wire::TriggerSchedule& out);
void write(const RobotSpec& in, wire::RobotSpec& out);
void write(const RobotInfo& in, wire::RobotInfo& out);
void write(const RobotStatus& in, wire::RobotStatus& out);
void write(const JointSample& in, wire::JointSample& out);
void write(const TriggerEvent& in, wire::TriggerEvent& out);
void write(const SensorFeatures& in, wire::SensorFeatures& out);
void write(const SensorResult& in, wire::SensorResult& out);
void write(const LaserLineSensorSpec& in, wire::LaserLineSensorSpec& out);
void write(const SensorInfo& in, wire::SensorInfo& out);
void write(const LaserStatus& in, wire::LaserStatus& out);
void write(const CameraInfo& in, wire::CameraInfo& out);
void write(const Image& in, wire::Image& out);
wire::SensorMode toWire(SensorMode mode) noexcept;

Status read(const WireDoubles& in, JointVector& out, std::string_view what);
Status read(const wire::Pose& in, Pose& out, std::string_view what);
Status read(const wire::Tool& in, Tool& out, std::string_view what);
Status read(const wire::Frame& in, Frame& out, std::string_view what);
void read(const wire::MotionDescriptor& in, MotionDescriptor& out) noexcept;
Status read(const wire::PathPoint& in, PathPoint& out, std::string_view what);
void read(const wire::JointMotion& in, JointMotion& out) noexcept;
void read(const wire::OscillationMove& in, OscillationMove& out) noexcept;
void read(const wire::TriggerSchedule& in, TriggerSchedule& out) noexcept;
Status read(const wire::RobotSpec& in, RobotSpec& out, std::string_view what);
Status read(const wire::RobotInfo& in, RobotInfo& out, std::string_view what);
Status read(const wire::RobotStatus& in, RobotStatus& out, std::string_view what);
Status read(const wire::JointSample& in, JointSample& out, std::string_view what);
void read(const wire::TriggerEvent& in, TriggerEvent& out) noexcept;
void read(const wire::SensorFeatures& in, SensorFeatures& out) noexcept;
Status read(const wire::SensorResult& in, SensorResult& out, std::string_view what);
void read(const wire::LaserLineSensorSpec& in, LaserLineSensorSpec& out) noexcept;
void read(const wire::SensorInfo& in, SensorInfo& out) noexcept;
void read(const wire::LaserStatus& in, LaserStatus& out) noexcept;
void read(const wire::CameraInfo& in, CameraInfo& out) noexcept;
Status read(const wire::Image& in, Image& out, std::string_view what);
Status read(wire::SensorMode in, SensorMode& out, std::string_view what);

}  // namespace rlw::remote::detail
