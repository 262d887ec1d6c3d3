// served_cell.cpp — the test-cell controls a real cell does not have (rlw/remote/served_cell.hpp),
// and Services::describe.
#include "rlw/remote/served_cell.hpp"

#include "rlw/remote/services.hpp"

namespace rlw::remote {
namespace {

Error noControls(std::string_view what) {
  return Error::format(ErrorKind::kUnsupported, "this cell has no {}: it is not a test cell", what);
}

}  // namespace

Status ServedCell::reset(const CellSetup& setup) {
  (void)setup;
  return noControls("reset");
}
Status ServedCell::pressEmergencyStop() { return noControls("emergency-stop button the server can press"); }
Result<std::optional<Nanoseconds>> ServedCell::trueDelayNs() { return noControls("truth"); }
Result<std::optional<TrueAcquisition>> ServedCell::trueAcquisition(std::uint64_t index) {
  (void)index;
  return noControls("truth");
}
Result<std::uint64_t> ServedCell::trueResultsLost() { return noControls("truth"); }
Result<SeamStart> ServedCell::seamStart() { return noControls("seam to start on"); }
Status ServedCell::resetForCalibration(const CalibrationCellConditions& conditions) {
  (void)conditions;
  return noControls("calibration cell to make");
}
Result<CalibrationCellKnowledge> ServedCell::calibrationCell() { return noControls("calibration setup"); }
Status ServedCell::resetForTracking(const TrackingCellConditions& conditions) {
  (void)conditions;
  return noControls("tracking cell to make");
}
Result<TrackingCellKnowledge> ServedCell::trackingCell() { return noControls("tracking job"); }
Result<std::vector<FocalSample>> ServedCell::trueFocalPoints() { return noControls("truth of where the laser fired"); }
Result<Nanoseconds> ServedCell::followWorld(const WorldStep& step) {
  (void)step;
  return Error(ErrorKind::kUnsupported,
               "this cell is not the sensor PC's half of a split emulated cell: it has no world to follow");
}

std::string Services::describe() const {
  std::string out;
  const auto add = [&](bool has, const char* name) {
    if (!has) return;
    if (!out.empty()) out += ", ";
    out += name;
  };
  add(robot, "robot");
  add(laser, "laser");
  add(clock, "clock");
  add(camera, "camera");
  add(sensor, "sensor");
  add(cell_control, "test-cell controls");
  return out.empty() ? std::string("nothing") : out;
}

}  // namespace rlw::remote
