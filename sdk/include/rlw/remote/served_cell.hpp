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
#include <vector>

#include "rlw/calibration/calibration_cell_conditions.hpp"
#include "rlw/calibration/calibration_setup.hpp"
#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/interfaces/i_camera.hpp"
#include "rlw/interfaces/i_clock.hpp"
#include "rlw/interfaces/i_laser.hpp"
#include "rlw/interfaces/i_robot.hpp"
#include "rlw/interfaces/i_sensor.hpp"
#include "rlw/kinematics/actual_robot_model.hpp"
#include "rlw/motion/tool.hpp"
#include "rlw/remote/world_step.hpp"
#include "rlw/seam/seam_model.hpp"
#include "rlw/sensor/sensor_features.hpp"
#include "rlw/tracking/seam_tracker_config.hpp"
#include "rlw/tracking/tracking_cell_conditions.hpp"
#include "rlw/tracking/tracking_run.hpp"
#include "rlw/tracking/weld_score.hpp"

namespace rlw::remote {

/// The conditions of a fresh sync test cell (as the conformance suite's Cell.Sync checks ask for them).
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

/// What the host of a calibration cell knows (the nominal tools, where the objects stand) and the
/// tools as really mounted, where the cell knows them; `key` names the cell made ("rx90 nominal
/// seed 3"): two cells with the same key are the same cell.
struct CalibrationCellKnowledge {
  CalibrationSetup setup;
  std::optional<Pose> T_N_L;
  std::optional<Pose> T_N_S;
  std::optional<Pose> T_L_S;
  std::string key;
};

/// What the host of a tracking cell knows — the job (without its progress callback) and the
/// reference tracker's parameters for the seam — and the seam as it really lies, where the cell
/// knows it.
struct TrackingCellKnowledge {
  TrackingJob job;
  SeamTrackerConfig reference_config;
  std::optional<SeamModel> true_seam;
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

  // Since protocol 1.1: the calibration and tracking cells. A cell that cannot make them leaves
  // these as they are: kUnsupported.
  /// Replaces the cell by a fresh calibration cell at rest, its camera served; nothing changes on
  /// an error.
  virtual Status resetForCalibration(const CalibrationCellConditions& conditions);
  /// The calibration cell's setup and truth; kUnsupported when the cell is not one.
  virtual Result<CalibrationCellKnowledge> calibrationCell();
  /// Replaces the cell by a fresh tracking cell at rest; nothing changes on an error.
  virtual Status resetForTracking(const TrackingCellConditions& conditions);
  /// The tracking cell's job, reference parameters and true seam; kUnsupported when it is not one.
  virtual Result<TrackingCellKnowledge> trackingCell();
  /// Where the laser's focal point really was, every cycle it fired since the cell was made.
  virtual Result<std::vector<FocalSample>> trueFocalPoints();

  // Since protocol 1.2: the sensor PC's half of an emulated cell split over two processes.
  /// Steps the sensor PC's half through the cycles the robot's half has stepped (WorldStep); the
  /// server then takes the sensor's new results. Returns the half's controller time after them;
  /// kUnsupported from any other cell.
  virtual Result<Nanoseconds> followWorld(const WorldStep& step);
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
