// in_process_trigger_line.hpp — InProcessTriggerLine: the emulated cell's trigger line from its
// controller runtime to its sensor, an ITriggerOutput (thesis 6.5.1; the cell's sensor then models
// the datagram's way, EmulatedSensorTiming). It keeps the triggers of the current cycle, in order,
// for the cell to hand to the sensor; room for a cycle at kMaxTriggerRateHz is reserved once. Routed
// (EmulatedCell::routeTriggers), each trigger also leaves through the route's output.
#pragma once

#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "rlw/controller/i_trigger_output.hpp"
#include "rlw/core/units.hpp"
#include "rlw/interfaces/trigger_schedule.hpp"

namespace rlw::emulator_detail {

class InProcessTriggerLine final : public ITriggerOutput {
 public:
  explicit InProcessTriggerLine(Nanoseconds cycle_ns) {
    cycle_triggers_.reserve(static_cast<std::size_t>(std::ceil(kMaxTriggerRateHz * nsToSeconds(cycle_ns))) + 2);
  }
  void send(const TriggerEvent& trigger) noexcept override {
    // Never more than the reserve (the schedule is at most kMaxTriggerRateHz): no allocation.
    if (cycle_triggers_.size() < cycle_triggers_.capacity()) cycle_triggers_.push_back(trigger);
    if (route_ != nullptr) route_->send(trigger);
  }
  /// Every trigger also leaves through `route` (EmulatedCell::routeTriggers); nullptr: none.
  void routeThrough(ITriggerOutput* route) noexcept { route_ = route; }
  /// Before each cycle: the last cycle's triggers are forgotten.
  void clear() noexcept { cycle_triggers_.clear(); }
  std::span<const TriggerEvent> cycleTriggers() const noexcept { return cycle_triggers_; }

 private:
  std::vector<TriggerEvent> cycle_triggers_;
  ITriggerOutput* route_ = nullptr;
};

}  // namespace rlw::emulator_detail
