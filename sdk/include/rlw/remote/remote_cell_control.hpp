// rlw/remote/remote_cell_control.hpp — RemoteCellControl: the controls of a test cell over the
// RLW wire protocol (Services::cell_control): a fresh cell, its emergency-stop button and its
// truth, which an emulated cell offers and a real one does not (kUnsupported). The conformance
// suite uses them to certify a served cell from another process exactly as in process.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>
#include <vector>

#include "rlw/remote/connection.hpp"
#include "rlw/remote/served_cell.hpp"
#include "rlw/remote/world_step.hpp"

namespace rlw::remote {

class RemoteCellControl {
 public:
  explicit RemoteCellControl(std::shared_ptr<Connection> connection) noexcept;

  /// Whether the server offers the controls.
  bool offered() const noexcept;
  /// A fresh cell at rest under the conditions. Owner only; kUnsupported for conditions the
  /// cell cannot make.
  Status reset(const CellSetup& setup);
  /// Presses the cell's emergency-stop button. Owner only.
  Status pressEmergencyStop();
  /// The true mean delay ΔT, ns, when the cell knows it.
  Result<std::optional<Nanoseconds>> trueDelayNs();
  /// The image behind the result carrying `index`; nullopt when that index started none.
  Result<std::optional<TrueAcquisition>> trueAcquisition(std::uint64_t index);
  /// Sensor results the cell lost since it was made.
  Result<std::uint64_t> trueResultsLost();
  /// The sensor tool and the sensor frame over a straight seam for the sine experiment.
  Result<SeamStart> seamStart();

  // Protocol 1.1: the calibration and tracking cells. kUnsupported from a server of 1.0 (which
  // would not know the calls) and from a cell that cannot make them.
  /// A fresh calibration cell at rest under the conditions, its camera on the robot port. Owner only.
  Status resetForCalibration(const CalibrationCellConditions& conditions);
  /// The calibration cell's setup (what its host knows), its truth and its key.
  Result<CalibrationCellKnowledge> calibrationCell();
  /// A fresh tracking cell at rest under the conditions. Owner only.
  Status resetForTracking(const TrackingCellConditions& conditions);
  /// The tracking cell's job, the reference tracker's parameters and the true seam.
  Result<TrackingCellKnowledge> trackingCell();
  /// Where the laser's focal point really was, every cycle it fired since the cell was made (as
  /// many frames as it takes).
  Result<std::vector<FocalSample>> trueFocalPoints();

  // Protocol 1.2: the sensor PC's half of a split emulated cell (the robot's half calls it).
  /// Steps the sensor PC's half through the cycles of `step` (WorldStep::kMaxCycles at most);
  /// returns its controller time after them. Owner only.
  Result<Nanoseconds> followWorld(const WorldStep& step);

 private:
  /// kUnsupported, naming the call, when the server speaks a protocol older than 1.`minor`.
  Status needsMinorVersion(std::uint32_t minor, std::string_view call) const;

  std::shared_ptr<Connection> connection_;
};

}  // namespace rlw::remote
