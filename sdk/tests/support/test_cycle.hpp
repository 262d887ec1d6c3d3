// test_cycle.hpp — the controller cycle the tests run at: the CS8's 4 ms (thesis 6.3).
#pragma once

#include "rlw/core/units.hpp"

namespace rlw::test {

inline constexpr Nanoseconds kCycleNs = 4'000'000;

}  // namespace rlw::test
