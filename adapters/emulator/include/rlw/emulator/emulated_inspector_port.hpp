// rlw/emulator/emulated_inspector_port.hpp — EmulatedInspectorPort: the emulated cell's image
// processing, the IInspectorPort its sensor-PC runtime runs on (thesis 2.2.3 the Falldorf sensor,
// 3.5.2 the laser-line model, 6.5.1 the timing from trigger to result).
//
// An acquisition starts a seeded start jitter after the runtime received its trigger, unless the
// camera is busy (frame-rate limit, or the previous exposure still running): then a skipped result
// is ready at once. The image is taken half-way through the exposure (t_S) at the sensor's ACTUAL
// pose: T_B_S^a(t_S) = DGM^a(q_l(t_S)) · T_N_S, q_l the link angles interpolated between the two
// controller cycle ends around t_S by the cubic Hermite of their positions and velocities; the
// laser-line model (LaserLineSensorModel) on the scene's seams (the first onsheet), noise and
// quantisation (eq. 3.27) unless ideal, and the profile on the scene's solids or seam when sent.
// Then it is processed (a seeded time, one image at a time) and its result is ready.
// Free-running, the camera takes images at free_running_rate_hz on its own (drifting) clock from a
// seeded phase. The truth of every image is kept (AcquisitionTruth).
// The cell advances it once per cycle (advance), after the runtime's triggers of the cycle.
#pragma once

#include <cstddef>
#include <memory>
#include <span>

#include "rlw/core/random.hpp"
#include "rlw/emulator/acquisition_truth.hpp"
#include "rlw/falldorf/i_inspector_port.hpp"
#include "rlw/kinematics/joint_vector.hpp"

namespace rlw {

struct EmulatedCellConfig;
class ActualRobotModel;

class EmulatedInspectorPort final : public IInspectorPort {
 public:
  /// The link angles and velocities at a cycle end.
  struct LinkState {
    JointVector q_rad = JointVector::Zero();
    JointVector qd_rad_s = JointVector::Zero();
  };

  /// `timing` is the sensor's timing stream, shared with the cell's trigger network (so that the
  /// draws come in the order of the events); it and `actual` must outlive the port. The config must
  /// validate.
  EmulatedInspectorPort(const EmulatedCellConfig& config, const ActualRobotModel& actual, Random& timing);
  ~EmulatedInspectorPort() override;
  EmulatedInspectorPort(const EmulatedInspectorPort&) = delete;
  EmulatedInspectorPort& operator=(const EmulatedInspectorPort&) = delete;

  void trigger(std::uint64_t index, Nanoseconds t_trigger_ns, Nanoseconds t_received_ns) noexcept override;
  void startFreeRunning(Nanoseconds t_ns) noexcept override;
  void stopFreeRunning() noexcept override;
  std::size_t takeResults(Nanoseconds t_ns, std::span<InspectorResult> out) noexcept override;

  // The cell's side.
  /// The cycle from t0 to t1: the free-running images started before t1, then every image
  /// half-way through by t1 (the arm's links are known up to t1), processed.
  void advance(Nanoseconds t0_ns, Nanoseconds t1_ns, const LinkState& at_t0, const LinkState& at_t1) noexcept;
  std::size_t images() const noexcept;   ///< acquisitions started
  std::size_t skipped() const noexcept;  ///< triggers answered with a skipped result
  /// The truth of the last truth_capacity images, oldest first; valid until the next advance.
  std::span<const AcquisitionTruth> acquisitions() noexcept;
  void clearAcquisitions() noexcept;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rlw
