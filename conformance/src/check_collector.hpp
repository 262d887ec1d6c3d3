// check_collector.hpp — CheckCollector: the conformance runner's googletest event listener. It turns
// every finished test of a profile's suite into a CheckReport: googletest's verdict and messages,
// the figures and series the test recorded (FigureRecorder) and the adapters its robot (and sensor)
// reported.
// A cell profile's test names its robot and sensor "<robot>_with_<sensor>".
#pragma once

#include <vector>

#include <gtest/gtest.h>

#include "rlw/conformance/conformance_report.hpp"

namespace rlw::conformance {

class CheckCollector : public testing::EmptyTestEventListener {
 public:
  void OnTestEnd(const testing::TestInfo& test) override;

  /// The checks in the order they ran, and the adapters they ran against (each once).
  const std::vector<CheckReport>& checks() const noexcept { return checks_; }
  const std::vector<AdapterReport>& adapters() const noexcept { return adapters_; }
  const std::vector<SensorReport>& sensors() const noexcept { return sensors_; }

 private:
  std::vector<CheckReport> checks_;
  std::vector<AdapterReport> adapters_;
  std::vector<SensorReport> sensors_;
};

}  // namespace rlw::conformance
