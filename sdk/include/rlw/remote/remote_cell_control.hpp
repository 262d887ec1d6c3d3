// rlw/remote/remote_cell_control.hpp — RemoteCellControl: the controls of a test cell over the
// RLW wire protocol (Services::cell_control): a fresh cell, its emergency-stop button and its
// truth, which an emulated cell offers and a real one does not (kUnsupported). The conformance
// suite uses them to certify a served cell from another process exactly as in process.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "rlw/remote/connection.hpp"
#include "rlw/remote/served_cell.hpp"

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

 private:
  std::shared_ptr<Connection> connection_;
};

}  // namespace rlw::remote
