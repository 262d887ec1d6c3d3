// rlw/emulator/emulated_test_cell.hpp — EmulatedTestCell: the one factory of the emulated cell as
// a test cell (docs/emulator.md, "Test cell"): a fresh EmulatedCell under the conditions a check
// asks for — the sensor's mean delay ΔT (thesis 6.5.1) set through its fixed latency, the fraction
// of result packets lost —, the sensor tool over the middle of the scene's first seam, and the
// truth a check compares with: the true ΔT, the image behind a result index, the results lost.
// The conformance adapter "emulator", `rlw serve --cell emulator` and `rlw sim sync` make their
// cells with it.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "rlw/core/result.hpp"
#include "rlw/core/units.hpp"
#include "rlw/emulator/acquisition_truth.hpp"
#include "rlw/emulator/emulated_cell.hpp"
#include "rlw/emulator/emulated_cell_config.hpp"
#include "rlw/geometry/pose.hpp"
#include "rlw/motion/tool.hpp"

namespace rlw {

struct TestCellConditions {
  /// The sensor's mean delay ΔT, ms; nullopt: the config's.
  std::optional<double> delay_ms;
  /// The fraction of result packets lost, [0, 1).
  double loss_fraction = 0.0;
};

class EmulatedTestCell {
 public:
  /// A fresh cell from `config` under the conditions. kUnsupported for a delay the emulated sensor
  /// cannot have (EmulatedSensorTiming::setMeanDelayMs's reason); the config's errors.
  static Result<EmulatedTestCell> create(const EmulatedCellConfig& config, const TestCellConditions& conditions);

  EmulatedCell& cell() const noexcept { return *cell_; }
  /// The cell, for an owner that must keep it alive (CellUnderTest::owner).
  const std::shared_ptr<EmulatedCell>& shared() const noexcept { return cell_; }

  /// The sensor tool, "sensor" at the config's T_N_S.
  Tool sensorTool() const;
  /// Where the sensor tool starts: over the middle of the scene's first seam
  /// (EmulatedCell::firstSeamMidpoint and its errors).
  Result<Pose> sensorStart() const;

  /// The true mean delay ΔT of the sensor.
  Nanoseconds trueDelayNs() const noexcept;
  /// The latest image acquired for a result index, nullopt when that index started none.
  std::optional<AcquisitionTruth> trueAcquisition(std::uint64_t index) const;
  /// The result packets the sensor lost so far.
  std::uint64_t trueResultsLost() const;

 private:
  explicit EmulatedTestCell(std::shared_ptr<EmulatedCell> cell) noexcept : cell_(std::move(cell)) {}

  std::shared_ptr<EmulatedCell> cell_;
};

}  // namespace rlw
