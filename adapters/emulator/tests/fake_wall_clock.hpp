// fake_wall_clock.hpp — a WallClock that a test moves by hand, so that runs at a positive
// time_scale are deterministic: sleepUntil jumps to the time asked for, and an optional "host
// delay" is added on every reading to stand for a slow host.
#pragma once

#include <vector>

#include "rlw/emulator/wall_clock.hpp"

namespace rlw::test {

class FakeWallClock final : public WallClock {
 public:
  Nanoseconds now() noexcept override {
    t_ns_ += delay_per_reading_ns_;
    return t_ns_;
  }
  void sleepUntil(Nanoseconds t_ns) noexcept override {
    sleeps_.push_back(t_ns);
    if (t_ns > t_ns_) t_ns_ = t_ns;
  }

  void advance(Nanoseconds dt_ns) noexcept { t_ns_ += dt_ns; }
  /// Every now() first moves the clock on by this much.
  void setDelayPerReading(Nanoseconds dt_ns) noexcept { delay_per_reading_ns_ = dt_ns; }
  const std::vector<Nanoseconds>& sleeps() const noexcept { return sleeps_; }

 private:
  Nanoseconds t_ns_ = 1'000'000'000;
  Nanoseconds delay_per_reading_ns_ = 0;
  std::vector<Nanoseconds> sleeps_;
};

}  // namespace rlw::test
