// rlw/falldorf/i_inspector_port.hpp — IInspectorPort: the sensor PC's image processing (Falldorf's
// Inspector software with the S5A's camera), the port the sensor-PC runtime runs on (thesis 2.2.3,
// 2.4.4 Communicator, 6.5.1).
//
// Trigger in, results out: the runtime asks for one acquisition per trigger it receives, or for
// free-running images at the sensor's own rate, and takes the processed results (features and
// Onsheet, the profile, or "skipped"). What a binding to the real Inspector must do, with its
// timing: docs/adapters.md. The emulated cell's binding is EmulatedInspectorPort
// (adapters/emulator). The Inspector interface is not available to this project: no binding to it
// is here.
//
// Every call comes from the runtime's one thread; none may block or allocate. Times are the
// sensor PC's clock on the controller's time base, ns.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "rlw/core/units.hpp"
#include "rlw/falldorf/inspector_result.hpp"

namespace rlw {

class IInspectorPort {
 public:
  virtual ~IInspectorPort() = default;

  /// One acquisition for the trigger `index` sent at `t_trigger_ns`, which the runtime received at
  /// `t_received_ns`: the camera starts as soon as it can (a binding: now). If the camera is still
  /// busy, the result is a skipped one, ready at once.
  virtual void trigger(std::uint64_t index, Nanoseconds t_trigger_ns, Nanoseconds t_received_ns) noexcept = 0;

  /// Free-running from `t_ns`: images at the sensor's own rate, numbered from 0, until stopped.
  virtual void startFreeRunning(Nanoseconds t_ns) noexcept = 0;
  virtual void stopFreeRunning() noexcept = 0;

  /// Moves the results ready by `t_ns` into `out`, in the order they became ready, as many as fit;
  /// returns how many.
  virtual std::size_t takeResults(Nanoseconds t_ns, std::span<InspectorResult> out) noexcept = 0;
};

}  // namespace rlw
