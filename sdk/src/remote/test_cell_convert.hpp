// test_cell_convert.hpp — the value types of the calibration and tracking test cells to and from
// their messages in sdk/proto/rlw/protocol/v1/test_cell.proto (protocol 1.1, and 1.2's world of a split cell; docs/protocol.md), one
// to one and bit for bit, as wire_convert.hpp does for the interfaces' types.
//
// write() never fails. read() checks what the schema cannot say — unit quaternions, known enum
// values, six links of a chain, a seam model that builds, a config and a job that validate — and
// fails with kInvalidArgument naming the field, leaving `out` as it was.
#pragma once

#include <string_view>

#include "rlw/core/result.hpp"
#include "rlw/protocol/v1/session.pb.h"
#include "rlw/protocol/v1/test_cell.pb.h"
#include "rlw/remote/served_cell.hpp"
#include "rlw/remote/world_step.hpp"

namespace rlw::remote::detail {

namespace wire = ::rlw::protocol::v1;

wire::CellRobotErrors toWire(RobotErrors in) noexcept;
Status read(int in, RobotErrors& out, std::string_view what);
wire::StandardSeam toWire(StandardSeam in) noexcept;
Status read(int in, StandardSeam& out, std::string_view what);
wire::ActualModelKind toWire(ActualModelKind in) noexcept;
Status read(int in, ActualModelKind& out, std::string_view what);

void write(const CalibrationSetup& in, wire::CalibrationSetup& out);
Status read(const wire::CalibrationSetup& in, CalibrationSetup& out, std::string_view what);

void write(const SeamModel& in, wire::SeamModel& out);
Result<SeamModel> read(const wire::SeamModel& in, std::string_view what);

void write(const SeamTrackerConfig& in, wire::SeamTrackerConfig& out);
Status read(const wire::SeamTrackerConfig& in, SeamTrackerConfig& out, std::string_view what);

/// The job without its progress callback (on_cycle), which stays with the host.
void write(const TrackingJob& in, wire::TrackingJob& out);
Status read(const wire::TrackingJob& in, TrackingJob& out, std::string_view what);

void write(const FocalSample& in, wire::FocalSample& out);
void read(const wire::FocalSample& in, FocalSample& out) noexcept;

// Protocol 1.2: the world of a split emulated cell.
void write(const WorldStep& in, wire::CellFollowWorldRequest& out);
/// At most WorldStep::kMaxCycles cycles, six values per joint vector, t1 after t0, a time scale
/// that is not negative.
Status read(const wire::CellFollowWorldRequest& in, WorldStep& out);

}  // namespace rlw::remote::detail
