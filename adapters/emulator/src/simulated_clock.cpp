// simulated_clock.cpp — the cycle-counting simulated clock and its pacing against the wall clock
// (rlw/emulator/simulated_clock.hpp).
#include "rlw/emulator/simulated_clock.hpp"

#include <cmath>

namespace rlw {

Result<SimulatedClock> SimulatedClock::create(Nanoseconds cycle_ns, double time_scale,
                                              WallClock& wall) noexcept {
  if (cycle_ns <= 0) {
    return Error::format(ErrorKind::kInvalidArgument, "controller cycle {} ns must be positive", cycle_ns);
  }
  if (!(time_scale >= 0.0) || !std::isfinite(time_scale)) {
    return Error::format(ErrorKind::kInvalidArgument,
                         "time_scale {} must be 0 (as fast as possible) or a positive finite factor of the "
                         "wall clock (1 = real time)",
                         time_scale);
  }
  return SimulatedClock(cycle_ns, time_scale, wall);
}

SimulatedClock::SimulatedClock(Nanoseconds cycle_ns, double time_scale, WallClock& wall) noexcept
    : cycle_ns_(cycle_ns), time_scale_(time_scale), wall_(&wall), wall_start_ns_(wall.now()) {}

std::uint64_t SimulatedClock::cyclesBehind() noexcept {
  if (time_scale_ == 0.0) return 0;
  const double elapsed_ns = static_cast<double>(wall_->now() - wall_start_ns_);
  const double due = std::floor(elapsed_ns * time_scale_ / static_cast<double>(cycle_ns_));
  if (!(due > static_cast<double>(cycle_))) return 0;
  return static_cast<std::uint64_t>(due) - cycle_;
}

Nanoseconds SimulatedClock::scaledWallNs() noexcept {
  if (time_scale_ == 0.0) return now();
  return static_cast<Nanoseconds>(std::llround(static_cast<double>(wall_->now() - wall_start_ns_) * time_scale_));
}

void SimulatedClock::paceNextCycle() noexcept {
  if (time_scale_ == 0.0) return;
  const double next_ns = static_cast<double>(now() + cycle_ns_);
  wall_->sleepUntil(wall_start_ns_ + static_cast<Nanoseconds>(std::ceil(next_ns / time_scale_)));
}

}  // namespace rlw
