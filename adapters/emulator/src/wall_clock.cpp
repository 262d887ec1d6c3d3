// wall_clock.cpp — the steady clock as a WallClock (rlw/emulator/wall_clock.hpp).
#include "rlw/emulator/wall_clock.hpp"

#include <chrono>
#include <thread>

namespace rlw {
namespace {

class SteadyWallClock final : public WallClock {
 public:
  Nanoseconds now() noexcept override {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  void sleepUntil(Nanoseconds t_ns) noexcept override {
    std::this_thread::sleep_until(std::chrono::steady_clock::time_point(std::chrono::nanoseconds(t_ns)));
  }
};

}  // namespace

WallClock& steadyWallClock() noexcept {
  static SteadyWallClock clock;
  return clock;
}

}  // namespace rlw
