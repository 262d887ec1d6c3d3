// rlw/remote/served_cell.hpp — ServedCell: what a server of the RLW wire protocol exposes: any
// in-process implementation of IRobot, ILaser, IClock, ICamera and ISensor (an emulated cell, a
// vendor adapter's runtime), and, optionally, the controls of a test cell (docs/protocol.md).
//
// The server calls the implementations from its one I/O thread only, so they need not be
// thread-safe; it asks for them again after every reset(), so a reset may replace them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/interfaces/i_camera.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/interfaces/i_laser.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/interfaces/i_sensor.hpp"
#include "rlw/motion/tool.hpp"
#include "rlw/sensor/sensor_features.hpp"

namespace rlw::remote {

/// The conditions of a fresh test cell (as the conformance suite's Cell.Sync checks ask for them).
struct CellSetup {
  /// The sensor's mean delay ΔT from trigger to image, ms; nullopt: the cell's own.
  std::optional<double> delay_ms;
  /// The fraction of sensor results lost on the way back, in [0, 1).
  double loss_fraction = 0.0;
};

/// What a test cell knows about one image: when it was really taken and what an ideal sensor
/// would have measured.
struct TrueAcquisition {
  Nanoseconds t_acquisition_ns = 0;
  SensorFeatures ideal_features;
};

/// What the host of a test cell knows for the sine experiment (thesis 6.5.2): the nominal sensor
/// tool and the sensor frame at rest over a straight seam, x along it, in B.
struct SeamStart {
  Tool sensor_tool;
  Pose T_B_S_start;
};

class ServedCell {
 public:
  virtual ~ServedCell() = default;

  /// The cell's name, sent in the handshake: "emulator", a vendor runtime's.
  virtual std::string name() const = 0;
  /// The implementations, nullptr for what the cell does not have.
  virtual IRobot* robot() = 0;
  virtual ILaser* laser() = 0;
  virtual IClock* clock() = 0;
  virtual ICamera* camera() = 0;
  virtual ISensor* sensor() = 0;

  // The controls of a test cell. A real cell leaves them as they are: kUnsupported.
  /// Whether the cell offers the controls below.
  virtual bool offersCellControl() const { return false; }
  /// Replaces the cell by a fresh one at rest under the conditions. kUnsupported for conditions
  /// it cannot make (nothing changes then).
  virtual Status reset(const CellSetup& setup);
  /// Presses the emergency-stop button.
  virtual Status pressEmergencyStop();
  virtual Result<std::optional<Nanoseconds>> trueDelayNs();
  virtual Result<std::optional<TrueAcquisition>> trueAcquisition(std::uint64_t index);
  virtual Result<std::uint64_t> trueResultsLost();
  virtual Result<SeamStart> seamStart();
};

/// A ServedCell over implementations that live elsewhere (any may be nullptr), without the
/// controls of a test cell.
class InterfaceCell final : public ServedCell {
 public:
  struct Parts {
    IRobot* robot = nullptr;
    ILaser* laser = nullptr;
    IClock* clock = nullptr;
    ICamera* camera = nullptr;
    ISensor* sensor = nullptr;
  };
  InterfaceCell(std::string name, const Parts& parts) : name_(std::move(name)), parts_(parts) {}

  std::string name() const override { return name_; }
  IRobot* robot() override { return parts_.robot; }
  ILaser* laser() override { return parts_.laser; }
  IClock* clock() override { return parts_.clock; }
  ICamera* camera() override { return parts_.camera; }
  ISensor* sensor() override { return parts_.sensor; }

 private:
  std::string name_;
  Parts parts_;
};

}  // namespace rlw::remote
